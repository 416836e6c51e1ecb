package local.kb.grasp.poses;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;

import local.kb.grasp.poses.RestingPlacements.Placement;

/**
 * Resting placements of parts built here as triangle arrays, against values worked out by hand:
 * solid angles from closed formulas (a centred rectangle; a regular polygon on its axis; any
 * convex polygon by integrating over the polar angle edge by edge), never from the code's Van
 * Oosterom &amp; Strackee sums.
 */
class RestingPlacementsTest {
    private static final double FOUR_PI = 4 * Math.PI;

    /** A part: all triangles, each face's triangles, its centre of mass (by hand). */
    private record Part(double[] triangles, Map<String, double[]> faces, double[] com) {}

    // ------------------------------------------------------------------ 1. the box

    /**
     * Box 100 × 60 × 20 at z 5…25 (so "as drawn" is a pure shift of −5), centre of mass at its centre
     * (50, 30, 15). Six stable placements (the centre of mass falls ≥ 10 mm inside every face): the
     * 100 × 60 faces first (each 4·atan(a·b / (2d·√(4d² + a² + b²))) / 4π ≈ 0.3804 at d = 10), bottom
     * before top by the normal (0,0,−1) &lt; (0,0,1); then 100 × 20 (≈ 0.0874 at d = 30), then 60 × 20
     * (≈ 0.0322 at d = 50). Tipping: atan(half of the short side / height): atan(30/10), atan(10/30),
     * atan(10/50).
     */
    @Test
    void boxRestsOnItsSixFacesBiggestFirst() {
        Part box = box(false);
        List<Placement> ps = RestingPlacements.compute(box.triangles(), box.com(), box.faces());
        assertEquals(6, ps.size());
        double big = rectangle(100, 60, 10) / FOUR_PI, mid = rectangle(100, 20, 30) / FOUR_PI, small = rectangle(60, 20, 50) / FOUR_PI;
        Object[][] expected = {
            {v(0, 0, -1), "z5", big, Math.atan(30.0 / 10)},
            {v(0, 0, 1), "z25", big, Math.atan(30.0 / 10)},
            {v(0, -1, 0), "y0", mid, Math.atan(10.0 / 30)},
            {v(0, 1, 0), "y60", mid, Math.atan(10.0 / 30)},
            {v(-1, 0, 0), "x0", small, Math.atan(10.0 / 50)},
            {v(1, 0, 0), "x100", small, Math.atan(10.0 / 50)}};
        for (int i = 0; i < 6; i++) {
            Placement p = ps.get(i);
            assertEquals(i + 1, p.rank());
            assertArrayEquals((double[]) expected[i][0], p.downNormal(), 1e-12, "rank " + (i + 1));
            assertEquals(List.of(expected[i][1]), p.supportFaces(), "rank " + (i + 1));
            assertEquals((double) expected[i][2], p.stability(), 1e-12, "rank " + (i + 1));
            assertEquals((double) expected[i][3], p.tippingAngle(), 1e-12, "rank " + (i + 1));
            checkOnTable(box, p);
        }
        // as drawn: no rotation, the bottom at z = 5 shifted to 0
        assertArrayEquals(new double[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -5, 0, 0, 0, 1}, ps.get(0).toTable().entries(), 1e-12);
        // upside down: half a turn about x, (x, y, z) → (x, −y, 25 − z + 5)
        assertArrayEquals(new double[] {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 25, 0, 0, 0, 1}, ps.get(1).toTable().entries(), 1e-12);
        checkCommon(box, ps);
    }

    /**
     * The same box with its sides tessellated as 10 × 10 grids and its ends as fans of 40 triangles
     * from their centres (hull triangles to merge, points inside faces and on edges for the hull to
     * drop): the same six placements and values.
     */
    @Test
    void aFinelyTessellatedBoxGivesTheSamePlacements() {
        Part coarse = box(false), fine = box(true);
        List<Placement> a = RestingPlacements.compute(coarse.triangles(), coarse.com(), coarse.faces());
        List<Placement> b = RestingPlacements.compute(fine.triangles(), fine.com(), fine.faces());
        assertEquals(a.size(), b.size());
        for (int i = 0; i < a.size(); i++) {
            assertArrayEquals(a.get(i).downNormal(), b.get(i).downNormal(), 1e-12);
            assertEquals(a.get(i).supportFaces(), b.get(i).supportFaces());
            assertEquals(a.get(i).stability(), b.get(i).stability(), 1e-12);
            assertEquals(a.get(i).tippingAngle(), b.get(i).tippingAngle(), 1e-12);
            assertArrayEquals(a.get(i).toTable().entries(), b.get(i).toTable().entries(), 1e-12);
        }
        checkCommon(fine, b);
    }

