package local.kb.grasp.brep;

import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.ArrayRealVector;
import org.apache.commons.math3.linear.DecompositionSolver;
import org.apache.commons.math3.linear.LUDecomposition;
import org.apache.commons.math3.linear.RealVector;

/**
 * The 2D coordinate frame of a plane: an origin (a point of the face) and two orthonormal
 * in-plane axes u, v chosen from the normal alone (any frame serves: areas and overlaps do
 * not depend on it; for an axis-parallel normal the axes are axis-parallel too, which keeps
 * box faces rectangles in their frame).
 * A 3D point P is written as {@code origin + a·u + b·v + c·n} by solving that 3×3 system
 * (LU, as the thesis's listing 5.13); (a, b) are its 2D coordinates. Dropping c makes this
 * the orthographic projection along the normal, so points off the plane (a parallel face)
 * land where they would be seen from straight above.
 */
public final class PlanarProjection {
    private static final double TINY = 1e-12;

    private final Vector3D origin;
    private final Vector3D u;
    private final Vector3D v;
    private final Vector3D normal;
    private final DecompositionSolver solver;

    private PlanarProjection(Vector3D origin, Vector3D u, Vector3D v, Vector3D normal) {
        this.origin = origin;
        this.u = u;
        this.v = v;
        this.normal = normal;
        Array2DRowRealMatrix frame = new Array2DRowRealMatrix(new double[][] {
                {u.getX(), v.getX(), normal.getX()},
                {u.getY(), v.getY(), normal.getY()},
                {u.getZ(), v.getZ(), normal.getZ()}}, false);
        this.solver = new LUDecomposition(frame).getSolver();
    }

    /** The frame of a plane through {@code origin}. */
    public static PlanarProjection of(Surface.Plane plane, Vector3D origin) {
        Vector3D n = plane.normal();
        if (n == null || n.getNorm() < TINY) {
            throw new FaceGeometryException("plane has no (or a zero) normal");
        }
        n = n.normalize();
        Vector3D u = n.orthogonal();
        return new PlanarProjection(origin, u, Vector3D.crossProduct(n, u), n);
    }

    /** Unit normal of the frame (the surface normal, not the face's outward one). */
    public Vector3D normal() {
        return normal;
    }

    /** The 3D point of the plane with 2D coordinates (a, b): {@code origin + a·u + b·v}. */
    public Vector3D point(double a, double b) {
        return origin.add(a, u).add(b, v);
    }

    /** 2D coordinates (a, b) of a 3D point. */
    public double[] project(double x, double y, double z) {
        RealVector d = new ArrayRealVector(new double[] {
                x - origin.getX(), y - origin.getY(), z - origin.getZ()}, false);
        RealVector abc = solver.solve(d);
        return new double[] {abc.getEntry(0), abc.getEntry(1)};
    }

    /** Projects flattened 3D points (x, y, z, ...) to flattened 2D points (a, b, ...). */
    public double[] project(double[] points3d) {
        double[] out = new double[points3d.length / 3 * 2];
        for (int i = 0, j = 0; i + 2 < points3d.length; i += 3, j += 2) {
            double[] ab = project(points3d[i], points3d[i + 1], points3d[i + 2]);
            out[j] = ab[0];
            out[j + 1] = ab[1];
        }
        return out;
    }

    /**
     * The affine map {@code {m00, m01, m02, m10, m11, m12}} taking 2D coordinates in this frame
     * to 2D coordinates in {@code target}'s frame (orthographic projection onto the target's
     * plane). Lets a face's region, built once in its own frame, be reused against any other
     * face instead of re-projecting and re-unioning its triangles for every pair.
     */
    public double[] affineInto(PlanarProjection target) {
        double[] o = target.project(origin.getX(), origin.getY(), origin.getZ());
        Vector3D pu = origin.add(u);
        Vector3D pv = origin.add(v);
        double[] a = target.project(pu.getX(), pu.getY(), pu.getZ());
        double[] b = target.project(pv.getX(), pv.getY(), pv.getZ());
        return new double[] {a[0] - o[0], b[0] - o[0], o[0], a[1] - o[1], b[1] - o[1], o[1]};
    }
}
