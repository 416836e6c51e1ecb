package local.kb.grasp.poses;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;

/**
 * The convex hull of a point set as triangles wound outwards, with each triangle's neighbours.
 * Incremental as in quickhull (Barber, Dobkin, Huhdanpaa 1996): each point not yet added waits in
 * the conflict list of one face it lies above, and adding it replaces the faces it sees by a cone
 * from their horizon; but the points go in in random order (see {@code shuffle}), so that a part
 * of some thousand faces takes milliseconds.
 *
 * <p>Robustness: a point counts as above a face only when it lies more than {@code eps} above its
 * plane, so points on a face or an edge of the hull (a flat face's inner vertices, a cylinder's
 * end-face centres, the midpoints of tessellated edges) are dropped instead of making slivers, and
 * the hull is exact up to {@code eps}. Where rounding makes the faces a point sees no disc, or a
 * new face would fold back (coordinates stored with 9 decimals leave a turned flat face 1e-9 off
 * flat), the face least below the point is counted as seen too ({@code repair}). Coplanar hull
 * triangles are not merged here; {@link #coplanarGroups} does that for callers that want polygons.
 */
final class ConvexHull3D {
    /** Per hull triangle, 3 indices into the input points, counter-clockwise seen from outside. */
    final int[] corners;
    /** Per hull triangle, 3 triangles: the one across edge (corner k, corner k+1). */
    final int[] neighbours;
    /** Per hull triangle, its unit outward normal. */
    final double[] normals;
    final int count;
    private final double[] p;

    private ConvexHull3D(double[] points, int[] corners, int[] neighbours, double[] normals) {
        this.p = points;
        this.corners = corners;
        this.neighbours = neighbours;
        this.normals = normals;
        this.count = corners.length / 3;
    }

    double[] point(int index) {
        return Vec.at(p, index * 3);
    }

    /** The input points, x y z … (not a copy: the hot loops read it). */
    double[] points() {
        return p;
    }

    /**
     * The hull of {@code points} (x y z …, no duplicates needed, though they do no harm).
     *
     * @throws IllegalArgumentException when the points span no volume (all within {@code eps} of a plane)
     */
    static ConvexHull3D of(double[] points, double eps) {
        return new Builder(points, eps).build();
    }

    /**
     * Groups of hull triangles that lie in one plane: a triangle joins a group when its corners lie
     * within {@code tolerance} of the plane of the group's first (largest) triangle. Distances, not
     * normals: the normal of a sliver triangle on a flat face is noisy, while a point's distance from
     * a well-shaped triangle's plane is not. Growing from the largest triangle and measuring against
     * its plane (not the last one added) keeps a finely faceted cylinder from creeping into one group.
     *
     * @return the group of each triangle; groups are numbered from 0 by their largest triangle, largest first
     */
    int[] coplanarGroups(double tolerance) {
        double[] negativeArea = new double[count];
        for (int t = 0; t < count; t++) {
            int a = corners[t * 3] * 3, b = corners[t * 3 + 1] * 3, c = corners[t * 3 + 2] * 3;
            double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
            double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            negativeArea[t] = -Math.sqrt(nx * nx + ny * ny + nz * nz);
        }
        int[] bySize = Order.ascending(negativeArea);
        int[] group = new int[count];
        Arrays.fill(group, -1);
        int[] stack = new int[count];
        int groups = 0;
        for (int seed : bySize) {
            if (group[seed] >= 0) {
                continue;
            }
            double[] n = Vec.at(normals, seed * 3);
            double offset = Vec.dot(n, point(corners[seed * 3]));
            int top = 0;
            stack[top++] = seed;
            group[seed] = groups;
            while (top > 0) {
                int t = stack[--top];
                for (int k = 0; k < 3; k++) {
                    int u = neighbours[t * 3 + k];
                    if (group[u] < 0 && inPlane(u, n, offset, tolerance)) {
                        group[u] = groups;
                        stack[top++] = u;
                    }
                }
            }
            groups++;
        }
        return group;
    }