    // ------------------------------------------------------------------ 2. the cylinder

    /**
     * Cylinder Ø10 × 200 along z, 64 sides (corners at angles k · 2π/64), centre of mass (0, 0, 100).
     * An end face is the regular 64-gon with apothem a = 5·cos(π/64), seen from h = 100 on its axis:
     * Ω = 2π − 2n·asin(h·sin(π/n) / √(a² + h²)) (the polar integral of the polygon), stability Ω/4π
     * ≈ 0.000623 each; the centre of mass falls a ≈ 4.99 mm inside, so both ends are stable, tipping
     * atan(a/100). All 64 side facets are stable (the centre of mass above each one's middle line)
     * and roll into each other: one placement "on its side", stability 1 − 2Ω/4π, tipping over the
     * facet's ends atan(100/a). Its representative facet (all have the same solid angle): the
     * smallest normal, (cos, sin)(32.5 · 2π/64) ≈ (−0.9988, −0.0491, 0). Ranks: side, bottom, top.
     */
    @Test
    void cylinderLiesOnItsSideOrStandsOnAnEnd() {
        int n = 64;
        Part cylinder = cylinder(n, 5, 200);
        List<Placement> ps = RestingPlacements.compute(cylinder.triangles(), cylinder.com(), cylinder.faces());
        assertEquals(3, ps.size());
        double a = 5 * Math.cos(Math.PI / n), h = 100;
        double end = (2 * Math.PI - 2 * n * Math.asin(h * Math.sin(Math.PI / n) / Math.sqrt(a * a + h * h))) / FOUR_PI;

        Placement side = ps.get(0);
        assertEquals(List.of("side"), side.supportFaces());
        assertEquals(0, side.downNormal()[2], 1e-12);
        double phi = 32.5 * 2 * Math.PI / n;
        assertArrayEquals(v(Math.cos(phi), Math.sin(phi), 0), side.downNormal(), 1e-12);
        assertEquals(1 - 2 * end, side.stability(), 1e-12);
        assertEquals(Math.atan(100 / a), side.tippingAngle(), 1e-12);
        checkOnTable(cylinder, side);
        // lying on the facet between the corners at 32 and 33 · 2π/64: those, at both ends, touch
        List<Integer> touching = new ArrayList<>();
        for (int k = 0; k < n; k++) {
            for (double z : new double[] {0, 200}) {
                double[] rim = side.toTable().point(v(5 * Math.cos(2 * Math.PI * k / n), 5 * Math.sin(2 * Math.PI * k / n), z));
                if (Math.abs(rim[2]) < 1e-9) {
                    touching.add(k);
                }
            }
        }
        assertEquals(List.of(32, 32, 33, 33), touching);

        String[] ends = {"bottom", "top"};
        double[][] normals = {v(0, 0, -1), v(0, 0, 1)};
        for (int i = 0; i < 2; i++) {
            Placement p = ps.get(i + 1);
            assertArrayEquals(normals[i], p.downNormal(), 1e-12);
            assertEquals(List.of(ends[i]), p.supportFaces());
            assertEquals(end, p.stability(), 1e-12);
            assertEquals(Math.atan(a / 100), p.tippingAngle(), 1e-12);
            checkOnTable(cylinder, p);
        }
        checkCommon(cylinder, ps);
    }

