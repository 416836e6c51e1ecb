package local.kb.grasp.brep;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Random;
import java.util.Set;

import org.apache.commons.math3.geometry.euclidean.threed.Rotation;
import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.junit.jupiter.api.Test;

/** The join keys of the pair search miss no pair, and the gap is the planes' signed distance. */
class NormalCellsTest {
    private static FaceGeometry face(Vector3D normal, Vector3D position, boolean forward) {
        return new FaceGeometry("f", new Surface.Plane(normal, () -> position), forward, () -> new double[0]);
    }

    private static Set<String> partnerCells(FaceGeometry f, double tolerance) {
        Set<String> cells = new HashSet<>();
        for (int k = 0; k < 8; k++) {
            cells.add(NormalCells.partnerCell(f, tolerance, k));
        }
        return cells;
    }

    @Test
    void everyFaceWithinTheToleranceOfAntiparallelSharesACell() {
        Random random = new Random(7);
        for (double tolerance : new double[] {1.0, 0.25, 5.0}) {
            for (int i = 0; i < 20_000; i++) {
                Vector3D u = new Vector3D(random.nextGaussian(), random.nextGaussian(), random.nextGaussian()).normalize();
                // v: -u turned by an angle just below the tolerance about a random axis across u
                Vector3D axis = Vector3D.crossProduct(u, new Vector3D(random.nextGaussian(), random.nextGaussian(),
                        random.nextGaussian())).normalize();
                double angle = Math.toRadians(tolerance) * (i % 2 == 0 ? 0.999999 : random.nextDouble());
                Vector3D v = new Rotation(axis, angle, org.apache.commons.math3.geometry.euclidean.threed.RotationConvention.VECTOR_OPERATOR)
                        .applyTo(u.negate());
                String cellOfV = NormalCells.cell(face(v, Vector3D.ZERO, true), tolerance);
                assertTrue(partnerCells(face(u, Vector3D.ZERO, true), tolerance).contains(cellOfV),
                        "u=" + u + " v=" + v + " tolerance " + tolerance);
            }
        }
    }

    @Test
    void axisNormalsAndSignedZeroShareCells() {
        // the outward normal -z of a reversed +z plane and a forward -z plane are the same cell
        assertEquals(NormalCells.cell(face(new Vector3D(0, 0, 1), Vector3D.ZERO, false), 1.0),
                NormalCells.cell(face(new Vector3D(-0.0, 0.0, -2), Vector3D.ZERO, true), 1.0));
        assertTrue(partnerCells(face(new Vector3D(0, 0, 1), Vector3D.ZERO, true), 1.0)
                .contains(NormalCells.cell(face(new Vector3D(0, 0, -1), Vector3D.ZERO, true), 1.0)));
    }

    @Test
    void gapIsTheSignedDistanceAlongTheOutwardNormal() {
        FaceGeometry bottomUp = face(new Vector3D(0, 0, 1), new Vector3D(3, 4, 0), true);
        FaceGeometry topDown = face(new Vector3D(0, 0, 1), new Vector3D(-7, 1, 50), false);
        FaceGeometry belowDown = face(new Vector3D(0, 0, -1), new Vector3D(0, 0, -20), true);
        // facing each other 50 apart; back to back 20 apart (the positions' x, y do not matter)
        assertEquals(50, NormalCells.antiparallelGap(bottomUp, topDown, 1.0), 1e-12);
        assertEquals(50, NormalCells.antiparallelGap(topDown, bottomUp, 1.0), 1e-12);
        assertEquals(-20, NormalCells.antiparallelGap(bottomUp, belowDown, 1.0), 1e-12);
        // 0.5 degrees off antiparallel: a pair at 1 degree, none at 0.25
        double t = Math.toRadians(0.5);
        FaceGeometry tilted = face(new Vector3D(Math.sin(t), 0, -Math.cos(t)), new Vector3D(0, 0, 10), true);
        // (p2 - p1) . (u1 - u2) / 2 with p2 - p1 = (-3, -4, 10), u1 - u2 = (-sin t, 0, 1 + cos t)
        assertEquals((3 * Math.sin(t) + 10 * (1 + Math.cos(t))) / 2, NormalCells.antiparallelGap(bottomUp, tilted, 1.0), 1e-12);
        assertThrows(FaceGeometryException.class, () -> NormalCells.antiparallelGap(bottomUp, tilted, 0.25));
        assertThrows(FaceGeometryException.class, () -> NormalCells.antiparallelGap(bottomUp, bottomUp, 1.0));
        assertThrows(FaceGeometryException.class, () -> NormalCells.partnerCell(bottomUp, 1.0, 8));
        assertThrows(FaceGeometryException.class, () -> NormalCells.cell(bottomUp, 0));
    }
}
