package local.kb.grasp.poses;

import static local.kb.grasp.poses.IndependentGeometry.cross;
import static local.kb.grasp.poses.IndependentGeometry.d;
import static local.kb.grasp.poses.IndependentGeometry.dot;
import static local.kb.grasp.poses.IndependentGeometry.norm;
import static local.kb.grasp.poses.IndependentGeometry.placed;
import static local.kb.grasp.poses.IndependentGeometry.scale;
import static local.kb.grasp.poses.IndependentGeometry.sub;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.query.BindingSet;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import local.kb.grasp.sparql.SparqlFiles;

/**
 * Grasps a person takes at once with the Schunk WSG 50 and its printed fingers: a hex nut lying flat
 * (smaller than the pads: they overhang its flats, the finger tips stop short of the table), and
 * whether the grip carries an 80 mm cube of steel or of aluminium. Expected values by hand; the
 * contact areas by the test's own clipping of the stored pads against the nut's flats.
 */
class GraspsPeopleTakeTest {
    private static final String FINGER_LEFT = "http://kb.local/rest/kb/cad/schunk-wsg50-110-finger-left.owl#";
    private static final String FINGER_RIGHT = "http://kb.local/rest/kb/cad/schunk-wsg50-110-finger-right.owl#";
    /** The gripper's table clearance (its ontology states none: the planner's default, sparql/README.md). */
    private static final double TIP_CLEARANCE = 1;
    private static PlanningStore kb;

    @BeforeAll
    static void plan() {
        kb = new PlanningStore(TestParts.hexNut(), TestParts.cube80("SteelCube", "Steel"),
                TestParts.cube80("AluminiumCube", "Aluminium"), TestParts.rod(), TestParts.uprightCylinder(), TestParts.bar());
        for (String part : List.of(TestParts.HEX_NUT, TestParts.STEEL_CUBE, TestParts.ALUMINIUM_CUBE, TestParts.ROD)) {
            kb.plan(part, PlanningStore.SCHUNK);
        }
        kb.plan(TestParts.BAR, PlanningStore.VACUUM);
    }

    @AfterAll
    static void close() {
        kb.close();
    }

    /**
     * The nut is 8 mm tall, the fingers' flat pads 40 mm wide and 60 mm long. By hand, from straight
     * above: the tips stop 1 mm above the table, so the pads touch the flats over 8 − 1 = 7 mm of
     * height. Across, a flat is 17/√3 = 9.815 mm wide; each finger's pad is 16 mm wide at its tip, and
     * the notches run through both tips and leave two strips 3 mm wide (|y| from 5 to 8 mm): placed
     * beside the notch, one strip lies whole on the flat: 3 × 7 = 21 mm², above the 20 mm² the planner
     * asks for.
     */
    @Test
    void eachPairOfTheHexNutsFlatsIsHeldFromAboveWithTheTipsAboveTheTable() {
        String ns = "http://kb.local/rest/kb/cad/hex-nut.owl#";
        Map<String, List<BindingSet>> modes = new LinkedHashMap<>();
        for (BindingSet b : kb.forPair("planning/modes.rq", TestParts.HEX_NUT, PlanningStore.SCHUNK)) {
            modes.computeIfAbsent(b.getValue("faces").stringValue(), k -> new ArrayList<>()).add(b);
        }
        for (int k = 0; k < 3; k++) {
            // flats 3 + k and 6 + k face k·60° and k·60° + 180°
            String faces = ns + "Face" + (3 + k) + " " + ns + "Face" + (6 + k);
            List<BindingSet> rows = modes.get(faces);
            assertTrue(rows != null, "a mode on " + faces + " in " + modes.keySet());
            BindingSet row = rows.get(0);
            assertTrue(((Literal) row.getValue("isExecutable")).booleanValue(), faces + ": " + row.getValue("reason"));
            String mode = row.getValue("mode").stringValue();
            List<double[][]> flatA = IndependentGeometry.triangles(kb, ns + "Face" + (3 + k), true);
            List<double[][]> flatB = IndependentGeometry.triangles(kb, ns + "Face" + (6 + k), true);
            Map<String, Double> stored = contactTerms(mode);
            int fromAbove = 0;
            for (Map.Entry<String, Map<String, double[]>> pose : links(mode).entrySet()) {
                double lowest = Double.POSITIVE_INFINITY;
                for (Map.Entry<String, double[]> link : pose.getValue().entrySet()) {
                    for (double[][] t : placed(link.getValue(), shape(link.getKey()), new double[3])) {
                        for (double[] c : t) {
                            lowest = Math.min(lowest, c[2]);
                        }
                    }
                }
                assertTrue(lowest >= TIP_CLEARANCE - 1e-6, pose.getKey() + ": the gripper's lowest point is " + lowest + " mm above the table");
                double left = contact(placed(pose.getValue().get(PlanningStore.SCHUNK + "_FingerLeft"), pad(FINGER_LEFT, 5), new double[3]), flatA, flatB);
                double right = contact(placed(pose.getValue().get(PlanningStore.SCHUNK + "_FingerRight"), pad(FINGER_RIGHT, 5, 6), new double[3]), flatA, flatB);
                double area = Math.min(left, right);
                assertTrue(area >= 20 - 1e-6, pose.getKey() + ": the pads touch the flats by " + left + " and " + right + " mm²");
                assertEquals(area, stored.get(pose.getKey()), 1e-3, pose.getKey() + ": stored contact area");
                if (approach(pose.getKey())[2] < -1 + 1e-9) {
                    fromAbove++;
                    assertEquals(21, area, 1e-6, pose.getKey() + " from straight above");
                }
            }
            assertTrue(fromAbove > 0, faces + " has poses from straight above");
        }
    }