    /**
     * The same cylinder with its centre of mass 2 mm off the axis, at (2, 0, 100): it rolls to its
     * heavy side. The two facets beside +x (normals at ∓π/64) are the lowest, the centre of mass
     * a − 2·cos(π/64) ≈ 2.990 above them; every other facet rolls down to them, so the side
     * placement keeps everything but the ends: 1 − 2Ω/4π, with Ω now the 64-gon seen from (2, 0)
     * at 100 (the polygon integral), represented by the facet of normal (cos, −sin, 0)(π/64) (the
     * smaller normal of the two), tipping atan(100 / 2.990). The ends tip over their edge nearest
     * to (2, 0): atan(2.990 / 100).
     */
    @Test
    void cylinderWithItsCentreOfMassOffTheAxisRollsToItsHeavySide() {
        int n = 64;
        Part axial = cylinder(n, 5, 200);
        Part cylinder = new Part(axial.triangles(), axial.faces(), v(2, 0, 100));
        List<Placement> ps = RestingPlacements.compute(cylinder.triangles(), cylinder.com(), cylinder.faces());
        assertEquals(3, ps.size());
        double[][] rim = new double[n][];
        for (int k = 0; k < n; k++) {
            rim[k] = new double[] {5 * Math.cos(2 * Math.PI * k / n), 5 * Math.sin(2 * Math.PI * k / n)};
        }
        double end = polygon(rim, new double[] {2, 0}, 100) / FOUR_PI;
        double low = 5 * Math.cos(Math.PI / n) - 2 * Math.cos(Math.PI / n);
        Placement side = ps.get(0);
        assertEquals(List.of("side"), side.supportFaces());
        assertArrayEquals(v(Math.cos(Math.PI / n), -Math.sin(Math.PI / n), 0), side.downNormal(), 1e-12);
        assertEquals(1 - 2 * end, side.stability(), 1e-12);
        assertEquals(Math.atan(100 / low), side.tippingAngle(), 1e-12);
        for (int i = 1; i < 3; i++) {
            assertEquals(List.of(i == 1 ? "bottom" : "top"), ps.get(i).supportFaces());
            assertEquals(end, ps.get(i).stability(), 1e-12);
            assertEquals(Math.atan(low / 100), ps.get(i).tippingAngle(), 1e-12);
        }
        checkCommon(cylinder, ps);
    }

    // ------------------------------------------------------------------ 3. the L

    /**
     * An L in x-z extruded 30 along y: a foot x 0…60, z 0…10 and an upright x 0…10, z 10…60. Its
     * centre of mass from the two rectangles: x = (600·30 + 500·5) / 1100 = 18.636 = z, y = 15.
     * The hull has 7 faces: z = 0 (bottom), x = 0 (back), y = 0 and y = 30 (the L's pentagonal
     * hull), x = 60 (the foot's end, 10 high), z = 60 (the upright's top, 10 wide), and the slant
     * x + z = 70 from the foot's top edge to the upright's, across the inner corner.
     * <ul>
     * <li>end x = 60 and top z = 60: the centre of mass (18.6 from x = 0 and z = 0) falls outside
     * their 10 mm, both tip over their inner edge onto the slant: absent, their solid angles go to
     * the slant;</li>
     * <li>slant: the centre of mass drops onto its middle (35, 35), 23.14 = (70 − 37.27)/√2 high:
     * stable; no part face has a triangle in it (foot and upright touch it along an edge each), so
     * no support faces; own 0.1504, with the end's and the top's 0.0113 each, 0.1729;</li>
     * <li>y = 0, y = 30: the pentagon seen from 15 mm: 0.2436 each, tipping atan(18.64/15);</li>
     * <li>back and bottom (mirror images across x = z): 0.1700 each, tipping atan(15/18.64).</li>
     * </ul>
     * Order: y0, y30 (tie, normal (0,−1,0) first), slant, bottom (tie with back: standing as drawn,
     * down normal (0,0,−1), first), back.
     */
    @Test
    void lShapeRestsOnFiveHullFacesTheSlantWithoutSupportFaces() {
        Part l = lPrism();
        List<Placement> ps = RestingPlacements.compute(l.triangles(), l.com(), l.faces());
        double c = 20500.0 / 1100;
        double slantHeight = (70 - 2 * c) / Math.sqrt(2);
        double pentagon = polygon(new double[][] {{0, 0}, {60, 0}, {60, 10}, {10, 60}, {0, 60}}, new double[] {c, c}, 15) / FOUR_PI;
        double slant = (rectangle(50 * Math.sqrt(2), 30, slantHeight)
                + polygon(rect(0, 0, 10, 30), new double[] {c, 15}, 60 - c) // the end x = 60: z 0…10, y 0…30
                + polygon(rect(0, 0, 10, 30), new double[] {c, 15}, 60 - c)) / FOUR_PI; // the top z = 60: x 0…10
        double back = polygon(rect(0, 0, 60, 30), new double[] {c, 15}, c) / FOUR_PI;
        assertEquals(0.2436, pentagon, 1e-4);
        assertEquals(0.1729, slant, 1e-4);
        assertEquals(0.1700, back, 1e-4);
        double s = 1 / Math.sqrt(2);
        Object[][] expected = {
            {v(0, -1, 0), List.of("y0"), pentagon, Math.atan(c / 15)},
            {v(0, 1, 0), List.of("y30"), pentagon, Math.atan(c / 15)},
            {v(s, 0, s), List.of(), slant, Math.atan(15 / slantHeight)},
            {v(0, 0, -1), List.of("z0"), back, Math.atan(15 / c)},
            {v(-1, 0, 0), List.of("x0"), back, Math.atan(15 / c)}};
        assertEquals(expected.length, ps.size());
        for (int i = 0; i < expected.length; i++) {
            Placement p = ps.get(i);
            assertArrayEquals((double[]) expected[i][0], p.downNormal(), 1e-12, "rank " + (i + 1));
            assertEquals(expected[i][1], p.supportFaces(), "rank " + (i + 1));
            assertEquals((double) expected[i][2], p.stability(), 1e-12, "rank " + (i + 1));
            assertEquals((double) expected[i][3], p.tippingAngle(), 1e-12, "rank " + (i + 1));
            checkOnTable(l, p);
        }
        // on the slant, the foot's top edge (x = 60, z = 10) and the upright's (x = 10, z = 60) are on the table
        double[] placed = ps.get(2).toTable().points(new double[] {60, 0, 10, 60, 30, 10, 10, 0, 60, 10, 30, 60, 10, 15, 10});
        for (int i = 0; i < 12; i += 3) {
            assertEquals(0, placed[i + 2], 1e-9);
        }
        assertEquals(50 / Math.sqrt(2), placed[14], 1e-9, "the inner corner (10, 10) is (70 − 20)/√2 above the table");
        checkCommon(l, ps);
    }

