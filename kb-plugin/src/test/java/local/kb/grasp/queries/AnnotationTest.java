package local.kb.grasp.queries;

import static local.kb.grasp.queries.DemoKnowledgeBase.face;
import static local.kb.grasp.queries.DemoKnowledgeBase.object;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Collectors;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * The annotation files on every demo part. Expected conditions are worked out by hand from
 * the part specifications in docs/demo-parts.md (face positions and outward normals), not
 * read from the generated files or the code.
 */
class AnnotationTest {
    private static final double PI = Math.PI;
    private static DemoKnowledgeBase kb;

    @BeforeAll
    static void annotateEverything() {
        kb = new DemoKnowledgeBase();
        new Annotator(kb.connection, kb.files).annotateAll();
    }

    @AfterAll
    static void close() {
        kb.close();
    }

    /** An expected condition: class local name, face numbers and its parameters (NaN = absent). */
    record Expected(String conditionClass, int[] faces, double distance, double overlap, double radius, double area) {
        static Expected outwards(int a, int b, double distance, double overlap) {
            return new Expected("TwoParallelPlanarFacesOutwards", new int[] {a, b}, distance, overlap, Double.NaN, Double.NaN);
        }
        static Expected inwards(int a, int b, double distance, double overlap) {
            return new Expected("TwoParallelPlanarFacesInwards", new int[] {a, b}, distance, overlap, Double.NaN, Double.NaN);
        }
        static Expected cylinderOut(int face, double radius) {
            return new Expected("CylindricalFaceOutwards", new int[] {face}, Double.NaN, Double.NaN, radius, Double.NaN);
        }
        static Expected cylinderIn(int face, double radius) {
            return new Expected("CylindricalFaceInwards", new int[] {face}, Double.NaN, Double.NaN, radius, Double.NaN);
        }
        static Expected planar(int face, double area) {
            return new Expected("PlanarFaceOutwards", new int[] {face}, Double.NaN, Double.NaN, Double.NaN, area);
        }
    }

    @Test
    void cubeBlock() {
        List<Expected> expected = new ArrayList<>(List.of(
                Expected.outwards(1, 2, 50, 2500), Expected.outwards(3, 4, 50, 2500), Expected.outwards(5, 6, 50, 2500)));
        for (int f = 1; f <= 6; f++) {
            expected.add(Expected.planar(f, 2500));
        }
        assertConditions("CubeBlock", "cube-block", expected);
    }

    @Test
    void cylinderBasic() {
        assertConditions("CylinderBasic", "cylinder-basic", List.of(
                Expected.cylinderOut(1, 20),
                Expected.outwards(2, 3, 50, 400 * PI),
                Expected.planar(2, 400 * PI), Expected.planar(3, 400 * PI)));
    }

    @Test
    void graspDevObjHasAllFiveConditionTypes() {
        double topArea = 2000 + 136 * PI;
        assertConditions("GraspDevObj", "grasp-dev-obj", List.of(
                Expected.outwards(1, 2, 30, topArea),
                Expected.outwards(3, 8, 30, 600),     // end x=0 and window wall x=30, back to back
                Expected.outwards(4, 5, 40, 1800),
                Expected.outwards(4, 10, 10, 600),
                Expected.outwards(5, 11, 10, 600),
                Expected.inwards(8, 9, 20, 600),      // the window's walls face each other
                Expected.inwards(10, 11, 20, 600),
                Expected.cylinderOut(6, 20),
                Expected.cylinderIn(7, 8),            // the bore
                Expected.planar(1, topArea), Expected.planar(2, topArea), Expected.planar(3, 1200),
                Expected.planar(4, 1800), Expected.planar(5, 1800), Expected.planar(8, 600),
                Expected.planar(9, 600), Expected.planar(10, 600), Expected.planar(11, 600)));
    }

    @Test
    void bearingRing() {
        assertConditions("BearingRing", "bearing-ring", List.of(
                Expected.cylinderOut(1, 30), Expected.cylinderIn(2, 20),
                Expected.outwards(3, 4, 15, 500 * PI),
                Expected.planar(3, 500 * PI), Expected.planar(4, 500 * PI)));
    }

    @Test
    void slottedBlock() {
        assertConditions("SlottedBlock", "slotted-block", List.of(
                Expected.outwards(1, 2, 30, 1000), Expected.outwards(1, 3, 30, 1000), Expected.outwards(1, 4, 15, 400),
                Expected.outwards(5, 7, 25, 600), Expected.outwards(6, 8, 25, 600), Expected.outwards(7, 8, 60, 1200),
                Expected.outwards(9, 10, 40, 1650),
                Expected.inwards(5, 6, 10, 600),
                Expected.planar(1, 2400), Expected.planar(2, 1000), Expected.planar(3, 1000), Expected.planar(4, 400),
                Expected.planar(5, 600), Expected.planar(6, 600), Expected.planar(7, 1200), Expected.planar(8, 1200),
                Expected.planar(9, 1650), Expected.planar(10, 1650)));
    }

    @Test
    void flangedShaft() {
        assertConditions("FlangedShaft", "flanged-shaft", List.of(
                Expected.outwards(1, 3, 10, 800 * PI), Expected.outwards(1, 5, 70, 100 * PI),
                Expected.cylinderOut(2, 30), Expected.cylinderOut(4, 10),
                Expected.planar(1, 900 * PI), Expected.planar(3, 800 * PI), Expected.planar(5, 100 * PI)));
    }