    /**
     * By hand: 80³ mm³ = 5.12·10⁻⁴ m³; of steel (7,850 kg/m³) 4.02 kg, of aluminium (2,700 kg/m³)
     * 1.38 kg. Two pads at 80 N with μ 0.3 carry 48 N, with the safety factor 2 a mass of
     * 48 / (2 · 9.81) = 2.45 kg at most (less where the centre of mass is off the contact).
     */
    @Test
    void theSteelCubeIsTooHeavyForTheGripTheAluminiumCubeIsHeld() {
        String steel = "http://kb.local/rest/kb/cad/steel-cube.owl#";
        for (int[] pair : new int[][] {{3, 4}, {5, 6}}) {
            BindingSet row = mode(TestParts.STEEL_CUBE, steel + "Face" + pair[0] + " " + steel + "Face" + pair[1]);
            assertTrue(((Literal) row.getValue("isValid")).booleanValue());
            assertFalse(((Literal) row.getValue("isExecutable")).booleanValue());
            String reason = row.getValue("reason").stringValue();
            assertTrue(reason.startsWith("the part weighs 4.02 kg; two pads at 80 N and \u03bc 0.3 hold "), reason);
            double holds = Double.parseDouble(reason.replaceAll(".* hold ([0-9.]+) kg.*", "$1"));
            assertTrue(holds <= 48 / (2 * 9.81) + 0.005 && holds > 2, reason);
        }
        assertTrue(kb.forPair("planning/grasps.rq", TestParts.STEEL_CUBE, PlanningStore.SCHUNK).isEmpty(),
                "no grasp for the robot");
        String aluminium = "http://kb.local/rest/kb/cad/aluminium-cube.owl#";
        for (int[] pair : new int[][] {{3, 4}, {5, 6}}) {
            BindingSet row = mode(TestParts.ALUMINIUM_CUBE, aluminium + "Face" + pair[0] + " " + aluminium + "Face" + pair[1]);
            assertTrue(((Literal) row.getValue("isExecutable")).booleanValue(), String.valueOf(row.getValue("reason")));
            String mode = row.getValue("mode").stringValue();
            List<BindingSet> holds = kb.select("PREFIX grasp: <" + PlanningStore.GRASP + ">\n"
                    + "SELECT ?pose ?holds WHERE { <" + mode + "> grasp:hasGraspPose ?pose . ?pose grasp:holdsWeight ?holds }");
            assertFalse(holds.isEmpty());
            for (BindingSet h : holds) {
                assertTrue(((Literal) h.getValue("holds")).booleanValue(), h.toString());
            }
        }
    }

