package local.kb.grasp.poses;

/**
 * The part as the planner sees it: its closed triangle mesh with a bounding-volume hierarchy,
 * standing upright (+z up) with its lowest point on the table (DESIGN.md "Grasp modes and poses").
 */
final class PartModel {
    final String iri;
    final TriangleMesh mesh;
    /** z of the table plane in the part's frame: the part's lowest point. */
    final double tableZ;
    final double[] centreOfMass;
    /** Half the diagonal of the part's bounding box: the scale of the centre-of-mass term. */
    final double halfDiagonal;
    /** A point inside the part: the witness that a link does not enclose the part. */
    final double[] innerPoint;

    PartModel(String iri, double[] triangles) {
        if (triangles.length == 0) {
            throw new PlanningException("object " + iri + " has no triangulated shape");
        }
        this.iri = iri;
        this.mesh = new TriangleMesh(triangles);
        double[] b = mesh.bounds();
        this.tableZ = b[2];
        this.centreOfMass = mesh.centreOfMass();
        this.halfDiagonal = Math.max(1e-9, Vec.norm(Vec.sub(Vec.of(b[3], b[4], b[5]), Vec.of(b[0], b[1], b[2]))) / 2);
        this.innerPoint = mesh.innerPoint(1e-3);
    }
}
