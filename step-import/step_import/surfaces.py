"""What a face lies on, in OntoBREP's terms, and which way its outward normal points.

OntoBREP writes five analytic surface classes with their parameters (planes and cylinders
are what the geometric conditions use) and one class for every other surface. Exporters
routinely write planes and cylinders as B-spline surfaces; ``GeomConvert_SurfToAnaSurf``
recognises them (within RECOGNITION_TOLERANCE over the face's own parameter range) and they
are written as what they are.

Each OntoBREP surface class fixes its own normal (docs/design.md: a plane's is directionNormal, a
cylinder's points away from its axis, …), which need not be OpenCascade's parametric
normal (a left-handed frame flips it, a recognised B-spline has a parametrisation of its
own). So ``cad:hasForwardOrientation`` is decided by comparing, at one point of the face,
the face's outward normal with the normal that the written surface means there.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from OCP.BRep import BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Surface
from OCP.GeomAbs import GeomAbs_SurfaceType
from OCP.GeomAdaptor import GeomAdaptor_Surface
from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
from OCP.IntTools import IntTools_FClass2d
from OCP.Geom import Geom_CylindricalSurface, Geom_Plane
from OCP.GeomLProp import GeomLProp_SLProps
from OCP.GeomConvert import GeomConvert_SurfToAnaSurf
from OCP.GProp import GProp_PEquation
from OCP.collections import Array1_gp_Pnt
from OCP.gp import gp_Ax3, gp_Dir, gp_Pnt, gp_Pnt2d, gp_Vec
from OCP.TopAbs import TopAbs_Orientation, TopAbs_State
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS_Face

RECOGNITION_TOLERANCE = 1e-4  # mm: a B-spline within this of a plane or cylinder is one

T = GeomAbs_SurfaceType
FREEFORM_KINDS = {
    T.GeomAbs_BezierSurface: "BezierSurface", T.GeomAbs_BSplineSurface: "BSplineSurface",
    T.GeomAbs_SurfaceOfRevolution: "SurfaceOfRevolution", T.GeomAbs_SurfaceOfExtrusion: "SurfaceOfExtrusion",
    T.GeomAbs_OffsetSurface: "OffsetSurface", T.GeomAbs_OtherSurface: "OtherSurface",
}

Vec = tuple[float, float, float]


@dataclass
class SurfaceInfo:
    kind: str                  # Plane, CylindricalSurface, ConicalSurface, SphericalSurface, ToroidalSurface, FreeformSurface
    position: Vec | None = None
    x: Vec | None = None       # right-handed frame x, y, z (z = plane normal / axis)
    y: Vec | None = None
    z: Vec | None = None
    numbers: dict[str, float] = field(default_factory=dict)  # radius, semiAngle, majorRadius, minorRadius
    recognised_from: str | None = None  # the file's surface type when it was recognised as analytic
    freeform_kind: str | None = None    # BSplineSurface, … for FreeformSurface


@dataclass
class FaceSurface:
    surface: SurfaceInfo
    forward: bool                      # cad:hasForwardOrientation
    outward_sample: tuple[Vec, Vec]    # (point, outward unit normal) where it was decided


def _vec(v) -> Vec:
    return (v.X(), v.Y(), v.Z())


def _sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a: Vec, b: Vec) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _scale(a: Vec, s: float) -> Vec:
    return (a[0] * s, a[1] * s, a[2] * s)


def _cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _frame(ax3: gp_Ax3) -> tuple[Vec, Vec, Vec, Vec]:
    """Location and a right-handed frame (x, z × x, z) of an OpenCascade placement, left-handed or not."""
    z = _vec(ax3.Direction())
    x = _vec(ax3.XDirection())
    return _vec(ax3.Location()), x, _cross(z, x), z


def _analytic(adaptor) -> SurfaceInfo | None:
    """The OntoBREP form of an adaptor's elementary surface, None for any other surface type."""
    t = adaptor.GetType()
    if t == T.GeomAbs_Plane:
        p, x, y, z = _frame(adaptor.Plane().Position())
        return SurfaceInfo("Plane", p, x, y, z)
    if t == T.GeomAbs_Cylinder:
        c = adaptor.Cylinder()
        p, x, y, z = _frame(c.Position())
        return SurfaceInfo("CylindricalSurface", p, x, y, z, {"radius": c.Radius()})
    if t == T.GeomAbs_Cone:
        c = adaptor.Cone()
        p, x, y, z = _frame(c.Position())
        return SurfaceInfo("ConicalSurface", p, x, y, z, {"radius": c.RefRadius(), "semiAngle": c.SemiAngle()})
    if t == T.GeomAbs_Sphere:
        s = adaptor.Sphere()
        p, x, y, z = _frame(s.Position())
        return SurfaceInfo("SphericalSurface", p, x, y, z, {"radius": s.Radius()})
    if t == T.GeomAbs_Torus:
        s = adaptor.Torus()
        p, x, y, z = _frame(s.Position())
        return SurfaceInfo("ToroidalSurface", p, x, y, z, {"majorRadius": s.MajorRadius(), "minorRadius": s.MinorRadius()})
    return None


