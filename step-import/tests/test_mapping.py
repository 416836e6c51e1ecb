"""The mapping of STEP files the tests make with OpenCascade (step_import.samples) to OntoBREP,
checked against numbers computed by hand from the samples' geometry and against OpenCascade's
own reading of the same files (plain STEPControl_Reader, BRepGProp areas, the solid classifier)."""
import math
from collections import Counter

import pytest
from rdflib import RDF, URIRef

import occ_reference
from ontobrep_graph import CAD, SMEROBOTICS, SWDL, centroid, dot, norm, sub, triangle_normal, unit

PI = math.pi
SINGLE_SOLIDS = ["block", "shaft", "bspline_cylinder", "plate"]


def only_part(c):
    parts = c.graph.parts()
    assert len(parts) == 1
    return parts[0]


def kinds(c, part):
    return Counter(c.graph.kind(f) for f in c.graph.faces(part))


def test_block_faces_by_type_and_the_bore_inwards(converted):
    c = converted("block")
    g = c.graph
    part = only_part(c)
    assert g.label(part) == "Block with hole and pocket"
    assert kinds(c, part) == {"Plane": 11, "CylindricalSurface": 1}
    [bore] = [f for f in g.faces(part) if g.kind(f) == "CylindricalSurface"]
    assert g.number(g.surface(bore), CAD.radius) == pytest.approx(10, abs=1e-9)
    assert g.forward(bore) is False  # outward normal towards the axis: a bore (CylindricalFaceInwards)


def test_block_topology_is_shared(converted):
    """V = 8 (box) + 2 (bore circles) + 8 (pocket), E = 12 + 3 (two circles, the seam) + 12, 15 wires
    (top 3, bottom 2, the other ten faces 1): Euler-Poincaré V − E + F − inner loops = 2(shells − genus) = 0."""
    g = only_graph = converted("block").graph
    assert len(set(g.g.subjects(RDF.type, CAD.Vertex))) == 18
    assert len(set(g.g.subjects(RDF.type, CAD.Edge))) == 27
    assert len(set(g.g.subjects(RDF.type, CAD.Wire))) == 15
    faces_of_edge = Counter()
    for face in g.faces(only_part(converted("block"))):
        for edge in {e for w in g.wires(face) for e in g.edges(w)}:
            faces_of_edge[edge] += 1
    # every edge bounds two faces, except the bore's seam, which bounds the bore on both sides
    assert sorted(faces_of_edge.values()) == [1] + [2] * 26
    for edge in g.g.subjects(RDF.type, CAD.Edge):
        curve = g.one(edge, CAD.representedBy)
        expected = 1 if g.type_of(curve) == CAD.Circle else 2  # a full circle closes on its one vertex
        assert len(g.all(edge, CAD.boundedBy)) == expected, edge
    wires_per_face = sorted(len(g.wires(f)) for f in g.faces(only_part(converted("block"))))
    assert wires_per_face == [1] * 10 + [2, 3]
    for face in g.faces(only_part(converted("block"))):
        outer = g.one(face, CAD.outerWire)
        assert outer in g.wires(face)


@pytest.mark.parametrize("maker", SINGLE_SOLIDS)
def test_outward_normals_point_out_of_the_material(converted, maker):
    """Every triangle winds along the face's outward normal (docs/design.md's rule from the surface and
    cad:hasForwardOrientation), and that normal leaves the solid: just outside the face is outside
    the solid, just inside is inside (OpenCascade's classifier on the file read independently)."""
    c = converted(maker)
    g = c.graph
    solid = occ_reference.read_shape(c.step)
    for face in g.faces(only_part(c)):
        triangles = g.triangles(face)
        assert triangles, face
        for t in triangles:
            n = triangle_normal(t)
            assert dot(unit(n), g.outward_normal(face, centroid(t))) > 0.99, face
        biggest = max(triangles, key=lambda t: norm(triangle_normal(t)))
        p, n = centroid(biggest), unit(triangle_normal(biggest))
        eps = 0.05
        assert occ_reference.state(solid, tuple(p[i] + eps * n[i] for i in range(3))) == "out", face
        assert occ_reference.state(solid, tuple(p[i] - eps * n[i] for i in range(3))) == "in", face


