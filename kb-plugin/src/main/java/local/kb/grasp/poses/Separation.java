package local.kb.grasp.poses;

/**
 * Exact overlap tests of convex pieces by the separating-axis theorem: a triangle against a
 * triangle, and a triangle swept along a straight line (a triangular prism, convex) against a
 * triangle. Touching is not overlapping: two pieces whose projections on some axis share at most
 * {@link #TOUCH} mm are apart. That is what lets a finger pad lie on the face it grasps (coplanar
 * triangles overlap by nothing along their common normal) while any penetration counts.
 */
final class Separation {
    /** Contact tolerance in mm: overlaps up to this are touching (rounding of the placed meshes). */
    static final double TOUCH = 1e-6;

    private Separation() {}

    /** Whether triangles {@code a} (9 doubles from {@code ai}) and {@code b} (from {@code bi}) overlap. */
    static boolean trianglesOverlap(double[] a, int ai, double[] b, int bi) {
        double[] a0 = Vec.at(a, ai), a1 = Vec.at(a, ai + 3), a2 = Vec.at(a, ai + 6);
        double[] b0 = Vec.at(b, bi), b1 = Vec.at(b, bi + 3), b2 = Vec.at(b, bi + 6);
        double[][] pa = {a0, a1, a2}, pb = {b0, b1, b2};
        double[][] ea = {Vec.sub(a1, a0), Vec.sub(a2, a1), Vec.sub(a0, a2)};
        double[][] eb = {Vec.sub(b1, b0), Vec.sub(b2, b1), Vec.sub(b0, b2)};
        if (separates(Vec.cross(ea[0], ea[1]), pa, pb) || separates(Vec.cross(eb[0], eb[1]), pa, pb)) {
            return false;
        }
        for (double[] e : ea) {
            for (double[] f : eb) {
                if (separates(Vec.cross(e, f), pa, pb)) {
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
        double[] a0 = Vec.at(a, ai), a1 = Vec.at(a, ai + 3), a2 = Vec.at(a, ai + 6);
        double[][] prism = {a0, a1, a2, Vec.add(a0, sweep), Vec.add(a1, sweep), Vec.add(a2, sweep)};
        double[] b0 = Vec.at(b, bi), b1 = Vec.at(b, bi + 3), b2 = Vec.at(b, bi + 6);
        double[][] pb = {b0, b1, b2};
        double[][] ea = {Vec.sub(a1, a0), Vec.sub(a2, a1), Vec.sub(a0, a2), sweep};
        double[][] eb = {Vec.sub(b1, b0), Vec.sub(b2, b1), Vec.sub(b0, b2)};
        if (separates(Vec.cross(ea[0], ea[1]), prism, pb) || separates(Vec.cross(eb[0], eb[1]), prism, pb)) {
            return false;
        }
        for (int i = 0; i < 3; i++) {
            if (separates(Vec.cross(ea[i], sweep), prism, pb)) {
                return false;
            }
        }
        for (double[] e : ea) {
            for (double[] f : eb) {
                if (separates(Vec.cross(e, f), prism, pb)) {
                    return false;
                }
            }
        }
        return true;
    }

    /** Whether the axis (any length; degenerate ones never separate) separates the two point sets. */
    private static boolean separates(double[] axis, double[][] p, double[][] q) {
        double len = Vec.norm(axis);
        if (len < 1e-12) {
            return false;
        }
        double minP = Double.POSITIVE_INFINITY, maxP = Double.NEGATIVE_INFINITY;
        for (double[] v : p) {
            double d = Vec.dot(axis, v) / len;
            minP = Math.min(minP, d);
            maxP = Math.max(maxP, d);
        }
        double minQ = Double.POSITIVE_INFINITY, maxQ = Double.NEGATIVE_INFINITY;
        for (double[] v : q) {
            double d = Vec.dot(axis, v) / len;
            minQ = Math.min(minQ, d);
            maxQ = Math.max(maxQ, d);
        }
        // apart, or meeting only at their ends: a flat triangle is a point on its own normal, which
        // lies strictly inside the other's interval when that one crosses it
        return maxP - minQ <= TOUCH || maxQ - minP <= TOUCH;
    }
}
