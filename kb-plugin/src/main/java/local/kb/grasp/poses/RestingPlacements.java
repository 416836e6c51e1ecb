package local.kb.grasp.poses;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;

/**
 * The ways a part can lie still on a table, and how likely each is when it is put down at random:
 * the part rests on a face of its convex hull (a support polygon), and does so when its centre of
 * mass, dropped along the face normal, falls inside that polygon. How likely a placement is, is
 * the quasi-static estimate (Wiegley, Goldberg, Peshkin, Brokowski 1996): the part lands on the
 * hull face its lowest direction points through, so each hull face gets the share of directions
 * it covers seen from the centre of mass (its solid angle, Van Oosterom &amp; Strackee, over their
 * sum: 4π up to rounding, so that the stabilities sum to 1), and a face the part cannot rest on
 * hands its share to the face the part tips onto from there. Pure geometry, millimetres.
 *
 * <p>Tolerances, all relative to the part's size (the diagonal of its bounding box) so that a
 * watch part and a crankcase are treated alike:
 * <ul>
 * <li>{@link #HULL_EPS}: a point this close to a hull face is on it (the hull drops it). At least
 * {@link #MIN_HULL_EPS}: the knowledge base stores coordinates with 9 decimals, so a turned flat
 * face is up to ~1e-9 mm off flat, and the hull needs eps well above that (at 3× it folds);</li>
 * <li>{@link #COPLANAR}: hull triangles whose corners lie this close to one plane form one hull
 * face; a tessellated flat face merges, the facets of a tessellated cylinder do not (a facet's
 * neighbour's far corners lie radius × (2π / sides)² off its plane: 1e-7 of the size for a
 * Ø10 × 200 cylinder of 3,000 sides, 10 times the tolerance);</li>
 * <li>{@link #SUPPORT_TOLERANCE}: how close to the support plane a part face's triangle must lie to
 * be on the table;</li>
 * <li>{@link #MARGIN}: how far inside the support polygon the centre of mass must fall for the
 * placement to count as stable: a part balanced within a fraction of a millimetre of an edge
 * falls over when the table is touched.</li>
 * </ul>
 */
public final class RestingPlacements {
    /** × size, at least {@link #MIN_HULL_EPS} mm. */
    static final double HULL_EPS = 1e-9;
    static final double MIN_HULL_EPS = 1e-7;
    /** × size, at least {@link #MIN_COPLANAR} mm. */
    static final double COPLANAR = 1e-8;
    static final double MIN_COPLANAR = 1e-6;
    /** × size, at least {@link #MIN_SUPPORT_TOLERANCE} mm. */
    static final double SUPPORT_TOLERANCE = 1e-6;
    static final double MIN_SUPPORT_TOLERANCE = 1e-4;
    /** × size, at least {@link #MIN_MARGIN} mm. */
    static final double MARGIN = 1e-3;
    static final double MIN_MARGIN = 0.5;
    /**
     * Cosine of the largest bend of a rolling edge (30°): a B-rep face is smooth inside, and the
     * importer's meshes step some 6° around a circle; one id given to several faces does not make
     * a box roll.
     */
    static final double ROLL_COS = Math.cos(Math.toRadians(30));
    /** Rounding of the values that order placements and pick representatives: below it they tie. */
    private static final double TIE = 1e-9;

    private RestingPlacements() {}

    /**
     * One way the part rests on the table.
     *
     * @param downNormal unit outward normal (object frame) of the convex-hull face that lies on the table
     * @param toTable maps object-frame points into the table frame: table plane z = 0, +z up, the
     *     support face on z = 0, the part above it
     * @param supportFaces ids of the part faces lying on the table, sorted (see {@link #compute})
     * @param stability probability of coming to rest on this placement; sums to 1 over the list
     * @param tippingAngle radians: the smallest tilt about an edge of the support polygon that tips
     *     the part over, atan(distance of the projected centre of mass from the edge / its height)
     * @param rank 1 = most stable
     */
    public record Placement(double[] downNormal, Rigid toTable, List<String> supportFaces, double stability,
            double tippingAngle, int rank) {}

