package local.kb.grasp.robot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;

import org.apache.commons.math3.geometry.euclidean.threed.Rotation;
import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.junit.jupiter.api.Test;

/**
 * The UR5e's inverse kinematics against a forward kinematics of the test's own: the DH table
 * composed with commons-math3 rotations (not the class's matrices). Every solution put through it
 * gives the target flange pose within 0.01 mm and 0.01°; the configuration a target was made from
 * is among the solutions; a target beyond the arm's reach (≈ 850 mm) has none.
 */
class UrKinematicsTest {
    private final UrKinematics arm = new UrKinematics(UrKinematics.Dh.UR5E);

    private static Object[] flange(double[] q) {
        DhForwardKinematics.Pose p = DhForwardKinematics.flange(q);
        return new Object[] {p.rotation(), p.position()};
    }

    private static double[] matrix(Object[] f) {
        return new DhForwardKinematics.Pose((Rotation) f[0], (Vector3D) f[1]).matrix();
    }

    private static void assertSamePose(Object[] expected, Object[] actual, String what) {
        double mm = ((Vector3D) expected[1]).distance((Vector3D) actual[1]) * 1000;
        double degrees = Math.toDegrees(Rotation.distance((Rotation) expected[0], (Rotation) actual[0]));
        assertTrue(mm <= 0.01, what + ": " + mm + " mm off");
        assertTrue(degrees <= 0.01, what + ": " + degrees + "° off");
    }

    @Test
    void everySolutionReachesTheTargetAndTheConfigurationItCameFromIsOne() {
        Random random = new Random(17);
        int solved = 0;
        for (int n = 0; n < 200; n++) {
            double[] q = new double[6];
            for (int i = 0; i < 6; i++) {
                q[i] = (random.nextDouble() * 2 - 1) * Math.PI;
            }
            if (Math.abs(Math.sin(q[4])) < 0.05) {
                continue; // the wrist singularity: joints 4 and 6 turn about one axis, θ6 is a choice there
            }
            Object[] target = flange(q);
            List<double[]> solutions = arm.inverse(matrix(target));
            assertFalse(solutions.isEmpty(), "a pose the arm was put in is reachable");
            boolean found = false;
            for (double[] s : solutions) {
                assertSamePose(target, flange(s), "solution of configuration " + n);
                double worst = 0;
                for (int i = 0; i < 6; i++) {
                    worst = Math.max(worst, Math.abs(Math.IEEEremainder(s[i] - q[i], 2 * Math.PI)));
                }
                found |= worst < 1e-6;
            }
            assertTrue(found, "configuration " + n + " is among its solutions");
            assertTrue(solutions.size() <= 8);
            solved++;
        }
        assertTrue(solved > 150);
        // the figure for the IK target of docs/benchmarks.md (a demo part's ~50 poses, each at the grasp, the pre-grasp and the lift: ~150 calls); printed, not asserted
        double[] target = matrix(flange(new double[] {0.3, -1.2, 1.1, -0.6, 1.4, 0.2}));
        long t0 = System.nanoTime();
        for (int i = 0; i < 10_000; i++) {
            arm.inverse(target);
        }
        System.out.printf(java.util.Locale.ROOT, "UR5e inverse kinematics: %.1f us per pose (8 solutions), 150 poses %.2f ms%n",
                (System.nanoTime() - t0) / 1e3 / 10_000, (System.nanoTime() - t0) / 1e6 / 10_000 * 150);
    }

    @Test
    void theClassForwardKinematicsAgreesAndAFarTargetHasNoSolution() {
        double[] q = {0.3, -1.2, 1.1, -0.6, 1.4, 0.2};
        assertSamePose(flange(q), new Object[] {new Rotation(rows(arm.forward(q)), 1e-9), position(arm.forward(q))}, "forward");
        // straight up, the arm is 0.1625 + 0.425 + 0.3922 + 0.0997 = 1.0794 m tall along z: 1.2 m is beyond it
        double[] far = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1.2, 0, 0, 0, 1};
        assertEquals(0, arm.inverse(far).size());
        double[] sideways = {1, 0, 0, 1.0, 0, 1, 0, 0, 0, 0, 1, 0.2, 0, 0, 0, 1};
        assertEquals(0, arm.inverse(sideways).size(), "1 m from the base axis, beyond the 850 mm reach");
    }

    private static double[][] rows(double[] m) {
        return new double[][] {{m[0], m[1], m[2]}, {m[4], m[5], m[6]}, {m[8], m[9], m[10]}};
    }

    private static Vector3D position(double[] m) {
        return new Vector3D(m[3], m[7], m[11]);
    }

    /**
     * Manipulability against its closed form for this family (e.g. Hawkins 2013; the Jacobian's
     * determinant of a UR arm): |s3 s5 a2 a3 (c2 a2 + c23 a3 + s234 d5)|, zero at the elbow (θ3 = 0)
     * and wrist (θ5 = 0) singularities, and never above the bound the planner divides by.
     */
    @Test
    void manipulabilityIsTheJacobiansClosedForm() {
        double a2 = DhForwardKinematics.A[1], a3 = DhForwardKinematics.A[2], d5 = DhForwardKinematics.D[4];
        Random random = new Random(5);
        for (int n = 0; n < 100; n++) {
            double[] q = new double[6];
            for (int i = 0; i < 6; i++) {
                q[i] = (random.nextDouble() * 2 - 1) * Math.PI;
            }
            double expected = Math.abs(Math.sin(q[2]) * Math.sin(q[4]) * a2 * a3
                    * (Math.cos(q[1]) * a2 + Math.cos(q[1] + q[2]) * a3 + Math.sin(q[1] + q[2] + q[3]) * d5));
            assertEquals(expected, arm.manipulability(q), 1e-9, "configuration " + n);
            assertTrue(arm.manipulability(q) <= arm.manipulabilityBound() + 1e-12);
        }
        assertEquals(0, arm.manipulability(new double[] {0.3, -1.2, 0, -0.6, 1.4, 0.2}), 1e-12, "elbow stretched");
        assertEquals(0, arm.manipulability(new double[] {0.3, -1.2, 1.1, -0.6, 0, 0.2}), 1e-12, "wrist singular");
    }
}