    /**
     * The box (finely tessellated), the cylinder and the L turned about (1, 2, 3) by 0.7 rad and
     * their coordinates rounded to 9 decimals, as the knowledge base stores them: flat faces no
     * longer exactly flat (the hull must neither fold nor split them), the same placements with
     * the same values, their down normals turned likewise (the cylinder's side: perpendicular to its
     * turned axis, since which facet represents it is then up to rounding).
     */
    @Test
    void turnedAndRoundedPartsRestTheSameWay() {
        double[] axis = {1 / Math.sqrt(14), 2 / Math.sqrt(14), 3 / Math.sqrt(14)};
        for (Part part : List.of(box(true), cylinder(64, 5, 200), lPrism())) {
            Part turned = turned(part, axis, 0.7);
            List<Placement> before = RestingPlacements.compute(part.triangles(), part.com(), part.faces());
            List<Placement> after = RestingPlacements.compute(turned.triangles(), turned.com(), turned.faces());
            assertEquals(before.size(), after.size());
            for (Placement p : before) {
                Placement q = after.stream().filter(x -> x.supportFaces().equals(p.supportFaces())).findFirst().orElseThrow();
                assertEquals(p.stability(), q.stability(), 1e-7, p.supportFaces().toString());
                assertEquals(p.tippingAngle(), q.tippingAngle(), 1e-7, p.supportFaces().toString());
                double[] n = turn(p.downNormal(), axis, 0.7);
                if (p.supportFaces().equals(List.of("side"))) {
                    assertEquals(0, dot(q.downNormal(), turn(v(0, 0, 1), axis, 0.7)), 1e-7);
                } else {
                    assertArrayEquals(n, q.downNormal(), 1e-7, p.supportFaces().toString());
                }
                checkOnTable(turned, q, 1e-7);
            }
            checkCommon(turned, after, 1e-7);
        }
    }