    /**
     * The Ø10 × 200 rod is drawn standing on its end. By hand, the solid angle of an end disc seen
     * from the centre of mass (100 mm away, radius 5) is 2π(1 − 100/√(100² + 5²)) = 0.00785 sr,
     * 0.06 % of the sphere each: the rod lies on its side. Planned so, the Schunk holds it, every
     * link at least the table clearance above the table in the table's frame.
     */
    @Test
    void theRodLiesOnItsSideByDefaultAndIsHeldSo() {
        String rodNs = "http://kb.local/rest/kb/cad/rod.owl#";
        List<BindingSet> placements = kb.select(SparqlFiles.appendValues(kb.files.read("planning/placements.rq"), "?object",
                List.of("<" + TestParts.ROD + ">")));
        BindingSet first = placements.get(0);
        assertEquals(1, ((Literal) first.getValue("rank")).intValue());
        assertEquals(rodNs + "Face1", first.getValue("face").stringValue(), "rank 1 rests on the lateral face");
        assertTrue(((Literal) first.getValue("current")).booleanValue());
        // the table's up in the rod's frame (the matrix's third row) is across the rod's axis z
        assertEquals(0, d(first, "a33"), 1e-9);
        double ends = 0;
        for (BindingSet b : placements) {
            if (!b.getValue("face").stringValue().equals(rodNs + "Face1")) {
                ends += d(b, "stability");
            }
        }
        double disc = 2 * Math.PI * (1 - 100 / Math.sqrt(100 * 100 + 5 * 5)) / (4 * Math.PI);
        assertEquals(2 * disc, ends, 2e-4, "the two ends (the rod's circles are polygons of 128 sides)");
        double[] toTable = PoseGeometryTest.matrix(first, "a");
        List<BindingSet> grasps = kb.forPair("planning/grasps.rq", TestParts.ROD, PlanningStore.SCHUNK);
        assertFalse(grasps.isEmpty(), "the Schunk holds the lying rod");
        assertEquals(first.getValue("placement"), grasps.get(0).getValue("placement"), "planned for the lying rod");
        for (BindingSet g : grasps) {
            for (Map.Entry<String, double[]> link : links(g.getValue("mode").stringValue()).get(g.getValue("pose").stringValue()).entrySet()) {
                for (double[][] t : placed(link.getValue(), shape(link.getKey()), new double[3])) {
                    for (double[] c : t) {
                        assertTrue(IndependentGeometry.apply(toTable, c)[2] >= TIP_CLEARANCE - 1e-6, g.getValue("pose") + " " + link.getKey());
                    }
                }
            }
        }
    }