    private boolean inPlane(int t, double[] n, double offset, double tolerance) {
        if (n[0] * normals[t * 3] + n[1] * normals[t * 3 + 1] + n[2] * normals[t * 3 + 2] <= 0) {
            return false;
        }
        for (int k = 0; k < 3; k++) {
            int q = corners[t * 3 + k] * 3;
            if (Math.abs(n[0] * p[q] + n[1] * p[q + 1] + n[2] * p[q + 2] - offset) > tolerance) {
                return false;
            }
        }
        return true;
    }

    /** The incremental construction; its arrays grow as faces are made and die. */
    private static final class Builder {
        private final double[] p;
        private final int n;
        private final double eps;
        private int faces;
        private int[] fv = new int[64 * 3];
        private int[] fn = new int[64 * 3];
        private double[] normal = new double[64 * 3];
        private double[] offset = new double[64];
        /** Per face, twice its area (for barycentric coordinates). */
        private double[] twiceArea = new double[64];
        private boolean[] dead = new boolean[64];
        /** The points above each face not yet in the hull (conflict lists) and how many. */
        private int[][] outside = new int[64][];
        private int[] outsideCount = new int[64];
        /** Visibility marks per face for the point being added: the round and the verdict. */
        private int[] round = new int[64];
        private boolean[] visible = new boolean[64];

        /** The faces the point being added sees, and how many; the round of the last visibility mark. */
        private int[] visibleFaces = new int[16];
        private int nv;
        private int stamp;
        /** The horizon: per edge, the seen face and its edge index towards a face not seen. */
        private int[] horizonFace = new int[16], horizonEdge = new int[16];
        /** Per point, the face whose conflict list holds it, or -1 (in the hull, or inside it). */
        private final int[] pointFace;
        /** Per point, the horizon edge (or new face) starting there, while the horizon is checked (or coned); else -1. */
        private final int[] startingAt;

        Builder(double[] points, double eps) {
            this.p = points;
            this.n = points.length / 3;
            this.eps = eps;
            this.pointFace = new int[n];
            this.startingAt = new int[n];
            Arrays.fill(startingAt, -1);
        }

        private double distance(int face, int point) {
            int f = face * 3, q = point * 3;
            return normal[f] * p[q] + normal[f + 1] * p[q + 1] + normal[f + 2] * p[q + 2] - offset[face];
        }

        /**
         * How far the point lies above the face beyond the face's tolerance, positive when it sees
         * the face. The tolerance is eps over the face and grows away from it: were each corner off
         * by up to eps, the plane would be off by eps · (|λa| + |λb| + |λc|) at a point of
         * barycentric coordinates λ. So a small triangle's plane says little far off (rounding tilts
         * a 1 mm triangle of a flat face enough that points of the same face 100 mm away seem 1e-7 mm
         * above it, and would be added as corners, and the faces around them fold), while a long
         * thin facet of a cylinder still sees the next corner of the rim beside it.
         */
        private double above(int face, int point) {
            double d = distance(face, point);
            if (d <= eps) {
                return d - eps;
            }
            int f = face * 3, q = point * 3, a = fv[f] * 3, b = fv[f + 1] * 3, c = fv[f + 2] * 3;
            double nx = normal[f], ny = normal[f + 1], nz = normal[f + 2];
            double ax = p[a] - p[q], ay = p[a + 1] - p[q + 1], az = p[a + 2] - p[q + 2];
            double bx = p[b] - p[q], by = p[b + 1] - p[q + 1], bz = p[b + 2] - p[q + 2];
            double cx = p[c] - p[q], cy = p[c + 1] - p[q + 1], cz = p[c + 2] - p[q + 2];
            double la = (nx * (by * cz - bz * cy) + ny * (bz * cx - bx * cz) + nz * (bx * cy - by * cx)) / twiceArea[face];
            double lb = (nx * (cy * az - cz * ay) + ny * (cz * ax - cx * az) + nz * (cx * ay - cy * ax)) / twiceArea[face];
            return d - eps * (Math.abs(la) + Math.abs(lb) + Math.abs(1 - la - lb));
        }

