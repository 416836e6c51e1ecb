package local.kb.grasp.poses;

/**
 * A rigid transformation as the knowledge base writes it: a 4×4 matrix, row-major, millimetres,
 * {@code a14 a24 a34} the translation (docs/design.md {@code cad:TransformationMatrix}). Immutable.
 */
public final class Rigid {
    public static final Rigid IDENTITY = new Rigid(new double[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});

    private final double[] m;

    private Rigid(double[] m) {
        this.m = m;
    }

    /** From the 16 entries a11 … a44 (row-major); a missing matrix is the identity. */
    public static Rigid of(double[] rowMajor) {
        if (rowMajor.length != 16) {
            throw new IllegalArgumentException("a transformation has 16 entries, not " + rowMajor.length);
        }
        return new Rigid(rowMajor.clone());
    }

    public static Rigid translation(double[] t) {
        return new Rigid(new double[] {1, 0, 0, t[0], 0, 1, 0, t[1], 0, 0, 1, t[2], 0, 0, 0, 1});
    }

    /** The rotation whose columns are {@code x y z} (unit, orthogonal), then the translation {@code t}. */
    public static Rigid fromColumns(double[] x, double[] y, double[] z, double[] t) {
        return new Rigid(new double[] {x[0], y[0], z[0], t[0], x[1], y[1], z[1], t[1], x[2], y[2], z[2], t[2], 0, 0, 0, 1});
    }

    /** Entry a(row+1)(col+1), rows and columns from 0. */
    public double get(int row, int col) {
        return m[row * 4 + col];
    }

    /** The 16 entries, row-major (a copy). */
    public double[] entries() {
        return m.clone();
    }

    public Rigid then(Rigid inner) {
        double[] r = new double[16];
        double[] b = inner.m;
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                r[i * 4 + j] = m[i * 4] * b[j] + m[i * 4 + 1] * b[4 + j] + m[i * 4 + 2] * b[8 + j] + m[i * 4 + 3] * b[12 + j];
            }
        }
        return new Rigid(r);
    }

    /** This transformation after a translation by {@code t} in the outer frame. */
    public Rigid translated(double[] t) {
        double[] r = m.clone();
        r[3] += t[0];
        r[7] += t[1];
        r[11] += t[2];
        return new Rigid(r);
    }

    /** The inverse of this rigid transformation (rotation transposed). */
    public Rigid inverse() {
        double[] r = {m[0], m[4], m[8], 0, m[1], m[5], m[9], 0, m[2], m[6], m[10], 0, 0, 0, 0, 1};
        for (int i = 0; i < 3; i++) {
            r[i * 4 + 3] = -(r[i * 4] * m[3] + r[i * 4 + 1] * m[7] + r[i * 4 + 2] * m[11]);
        }
        return new Rigid(r);
    }

    public double[] point(double[] p) {
        return new double[] {
            m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3],
            m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7],
            m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11]};
    }

    public double[] direction(double[] d) {
        return new double[] {
            m[0] * d[0] + m[1] * d[1] + m[2] * d[2],
            m[4] * d[0] + m[5] * d[1] + m[6] * d[2],
            m[8] * d[0] + m[9] * d[1] + m[10] * d[2]};
    }

    /** Applies this transformation to flattened points (x y z …) into a new array. */
    public double[] points(double[] flat) {
        double[] out = new double[flat.length];
        for (int i = 0; i + 2 < flat.length; i += 3) {
            double x = flat[i], y = flat[i + 1], z = flat[i + 2];
            out[i] = m[0] * x + m[1] * y + m[2] * z + m[3];
            out[i + 1] = m[4] * x + m[5] * y + m[6] * z + m[7];
            out[i + 2] = m[8] * x + m[9] * y + m[10] * z + m[11];
        }
        return out;
    }
}
