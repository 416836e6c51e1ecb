"""Every face meshed (step_import.ontobrep.PartWriter.mesh_faces_left_empty): a face that
OpenCascade's mesher leaves without triangles is meshed again on its own, and the part's mesh is
checked for being closed. OpenCascade 8.0's mesher meshed every cone, sphere and B-spline the
tests could make, so the failure is imitated: the first meshing runs as always and then loses the
triangles of the cone, as BRepMesh leaves a face it fails on (no triangulation). Expected values:
the solid's volume from OpenCascade's B-rep (BRepGProp) and by hand, the mesh's volume by the
test's own divergence theorem over the written triangles."""
import math

import pytest

import occ_reference
from step_import import convert, ontobrep, samples
from ontobrep_graph import OntoBrep, cross, dot
from test_mapping import only_part

from OCP.BRep import BRep_Builder
from OCP.BRepAdaptor import BRepAdaptor_Surface
from OCP.GeomAbs import GeomAbs_SurfaceType
from OCP.TopAbs import TopAbs_ShapeEnum

PI = math.pi
# samples.shaft_shape, by hand: shaft r 15 × 60, frustum r 15 → 10 over 15, bore r 6 through all 75
SHAFT_VOLUME = PI * 15 ** 2 * 60 + PI * 15 * (15 ** 2 + 15 * 10 + 10 ** 2) / 3 - PI * 6 ** 2 * 75


@pytest.fixture
def mesher_loses_the_cone(monkeypatch):
    """BRepMesh as always, except that a batch of faces (a compound) comes back with its conical
    faces untriangulated; a face meshed on its own (the retry) is left alone."""
    real = ontobrep.BRepMesh_IncrementalMesh

    def meshing(shape, parameters):
        result = real(shape, parameters)
        if shape.ShapeType() == TopAbs_ShapeEnum.TopAbs_COMPOUND:
            for face in occ_reference.faces(shape):
                if BRepAdaptor_Surface(face).GetType() == GeomAbs_SurfaceType.GeomAbs_Cone:
                    BRep_Builder().UpdateFace(face, None)
        return result

    monkeypatch.setattr(ontobrep, "BRepMesh_IncrementalMesh", meshing)


def mesh_volume(g, part) -> float:
    return sum(dot(a, cross(b, c)) for f in g.faces(part) for a, b, c in g.triangles(f)) / 6


def cone_face(g, part):
    [cone] = [f for f in g.faces(part) if g.kind(f) == "ConicalSurface"]
    return cone


def test_the_shafts_volume_by_hand_is_opencascades():
    assert occ_reference.volume(occ_reference.read_shape(samples.shaft())) == pytest.approx(SHAFT_VOLUME, rel=1e-6)


def test_a_face_the_mesher_left_empty_is_meshed_again_and_the_mesh_is_closed(mesher_loses_the_cone):
    step = samples.shaft()
    result = convert(step)
    g = OntoBrep(result.turtle)
    [part] = g.parts()
    cone = cone_face(g, part)
    local = str(cone).rsplit("#", 1)[1]
    assert g.triangles(cone), "the cone has triangles again"
    [stats] = [p.stats for p in result.parts]
    assert stats.remeshed == [local] and stats.untriangulated == [] and stats.open_edges == 0
    assert result.report == [f"Shaft with bore and cone: OpenCascade's mesher left 1 face without triangles; "
                             f"meshed again on its own: {local}"]
    assert not any("could not be triangulated" in w for w in result.warnings)
    # closed: the mesh encloses the solid's volume (chords of the circles: a little less)
    solid = occ_reference.volume(occ_reference.read_shape(step))
    assert mesh_volume(g, part) == pytest.approx(solid, rel=1e-2)
    # the frustum's lateral area by hand, π (R + r) s with the slant s = √(5² + 15²)
    assert g.area(cone) == pytest.approx(PI * (15 + 10) * math.hypot(5, 15), rel=1e-3)


def test_without_the_retry_the_face_stays_empty_and_the_report_says_the_mesh_is_open(mesher_loses_the_cone, monkeypatch):
    monkeypatch.setattr(ontobrep, "retry_parameters", lambda linear, angular, parallel: [])
    step = samples.shaft()
    result = convert(step)
    g = OntoBrep(result.turtle)
    [part] = g.parts()
    cone = cone_face(g, part)
    local = str(cone).rsplit("#", 1)[1]
    assert g.triangles(cone) == []
    [stats] = [p.stats for p in result.parts]
    assert stats.untriangulated == [local] and stats.open_edges > 0
    [line] = result.report
    assert line.startswith(f"Shaft with bore and cone: the triangle mesh is open along {stats.open_edges} triangle sides "
                           f"({local} without triangles)")
    assert any(local in w and "could not be triangulated" in w for w in result.warnings)
    # the gap shows in the volume: the frustum's missing side takes more than 1 % with it
    assert abs(mesh_volume(g, part) - SHAFT_VOLUME) > 0.01 * SHAFT_VOLUME


def test_a_part_meshed_at_once_reports_nothing(converted):
    c = converted("shaft")
    [stats] = [p.stats for p in c.result.parts]
    assert stats.remeshed == [] and stats.open_edges == 0 and c.result.report == []
    assert mesh_volume(c.graph, only_part(c)) == pytest.approx(SHAFT_VOLUME, rel=1e-2)