        ConvexHull3D build() {
            int[] simplex = initialSimplex();
            int a = simplex[0], b = simplex[1], c = simplex[2], d = simplex[3];
            if (planeDistance(a, b, c, d) > 0) { // d must lie below (a, b, c): wind the other way
                int s = b;
                b = c;
                c = s;
            }
            int[] first = {addFace(a, b, c), addFace(a, d, b), addFace(b, d, c), addFace(c, d, a)};
            linkByEdges(first);
            int[] rest = new int[n];
            int m = 0;
            for (int i = 0; i < n; i++) {
                if (i != a && i != b && i != c && i != d) {
                    rest[m++] = i;
                }
            }
            Arrays.fill(pointFace, -1);
            assign(rest, m, first, first.length);
            shuffle(rest, m);
            for (int r = 0; r < m; r++) {
                int apex = rest[r];
                int f = pointFace[apex];
                if (f < 0) {
                    continue; // inside the hull by now
                }
                stamp++;
                nv = 0;
                see(f, apex);
                int nh = horizon();
                for (int extra; (extra = repair(nh, apex)) >= 0; nh = horizon()) {
                    see(extra, apex);
                }
                int[] made = cone(apex, nh);
                // the points the dead faces saw go to the new faces (or are inside now)
                int orphans = 0;
                for (int i = 0; i < nv; i++) {
                    orphans += outsideCount[visibleFaces[i]];
                }
                int[] moved = new int[orphans];
                int o = 0;
                for (int i = 0; i < nv; i++) {
                    int v = visibleFaces[i];
                    for (int j = 0; j < outsideCount[v]; j++) {
                        if (outside[v][j] != apex) {
                            moved[o++] = outside[v][j];
                        }
                    }
                    dead[v] = true;
                }
                pointFace[apex] = -1;
                assign(moved, o, made, made.length);
                for (int i = 0; i < nv; i++) {
                    outside[visibleFaces[i]] = null;
                    outsideCount[visibleFaces[i]] = 0;
                }
            }
            return collect();
        }

        /**
         * The order points are added in: random (fixed seed, so the same part gives the same hull).
         * Quickhull's farthest point first makes points on a circle (a cylinder's rims) see dozens of
         * faces each; in random order each point changes a few faces on average (Clarkson and Shor):
         * for a 3,000-sided prism 22,000 triangles made (12,000 of them kept) instead of 300,000.
         */
        private static void shuffle(int[] a, int count) {
            long state = 0x9E3779B97F4A7C15L;
            for (int i = count - 1; i > 0; i--) {
                state ^= state << 13;
                state ^= state >>> 7;
                state ^= state << 17;
                int j = (int) Long.remainderUnsigned(state, i + 1);
                int s = a[i];
                a[i] = a[j];
                a[j] = s;
            }
        }

        /**
         * {@code face} seen, and every face the apex sees reachable from it over faces it sees (a
         * walk over neighbours); every neighbour of a seen face gets its verdict for this round.
         */
        private void see(int face, int apex) {
            int i = nv;
            visibleFaces = push(visibleFaces, nv++, face);
            round[face] = stamp;
            visible[face] = true;
            for (; i < nv; i++) {
                int v = visibleFaces[i];
                for (int k = 0; k < 3; k++) {
                    int g = fn[v * 3 + k];
                    if (round[g] != stamp) {
                        round[g] = stamp;
                        visible[g] = above(g, apex) > 0;
                        if (visible[g]) {
                            visibleFaces = push(visibleFaces, nv++, g);
                        }
                    }
                }
            }
        }

        /** The edges of the visible faces towards faces the apex does not see: {@code horizonFace/Edge}, how many. */
        private int horizon() {
            int nh = 0;
            for (int i = 0; i < nv; i++) {
                int v = visibleFaces[i];
                for (int k = 0; k < 3; k++) {
                    if (!visible[fn[v * 3 + k]]) {
                        horizonFace = push(horizonFace, nh, v);
                        horizonEdge = push(horizonEdge, nh++, k);
                    }
                }
            }
            return nh;
        }