def surface_of(face: TopoDS_Face) -> SurfaceInfo:
    """The face's surface as OntoBREP writes it, in the part's frame (the face's location applied)."""
    adaptor = BRepAdaptor_Surface(face, True)
    info = _analytic(adaptor)
    if info is not None:
        return info
    kind = FREEFORM_KINDS.get(adaptor.GetType(), "OtherSurface")
    analytic = _recognised(face, adaptor)
    if analytic is not None:
        info = _analytic(GeomAdaptor_Surface(analytic))
        if info is not None:
            info.recognised_from = kind
            return info
    return SurfaceInfo("FreeformSurface", freeform_kind=kind)


def _recognised(face: TopoDS_Face, adaptor):
    """The analytic surface a free-form face lies on within RECOGNITION_TOLERANCE, or None.

    First over the face's own parameter range, clamped to the surface's domain: a face's range
    often pokes out of it by rounding (a B-spline bore from 0 to 2π read as −3.6e-15 … 2π), and
    OpenCascade then refuses the range. Else over the whole surface, checked on points of the
    face's range: a patch that is a cylinder everywhere is one where the face is."""
    # BRep_Tool.Surface_s(face) is the surface with the face's location applied (a copy if located)
    surface = BRep_Tool.Surface_s(face)
    su0, su1, sv0, sv1 = surface.Bounds()
    u0, u1 = max(adaptor.FirstUParameter(), su0), min(adaptor.LastUParameter(), su1)
    v0, v1 = max(adaptor.FirstVParameter(), sv0), min(adaptor.LastVParameter(), sv1)
    grid = points = None
    for bounded in (True, False):
        try:
            converter = GeomConvert_SurfToAnaSurf(surface)
            analytic = (converter.ConvertToAnalytical(RECOGNITION_TOLERANCE, u0, u1, v0, v1) if bounded
                        else converter.ConvertToAnalytical(RECOGNITION_TOLERANCE))
        except Exception:  # noqa: BLE001 - OpenCascade's Standard_Failure: not recognisable this way
            analytic = None
        if analytic is not None and bounded:
            return analytic
        if analytic is not None:
            if points is None:
                grid = _inner_grid(face, u0, u1, v0, v1)
                points = _face_points(face, surface, grid)
            if _within(points, analytic):
                return analytic
    # OpenCascade found nothing on the surface or its parameter box, which may reach beyond the face
    # (a sheet trimmed to where it is flat or round): a plane or a cylinder through the face's own
    # points, if they lie on one
    if points is None:
        grid = _inner_grid(face, u0, u1, v0, v1)
        points = _face_points(face, surface, grid)
    return _plane_through(points) or _cylinder_through(surface, grid, points)


def _inner_grid(face: TopoDS_Face, u0: float, u1: float, v0: float, v1: float, steps: int = 12) -> list[tuple[float, float]]:
    """The (u, v) of a grid over the face's parameter range that lie inside its boundary."""
    inside = IntTools_FClass2d(face, 1e-9)
    grid = []
    for i in range(steps + 1):
        for j in range(steps + 1):
            u, v = u0 + (u1 - u0) * i / steps, v0 + (v1 - v0) * j / steps
            if inside.Perform(gp_Pnt2d(u, v)) in (TopAbs_State.TopAbs_IN, TopAbs_State.TopAbs_ON):
                grid.append((u, v))
    return grid


