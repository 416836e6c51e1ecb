package local.kb.grasp.poses;

/**
 * A triangle mesh (flattened: 9 doubles per triangle, wound outwards) with a bounding-volume
 * hierarchy of axis-aligned boxes, for the collision checks of the pose planner: which
 * triangles of a part a placed (or swept) gripper triangle overlaps, whether a point lies inside
 * the part, how far a point is from it. Built once per part and reused for every candidate pose.
 */
public final class TriangleMesh {
    private static final int LEAF = 4;
    /** An irrational-ish direction for the inside test: it hits no edge of an axis-aligned part. */
    private static final double[] RAY = Vec.unit(Vec.of(0.5773, 0.5787, 0.5761));

    private final double[] t;
    private final int count;
    /** Triangle order of the hierarchy's leaves. */
    private final int[] order;
    /** Per node: min x y z, max x y z. */
    private double[] box;
    /** Per node: first index into {@link #order} and count for leaves (count > 0), else left child and -1. */
    private int[] nodeStart;
    private int[] nodeCount;
    private int nodes;

    public TriangleMesh(double[] triangles) {
        this.t = triangles;
        this.count = triangles.length / 9;
        this.order = new int[count];
        for (int i = 0; i < count; i++) {
            order[i] = i;
        }
        int capacity = Math.max(1, 2 * count);
        box = new double[capacity * 6];
        nodeStart = new int[capacity];
        nodeCount = new int[capacity];
        double[] centroids = new double[count * 3];
        for (int i = 0; i < count; i++) {
            for (int k = 0; k < 3; k++) {
                centroids[i * 3 + k] = (t[i * 9 + k] + t[i * 9 + 3 + k] + t[i * 9 + 6 + k]) / 3;
            }
        }
        if (count > 0) {
            build(0, count, centroids);
        }
    }

    public double[] triangles() {
        return t;
    }

    private volatile double[] corners;

    /** The distinct corners of the triangles, flattened (x y z …). */
    double[] corners() {
        double[] c = corners;
        if (c == null) {
            java.util.LinkedHashSet<java.util.List<Double>> seen = new java.util.LinkedHashSet<>();
            for (int i = 0; i < t.length; i += 3) {
                seen.add(java.util.List.of(t[i], t[i + 1], t[i + 2]));
            }
            c = new double[seen.size() * 3];
            int k = 0;
            for (java.util.List<Double> p : seen) {
                c[k++] = p.get(0);
                c[k++] = p.get(1);
                c[k++] = p.get(2);
            }
            corners = c;
        }
        return c;
    }

    public int triangleCount() {
        return count;
    }

