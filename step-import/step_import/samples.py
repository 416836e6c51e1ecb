"""STEP files the project makes itself with OpenCascade: the test parts, the benchmark parts
and the demo part. Each maker returns the bytes of a complete STEP file (AP214, written by
OpenCascade's XCAF writer with STEP product names and, for assemblies, placements).

The geometry is given here in millimetres with round numbers, so that tests can compute
what the importer must find by hand (face counts, radii, areas, conditions).

``python -m step_import.samples OUTDIR`` writes every test part to OUTDIR (the kb-plugin
tests do this before they send the files to the server); ``--bench OUTDIR`` the benchmark's.
"""
from __future__ import annotations

import math
import os
import sys
import tempfile

from OCP.APIHeaderSection import APIHeaderSection_MakeHeader
from OCP.BRep import BRep_Builder
from OCP.BRepAlgoAPI import BRepAlgoAPI_Common, BRepAlgoAPI_Cut, BRepAlgoAPI_Fuse
from OCP.BRepBuilderAPI import (BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeFace, BRepBuilderAPI_MakePolygon,
                                BRepBuilderAPI_MakeWire, BRepBuilderAPI_NurbsConvert, BRepBuilderAPI_Transform)
from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCone, BRepPrimAPI_MakeCylinder, BRepPrimAPI_MakePrism
from OCP.Interface import Interface_Static
from OCP.STEPCAFControl import STEPCAFControl_Writer
from OCP.STEPControl import STEPControl_AsIs
from OCP.TCollection import TCollection_ExtendedString, TCollection_HAsciiString
from OCP.TDataStd import TDataStd_Name
from OCP.TDocStd import TDocStd_Document
from OCP.TopLoc import TopLoc_Location
from OCP.TopAbs import TopAbs_ShapeEnum
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Shape, TopoDS_Shell
from OCP.UnitsMethods import UnitsMethods_LengthUnit
from OCP.XCAFApp import XCAFApp_Application
from OCP.XCAFDoc import XCAFDoc_DocumentTool
from OCP.gp import gp_Ax1, gp_Ax2, gp_Ax3, gp_Dir, gp_Pln, gp_Pnt, gp_Trsf, gp_Vec

from . import reading  # noqa: F401 - initialises the STEP parameters (units) of Interface_Static

TIME_STAMP = "2026-01-01T00:00:00"  # a fixed header date: the same maker gives the same bytes


# ---------------------------------------------------------------------------- writing
def write_step(products: list[tuple[str, TopoDS_Shape]], assembly: tuple[str, list[tuple[int, gp_Trsf]]] | None = None,
               unit: str = "MM") -> bytes:
    """A STEP file of named products; with ``assembly = (name, [(product index, placement), …])``
    an assembly of them. ``unit`` is the file's length unit (MM, INCH, M): the geometry stays the
    same, OpenCascade writes its numbers in that unit."""
    app = XCAFApp_Application.GetApplication_s()
    doc = TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))
    app.InitDocument(doc)
    try:
        XCAFDoc_DocumentTool.SetLengthUnit_s(doc, 1.0, UnitsMethods_LengthUnit.UnitsMethods_LengthUnit_Millimeter)
        tool = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
        labels = []
        for name, shape in products:
            label = tool.AddShape(shape, False)
            TDataStd_Name.Set_s(label, TCollection_ExtendedString(name))
            labels.append(label)
        if assembly is not None:
            top = tool.NewShape()
            TDataStd_Name.Set_s(top, TCollection_ExtendedString(assembly[0]))
            for index, trsf in assembly[1]:
                tool.AddComponent(top, labels[index], TopLoc_Location(trsf))
            tool.UpdateAssemblies()
        Interface_Static.SetCVal_s("write.step.unit", unit)
        writer = STEPCAFControl_Writer()
        writer.SetColorMode(False)
        writer.SetLayerMode(False)
        if not writer.Transfer(doc, STEPControl_AsIs):
            raise RuntimeError("OpenCascade could not transfer the sample to STEP")
        header = APIHeaderSection_MakeHeader(writer.ChangeWriter().Model())
        header.SetTimeStamp(TCollection_HAsciiString(TIME_STAMP))
        header.SetName(TCollection_HAsciiString(products[0][0] if assembly is None else assembly[0]))
        fd, path = tempfile.mkstemp(suffix=".step")
        os.close(fd)
        try:
            writer.Write(path)
            with open(path, "rb") as f:
                return f.read()
        finally:
            os.unlink(path)
    finally:
        Interface_Static.SetCVal_s("write.step.unit", "MM")
        doc.Main().ForgetAllAttributes(True)  # frees the shapes the document holds (no Close: it was never opened in the application)


