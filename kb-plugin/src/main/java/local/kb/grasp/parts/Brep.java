package local.kb.grasp.parts;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.triangulate.polygon.ConstrainedDelaunayTriangulator;

/**
 * A small boundary-representation model plus its builder: vertices and edges are shared
 * between adjacent faces (deduplicated by coordinates), faces are planar or cylindrical,
 * every face is triangulated at construction with triangles wound around its outward normal.
 *
 * <pre>
 * Brep b = new Brep();
 * Brep.Edge c0 = b.circle(Vec3.ZERO, Vec3.Z, Vec3.X, 20);
 * b.planarFace(Vec3.Z.neg(), false, Vec3.ZERO, List.of(List.of(c0)));
 * </pre>
 */
public final class Brep {
    /** Circles and arcs are sampled with this many segments per full turn. */
    public static final int SEGMENTS_PER_TURN = 128;

    private final Map<String, Vertex> vertices = new HashMap<>();
    private final Map<String, Edge> edges = new HashMap<>();
    private final List<Face> faces = new ArrayList<>();
    /** Segments per full turn of this solid's circles and arcs (finer for benchmark parts). */
    private final int segmentsPerTurn;

    public Brep() {
        this(SEGMENTS_PER_TURN);
    }

    public Brep(int segmentsPerTurn) {
        if (segmentsPerTurn < 3) throw new IllegalArgumentException("a circle needs at least 3 segments");
        this.segmentsPerTurn = segmentsPerTurn;
    }

    // ------------------------------------------------------------------ model

    public static final class Vertex {
        public final Vec3 p;
        Vertex(Vec3 p) { this.p = p; }
    }

    /** An edge: a line between two vertices or a circular arc (closed circle: start == end). */
    public abstract static class Edge {
        public final Vertex start;
        public final Vertex end;
        /** Sample points from start to end, inclusive (closed circle: last == first). */
        public final List<Vec3> samples;

        Edge(Vertex start, Vertex end, List<Vec3> samples) {
            this.start = start;
            this.end = end;
            this.samples = Collections.unmodifiableList(samples);
        }

        public boolean isClosed() { return start == end; }
    }

    public static final class LineEdge extends Edge {
        LineEdge(Vertex a, Vertex b) { super(a, b, List.of(a.p, b.p)); }
        public Vec3 direction() { return end.p.sub(start.p).normalize(); }
    }

    public static final class ArcEdge extends Edge {
        public final Vec3 center, axis, xDir, yDir;
        public final double radius;

        ArcEdge(Vertex a, Vertex b, List<Vec3> samples, Vec3 center, Vec3 axis, Vec3 xDir, Vec3 yDir, double radius) {
            super(a, b, samples);
            this.center = center;
            this.axis = axis;
            this.xDir = xDir;
            this.yDir = yDir;
            this.radius = radius;
        }
    }

    /** Surface of a face: a plane or a cylinder, with a right-handed frame (z = normal / axis). */
    public sealed interface Surface permits PlaneSurface, CylinderSurface {}

    /** {@code normal} is the surface normal (= the face's outward normal only for forward faces). */
    public record PlaneSurface(Vec3 position, Vec3 normal, Vec3 xDir, Vec3 yDir) implements Surface {}

    /** The surface normal points radially away from the axis. */
    public record CylinderSurface(Vec3 position, Vec3 axis, Vec3 xDir, Vec3 yDir, double radius) implements Surface {}

    public static final class Face {
        public final Surface surface;
        public final boolean forward;
        /** Wires: the first is the outer boundary, further ones are holes. */
        public final List<List<Edge>> wires;
        /** Triangles wound counter-clockwise about the outward normal. */
        public final List<Vec3[]> triangles;

        Face(Surface surface, boolean forward, List<List<Edge>> wires, List<Vec3[]> triangles) {
            this.surface = surface;
            this.forward = forward;
            this.wires = wires;
            this.triangles = triangles;
        }