def _match_areas(ours, reference, tolerance=1e-3):
    ours, reference = sorted(ours), sorted(reference)
    assert len(ours) == len(reference)
    for a, b in zip(ours, reference):
        assert a == pytest.approx(b, rel=tolerance)


EXACT_AREAS = {
    "block": {"Plane": [2400 - 100 * PI, 2400 - 100 * PI - 360, 1200, 1200, 1800, 1800, 360, 360, 360, 225, 225],
              "CylindricalSurface": [600 * PI]},
    "shaft": {"Plane": [189 * PI, 64 * PI], "CylindricalSurface": [1800 * PI, 900 * PI],
              "ConicalSurface": [25 * PI * math.sqrt(250)]},
    "bspline_cylinder": {"Plane": [400 * PI, 400 * PI], "CylindricalSurface": [2000 * PI]},
    "plate": {"Plane": [6000 - 190 * PI] * 2 + [800, 800, 480, 480],
              "CylindricalSurface": [2 * PI * r * 8 for r in (4, 5, 6, 7, 8)]},
}


@pytest.mark.parametrize("maker", SINGLE_SOLIDS)
def test_areas_by_hand_and_by_brepgprop(converted, maker):
    """Triangulated face areas (what kbf:faceArea computes) within 0.1 % of the exact areas by hand,
    and the planar ones within 0.1 % of OpenCascade's BRepGProp areas of the file's faces."""
    c = converted(maker)
    g = c.graph
    part = only_part(c)
    by_kind = {}
    for face in g.faces(part):
        by_kind.setdefault(g.kind(face), []).append(g.area(face))
    assert set(by_kind) == set(EXACT_AREAS[maker])
    for kind, areas in EXACT_AREAS[maker].items():
        _match_areas(by_kind[kind], areas)
    shape = occ_reference.read_shape(c.step)
    from OCP.GeomAbs import GeomAbs_SurfaceType
    reference = [a for t, a in occ_reference.planar_areas(shape) if t == GeomAbs_SurfaceType.GeomAbs_Plane]
    if maker == "bspline_cylinder":  # every face is a B-spline there: its planes are the two discs
        reference = sorted(a for _, a in occ_reference.planar_areas(shape))[:2]
    _match_areas(by_kind["Plane"], reference)


def test_shaft_cylinders_cone_and_orientation(converted):
    c = converted("shaft")
    g = c.graph
    part = only_part(c)
    assert kinds(c, part) == {"Plane": 2, "CylindricalSurface": 2, "ConicalSurface": 1}
    cylinders = {round(g.number(g.surface(f), CAD.radius), 9): g.forward(f)
                 for f in g.faces(part) if g.kind(f) == "CylindricalSurface"}
    assert cylinders == {15.0: True, 6.0: False}  # the shaft outwards, the bore inwards
    [cone] = [g.surface(f) for f in g.faces(part) if g.kind(f) == "ConicalSurface"]
    # from r = 15 at z = 60 to r = 10 at z = 75: the apex is where r = 0, at z = 60 + 15 * 15 / 5 = 105
    semi = g.number(cone, CAD.semiAngle)
    assert abs(semi) == pytest.approx(math.atan(5 / 15), abs=1e-9)
    p, z = g.vec(g.one(cone, CAD.position)), unit(g.vec(g.one(cone, CAD.directionZ)))
    r = g.number(cone, CAD.radius)
    apex = tuple(p[i] - z[i] * r / math.tan(semi) for i in range(3))
    assert apex == pytest.approx((0, 0, 105), abs=1e-6)