# ---------------------------------------------------------------------------- shapes
def _cut(shape, *tools):
    for tool in tools:
        op = BRepAlgoAPI_Cut(shape, tool)
        if not op.IsDone():
            raise RuntimeError("boolean cut failed")
        shape = op.Shape()
    return shape


def _fuse(shape, *tools):
    for tool in tools:
        op = BRepAlgoAPI_Fuse(shape, tool)
        if not op.IsDone():
            raise RuntimeError("boolean fuse failed")
        shape = op.Shape()
    return shape


def _box(x0, y0, z0, dx, dy, dz):
    return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), dx, dy, dz).Shape()


def _cylinder_z(x, y, z0, r, h):
    return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, z0), gp_Dir(0, 0, 1)), r, h).Shape()


def _translation(x, y, z) -> gp_Trsf:
    t = gp_Trsf()
    t.SetTranslation(gp_Vec(x, y, z))
    return t


def block_shape():
    """Block [0,60]×[0,40]×[0,30] with a through hole r = 10 along z about (15, 20) and a
    pocket x ∈ [35,50], y ∈ [8,32], z ∈ [15,30] open at the top. 12 faces: 11 planes
    (bottom with 1 hole, top with 2 holes: the bore and the pocket's opening; 4 sides;
    pocket floor and 4 pocket walls), 1 cylinder (the bore)."""
    return _cut(_box(0, 0, 0, 60, 40, 30), _cylinder_z(15, 20, -5, 10, 40), _box(35, 8, 15, 15, 24, 20))


def block(unit: str = "MM") -> bytes:
    return write_step([("Block with hole and pocket", block_shape())], unit=unit)


def block_inch() -> bytes:
    """The same block in a file whose length unit is the inch."""
    return block("INCH")


def block_metre() -> bytes:
    """The same block in a file whose length unit is the metre."""
    return block("M")


def shaft_shape():
    """Along z: a shaft r = 15, z ∈ [0,60], then a cone (frustum) from r = 15 at z = 60 to
    r = 10 at z = 75, and a through bore r = 6. 5 faces: the bottom annulus r ∈ [6,15]
    (plane), the shaft (cylinder, outwards), the cone, the top annulus r ∈ [6,10] (plane),
    the bore (cylinder, inwards)."""
    shaft = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 15, 60).Shape()
    cone = BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 0, 60), gp_Dir(0, 0, 1)), 15, 10, 15).Shape()
    return _cut(_fuse(shaft, cone), _cylinder_z(0, 0, -5, 6, 90))


def shaft() -> bytes:
    return write_step([("Shaft with bore and cone", shaft_shape())])


def bspline_cylinder_shape():
    """A cylinder r = 20, z ∈ [0,50] about the z axis, every face converted to a B-spline
    surface (what many exporters write): a lateral B-spline that is a cylinder, two
    B-spline discs that are planes."""
    return BRepBuilderAPI_NurbsConvert(_cylinder_z(0, 0, 0, 20, 50), True).Shape()


def bspline_cylinder() -> bytes:
    return write_step([("B-spline cylinder", bspline_cylinder_shape())])


