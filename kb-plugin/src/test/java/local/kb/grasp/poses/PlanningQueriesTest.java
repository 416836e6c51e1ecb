package local.kb.grasp.poses;

import static local.kb.grasp.poses.IndependentGeometry.d;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.query.BindingSet;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import local.kb.grasp.parts.OntoBrepWriter;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * plan.ru, grasps.rq, modes.rq, save-grasp.ru and the noGrasp path on a real store without
 * inference, with the demo parts and two parts made for the purpose (TestParts).
 */
class PlanningQueriesTest {
    private static PlanningStore kb;

    @BeforeAll
    static void plan() {
        kb = new PlanningStore(TestParts.ribInPocket(), TestParts.boredPlate());
        for (String part : List.of(TestParts.RIB_IN_POCKET, TestParts.BORED_PLATE, PlanningStore.GRASP + "CubeBlock")) {
            kb.plan(part, PlanningStore.SCHUNK);
            kb.plan(part, PlanningStore.VACUUM);
        }
    }

    @AfterAll
    static void close() {
        kb.close();
    }

    private static boolean bool(BindingSet b, String name) {
        return b.getValue(name) != null && ((Literal) b.getValue(name)).booleanValue();
    }

    /** mode → its modes.rq rows (one per reason). */
    private static Map<String, List<BindingSet>> modes(String object, String gripper) {
        Map<String, List<BindingSet>> modes = new LinkedHashMap<>();
        for (BindingSet b : kb.forPair("planning/modes.rq", object, gripper)) {
            modes.computeIfAbsent(b.getValue("mode").stringValue(), k -> new ArrayList<>()).add(b);
        }
        return modes;
    }

    private static String modeOf(String object, String gripper, String... faces) {
        for (Map.Entry<String, List<BindingSet>> m : modes(object, gripper).entrySet()) {
            String packed = m.getValue().get(0).getValue("faces").stringValue();
            if (Set.of(packed.split(" ")).equals(Set.of(faces))) {
                return m.getKey();
            }
        }
        throw new AssertionError("no mode on " + List.of(faces));
    }

    /**
     * Invalid modes say why and share the rank after the last valid one (operations 3 and 7 of
     * plan.ru). A box [0,150] × [0,20] × [0,10] with Face 5 (y = 0) noGrasp, with the Schunk: its three
     * outward pairs are its only matches; the x pair (150 mm) is beyond the 0–110 mm closing range, the
     * y pair touches a noGrasp face, the z pair (10 mm) is valid: ranks 1, then 2 and 2.
     */
    @Test
    void invalidModesSayWhyAndRankAfterTheValidOne() {
        String stem = "wide-box";
        try (PlanningStore store = new PlanningStore(OntoBrepWriter.partDocument("WideBox", "Wide box", stem,
                local.kb.grasp.parts.Solids.box(0, 150, 0, 20, 0, 10, Set.of())))) {
            String box = PlanningStore.GRASP + "WideBox";
            store.update("PREFIX cad: <http://kb.local/rest/kb/cad.owl#> INSERT DATA { <" + TestParts.face(stem, 5) + "> cad:noGrasp true }");
            store.plan(box, PlanningStore.SCHUNK);
            Map<Set<String>, List<BindingSet>> byFaces = new LinkedHashMap<>();
            for (BindingSet b : store.forPair("planning/modes.rq", box, PlanningStore.SCHUNK)) {
                byFaces.computeIfAbsent(Set.of(b.getValue("faces").stringValue().split(" ")), k -> new ArrayList<>()).add(b);
            }
            List<BindingSet> x = byFaces.get(Set.of(TestParts.face(stem, 3), TestParts.face(stem, 4)));
            List<BindingSet> y = byFaces.get(Set.of(TestParts.face(stem, 5), TestParts.face(stem, 6)));
            List<BindingSet> z = byFaces.get(Set.of(TestParts.face(stem, 1), TestParts.face(stem, 2)));
            assertEquals(3, byFaces.size(), byFaces.keySet().toString());
            assertTrue(bool(z.get(0), "isValid"));
            assertEquals(1, ((Literal) z.get(0).getValue("modeRank")).intValue());
            for (List<BindingSet> invalid : List.of(x, y)) {
                assertFalse(bool(invalid.get(0), "isValid"));
                assertEquals(2, ((Literal) invalid.get(0).getValue("modeRank")).intValue());
            }
            List<String> xWhy = x.stream().map(b -> b.getValue("reason").stringValue()).toList();
            assertEquals(1, xWhy.size(), xWhy.toString());
            assertTrue(xWhy.get(0).startsWith(PlanningStore.GRASP + "SchunkWSG50-110Gearbox_PlanarClosingRange: ")
                    && xWhy.get(0).contains(" is outside [0.0, 110.0]"), xWhy.get(0));
            assertEquals(List.of("face " + TestParts.face(stem, 5) + " is noGrasp"),
                    y.stream().map(b -> b.getValue("reason").stringValue()).toList());
        }
    }