        /**
         * -1 when the horizon is one simple loop, as the cone needs; otherwise a face the apex does
         * not see to count as seen. With exact arithmetic the seen faces of a point outside a convex
         * hull form a disc, but a hull exact only up to eps can be that much concave here and there,
         * and near-coplanar points (a flat face's vertices, noisy by rounding) can see a ring of faces
         * around one they do not see, or two regions meeting at a vertex. The face taken is the one
         * the apex is least below among those behind the offending horizon edges (those at a vertex
         * the horizon passes twice, else those of its shortest loop): it is within eps of seen, and
         * the hull stays exact up to eps. Likewise when the horizon is one loop but a new face would be
         * a sliver (the apex on the line of its edge), or fold back onto the face behind its edge (the
         * apex within eps of that face's plane and on its side of the edge) or onto the next new face:
         * the face behind goes too.
         */
        private int repair(int nh, int apex) {
            if (nh < 3) {
                throw new IllegalStateException("convex hull: point " + apex + " sees (nearly) every face");
            }
            int pinch = -1;
            for (int i = 0; i < nh && pinch < 0; i++) {
                int from = fv[horizonFace[i] * 3 + horizonEdge[i]];
                if (startingAt[from] >= 0) {
                    pinch = from;
                }
                startingAt[from] = i;
            }
            int bestFace = -1;
            double best = Double.NEGATIVE_INFINITY;
            if (pinch >= 0) {
                for (int i = 0; i < nh; i++) {
                    int v = horizonFace[i], k = horizonEdge[i];
                    if (fv[v * 3 + k] == pinch || fv[v * 3 + (k + 1) % 3] == pinch) {
                        int g = fn[v * 3 + k];
                        double d = distance(g, apex);
                        if (d > best) {
                            best = d;
                            bestFace = g;
                        }
                    }
                }
            } else {
                // follow the loops; the shortest one's faces behind, when there is more than one
                int shortest = -1, shortestLength = Integer.MAX_VALUE, loops = 0;
                for (int i = 0; i < nh; i++) {
                    int start = fv[horizonFace[i] * 3 + horizonEdge[i]];
                    if (startingAt[start] < 0) {
                        continue; // on a loop already followed
                    }
                    loops++;
                    int length = 0;
                    for (int at = start, e; (e = startingAt[at]) >= 0; length++) {
                        startingAt[at] = -1;
                        at = fv[horizonFace[e] * 3 + (horizonEdge[e] + 1) % 3];
                    }
                    if (length < shortestLength) {
                        shortestLength = length;
                        shortest = i;
                    }
                }
                if (loops > 1) {
                    for (int i = 0; i < nh; i++) { // mark the shortest loop again, to walk it
                        startingAt[fv[horizonFace[i] * 3 + horizonEdge[i]]] = i;
                    }
                    int at = fv[horizonFace[shortest] * 3 + horizonEdge[shortest]];
                    for (int step = 0; step < shortestLength; step++) {
                        int e = startingAt[at];
                        int g = fn[horizonFace[e] * 3 + horizonEdge[e]];
                        double d = distance(g, apex);
                        if (d > best) {
                            best = d;
                            bestFace = g;
                        }
                        at = fv[horizonFace[e] * 3 + (horizonEdge[e] + 1) % 3];
                    }
                }
            }
            for (int i = 0; i < nh; i++) {
                startingAt[fv[horizonFace[i] * 3 + horizonEdge[i]]] = -1;
            }
            if (bestFace >= 0) {
                return bestFace;
            }
            // one loop: no new face a sliver, or folded onto the face behind its edge or onto the next new face
            for (int i = 0; i < nh; i++) {
                startingAt[fv[horizonFace[i] * 3 + horizonEdge[i]]] = i;
            }
            for (int i = 0; i < nh; i++) {
                int v = horizonFace[i], k = horizonEdge[i];
                int a = fv[v * 3 + k], b = fv[v * 3 + (k + 1) % 3];
                int g = fn[v * 3 + k];
                int next = startingAt[b];
                int after = fv[horizonFace[next] * 3 + (horizonEdge[next] + 1) % 3];
                int c = farCorner(g, a, b);
                boolean bad = sliver(a, b, apex) || (distance(g, apex) > -eps && sameSide(a, b, apex, c));
                if (!bad && !sliver(b, after, apex) && sameSide(b, apex, a, after)
                        && (Math.abs(planeDistance(a, b, apex, after)) <= eps || Math.abs(planeDistance(b, after, apex, a)) <= eps)) {
                    bad = true; // the new faces on this edge and the next fold onto each other
                    int h = fn[horizonFace[next] * 3 + horizonEdge[next]];
                    if (distance(h, apex) > distance(g, apex)) {
                        g = h;
                    }
                }
                if (bad && distance(g, apex) > best) {
                    best = distance(g, apex);
                    bestFace = g;
                }
            }
            for (int i = 0; i < nh; i++) {
                startingAt[fv[horizonFace[i] * 3 + horizonEdge[i]]] = -1;
            }
            return bestFace;
        }