def split_cylinder_shape():
    """A cylinder r = 20, z ∈ [0,50] about the z axis as most exporters write it: two half
    cylinders (x > 0 and x < 0) fused, so the lateral surface is two 180° faces and each end
    disc two half discs. Merged: 3 faces (the lateral one of area 2π·20·50, two discs of π·20²)."""
    halves = [BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1), gp_Dir(x, 0, 0)), 20, 50, math.pi).Shape()
              for x in (1, -1)]
    return _fuse(*halves)


def split_cylinder() -> bytes:
    return write_step([("Cylinder in halves", split_cylinder_shape())])


def unnamed_split_cylinder() -> bytes:
    """The cylinder in halves as an exporter that names nothing writes it: product "(Unsaved)"."""
    return write_step([("(Unsaved)", split_cylinder_shape())])


def block_with_split_bore_shape():
    """A block [0,80]×[0,60]×[0,40] with a through bore r 15 along z about (40, 30), cut by a
    cylinder in halves, so the file writes the bore as two 180° faces (and the top and bottom with
    their holes whole). Merged: 7 faces, the bore one."""
    halves = [BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(40, 30, -5), gp_Dir(0, 0, 1), gp_Dir(x, 0, 0)), 15, 50, math.pi).Shape()
              for x in (1, -1)]
    return _cut(_box(0, 0, 0, 80, 60, 40), _fuse(*halves))


def block_with_split_bore() -> bytes:
    return write_step([("Block with bore in halves", block_with_split_bore_shape())])


def stepped_block_shape():
    """Two boxes fused: [0,20]×[0,20]×[0,10] and [20,40]×[0,20]×[0,20], a step up at x = 20.
    The bottoms and the fronts (y = 0) and backs (y = 20) lie in one plane each and become one
    face each; the two tops (z = 10 and z = 20) and the riser (x = 20) stay apart: 8 faces
    (11 as fused)."""
    return _fuse(_box(0, 0, 0, 20, 20, 10), _box(20, 0, 0, 20, 20, 20))


def stepped_block() -> bytes:
    return write_step([("Stepped block", stepped_block_shape())])


def bspline_block_shape():
    """The block with hole and pocket (block_shape) with every face converted to a B-spline surface:
    11 planes and the bore r 10 as B-splines. OpenCascade's bounded recognition refused the bore
    (its parameter range pokes out of the B-spline's by rounding)."""
    return BRepBuilderAPI_NurbsConvert(block_shape(), True).Shape()


def bspline_block() -> bytes:
    return write_step([("Block with hole and pocket", bspline_block_shape())])


def _spline_through(points: list[tuple[float, float, float]]):
    """A B-spline curve through the points (degree 3 to 8, within 1e-7 mm of them)."""
    from OCP.GeomAbs import GeomAbs_Shape
    from OCP.GeomAPI import GeomAPI_PointsToBSpline
    from OCP.collections import Array1_gp_Pnt
    array = Array1_gp_Pnt(1, len(points))
    for i, p in enumerate(points):
        array.SetValue(i + 1, gp_Pnt(*p))
    return GeomAPI_PointsToBSpline(array, 3, 8, GeomAbs_Shape.GeomAbs_C2, 1e-7).Curve()


def extruded_spline_shape():
    """A sketch extruded, as CAD systems make parts: a D-shaped profile in the plane z = 0, its
    round side a B-spline curve through 41 points of the half circle r = 20 about the z axis
    (x ≥ 0), its straight side the line x = 0, extruded 50 mm along z. The round side becomes a
    surface of linear extrusion of the B-spline (a half cylinder r 20), the straight side and the
    ends planes. By hand: the flat side 40 × 50, the ends π·20²/2."""
    arc = _spline_through([(20 * math.cos(t), 20 * math.sin(t), 0)
                           for t in (-math.pi / 2 + math.pi * k / 40 for k in range(41))])
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeWire
    wire = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(arc).Edge(),
                                   BRepBuilderAPI_MakeEdge(gp_Pnt(0, 20, 0), gp_Pnt(0, -20, 0)).Edge()).Wire()
    return BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(wire, True).Face(), gp_Vec(0, 0, 50)).Shape()