    /**
     * The hull alone, with the tolerance the placements use (1e-9 × size). 4,000 points scattered
     * over a 100 mm cube's faces with 1e-9 mm of noise (flat faces a little off flat, as a turned
     * part's are after rounding to 9 decimals): a closed surface (each triangle's neighbours have it
     * as theirs, V − E + F = 2), no two neighbours folded onto each other (their normals at least
     * 90° apart at the cube's edges, never opposite), and no point more than 1e-5 mm above the
     * plane of a triangle of inradius ≥ 0.5 mm. And the 3,000-sided prism Ø10 × 200, whose rim
     * corners lie 2.2e-5 mm off the neighbouring facets' planes: all 6,000 are corners of the hull.
     */
    @Test
    void theHullOfNoisyOrFinelyFacetedPointsIsClosedAndConvex() {
        java.util.Random random = new java.util.Random(7);
        double[] points = new double[4000 * 3];
        for (int i = 0; i < 4000; i++) {
            int face = random.nextInt(6);
            double u = random.nextDouble() * 100, w = random.nextDouble() * 100, side = (face % 2) * 100;
            double[] p = face / 2 == 0 ? v(side, u, w) : face / 2 == 1 ? v(u, side, w) : v(u, w, side);
            for (int k = 0; k < 3; k++) {
                points[i * 3 + k] = p[k] + random.nextGaussian() * 1e-9;
            }
        }
        ConvexHull3D hull = ConvexHull3D.of(points, 1e-9 * 100 * Math.sqrt(3));
        assertEquals(2, checkClosed(hull));
        for (int t = 0; t < hull.count; t++) {
            double[] a = hull.point(hull.corners[t * 3]), b = hull.point(hull.corners[t * 3 + 1]), c = hull.point(hull.corners[t * 3 + 2]);
            double[] n = {hull.normals[t * 3], hull.normals[t * 3 + 1], hull.normals[t * 3 + 2]};
            for (int k = 0; k < 3; k++) {
                int u = hull.neighbours[t * 3 + k];
                assertTrue(dot(n, new double[] {hull.normals[u * 3], hull.normals[u * 3 + 1], hull.normals[u * 3 + 2]}) > -0.5,
                        "triangles " + t + " and " + u + " folded");
            }
            double twiceArea = Math.sqrt(square(cross(sub(b, a), sub(c, a))));
            double perimeter = Math.sqrt(square(sub(b, a))) + Math.sqrt(square(sub(c, b))) + Math.sqrt(square(sub(a, c)));
            if (twiceArea / perimeter < 0.5) {
                continue;
            }
            for (int i = 0; i < points.length; i += 3) {
                double above = dot(n, sub(new double[] {points[i], points[i + 1], points[i + 2]}, a));
                assertTrue(above < 1e-5, "point " + i / 3 + " is " + above + " above triangle " + t);
            }
        }
        double[] rims = new double[6000 * 3];
        for (int k = 0; k < 3000; k++) {
            double x = 5 * Math.cos(2 * Math.PI * k / 3000), y = 5 * Math.sin(2 * Math.PI * k / 3000);
            System.arraycopy(new double[] {x, y, 0, x, y, 200}, 0, rims, k * 6, 6);
        }
        ConvexHull3D facets = ConvexHull3D.of(rims, 1e-9 * Math.sqrt(100 + 200 * 200));
        assertEquals(2, checkClosed(facets));
        assertEquals(2 * 6000 - 4, facets.count, "every rim corner a corner of the hull");
    }

    /** Asserts that each triangle's neighbours have it as theirs across the same edge; V − E + F. */
    private static int checkClosed(ConvexHull3D hull) {
        java.util.Set<Integer> corners = new java.util.HashSet<>();
        for (int t = 0; t < hull.count; t++) {
            for (int k = 0; k < 3; k++) {
                corners.add(hull.corners[t * 3 + k]);
                int u = hull.neighbours[t * 3 + k], a = hull.corners[t * 3 + k], b = hull.corners[t * 3 + (k + 1) % 3];
                boolean back = false;
                for (int j = 0; j < 3; j++) {
                    back |= hull.corners[u * 3 + j] == b && hull.corners[u * 3 + (j + 1) % 3] == a && hull.neighbours[u * 3 + j] == t;
                }
                assertTrue(back, "triangle " + t + " edge " + k);
            }
        }
        return corners.size() - hull.count * 3 / 2 + hull.count;
    }