def _face_points(face: TopoDS_Face, surface, grid: list[tuple[float, float]]) -> list:
    """Points of the trimmed face, in the frame of ``surface`` (the face's location applied): the
    nodes of its triangulation (the mesh is made before the faces are written; at most about 200),
    and the surface at the inner grid (between the nodes too, where the mesher's deflection would let
    a bulge pass)."""
    points = []
    location = TopLoc_Location()
    mesh = BRep_Tool.Triangulation_s(face, location)
    if mesh is not None and mesh.NbNodes() > 0:
        trsf = location.Transformation()
        for i in range(1, mesh.NbNodes() + 1, max(1, mesh.NbNodes() // 200)):
            points.append(mesh.Node(i).Transformed(trsf))
    points.extend(surface.Value(u, v) for u, v in grid)
    return points


def _within(points: list, analytic) -> bool:
    """Whether the points lie on the analytic surface within RECOGNITION_TOLERANCE."""
    for p in points:
        projection = GeomAPI_ProjectPointOnSurf(p, analytic)
        if projection.NbPoints() == 0 or projection.LowerDistance() > RECOGNITION_TOLERANCE:
            return False
    return bool(points)


def _cylinder_through(surface, grid: list[tuple[float, float]], points: list):
    """The cylinder the points lie on within RECOGNITION_TOLERANCE, or None. A cylinder's normals all
    cross its axis at right angles: the axis is the cross product of two of the surface's normals at
    the face's inner grid points (the first and the one farthest from it in direction), checked against
    all; the circle is the one through three far-apart points seen along the axis."""
    normals = []
    for u, v in grid:
        props = GeomLProp_SLProps(surface, u, v, 1, 1e-9)
        if props.IsNormalDefined():
            normals.append(gp_Vec(props.Normal()))
    if len(normals) < 2 or len(points) < 3:
        return None
    first = normals[0]
    other = max(normals, key=lambda n: first.Crossed(n).Magnitude())
    if first.Crossed(other).Magnitude() < 1e-3:
        return None  # the normals are (nearly) parallel: a plane, or too little of a turn to tell
    axis = first.Crossed(other).Normalized()
    if any(abs(n.Dot(axis)) > 1e-6 for n in normals):
        return None
    axis = gp_Dir(axis)
    frame = gp_Ax3(gp_Pnt(0, 0, 0), axis)
    x, y = frame.XDirection(), frame.YDirection()
    flat = [(gp_Vec(p.XYZ()).Dot(gp_Vec(x)), gp_Vec(p.XYZ()).Dot(gp_Vec(y))) for p in points]
    a = flat[0]
    b = max(flat, key=lambda q: (q[0] - a[0]) ** 2 + (q[1] - a[1]) ** 2)
    c = max(flat, key=lambda q: abs((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])))
    d = 2 * (a[0] * (b[1] - c[1]) + b[0] * (c[1] - a[1]) + c[0] * (a[1] - b[1]))
    if abs(d) < 1e-12:
        return None
    sa, sb, sc = a[0] ** 2 + a[1] ** 2, b[0] ** 2 + b[1] ** 2, c[0] ** 2 + c[1] ** 2
    cx = (sa * (b[1] - c[1]) + sb * (c[1] - a[1]) + sc * (a[1] - b[1])) / d
    cy = (sa * (c[0] - b[0]) + sb * (a[0] - c[0]) + sc * (b[0] - a[0])) / d
    centre = gp_Pnt(*(cx * x.Coord(k) + cy * y.Coord(k) for k in (1, 2, 3)))
    cylinder = Geom_CylindricalSurface(gp_Ax3(centre, axis), math.hypot(a[0] - cx, a[1] - cy))
    return cylinder if _within(points, cylinder) else None


def _plane_through(points: list):
    """The plane the points lie in within RECOGNITION_TOLERANCE (OpenCascade's GProp_PEquation), or None."""
    if len(points) < 3:
        return None
    array = Array1_gp_Pnt(1, len(points))
    for i, p in enumerate(points):
        array.SetValue(i + 1, p)
    equation = GProp_PEquation(array, RECOGNITION_TOLERANCE)
    if not equation.IsPlanar():
        return None
    plane = Geom_Plane(equation.Plane())
    return plane if _within(points, plane) else None


def convention_normal(info: SurfaceInfo, point: Vec) -> Vec | None:
    """The normal the OntoBREP surface means at a point on it (unnormalised), None for free-form surfaces."""
    if info.kind == "Plane":
        return info.z
    if info.kind == "FreeformSurface":
        return None
    d = _sub(point, info.position)
    if info.kind == "SphericalSurface":
        return d
    radial = _sub(d, _scale(info.z, _dot(d, info.z)))  # away from the axis
    if info.kind in ("CylindricalSurface", "ConicalSurface"):
        return radial
    # torus: away from the circle through the centres of its tube
    r = math.sqrt(_dot(radial, radial))
    if r == 0:
        return None
    centre = _scale(radial, info.numbers["majorRadius"] / r)
    return _sub(d, centre)


def outward_sample(face: TopoDS_Face, flipped_solid: bool) -> tuple[Vec, Vec] | None:
    """A point of the face and its outward normal there: the parametric normal, negated for a
    reversed face and again when the whole solid is inside out. None on a degenerate surface."""
    adaptor = BRepAdaptor_Surface(face, True)
    u0, u1 = adaptor.FirstUParameter(), adaptor.LastUParameter()
    v0, v1 = adaptor.FirstVParameter(), adaptor.LastVParameter()
    sign = -1.0 if face.Orientation() == TopAbs_Orientation.TopAbs_REVERSED else 1.0
    if flipped_solid:
        sign = -sign
    point, du, dv = gp_Pnt(), gp_Vec(), gp_Vec()
    for fu, fv in ((0.5, 0.5), (0.37, 0.61), (0.23, 0.29), (0.71, 0.83)):  # avoid poles and apexes
        adaptor.D1(u0 + fu * (u1 - u0), v0 + fv * (v1 - v0), point, du, dv)
        n = du.Crossed(dv)
        length = n.Magnitude()
        if length > 1e-12:
            return _vec(point), _scale(_vec(n), sign / length)
    return None


def analyse(face: TopoDS_Face, flipped_solid: bool) -> FaceSurface:
    info = surface_of(face)
    sample = outward_sample(face, flipped_solid)
    if sample is None:
        return FaceSurface(info, True, ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    point, outward = sample
    meant = convention_normal(info, point)
    if meant is None:
        # a free-form surface's normal is its parametric one: forward = as oriented in the solid
        forward = (face.Orientation() != TopAbs_Orientation.TopAbs_REVERSED) != flipped_solid
    else:
        forward = _dot(meant, outward) > 0
    return FaceSurface(info, forward, sample)