def test_bspline_faces_are_recognised_as_cylinder_and_planes(converted):
    c = converted("bspline_cylinder")
    g = c.graph
    part = only_part(c)
    assert "B_SPLINE_SURFACE" in c.step.decode() and "CYLINDRICAL_SURFACE" not in c.step.decode()
    assert kinds(c, part) == {"Plane": 2, "CylindricalSurface": 1}
    assert c.result.parts[0].stats.recognised == 3
    [side] = [f for f in g.faces(part) if g.kind(f) == "CylindricalSurface"]
    s = g.surface(side)
    assert g.number(s, CAD.radius) == pytest.approx(20, abs=1e-4)
    assert g.forward(side) is True
    axis = unit(g.vec(g.one(s, CAD.directionZ)))
    assert abs(axis[2]) == pytest.approx(1, abs=1e-6)
    p = g.vec(g.one(s, CAD.position))
    assert (p[0], p[1]) == pytest.approx((0, 0), abs=1e-4)
    planes = sorted(g.vec(g.one(g.surface(f), CAD.position))[2] for f in g.faces(part) if g.kind(f) == "Plane")
    assert planes == pytest.approx([0, 50], abs=1e-4)


def test_plate_face_with_five_holes(converted):
    c = converted("plate")
    g = c.graph
    part = only_part(c)
    big = [f for f in g.faces(part) if g.kind(f) == "Plane" and len(g.wires(f)) > 1]
    assert len(big) == 2
    for face in big:
        wires = g.wires(face)
        assert len(wires) == 6
        outer = g.one(face, CAD.outerWire)
        assert {g.type_of(g.one(e, CAD.representedBy)) for e in g.edges(outer)} == {CAD.Line}
        radii = sorted(g.number(g.one(g.edges(w)[0], CAD.representedBy), CAD.radius) for w in wires if w != outer)
        assert radii == pytest.approx([4, 5, 6, 7, 8], abs=1e-9)
    holes = {round(g.number(g.surface(f), CAD.radius), 9): g.forward(f) for f in g.faces(part) if g.kind(f) == "CylindricalSurface"}
    assert holes == {4.0: False, 5.0: False, 6.0: False, 7.0: False, 8.0: False}


def _geometry(c):
    """Unit-independent summary: surface kinds with rounded areas, radii, the vertices' bounding box."""
    g = c.graph
    part = only_part(c)
    areas = sorted((g.kind(f), round(g.area(f), 3)) for f in g.faces(part))
    radii = sorted(round(float(r), 6) for r in g.g.objects(None, CAD.radius))
    points = [g.vec(g.one(v, CAD.representedBy)) for v in g.g.subjects(RDF.type, CAD.Vertex)]
    box = [round(min(p[i] for p in points), 6) for i in range(3)] + [round(max(p[i] for p in points), 6) for i in range(3)]
    return areas, radii, box


def test_inches_and_metres_come_out_in_millimetres(converted):
    inch, metre, mm = converted("block_inch"), converted("block_metre"), converted("block")
    assert "INCH" in inch.step.decode() and "2.362204724409" in inch.step.decode()  # 60 mm in inches
    assert "SI_UNIT($,.METRE.)" in metre.step.decode() or "SI_UNIT(*,$,.METRE.)" in metre.step.decode()
    assert "6.E-02" in metre.step.decode()
    expected = _geometry(mm)
    assert expected[2] == [0, 0, 0, 60, 40, 30]
    assert 10.0 in expected[1]
    for other in (inch, metre):
        areas, radii, box = _geometry(other)
        assert box == expected[2]
        assert radii == pytest.approx(expected[1], abs=1e-6)
        assert [k for k, _ in areas] == [k for k, _ in expected[0]]
        assert [a for _, a in areas] == pytest.approx([a for _, a in expected[0]], rel=1e-6)


