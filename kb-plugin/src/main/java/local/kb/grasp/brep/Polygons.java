package local.kb.grasp.brep;

import java.util.ArrayList;
import java.util.List;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;

/** The seam to JTS: 2D face regions, their areas and intersections. */
public final class Polygons {
    private static final GeometryFactory FACTORY = new GeometryFactory();
    /** A triangle thinner than this fraction of its longest edge squared is a sliver: dropped. */
    private static final double SLIVER = 1e-10;

    private Polygons() {}

    /**
     * The region covered by 2D triangles (flattened: a1, b1, a2, b2, a3, b3 per triangle): what
     * {@link #unionOfTriangles} gives, but built from the triangulation's boundary when that is
     * safe, which is linear in the number of triangles instead of an overlay of all of them
     * (a 3,000-sided cap: ~1 ms instead of ~200 ms).
     *
     * <p>Why it is exact: when every triangle has the same winding and each interior edge is
     * used once in each direction, the edges used only once are the boundary, and the number of
     * triangles covering a point is the winding number of that boundary. A valid polygon from
     * those rings has winding number 0 or 1 everywhere, so it is the union. Anything else
     * (mixed winding, a duplicated edge, rings that do not close or touch themselves, an invalid
     * result) falls back to the robust union.
     */
    public static Geometry regionOfTriangles(double[] xy) {
        if (xy.length / 6 > 2) {
            Geometry region = BoundaryRings.region(xy, FACTORY);
            if (region != null) {
                return region;
            }
        }
        return unionOfTriangles(xy);
    }

    /**
     * The region covered by 2D triangles (flattened: a1, b1, a2, b2, a3, b3 per triangle), as
     * one geometry. Triangles of a triangulation share edges exactly, so the union is cheap;
     * the robust overlay snaps when rounding would break it.
     */
    public static Geometry unionOfTriangles(double[] xy) {
        List<Geometry> triangles = new ArrayList<>(xy.length / 6);
        for (int i = 0; i + 5 < xy.length; i += 6) {
            if (!degenerate(xy, i)) {
                triangles.add(FACTORY.createPolygon(new Coordinate[] {
                        new Coordinate(xy[i], xy[i + 1]), new Coordinate(xy[i + 2], xy[i + 3]),
                        new Coordinate(xy[i + 4], xy[i + 5]), new Coordinate(xy[i], xy[i + 1])}));
            }
        }
        if (triangles.isEmpty()) {
            return FACTORY.createPolygon();
        }
        if (triangles.size() == 1) {
            return triangles.get(0);
        }
        if (triangles.size() == 2) {
            // Most faces of a part are quads split in two; their union needs no overlay.
            Geometry quad = quad(triangles.get(0).getCoordinates(), triangles.get(1).getCoordinates());
            if (quad != null) {
                return quad;
            }
        }
        return OverlayNGRobust.union(triangles, FACTORY);
    }

    /**
     * The quadrilateral of two triangles sharing an edge, with their third vertices on opposite
     * sides of it (so they do not overlap); null for any other pair.
     */
    private static Geometry quad(Coordinate[] t1, Coordinate[] t2) {
        for (int i = 0; i < 3; i++) {
            Coordinate p = t1[i], q = t1[(i + 1) % 3], r = t1[(i + 2) % 3];
            for (int j = 0; j < 3; j++) {
                Coordinate d = t2[(j + 2) % 3];
                boolean shared = t2[j].equals2D(q) && t2[(j + 1) % 3].equals2D(p)
                        || t2[j].equals2D(p) && t2[(j + 1) % 3].equals2D(q);
                if (shared && side(p, q, r) * side(p, q, d) < 0) {
                    return FACTORY.createPolygon(new Coordinate[] {r, p, d, q, r});
                }
            }
        }
        return null;
    }

    private static double side(Coordinate p, Coordinate q, Coordinate x) {
        return Math.signum((q.x - p.x) * (x.y - p.y) - (q.y - p.y) * (x.x - p.x));
    }

    private static boolean degenerate(double[] p, int i) {
        double ux = p[i + 2] - p[i], uy = p[i + 3] - p[i + 1];
        double vx = p[i + 4] - p[i], vy = p[i + 5] - p[i + 1];
        double wx = p[i + 4] - p[i + 2], wy = p[i + 5] - p[i + 3];
        double longest = Math.max(ux * ux + uy * uy, Math.max(vx * vx + vy * vy, wx * wx + wy * wy));
        return longest == 0 || Math.abs(ux * vy - uy * vx) <= SLIVER * longest;
    }

    /** Applies the affine map {@code {m00, m01, m02, m10, m11, m12}}. */
    public static Geometry transform(Geometry g, double[] m) {
        return new AffineTransformation(m[0], m[1], m[2], m[3], m[4], m[5]).transform(g);
    }

    /** The bounding box of a geometry's image under an affine map, without mapping the geometry. */
    public static Envelope transformedEnvelope(Geometry g, double[] m) {
        Envelope e = g.getEnvelopeInternal();
        Envelope out = new Envelope();
        for (double x : new double[] {e.getMinX(), e.getMaxX()}) {
            for (double y : new double[] {e.getMinY(), e.getMaxY()}) {
                out.expandToInclude(m[0] * x + m[1] * y + m[2], m[3] * x + m[4] * y + m[5]);
            }
        }
        return out;
    }

    /**
     * Intersections thinner than this (mm) are touching faces, not overlapping ones. Why: stored
     * coordinates are rounded (9 decimals in the generated parts, fewer in most CAD exports), so
     * faces that meet along an edge in the model overlap by a sliver a few 1e-9 mm wide in the
     * data: on a 3,000-sided prism 1,500 such slivers of ~3e-7 mm² each became conditions. A
     * micrometre's thousandth is far below any gripper's tolerance and far above the rounding.
     */
    static final double TOUCHING_WIDTH = 1e-6;

    /** Area of the intersection; 0 when the regions are disjoint or only touch (see {@link #TOUCHING_WIDTH}). */
    public static double intersectionArea(Geometry a, Geometry b) {
        if (!overlapsWithArea(a.getEnvelopeInternal(), b.getEnvelopeInternal())) {
            return 0.0;
        }
        if (a.isRectangle() && b.isRectangle()) {
            // Axis-aligned rectangles (box faces in a shared frame) are common: no overlay needed.
            Envelope common = a.getEnvelopeInternal().intersection(b.getEnvelopeInternal());
            return Math.min(common.getWidth(), common.getHeight()) <= TOUCHING_WIDTH ? 0.0 : common.getArea();
        }
        Geometry common = OverlayNGRobust.overlay(a, b, OverlayNG.INTERSECTION);
        double area = common.getArea();
        // a sliver's width is about its area over half its perimeter
        return area <= TOUCHING_WIDTH * common.getLength() / 2 ? 0.0 : area;
    }

    /** Whether two boxes share more than an edge or a corner. */
    public static boolean overlapsWithArea(Envelope a, Envelope b) {
        return Math.min(a.getMaxX(), b.getMaxX()) > Math.max(a.getMinX(), b.getMinX())
                && Math.min(a.getMaxY(), b.getMaxY()) > Math.max(a.getMinY(), b.getMinY());
    }
}