    /**
     * The stable placements of the part, most stable first.
     *
     * <ul>
     * <li>A part face is a support face of a placement when at least one of its triangles lies in
     * the support plane (its three corners within {@link #SUPPORT_TOLERANCE} of the plane, over the
     * hull face): a flat face on the table, or the facet-wide strip of a cylinder's lateral face
     * that the part rolls on. A face that only touches the plane along an edge or at a point is
     * not one: a cylinder standing on its end does not rest on its lateral face. A hull face can
     * have no support face at all: the slanted face across the inner corner of an L touches the
     * part only along two edges; such a placement is returned with an empty list.</li>
     * <li>An unstable hull face (centre of mass outside its polygon, or inside by less than the
     * margin) tips over the edge nearest to the projected centre of mass (when the centre of mass
     * is inside but too close to edges: the edge it is least far inside of, margin counted) onto the
     * hull face across that edge, and so on until a stable face. A step is taken only when it
     * lowers the centre of mass (it always does when the centre of mass is outside the polygon);
     * a marginal face whose every way down goes up is a placement itself, a local minimum of the
     * part's height. Each step lowers the centre of mass, so the descent ends. Distances within
     * {@link #COPLANAR} of the margin, and heights within it of each other, count as equal.</li>
     * <li>Rolling: an edge between two hull faces with the same (non-empty) support faces lies
     * inside one part face (a tessellated cylinder or cone; bent by less than 30°, {@link #ROLL_COS}):
     * over it the part rolls, it does not tip. So the margin is not asked at such edges (a 64-sided
     * Ø10 cylinder's facets are 0.49 mm wide): instead the part rolls on to the lowest neighbour
     * across one when that is lower (the facets on the heavy side of a cylinder whose centre of
     * mass is off its axis take the others' shares), and rests where none is. Such edges do not count for the tipping angle (π/2 when no
     * other edge is left). Resting faces joined by such edges are one way to rest ("on its
     * cylindrical face": all facets of a cylinder with its centre of mass on the axis are as low)
     * and become one placement: stabilities summed, the face of the largest solid angle
     * representing it (tie: the lexicographically smallest normal rounded to 1e-9). Faces of one
     * part face apart by a stretch the part rolls off (an elliptic cylinder's two flat sides) stay
     * apart.</li>
     * <li>{@code toTable}: the smallest rotation taking the down normal to −z (for +z: half a turn
     * about x), then the shift along z that puts the lowest vertex on z = 0; no x/y shift.</li>
     * <li>Order: stability descending, then tipping angle descending, then the nearest to standing as
     * drawn (the down normal's z ascending), then down normal lexicographically (each rounded to 1e-9, so that rounding noise does not decide).</li>
     * </ul>
     *
     * @param triangles the closed part mesh, 9 doubles per triangle
     * @param centreOfMass in the mesh's frame; must lie inside the convex hull
     * @param faceTriangles face id → that face's triangles (same layout); may be empty
     * @throws IllegalArgumentException for a mesh of no volume, or a centre of mass outside its hull
     */
    public static List<Placement> compute(double[] triangles, double[] centreOfMass, Map<String, double[]> faceTriangles) {
        double[] points = distinctCorners(triangles);
        double size = diagonal(points);
        if (!(size > 0)) {
            throw new IllegalArgumentException("the part has no extent");
        }
        double eps = Math.max(HULL_EPS * size, MIN_HULL_EPS);
        ConvexHull3D hull = ConvexHull3D.of(points, eps);
        double coplanar = Math.max(COPLANAR * size, MIN_COPLANAR);
        HullFace[] faces = hullFaces(hull, centreOfMass, eps, coplanar);
        double supportTolerance = Math.max(SUPPORT_TOLERANCE * size, MIN_SUPPORT_TOLERANCE);
        double margin = Math.max(MARGIN * size, MIN_MARGIN);
        FaceIndex index = new FaceIndex(faceTriangles == null ? Map.of() : faceTriangles);
        for (HullFace f : faces) {
            f.support = index.facesInPlane(f, hull, supportTolerance);
        }
        for (HullFace f : faces) {
            for (Edge e : f.edges) {
                HullFace g = faces[e.neighbour];
                e.roll = f.support.length > 0 && Arrays.equals(f.support, g.support) && Vec.dot(f.normal, g.normal) > ROLL_COS;
            }
        }
        int[] next = new int[faces.length];
        for (HullFace f : faces) {
            next[f.id] = tipsOnto(f, faces, centreOfMass, margin, coplanar);
        }
        double total = 0;
        double[] share = new double[faces.length];
        for (HullFace f : faces) {
            total += f.solidAngle;
            int at = f.id;
            for (int steps = 0; next[at] >= 0; steps++) {
                if (steps > faces.length) {
                    throw new IllegalStateException("resting placements: the descent from hull face " + f.id + " does not end");
                }
                at = next[at];
            }
            share[at] += f.solidAngle;
        }
        List<Placement> unranked = rolled(faces, next, share, total, points, index);
        unranked.sort(Comparator.comparingLong((Placement p) -> -rounded(p.stability()))
                .thenComparingLong(p -> -rounded(p.tippingAngle()))
                // equally stable (a cube's faces): as drawn first, the way the designer put it
                .thenComparingLong(p -> rounded(p.downNormal()[2]))
                .thenComparing(p -> p.downNormal(), RestingPlacements::compareNormals));
        List<Placement> ranked = new ArrayList<>(unranked.size());
        for (Placement p : unranked) {
            ranked.add(new Placement(p.downNormal(), p.toTable(), p.supportFaces(), p.stability(), p.tippingAngle(), ranked.size() + 1));
        }
        return ranked;
    }