        /** Sum of the triangle areas. */
        public double triangulatedArea() {
            double a = 0;
            for (Vec3[] t : triangles) a += t[1].sub(t[0]).cross(t[2].sub(t[0])).norm() / 2;
            return a;
        }
    }

    public List<Face> faces() { return Collections.unmodifiableList(faces); }

    /** The 1-based face, as numbered in the generated files. */
    public Face face(int number) { return faces.get(number - 1); }

    // ------------------------------------------------------------------ vertices and edges

    public Vertex vertex(Vec3 p) {
        Vec3 r = p.rounded();
        return vertices.computeIfAbsent(r.key(), k -> new Vertex(r));
    }

    /** The straight edge between a and b (shared with any face that asks for the same pair). */
    public Edge line(Vec3 a, Vec3 b) {
        Vertex va = vertex(a), vb = vertex(b);
        if (va == vb) throw new IllegalArgumentException("degenerate line at " + a);
        String k1 = va.p.key(), k2 = vb.p.key();
        String key = "L|" + (k1.compareTo(k2) < 0 ? k1 + "|" + k2 : k2 + "|" + k1);
        return edges.computeIfAbsent(key, k -> new LineEdge(va, vb));
    }

    /** A full circle about {@code axis} through {@code center}; its one vertex is at center + r·xDir. */
    public Edge circle(Vec3 center, Vec3 axis, Vec3 xDir, double r) {
        return arc(center, axis, xDir, r, 0, 2 * Math.PI);
    }

    /**
     * The arc of radius r about {@code axis} from angle a0 to a1 (radians, a1 &gt; a0, measured from
     * xDir towards axis × xDir). A sweep of 2π gives a closed circle.
     */
    public Edge arc(Vec3 center, Vec3 axis, Vec3 xDir, double r, double a0, double a1) {
        if (!(a1 > a0)) throw new IllegalArgumentException("arc needs a1 > a0");
        Vec3 z = axis.normalize();
        Vec3 x = xDir.sub(z.scale(xDir.dot(z))).normalize();
        Vec3 y = z.cross(x);
        double sweep = a1 - a0;
        boolean closed = Math.abs(sweep - 2 * Math.PI) < 1e-12;
        int n = Math.max(1, (int) Math.round(segmentsPerTurn * sweep / (2 * Math.PI)));
        List<Vec3> pts = new ArrayList<>(n + 1);
        for (int i = 0; i <= n; i++) {
            double t = a0 + sweep * i / n;
            pts.add(center.add(x.scale(r * Math.cos(t))).add(y.scale(r * Math.sin(t))).rounded());
        }
        if (closed) pts.set(n, pts.get(0));
        Vertex va = vertex(pts.get(0));
        Vertex vb = closed ? va : vertex(pts.get(n));
        pts.set(0, va.p);
        pts.set(n, vb.p);
        String mid = pts.get(n / 2 == 0 ? 0 : n / 2).key();
        String k1 = va.p.key(), k2 = vb.p.key();
        String key = "A|" + center.rounded().key() + "|" + Num.fmt(r) + "|"
                + (k1.compareTo(k2) < 0 ? k1 + "|" + k2 : k2 + "|" + k1) + "|" + (closed ? "closed" : mid);
        Vec3 c = center.rounded();
        return edges.computeIfAbsent(key, k -> new ArcEdge(va, vb, pts, c, z.rounded(), x.rounded(), y.rounded(), r));
    }

    // ------------------------------------------------------------------ faces