    private int build(int from, int to, double[] centroids) {
        int node = nodes++;
        double[] b = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
            Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int i = from; i < to; i++) {
            int tri = order[i];
            for (int v = 0; v < 3; v++) {
                for (int k = 0; k < 3; k++) {
                    double c = t[tri * 9 + v * 3 + k];
                    b[k] = Math.min(b[k], c);
                    b[k + 3] = Math.max(b[k + 3], c);
                }
            }
        }
        System.arraycopy(b, 0, box, node * 6, 6);
        if (to - from <= LEAF) {
            nodeStart[node] = from;
            nodeCount[node] = to - from;
            return node;
        }
        int axis = 0;
        for (int k = 1; k < 3; k++) {
            if (b[k + 3] - b[k] > b[axis + 3] - b[axis]) {
                axis = k;
            }
        }
        int mid = (from + to) >>> 1;
        select(from, to - 1, mid, axis, centroids);
        nodeCount[node] = -1;
        build(from, mid, centroids);
        nodeStart[node] = build(mid, to, centroids); // right child; the left one is node + 1
        return node;
    }

    /** Quickselect on the centroids' coordinate {@code axis}: the median split of the hierarchy. */
    private void select(int lo, int hi, int k, int axis, double[] centroids) {
        while (lo < hi) {
            double pivot = centroids[order[(lo + hi) >>> 1] * 3 + axis];
            int i = lo, j = hi;
            while (i <= j) {
                while (centroids[order[i] * 3 + axis] < pivot) i++;
                while (centroids[order[j] * 3 + axis] > pivot) j--;
                if (i <= j) {
                    int s = order[i];
                    order[i] = order[j];
                    order[j] = s;
                    i++;
                    j--;
                }
            }
            if (k <= j) {
                hi = j;
            } else if (k >= i) {
                lo = i;
            } else {
                return;
            }
        }
    }

    /** Smallest and largest coordinates of all vertices: {min x, y, z, max x, y, z}. */
    public double[] bounds() {
        return count == 0 ? new double[6] : java.util.Arrays.copyOf(box, 6);
    }

    /** Whether triangle {@code q} (9 doubles from {@code qi}) overlaps any triangle of this mesh. */
    boolean overlapsTriangle(double[] q, int qi) {
        double[] b = boundsOf(q, qi, null);
        return anyInBox(b, tri -> Separation.trianglesOverlap(q, qi, t, tri * 9));
    }

    /** Whether triangle {@code q} swept by {@code sweep} overlaps any triangle of this mesh. */
    boolean sweptTriangleOverlaps(double[] q, int qi, double[] sweep) {
        double[] b = boundsOf(q, qi, sweep);
        return anyInBox(b, tri -> Separation.sweptTriangleOverlaps(q, qi, sweep, t, tri * 9));
    }

    private static double[] boundsOf(double[] q, int qi, double[] sweep) {
        double[] b = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
            Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int v = 0; v < 3; v++) {
            for (int k = 0; k < 3; k++) {
                double c = q[qi + v * 3 + k];
                b[k] = Math.min(b[k], c);
                b[k + 3] = Math.max(b[k + 3], c);
                if (sweep != null) {
                    b[k] = Math.min(b[k], c + sweep[k]);
                    b[k + 3] = Math.max(b[k + 3], c + sweep[k]);
                }
            }
        }
        return b;
    }

    private interface TriangleTest {
        boolean hit(int triangle);
    }

    private boolean anyInBox(double[] q, TriangleTest test) {
        if (count == 0) {
            return false;
        }
        int[] stack = new int[64];
        int top = 0;
        stack[top++] = 0;
        double e = Separation.TOUCH;
        while (top > 0) {
            int node = stack[--top];
            int o = node * 6;
            if (box[o] > q[3] + e || box[o + 3] < q[0] - e || box[o + 1] > q[4] + e || box[o + 4] < q[1] - e
                    || box[o + 2] > q[5] + e || box[o + 5] < q[2] - e) {
                continue;
            }
            if (nodeCount[node] > 0) {
                for (int i = nodeStart[node], end = i + nodeCount[node]; i < end; i++) {
                    if (test.hit(order[i])) {
                        return true;
                    }
                }
            } else {
                if (top + 2 > stack.length) {
                    stack = java.util.Arrays.copyOf(stack, stack.length * 2);
                }
                stack[top++] = node + 1;
                stack[top++] = nodeStart[node];
            }
        }
        return false;
    }

    /**
     * Whether the point lies inside this (closed) mesh: the parity of the crossings of a ray. Points
     * on the surface may go either way; callers test points well inside a piece.
     */
    public boolean contains(double[] p) {
        int crossings = 0;
        int[] stack = new int[64];
        int top = 0;
        if (count == 0) {
            return false;
        }
        stack[top++] = 0;
        while (top > 0) {
            int node = stack[--top];
            if (!rayHitsBox(p, node * 6)) {
                continue;
            }
            if (nodeCount[node] > 0) {
                for (int i = nodeStart[node], end = i + nodeCount[node]; i < end; i++) {
                    if (rayHitsTriangle(p, order[i] * 9)) {
                        crossings++;
                    }
                }
            } else {
                if (top + 2 > stack.length) {
                    stack = java.util.Arrays.copyOf(stack, stack.length * 2);
                }
                stack[top++] = node + 1;
                stack[top++] = nodeStart[node];
            }
        }
        return (crossings & 1) == 1;
    }

    private boolean rayHitsBox(double[] p, int o) {
        double tmin = 0, tmax = Double.POSITIVE_INFINITY;
        for (int k = 0; k < 3; k++) {
            double inv = 1 / RAY[k];
            double t0 = (box[o + k] - p[k]) * inv, t1 = (box[o + k + 3] - p[k]) * inv;
            if (t0 > t1) {
                double s = t0;
                t0 = t1;
                t1 = s;
            }
            tmin = Math.max(tmin, t0);
            tmax = Math.min(tmax, t1);
            if (tmin > tmax) {
                return false;
            }
        }
        return true;
    }

    /** Möller–Trumbore, forward hits only. */
    private boolean rayHitsTriangle(double[] p, int i) {
        double[] v0 = Vec.at(t, i), e1 = Vec.sub(Vec.at(t, i + 3), v0), e2 = Vec.sub(Vec.at(t, i + 6), v0);
        double[] h = Vec.cross(RAY, e2);
        double a = Vec.dot(e1, h);
        if (Math.abs(a) < 1e-15) {
            return false;
        }
        double f = 1 / a;
        double[] s = Vec.sub(p, v0);
        double u = f * Vec.dot(s, h);
        if (u < 0 || u > 1) {
            return false;
        }
        double[] qv = Vec.cross(s, e1);
        double v = f * Vec.dot(RAY, qv);
        if (v < 0 || u + v > 1) {
            return false;
        }
        return f * Vec.dot(e2, qv) > 0;
    }

    /** Distance from the point to the mesh, or {@code cap} when it is further than that. */
    public double distance(double[] p, double cap) {
        return distance(p, cap, NO_RANGES);
    }

    private static final int[] NO_RANGES = {};

    /**
     * The distance from {@code p} to the mesh (capped), leaving out the triangles in the ranges
     * {@code {first, end, first, end, …}}: the clearance of a gripper away from the faces it touches.
     */
    public double distance(double[] p, double cap, int[] excluded) {
        double best = cap;
        if (count == 0) {
            return best;
        }
        int[] stack = new int[64];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            int node = stack[--top];
            if (boxDistance(p, node * 6) >= best) {
                continue;
            }
            if (nodeCount[node] > 0) {
                for (int i = nodeStart[node], end = i + nodeCount[node]; i < end; i++) {
                    if (excluded.length == 0 || !in(order[i], excluded)) {
                        best = Math.min(best, pointTriangleDistance(p, t, order[i] * 9));
                    }
                }
            } else {
                if (top + 2 > stack.length) {
                    stack = java.util.Arrays.copyOf(stack, stack.length * 2);
                }
                stack[top++] = node + 1;
                stack[top++] = nodeStart[node];
            }
        }
        return best;
    }

    private double boxDistance(double[] p, int o) {
        double s = 0;
        for (int k = 0; k < 3; k++) {
            double d = Math.max(Math.max(box[o + k] - p[k], 0), p[k] - box[o + k + 3]);
            s += d * d;
        }
        return Math.sqrt(s);
    }

    /** Distance from a point to a triangle (closest point by Voronoi regions, Ericson 5.1.5), without allocation. */
    static double pointTriangleDistance(double[] p, double[] t, int i) {
        double ax = t[i], ay = t[i + 1], az = t[i + 2];
        double abx = t[i + 3] - ax, aby = t[i + 4] - ay, abz = t[i + 5] - az;
        double acx = t[i + 6] - ax, acy = t[i + 7] - ay, acz = t[i + 8] - az;
        double apx = p[0] - ax, apy = p[1] - ay, apz = p[2] - az;
        double d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
        double cx, cy, cz;
        if (d1 <= 0 && d2 <= 0) {
            return dist(p, ax, ay, az);
        }
        double bpx = p[0] - t[i + 3], bpy = p[1] - t[i + 4], bpz = p[2] - t[i + 5];
        double d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
        if (d3 >= 0 && d4 <= d3) {
            return dist(p, t[i + 3], t[i + 4], t[i + 5]);
        }
        double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            double v = d1 / (d1 - d3);
            return dist(p, ax + v * abx, ay + v * aby, az + v * abz);
        }
        double cpx = p[0] - t[i + 6], cpy = p[1] - t[i + 7], cpz = p[2] - t[i + 8];
        double d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
        if (d6 >= 0 && d5 <= d6) {
            return dist(p, t[i + 6], t[i + 7], t[i + 8]);
        }
        double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            double w = d2 / (d2 - d6);
            return dist(p, ax + w * acx, ay + w * acy, az + w * acz);
        }
        double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
            double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            double bx = t[i + 3], by = t[i + 4], bz = t[i + 5];
            return dist(p, bx + w * (t[i + 6] - bx), by + w * (t[i + 7] - by), bz + w * (t[i + 8] - bz));
        }
        double denom = 1 / (va + vb + vc);
        double v = vb * denom, w = vc * denom;
        cx = ax + abx * v + acx * w;
        cy = ay + aby * v + acy * w;
        cz = az + abz * v + acz * w;
        return dist(p, cx, cy, cz);
    }

    private static double dist(double[] p, double x, double y, double z) {
        double dx = p[0] - x, dy = p[1] - y, dz = p[2] - z;
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    private static boolean in(int triangle, int[] ranges) {
        for (int r = 0; r < ranges.length; r += 2) {
            if (triangle >= ranges[r] && triangle < ranges[r + 1]) {
                return true;
            }
        }
        return false;
    }

    /** Whether any triangle's box of this mesh meets the box {min x y z, max x y z}: a cheap first look. */
    boolean touchesBox(double[] q) {
        return anyInBox(q, tri -> true);
    }

    /**
     * A point inside the closed mesh near its first triangle: that triangle's centroid moved
     * {@code depth} mm against its outward normal. The witness of the containment checks.
     */
    double[] innerPoint(double depth) {
        double[] a = Vec.at(t, 0), b = Vec.at(t, 3), c = Vec.at(t, 6);
        double[] n = Vec.unit(Vec.cross(Vec.sub(b, a), Vec.sub(c, a)));
        double[] centroid = Vec.scale(Vec.add(a, Vec.add(b, c)), 1.0 / 3);
        return Vec.addScaled(centroid, n, -depth);
    }

    /** The volume (mm³) the closed mesh bounds: signed tetrahedra from the origin. */
    public double volume() {
        double volume = 0;
        for (int i = 0; i < count * 9; i += 9) {
            volume += Vec.dot(Vec.at(t, i), Vec.cross(Vec.at(t, i + 3), Vec.at(t, i + 6))) / 6;
        }
        return volume;
    }

    /**
     * The centre of mass of the solid the closed mesh bounds (uniform density: signed tetrahedra
     * from the origin); the vertices' mean when the mesh encloses no volume.
     */
    public double[] centreOfMass() {
        double volume = 0;
        double[] moment = new double[3];
        double[] mean = new double[3];
        for (int i = 0; i < count * 9; i += 9) {
            double[] a = Vec.at(t, i), b = Vec.at(t, i + 3), c = Vec.at(t, i + 6);
            double v = Vec.dot(a, Vec.cross(b, c)) / 6;
            volume += v;
            for (int k = 0; k < 3; k++) {
                moment[k] += v * (a[k] + b[k] + c[k]) / 4;
                mean[k] += (a[k] + b[k] + c[k]) / (3.0 * count);
            }
        }
        return Math.abs(volume) < 1e-9 ? mean : Vec.scale(moment, 1 / volume);
    }
}