    /** A face of the convex hull: coplanar hull triangles, bounded by a convex support polygon. */
    private static final class HullFace {
        final int id;
        /** Its hull triangles (indices into the hull's). */
        final int[] triangles;
        int filled;
        final List<Edge> edges = new ArrayList<>();
        double[] normal;
        double offset;
        /** Distance of the centre of mass from the face's plane. */
        double height;
        /** Seen from the centre of mass, steradians. */
        double solidAngle;
        /** Indices into {@link FaceIndex#ids}, ascending. */
        int[] support;

        HullFace(int id, int triangles) {
            this.id = id;
            this.triangles = new int[triangles];
        }
    }

    /** An edge of a support polygon, counter-clockwise seen from outside the part. */
    private static final class Edge {
        double[] from, to;
        /** The hull face across the edge. */
        int neighbour;
        /** Signed distance of the centre of mass from the edge's line, positive inside the polygon. */
        double inside;
        /** The edge lies inside one part face: the part rolls over it. */
        boolean roll;
    }

    private static HullFace[] hullFaces(ConvexHull3D hull, double[] com, double eps, double coplanar) {
        int[] group = hull.coplanarGroups(coplanar);
        int count = 0;
        for (int g : group) {
            count = Math.max(count, g + 1);
        }
        int[] members = new int[count + 1];
        for (int g : group) {
            members[g + 1]++;
        }
        for (int g = 0; g < count; g++) {
            members[g + 1] += members[g];
        }
        HullFace[] faces = new HullFace[count];
        for (int g = 0; g < count; g++) {
            faces[g] = new HullFace(g, members[g + 1] - members[g]);
        }
        double[] p = hull.points();
        double[] sum = new double[count * 3];
        for (int t = 0; t < hull.count; t++) {
            HullFace f = faces[group[t]];
            f.triangles[f.filled++] = t;
            int a = hull.corners[t * 3] * 3, b = hull.corners[t * 3 + 1] * 3, c = hull.corners[t * 3 + 2] * 3;
            double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
            double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
            // area-weighted: slivers barely count
            sum[f.id * 3] += uy * vz - uz * vy;
            sum[f.id * 3 + 1] += uz * vx - ux * vz;
            sum[f.id * 3 + 2] += ux * vy - uy * vx;
            f.solidAngle += solidAngle(p, a, b, c, com);
        }
        for (HullFace f : faces) {
            f.normal = Vec.unit(Vec.at(sum, f.id * 3));
            double[] n = f.normal;
            f.offset = Double.NEGATIVE_INFINITY;
            for (int t : f.triangles) {
                for (int k = 0; k < 3; k++) {
                    int q = hull.corners[t * 3 + k] * 3;
                    f.offset = Math.max(f.offset, n[0] * p[q] + n[1] * p[q + 1] + n[2] * p[q + 2]);
                }
                for (int k = 0; k < 3; k++) {
                    int across = hull.neighbours[t * 3 + k];
                    if (group[across] != f.id) {
                        Edge e = new Edge();
                        e.from = hull.point(hull.corners[t * 3 + k]);
                        e.to = hull.point(hull.corners[t * 3 + (k + 1) % 3]);
                        e.neighbour = group[across];
                        double[] inward = Vec.unit(Vec.cross(n, Vec.sub(e.to, e.from)));
                        e.inside = Vec.dot(Vec.sub(com, e.from), inward);
                        f.edges.add(e);
                    }
                }
            }
            f.height = f.offset - Vec.dot(n, com);
            if (!(f.height > eps)) {
                throw new IllegalArgumentException("the centre of mass " + Arrays.toString(com)
                        + " does not lie inside the part's convex hull");
            }
        }
        return faces;
    }