        private int farCorner(int face, int a, int b) {
            for (int j = 0; j < 3; j++) {
                int x = fv[face * 3 + j];
                if (x != a && x != b) {
                    return x;
                }
            }
            throw new IllegalStateException("convex hull: a face with a repeated corner");
        }

        /** Whether the triangle (a, b, q) has no width: q within eps of the line through a and b. */
        private boolean sliver(int a, int b, int q) {
            int i = a * 3, j = b * 3, k = q * 3;
            double ux = p[j] - p[i], uy = p[j + 1] - p[i + 1], uz = p[j + 2] - p[i + 2];
            double vx = p[k] - p[i], vy = p[k + 1] - p[i + 1], vz = p[k + 2] - p[i + 2];
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            return Math.sqrt(nx * nx + ny * ny + nz * nz) <= eps * Math.sqrt(ux * ux + uy * uy + uz * uz);
        }

        /**
         * Whether q and c lie on one side of the line through a and b, seen along it: for two
         * triangles (a, b, q) and (b, a, c) in (nearly) one plane, that they overlap, folded.
         */
        private boolean sameSide(int a, int b, int q, int c) {
            int i = a * 3, j = b * 3, k = q * 3, l = c * 3;
            double ux = p[j] - p[i], uy = p[j + 1] - p[i + 1], uz = p[j + 2] - p[i + 2];
            double vx = p[k] - p[i], vy = p[k + 1] - p[i + 1], vz = p[k + 2] - p[i + 2];
            double wx = p[l] - p[i], wy = p[l + 1] - p[i + 1], wz = p[l + 2] - p[i + 2];
            double length2 = ux * ux + uy * uy + uz * uz;
            double sv = (ux * vx + uy * vy + uz * vz) / length2, sw = (ux * wx + uy * wy + uz * wz) / length2;
            return (vx - sv * ux) * (wx - sw * ux) + (vy - sv * uy) * (wy - sw * uy) + (vz - sv * uz) * (wz - sw * uz) > 0;
        }

        /** New faces from the horizon edges (one loop, see {@link #repair}) to the apex. */
        private int[] cone(int apex, int count) {
            int[] made = new int[count];
            for (int i = 0; i < count; i++) {
                int v = horizonFace[i], k = horizonEdge[i];
                int from = fv[v * 3 + k], to = fv[v * 3 + (k + 1) % 3];
                int behind = fn[v * 3 + k];
                int g = addFace(from, to, apex);
                made[i] = g;
                fn[g * 3] = behind;
                for (int j = 0; j < 3; j++) {
                    if (fn[behind * 3 + j] == v && fv[behind * 3 + j] == to) {
                        fn[behind * 3 + j] = g;
                    }
                }
                startingAt[from] = g;
            }
            for (int g : made) {
                int next = startingAt[fv[g * 3 + 1]];
                fn[g * 3 + 1] = next; // edge (to, apex) meets the next face's edge (apex, from)
                fn[next * 3 + 2] = g;
            }
            clear(made, count);
            return made;
        }