    @Test
    void theRibInItsPocketIsValidButNotExecutableAndRanksAfterEveryExecutableMode() {
        String rib = modeOf(TestParts.RIB_IN_POCKET, PlanningStore.SCHUNK,
                TestParts.face("rib-in-pocket", TestParts.RIB_SIDE_A), TestParts.face("rib-in-pocket", TestParts.RIB_SIDE_B));
        Map<String, List<BindingSet>> modes = modes(TestParts.RIB_IN_POCKET, PlanningStore.SCHUNK);
        BindingSet row = modes.get(rib).get(0);
        assertTrue(bool(row, "isValid"), "the rib's sides are a valid pair (4 mm in 0–110)");
        assertFalse(bool(row, "isExecutable"));
        String reason = row.getValue("reason").stringValue();
        assertTrue(reason.contains("hits the part"), reason);
        int ribRank = ((Literal) row.getValue("modeRank")).intValue();
        int executable = 0;
        for (List<BindingSet> m : modes.values()) {
            if (bool(m.get(0), "isExecutable")) {
                executable++;
                assertTrue(((Literal) m.get(0).getValue("modeRank")).intValue() < ribRank, m.get(0).getValue("mode") + " ranks before the rib");
            }
        }
        // the block's outer sides x = 0 / x = 80 (80 mm) are reachable from above
        assertTrue(executable >= 1, "some mode of the block is executable");
        assertTrue(bool(modes.get(modeOf(TestParts.RIB_IN_POCKET, PlanningStore.SCHUNK,
                TestParts.face("rib-in-pocket", 3), TestParts.face("rib-in-pocket", 4))).get(0), "isExecutable"));
        // the stored colliding pose names the link that hits
        List<BindingSet> shown = kb.select(SparqlFiles.appendValues(kb.files.read("planning/poses.rq"), "?mode", List.of("<" + rib + ">")));
        assertFalse(shown.isEmpty());
        for (BindingSet b : shown) {
            assertFalse(bool(b, "isCollisionFree"));
            assertTrue(b.getValue("collidingLink").stringValue().contains("SchunkWSG50-110Gearbox_"), b.toString());
        }
    }

    /**
     * The plate's bore is 6 mm deep, the pins 20 mm long: as a person would, the planner stops the
     * pin tips 1 mm (the gripper's table clearance) above the table, so 6 − 1 = 5 mm of pin hold the
     * bore, more than the √20 mm ≈ 4.5 mm a line contact needs.
     */
    @Test
    void aBoreShorterThanThePinsIsHeldWithThePinTipsAboveTheTable() {
        String bore = modeOf(TestParts.BORED_PLATE, PlanningStore.SCHUNK, TestParts.face("bored-plate", 7));
        BindingSet row = modes(TestParts.BORED_PLATE, PlanningStore.SCHUNK).get(bore).get(0);
        assertTrue(bool(row, "isValid"), "radius 15 lies in the pins' range 8–63");
        assertTrue(bool(row, "isExecutable"), String.valueOf(row.getValue("reason")));
        List<BindingSet> terms = kb.select(SparqlFiles.appendValues(kb.files.read("planning/score-terms.rq"), "?mode",
                List.of("<" + bore + ">")));
        int lengths = 0;
        for (BindingSet t : terms) {
            if (t.getValue("term").stringValue().equals("padContactLength")) {
                assertEquals(5.0, ((Literal) t.getValue("value")).doubleValue(), 1e-6, t.toString());
                lengths++;
            }
        }
        assertTrue(lengths > 0, "the poses carry their contact length");
    }