    private static double[] sub(double[] a, double[] b) {
        return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    private static double square(double[] a) {
        return dot(a, a);
    }

    // ------------------------------------------------------------------ 4. common properties, speed

    @Test
    void aCentreOfMassOutsideTheHullIsRefused() {
        Part box = box(false);
        assertThrows(IllegalArgumentException.class,
                () -> RestingPlacements.compute(box.triangles(), v(50, 30, 40), box.faces()));
    }

    /** Not an assertion (the machine's speed is not the code's): the time is printed for the engineer. */
    @Test
    void aPrismOf3000SidesIsQuick() {
        Part prism = cylinder(3000, 50, 20);
        long start = System.nanoTime();
        List<Placement> ps = RestingPlacements.compute(prism.triangles(), prism.com(), prism.faces());
        long first = System.nanoTime() - start;
        start = System.nanoTime();
        RestingPlacements.compute(prism.triangles(), prism.com(), prism.faces());
        long second = System.nanoTime() - start;
        System.out.printf("RestingPlacements: 3000-sided prism, %d triangles: %.1f ms (first call here; the tests run"
                + " before it in this JVM may have warmed the code), %.1f ms (second call)%n",
                prism.triangles().length / 9, first / 1e6, second / 1e6);
        // on an end (each ≈ the disc's 2π(1 − 10/√(10² + 50²)) / 4π ≈ 0.402) or on its side
        assertEquals(3, ps.size());
        assertEquals(List.of("bottom"), ps.get(0).supportFaces());
        assertEquals(List.of("top"), ps.get(1).supportFaces());
        assertEquals(List.of("side"), ps.get(2).supportFaces());
        checkCommon(prism, ps);
    }

    /** Stabilities sum to 1, ranks run 1…n, every toTable is a proper rotation and puts the part on the table. */
    private static void checkCommon(Part part, List<Placement> ps) {
        checkCommon(part, ps, 1e-9);
    }

    private static void checkCommon(Part part, List<Placement> ps, double onTable) {
        double sum = 0;
        for (int i = 0; i < ps.size(); i++) {
            Placement p = ps.get(i);
            assertEquals(i + 1, p.rank());
            sum += p.stability();
            assertTrue(p.stability() > 0);
            if (i > 0) {
                assertTrue(p.stability() <= ps.get(i - 1).stability() + 1e-9);
            }
            double[] m = p.toTable().entries();
            double[][] r = {{m[0], m[1], m[2]}, {m[4], m[5], m[6]}, {m[8], m[9], m[10]}};
            for (int a = 0; a < 3; a++) {
                for (int b = 0; b < 3; b++) {
                    double dot = r[0][a] * r[0][b] + r[1][a] * r[1][b] + r[2][a] * r[2][b];
                    assertEquals(a == b ? 1 : 0, dot, 1e-12, "columns orthonormal");
                }
            }
            double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
                    + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
            assertEquals(1, det, 1e-12);
            assertArrayEquals(new double[] {0, 0, 0, 0, 0, 1}, new double[] {m[3], m[7], m[12], m[13], m[14], m[15]}, 0, "no x/y shift");
            checkOnTable(part, p, onTable);
        }
        assertEquals(1, sum, 1e-9);
    }

    /**
     * The down normal goes to −z by the smallest rotation (about n × −z by the angle between them:
     * trace 1 + 2 cos θ, the axis kept), every vertex lands on or above z = 0, the lowest on it, and
     * the support faces' triangles that lie in the plane land on it.
     */
    private static void checkOnTable(Part part, Placement p) {
        checkOnTable(part, p, 1e-9);
    }

    private static void checkOnTable(Part part, Placement p, double tolerance) {
        Rigid t = p.toTable();
        double[] n = p.downNormal();
        assertArrayEquals(v(0, 0, -1), t.direction(n), 1e-12);
        double cos = -n[2];
        double[] m = t.entries();
        assertEquals(1 + 2 * cos, m[0] + m[5] + m[10], 1e-12, "the smallest rotation");
        double[] axis = {n[1] * -1 - n[2] * 0, n[2] * 0 - n[0] * -1, 0};
        if (Math.hypot(axis[0], axis[1]) > 1e-9) {
            assertArrayEquals(axis, t.direction(axis), 1e-12, "about n × −z");
        } else if (cos < 0) {
            assertArrayEquals(new double[] {1, 0, 0, 0, -1, 0, 0, 0, -1}, new double[] {m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]}, 1e-12);
        }
        double[] placed = t.points(part.triangles());
        double lowest = Double.POSITIVE_INFINITY;
        for (int i = 2; i < placed.length; i += 3) {
            lowest = Math.min(lowest, placed[i]);
        }
        assertEquals(0, lowest, 1e-9);
        for (String face : p.supportFaces()) {
            double[] tris = t.points(part.faces().get(face));
            boolean onTable = false;
            for (int i = 0; i < tris.length; i += 9) {
                onTable |= Math.abs(tris[i + 2]) < tolerance && Math.abs(tris[i + 5]) < tolerance && Math.abs(tris[i + 8]) < tolerance;
            }
            assertTrue(onTable, face + " has a triangle on the table");
        }
    }

    // ------------------------------------------------------------------ closed formulas

    /** Solid angle of an a × b rectangle seen from d on its centre normal. */
    private static double rectangle(double a, double b, double d) {
        return 4 * Math.atan(a * b / (2 * d * Math.sqrt(4 * d * d + a * a + b * b)));
    }

