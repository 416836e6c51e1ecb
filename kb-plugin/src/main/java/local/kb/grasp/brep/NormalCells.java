package local.kb.grasp.brep;

import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;

/**
 * The candidate search for antiparallel planar faces, so that pairing is a hash join and not
 * a comparison of every face with every face (sparql/annotation/10-planar-faces.ru).
 *
 * <p>Each face's unit outward normal u falls into a cubic cell of width w per axis. A partner
 * within the tolerance angle t has an outward normal v with |v − (−u)| ≤ c = 2·sin(t/2), so
 * per axis each component of v differs from −u's by at most c. With w ≥ 2c it lies in the
 * cell of −u or in the neighbour on the side −u's component is nearer to: 2 × 2 × 2 cells.
 * One side of the join emits those 8 cells ({@link #partnerCell}), the other its own cell
 * ({@link #cell}); the exact angle test ({@link #antiparallelGap}) follows on the candidates.
 */
public final class NormalCells {
    /** A little over 2c, so that rounding at a cell border cannot lose a partner. */
    private static final double MARGIN = 1.01;

    private NormalCells() {}

    static double width(double toleranceDegrees) {
        if (!(toleranceDegrees > 0 && toleranceDegrees < 90)) {
            throw new FaceGeometryException("tolerance must be between 0 and 90 degrees, not " + toleranceDegrees);
        }
        return 2 * 2 * Math.sin(Math.toRadians(toleranceDegrees) / 2) * MARGIN;
    }

    /** The cell of the face's outward normal, as text "i j k". */
    public static String cell(FaceGeometry face, double toleranceDegrees) {
        double w = width(toleranceDegrees);
        Vector3D u = face.outwardNormal();
        return key(cellIndex(u.getX(), w), cellIndex(u.getY(), w), cellIndex(u.getZ(), w));
    }

    /**
     * Corner {@code k} (0..7) of the 2 × 2 × 2 cells where the outward normal of a partner of
     * {@code face} can lie: bit 0, 1, 2 of k step to the nearer neighbour in x, y, z.
     */
    public static String partnerCell(FaceGeometry face, double toleranceDegrees, int k) {
        if (k < 0 || k > 7) {
            throw new FaceGeometryException("corner must be 0..7, not " + k);
        }
        double w = width(toleranceDegrees);
        Vector3D minusU = face.outwardNormal().negate();
        return key(near(minusU.getX(), w, (k & 1) != 0), near(minusU.getY(), w, (k & 2) != 0),
                near(minusU.getZ(), w, (k & 4) != 0));
    }

    /**
     * Signed distance of the two faces' planes along the mean outward normal of the first,
     * (p2 − p1)·(u1 − u2)/2: positive when the second face lies in front of the first, i.e. the
     * faces face each other. An error when the outward normals are not antiparallel within the
     * tolerance, so that a query's BIND stays unbound for every non-pair.
     */
    public static double antiparallelGap(FaceGeometry first, FaceGeometry second, double toleranceDegrees) {
        width(toleranceDegrees); // validates the tolerance
        Vector3D u1 = first.outwardNormal();
        Vector3D u2 = second.outwardNormal();
        if (!(-u1.dotProduct(u2) > Math.cos(Math.toRadians(toleranceDegrees)))) {
            throw new FaceGeometryException("faces " + first.name() + " and " + second.name()
                    + " are not antiparallel within " + toleranceDegrees + " degrees");
        }
        return second.planePoint().subtract(first.planePoint()).dotProduct(u1.subtract(u2)) / 2;
    }

    private static long cellIndex(double component, double w) {
        return (long) Math.floor(component / w);
    }

    private static long near(double component, double w, boolean step) {
        double scaled = component / w;
        long cell = (long) Math.floor(scaled);
        return step ? cell + (scaled - cell >= 0.5 ? 1 : -1) : cell;
    }

    private static String key(long i, long j, long k) {
        return i + " " + j + " " + k;
    }
}
