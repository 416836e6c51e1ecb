package local.kb.grasp.poses;

/** Small vector helpers on {@code double[3]}: the collision loops avoid object churn. */
final class Vec {
    private Vec() {}

    static double[] of(double x, double y, double z) {
        return new double[] {x, y, z};
    }

    static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    static double[] add(double[] a, double[] b) {
        return new double[] {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
    }

    static double[] sub(double[] a, double[] b) {
        return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    static double[] scale(double[] a, double s) {
        return new double[] {a[0] * s, a[1] * s, a[2] * s};
    }

    static double[] addScaled(double[] a, double[] b, double s) {
        return new double[] {a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s};
    }

    static double norm(double[] a) {
        return Math.sqrt(dot(a, a));
    }

    static double[] unit(double[] a) {
        double n = norm(a);
        if (n < 1e-12) {
            throw new IllegalArgumentException("zero vector");
        }
        return scale(a, 1 / n);
    }

    static double[] neg(double[] a) {
        return new double[] {-a[0], -a[1], -a[2]};
    }

    /** A unit vector perpendicular to the unit vector {@code n}. */
    static double[] perpendicular(double[] n) {
        double[] helper = Math.abs(n[0]) < 0.9 ? of(1, 0, 0) : of(0, 1, 0);
        return unit(cross(n, helper));
    }

    /** {@code v} rotated by {@code angle} about the unit axis {@code k} (Rodrigues). */
    static double[] rotate(double[] v, double[] k, double angle) {
        double c = Math.cos(angle), s = Math.sin(angle);
        double[] kxv = cross(k, v);
        double kv = dot(k, v);
        return new double[] {
            v[0] * c + kxv[0] * s + k[0] * kv * (1 - c),
            v[1] * c + kxv[1] * s + k[1] * kv * (1 - c),
            v[2] * c + kxv[2] * s + k[2] * kv * (1 - c)};
    }

    static double[] at(double[] flat, int i) {
        return new double[] {flat[i], flat[i + 1], flat[i + 2]};
    }
}