    /**
     * The hull face the part tips or rolls onto from {@code f}, or -1 when it rests on {@code f}.
     * In this order: a centre of mass outside the polygon tips the part over the edge nearest to
     * its projection; else a neighbour across a rolling edge lower by more than {@code level}
     * takes it (the lowest; it rolls downhill); else an edge other than a rolling one with the
     * centre of mass less than the margin inside tips it over the edge it is least far inside of,
     * when that lowers it.
     */
    private static int tipsOnto(HullFace f, HullFace[] faces, double[] com, double margin, double level) {
        Edge over = null;
        double best = Double.POSITIVE_INFINITY;
        boolean outside = false;
        for (Edge e : f.edges) {
            outside |= e.inside < 0;
        }
        if (outside) {
            double[] foot = Vec.addScaled(com, f.normal, f.height);
            for (Edge e : f.edges) {
                double d = segmentDistance(foot, e.from, e.to);
                if (over == null || d < best || (d == best && e.inside < over.inside)) {
                    best = d;
                    over = e;
                }
            }
            return faces[over.neighbour].height < f.height ? over.neighbour : -1;
        }
        int lowest = -1;
        for (Edge e : f.edges) {
            double h = faces[e.neighbour].height;
            if (e.roll && h < f.height - level && (lowest < 0 || h < faces[lowest].height)) {
                lowest = e.neighbour;
            }
        }
        if (lowest >= 0) {
            return lowest;
        }
        for (Edge e : f.edges) {
            double lack = e.inside - margin;
            if (!e.roll && lack < -level && lack < best) {
                best = lack;
                over = e;
            }
        }
        return over != null && faces[over.neighbour].height < f.height ? over.neighbour : -1;
    }

    private static double segmentDistance(double[] p, double[] a, double[] b) {
        double[] ab = Vec.sub(b, a);
        double t = Math.max(0, Math.min(1, Vec.dot(Vec.sub(p, a), ab) / Vec.dot(ab, ab)));
        return Vec.norm(Vec.sub(p, Vec.addScaled(a, ab, t)));
    }