    @Test
    void noSuctionPoseLiesOverAHoleOrAnEdge() {
        String cup = PlanningStore.SMEROBOTICS + "VacuumGripperSC30_SuctionCup";
        List<double[][]> cupFace = IndependentGeometry.triangles(kb, "http://kb.local/rest/kb/cad/vacuum-sc30-suction-cup.owl#Face3", true);
        int checked = 0;
        for (String part : List.of(TestParts.BORED_PLATE, PlanningStore.GRASP + "CubeBlock")) {
            Map<String, List<BindingSet>> modes = modes(part, PlanningStore.VACUUM);
            for (BindingSet b : kb.forPair("planning/poses.rq", part, PlanningStore.VACUUM)) {
                if (!b.getValue("link").stringValue().equals(cup) || !bool(b, "isCollisionFree")) {
                    continue;
                }
                String face = modes.get(b.getValue("mode").stringValue()).get(0).getValue("faces").stringValue();
                List<double[][]> region = IndependentGeometry.triangles(kb, face, true);
                double[] n = IndependentGeometry.normal(region.get(0));
                for (double[][] t : IndependentGeometry.placed(PoseGeometryTest.matrix(b, "l"), cupFace, new double[3])) {
                    for (double[] p : IndependentGeometry.samples(t, 8)) {
                        boolean on = false;
                        for (double[][] rt : region) {
                            on |= IndependentGeometry.overTriangle(p, rt, IndependentGeometry.normal(rt), -1e-6);
                        }
                        assertTrue(on, b.getValue("pose") + ": cup point " + java.util.Arrays.toString(p) + " is off " + face);
                        assertTrue(Math.abs(IndependentGeometry.dot(n, IndependentGeometry.sub(p, region.get(0)[0]))) < 0.05, "cup on the face's plane");
                    }
                }
                checked++;
            }
        }
        // the tops of the plate and of the cube, from above, several cup centres and turns each (their
        // sides are within the arm's reach only with its wrist on the table: not executable)
        assertTrue(checked > 4, "suction poses checked: " + checked);
        // the plate's top face: 100 × 60 with a hole of radius 15 in the middle: the cup (radius 15) fits only beside it
        String top = modeOf(TestParts.BORED_PLATE, PlanningStore.VACUUM, TestParts.face("bored-plate", 2));
        assertTrue(bool(modes(TestParts.BORED_PLATE, PlanningStore.VACUUM).get(top).get(0), "isExecutable"));
    }

    /**
     * "None of the 12 candidate poses is free of collisions" stood beside a cause of 84
     * poses (poses dropped before they became candidates). The head's count is now the sum of its
     * causes' counts, checked on every demo part with both grippers by adding up the reason's own numbers.
     */
    @Test
    void aCollisionReasonCountsThePosesItsCausesCount() {
        java.util.regex.Pattern head = java.util.regex.Pattern.compile("^no collision-free pose among (\\d+) candidates");
        java.util.regex.Pattern cause = java.util.regex.Pattern.compile("\\((\\d+) poses?[,:)]");
        int checked = 0;
        for (String name : PlanningStore.DEMO_PARTS) {
            for (String gripper : List.of(PlanningStore.SCHUNK, PlanningStore.VACUUM)) {
                kb.plan(PlanningStore.GRASP + name, gripper);
                for (List<BindingSet> rows : modes(PlanningStore.GRASP + name, gripper).values()) {
                    for (BindingSet row : rows) {
                        String reason = row.getValue("reason") == null ? "" : row.getValue("reason").stringValue();
                        java.util.regex.Matcher h = head.matcher(reason);
                        if (!h.find()) continue;
                        int sum = 0;
                        java.util.regex.Matcher c = cause.matcher(reason);
                        while (c.find()) sum += Integer.parseInt(c.group(1));
                        assertEquals(Integer.parseInt(h.group(1)), sum, name + ": " + reason);
                        checked++;
                    }
                }
            }
        }
        assertTrue(checked > 0, "some demo part has a mode that collides everywhere");
    }

