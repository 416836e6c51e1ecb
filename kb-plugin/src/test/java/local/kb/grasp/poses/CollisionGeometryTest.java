package local.kb.grasp.poses;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;

import org.junit.jupiter.api.Test;

/** The planner's geometry on cases worked out by hand, and its hierarchy against plain loops. */
class CollisionGeometryTest {
    /** The closed cube [0,10]³ wound outwards, 12 triangles. */
    static double[] cube() {
        double[][] q = {
            {0, 0, 0, 0, 10, 0, 10, 10, 0, 10, 0, 0}, {0, 0, 10, 10, 0, 10, 10, 10, 10, 0, 10, 10},
            {0, 0, 0, 0, 0, 10, 0, 10, 10, 0, 10, 0}, {10, 0, 0, 10, 10, 0, 10, 10, 10, 10, 0, 10},
            {0, 0, 0, 10, 0, 0, 10, 0, 10, 0, 0, 10}, {0, 10, 0, 0, 10, 10, 10, 10, 10, 10, 10, 0}};
        double[] t = new double[12 * 9];
        int k = 0;
        for (double[] f : q) {
            int[][] tris = {{0, 1, 2}, {0, 2, 3}};
            for (int[] tri : tris) {
                for (int v : tri) {
                    t[k++] = f[v * 3];
                    t[k++] = f[v * 3 + 1];
                    t[k++] = f[v * 3 + 2];
                }
            }
        }
        return t;
    }

    @Test
    void crossingTrianglesOverlapTouchingOnesDoNot() {
        double[] a = {0, 0, 0, 10, 0, 0, 0, 10, 0};
        assertTrue(Separation.trianglesOverlap(a, 0, new double[] {1, 1, -1, 1, 1, 1, 3, 1, 1}, 0), "pierces a");
        assertFalse(Separation.trianglesOverlap(a, 0, new double[] {1, 1, 0, 2, 1, 0, 1, 2, 0}, 0), "coplanar: touching");
        assertFalse(Separation.trianglesOverlap(a, 0, new double[] {1, 1, 0, 1, 1, 5, 2, 1, 5}, 0), "standing on a: touching");
        assertFalse(Separation.trianglesOverlap(a, 0, new double[] {1, 1, 0.5, 2, 1, 0.5, 1, 2, 0.5}, 0), "above a");
        // b above a, swept down through it: hits; swept sideways: does not
        double[] b = {1, 1, 5, 2, 1, 5, 1, 2, 5};
        assertTrue(Separation.sweptTriangleOverlaps(b, 0, new double[] {0, 0, -10}, a, 0));
        assertFalse(Separation.sweptTriangleOverlaps(b, 0, new double[] {20, 0, 0}, a, 0));
        assertFalse(Separation.sweptTriangleOverlaps(b, 0, new double[] {0, 0, -5}, a, 0), "stops on a: touching");
    }

    @Test
    void hierarchyFindsWhatPlainLoopsFind() {
        Random random = new Random(7);
        double[] mesh = new double[2000 * 9];
        for (int i = 0; i < mesh.length; i += 9) {
            double x = random.nextDouble() * 100, y = random.nextDouble() * 100, z = random.nextDouble() * 100;
            for (int v = 0; v < 9; v += 3) {
                mesh[i + v] = x + random.nextDouble() * 5;
                mesh[i + v + 1] = y + random.nextDouble() * 5;
                mesh[i + v + 2] = z + random.nextDouble() * 5;
            }
        }
        TriangleMesh bvh = new TriangleMesh(mesh);
        int hits = 0;
        for (int n = 0; n < 300; n++) {
            double[] q = new double[9];
            double x = random.nextDouble() * 100, y = random.nextDouble() * 100, z = random.nextDouble() * 100;
            for (int v = 0; v < 9; v += 3) {
                q[v] = x + random.nextDouble() * 8;
                q[v + 1] = y + random.nextDouble() * 8;
                q[v + 2] = z + random.nextDouble() * 8;
            }
            double[] sweep = {random.nextDouble() * 20 - 10, random.nextDouble() * 20 - 10, random.nextDouble() * 20 - 10};
            boolean plain = false, plainSwept = false;
            double nearest = Double.POSITIVE_INFINITY;
            for (int i = 0; i < mesh.length; i += 9) {
                plain |= Separation.trianglesOverlap(q, 0, mesh, i);
                plainSwept |= Separation.sweptTriangleOverlaps(q, 0, sweep, mesh, i);
                nearest = Math.min(nearest, TriangleMesh.pointTriangleDistance(new double[] {x, y, z}, mesh, i));
            }
            assertEquals(plain, bvh.overlapsTriangle(q, 0));
            assertEquals(plainSwept, bvh.sweptTriangleOverlaps(q, 0, sweep));
            assertEquals(Math.min(nearest, 30), bvh.distance(new double[] {x, y, z}, 30), 1e-9);
            hits += plain ? 1 : 0;
        }
        assertTrue(hits > 10, "the random cases include overlaps: " + hits);
    }

