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

    static final String HEX_NUT = PlanningStore.GRASP + "HexNut";
    /** A hex nut M10: 17 mm across flats, 8 mm tall, bore radius 4.25; its flats face ±x, ±(x ± √3 y)/2. */
    static final double NUT_ACROSS_FLATS = 17, NUT_HEIGHT = 8, NUT_BORE = 4.25;

    /**
     * The hex nut lying flat: corners on a circle of radius 17/√3 at 30° + k·60° (so the flats face
     * 0°, 60°, …). Faces: 1 bottom, 2 top (each with the bore's circle), 3–8 the flats (face 3 + k
     * faces k·60°), 9 the bore.
     */
    static String hexNut() {
        Brep b = new Brep();
        double r = NUT_ACROSS_FLATS / Math.sqrt(3), h = NUT_HEIGHT;
        Vec3[] lo = new Vec3[6], hi = new Vec3[6];
        for (int k = 0; k < 6; k++) {
            double t = Math.toRadians(30 + 60 * k);
            lo[k] = v(r * Math.cos(t), r * Math.sin(t), 0).rounded();
            hi[k] = v(lo[k].x(), lo[k].y(), h);
        }
        Brep.Edge c0 = b.circle(v(0, 0, 0), Vec3.Z, Vec3.X, NUT_BORE), c1 = b.circle(v(0, 0, h), Vec3.Z, Vec3.X, NUT_BORE);
        b.planarFace(Vec3.Z.neg(), false, null, List.of(loop(b, lo), List.of(c0)));
        b.planarFace(Vec3.Z, false, null, List.of(loop(b, hi), List.of(c1)));
        for (int k = 0; k < 6; k++) {
            // the flat between corners k−1 and k faces (k·60°)
            int j = (k + 5) % 6;
            double t = Math.toRadians(60 * k);
            b.polygonFace(v(Math.cos(t), Math.sin(t), 0), false, lo[j], lo[k], hi[k], hi[j]);
        }
        b.cylindricalFace(v(0, 0, 0), Vec3.Z, Vec3.X, NUT_BORE, false, c0, c1, b.line(v(NUT_BORE, 0, 0), v(NUT_BORE, 0, h)));
        return OntoBrepWriter.partDocument("HexNut", "Hex nut M10", "hex-nut", b);
    }

    static final String UPRIGHT_CYLINDER = PlanningStore.GRASP + "UprightCylinder";
    static final String ROD = PlanningStore.GRASP + "Rod";
    static final String STEEL_CUBE = PlanningStore.GRASP + "SteelCube";
    static final String ALUMINIUM_CUBE = PlanningStore.GRASP + "AluminiumCube";

    /** Ø40 × 50, standing on its end: faces 1 lateral, 2 bottom, 3 top. */
    static String uprightCylinder() {
        return OntoBrepWriter.partDocument("UprightCylinder", "Upright cylinder", "upright-cylinder",
                local.kb.grasp.parts.Solids.cylinder(0, 0, 20, 0, 50, java.util.Set.of()));
    }

    /** Ø10 × 200, drawn standing on its end (as CAD draws a turned part): faces 1 lateral, 2 bottom, 3 top. */
    static String rod() {
        return OntoBrepWriter.partDocument("Rod", "Rod 10 x 200", "rod",
                local.kb.grasp.parts.Solids.cylinder(0, 0, 5, 0, 200, java.util.Set.of()));
    }

    static final String BAR = PlanningStore.GRASP + "SquareBar";

    /** A square bar [0,120] × [0,12] × [0,12], lying: faces as Solids.box (1 z=0, 2 z=12, 3 x=0, 4 x=120, 5 y=0, 6 y=12). */
    static String bar() {
        return OntoBrepWriter.partDocument("SquareBar", "Square bar 12 x 120", "square-bar",
                local.kb.grasp.parts.Solids.box(0, 120, 0, 12, 0, 12, java.util.Set.of()));
    }

    /** An 80 mm cube [0,80]³ of the given material (a smerobotics:Material's local name): faces as Solids.box. */
    static String cube80(String name, String material) {
        String doc = OntoBrepWriter.partDocument(name, name, local.kb.grasp.parts.Solids.stem(name),
                local.kb.grasp.parts.Solids.box(0, 80, 0, 80, 0, 80, java.util.Set.of()));
        return doc + "\n<" + PlanningStore.GRASP + name + "> <" + PlanningStore.SMEROBOTICS + "material> <"
                + PlanningStore.SMEROBOTICS + material + "> .\n";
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