    /**
     * A planar face. {@code outward} is the face's outward normal; a reversed face stores the
     * opposite surface normal and hasForwardOrientation false. Loops: outer boundary first, then holes;
     * each loop is a list of edges in boundary order (the direction of each edge is inferred).
     * {@code origin} (the plane's position) may be null: then the first vertex of the outer loop.
     */
    public Face planarFace(Vec3 outward, boolean reversed, Vec3 origin, List<List<Edge>> loops) {
        Vec3 n = outward.normalize();
        Vec3 sn = reversed ? n.neg() : n;
        List<List<Vec3>> rings = new ArrayList<>();
        for (List<Edge> loop : loops) rings.add(polyline(loop));
        Edge first = loops.get(0).get(0);
        Vec3 xd = first instanceof ArcEdge a ? a.xDir : ((LineEdge) first).direction();
        Vec3 x = xd.sub(sn.scale(xd.dot(sn))).normalize().rounded();
        Vec3 y = sn.cross(x).rounded();
        Vec3 o = origin != null ? origin.rounded() : rings.get(0).get(0);
        List<Vec3[]> tris = triangulatePlanar(rings, o, x, y, n);
        Face f = new Face(new PlaneSurface(o, sn.rounded(), x, y), !reversed, copy(loops), tris);
        faces.add(f);
        return f;
    }

    /** Convenience: a planar face bounded by the straight polygon through {@code corners}. */
    public Face polygonFace(Vec3 outward, boolean reversed, Vec3... corners) {
        List<Edge> loop = new ArrayList<>();
        for (int i = 0; i < corners.length; i++) loop.add(line(corners[i], corners[(i + 1) % corners.length]));
        return planarFace(outward, reversed, null, List.of(loop));
    }

    /**
     * A cylindrical face between two parallel arcs (or full circles) {@code bottom} and {@code top} of
     * the same radius and angular extent. {@code outwardFromAxis}: the material is inside (a shaft,
     * forward face) or outside (a bore, reversed face). For arcs pass the two straight side edges
     * (the one at the arcs' end first, then the one at their start); for full circles pass the seam.
     */
    public Face cylindricalFace(Vec3 axisPoint, Vec3 axis, Vec3 xDir, double r, boolean outwardFromAxis,
                                Edge bottom, Edge top, Edge... sides) {
        Vec3 z = axis.normalize();
        Vec3 x = xDir.sub(z.scale(xDir.dot(z))).normalize();
        Vec3 y = z.cross(x);
        List<Vec3> bs = bottom.samples;
        List<Vec3> ts = new ArrayList<>(top.samples);
        if (bs.size() != ts.size()) throw new IllegalArgumentException("arcs differ in sampling");
        if (bs.size() > 2 && bs.get(1).sub(ts.get(1)).norm() > bs.get(1).sub(ts.get(ts.size() - 2)).norm()) {
            Collections.reverse(ts);
        }
        List<Vec3[]> tris = new ArrayList<>();
        Vec3 ap = axisPoint.rounded();
        for (int i = 0; i + 1 < bs.size(); i++) {
            Vec3 b0 = bs.get(i), b1 = bs.get(i + 1), t0 = ts.get(i), t1 = ts.get(i + 1);
            addOriented(tris, b0, b1, t1, radialOut(ap, z, b0, b1, t1, outwardFromAxis));
            addOriented(tris, b0, t1, t0, radialOut(ap, z, b0, t1, t0, outwardFromAxis));
        }
        List<Edge> wire = new ArrayList<>();
        wire.add(bottom);
        if (sides.length == 1) {
            wire.add(sides[0]);
            wire.add(top);
        } else if (sides.length == 2) {
            wire.add(sides[0]);
            wire.add(top);
            wire.add(sides[1]);
        } else {
            throw new IllegalArgumentException("a cylindrical face needs a seam or two side edges");
        }
        Face f = new Face(new CylinderSurface(ap, z.rounded(), x.rounded(), y.rounded(), r),
                outwardFromAxis, List.of(List.copyOf(wire)), tris);
        faces.add(f);
        return f;
    }

    private static Vec3 radialOut(Vec3 ap, Vec3 z, Vec3 a, Vec3 b, Vec3 c, boolean outward) {
        Vec3 m = a.add(b).add(c).scale(1.0 / 3);
        Vec3 d = m.sub(ap);
        Vec3 radial = d.sub(z.scale(d.dot(z)));
        return outward ? radial : radial.neg();
    }

