package local.kb.grasp.queries;

import static local.kb.grasp.queries.DemoKnowledgeBase.GRASP;
import static local.kb.grasp.queries.DemoKnowledgeBase.SCHUNK;
import static local.kb.grasp.queries.DemoKnowledgeBase.VACUUM;
import static local.kb.grasp.queries.DemoKnowledgeBase.face;
import static local.kb.grasp.queries.DemoKnowledgeBase.object;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.planning.GraspMode;
import local.kb.grasp.planning.GraspPlanner;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * Matching, value checks, noGrasp and feasibility ranking for both demo grippers.
 * Expected values by hand: the gripper ranges of docs/demo-parts.md and the conditions
 * worked out in {@link AnnotationTest}; score = 1 - |v - mean| / mean, mean = (min+max)/2.
 */
class MatchingTest {
    private static final String FROM_OUTSIDE = GRASP + "PlanarParallelFromOutsideGrasp-SchunkWSG50-110";
    private static final String FROM_INSIDE = GRASP + "PlanarParallelFromInsideGrasp-SchunkWSG50-110";
    private static final String CYLINDER_INSIDE = GRASP + "CylindricalParallelFromInsideGrasp-SchunkWSG50-110";
    private static final String V_NOTCH = GRASP + "VShapedNotchFromOutsideGrasp-SchunkWSG50-110";
    private static final String PADS_ON_CYLINDER = GRASP + "PlanarParallelOnCylinderFromOutsideGrasp-SchunkWSG50-110";
    private static final String SUCTION = GRASP + "PlanarSurfaceVacuumSuctionGrasp-SC30";

    /** Annotated once for the read-only tests; tests that change data make their own. */
    private static DemoKnowledgeBase shared;
    private DemoKnowledgeBase kb;
    private Annotator annotator;
    private GraspPlanner planner;

    @BeforeAll
    static void annotateShared() {
        shared = annotated();
    }

    @AfterAll
    static void closeShared() {
        shared.close();
    }

    @BeforeEach
    void useShared() {
        use(shared);
    }

    @AfterEach
    void closeOwn() {
        if (kb != shared) {
            kb.close();
        }
    }

    private static DemoKnowledgeBase annotated() {
        DemoKnowledgeBase fresh = new DemoKnowledgeBase();
        new Annotator(fresh.connection, fresh.files).annotateAll();
        return fresh;
    }

    /** Switches this test to its own knowledge base, for tests that change data. */
    private void use(DemoKnowledgeBase base) {
        kb = base;
        annotator = new Annotator(kb.connection, kb.files);
        planner = new GraspPlanner(kb.connection, kb.files);
    }

    private static double score(double value, double min, double max) {
        double mean = (min + max) / 2;
        return 1 - Math.abs(value - mean) / mean;
    }

    private static List<GraspMode> valid(List<GraspMode> modes) {
        return modes.stream().filter(GraspMode::valid).collect(Collectors.toList());
    }

    @Test
    void cubeBlockWithSchunk() {
        List<GraspMode> modes = planner.plan(object("CubeBlock"), SCHUNK);
        assertEquals(3, modes.size(), modes::toString);
        for (GraspMode m : modes) {
            assertTrue(m.valid(), m::toString);
            assertEquals(FROM_OUTSIDE, m.capability());
            assertEquals(score(50, 0, 110), m.score().getAsDouble(), 1e-9);
            assertEquals(2, m.faces().size());
        }
    }

    @Test
    void noGraspFaceInvalidatesItsMatchesWithReason() {
        use(annotated());
        annotator.setNoGrasp(Map.of(face("cube-block", 1), true));
        List<GraspMode> modes = planner.plan(object("CubeBlock"), SCHUNK);
        assertEquals(2, valid(modes).size());
        GraspMode invalid = modes.get(2);
        assertFalse(invalid.valid());
        assertEquals("http://kb.local/rest/kb/cad/cube-block.owl#TwoParallelPlanarFacesOutwards_Face1-Face2", invalid.condition());
        assertEquals(List.of("face " + face("cube-block", 1) + " is noGrasp"), invalid.reasons());

        List<GraspMode> suction = planner.plan(object("CubeBlock"), VACUUM);
        assertEquals(5, valid(suction).size());

        // clearing the flag makes the match valid again
        annotator.setNoGrasp(Map.of(face("cube-block", 1), false));
        assertEquals(3, valid(planner.plan(object("CubeBlock"), SCHUNK)).size());
    }

