package local.kb.grasp.brep;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Location;
import org.locationtech.jts.geom.Polygon;

/**
 * The region of a consistently wound 2D triangulation from its boundary edges (see
 * {@link Polygons#regionOfTriangles}); {@code null} whenever the shortcut is not provably the
 * union, so the caller falls back to the overlay.
 */
final class BoundaryRings {
    private BoundaryRings() {}

    /** A directed edge between two points, compared by exact coordinates (shared nodes project identically). */
    private record Edge(double ax, double ay, double bx, double by) {
        Edge reversed() {
            return new Edge(bx, by, ax, ay);
        }
    }

    private record Point(double x, double y) {}

    static Geometry region(double[] xy, GeometryFactory factory) {
        int sign = 0;
        Map<Edge, Boolean> boundary = new HashMap<>(xy.length);
        for (int i = 0; i + 5 < xy.length; i += 6) {
            double cross = (xy[i + 2] - xy[i]) * (xy[i + 5] - xy[i + 1]) - (xy[i + 3] - xy[i + 1]) * (xy[i + 4] - xy[i]);
            int s = cross > 0 ? 1 : cross < 0 ? -1 : 0;
            if (s == 0) {
                return null; // a degenerate triangle: let the union drop it
            }
            if (sign != 0 && s != sign) {
                return null; // mixed winding
            }
            sign = s;
            for (int k = 0; k < 3; k++) {
                int a = i + 2 * k, b = i + 2 * ((k + 1) % 3);
                Edge e = new Edge(xy[a], xy[a + 1], xy[b], xy[b + 1]);
                if (boundary.remove(e.reversed()) == null && boundary.put(e, Boolean.TRUE) != null) {
                    return null; // the same directed edge twice: overlapping triangles
                }
            }
        }
        List<LinearRing> rings = rings(boundary.keySet(), factory);
        if (rings == null) {
            return null;
        }
        // With the winding normalised to counter-clockwise, shells run counter-clockwise, holes clockwise.
        List<LinearRing> shells = new ArrayList<>();
        List<LinearRing> holes = new ArrayList<>();
        for (LinearRing ring : rings) {
            boolean ccw = Orientation.isCCW(ring.getCoordinateSequence());
            (ccw == (sign > 0) ? shells : holes).add(ring);
        }
        if (shells.isEmpty()) {
            return null;
        }
        Geometry region = shells.size() == 1
                ? factory.createPolygon(shells.get(0), holes.toArray(new LinearRing[0]))
                : assignHoles(shells, holes, factory);
        return region != null && region.isValid() ? region : null;
    }

    /** Chains the boundary edges into closed rings; null when a point starts two edges (pinched rings). */
    private static List<LinearRing> rings(Iterable<Edge> edges, GeometryFactory factory) {
        Map<Point, Point> next = new HashMap<>();
        for (Edge e : edges) {
            if (next.put(new Point(e.ax(), e.ay()), new Point(e.bx(), e.by())) != null) {
                return null;
            }
        }
        List<LinearRing> rings = new ArrayList<>();
        while (!next.isEmpty()) {
            Point start = next.keySet().iterator().next();
            List<Coordinate> ring = new ArrayList<>();
            Point p = start;
            do {
                ring.add(new Coordinate(p.x(), p.y()));
                Point q = next.remove(p);
                if (q == null) {
                    return null; // an open chain
                }
                p = q;
            } while (!p.equals(start));
            if (ring.size() < 3) {
                return null;
            }
            ring.add(new Coordinate(start.x(), start.y()));
            rings.add(factory.createLinearRing(ring.toArray(new Coordinate[0])));
        }
        return rings;
    }

    /** Several shells: each hole goes to the shell that contains it (a part face rarely has this). */
    private static Geometry assignHoles(List<LinearRing> shells, List<LinearRing> holes, GeometryFactory factory) {
        List<List<LinearRing>> holesOf = new ArrayList<>();
        List<IndexedPointInAreaLocator> locators = new ArrayList<>();
        for (LinearRing shell : shells) {
            holesOf.add(new ArrayList<>());
            locators.add(new IndexedPointInAreaLocator(factory.createPolygon(shell)));
        }
        for (LinearRing hole : holes) {
            Coordinate inside = hole.getCoordinateN(0);
            int owner = -1;
            for (int i = 0; i < shells.size(); i++) {
                if (locators.get(i).locate(inside) == Location.INTERIOR) {
                    if (owner >= 0) {
                        return null; // nested shells: leave it to the overlay
                    }
                    owner = i;
                }
            }
            if (owner < 0) {
                return null;
            }
            holesOf.get(owner).add(hole);
        }
        Polygon[] polygons = new Polygon[shells.size()];
        for (int i = 0; i < shells.size(); i++) {
            polygons[i] = factory.createPolygon(shells.get(i), holesOf.get(i).toArray(new LinearRing[0]));
        }
        return factory.createMultiPolygon(polygons);
    }
}