    /** Stable faces joined by rolling edges become one placement (union-find over the stable faces). */
    private static List<Placement> rolled(HullFace[] faces, int[] next, double[] share, double total, double[] points,
            FaceIndex index) {
        int[] root = new int[faces.length];
        for (int i = 0; i < root.length; i++) {
            root[i] = i;
        }
        for (HullFace f : faces) {
            if (next[f.id] >= 0) {
                continue;
            }
            for (Edge e : f.edges) {
                if (e.roll && next[e.neighbour] < 0) {
                    int a = find(root, f.id), b = find(root, e.neighbour);
                    root[Math.max(a, b)] = Math.min(a, b);
                }
            }
        }
        Map<Integer, List<HullFace>> groups = new HashMap<>();
        for (HullFace f : faces) {
            if (next[f.id] < 0) {
                groups.computeIfAbsent(find(root, f.id), k -> new ArrayList<>()).add(f);
            }
        }
        List<Placement> out = new ArrayList<>();
        for (List<HullFace> members : groups.values()) {
            HullFace best = null;
            double stability = 0;
            for (HullFace f : members) {
                stability += share[f.id] / total;
                if (best == null || rounded(f.solidAngle) > rounded(best.solidAngle)
                        || (rounded(f.solidAngle) == rounded(best.solidAngle) && compareNormals(f.normal, best.normal) < 0)) {
                    best = f;
                }
            }
            double tipping = Math.PI / 2;
            for (Edge e : best.edges) {
                if (!e.roll) {
                    tipping = Math.min(tipping, Math.atan2(Math.max(0, e.inside), best.height));
                }
            }
            out.add(new Placement(best.normal.clone(), toTable(best.normal, points), index.names(best.support), stability, tipping, 0));
        }
        return out;
    }

    /**
     * The part's face triangles ordered by their boxes along each axis, so that finding the triangles
     * in a support plane does not test every triangle against every hull face (a 3,000-sided prism
     * has 3,002 hull faces and 12,000 triangles): a query scans the axis along which the hull face's
     * box is thinnest, and only the triangles whose boxes start within it.
     */
    private static final class FaceIndex {
        /** The face ids, sorted: support faces are indices into this. */
        final String[] ids;
        private final int[] face;
        private final double[] t;
        /** Per triangle, its box: smallest and largest x y z. */
        private final double[] lo, hi;
        private final int[][] order = new int[3][];
        private final double[][] sortedLo = new double[3][];
        /** Per face, the query that found it last: a set cleared by counting queries. */
        private final int[] seen;
        private int query;

        FaceIndex(Map<String, double[]> faceTriangles) {
            ids = new TreeSet<>(faceTriangles.keySet()).toArray(new String[0]);
            int count = 0;
            for (String id : ids) {
                count += faceTriangles.get(id).length / 9;
            }
            t = new double[count * 9];
            face = new int[count];
            lo = new double[count * 3];
            hi = new double[count * 3];
            int at = 0;
            for (int f = 0; f < ids.length; f++) {
                double[] tris = faceTriangles.get(ids[f]);
                for (int i = 0; i + 8 < tris.length; i += 9, at++) {
                    System.arraycopy(tris, i, t, at * 9, 9);
                    face[at] = f;
                    for (int k = 0; k < 3; k++) {
                        lo[at * 3 + k] = Math.min(tris[i + k], Math.min(tris[i + 3 + k], tris[i + 6 + k]));
                        hi[at * 3 + k] = Math.max(tris[i + k], Math.max(tris[i + 3 + k], tris[i + 6 + k]));
                    }
                }
            }
            for (int k = 0; k < 3; k++) {
                double[] keys = new double[count];
                for (int i = 0; i < count; i++) {
                    keys[i] = lo[i * 3 + k];
                }
                order[k] = Order.ascending(keys);
                sortedLo[k] = new double[count];
                for (int j = 0; j < count; j++) {
                    sortedLo[k][j] = keys[order[k][j]];
                }
            }
            seen = new int[ids.length];
        }

