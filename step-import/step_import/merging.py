"""Faces that lie on one surface become one face, as the part's designer drew them.

Most exporters write a full cylinder as two 180° faces and many split a plane where a sketch
had a line; a condition, a noGrasp mark or a grasp pose then holds half of what the operator
sees as one face. OpenCascade's ``ShapeUpgrade_UnifySameDomain`` joins faces that share an edge
and lie on the same surface (same plane, same cylinder axis and radius, …), and the edges that
then lie on one curve. It never joins across a real edge: faces on different surfaces, or on
the same plane across a crease, stay apart. The same file gives the same faces in the same
order: face numbers stay stable.
"""
from __future__ import annotations

from dataclasses import dataclass

from OCP.ShapeUpgrade import ShapeUpgrade_UnifySameDomain
from OCP.TopAbs import TopAbs_ShapeEnum
from OCP.TopoDS import TopoDS_Shape

from .ontobrep import shape_map

S = TopAbs_ShapeEnum
# how far (mm) two surfaces may lie apart and still be one: the analytic recognition's 1e-4 mm
LINEAR_TOLERANCE = 1e-4
ANGULAR_TOLERANCE = 1e-6  # radians


@dataclass
class Merged:
    shape: TopoDS_Shape
    faces_before: int
    faces_after: int
    error: str | None = None  # why the shape was kept as it was read

    @property
    def merged(self) -> int:
        """How many faces disappeared into others."""
        return self.faces_before - self.faces_after


def merge_faces(shape: TopoDS_Shape) -> Merged:
    """The shape with every group of faces on one surface joined; on a failure of OpenCascade the
    shape as it was, with the reason (the part is still imported, face by face)."""
    before = shape_map(shape, S.TopAbs_FACE).Size()
    try:
        unify = ShapeUpgrade_UnifySameDomain(shape, True, True, False)
        unify.SetLinearTolerance(LINEAR_TOLERANCE)
        unify.SetAngularTolerance(ANGULAR_TOLERANCE)
        unify.AllowInternalEdges(False)
        unify.Build()
        merged = unify.Shape()
    except Exception as e:  # noqa: BLE001 - OpenCascade raises its own Standard_Failure kinds
        return Merged(shape, before, before, f"{type(e).__name__}: {e}")
    if merged.IsNull():
        return Merged(shape, before, before, "OpenCascade returned no shape")
    return Merged(merged, before, shape_map(merged, S.TopAbs_FACE).Size())
