package local.kb.grasp.poses;

import java.util.List;

/**
 * The part as the planner sees it: its closed triangle mesh with a bounding-volume hierarchy,
 * resting on the table in one placement (docs/design.md "Placement, physical facts and the arm"),
 * and its mass. Everything stays in the part's own frame; the placement only says which way is
 * up there and where the table plane lies.
 */
final class PartModel {
    /** Standard gravity, m/s². */
    static final double G = 9.81;

    final String iri;
    final TriangleMesh mesh;
    /** Maps the part's frame into the table's (rotation only matters here): the identity as drawn. */
    final Rigid toTable;
    /** The table's +z in the part's frame (unit): (0, 0, 1) for a part standing as drawn. */
    final double[] up;
    /** Height of the table plane along {@link #up}: the part's lowest point. */
    final double tableLevel;
    final double[] centreOfMass;
    /** Half the diagonal of the part's bounding box: the scale of the centre-of-mass term. */
    final double halfDiagonal;
    /** A point inside the part: the witness that a link does not enclose the part. */
    final double[] innerPoint;
    /** kg; NaN when not known (then no weight check). */
    final double mass;
    /** Per face of the part, in {@link #faces} order, its first triangle in {@link #mesh}; one more entry: the count. */
    private final int[] faceStart;
    private final List<String> faces;

    /** A part standing as drawn, of unknown mass, with no face boundaries: for the geometry tests. */
    PartModel(String iri, double[] triangles) {
        this(iri, triangles, null, Double.NaN, Double.NaN, List.of(), new int[] {0});
    }

    /**
     * @param toTable   maps the part's frame into the table's (table plane z = 0, +z up); null: as drawn
     * @param massKg    the part's mass as the knowledge base states it; NaN: from the volume and density
     * @param density   kg/m³ for the mass from the mesh's volume; NaN: mass unknown
     * @param faces     face IRIs in the order their triangles follow each other in {@code triangles}
     * @param faceStart the first triangle of each face, and the total count at the end
     */
    PartModel(String iri, double[] triangles, Rigid toTable, double massKg, double density, List<String> faces, int[] faceStart) {
        if (triangles.length == 0) {
            throw new PlanningException("object " + iri + " has no triangulated shape");
        }
        this.iri = iri;
        this.mesh = new TriangleMesh(triangles);
        this.toTable = toTable == null ? Rigid.IDENTITY : toTable;
        // the table's +z in the part's frame: the third row of the placement's rotation
        this.up = toTable == null ? Vec.of(0, 0, 1) : Vec.unit(Vec.of(toTable.get(2, 0), toTable.get(2, 1), toTable.get(2, 2)));
        double lowest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < triangles.length; i += 3) {
            lowest = Math.min(lowest, triangles[i] * up[0] + triangles[i + 1] * up[1] + triangles[i + 2] * up[2]);
        }
        this.tableLevel = lowest;
        double[] b = mesh.bounds();
        this.centreOfMass = mesh.centreOfMass();
        this.halfDiagonal = Math.max(1e-9, Vec.norm(Vec.sub(Vec.of(b[3], b[4], b[5]), Vec.of(b[0], b[1], b[2]))) / 2);
        this.innerPoint = mesh.innerPoint(1e-3);
        // mm³ to m³
        this.mass = !Double.isNaN(massKg) ? massKg : Math.abs(mesh.volume()) * 1e-9 * density;
        this.faces = List.copyOf(faces);
        this.faceStart = faceStart.clone();
    }

    /**
     * The part's resting frame (docs/design.md {@code grasp:pickLocation}): the table's axes, the origin
     * on the table under the centre of mass; this maps the part's frame into it. The pick location
     * then places that frame in the table's.
     */
    Rigid restingFrame() {
        double[] r = toTable.entries();
        Rigid onTable = Rigid.of(new double[] {r[0], r[1], r[2], 0, r[4], r[5], r[6], 0, r[8], r[9], r[10], -tableLevel, 0, 0, 0, 1});
        double[] c = onTable.point(centreOfMass);
        return onTable.translated(new double[] {-c[0], -c[1], 0});
    }

    /** A direction of the table's frame in the part's frame. */
    double[] fromTable(double[] direction) {
        return Vec.unit(toTable.inverse().direction(direction));
    }

    /** How high the point is above the table (mm). */
    double height(double[] p) {
        return Vec.dot(p, up) - tableLevel;
    }

    /** The triangle ranges {first, end} of the named faces in {@link #mesh}, flattened. */
    int[] triangleRanges(List<String> faceIris) {
        int[] ranges = new int[faceIris.size() * 2];
        int n = 0;
        for (String f : faceIris) {
            int i = faces.indexOf(f);
            if (i >= 0) {
                ranges[n++] = faceStart[i];
                ranges[n++] = faceStart[i + 1];
            }
        }
        return java.util.Arrays.copyOf(ranges, n);
    }
}