        /** The faces with a triangle whose corners lie within {@code tolerance} of the hull face's plane, over it. */
        int[] facesInPlane(HullFace f, ConvexHull3D hull, double tolerance) {
            double[] qlo = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
            double[] qhi = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
            for (int tri : f.triangles) {
                for (int c = 0; c < 3; c++) {
                    double[] p = hull.point(hull.corners[tri * 3 + c]);
                    for (int k = 0; k < 3; k++) {
                        qlo[k] = Math.min(qlo[k], p[k] - tolerance);
                        qhi[k] = Math.max(qhi[k], p[k] + tolerance);
                    }
                }
            }
            int axis = 0;
            for (int k = 1; k < 3; k++) {
                if (qhi[k] - qlo[k] < qhi[axis] - qlo[axis]) {
                    axis = k;
                }
            }
            double[] keys = sortedLo[axis];
            int j = lowerBound(keys, qlo[axis]);
            query++;
            int found = 0;
            for (; j < keys.length && keys[j] <= qhi[axis]; j++) {
                int i = order[axis][j];
                if (seen[face[i]] != query && within(i, qlo, qhi) && inPlane(i, f.normal, f.offset, tolerance)) {
                    seen[face[i]] = query;
                    found++;
                }
            }
            int[] out = new int[found];
            for (int k = 0, at = 0; at < found; k++) {
                if (seen[k] == query) {
                    out[at++] = k;
                }
            }
            return out;
        }

        private boolean within(int i, double[] qlo, double[] qhi) {
            for (int k = 0; k < 3; k++) {
                if (lo[i * 3 + k] < qlo[k] || hi[i * 3 + k] > qhi[k]) {
                    return false;
                }
            }
            return true;
        }

        private boolean inPlane(int i, double[] n, double offset, double tolerance) {
            for (int c = 0; c < 3; c++) {
                int o = i * 9 + c * 3;
                if (Math.abs(n[0] * t[o] + n[1] * t[o + 1] + n[2] * t[o + 2] - offset) > tolerance) {
                    return false;
                }
            }
            return true;
        }

        private static int lowerBound(double[] keys, double key) {
            int a = 0, b = keys.length;
            while (a < b) {
                int m = (a + b) >>> 1;
                if (keys[m] < key) {
                    a = m + 1;
                } else {
                    b = m;
                }
            }
            return a;
        }

        List<String> names(int[] faces) {
            List<String> out = new ArrayList<>(faces.length);
            for (int f : faces) {
                out.add(ids[f]);
            }
            return List.copyOf(out);
        }
    }

    private static int find(int[] root, int i) {
        while (root[i] != i) {
            root[i] = root[root[i]];
            i = root[i];
        }
        return i;
    }

