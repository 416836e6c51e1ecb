package local.kb.grasp.poses;

/**
 * Exact overlap tests of convex pieces by the separating-axis theorem: a triangle against a
 * triangle, and a triangle swept along a straight line (a triangular prism, convex) against a
 * triangle. Touching is not overlapping: two pieces whose projections on some axis meet only at
 * their ends (within {@link #TOUCH} mm) are apart. That is what lets a finger pad lie on the face
 * it grasps (coplanar triangles meet at one value of their common normal) while any penetration
 * counts. Written without allocation: the planner runs millions of these per part.
 */
final class Separation {
    /** Contact tolerance in mm: overlaps up to this are touching (rounding of the placed meshes). */
    static final double TOUCH = 1e-6;

    /** Scratch per thread: the pieces' corners (up to 6) and edges (up to 4), flattened. */
    private static final ThreadLocal<double[][]> SCRATCH = ThreadLocal.withInitial(() -> new double[][] {
        new double[18], new double[9], new double[12], new double[9]});

    private Separation() {}

    /** Whether triangles {@code a} (9 doubles from {@code ai}) and {@code b} (from {@code bi}) overlap. */
    static boolean trianglesOverlap(double[] a, int ai, double[] b, int bi) {
        double[][] s = SCRATCH.get();
        double[] p = s[0], q = s[1], ea = s[2], eb = s[3];
        System.arraycopy(a, ai, p, 0, 9);
        System.arraycopy(b, bi, q, 0, 9);
        edges(p, ea);
        edges(q, eb);
        if (separatedByCross(ea, 0, ea, 3, p, 3, q) || separatedByCross(eb, 0, eb, 3, p, 3, q)) {
            return false;
        }
        for (int i = 0; i < 9; i += 3) {
            for (int j = 0; j < 9; j += 3) {
                if (separatedByCross(ea, i, eb, j, p, 3, q)) {
                    return false;
                }
            }
        }
        return true;
    }

    /**
     * Whether triangle {@code a} swept by {@code sweep} (all positions from a to a + sweep) overlaps
     * triangle {@code b}.
     */
    static boolean sweptTriangleOverlaps(double[] a, int ai, double[] sweep, double[] b, int bi) {
        double[][] s = SCRATCH.get();
        double[] p = s[0], q = s[1], ea = s[2], eb = s[3];
        System.arraycopy(a, ai, p, 0, 9);
        for (int i = 0; i < 9; i++) {
            p[9 + i] = p[i] + sweep[i % 3];
        }
        System.arraycopy(b, bi, q, 0, 9);
        edges(p, ea);
        ea[9] = sweep[0];
        ea[10] = sweep[1];
        ea[11] = sweep[2];
        edges(q, eb);
        // the triangle's normal first: it separates most far-off pairs
        if (separatedByCross(eb, 0, eb, 3, p, 6, q) || separatedByCross(ea, 0, ea, 3, p, 6, q)) {
            return false;
        }
        for (int i = 0; i < 9; i += 3) {
            if (separatedByCross(ea, i, ea, 9, p, 6, q)) {
                return false;
            }
        }
        for (int i = 0; i < 12; i += 3) {
            for (int j = 0; j < 9; j += 3) {
                if (separatedByCross(ea, i, eb, j, p, 6, q)) {
                    return false;
                }
            }
        }
        return true;
    }

    private static void edges(double[] t, double[] e) {
        for (int k = 0; k < 3; k++) {
            e[k] = t[3 + k] - t[k];
            e[3 + k] = t[6 + k] - t[3 + k];
            e[6 + k] = t[k] - t[6 + k];
        }
    }

    /**
     * Whether the axis u × v ({@code u} from {@code ui}, {@code v} from {@code vi}; degenerate
     * axes never separate) separates the {@code np} points {@code p} from the three points {@code q}.
     */
    private static boolean separatedByCross(double[] u, int ui, double[] v, int vi, double[] p, int np, double[] q) {
        double x = u[ui + 1] * v[vi + 2] - u[ui + 2] * v[vi + 1];
        double y = u[ui + 2] * v[vi] - u[ui] * v[vi + 2];
        double z = u[ui] * v[vi + 1] - u[ui + 1] * v[vi];
        double len = Math.sqrt(x * x + y * y + z * z);
        if (len < 1e-12) {
            return false;
        }
        x /= len;
        y /= len;
        z /= len;
        double minP = Double.POSITIVE_INFINITY, maxP = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < np * 3; i += 3) {
            double d = x * p[i] + y * p[i + 1] + z * p[i + 2];
            if (d < minP) minP = d;
            if (d > maxP) maxP = d;
        }
        double minQ = Double.POSITIVE_INFINITY, maxQ = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < 9; i += 3) {
            double d = x * q[i] + y * q[i + 1] + z * q[i + 2];
            if (d < minQ) minQ = d;
            if (d > maxQ) maxQ = d;
        }
        // apart, or meeting only at their ends: a flat triangle is a point on its own normal, which
        // lies strictly inside the other's interval when that one crosses it
        return maxP - minQ <= TOUCH || maxQ - minP <= TOUCH;
    }
}
