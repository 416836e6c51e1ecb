package local.kb.grasp.poses;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.apache.commons.math3.geometry.euclidean.threed.Rotation;
import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.query.BindingSet;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import local.kb.grasp.robot.DhForwardKinematics;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * The demo workcell's UR5e in planning, on a real repository: every joint
 * configuration stored with a pose, put through the test's own forward kinematics of the
 * published DH table, gives the stored gripper pose in the workcell (the base at the table's
 * origin, the gripper straight on the flange, as workcell.ttl states: checked here), the pre-grasp
 * pose 40 mm back along the approach and the lift 100 mm up; the part stands with its centre of
 * mass over the default pick location (450, 0); moved 1,500 mm away it has no executable mode and
 * says why, moved back it has them again.
 */
class ArmReachTest {
    private static final String CUBE = PlanningStore.GRASP + "CubeBlock";
    private static PlanningStore store;

    @BeforeAll
    static void plan() {
        store = new PlanningStore();
        store.plan(CUBE, PlanningStore.SCHUNK);
    }

    @AfterAll
    static void close() {
        store.close();
    }

    private static double d(BindingSet b, String name) {
        return ((Literal) b.getValue(name)).doubleValue();
    }

    private static double[] matrix(BindingSet b, String prefix) {
        double[] m = new double[16];
        for (int i = 0; i < 12; i++) {
            m[i] = d(b, prefix + (i / 4 + 1) + (i % 4 + 1));
        }
        m[15] = 1;
        return m;
    }

    @Test
    void theDemoArmStandsAtTheTablesOriginWithTheGripperStraightOnItsFlange() {
        String q = """
            PREFIX swdl: <http://kb.local/rest/kb/swdl.owl#>
            PREFIX wc: <http://kb.local/rest/kb/workcell.owl#>
            SELECT ?node ?p ?v WHERE {
              VALUES ?node { wc:Table wc:RobotMountJoint wc:UR5e <http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox> }
              ?node swdl:transformation ?m . ?m ?p ?v . FILTER (STRSTARTS(STR(?p), "http://kb.local/rest/kb/cad.owl#a"))
            }""";
        List<BindingSet> rows = store.select(q);
        assertEquals(4 * 16, rows.size());
        for (BindingSet b : rows) {
            String entry = b.getValue("p").stringValue().replaceAll(".*#a", "");
            double expected = entry.charAt(0) == entry.charAt(1) ? 1 : 0;
            assertEquals(expected, d(b, "v"), 1e-12, b.toString());
        }
    }

    @Test
    void everyStoredConfigurationGivesTheStoredPoseThroughTheTestsOwnKinematics() {
        List<BindingSet> grasps = store.forPair("planning/grasps.rq", CUBE, PlanningStore.SCHUNK);
        assertFalse(grasps.isEmpty());
        Map<String, Map<String, double[]>> stages = new HashMap<>();
        for (BindingSet b : store.forPair("planning/configurations.rq", CUBE, PlanningStore.SCHUNK)) {
            double[] q = stages.computeIfAbsent(b.getValue("pose").stringValue(), k -> new HashMap<>())
                    .computeIfAbsent(b.getValue("stage").stringValue(), k -> new double[6]);
            q[((Literal) b.getValue("jointIndex")).intValue() - 1] = d(b, "radians");
        }
        for (BindingSet b : grasps) {
            assertEquals("true", b.getValue("reachable").stringValue());
            double[] w = matrix(b, "w"), g = matrix(b, "a");
            double[] q = new double[6];
            for (int i = 0; i < 6; i++) {
                q[i] = d(b, "q" + (i + 1));
            }
            DhForwardKinematics.Pose inWorkcell = DhForwardKinematics.Pose.of(w, 1000);
            assertClose(inWorkcell, DhForwardKinematics.flange(q), "grasp of " + b.getValue("pose"));
            Map<String, double[]> byStage = stages.get(b.getValue("pose").stringValue());
            assertEquals(3, byStage.size());
            assertTrue(java.util.Arrays.equals(q, byStage.get("grasp")), "grasps.rq and configurations.rq agree");
            // the object's frame in the workcell's: W · G⁻¹; the approach (object frame) turned into it
            Rotation objectToWorkcell = inWorkcell.rotation().applyTo(DhForwardKinematics.Pose.of(g, 1000).rotation().revert());
            Vector3D approach = objectToWorkcell.applyTo(new Vector3D(d(b, "approachX"), d(b, "approachY"), d(b, "approachZ")));
            Vector3D pre = inWorkcell.position().subtract(approach.scalarMultiply(d(b, "approachDistance") / 1000));
            assertClose(new DhForwardKinematics.Pose(inWorkcell.rotation(), pre), DhForwardKinematics.flange(byStage.get("preGrasp")), "pre-grasp");
            Vector3D retreat = objectToWorkcell.applyTo(new Vector3D(d(b, "retreatX"), d(b, "retreatY"), d(b, "retreatZ")));
            assertEquals(1, retreat.getZ(), 1e-9, "the retreat lifts: the table's +z");
            assertEquals(100, d(b, "retreatDistance"), 1e-9);
            Vector3D lifted = inWorkcell.position().add(new Vector3D(0, 0, 0.1));
            assertClose(new DhForwardKinematics.Pose(inWorkcell.rotation(), lifted), DhForwardKinematics.flange(byStage.get("lift")), "lift");
        }
        // the part's centre of mass (a box: the mean of its corners) stands over the default pick location
        BindingSet first = grasps.get(0);
        double[] w = matrix(first, "w"), g = matrix(first, "a");
        Vector3D centre = centreOfVertices();
        // object point → gripper frame (G⁻¹) → workcell (W)
        DhForwardKinematics.Pose gp = DhForwardKinematics.Pose.of(g, 1), wp = DhForwardKinematics.Pose.of(w, 1);
        Vector3D inGripper = gp.rotation().applyInverseTo(centre.subtract(gp.position()));
        Vector3D inWorkcell = wp.rotation().applyTo(inGripper).add(wp.position());
        assertEquals(450, inWorkcell.getX(), 1e-6);
        assertEquals(0, inWorkcell.getY(), 1e-6);
    }

