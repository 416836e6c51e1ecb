package local.kb.grasp.robot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;

import org.apache.commons.math3.geometry.euclidean.threed.Rotation;
import org.apache.commons.math3.geometry.euclidean.threed.RotationConvention;
import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.junit.jupiter.api.Test;

/**
 * The UR5e's inverse kinematics against a forward kinematics of the test's own: the DH table
 * composed with commons-math3 rotations (not the class's matrices). Every solution put through it
 * gives the target flange pose within 0.01 mm and 0.01°; the configuration a target was made from
 * is among the solutions; a target beyond the arm's reach (≈ 850 mm) has none.
 */
class UrKinematicsTest {
    private static final double[] D = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
    private static final double[] A = {0, -0.425, -0.3922, 0, 0, 0};
    private static final double[] ALPHA = {Math.PI / 2, 0, 0, Math.PI / 2, -Math.PI / 2, 0};

    private final UrKinematics arm = new UrKinematics(UrKinematics.Dh.UR5E);

    /** The flange: rotation and position (m), link by link: Rz(θ) then along z by d, along x by a, Rx(α). */
    private static Object[] flange(double[] q) {
        Rotation r = Rotation.IDENTITY;
        Vector3D p = Vector3D.ZERO;
        for (int i = 0; i < 6; i++) {
            r = r.compose(new Rotation(Vector3D.PLUS_K, q[i], RotationConvention.VECTOR_OPERATOR), RotationConvention.VECTOR_OPERATOR);
            p = p.add(r.applyTo(new Vector3D(A[i], 0, D[i])));
            r = r.compose(new Rotation(Vector3D.PLUS_I, ALPHA[i], RotationConvention.VECTOR_OPERATOR), RotationConvention.VECTOR_OPERATOR);
        }
        return new Object[] {r, p};
    }

    private static double[] matrix(Object[] f) {
        Rotation r = (Rotation) f[0];
        Vector3D p = (Vector3D) f[1];
        double[][] m = r.getMatrix();
        return new double[] {m[0][0], m[0][1], m[0][2], p.getX(), m[1][0], m[1][1], m[1][2], p.getY(), m[2][0], m[2][1], m[2][2], p.getZ(), 0, 0, 0, 1};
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
        // the figure for issue 19's target (a demo part's ~50 poses, each at the grasp, the pre-grasp and the lift: ~150 calls); printed, not asserted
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
}