        private void clear(int[] made, int count) {
            for (int i = 0; i < count; i++) {
                startingAt[fv[made[i] * 3]] = -1;
            }
        }

        /**
         * Each point to the face of {@code candidates} it lies farthest above ({@link #above}), when
         * it sees it; else, from the best of them, over neighbours as long as it lies farther above
         * them, to a face it sees; the rest are inside. The walk matters for a point that
         * lies within eps of the new faces' planes but beside them, above an old face: eps makes
         * near-coplanar points count as on a face, which is only true over the face (Barber et al.'s
         * lemma that such a point is above a new face holds for exact arithmetic only).
         */
        private void assign(int[] points, int count, int[] candidates, int candidateCount) {
            for (int i = 0; i < count; i++) {
                int q = points[i];
                int best = -1;
                double far = Double.NEGATIVE_INFINITY;
                for (int j = 0; j < candidateCount; j++) {
                    double d = above(candidates[j], q);
                    if (d > far) {
                        far = d;
                        best = candidates[j];
                    }
                }
                for (boolean moved = far <= 0; moved; ) {
                    moved = false;
                    for (int k = 0; k < 3; k++) {
                        int g = fn[best * 3 + k];
                        double d = above(g, q);
                        if (d > far) {
                            far = d;
                            best = g;
                            moved = far <= 0;
                        }
                    }
                }
                pointFace[q] = -1;
                if (far > 0) {
                    if (outside[best] == null) {
                        outside[best] = new int[4];
                    } else if (outsideCount[best] == outside[best].length) {
                        outside[best] = Arrays.copyOf(outside[best], outside[best].length * 2);
                    }
                    outside[best][outsideCount[best]++] = q;
                    pointFace[q] = best;
                }
            }
        }

        private int addFace(int a, int b, int c) {
            if (faces == dead.length) {
                int cap = faces * 2;
                fv = Arrays.copyOf(fv, cap * 3);
                fn = Arrays.copyOf(fn, cap * 3);
                normal = Arrays.copyOf(normal, cap * 3);
                offset = Arrays.copyOf(offset, cap);
                twiceArea = Arrays.copyOf(twiceArea, cap);
                dead = Arrays.copyOf(dead, cap);
                outside = Arrays.copyOf(outside, cap);
                outsideCount = Arrays.copyOf(outsideCount, cap);
                round = Arrays.copyOf(round, cap);
                visible = Arrays.copyOf(visible, cap);
            }
            int f = faces++;
            fv[f * 3] = a;
            fv[f * 3 + 1] = b;
            fv[f * 3 + 2] = c;
            int i = a * 3, j = b * 3, k = c * 3;
            double ux = p[j] - p[i], uy = p[j + 1] - p[i + 1], uz = p[j + 2] - p[i + 2];
            double vx = p[k] - p[i], vy = p[k + 1] - p[i + 1], vz = p[k + 2] - p[i + 2];
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            double length = Math.sqrt(nx * nx + ny * ny + nz * nz);
            if (!(length > 0)) {
                throw new IllegalStateException("convex hull: a face of no area at points " + a + ", " + b + ", " + c);
            }
            nx /= length;
            ny /= length;
            nz /= length;
            normal[f * 3] = nx;
            normal[f * 3 + 1] = ny;
            normal[f * 3 + 2] = nz;
            offset[f] = (nx * (p[i] + p[j] + p[k]) + ny * (p[i + 1] + p[j + 1] + p[k + 1]) + nz * (p[i + 2] + p[j + 2] + p[k + 2])) / 3;
            twiceArea[f] = length;
            return f;
        }