    @Test
    void modesAreRankedExecutableFirstThenByFeasibilityThenByTheBestPoseInvalidOnesLast() {
        for (String gripper : List.of(PlanningStore.SCHUNK, PlanningStore.VACUUM)) {
            List<double[]> keys = new ArrayList<>(); // rank, executable, valid, score, best
            for (List<BindingSet> m : modes(TestParts.RIB_IN_POCKET, gripper).values()) {
                BindingSet b = m.get(0);
                keys.add(new double[] {((Literal) b.getValue("modeRank")).intValue(), bool(b, "isExecutable") ? 1 : 0,
                    bool(b, "isValid") ? 1 : 0, b.getValue("feasibilityScore") == null ? -1 : d(b, "feasibilityScore"),
                    b.getValue("bestPoseScore") == null ? -1 : d(b, "bestPoseScore")});
            }
            keys.sort((x, y) -> Double.compare(x[0], y[0]));
            long valid = keys.stream().filter(k -> k[2] == 1).count();
            for (int i = 0; i < keys.size(); i++) {
                // valid modes 1…v, the invalid ones share v + 1
                assertEquals(keys.get(i)[2] == 1 ? i + 1 : valid + 1, (int) keys.get(i)[0], "ranks");
                if (i > 0) {
                    double[] a = keys.get(i - 1), b = keys.get(i);
                    int c = Double.compare(b[1], a[1]);
                    if (c == 0) c = Double.compare(b[2], a[2]);
                    if (c == 0) c = Double.compare(b[3], a[3]);
                    if (c == 0) c = Long.compare(Math.round(b[4] * 1e6), Math.round(a[4] * 1e6)); // pose scores to 1e-6
                    assertTrue(c <= 0, "rank " + (i + 1) + " is better than rank " + i + ": " + java.util.Arrays.toString(b) + " vs " + java.util.Arrays.toString(a));
                }
            }
        }
    }

    @Test
    void modeAndPoseIrisAreDeterministicAndTheirOwnPerPart() {
        String cube = PlanningStore.GRASP + "CubeBlock";
        Set<String> before = poseIris(cube);
        kb.plan(cube, PlanningStore.SCHUNK);
        assertEquals(before, poseIris(cube), "planning again gives the same poses");
        // a second cube from another file whose object and face local names are the same
        String copy = kb.files.read("../ontologies/parts/cube-block.ttl")
                .replace("http://kb.local/rest/kb/cad/cube-block.owl", "http://example.org/other/cube-block.owl")
                .replace("grasp:CubeBlock ", "grasp:CubeBlockCopy ");
        try (PlanningStore two = new PlanningStore(copy)) {
            two.plan(cube, PlanningStore.SCHUNK);
            two.plan(PlanningStore.GRASP + "CubeBlockCopy", PlanningStore.SCHUNK);
            Set<String> first = new HashSet<>(), second = new HashSet<>();
            for (BindingSet b : two.forPair("planning/grasps.rq", cube, PlanningStore.SCHUNK)) first.add(b.getValue("pose").stringValue());
            for (BindingSet b : two.forPair("planning/grasps.rq", PlanningStore.GRASP + "CubeBlockCopy", PlanningStore.SCHUNK)) second.add(b.getValue("pose").stringValue());
            // (condition IRIs are the annotation's business: compare counts, not strings)
            assertEquals(before.size(), first.size());
            assertEquals(first.size(), second.size(), "the copy has as many poses");
            assertTrue(second.stream().allMatch(p -> p.startsWith("http://example.org/other/cube-block.owl#")), "minted in the copy's face namespace");
            Set<String> both = new HashSet<>(first);
            both.retainAll(second);
            assertTrue(both.isEmpty(), "no pose shared between the two parts");
        }
    }

    private static Set<String> poseIris(String object) {
        Set<String> iris = new HashSet<>();
        for (BindingSet b : kb.forPair("planning/grasps.rq", object, PlanningStore.SCHUNK)) {
            iris.add(b.getValue("pose").stringValue());
        }
        return iris;
    }