    /**
     * The smallest rotation taking {@code down} to −z (Rodrigues, about down × −z), then the z shift
     * that puts the lowest of {@code points} on z = 0.
     */
    static Rigid toTable(double[] down, double[] points) {
        double[] target = Vec.of(0, 0, -1);
        double[] axis = Vec.cross(down, target);
        double sin = Vec.norm(axis), cos = Vec.dot(down, target);
        double[] r;
        if (sin < 1e-12) {
            r = cos > 0 ? new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1} : new double[] {1, 0, 0, 0, -1, 0, 0, 0, -1};
        } else {
            double[] k = Vec.scale(axis, 1 / sin);
            double angle = Math.atan2(sin, cos), c = Math.cos(angle), s = Math.sin(angle), v = 1 - c;
            r = new double[] {
                c + k[0] * k[0] * v, k[0] * k[1] * v - k[2] * s, k[0] * k[2] * v + k[1] * s,
                k[1] * k[0] * v + k[2] * s, c + k[1] * k[1] * v, k[1] * k[2] * v - k[0] * s,
                k[2] * k[0] * v - k[1] * s, k[2] * k[1] * v + k[0] * s, c + k[2] * k[2] * v};
        }
        double lowest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < points.length; i += 3) {
            lowest = Math.min(lowest, r[6] * points[i] + r[7] * points[i + 1] + r[8] * points[i + 2]);
        }
        return Rigid.of(new double[] {r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], -lowest, 0, 0, 0, 1});
    }

    /**
     * The solid angle of the triangle of the points at {@code a b c} (offsets into {@code p}) seen
     * from {@code eye}, positive when they run counter-clockwise seen from the far side (Van
     * Oosterom &amp; Strackee 1983: tan(Ω/2) = a·(b × c) / (|a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|)).
     */
    static double solidAngle(double[] p, int a, int b, int c, double[] eye) {
        double ax = p[a] - eye[0], ay = p[a + 1] - eye[1], az = p[a + 2] - eye[2];
        double bx = p[b] - eye[0], by = p[b + 1] - eye[1], bz = p[b + 2] - eye[2];
        double cx = p[c] - eye[0], cy = p[c + 1] - eye[1], cz = p[c + 2] - eye[2];
        double la = Math.sqrt(ax * ax + ay * ay + az * az), lb = Math.sqrt(bx * bx + by * by + bz * bz);
        double lc = Math.sqrt(cx * cx + cy * cy + cz * cz);
        double numerator = ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
        double denominator = la * lb * lc + (ax * bx + ay * by + az * bz) * lc + (ax * cx + ay * cy + az * cz) * lb
                + (bx * cx + by * cy + bz * cz) * la;
        return 2 * Math.atan2(numerator, denominator);
    }

    private static long rounded(double x) {
        return Math.round(x / TIE);
    }

    private static int compareNormals(double[] a, double[] b) {
        for (int k = 0; k < 3; k++) {
            int c = Long.compare(rounded(a[k]), rounded(b[k]));
            if (c != 0) {
                return c;
            }
        }
        return 0;
    }

    /** The distinct corners of the triangles, x y z …; −0 and 0 are one (an open-addressing hash of the coordinates). */
    private static double[] distinctCorners(double[] triangles) {
        int corners = triangles.length / 3;
        int capacity = Integer.highestOneBit(Math.max(4, corners * 2)) * 2;
        int[] table = new int[capacity];
        Arrays.fill(table, -1);
        double[] out = new double[corners * 3];
        int n = 0;
        for (int i = 0; i < corners; i++) {
            double x = triangles[i * 3] + 0.0, y = triangles[i * 3 + 1] + 0.0, z = triangles[i * 3 + 2] + 0.0;
            long h = Double.doubleToLongBits(x) * 0x9E3779B97F4A7C15L ^ Double.doubleToLongBits(y) * 0xC2B2AE3D27D4EB4FL
                    ^ Double.doubleToLongBits(z) * 0x165667B19E3779F9L;
            int slot = (int) (h ^ (h >>> 29)) & (capacity - 1);
            while (table[slot] >= 0) {
                int c = table[slot] * 3;
                if (out[c] == x && out[c + 1] == y && out[c + 2] == z) {
                    break;
                }
                slot = (slot + 1) & (capacity - 1);
            }
            if (table[slot] < 0) {
                table[slot] = n;
                out[n * 3] = x;
                out[n * 3 + 1] = y;
                out[n * 3 + 2] = z;
                n++;
            }
        }
        return Arrays.copyOf(out, n * 3);
    }

    private static double diagonal(double[] points) {
        double[] lo = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        double[] hi = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int i = 0; i < points.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                lo[k] = Math.min(lo[k], points[i + k]);
                hi[k] = Math.max(hi[k], points[i + k]);
            }
        }
        return points.length == 0 ? 0 : Vec.norm(Vec.sub(hi, lo));
    }
}