def test_assembly_one_part_per_distinct_solid_and_a_placement_per_occurrence(converted):
    c = converted("assembly")
    g = c.graph
    parts = {g.label(p): p for p in g.parts()}
    assert set(parts) == {"Base", "Pin"}
    assert Counter(g.kind(f) for f in g.faces(parts["Pin"])) == {"Plane": 2, "CylindricalSurface": 1}
    [assembly] = list(g.g.subjects(RDF.type, SMEROBOTICS.Assembly))
    assert g.label(assembly) == "Fixture"
    placements = {}
    for occurrence in g.all(assembly, SMEROBOTICS.hasOccurrence):
        part = g.one(occurrence, SMEROBOTICS.occurrenceOf)
        t = g.one(occurrence, SWDL.transformation)
        m = [[g.number(t, CAD[f"a{r}{k}"]) for k in range(1, 5)] for r in range(1, 5)]
        placements.setdefault(g.label(part), []).append(m)
    identity = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    flat = lambda m: [x for row in m for x in row]  # noqa: E731
    assert [flat(m) for m in placements["Base"]] == [flat(identity)]
    pins = sorted(placements["Pin"], key=lambda m: m[0][3])
    assert flat(pins[0]) == pytest.approx([1, 0, 0, 20, 0, 1, 0, 25, 0, 0, 1, 10, 0, 0, 0, 1], abs=1e-9)
    # turned 90° about z: x -> y, y -> -x
    assert flat(pins[1]) == pytest.approx([0, -1, 0, 80, 1, 0, 0, 25, 0, 0, 1, 10, 0, 0, 0, 1], abs=1e-9)
    # the pin is written once, in its own frame: its disc faces at z = 0 and z = 20
    planes = sorted(g.vec(g.one(g.surface(f), CAD.position))[2] for f in g.faces(parts["Pin"]) if g.kind(f) == "Plane")
    assert planes == pytest.approx([0, 20], abs=1e-9)


def test_repeated_product_names_are_indexed(converted):
    c = converted("repeated_names")
    assert sorted(c.graph.label(p) for p in c.graph.parts()) == ["Bolt 1", "Bolt 2", "Nut"]


def test_a_face_opencascade_cannot_triangulate_is_named_and_the_rest_imported(converted):
    c = converted("sliver_surface_model")
    g = c.graph
    part = only_part(c)
    faces = g.faces(part)
    assert len(faces) == 7
    untriangulated = [f for f in faces if not g.triangles(f)]
    assert len(untriangulated) == 1
    local = str(untriangulated[0]).rsplit("#", 1)[1]
    assert any(local in w and "could not be triangulated" in w for w in c.result.warnings)
    assert f"# warning: {local} of part" in c.result.turtle
    assert sorted(round(g.area(f), 6) for f in faces if g.triangles(f)) == [100.0] * 6


def test_every_individual_has_one_type_and_no_reference_dangles(converted):
    """What ontologies/ files must satisfy (kb-plugin's OntologyFilesTest), for every sample."""
    for maker in SINGLE_SOLIDS + ["assembly", "repeated_names", "sliver_surface_model"]:
        g = converted(maker).graph.g
        subjects = set(g.subjects())
        for s in subjects:
            assert len(list(g.objects(s, RDF.type))) == 1, s
        for s, p, o in g:
            if isinstance(o, URIRef) and p != RDF.type and str(p).startswith(("http://kb.local/rest/kb/cad.owl#",
                                                                               "http://kb.local/rest/kb/smerobotics.owl#",
                                                                               "http://kb.local/rest/kb/swdl.owl#")):
                assert o in subjects, (s, p, o)


def test_the_benchmark_part_has_160_faces_70_of_them_bsplines():
    """What docs/benchmarks.md says of the as1-tu-203-like part, from the STEP text and the import."""
    from step_import import convert, samples
    step = samples.bench_mixed()
    text = step.decode()
    assert text.count("ADVANCED_FACE(") == 160
    assert text.count("B_SPLINE_SURFACE_WITH_KNOTS(") == 70
    result = convert(step)
    assert sum(p.stats.faces for p in result.parts) == 160
    assert sum(p.stats.recognised for p in result.parts) == 70  # every B-spline there is a plane or a cylinder