    /**
     * The Ø40 × 50 cylinder would rather lie (its ends 11 % each: 2π(1 − 25/√(25² + 20²)) / 4π),
     * so the operator stands it up: the placement on its bottom disc. That drops the plan made for
     * the other placement; planned again, the flat pads hold it by its side, from above: approached
     * horizontally the UR5e's wrist would rest on the table (the grasps' joint values, put through
     * the test's own forward kinematics, keep every joint axis 40 mm above it).
     */
    @Test
    void anUprightCylinderChosenSoIsHeldByItsSideAndTheChoiceDropsTheOldPlan() {
        String cylNs = "http://kb.local/rest/kb/cad/upright-cylinder.owl#";
        kb.plan(TestParts.UPRIGHT_CYLINDER, PlanningStore.SCHUNK);
        assertFalse(kb.forPair("planning/modes.rq", TestParts.UPRIGHT_CYLINDER, PlanningStore.SCHUNK).isEmpty());
        String upright = null;
        for (BindingSet b : kb.select(SparqlFiles.appendValues(kb.files.read("planning/placements.rq"), "?object",
                List.of("<" + TestParts.UPRIGHT_CYLINDER + ">")))) {
            if (b.getValue("face") != null && b.getValue("face").stringValue().equals(cylNs + "Face2")) {
                upright = b.getValue("placement").stringValue();
                double end = 2 * Math.PI * (1 - 25 / Math.sqrt(25 * 25 + 20 * 20)) / (4 * Math.PI);
                assertEquals(end, d(b, "stability"), 2e-4);
                assertFalse(((Literal) b.getValue("current")).booleanValue(), "lying is more stable");
            }
        }
        assertTrue(upright != null, "a placement on the bottom disc");
        kb.update(SparqlFiles.restrictRows(kb.files.read("planning/choose-placement.ru"), "(?object ?placement)",
                List.of("(<" + TestParts.UPRIGHT_CYLINDER + "> <" + upright + ">)")));
        assertTrue(kb.forPair("planning/modes.rq", TestParts.UPRIGHT_CYLINDER, PlanningStore.SCHUNK).isEmpty(),
                "choosing another placement drops the plan made for the old one");
        kb.plan(TestParts.UPRIGHT_CYLINDER, PlanningStore.SCHUNK);
        int byItsSide = 0;
        for (BindingSet g : kb.forPair("planning/grasps.rq", TestParts.UPRIGHT_CYLINDER, PlanningStore.SCHUNK)) {
            assertEquals(upright, g.getValue("placement").stringValue());
            if (g.getValue("capability").stringValue().contains("PlanarParallelOnCylinder")) {
                byItsSide++;
            }
            // approached horizontally, the gripper's axis would pass 25 mm over the table at the cylinder's
            // half height, the UR5e's wrist housings on it: every grasp keeps the arm's joint axes 40 mm up
            double[] q = new double[6];
            for (int i = 0; i < 6; i++) {
                q[i] = d(g, "q" + (i + 1));
            }
            for (int f = 1; f <= 5; f++) {
                double z = local.kb.grasp.robot.DhForwardKinematics.frame(q, f).position().getZ() * 1000;
                assertTrue(z >= 40 - 1e-6, g.getValue("pose") + ": joint axis " + f + " at " + z + " mm");
            }
        }
        assertTrue(byItsSide > 0, "the flat pads hold the upright cylinder by its side");
        theVNotchHoldsTheUprightCylinderFromAbove();
    }

    /**
     * The V-notches run along the fingers to their tips, so a shaft comes into them from the tip: the
     * upright cylinder from above, along its axis. By hand: the tips stop 1 mm above the table, and the
     * left finger's notch is capped 50 mm below its tip, which the cylinder's top (50 mm up) must not
     * pass: every collision-free pose has the gripper's lowest point at least 1 mm up and the cap at
     * or above 50 mm.
     */
    private void theVNotchHoldsTheUprightCylinderFromAbove() {
        String cylNs = "http://kb.local/rest/kb/cad/upright-cylinder.owl#";
        BindingSet row = modeOn(TestParts.UPRIGHT_CYLINDER, cylNs + "Face1", "VShapedNotch");
        assertTrue(((Literal) row.getValue("isExecutable")).booleanValue(), "the V-notch: " + row.getValue("reason"));
        Map<String, Map<String, double[]>> poses = links(row.getValue("mode").stringValue());
        assertFalse(poses.isEmpty());
        List<double[][]> cap = pad(FINGER_LEFT, 8);
        for (Map.Entry<String, Map<String, double[]>> pose : poses.entrySet()) {
            double[] a = approach(pose.getKey());
            assertEquals(1, Math.abs(a[2]), 1e-9, pose.getKey() + ": approached along the axis");
            double lowest = Double.POSITIVE_INFINITY;
            for (Map.Entry<String, double[]> link : pose.getValue().entrySet()) {
                for (double[][] t : placed(link.getValue(), shape(link.getKey()), new double[3])) {
                    for (double[] c : t) {
                        lowest = Math.min(lowest, c[2]);
                    }
                }
            }
            assertTrue(lowest >= TIP_CLEARANCE - 1e-6, pose.getKey() + ": the gripper's lowest point is " + lowest + " mm up");
            for (double[][] t : placed(pose.getValue().get(PlanningStore.SCHUNK + "_FingerLeft"), cap, new double[3])) {
                for (double[] c : t) {
                    assertTrue(c[2] >= 50 - 1e-6, pose.getKey() + ": the notch's cap at " + c[2] + " mm, in the cylinder");
                }
            }
        }
    }