    @Test
    void aPartMovedBeyondTheReachHasNoExecutableModeAndSaysWhyMovedBackItHas() {
        try (PlanningStore far = new PlanningStore()) {
            far.plan(CUBE, PlanningStore.SCHUNK);
            movePart(far, 1500, 0, 30);
            assertTrue(far.select("PREFIX grasp: <" + PlanningStore.GRASP + "> SELECT ?m WHERE { ?m grasp:forObject <" + CUBE + "> }").isEmpty(),
                    "moving the part drops its plans");
            far.plan(CUBE, PlanningStore.SCHUNK);
            List<BindingSet> modes = far.select("PREFIX grasp: <" + PlanningStore.GRASP + "> SELECT ?m ?e (GROUP_CONCAT(?r) AS ?why) WHERE { ?m grasp:forObject <"
                    + CUBE + "> ; grasp:isValid true ; grasp:isExecutable ?e . OPTIONAL { ?m grasp:reason ?r } } GROUP BY ?m ?e");
            assertFalse(modes.isEmpty());
            int beyond = 0;
            for (BindingSet b : modes) {
                assertEquals("false", b.getValue("e").stringValue(), b.toString());
                beyond += b.getValue("why").stringValue().contains("beyond its 850 mm reach") ? 1 : 0;
            }
            assertTrue(beyond > 0, "the reach is the reason: " + modes);
            assertTrue(far.forPair("planning/grasps.rq", CUBE, PlanningStore.SCHUNK).isEmpty());
            movePart(far, 450, 0, 0);
            far.plan(CUBE, PlanningStore.SCHUNK);
            assertFalse(far.forPair("planning/grasps.rq", CUBE, PlanningStore.SCHUNK).isEmpty(), "reachable again");
            // deleting the part deletes where it stood, and the plans' arm configurations
            String ns = "http://kb.local/rest/kb/cad/cube-block.owl#";
            far.update(SparqlFiles.fillValues(far.files.read("parts/delete.ru"), "?object", List.of("<" + CUBE + ">")));
            assertTrue(far.select("SELECT ?s WHERE { ?s ?p ?o FILTER (STRSTARTS(STR(?s), \"" + ns + "\")) } LIMIT 3").isEmpty(),
                    "nothing of the part is left");
            assertTrue(far.select("PREFIX swdl: <http://kb.local/rest/kb/swdl.owl#> SELECT ?c WHERE { ?c a swdl:JointConfiguration } LIMIT 1").isEmpty());
        }
    }

    private static void movePart(PlanningStore s, double x, double y, double turnDegrees) {
        s.update(SparqlFiles.fillValues(s.files.read("parts/set-pick-location.ru"), "(?object ?x ?y ?turn)",
                List.of("(<" + CUBE + "> " + x + " " + y + " " + turnDegrees + ")")));
    }

    private static Vector3D centreOfVertices() {
        List<BindingSet> rows = store.select("""
            PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
            PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>
            SELECT DISTINCT ?x ?y ?z WHERE {
              <%s> smerobotics:shape/cad:contains/cad:boundedBy/cad:contains ?face .
              ?face cad:boundedBy/cad:contains/cad:boundedBy/cad:representedBy ?p .
              ?p cad:x ?x ; cad:y ?y ; cad:z ?z .
            }""".formatted(CUBE));
        assertEquals(8, rows.size(), "a box has 8 corners");
        Vector3D sum = Vector3D.ZERO;
        for (BindingSet b : rows) {
            sum = sum.add(new Vector3D(d(b, "x"), d(b, "y"), d(b, "z")));
        }
        return sum.scalarMultiply(1.0 / rows.size());
    }

    private static void assertClose(DhForwardKinematics.Pose expected, DhForwardKinematics.Pose actual, String what) {
        double[] off = expected.distance(actual);
        assertTrue(off[0] <= 0.01, what + ": " + off[0] + " mm off");
        assertTrue(off[1] <= 0.01, what + ": " + off[1] + "° off");
    }
}