    @Test
    void insideCentreOfMassAndDistancesOfACube() {
        TriangleMesh cube = new TriangleMesh(cube());
        assertTrue(cube.contains(new double[] {5, 5, 5}));
        assertTrue(cube.contains(new double[] {0.1, 9.9, 0.1}));
        assertFalse(cube.contains(new double[] {15, 5, 5}));
        assertFalse(cube.contains(new double[] {-0.1, 5, 5}));
        assertArrayEquals(new double[] {5, 5, 5}, cube.centreOfMass(), 1e-9);
        assertEquals(5, cube.distance(new double[] {15, 5, 5}, 100), 1e-9);
        assertEquals(Math.sqrt(3), cube.distance(new double[] {11, 11, 11}, 100), 1e-9);
        assertEquals(3, cube.distance(new double[] {5, 5, 7}, 100), 1e-9, "inside: to the nearest face");
        assertArrayEquals(new double[] {0, 0, 0, 10, 10, 10}, cube.bounds(), 0);
    }

    /** The cube scaled by s and moved by (dx, dy, dz). */
    static double[] box(double s, double dx, double dy, double dz) {
        double[] t = cube();
        for (int i = 0; i < t.length; i += 3) {
            t[i] = t[i] * s + dx;
            t[i + 1] = t[i + 1] * s + dy;
            t[i + 2] = t[i + 2] * s + dz;
        }
        return t;
    }

    @Test
    void fullContainmentIsACollisionThoughNoTrianglesCross() {
        GripperModel.Link small = new GripperModel.Link("urn:small", Rigid.IDENTITY, new TriangleMesh(box(0.1, 0, 0, 0)), null);
        GripperModel.Link big = new GripperModel.Link("urn:big", Rigid.IDENTITY, new TriangleMesh(box(10, 0, 0, 0)), null);
        PartModel part = new PartModel("urn:part", box(5, 0, 0, 0)); // 50 mm cube on the table z = 0
        double[] down = {0, 0, -1};
        // a 1 mm link inside the part (at 20, 20, 20): no triangle crosses, the link is inside
        Collisions.Hit inside = new Collisions(part, GripperModel.of("urn:g", List.of(small), down))
                .check(Rigid.translation(new double[] {20, 20, 20}), 0, 0, down, 0);
        assertEquals("part", inside.obstacle());
        assertEquals(Collisions.Stage.GRASP, inside.stage());
        // the part inside a 100 mm link
        Collisions.Hit around = new Collisions(part, GripperModel.of("urn:g", List.of(big), down))
                .check(Rigid.translation(new double[] {-25, -25, 0}), 0, 0, down, 0);
        assertEquals("part", around.obstacle());
        // the small link beside the part, approaching from above through free space: free
        assertEquals(null, new Collisions(part, GripperModel.of("urn:g", List.of(small), down))
                .check(Rigid.translation(new double[] {60, 20, 20}), 0, 0, down, 30));
        // … but approaching sideways from inside the part's column it sweeps through the part
        Collisions.Hit swept = new Collisions(part, GripperModel.of("urn:g", List.of(small), down))
                .check(Rigid.translation(new double[] {60, 20, 20}), 0, 0, new double[] {1, 0, 0}, 40);
        assertEquals(Collisions.Stage.APPROACH, swept.stage());
        // below the table
        assertEquals("table", new Collisions(part, GripperModel.of("urn:g", List.of(small), down))
                .check(Rigid.translation(new double[] {60, 20, -0.5}), 0, 0, down, 0).obstacle());
    }

    @Test
    void rigidTransformationsComposeAndInvert() {
        // a quarter turn about z, then 10 along x
        Rigid r = Rigid.fromColumns(new double[] {0, 1, 0}, new double[] {-1, 0, 0}, new double[] {0, 0, 1}, new double[] {10, 0, 0});
        assertArrayEquals(new double[] {10, 1, 0}, r.point(new double[] {1, 0, 0}), 1e-12);
        assertArrayEquals(new double[] {1, 0, 0}, r.inverse().point(new double[] {10, 1, 0}), 1e-12);
        assertArrayEquals(Rigid.IDENTITY.entries(), r.then(r.inverse()).entries(), 1e-12);
        assertArrayEquals(new double[] {0, 1, 0}, r.direction(new double[] {1, 0, 0}), 1e-12);
    }
}