    @Test
    void graspDevObjMatchesEveryCapabilityAndRanksByScore() {
        List<GraspMode> modes = planner.plan(object("GraspDevObj"), SCHUNK);
        assertEquals(10, modes.size(), modes::toString);
        assertEquals(10, valid(modes).size(), modes::toString);
        List<Double> expectedRanking = List.of(
                score(20, 3.6, 30),        // V-notch on the half cylinder r=20
                score(40, 0, 110),         // outside, y faces 40 apart
                score(20, 0.5, 55),        // flat pads on the half cylinder r=20 (diameter within 0–110)
                score(30, 0, 110), score(30, 0, 110),
                score(20, 20, 130), score(20, 20, 130), // inside the window, on the range's lower bound
                score(8, 8, 63),           // cylindrical inside the bore r=8, lower bound
                score(10, 0, 110), score(10, 0, 110));
        List<Double> actual = modes.stream().map(m -> m.score().getAsDouble()).collect(Collectors.toList());
        for (int i = 0; i < expectedRanking.size(); i++) {
            assertEquals(expectedRanking.get(i), actual.get(i), 1e-9, "rank " + i + " of " + actual);
        }
        assertEquals(V_NOTCH, modes.get(0).capability());
        assertEquals(List.of(face("grasp-dev-obj", 6)), List.copyOf(modes.get(0).faces()));
        assertEquals(PADS_ON_CYLINDER, modes.get(2).capability());
        assertEquals(CYLINDER_INSIDE, modes.get(7).capability());
        assertEquals(2, modes.stream().filter(m -> m.capability().equals(FROM_INSIDE)).count());
    }

    @Test
    void valueOutsideRangeIsInvalidWithValueAndRange() {
        List<GraspMode> modes = planner.plan(object("SlottedBlock"), SCHUNK);
        assertEquals(7, valid(modes).size(), modes::toString);
        List<GraspMode> invalid = modes.stream().filter(m -> !m.valid()).collect(Collectors.toList());
        assertEquals(1, invalid.size());
        assertEquals(FROM_INSIDE, invalid.get(0).capability());   // the slot is 10 wide, the fingers need 20
        String reason = invalid.get(0).reasons().get(0);
        assertTrue(reason.contains("distanceEuclidean") && reason.contains("10") && reason.contains("[20"), reason);
    }

    @Test
    void bearingRingAndFlangedShaft() {
        List<GraspMode> ring = planner.plan(object("BearingRing"), SCHUNK);
        assertEquals(4, valid(ring).size(), ring::toString);
        // the flat pads on the ring's outside (r = 30) first, then the pins in its bore (r = 20)
        assertEquals(score(30, 0.5, 55), ring.get(0).score().getAsDouble(), 1e-9);
        assertEquals(PADS_ON_CYLINDER, ring.get(0).capability());
        assertEquals(score(20, 8, 63), ring.get(1).score().getAsDouble(), 1e-9);
        assertEquals(CYLINDER_INSIDE, ring.get(1).capability());

        // flange r = 30 and shaft r = 10: pads and notch on each, the two discs 70 apart (outside)
        List<GraspMode> shaft = planner.plan(object("FlangedShaft"), SCHUNK);
        assertEquals(6, valid(shaft).size(), shaft::toString);
        assertEquals(score(30, 0.5, 55), shaft.get(0).score().getAsDouble(), 1e-9);
        assertEquals(score(70, 0, 110), shaft.get(1).score().getAsDouble(), 1e-9);
    }

    @Test
    void vacuumCheckWithoutFeasibilityMethodStillApplies() {
        List<GraspMode> slotted = planner.plan(object("SlottedBlock"), VACUUM);
        // faces of 400 and 600 mm² are smaller than the cup (pi * 15² = 706.9 mm²)
        assertEquals(7, valid(slotted).size(), slotted::toString);
        assertEquals(3, slotted.size() - valid(slotted).size());
        for (GraspMode m : slotted) {
            assertEquals(SUCTION, m.capability());
            assertTrue(m.score().isEmpty(), "no feasibility method, no score");
        }
        List<GraspMode> shaft = planner.plan(object("FlangedShaft"), VACUUM);
        assertEquals(2, valid(shaft).size(), shaft::toString);
    }

    @Test
    void missingValueFailsTheCheck() {
        use(annotated());
        String condition = "http://kb.local/rest/kb/cad/cube-block.owl#PlanarFaceOutwards_Face3";
        kb.connection.prepareUpdate("PREFIX cad: <http://kb.local/rest/kb/cad.owl#> DELETE WHERE { <" + condition + "> cad:area ?a }")
                .execute();
        List<GraspMode> modes = planner.plan(object("CubeBlock"), VACUUM);
        GraspMode m = modes.stream().filter(x -> x.condition().equals(condition)).findFirst().orElseThrow();
        assertFalse(m.valid());
        assertTrue(m.reasons().get(0).contains("missing"), m.reasons()::toString);
    }

    @Test
    void everyMatchRowHasValuePassesCheckBound() {
        String query = SparqlFiles.appendValues(kb.files.read("planning/matches.rq"), "(?object ?gripper)",
                List.of("(<" + object("GraspDevObj") + "> <" + SCHUNK + ">)"));
        List<BindingSet> rows = QueryResults.asList(kb.connection.prepareTupleQuery(query).evaluate());
        // 10 matches, each capability has one value check and no face is noGrasp: one row each
        assertEquals(10, rows.size());
        for (BindingSet row : rows) {
            assertTrue(row.hasBinding("valuePassesCheck"), row::toString);
            assertTrue(row.hasBinding("graspCapI") && row.hasBinding("geoCondI") && row.hasBinding("matchingGeoCond"));
        }
    }
}