    /** The Schunk mode of the capability (its IRI contains {@code capability}) on the face. */
    private static BindingSet modeOn(String part, String face, String capability) {
        for (BindingSet b : kb.forPair("planning/modes.rq", part, PlanningStore.SCHUNK)) {
            if (b.getValue("faces").stringValue().equals(face) && b.getValue("capability").stringValue().contains(capability)) {
                return b;
            }
        }
        throw new AssertionError("no " + capability + " mode on " + face);
    }

    /**
     * The suction cup on a 12 mm square bar 120 mm long, lying: its long faces are 1,440 mm², more
     * than the 707 mm² of the 30 mm cup (valid), but 12 mm wide, so the widest circle on them has a
     * radius of 6 mm against the cup's 15: the reason says so in numbers. The bottom face lies on the
     * table (the four long faces tie; as drawn it rests on face 1): the reason says to rest it on another.
     */
    @Test
    void theSuctionCupSaysInNumbersWhyItFitsNowhereAndWhichFaceLiesOnTheTable() {
        String bar = "http://kb.local/rest/kb/cad/square-bar.owl#";
        Map<String, String> reasons = new HashMap<>();
        for (BindingSet b : kb.forPair("planning/modes.rq", TestParts.BAR, PlanningStore.VACUUM)) {
            if (((Literal) b.getValue("isValid")).booleanValue()) {
                assertFalse(((Literal) b.getValue("isExecutable")).booleanValue(), b.toString());
                reasons.put(b.getValue("faces").stringValue().replace(bar, ""), b.getValue("reason").stringValue());
            }
        }
        assertEquals(java.util.Set.of("Face1", "Face2", "Face5", "Face6"), reasons.keySet(), reasons.toString());
        assertEquals("the face lies on the table: the cup cannot reach it (rest the part on another face to grip this one)",
                reasons.get("Face1"));
        for (String face : List.of("Face2", "Face5", "Face6")) {
            assertEquals("the cup (radius 15.0 mm) fits nowhere on the face clear of holes and edges: "
                    + "the face's widest spot holds a circle of radius 6.0 mm", reasons.get(face), face);
        }
    }

    private static BindingSet mode(String object, String faces) {
        for (BindingSet b : kb.forPair("planning/modes.rq", object, PlanningStore.SCHUNK)) {
            if (b.getValue("faces").stringValue().equals(faces)) {
                return b;
            }
        }
        throw new AssertionError("no mode on " + faces);
    }

    private static final Map<String, List<double[][]>> SHAPES = new HashMap<>();

    private static List<double[][]> shape(String link) {
        return SHAPES.computeIfAbsent(link, l -> IndependentGeometry.triangles(kb, l, false));
    }

    private static List<double[][]> pad(String ns, int... faces) {
        List<double[][]> all = new ArrayList<>();
        for (int f : faces) {
            all.addAll(SHAPES.computeIfAbsent(ns + "Face" + f, l -> IndependentGeometry.triangles(kb, l, true)));
        }
        return all;
    }

    /** pose → link → its placement (row-major 4 × 4), from poses.rq, collision-free poses only. */
    private static Map<String, Map<String, double[]>> links(String mode) {
        Map<String, Map<String, double[]>> out = new LinkedHashMap<>();
        for (BindingSet b : kb.select(SparqlFiles.appendValues(kb.files.read("planning/poses.rq"), "?mode", List.of("<" + mode + ">")))) {
            if (((Literal) b.getValue("isCollisionFree")).booleanValue()) {
                out.computeIfAbsent(b.getValue("pose").stringValue(), k -> new LinkedHashMap<>())
                        .put(b.getValue("link").stringValue(), PoseGeometryTest.matrix(b, "l"));
                APPROACH.put(b.getValue("pose").stringValue(), new double[] {d(b, "approachX"), d(b, "approachY"), d(b, "approachZ")});
            }
        }
        return out;
    }