        /** Neighbours of the first faces: the face with the reversed edge. */
        private void linkByEdges(int[] list) {
            Map<Long, Integer> edges = new HashMap<>();
            for (int f : list) {
                for (int k = 0; k < 3; k++) {
                    edges.put((long) fv[f * 3 + k] * n + fv[f * 3 + (k + 1) % 3], f);
                }
            }
            for (int f : list) {
                for (int k = 0; k < 3; k++) {
                    fn[f * 3 + k] = edges.get((long) fv[f * 3 + (k + 1) % 3] * n + fv[f * 3 + k]);
                }
            }
        }

        /** Two far extreme points, the point farthest from their line, the one farthest from that plane. */
        private int[] initialSimplex() {
            if (n < 4) {
                throw new IllegalArgumentException("a convex hull needs 4 points, not " + n);
            }
            int[] extreme = new int[6];
            for (int i = 0; i < n; i++) {
                for (int k = 0; k < 3; k++) {
                    if (p[i * 3 + k] < p[extreme[k] * 3 + k]) {
                        extreme[k] = i;
                    }
                    if (p[i * 3 + k] > p[extreme[k + 3] * 3 + k]) {
                        extreme[k + 3] = i;
                    }
                }
            }
            int a = 0, b = 0;
            double far = -1;
            for (int i = 0; i < 6; i++) {
                for (int j = i + 1; j < 6; j++) {
                    double dist = Vec.norm(Vec.sub(Vec.at(p, extreme[i] * 3), Vec.at(p, extreme[j] * 3)));
                    if (dist > far) {
                        far = dist;
                        a = extreme[i];
                        b = extreme[j];
                    }
                }
            }
            double[] pa = Vec.at(p, a * 3), ab = Vec.unit(Vec.sub(Vec.at(p, b * 3), pa));
            int c = -1;
            far = eps;
            for (int i = 0; i < n; i++) {
                double[] ap = Vec.sub(Vec.at(p, i * 3), pa);
                double dist = Vec.norm(Vec.cross(ab, ap));
                if (dist > far) {
                    far = dist;
                    c = i;
                }
            }
            if (c < 0) {
                throw new IllegalArgumentException("the points lie on a line: no convex hull");
            }
            int d = -1;
            far = eps;
            for (int i = 0; i < n; i++) {
                double dist = Math.abs(planeDistance(a, b, c, i));
                if (dist > far) {
                    far = dist;
                    d = i;
                }
            }
            if (d < 0) {
                throw new IllegalArgumentException("the points lie in a plane: no convex hull");
            }
            return new int[] {a, b, c, d};
        }

        private double planeDistance(int a, int b, int c, int q) {
            double[] pa = Vec.at(p, a * 3);
            double[] nrm = Vec.unit(Vec.cross(Vec.sub(Vec.at(p, b * 3), pa), Vec.sub(Vec.at(p, c * 3), pa)));
            return Vec.dot(nrm, Vec.sub(Vec.at(p, q * 3), pa));
        }

        private ConvexHull3D collect() {
            int[] renumber = new int[faces];
            int live = 0;
            for (int f = 0; f < faces; f++) {
                renumber[f] = dead[f] ? -1 : live++;
            }
            int[] corners = new int[live * 3], neighbours = new int[live * 3];
            double[] normals = new double[live * 3];
            for (int f = 0; f < faces; f++) {
                int r = renumber[f];
                if (r < 0) {
                    continue;
                }
                for (int k = 0; k < 3; k++) {
                    corners[r * 3 + k] = fv[f * 3 + k];
                    neighbours[r * 3 + k] = renumber[fn[f * 3 + k]];
                    normals[r * 3 + k] = normal[f * 3 + k];
                }
            }
            return new ConvexHull3D(p, corners, neighbours, normals);
        }

        private static int[] push(int[] stack, int at, int value) {
            if (at == stack.length) {
                stack = Arrays.copyOf(stack, stack.length * 2);
            }
            stack[at] = value;
            return stack;
        }
    }
}