    @Test
    void theRobotQueryGivesTheSavedGraspFirstThenPosesByRankAndANoGraspChangeReplansThem() {
        try (PlanningStore own = new PlanningStore()) {
            String cube = PlanningStore.GRASP + "CubeBlock";
            own.plan(cube, PlanningStore.SCHUNK);
            List<BindingSet> grasps = own.forPair("planning/grasps.rq", cube, PlanningStore.SCHUNK);
            assertInRankOrder(grasps, false);
            // save the 5th grasp: it comes first, the rest keeps its order
            String chosen = grasps.get(4).getValue("pose").stringValue();
            own.update(SparqlFiles.fillValues(own.files.read("planning/save-grasp.ru"), "(?object ?gripper ?pose)",
                    List.of("(<" + cube + "> <" + PlanningStore.SCHUNK + "> <" + chosen + ">)")));
            List<BindingSet> saved = own.forPair("planning/grasps.rq", cube, PlanningStore.SCHUNK);
            assertEquals(chosen, saved.get(0).getValue("pose").stringValue());
            assertTrue(bool(saved.get(0), "selected"));
            assertInRankOrder(saved, true);
            assertEquals(grasps.size(), saved.size());
            // saving another replaces it
            String other = grasps.get(0).getValue("pose").stringValue();
            own.update(SparqlFiles.fillValues(own.files.read("planning/save-grasp.ru"), "(?object ?gripper ?pose)",
                    List.of("(<" + cube + "> <" + PlanningStore.SCHUNK + "> <" + other + ">)")));
            assertEquals(1, own.forPair("planning/selected-grasp.rq", cube, PlanningStore.SCHUNK).size());
            assertEquals(other, own.forPair("planning/grasps.rq", cube, PlanningStore.SCHUNK).get(0).getValue("pose").stringValue());

            // a row that changes nothing (Face1 is not flagged) keeps the plans
            own.update(SparqlFiles.fillValues(own.files.read("annotation/no-grasp.ru"), "(?face ?noGrasp)",
                    List.of("(<http://kb.local/rest/kb/cad/cube-block.owl#Face1> false)")));
            assertEquals(grasps.size(), own.forPair("planning/grasps.rq", cube, PlanningStore.SCHUNK).size());
            // flag Face3 (x = 0) noGrasp: the cube's modes go at once, so nothing stale is read
            String face3 = "http://kb.local/rest/kb/cad/cube-block.owl#Face3";
            own.update(SparqlFiles.fillValues(own.files.read("annotation/no-grasp.ru"), "(?face ?noGrasp)", List.of("(<" + face3 + "> true)")));
            assertTrue(own.forPair("planning/grasps.rq", cube, PlanningStore.SCHUNK).isEmpty(), "stale modes removed");
            // planning again: the x pair is invalid now, the y pair still holds
            own.plan(cube, PlanningStore.SCHUNK);
            List<BindingSet> after = own.forPair("planning/grasps.rq", cube, PlanningStore.SCHUNK);
            assertFalse(after.isEmpty());
            for (BindingSet b : after) {
                assertFalse(b.getValue("condition").stringValue().contains("Face3"), "no grasp on the noGrasp face: " + b.getValue("pose"));
            }
            assertInRankOrder(after, false);
            Map<String, List<BindingSet>> modes = new LinkedHashMap<>();
            for (BindingSet b : own.forPair("planning/modes.rq", cube, PlanningStore.SCHUNK)) {
                modes.computeIfAbsent(b.getValue("mode").stringValue(), k -> new ArrayList<>()).add(b);
            }
            long invalid = modes.values().stream().filter(m -> !bool(m.get(0), "isValid")).count();
            assertEquals(1, invalid, "the pair with Face3 is invalid");
            assertTrue(modes.values().stream().filter(m -> !bool(m.get(0), "isValid"))
                    .allMatch(m -> m.get(0).getValue("reason").stringValue().equals("face " + face3 + " is noGrasp")));
            // the saved grasp comes back first when its mode is still valid (the same pose IRI), else it is not returned
            boolean onX = other.contains("Face3-Face4");
            assertEquals(!onX, bool(after.get(0), "selected"), "saved grasp " + other);
            if (!onX) {
                assertEquals(other, after.get(0).getValue("pose").stringValue());
            }
        }
    }

    /** Rows sorted by (selected first), mode rank, pose rank, and every pose collision-free of an executable mode. */
    private static void assertInRankOrder(List<BindingSet> rows, boolean firstSelected) {
        assertFalse(rows.isEmpty());
        for (int i = firstSelected ? 2 : 1; i < rows.size(); i++) {
            BindingSet a = rows.get(i - 1), b = rows.get(i);
            int ma = ((Literal) a.getValue("modeRank")).intValue(), mb = ((Literal) b.getValue("modeRank")).intValue();
            int pa = ((Literal) a.getValue("poseRank")).intValue(), pb = ((Literal) b.getValue("poseRank")).intValue();
            assertTrue(ma < mb || (ma == mb && pa < pb), "row " + i + " out of order");
            assertFalse(bool(b, "selected") && i > 0);
        }
    }
}
