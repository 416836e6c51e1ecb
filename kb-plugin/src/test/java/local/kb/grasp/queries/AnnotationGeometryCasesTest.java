package local.kb.grasp.queries;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringReader;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.function.UnaryOperator;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.parts.Brep;
import local.kb.grasp.parts.OntoBrepWriter;
import local.kb.grasp.parts.Vec3;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * Geometry cases of the pair annotation beyond the demo parts: a cube turned by an arbitrary
 * rotation and moved (with reversed faces) gives the same conditions as an axis-aligned one,
 * and the 1 degree tolerance: faces 0.5 degrees off antiparallel pair up, 2 degrees do not.
 */
class AnnotationGeometryCasesTest {
    private DemoKnowledgeBase kb;

    @BeforeEach
    void open() {
        kb = new DemoKnowledgeBase();
    }

    @AfterEach
    void close() {
        kb.close();
    }

    @Test
    void rotatedAndTranslatedCubeHasTheSameConditions() {
        // rotation by 37 degrees about the axis (1, 2, 3)/|.|, then a shift by (120, -45, 300)
        Vec3 axis = new Vec3(1, 2, 3).normalize();
        double angle = Math.toRadians(37);
        UnaryOperator<Vec3> move = p -> rotate(p, axis, angle).add(new Vec3(120, -45, 300));
        UnaryOperator<Vec3> turn = n -> rotate(n, axis, angle);
        Brep cube = new Brep();
        double a = 50;
        Vec3[][] faces = {
            {new Vec3(0, 0, -1), new Vec3(0, 0, 0), new Vec3(a, 0, 0), new Vec3(a, a, 0), new Vec3(0, a, 0)},
            {new Vec3(0, 0, 1), new Vec3(0, 0, a), new Vec3(a, 0, a), new Vec3(a, a, a), new Vec3(0, a, a)},
            {new Vec3(-1, 0, 0), new Vec3(0, 0, 0), new Vec3(0, a, 0), new Vec3(0, a, a), new Vec3(0, 0, a)},
            {new Vec3(1, 0, 0), new Vec3(a, 0, 0), new Vec3(a, a, 0), new Vec3(a, a, a), new Vec3(a, 0, a)},
            {new Vec3(0, -1, 0), new Vec3(0, 0, 0), new Vec3(a, 0, 0), new Vec3(a, 0, a), new Vec3(0, 0, a)},
            {new Vec3(0, 1, 0), new Vec3(0, a, 0), new Vec3(a, a, 0), new Vec3(a, a, a), new Vec3(0, a, a)}};
        Set<Integer> reversed = Set.of(2, 4);
        for (int f = 0; f < faces.length; f++) {
            cube.polygonFace(turn.apply(faces[f][0]), reversed.contains(f + 1),
                    move.apply(faces[f][1]), move.apply(faces[f][2]), move.apply(faces[f][3]), move.apply(faces[f][4]));
        }
        Map<String, Map<String, Double>> conditions = annotate("TurnedCube", cube);

        assertEquals(9, conditions.size(), conditions::toString);
        long pairs = 0;
        for (Map.Entry<String, Map<String, Double>> c : conditions.entrySet()) {
            if (c.getKey().contains("TwoParallelPlanarFacesOutwards_")) {
                pairs++;
                assertEquals(50, c.getValue().get("distanceEuclidean"), 1e-6, c.getKey());
                assertEquals(2500, c.getValue().get("overlappingArea"), 1e-4, c.getKey());
            } else {
                assertTrue(c.getKey().contains("PlanarFaceOutwards_"), c.getKey());
                assertEquals(2500, c.getValue().get("area"), 1e-4, c.getKey());
            }
        }
        assertEquals(3, pairs);
    }

    @Test
    void halfADegreePairsUpTwoDegreesDoNot() {
        Brep part = new Brep();
        // Face1: a 20 mm square at z = 0 facing down
        part.polygonFace(new Vec3(0, 0, -1), false, new Vec3(-10, -10, 0), new Vec3(10, -10, 0), new Vec3(10, 10, 0), new Vec3(-10, 10, 0));
        // Face2 at z = 30 and Face3 at z = 60, facing up but tilted about their first edge by 0.5 and 2 degrees
        tiltedSquare(part, 30, 0.5);
        tiltedSquare(part, 60, 2);
        Map<String, Map<String, Double>> conditions = annotate("TiltedFaces", part);

        List<String> pairs = conditions.keySet().stream().filter(k -> k.contains("TwoParallel")).toList();
        assertEquals(List.of("http://kb.local/rest/kb/cad/test-tiltedfaces.owl#TwoParallelPlanarFacesOutwards_Face1-Face2"), pairs);
        // gap along the mean outward normal from Face1's first corner to Face2's (both on x = y = -10):
        // 30 * (1 + cos 0.5°) / 2
        double theta = Math.toRadians(0.5);
        assertEquals(15 * (1 + Math.cos(theta)), conditions.get(pairs.get(0)).get("distanceEuclidean"), 1e-6);
        // the tilted square covers the flat one almost fully when projected (400 cos 0.5° up to a 0.3 mm sliver)
        assertEquals(400, conditions.get(pairs.get(0)).get("overlappingArea"), 4);
    }

    /** A 20 mm square whose first edge lies at height z along x, tilted upwards about that edge. */
    private static void tiltedSquare(Brep part, double z, double degrees) {
        double t = Math.toRadians(degrees);
        Vec3 up = new Vec3(0, -Math.sin(t), Math.cos(t));
        Vec3 along = new Vec3(0, Math.cos(t), Math.sin(t)).scale(20);
        Vec3 c0 = new Vec3(-10, -10, z);
        Vec3 c1 = new Vec3(10, -10, z);
        part.polygonFace(up, false, c0, c1, c1.add(along), c0.add(along));
    }

    private Map<String, Map<String, Double>> annotate(String name, Brep shape) {
        String turtle = OntoBrepWriter.partDocument(name, name, "test-" + name.toLowerCase(), shape);
        try {
            kb.connection.add(new StringReader(turtle), "", RDFFormat.TURTLE);
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
        String object = DemoKnowledgeBase.object(name);
        new Annotator(kb.connection, kb.files).annotate(object);
        String query = SparqlFiles.appendValues(kb.files.read("annotation/conditions.rq"), "?object", List.of("<" + object + ">"));
        Map<String, Map<String, Double>> conditions = new TreeMap<>();
        for (BindingSet row : QueryResults.asList(kb.connection.prepareTupleQuery(query).evaluate())) {
            Map<String, Double> parameters = conditions.computeIfAbsent(row.getValue("geoCondI").stringValue(), k -> new TreeMap<>());
            for (String p : List.of("distanceEuclidean", "overlappingArea", "radius", "area")) {
                if (row.hasBinding(p)) {
                    parameters.put(p, ((Literal) row.getValue(p)).doubleValue());
                }
            }
        }
        return conditions;
    }

    /** Rodrigues' rotation of v about the unit axis k. */
    private static Vec3 rotate(Vec3 v, Vec3 k, double angle) {
        double c = Math.cos(angle);
        double s = Math.sin(angle);
        return v.scale(c).add(k.cross(v).scale(s)).add(k.scale(k.dot(v) * (1 - c)));
    }
}