def extruded_spline() -> bytes:
    return write_step([("Extruded spline profile", extruded_spline_shape())])


def revolved_spline_shape():
    """A turned part as CAD systems make it: the profile x ∈ [0,20], z ∈ [0,50] in the xz plane
    revolved a full turn about the z axis, its outer side (x = 20) and its top (z = 50) straight
    B-spline curves (degree 3, through 11 points each), its bottom a line. Revolved, the outer side
    and the top become surfaces of revolution of B-splines (a cylinder r 20 and a disc), the
    bottom a plane: the Ø40 × 50 cylinder of bspline_cylinder."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeWire
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeRevol
    outer = _spline_through([(20, 0, 50 * k / 10) for k in range(11)])
    top = _spline_through([(20 - 20 * k / 10, 0, 50) for k in range(11)])
    wire = BRepBuilderAPI_MakeWire()
    for edge in (BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(20, 0, 0)).Edge(), BRepBuilderAPI_MakeEdge(outer).Edge(),
                 BRepBuilderAPI_MakeEdge(top).Edge(), BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 50), gp_Pnt(0, 0, 0)).Edge()):
        wire.Add(edge)
    face = BRepBuilderAPI_MakeFace(wire.Wire(), True).Face()
    return BRepPrimAPI_MakeRevol(face, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2 * math.pi).Shape()


def revolved_spline() -> bytes:
    return write_step([("Revolved spline profile", revolved_spline_shape())])


def trimmed_sheet_shape(trimmed: bool = True):
    """A B-spline sheet (cubic, 10 × 10 poles over [0,30]² in z = 0) whose corner pole at (30,30) is
    raised 2 mm: the sheet is the plane z = 0 except in its last knot span in both directions
    (x and y above about 25.7), where it bulges up. Trimmed to the triangle x + y ≤ 30, the face lies
    in the plane z = 0 (the bulge is outside it), but OpenCascade's recognition, which checks the
    whole sheet or its parameter box, sees the bulge and finds no plane. A surface model: one face.
    Untrimmed (``trimmed`` False), the whole sheet with its bulge: no plane."""
    from OCP.Geom import Geom_BSplineSurface
    from OCP.collections import Array1_double, Array1_int, Array2_gp_Pnt
    n, degree = 10, 3
    poles = Array2_gp_Pnt(1, n, 1, n)
    for i in range(n):
        for j in range(n):
            poles.SetValue(i + 1, j + 1, gp_Pnt(30 * i / (n - 1), 30 * j / (n - 1), 2 if i == j == n - 1 else 0))
    spans = n - degree  # clamped, uniform: knots 0 … spans, the ends of multiplicity degree + 1
    knots, mults = Array1_double(1, spans + 1), Array1_int(1, spans + 1)
    for k in range(spans + 1):
        knots.SetValue(k + 1, k / spans)
        mults.SetValue(k + 1, degree + 1 if k in (0, spans) else 1)
    sheet = BRepBuilderAPI_MakeFace(Geom_BSplineSurface(poles, knots, knots, mults, mults, degree, degree), 1e-7).Face()
    if not trimmed:
        return sheet
    return _inside_prism(sheet, [(0, 0, -5), (30, 0, -5), (0, 30, -5)], (0, 0, 10))


def trimmed_sheet() -> bytes:
    return write_step([("Trimmed sheet", trimmed_sheet_shape())])


def bulged_sheet() -> bytes:
    return write_step([("Bulged sheet", trimmed_sheet_shape(trimmed=False))])


def trimmed_shell_shape(trimmed: bool = True):
    """A quarter of a cylinder r 20 about the z axis (angle 0–90°, z ∈ [0,50]) as an exact rational
    B-spline (GeomConvert) with knots inserted every 10° and every 5 mm, and its corner pole (90°,
    z = 50) pushed 2 mm outwards: the sheet is the cylinder except near that corner (angle above about
    80°, z above 45). Trimmed to the half-space y + z ≤ 60 (the corner has y + z = 70), the face lies on
    the cylinder, but its parameter box still holds the bulge: OpenCascade finds no cylinder on the
    box or on the whole sheet. A surface model: one face. Untrimmed, the whole sheet: no cylinder."""
    from OCP.Geom import Geom_CylindricalSurface, Geom_RectangularTrimmedSurface
    from OCP.GeomConvert import GeomConvert
    cylinder = Geom_CylindricalSurface(gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0)), 20)
    sheet = GeomConvert.SurfaceToBSplineSurface_s(Geom_RectangularTrimmedSurface(cylinder, 0.0, math.pi / 2, 0.0, 50.0, True, True))
    u0, u1, v0, v1 = sheet.Bounds()
    for k in range(1, 9):
        sheet.InsertUKnot(u0 + (u1 - u0) * k / 9, 1, 1e-9)
    for k in range(1, 10):
        sheet.InsertVKnot(v0 + (v1 - v0) * k / 10, 1, 1e-9)
    nu, nv = sheet.NbUPoles(), sheet.NbVPoles()
    corner = sheet.Pole(nu, nv)
    sheet.SetPole(nu, nv, gp_Pnt(corner.X(), corner.Y() + 2, corner.Z()))
    face = BRepBuilderAPI_MakeFace(sheet, 1e-7).Face()
    if not trimmed:
        return face
    # the half-space y + z ≤ 60 near the sheet: a prism along x over the triangle whose long side runs on y + z = 60
    return _inside_prism(face, [(-100, -100, -100), (-100, 160, -100), (-100, -100, 160)], (200, 0, 0))


def _inside_prism(face, triangle: list[tuple[float, float, float]], extrusion: tuple[float, float, float]):
    """The part of ``face`` inside the prism of ``triangle`` swept along ``extrusion`` (a trimmed face)."""
    wire = BRepBuilderAPI_MakePolygon(*(gp_Pnt(*p) for p in triangle), True).Wire()
    prism = BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(wire, True).Face(), gp_Vec(*extrusion)).Shape()
    return BRepAlgoAPI_Common(face, prism).Shape()


def trimmed_shell() -> bytes:
    return write_step([("Trimmed shell", trimmed_shell_shape())])


def bulged_shell() -> bytes:
    return write_step([("Bulged shell", trimmed_shell_shape(trimmed=False))])


def plate_shape():
    """Plate [0,100]×[0,60]×[0,8] with 5 through holes along z: (20,15) r 4, (50,15) r 5,
    (80,15) r 6, (30,42) r 7, (70,42) r 8. Top and bottom faces: 1 outer and 5 inner wires."""
    plate = _box(0, 0, 0, 100, 60, 8)
    holes = [_cylinder_z(x, y, -2, r, 12) for x, y, r in PLATE_HOLES]
    return _cut(plate, *holes)


PLATE_HOLES = ((20, 15, 4), (50, 15, 5), (80, 15, 6), (30, 42, 7), (70, 42, 8))


def plate() -> bytes:
    return write_step([("Plate with five holes", plate_shape())])


def assembly() -> bytes:
    """Assembly "Fixture": a base [0,100]×[0,50]×[0,10] once, a pin (r 5, z ∈ [0,20]) twice:
    at (20, 25, 10), and at (80, 25, 10) turned 90° about z. Two parts, three occurrences."""
    base = _box(0, 0, 0, 100, 50, 10)
    pin = _cylinder_z(0, 0, 0, 5, 20)
    turned = _translation(80, 25, 10)
    rotation = gp_Trsf()
    rotation.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), math.pi / 2)
    turned.Multiply(rotation)
    return write_step([("Base", base), ("Pin", pin)],
                      ("Fixture", [(0, gp_Trsf()), (1, _translation(20, 25, 10)), (1, turned)]))


def wire_only() -> bytes:
    """A STEP file with a wire and no face (nothing to grasp)."""
    edges = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(10, 0, 0)).Edge(),
                                    BRepBuilderAPI_MakeEdge(gp_Pnt(10, 0, 0), gp_Pnt(10, 10, 0)).Edge())
    return write_step([("Just a wire", edges.Wire())])


def repeated_names() -> bytes:
    """Two different products that are both called "Bolt" (a short and a long one) and a "Nut"."""
    return write_step([("Bolt", _cylinder_z(0, 0, 0, 4, 20)), ("Bolt", _cylinder_z(20, 0, 0, 4, 30)),
                       ("Nut", _cut(_box(40, -6, 0, 12, 12, 6), _cylinder_z(46, 0, -1, 4, 8)))])


def sliver_surface_model() -> bytes:
    """A surface model (faces, no solid): the six faces of a 10 mm cube and a seventh, a
    planar face whose boundary runs along one straight line (zero area), which OpenCascade
    cannot triangulate."""
    box = _box(0, 0, 0, 10, 10, 10)
    builder = BRep_Builder()
    shell = TopoDS_Shell()
    builder.MakeShell(shell)
    explorer = TopExp_Explorer(box, TopAbs_ShapeEnum.TopAbs_FACE)
    while explorer.More():
        builder.Add(shell, explorer.Current())
        explorer.Next()
    line = BRepBuilderAPI_MakePolygon(gp_Pnt(0, 0, 10), gp_Pnt(5, 5, 10), gp_Pnt(10, 10, 10), True).Wire()
    builder.Add(shell, BRepBuilderAPI_MakeFace(gp_Pln(gp_Ax3(gp_Pnt(0, 0, 10), gp_Dir(0, 0, 1))), line, True).Face())
    return write_step([("Cube faces and a sliver", shell)])


# ---------------------------------------------------------------------------- benchmark parts
def bench_mixed_shape():
    """160 faces, 70 of them written as B-splines (like the CAx-IF part as1-tu-203: plates and
    brackets, round parts exported as B-splines): a compound of a plate with 24 holes (30
    analytic faces), 5 slotted blocks (10 faces each, all B-splines: 50) and 20 tubes (4 faces
    each: 5 tubes as B-splines, 20 faces, and 15 analytic, 60)."""
    builder = BRep_Builder()
    compound = TopoDS_Compound()
    builder.MakeCompound(compound)
    plate = _box(0, 0, 0, 240, 100, 10)
    holes = [_cylinder_z(20 + 40 * (k % 6), 15 + 23 * (k // 6), -2, 4, 14) for k in range(24)]
    builder.Add(compound, _cut(plate, *holes))
    for k in range(5):
        block = _cut(_box(10 + 45 * k, 0, 20, 30, 20, 20), _box(20 + 45 * k, -5, 30, 10, 30, 20))
        builder.Add(compound, BRepBuilderAPI_NurbsConvert(block, True).Shape())
    for k in range(20):
        x, y = 15 + 45 * (k % 5), 40 + 12 * (k // 5)
        tube = _cut(_cylinder_z(x, y, 50, 5, 15), _cylinder_z(x, y, 45, 2, 25))
        builder.Add(compound, BRepBuilderAPI_NurbsConvert(tube, True).Shape() if k < 5 else tube)
    return compound


def bench_mixed() -> bytes:
    return write_step([("Bench part with B-splines", bench_mixed_shape())])


def bench_faces_shape(pockets: int):
    """A base plate with ``pockets`` rectangular pockets in a grid (5 faces each: 4 walls and
    a floor) and 6 faces of its own: 5·pockets + 6 faces, all planar (the top face has one
    inner wire per pocket)."""
    columns = int(math.ceil(math.sqrt(pockets)))
    rows = int(math.ceil(pockets / columns))
    plate = _box(0, 0, 0, 10 * columns + 5, 10 * rows + 5, 10)
    builder = BRep_Builder()
    tools = TopoDS_Compound()
    builder.MakeCompound(tools)
    for k in range(pockets):
        builder.Add(tools, _box(5 + 10 * (k % columns), 5 + 10 * (k // columns), 5, 6, 6, 10))
    return _cut(plate, tools)


def bench_faces(pockets: int) -> bytes:
    return write_step([(f"Plate with {pockets} pockets", bench_faces_shape(pockets))])


def bench_spread(plates: int, pockets: int = 20) -> bytes:
    """``plates`` copies (stacked 20 mm apart, each its own solid) of the plate with ``pockets``
    pockets: the same face count as one big plate, but no face with hundreds of holes."""
    builder = BRep_Builder()
    compound = TopoDS_Compound()
    builder.MakeCompound(compound)
    one = bench_faces_shape(pockets)
    for k in range(plates):
        t = gp_Trsf()
        t.SetTranslation(gp_Vec(0, 0, 20 * k))
        builder.Add(compound, BRepBuilderAPI_Transform(one, t, True).Shape())
    return write_step([(f"{plates} plates with {pockets} pockets", compound)])


# ---------------------------------------------------------------------------- the demo part
def pillow_block_shape():
    """The demo part "Pillow block" (docs/demo-parts.md): a base [0,90]×[0,40]×[0,15] with two
    mounting holes r = 5 along z about (12, 20) and (78, 20); on it a housing [25,65]×[0,40]×[15,45]
    with a bore r = 10 along y about x = 45, z = 32."""
    base = _box(0, 0, 0, 90, 40, 15)
    housing = _box(25, 0, 15, 40, 40, 30)
    body = _fuse(base, housing)
    holes = [_cylinder_z(12, 20, -5, 5, 30), _cylinder_z(78, 20, -5, 5, 30)]
    bore = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(45, -5, 32), gp_Dir(0, 1, 0)), 10, 50).Shape()
    from OCP.ShapeUpgrade import ShapeUpgrade_UnifySameDomain
    unify = ShapeUpgrade_UnifySameDomain(_cut(body, *holes, bore), True, True, True)
    unify.Build()
    return unify.Shape()


def pillow_block() -> bytes:
    return write_step([("Pillow block", pillow_block_shape())])


TEST_PARTS = {
    "block.step": block,
    "block-inch.step": block_inch,
    "block-metre.step": block_metre,
    "shaft.step": shaft,
    "bspline-cylinder.step": bspline_cylinder,
    "bspline-block.step": bspline_block,
    "plate.step": plate,
    "split-cylinder.step": split_cylinder,
    "unnamed-split-cylinder.step": unnamed_split_cylinder,
    "stepped-block.step": stepped_block,
    "block-with-split-bore.step": block_with_split_bore,
    "assembly.step": assembly,
    "wire-only.step": wire_only,
    "repeated-names.step": repeated_names,
    "sliver-surface-model.step": sliver_surface_model,
    "extruded-spline.step": extruded_spline,
    "revolved-spline.step": revolved_spline,
    "trimmed-sheet.step": trimmed_sheet,
}


# the benchmark's parts (scripts/bench.mjs --step): the as1-tu-203-like part and a series of
# planar parts of growing face count (5 faces per pocket + 6)
BENCH_PARTS = {
    "bench-bsplines-160.step": bench_mixed,
    "bench-faces-501.step": lambda: bench_faces(99),
    "bench-faces-1001.step": lambda: bench_faces(199),
    "bench-faces-2001.step": lambda: bench_faces(399),
    "bench-faces-4001.step": lambda: bench_faces(799),
    "bench-spread-2014.step": lambda: bench_spread(19),
    "bench-spread-4028.step": lambda: bench_spread(38),
}


def main(argv: list[str]) -> int:
    parts = TEST_PARTS
    if argv[:1] == ["--bench"]:
        parts, argv = BENCH_PARTS, argv[1:]
    if len(argv) != 1:
        print("usage: python -m step_import.samples [--bench] OUTDIR", file=sys.stderr)
        return 2
    from .quiet import claim_stdout
    claim_stdout()
    os.makedirs(argv[0], exist_ok=True)
    for name, make in parts.items():
        with open(os.path.join(argv[0], name), "wb") as f:
            f.write(make())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