    /**
     * Solid angle of a polygon (counter-clockwise, 2-D) seen from {@code d} above the point
     * {@code foot} of its plane: ∮ (1 − d / √(ρ² + d²)) dφ over the boundary in polar coordinates
     * about the foot. Along an edge at distance p from the foot, with ψ the angle from the foot's
     * perpendicular onto it, ρ = p / cos ψ and the integral is ψ − asin(d·sin ψ / √(p² + d²)).
     */
    private static double polygon(double[][] poly, double[] foot, double d) {
        double total = 0;
        for (int i = 0; i < poly.length; i++) {
            double[] a = {poly[i][0] - foot[0], poly[i][1] - foot[1]};
            double[] b = {poly[(i + 1) % poly.length][0] - foot[0], poly[(i + 1) % poly.length][1] - foot[1]};
            double len = Math.hypot(b[0] - a[0], b[1] - a[1]);
            double[] u = {(b[0] - a[0]) / len, (b[1] - a[1]) / len};
            double along = -(a[0] * u[0] + a[1] * u[1]);
            double[] q = {a[0] + along * u[0], a[1] + along * u[1]};
            double p = Math.hypot(q[0], q[1]);
            double turn = Math.signum(a[0] * b[1] - a[1] * b[0]);
            double psiA = Math.atan(((a[0] - q[0]) * u[0] + (a[1] - q[1]) * u[1]) / p);
            double psiB = Math.atan(((b[0] - q[0]) * u[0] + (b[1] - q[1]) * u[1]) / p);
            double k = d / Math.sqrt(p * p + d * d);
            total += turn * (psiB - Math.asin(k * Math.sin(psiB)) - psiA + Math.asin(k * Math.sin(psiA)));
        }
        return total;
    }

    private static double[][] rect(double u0, double v0, double u1, double v1) {
        return new double[][] {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
    }

    // ------------------------------------------------------------------ meshes

    private static Part box(boolean fine) {
        double[][] profile = rect(0, 0, 100, 60);
        Part p = prism(profile, new double[] {50, 30}, 5, 25, false, new String[] {"y0", "x100", "y60", "x0"}, "z5", "z25",
                fine ? 10 : 1);
        checkVolume(p, 100 * 60 * 20);
        return new Part(p.triangles(), p.faces(), v(50, 30, 15));
    }

    private static Part cylinder(int sides, double radius, double length) {
        double[][] profile = new double[sides][];
        for (int k = 0; k < sides; k++) {
            profile[k] = new double[] {radius * Math.cos(2 * Math.PI * k / sides), radius * Math.sin(2 * Math.PI * k / sides)};
        }
        String[] ids = new String[sides];
        java.util.Arrays.fill(ids, "side");
        Part p = prism(profile, new double[] {0, 0}, 0, length, false, ids, "bottom", "top", 1);
        checkVolume(p, sides / 2.0 * radius * radius * Math.sin(2 * Math.PI / sides) * length);
        return new Part(p.triangles(), p.faces(), v(0, 0, length / 2));
    }

    /** The L profile in (x, z), extruded along y: (u, v, w) = (x, z, y), a mirror mapping. */
    private static Part lPrism() {
        double[][] profile = {{0, 0}, {60, 0}, {60, 10}, {10, 10}, {10, 60}, {0, 60}};
        // star-shaped about its inner corner: the caps are a fan from (10, 10)
        Part p = prism(profile, new double[] {10, 10}, 0, 30, true, new String[] {"z0", "x60", "z10", "x10", "z60", "x0"},
                "y0", "y30", 1);
        checkVolume(p, 1100 * 30);
        double c = 20500.0 / 1100;
        return new Part(p.triangles(), p.faces(), v(c, 15, c));
    }

    /**
     * A prism: the profile (u, v) counter-clockwise, from w0 to w1, each side quad split into
     * {@code grid}² squares of two triangles, the caps a fan from {@code centre} (points in the
     * middle of flat faces). {@code mirror}: (u, v, w) → (x, z, y), windings reversed to stay outward.
     */
    private static Part prism(double[][] profile, double[] centre, double w0, double w1, boolean mirror, String[] sideIds,
            String bottomId, String topId, int grid) {
        Map<String, List<double[]>> faces = new LinkedHashMap<>();
        int n = profile.length;
        for (int i = 0; i < n; i++) {
            double[] a = profile[i], b = profile[(i + 1) % n];
            for (int s = 0; s < grid; s++) {
                for (int r = 0; r < grid; r++) {
                    double[] a0 = lerp(a, b, (double) s / grid), b0 = lerp(a, b, (double) (s + 1) / grid);
                    double z0 = w0 + (w1 - w0) * r / grid, z1 = w0 + (w1 - w0) * (r + 1) / grid;
                    add(faces, sideIds[i], mirror, uvw(a0, z0), uvw(b0, z0), uvw(b0, z1));
                    add(faces, sideIds[i], mirror, uvw(a0, z0), uvw(b0, z1), uvw(a0, z1));
                }
            }
        }
        for (int i = 0; i < n; i++) {
            double[] a = profile[i], b = profile[(i + 1) % n];
            if (java.util.Arrays.equals(a, centre) || java.util.Arrays.equals(b, centre)) {
                continue;
            }
            for (int s = 0; s < grid; s++) {
                double[] a0 = lerp(a, b, (double) s / grid), b0 = lerp(a, b, (double) (s + 1) / grid);
                add(faces, topId, mirror, uvw(centre, w1), uvw(a0, w1), uvw(b0, w1));
                add(faces, bottomId, mirror, uvw(centre, w0), uvw(b0, w0), uvw(a0, w0));
            }
        }
        Map<String, double[]> flat = new LinkedHashMap<>();
        List<Double> all = new ArrayList<>();
        for (Map.Entry<String, List<double[]>> f : faces.entrySet()) {
            double[] t = new double[f.getValue().size() * 9];
            int k = 0;
            for (double[] tri : f.getValue()) {
                for (double x : tri) {
                    t[k++] = x;
                    all.add(x);
                }
            }
            flat.put(f.getKey(), t);
        }
        if (mirror) {
            for (Map.Entry<String, double[]> f : flat.entrySet()) {
                f.setValue(mirrored(f.getValue()));
            }
            all.clear();
            for (double[] t : flat.values()) {
                for (double x : t) {
                    all.add(x);
                }
            }
        }
        return new Part(all.stream().mapToDouble(Double::doubleValue).toArray(), flat, null);
    }

    private static double[] uvw(double[] uv, double w) {
        return new double[] {uv[0], uv[1], w};
    }

    private static double[] lerp(double[] a, double[] b, double t) {
        return t == 0 ? a : t == 1 ? b : new double[] {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t};
    }

    private static void add(Map<String, List<double[]>> faces, String id, boolean mirror, double[] a, double[] b, double[] c) {
        faces.computeIfAbsent(id, k -> new ArrayList<>()).add(new double[] {a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]});
    }

