"""Faces that lie on one surface arrive as one face (step_import.merging): a cylinder written as two
halves, planes split where two boxes were fused. Face counts as written come from OpenCascade's own
plain reading of the same file; what they must become, and the areas, by hand."""
import math

import pytest

import occ_reference
from ontobrep_graph import CAD
from test_mapping import kinds, only_part
from step_import import samples

PI = math.pi


def test_a_cylinder_written_in_halves_is_one_cylindrical_face(converted):
    c = converted("split_cylinder")
    written = list(occ_reference.faces(occ_reference.read_shape(c.step)))
    assert len(written) == 6  # two half cylinders, four half discs: what the file says
    g = c.graph
    part = only_part(c)
    assert kinds(c, part) == {"CylindricalSurface": 1, "Plane": 2}
    [lateral] = [f for f in g.faces(part) if g.kind(f) == "CylindricalSurface"]
    assert g.number(g.surface(lateral), CAD.radius) == pytest.approx(20, abs=1e-6)
    # the whole lateral surface, meshed all round: 2π·20·50 (chords: within 0.1 %)
    assert g.area(lateral) == pytest.approx(2 * PI * 20 * 50, rel=1e-3)
    for disc in (f for f in g.faces(part) if g.kind(f) == "Plane"):
        assert g.area(disc) == pytest.approx(PI * 20 ** 2, rel=1e-3)
    # its triangles go all the way round the axis: points at every quarter of the turn
    angles = {int(math.degrees(math.atan2(p[1], p[0])) // 90) % 4 for t in g.triangles(lateral) for p in t}
    assert angles == {0, 1, 2, 3}
    assert c.result.parts[0].stats.merged_faces == 3
    # the report the GUI shows after an upload
    assert c.result.report == ["Cylinder in halves: 3 faces of the file lay on one surface with others and were joined "
                               "to them (a cylinder written in halves is one face): 3 faces"]


def test_the_report_says_which_free_form_faces_were_recognised(converted):
    # the B-spline cylinder: its lateral face and both discs written as B-splines (samples.py)
    c = converted("bspline_cylinder")
    assert c.result.report == ["B-spline cylinder: 3 faces written as free-form surfaces (3 B-splines) were recognised "
                               "as what they are: 2 planes, 1 cylinder"]


def test_a_block_written_in_b_splines_is_the_analytic_block(converted):
    """Every face of the block with hole and pocket as a B-spline (samples.bspline_block): the same
    faces as the analytic block, the bore of radius 10 inwards among them."""
    analytic, splines = converted("block"), converted("bspline_block")
    assert kinds(splines, only_part(splines)) == kinds(analytic, only_part(analytic)) == {"Plane": 11, "CylindricalSurface": 1}
    g = splines.graph
    [bore] = [f for f in g.faces(only_part(splines)) if g.kind(f) == "CylindricalSurface"]
    assert g.number(g.surface(bore), CAD.radius) == pytest.approx(10, abs=1e-4)
    assert g.forward(bore) is False
    assert splines.result.report == ["Block with hole and pocket: 12 faces written as free-form surfaces (12 B-splines) were "
                                     "recognised as what they are: 11 planes, 1 cylinder"]


def test_a_bore_written_in_halves_is_one_bore(converted):
    c = converted("block_with_split_bore")
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.GeomAbs import GeomAbs_SurfaceType
    written = [BRepAdaptor_Surface(f).GetType() for f in occ_reference.faces(occ_reference.read_shape(c.step))]
    assert written.count(GeomAbs_SurfaceType.GeomAbs_Cylinder) == 2  # the file's two halves
    g = c.graph
    part = only_part(c)
    assert kinds(c, part) == {"Plane": 6, "CylindricalSurface": 1}
    [bore] = [f for f in g.faces(part) if g.kind(f) == "CylindricalSurface"]
    assert g.forward(bore) is False  # inwards: a bore
    assert g.area(bore) == pytest.approx(2 * PI * 15 * 40, rel=1e-3)


def test_coplanar_faces_join_and_faces_across_a_real_edge_stay_apart(converted):
    c = converted("stepped_block")
    assert len(list(occ_reference.faces(occ_reference.read_shape(c.step)))) == 11
    g = c.graph
    part = only_part(c)
    assert kinds(c, part) == {"Plane": 8}
    areas = sorted(round(g.area(f), 6) for f in g.faces(part))
    # bottom 40×20, front and back L-shaped 20×10 + 20×20, the two tops 20×20, the ends 20×10 and 20×20, the riser 20×10
    assert areas == sorted([800.0, 600.0, 600.0, 400.0, 400.0, 200.0, 400.0, 200.0])
    assert c.result.parts[0].stats.merged_faces == 3


def test_sketches_extruded_and_revolved_along_b_splines_are_planes_and_cylinders(converted):
    """CAD systems write an extruded or turned sketch with a B-spline edge as a surface of extrusion or
    of revolution (OpenCascade's own reading of the files says so); imported, they are what they are:
    the extruded D profile's round side a cylinder r 20, the turned profile the Ø40 × 50 cylinder of
    the B-spline cylinder above (a cylinder r 20 about z and two planes 50 apart)."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.GeomAbs import GeomAbs_SurfaceType as T
    written = {m: sorted(str(BRepAdaptor_Surface(f).GetType()) for f in occ_reference.faces(occ_reference.read_shape(getattr(samples, m)())))
               for m in ("extruded_spline", "revolved_spline")}
    assert written["extruded_spline"] == sorted([str(T.GeomAbs_SurfaceOfExtrusion)] + [str(T.GeomAbs_Plane)] * 3)
    assert written["revolved_spline"] == sorted([str(T.GeomAbs_SurfaceOfRevolution)] * 2 + [str(T.GeomAbs_Plane)])
    extruded, turned = converted("extruded_spline"), converted("revolved_spline")
    assert kinds(extruded, only_part(extruded)) == {"Plane": 3, "CylindricalSurface": 1}
    assert kinds(turned, only_part(turned)) == {"Plane": 2, "CylindricalSurface": 1}
    for c in (extruded, turned):
        g = c.graph
        [side] = [f for f in g.faces(only_part(c)) if g.kind(f) == "CylindricalSurface"]
        assert g.number(g.surface(side), CAD.radius) == pytest.approx(20, abs=1e-4)
        axis = g.vec(g.one(g.surface(side), CAD.directionZ))
        assert abs(axis[2]) == pytest.approx(1, abs=1e-9)
    assert "Extruded spline profile: 1 face written as free-form surface (1 surface of extrusion) was recognised as what it is: " \
           "1 cylinder" in extruded.result.report
    assert turned.result.report == ["Revolved spline profile: 2 faces written as free-form surfaces (2 surfaces of revolution) "
                                    "were recognised as what they are: 1 cylinder, 1 plane"]
    discs = sorted(round(g.vec(g.one(g.surface(f), CAD.position))[2], 6) for g in [turned.graph]
                   for f in g.faces(only_part(turned)) if g.kind(f) == "Plane")
    assert discs == [0, 50]


def test_a_sheet_trimmed_to_where_it_is_flat_is_a_plane_and_the_whole_sheet_is_not(converted):
    """samples.trimmed_sheet: a B-spline sheet that bulges 2 mm only in its corner x, y > 25.7, trimmed
    to the triangle x + y ≤ 30. OpenCascade's recognition checks the sheet or its parameter box and
    finds nothing; the face's own points (its mesh's nodes and the grid points inside its boundary)
    lie in z = 0: a plane, normal ±z, area 30 · 30 / 2 by hand (OpenCascade's BRepGProp says the same).
    The whole sheet, bulge and all, stays free-form."""
    c = converted("trimmed_sheet")
    g = c.graph
    [face] = g.faces(only_part(c))
    assert g.kind(face) == "Plane"
    normal = g.vec(g.one(g.surface(face), CAD.directionNormal))
    assert abs(normal[2]) == pytest.approx(1, abs=1e-9)
    assert g.vec(g.one(g.surface(face), CAD.position))[2] == pytest.approx(0, abs=1e-4)
    [written] = occ_reference.faces(occ_reference.read_shape(c.step))
    assert occ_reference.face_area(written) == pytest.approx(450, rel=1e-6)
    assert g.area(face) == pytest.approx(450, rel=1e-6)
    assert c.result.report == ["Trimmed sheet: 1 face written as free-form surface (1 B-spline) was recognised as what it "
                               "is: 1 plane"]
    whole = converted("bulged_sheet")
    [sheet] = whole.graph.faces(only_part(whole))
    assert whole.graph.kind(sheet) == "FreeformSurface" and whole.result.report == []


def test_a_shell_trimmed_to_where_it_is_round_is_a_cylinder_and_the_whole_shell_is_not(converted):
    """samples.trimmed_shell: a quarter cylinder r 20 about z (0–90°, z ∈ [0,50]) as a B-spline whose
    corner near (0, 20, 50) bulges 2 mm, trimmed to y + z ≤ 60. OpenCascade finds no cylinder on the
    sheet or its parameter box; the face's own points lie on the cylinder r 20 about the z axis. Its
    area by hand: r ∫ min(50, 60 − r sin θ) dθ over [0, π/2] = 20 (25π − 20 cos 30° + 10 (π/2 − π/6)),
    which OpenCascade's BRepGProp gives too. The whole shell, bulge and all, stays free-form."""
    c = converted("trimmed_shell")
    g = c.graph
    [face] = g.faces(only_part(c))
    assert g.kind(face) == "CylindricalSurface"
    surface = g.surface(face)
    assert g.number(surface, CAD.radius) == pytest.approx(20, abs=1e-4)
    axis, position = g.vec(g.one(surface, CAD.directionZ)), g.vec(g.one(surface, CAD.position))
    assert abs(axis[2]) == pytest.approx(1, abs=1e-9)
    assert math.hypot(position[0], position[1]) == pytest.approx(0, abs=1e-4)
    by_hand = 20 * (25 * PI - 20 * math.cos(PI / 6) + 10 * (PI / 2 - PI / 6))
    [written] = occ_reference.faces(occ_reference.read_shape(c.step))
    assert occ_reference.face_area(written) == pytest.approx(by_hand, rel=1e-6)
    assert g.area(face) == pytest.approx(by_hand, rel=1e-3)
    whole = converted("bulged_shell")
    [shell] = whole.graph.faces(only_part(whole))
    assert whole.graph.kind(shell) == "FreeformSurface" and whole.result.report == []
