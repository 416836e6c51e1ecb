package local.kb.grasp.brep;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Geometry;

class PolygonsTest {
    @Test
    void unionOfATriangulationIsOnePolygon() {
        Geometry square = Polygons.unionOfTriangles(FaceFixtures.rectangle(0, 0, 2, 3));
        assertEquals("Polygon", square.getGeometryType());
        assertEquals(6, square.getArea(), 1e-12);
    }

    @Test
    void twoTrianglesOfAQuadGiveTheQuadWhateverTheirWinding() {
        double[] concave = {0, 0, 4, 0, 1, 1, 0, 0, 1, 1, 0, 4}; // an arrowhead, split along its reflex diagonal
        assertEquals(4, Polygons.unionOfTriangles(concave).getArea(), 1e-12);
        assertTrue(Polygons.unionOfTriangles(concave).isValid());
        double[] mixedWinding = {0, 0, 2, 0, 2, 2, 0, 0, 0, 2, 2, 2};
        assertEquals(4, Polygons.unionOfTriangles(mixedWinding).getArea(), 1e-12);
        double[] overlapping = {0, 0, 2, 0, 0, 2, 0, 0, 2, 0, 1, 1}; // same side of the shared edge
        assertEquals(2, Polygons.unionOfTriangles(overlapping).getArea(), 1e-12);
    }

    @Test
    void degenerateAndDuplicateTrianglesAddNothing() {
        double[] triangles = FaceFixtures.concat(FaceFixtures.rectangle(0, 0, 2, 3),
                FaceFixtures.rectangle(0, 0, 2, 3), new double[] {0, 0, 1, 1, 2, 2}, new double[] {5, 5, 5, 5, 5, 5});
        assertEquals(6, Polygons.unionOfTriangles(triangles).getArea(), 1e-12);
        assertTrue(Polygons.unionOfTriangles(new double[] {0, 0, 1, 1, 2, 2}).isEmpty());
    }

    @Test
    void holesStayHoles() {
        double[] frame = FaceFixtures.ring(FaceFixtures.squareAlongRays(0, 0, 10, 4 * 2),
                FaceFixtures.squareAlongRays(0, 0, 5, 4 * 2));
        Geometry g = Polygons.unionOfTriangles(frame);
        assertEquals(400 - 100, g.getArea(), 1e-9);
        assertEquals(0, Polygons.intersectionArea(g, Polygons.unionOfTriangles(FaceFixtures.rectangle(-5, -5, 5, 5))), 1e-9);
    }

    @Test
    void touchingRegionsIntersectInNoArea() {
        Geometry a = Polygons.unionOfTriangles(FaceFixtures.rectangle(0, 0, 1, 1));
        assertEquals(0, Polygons.intersectionArea(a, Polygons.unionOfTriangles(FaceFixtures.rectangle(1, 0, 2, 1))));
        assertEquals(0, Polygons.intersectionArea(a, Polygons.unionOfTriangles(FaceFixtures.rectangle(1, 1, 2, 2))));
        assertEquals(0.25, Polygons.intersectionArea(a, Polygons.unionOfTriangles(FaceFixtures.rectangle(0.5, 0.5, 2, 2))), 1e-12);
    }

    @Test
    void sliversFromRoundedCoordinatesAreTouchingNotOverlapping() {
        // two 1 x 100 strips meeting along x = 1, the second rounded 3e-9 mm into the first
        Geometry a = Polygons.unionOfTriangles(FaceFixtures.rectangle(0, 0, 1, 100));
        Geometry sliver = Polygons.unionOfTriangles(FaceFixtures.rectangle(1 - 3e-9, 0, 2, 100));
        assertEquals(0, Polygons.intersectionArea(a, sliver));
        assertEquals(0, Polygons.intersectionArea(a, Polygons.unionOfTriangles(FaceFixtures.rectangle(1 - 3e-9, 1, 2, 99))));
        // a real overlap of a thousandth of a millimetre stays: 0.001 x 100
        Geometry thin = Polygons.unionOfTriangles(FaceFixtures.rectangle(1 - 1e-3, 0, 2, 100));
        assertEquals(0.1, Polygons.intersectionArea(a, thin), 1e-9);
        // turned (cos = 0.6, sin = 0.8), so not axis-aligned: the same through the overlay
        double[] turn = {0.6, -0.8, 0, 0.8, 0.6, 0};
        assertEquals(0, Polygons.intersectionArea(Polygons.transform(a, turn), Polygons.transform(sliver, turn)));
        assertEquals(0.1, Polygons.intersectionArea(Polygons.transform(a, turn), Polygons.transform(thin, turn)), 1e-9);
    }

    // regionOfTriangles: the same region from the triangulation's boundary, or the union when unsure

    @Test
    void regionOfAFanIsItsPolygonWithEveryVertex() {
        Geometry disc = Polygons.regionOfTriangles(FaceFixtures.fan(FaceFixtures.circle(0, 0, 10, 3000)));
        assertEquals("Polygon", disc.getGeometryType());
        assertEquals(3001, disc.getNumPoints()); // 3,000 corners, closed: no triangle edge left inside
        assertEquals(FaceFixtures.polygonArea(10, 3000), disc.getArea(), 1e-9);
    }

    @Test
    void regionKeepsHolesAndSeparatePieces() {
        Geometry frame = Polygons.regionOfTriangles(FaceFixtures.ring(FaceFixtures.squareAlongRays(0, 0, 10, 4 * 2),
                FaceFixtures.squareAlongRays(0, 0, 5, 4 * 2)));
        assertEquals(1, ((org.locationtech.jts.geom.Polygon) frame).getNumInteriorRing());
        assertEquals(400 - 100, frame.getArea(), 1e-9);
        Geometry two = Polygons.regionOfTriangles(FaceFixtures.concat(FaceFixtures.rectangle(0, 0, 1, 1),
                FaceFixtures.rectangle(2, 0, 4, 1)));
        assertEquals(2, two.getNumGeometries());
        assertEquals(1 + 2, two.getArea(), 1e-12);
    }

    @Test
    void regionCountsOverlappingOrRepeatedTrianglesOnce() {
        // two 2x2 squares overlapping in a 1x2 strip, same winding: their boundary crosses itself
        double[] overlapping = FaceFixtures.concat(FaceFixtures.rectangle(0, 0, 2, 2), FaceFixtures.rectangle(1, 0, 3, 2));
        assertEquals(3 * 2, Polygons.regionOfTriangles(overlapping).getArea(), 1e-12);
        double[] twice = FaceFixtures.concat(FaceFixtures.rectangle(0, 0, 2, 3), FaceFixtures.rectangle(0, 0, 2, 3));
        assertEquals(6, Polygons.regionOfTriangles(twice).getArea(), 1e-12);
        double[] mixedWinding = FaceFixtures.concat(FaceFixtures.rectangle(0, 0, 1, 1), new double[] {5, 5, 5, 6, 6, 5});
        assertEquals(1 + 0.5, Polygons.regionOfTriangles(mixedWinding).getArea(), 1e-12);
    }
}
