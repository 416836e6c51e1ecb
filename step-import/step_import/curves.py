"""What an edge lies on, in OntoBREP's terms: a line, a circle, an ellipse, or another curve
drawn by its polyline. B-spline edges that are straight or circular (exporters write the
boundaries of B-spline planes and cylinders so) are recognised from points along them."""
from __future__ import annotations

import math
from dataclasses import dataclass

from OCP.BRepAdaptor import BRepAdaptor_Curve
from OCP.GCPnts import GCPnts_TangentialDeflection
from OCP.GeomAbs import GeomAbs_CurveType
from OCP.GeomConvert import GeomConvert_CurveToAnaCurve
from OCP.gp import gp_Circ
from OCP.TopoDS import TopoDS_Edge

from .surfaces import RECOGNITION_TOLERANCE, Vec, _cross, _dot, _scale, _sub, _vec

C = GeomAbs_CurveType
SAMPLES = 16  # points along a B-spline edge checked against the line or circle through three of them


@dataclass
class CurveInfo:
    kind: str                 # Line, Circle, Ellipse, FreeformCurve
    position: Vec | None = None
    direction: Vec | None = None        # Line
    x: Vec | None = None                # Circle, Ellipse: right-handed frame, z = axis
    y: Vec | None = None
    z: Vec | None = None
    numbers: dict | None = None         # radius / majorRadius, minorRadius
    polyline: list[Vec] | None = None   # Ellipse, FreeformCurve: points along the edge, for drawing


def _norm(a: Vec) -> float:
    return math.sqrt(_dot(a, a))


def _unit(a: Vec) -> Vec:
    n = _norm(a)
    return _scale(a, 1.0 / n) if n > 0 else a


def _circle_info(circ: gp_Circ) -> CurveInfo:
    ax2 = circ.Position()
    z, x = _vec(ax2.Direction()), _vec(ax2.XDirection())
    return CurveInfo("Circle", _vec(ax2.Location()), None, x, _cross(z, x), z, {"radius": circ.Radius()})


def _recognised(adaptor: BRepAdaptor_Curve) -> CurveInfo | None:
    """A straight or circular free-form edge as a Line or Circle (every sample within the tolerance)."""
    first, last = adaptor.FirstParameter(), adaptor.LastParameter()
    points = [_vec(adaptor.Value(first + (last - first) * i / SAMPLES)) for i in range(SAMPLES + 1)]
    a, b = points[0], points[-1]
    chord = _sub(b, a)
    length = _norm(chord)
    if length > RECOGNITION_TOLERANCE:
        d = _scale(chord, 1.0 / length)
        if all(_norm(_sub(_sub(p, a), _scale(d, _dot(_sub(p, a), d)))) <= RECOGNITION_TOLERANCE for p in points):
            return CurveInfo("Line", a, d)
    # the circle through three points a third of the range apart (distinct on closed curves too)
    circ = gp_Circ()
    if not GeomConvert_CurveToAnaCurve.GetCircle_s(circ, adaptor.Value(first), adaptor.Value(first + (last - first) / 3),
                                                   adaptor.Value(first + 2 * (last - first) / 3)):
        return None
    centre = _vec(circ.Location())
    axis = _vec(circ.Axis().Direction())
    r = circ.Radius()
    for p in points:
        d = _sub(p, centre)
        if abs(_dot(d, axis)) > RECOGNITION_TOLERANCE or abs(_norm(d) - r) > RECOGNITION_TOLERANCE:
            return None
    return _circle_info(circ)


def _polyline(adaptor: BRepAdaptor_Curve, linear: float, angular: float) -> list[Vec]:
    sampler = GCPnts_TangentialDeflection(adaptor, angular, linear, 2)
    return [_vec(sampler.Value(i)) for i in range(1, sampler.NbPoints() + 1)]


def curve_of(edge: TopoDS_Edge, linear_deflection: float, angular_deflection: float) -> CurveInfo:
    """The edge's curve in the part's frame (the edge's location applied)."""
    adaptor = BRepAdaptor_Curve(edge)
    t = adaptor.GetType()
    if t == C.GeomAbs_Line:
        return CurveInfo("Line", _vec(adaptor.Value(adaptor.FirstParameter())), _vec(adaptor.Line().Direction()))
    if t == C.GeomAbs_Circle:
        return _circle_info(adaptor.Circle())
    if t == C.GeomAbs_Ellipse:
        e = adaptor.Ellipse()
        ax2 = e.Position()
        z, x = _vec(ax2.Direction()), _vec(ax2.XDirection())
        return CurveInfo("Ellipse", _vec(ax2.Location()), None, x, _cross(z, x), z,
                         {"majorRadius": e.MajorRadius(), "minorRadius": e.MinorRadius()},
                         _polyline(adaptor, linear_deflection, angular_deflection))
    recognised = _recognised(adaptor)
    if recognised is not None:
        return recognised
    return CurveInfo("FreeformCurve", polyline=_polyline(adaptor, linear_deflection, angular_deflection))