    private static void addOriented(List<Vec3[]> tris, Vec3 a, Vec3 b, Vec3 c, Vec3 outward) {
        Vec3 n = b.sub(a).cross(c.sub(a));
        if (n.norm() < 1e-12) throw new IllegalStateException("degenerate triangle at " + a);
        tris.add(n.dot(outward) >= 0 ? new Vec3[] {a, b, c} : new Vec3[] {a, c, b});
    }

    private static List<List<Edge>> copy(List<List<Edge>> loops) {
        List<List<Edge>> out = new ArrayList<>();
        for (List<Edge> l : loops) out.add(List.copyOf(l));
        return List.copyOf(out);
    }

    /** The closed polyline (without repeating its first point) of a loop of edges. */
    static List<Vec3> polyline(List<Edge> loop) {
        List<Vec3> pts = new ArrayList<>();
        if (loop.size() == 1) {
            Edge e = loop.get(0);
            if (!e.isClosed()) throw new IllegalArgumentException("single open edge is no loop");
            pts.addAll(e.samples.subList(0, e.samples.size() - 1));
            return pts;
        }
        Edge e0 = loop.get(0), e1 = loop.get(1);
        Vertex current = (e0.end == e1.start || e0.end == e1.end) ? e0.start : e0.end;
        Vertex startV = current;
        for (Edge e : loop) {
            List<Vec3> s = new ArrayList<>(e.samples);
            if (e.start == current) {
                current = e.end;
            } else if (e.end == current) {
                Collections.reverse(s);
                current = e.start;
            } else {
                throw new IllegalArgumentException("loop is not connected at " + current.p);
            }
            pts.addAll(s.subList(0, s.size() - 1));
        }
        if (current != startV) throw new IllegalArgumentException("loop is not closed at " + current.p);
        return pts;
    }

    private record P2(double u, double v) {}

    private static List<Vec3[]> triangulatePlanar(List<List<Vec3>> rings, Vec3 o, Vec3 x, Vec3 y, Vec3 outward) {
        GeometryFactory gf = new GeometryFactory();
        Map<P2, Vec3> back = new LinkedHashMap<>();
        LinearRing shell = null;
        List<LinearRing> holes = new ArrayList<>();
        for (List<Vec3> ring : rings) {
            Coordinate[] cs = new Coordinate[ring.size() + 1];
            for (int i = 0; i < ring.size(); i++) {
                Vec3 d = ring.get(i).sub(o);
                double u = d.dot(x), v = d.dot(y);
                cs[i] = new Coordinate(u, v);
                if (back.put(new P2(u, v), ring.get(i)) != null) {
                    throw new IllegalArgumentException("face boundary repeats point " + ring.get(i));
                }
            }
            cs[ring.size()] = cs[0].copy();
            LinearRing lr = gf.createLinearRing(cs);
            if (shell == null) shell = lr; else holes.add(lr);
        }
        Polygon poly = gf.createPolygon(shell, holes.toArray(new LinearRing[0]));
        if (!poly.isValid()) throw new IllegalArgumentException("invalid face polygon " + poly);
        Geometry g = ConstrainedDelaunayTriangulator.triangulate(poly);
        List<Vec3[]> tris = new ArrayList<>();
        for (int i = 0; i < g.getNumGeometries(); i++) {
            Coordinate[] c = ((Polygon) g.getGeometryN(i)).getExteriorRing().getCoordinates();
            Vec3[] t = new Vec3[3];
            for (int k = 0; k < 3; k++) {
                t[k] = back.get(new P2(c[k].x, c[k].y));
                if (t[k] == null) throw new IllegalStateException("triangulation introduced a point " + c[k]);
            }
            addOriented(tris, t[0], t[1], t[2], outward);
        }
        return tris;
    }
}