    private static final Map<String, double[]> APPROACH = new HashMap<>();

    private static double[] approach(String pose) {
        return APPROACH.get(pose);
    }

    private static Map<String, Double> contactTerms(String mode) {
        Map<String, Double> out = new HashMap<>();
        for (BindingSet b : kb.select(SparqlFiles.appendValues(kb.files.read("planning/score-terms.rq"), "?mode", List.of("<" + mode + ">")))) {
            if (b.getValue("term").stringValue().equals("padContactArea")) {
                out.put(b.getValue("pose").stringValue(), d(b, "value"));
            }
        }
        return out;
    }

    /**
     * The area of the pad's triangles that lies on the flat it touches (of {@code a} and {@code b}: the
     * one whose plane the pad lies in): each pad triangle clipped against the flat's triangles in the
     * flat's plane (Sutherland–Hodgman; all of them convex), the areas added.
     */
    private static double contact(List<double[][]> pad, List<double[][]> a, List<double[][]> b) {
        double[] n = IndependentGeometry.normal(a.get(0));
        double[] centroid = scale(IndependentGeometry.add(pad.get(0)[0], IndependentGeometry.add(pad.get(0)[1], pad.get(0)[2])), 1.0 / 3);
        List<double[][]> flat = Math.abs(dot(sub(centroid, a.get(0)[0]), n)) < Math.abs(dot(sub(centroid, b.get(0)[0]), n)) ? a : b;
        double[] fn = IndependentGeometry.normal(flat.get(0));
        double[] e1 = sub(flat.get(0)[1], flat.get(0)[0]);
        e1 = scale(e1, 1 / norm(e1));
        double[] e2 = cross(fn, e1);
        double[] o = flat.get(0)[0];
        double area = 0;
        for (double[][] p : pad) {
            for (double[] c : p) {
                assertTrue(Math.abs(dot(sub(c, o), fn)) < 0.05, "the pad lies in the flat's plane");
            }
            for (double[][] f : flat) {
                area += polygonArea(clip(flatten(p, o, e1, e2), flatten(f, o, e1, e2)));
            }
        }
        return area;
    }

    private static List<double[]> flatten(double[][] t, double[] o, double[] e1, double[] e2) {
        List<double[]> out = new ArrayList<>();
        for (double[] c : t) {
            out.add(new double[] {dot(sub(c, o), e1), dot(sub(c, o), e2)});
        }
        if (signedArea(out) < 0) {
            java.util.Collections.reverse(out);
        }
        return out;
    }

    private static List<double[]> clip(List<double[]> subject, List<double[]> convex) {
        List<double[]> out = subject;
        for (int i = 0; i < convex.size() && !out.isEmpty(); i++) {
            double[] a = convex.get(i), b = convex.get((i + 1) % convex.size());
            List<double[]> in = out;
            out = new ArrayList<>();
            for (int j = 0; j < in.size(); j++) {
                double[] p = in.get(j), q = in.get((j + 1) % in.size());
                double sp = side(a, b, p), sq = side(a, b, q);
                if (sp >= 0) {
                    out.add(p);
                }
                if ((sp >= 0) != (sq >= 0)) {
                    double t = sp / (sp - sq);
                    out.add(new double[] {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
                }
            }
        }
        return out;
    }

    private static double side(double[] a, double[] b, double[] p) {
        return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    }

    private static double signedArea(List<double[]> poly) {
        double s = 0;
        for (int i = 0; i < poly.size(); i++) {
            double[] p = poly.get(i), q = poly.get((i + 1) % poly.size());
            s += p[0] * q[1] - q[0] * p[1];
        }
        return s / 2;
    }

    private static double polygonArea(List<double[]> poly) {
        return poly.size() < 3 ? 0 : Math.abs(signedArea(poly));
    }
}
