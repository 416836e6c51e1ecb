"""Every face meshed (step_import.ontobrep.PartWriter.mesh_faces_left_empty): a face that
OpenCascade's mesher leaves without triangles is meshed again on its own, and the part's mesh is
checked for being closed. The reproducer is OpenCascade's own: BRepMesh (with the Delabella
triangulator the import uses) leaves the round side of an extruded B-spline profile
(samples.extruded_spline) without triangles. Expected values: the solid's volume from
OpenCascade's B-rep (BRepGProp) and by hand, the mesh's volume by the test's own divergence
theorem over the written triangles."""
import math

import pytest

import occ_reference
from step_import import convert, ontobrep, samples
from ontobrep_graph import OntoBrep, cross, dot

PI = math.pi
# samples.extruded_spline_shape by hand: a half disc r 20 extruded 50 mm
EXTRUDED_VOLUME = PI * 20 ** 2 / 2 * 50
# samples.shaft_shape: shaft r 15 × 60, frustum r 15 → 10 over 15, bore r 6 through all 75
SHAFT_VOLUME = PI * 15 ** 2 * 60 + PI * 15 * (15 ** 2 + 15 * 10 + 10 ** 2) / 3 - PI * 6 ** 2 * 75


def mesh_volume(g, part) -> float:
    return sum(dot(a, cross(b, c)) for f in g.faces(part) for a, b, c in g.triangles(f)) / 6


def round_side(g, part):
    [side] = [f for f in g.faces(part) if g.kind(f) == "CylindricalSurface"]
    return side, str(side).rsplit("#", 1)[1]


def test_the_volumes_by_hand_are_opencascades():
    assert occ_reference.volume(occ_reference.read_shape(samples.extruded_spline())) == pytest.approx(EXTRUDED_VOLUME, rel=1e-6)
    assert occ_reference.volume(occ_reference.read_shape(samples.shaft())) == pytest.approx(SHAFT_VOLUME, rel=1e-6)


def test_a_face_the_mesher_leaves_empty_is_meshed_again_and_the_mesh_is_closed(converted):
    c = converted("extruded_spline")
    g = c.graph
    [part] = g.parts()
    side, local = round_side(g, part)
    [stats] = [p.stats for p in c.result.parts]
    assert stats.remeshed == [local] and stats.untriangulated == [] and stats.open_edges == 0
    assert f"Extruded spline profile: OpenCascade's mesher left 1 face without triangles; meshed again on its own: {local}" \
        in c.result.report
    assert not any("could not be triangulated" in w for w in c.result.warnings)
    # the half cylinder's area by hand, π·20·50 (chords: a little less), and the closed mesh's volume
    assert g.area(side) == pytest.approx(PI * 20 * 50, rel=1e-3)
    assert mesh_volume(g, part) == pytest.approx(EXTRUDED_VOLUME, rel=1e-2)


def test_without_the_retry_the_face_stays_empty_and_the_report_says_the_mesh_is_open(monkeypatch):
    monkeypatch.setattr(ontobrep, "retry_parameters", lambda linear, angular, parallel: [])
    result = convert(samples.extruded_spline())
    g = OntoBrep(result.turtle)
    [part] = g.parts()
    side, local = round_side(g, part)
    assert g.triangles(side) == []
    [stats] = [p.stats for p in result.parts]
    assert stats.untriangulated == [local] and stats.open_edges > 0
    assert (f"Extruded spline profile: the triangle mesh is open along {stats.open_edges} triangle sides ({local} without "
            f"triangles): the collision checks see gaps there, and the volume (so the mass) is approximate") in result.report
    assert any(local in w and "could not be triangulated" in w for w in result.warnings)
    # the gap shows in the volume: more than 1 % of it is missing
    assert abs(mesh_volume(g, part) - EXTRUDED_VOLUME) > 0.01 * EXTRUDED_VOLUME


def test_a_part_meshed_at_once_reports_nothing_and_its_mesh_is_closed(converted):
    """The shaft's cone, bore and annuli; and a turned part whose top disc meets the axis in a pole
    (its triangles there have a side of no length, which closes nothing and opens nothing)."""
    c = converted("shaft")
    [stats] = [p.stats for p in c.result.parts]
    assert stats.remeshed == [] and stats.open_edges == 0 and c.result.report == []
    assert mesh_volume(c.graph, c.graph.parts()[0]) == pytest.approx(SHAFT_VOLUME, rel=1e-2)
    turned = converted("revolved_spline")
    assert [p.stats.open_edges for p in turned.result.parts] == [0]
    assert mesh_volume(turned.graph, turned.graph.parts()[0]) == pytest.approx(PI * 20 ** 2 * 50, rel=1e-2)
