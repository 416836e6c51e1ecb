package local.kb.grasp.poses;

import java.util.List;

import local.kb.grasp.parts.Brep;
import local.kb.grasp.parts.OntoBrepWriter;
import local.kb.grasp.parts.Vec3;

/** Parts made for the planning tests, generated like the demo parts (local.kb.grasp.parts). */
final class TestParts {
    static final String RIB_IN_POCKET = PlanningStore.GRASP + "RibInPocket";
    static final String BORED_PLATE = PlanningStore.GRASP + "BoredPlate";
    /** Face numbers of the rib's two side faces (x = 38 and x = 42): a valid outside pair, 4 mm apart. */
    static final int RIB_SIDE_A = 12, RIB_SIDE_B = 13;

    private TestParts() {}

    private static Vec3 v(double x, double y, double z) {
        return new Vec3(x, y, z);
    }

    /**
     * A block 80 × 40 × 40 with a closed pocket x ∈ [25,55], y ∈ [10,30], z ∈ [10,40], in which a rib
     * x ∈ [38,42], y ∈ [15,25] stands up to the top. The rib's side faces are 4 mm apart (a valid pair for
     * the Schunk range 0–110) but 13 mm from the pocket walls and 5 mm from its ends, while a finger is
     * 10 mm thick and 40 mm wide: no finger fits into the pocket.
     * Faces: 1 bottom, 2 top (with the pocket's opening), 3 x=0, 4 x=80, 5 y=0, 6 y=40, 7 pocket floor
     * (with the rib's foot), 8 wall x=25, 9 wall x=55, 10 wall y=10, 11 wall y=30, 12 rib x=38, 13 rib x=42,
     * 14 rib y=15, 15 rib y=25, 16 rib top.
     */
    static String ribInPocket() {
        Brep b = new Brep();
        b.polygonFace(Vec3.Z.neg(), false, v(0, 0, 0), v(80, 0, 0), v(80, 40, 0), v(0, 40, 0));
        b.planarFace(Vec3.Z, false, null, List.of(loop(b, v(0, 0, 40), v(80, 0, 40), v(80, 40, 40), v(0, 40, 40)),
                loop(b, v(25, 10, 40), v(55, 10, 40), v(55, 30, 40), v(25, 30, 40))));
        b.polygonFace(Vec3.X.neg(), false, v(0, 0, 0), v(0, 40, 0), v(0, 40, 40), v(0, 0, 40));
        b.polygonFace(Vec3.X, false, v(80, 0, 0), v(80, 40, 0), v(80, 40, 40), v(80, 0, 40));
        b.polygonFace(Vec3.Y.neg(), false, v(0, 0, 0), v(80, 0, 0), v(80, 0, 40), v(0, 0, 40));
        b.polygonFace(Vec3.Y, false, v(0, 40, 0), v(80, 40, 0), v(80, 40, 40), v(0, 40, 40));
        b.planarFace(Vec3.Z, false, null, List.of(loop(b, v(25, 10, 10), v(55, 10, 10), v(55, 30, 10), v(25, 30, 10)),
                loop(b, v(38, 15, 10), v(42, 15, 10), v(42, 25, 10), v(38, 25, 10))));
        b.polygonFace(Vec3.X, false, v(25, 10, 10), v(25, 30, 10), v(25, 30, 40), v(25, 10, 40));
        b.polygonFace(Vec3.X.neg(), false, v(55, 10, 10), v(55, 30, 10), v(55, 30, 40), v(55, 10, 40));
        b.polygonFace(Vec3.Y, false, v(25, 10, 10), v(55, 10, 10), v(55, 10, 40), v(25, 10, 40));
        b.polygonFace(Vec3.Y.neg(), false, v(25, 30, 10), v(55, 30, 10), v(55, 30, 40), v(25, 30, 40));
        b.polygonFace(Vec3.X.neg(), false, v(38, 15, 10), v(38, 25, 10), v(38, 25, 40), v(38, 15, 40));
        b.polygonFace(Vec3.X, false, v(42, 15, 10), v(42, 25, 10), v(42, 25, 40), v(42, 15, 40));
        b.polygonFace(Vec3.Y.neg(), false, v(38, 15, 10), v(42, 15, 10), v(42, 15, 40), v(38, 15, 40));
        b.polygonFace(Vec3.Y, false, v(38, 25, 10), v(42, 25, 10), v(42, 25, 40), v(38, 25, 40));
        b.polygonFace(Vec3.Z, false, v(38, 15, 40), v(42, 15, 40), v(42, 25, 40), v(38, 25, 40));
        return OntoBrepWriter.partDocument("RibInPocket", "Rib in a pocket", "rib-in-pocket", b);
    }

    /**
     * A plate 100 × 60 × 6 with a through bore of radius 15 at (50, 30): the bore (radius within the
     * Schunk pins' range 8–63) is too short for the 20 mm pins, which would reach into the table; the
     * top face has a hole that no suction cup may cover. Faces: 1 bottom, 2 top, 3 x=0, 4 x=100, 5 y=0,
     * 6 y=60, 7 bore.
     */
    static String boredPlate() {
        Brep b = new Brep();
        Brep.Edge c0 = b.circle(v(50, 30, 0), Vec3.Z, Vec3.X, 15), c1 = b.circle(v(50, 30, 6), Vec3.Z, Vec3.X, 15);
        b.planarFace(Vec3.Z.neg(), false, null, List.of(loop(b, v(0, 0, 0), v(100, 0, 0), v(100, 60, 0), v(0, 60, 0)), List.of(c0)));
        b.planarFace(Vec3.Z, false, null, List.of(loop(b, v(0, 0, 6), v(100, 0, 6), v(100, 60, 6), v(0, 60, 6)), List.of(c1)));
        b.polygonFace(Vec3.X.neg(), false, v(0, 0, 0), v(0, 60, 0), v(0, 60, 6), v(0, 0, 6));
        b.polygonFace(Vec3.X, false, v(100, 0, 0), v(100, 60, 0), v(100, 60, 6), v(100, 0, 6));
        b.polygonFace(Vec3.Y.neg(), false, v(0, 0, 0), v(100, 0, 0), v(100, 0, 6), v(0, 0, 6));
        b.polygonFace(Vec3.Y, false, v(0, 60, 0), v(100, 60, 0), v(100, 60, 6), v(0, 60, 6));
        b.cylindricalFace(v(50, 30, 0), Vec3.Z, Vec3.X, 15, false, c0, c1, b.line(v(65, 30, 0), v(65, 30, 6)));
        return OntoBrepWriter.partDocument("BoredPlate", "Bored plate", "bored-plate", b);
    }

    private static List<Brep.Edge> loop(Brep b, Vec3... corners) {
        List<Brep.Edge> edges = new java.util.ArrayList<>();
        for (int i = 0; i < corners.length; i++) {
            edges.add(b.line(corners[i], corners[(i + 1) % corners.length]));
        }
        return edges;
    }

    static String face(String stem, int n) {
        return "http://kb.local/rest/kb/cad/" + stem + ".owl#Face" + n;
    }
}