    @Test
    void annotatingTwiceAddsNothing() {
        long before = kb.connection.size();
        new Annotator(kb.connection, kb.files).annotateAll();
        new Annotator(kb.connection, kb.files).annotate(object("CubeBlock"));
        assertEquals(before, kb.connection.size());
    }

    @Test
    void conditionIrisFollowTheNamingRule() {
        // docs/design.md: the face's namespace + class local name _ face local name(s), the two ordered by IRI string
        String cubeNs = "http://kb.local/rest/kb/cad/cube-block.owl#";
        Map<String, Map<String, Value>> cube = conditionsOf("CubeBlock");
        assertTrue(cube.containsKey(cubeNs + "TwoParallelPlanarFacesOutwards_Face1-Face2"), cube.keySet()::toString);
        assertTrue(cube.containsKey(cubeNs + "PlanarFaceOutwards_Face6"));
        String devNs = "http://kb.local/rest/kb/cad/grasp-dev-obj.owl#";
        Map<String, Map<String, Value>> dev = conditionsOf("GraspDevObj");
        // "Face10" sorts before "Face4" as a string
        assertTrue(dev.containsKey(devNs + "TwoParallelPlanarFacesOutwards_Face10-Face4"), dev.keySet()::toString);
        assertTrue(dev.containsKey(devNs + "CylindricalFaceInwards_Face7"));
        // every condition of every demo part: exactly the minted form, no other
        for (String part : List.of("CubeBlock", "CylinderBasic", "GraspDevObj", "BearingRing", "SlottedBlock", "FlangedShaft")) {
            for (Map.Entry<String, Map<String, Value>> c : conditionsOf(part).entrySet()) {
                assertTrue(c.getKey().startsWith("http://kb.local/rest/kb/cad/"), c.getKey());
                assertFalse(c.getKey().contains("_" + part + "_"), c.getKey());
            }
        }
    }

    @Test
    void facePairRelationsAreAsserted() {
        String q = "PREFIX grasp: <" + DemoKnowledgeBase.GRASP + "> ASK { <" + face("grasp-dev-obj", 8)
                + "> grasp:isFrontToFrontParallelTo <" + face("grasp-dev-obj", 9) + "> . <"
                + face("cube-block", 1) + "> grasp:isBackToBackParallelTo <" + face("cube-block", 2) + "> }";
        assertTrue(kb.connection.prepareBooleanQuery(q).evaluate());
    }

    // --- helpers ---------------------------------------------------------------------------

    /** condition IRI → {class, faces (as a joined string), parameters} from conditions.rq */
    private static Map<String, Map<String, Value>> conditionsOf(String objectName) {
        String query = SparqlFiles.appendValues(kb.files.read("annotation/conditions.rq"), "?object",
                List.of(SparqlFiles.iri(object(objectName))));
        Map<String, Map<String, Value>> byCondition = new TreeMap<>();
        for (BindingSet row : QueryResults.asList(kb.connection.prepareTupleQuery(query).evaluate())) {
            Map<String, Value> entry = byCondition.computeIfAbsent(row.getValue("geoCondI").stringValue(), k -> new TreeMap<>());
            for (String name : row.getBindingNames()) {
                if (!name.equals("face")) {
                    entry.put(name, row.getValue(name));
                }
            }
            String faces = entry.containsKey("faces") ? entry.get("faces").stringValue() + " " : "";
            entry.put("faces", kb.connection.getValueFactory().createLiteral(faces + row.getValue("face").stringValue()));
        }
        return byCondition;
    }

    private static void assertConditions(String objectName, String fileStem, List<Expected> expected) {
        Map<String, Map<String, Value>> actual = conditionsOf(objectName);
        Map<String, Expected> expectedByKey = new TreeMap<>();
        for (Expected e : expected) {
            List<String> faces = new ArrayList<>();
            for (int f : e.faces()) {
                faces.add(face(fileStem, f));
            }
            expectedByKey.put(e.conditionClass() + " " + faces.stream().sorted().collect(Collectors.joining(" ")), e);
        }
        Map<String, Map<String, Value>> actualByKey = new TreeMap<>();
        for (Map<String, Value> a : actual.values()) {
            String cls = a.get("geoCondClass").stringValue();
            String faces = List.of(a.get("faces").stringValue().split(" ")).stream().sorted().collect(Collectors.joining(" "));
            actualByKey.put(cls.substring(cls.indexOf('#') + 1) + " " + faces, a);
        }
        assertEquals(expectedByKey.keySet(), actualByKey.keySet(), objectName + ": conditions (class and faces)");
        for (Map.Entry<String, Expected> e : expectedByKey.entrySet()) {
            Map<String, Value> a = actualByKey.get(e.getKey());
            assertParameter(e.getKey(), "distanceEuclidean", e.getValue().distance(), a, 1e-9);
            // areas of circular regions come from 128-segment tessellations: within 0.05 %
            assertParameter(e.getKey(), "overlappingArea", e.getValue().overlap(), a, 5e-4);
            assertParameter(e.getKey(), "radius", e.getValue().radius(), a, 1e-9);
            assertParameter(e.getKey(), "area", e.getValue().area(), a, 5e-4);
        }
    }

    private static void assertParameter(String what, String name, double expected, Map<String, Value> actual, double relTol) {
        Value v = actual.get(name);
        if (Double.isNaN(expected)) {
            assertTrue(v == null, what + ": no " + name + " expected, got " + v);
            return;
        }
        assertTrue(v != null, what + ": " + name + " missing");
        double got = ((Literal) v).doubleValue();
        assertEquals(expected, got, Math.max(1e-9, Math.abs(expected) * relTol), what + ": " + name);
    }
}