    /** (u, v, w) → (x, y, z) = (u, w, v): a reflection, so each triangle's corners 2 and 3 swap. */
    private static double[] mirrored(double[] t) {
        double[] out = new double[t.length];
        for (int i = 0; i < t.length; i += 9) {
            int[] corner = {0, 2, 1};
            for (int c = 0; c < 3; c++) {
                int from = i + corner[c] * 3;
                out[i + c * 3] = t[from];
                out[i + c * 3 + 1] = t[from + 2];
                out[i + c * 3 + 2] = t[from + 1];
            }
        }
        return out;
    }

    /** The divergence theorem: the enclosed volume (positive only when every triangle is wound outwards). */
    private static void checkVolume(Part p, double expected) {
        double volume = 0;
        double[] t = p.triangles();
        for (int i = 0; i < t.length; i += 9) {
            volume += (t[i] * (t[i + 4] * t[i + 8] - t[i + 5] * t[i + 7]) - t[i + 1] * (t[i + 3] * t[i + 8] - t[i + 5] * t[i + 6])
                    + t[i + 2] * (t[i + 3] * t[i + 7] - t[i + 4] * t[i + 6])) / 6;
        }
        assertEquals(expected, volume, 1e-6 * expected, "the test mesh encloses its volume, wound outwards");
    }

    /** The part turned about the unit {@code axis} (Rodrigues), its coordinates rounded to 9 decimals. */
    private static Part turned(Part part, double[] axis, double angle) {
        Map<String, double[]> faces = new LinkedHashMap<>();
        for (Map.Entry<String, double[]> f : part.faces().entrySet()) {
            faces.put(f.getKey(), turnedPoints(f.getValue(), axis, angle));
        }
        return new Part(turnedPoints(part.triangles(), axis, angle), faces, turn(part.com(), axis, angle));
    }

    private static double[] turnedPoints(double[] flat, double[] axis, double angle) {
        double[] out = new double[flat.length];
        for (int i = 0; i < flat.length; i += 3) {
            double[] q = turn(new double[] {flat[i], flat[i + 1], flat[i + 2]}, axis, angle);
            for (int k = 0; k < 3; k++) {
                out[i + k] = Math.round(q[k] * 1e9) / 1e9;
            }
        }
        return out;
    }

    private static double[] turn(double[] x, double[] k, double angle) {
        double c = Math.cos(angle), s = Math.sin(angle), kx = dot(k, x);
        double[] cross = {k[1] * x[2] - k[2] * x[1], k[2] * x[0] - k[0] * x[2], k[0] * x[1] - k[1] * x[0]};
        return new double[] {
            x[0] * c + cross[0] * s + k[0] * kx * (1 - c),
            x[1] * c + cross[1] * s + k[1] * kx * (1 - c),
            x[2] * c + cross[2] * s + k[2] * kx * (1 - c)};
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    private static double[] v(double x, double y, double z) {
        return new double[] {x, y, z};
    }
}
