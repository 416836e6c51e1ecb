package local.kb.grasp.queries;

import static local.kb.grasp.queries.DemoKnowledgeBase.object;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.stream.Collectors;

import org.eclipse.rdf4j.model.Statement;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.junit.jupiter.api.Test;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.planning.GraspMode;
import local.kb.grasp.planning.GraspPlanner;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * Parts from different files whose object and face local names all coincide (CAD exports name
 * their faces Face1…; docs/design.md "Geometric conditions": IRIs minted in the face's namespace):
 * each part annotates, plans and deletes on its own.
 * <ul>
 * <li>A: the geometry of the demo CylinderBasic (r = 20, h = 50) as {@code <http://example.org/a#BearingRing>},
 * faces {@code <http://example.org/a#Face1…3>} (a hash namespace);</li>
 * <li>B: the demo {@code grasp:BearingRing} itself (r 30/20, h 15), faces {@code …/bearing-ring.owl#Face1…4};</li>
 * <li>C: the geometry of the demo CubeBlock (50 mm cube) as {@code <http://example.org/c/BearingRing>},
 * faces {@code <http://example.org/c/Face1…6>} (a slash namespace).</li>
 * </ul>
 * Expected conditions from docs/demo-parts.md, by hand.
 */
class CoincidingLocalNamesTest {
    private static final String A = "http://example.org/a#";
    private static final String C = "http://example.org/c/";
    private static final String B = "http://kb.local/rest/kb/cad/bearing-ring.owl#";
    private static final String PART_A = A + "BearingRing";
    private static final String PART_B = object("BearingRing");
    private static final String PART_C = C + "BearingRing";
    private static final double PI = Math.PI;

    @Test
    void eachPartHasItsOwnConditionsPlansAndDeletesAlone() throws IOException {
        try (DemoKnowledgeBase kb = withCopies()) {
            Annotator annotator = new Annotator(kb.connection, kb.files);
            for (String part : List.of(PART_A, PART_B, PART_C, object("CylinderBasic"), object("CubeBlock"))) {
                annotator.annotate(part);
            }

            Map<String, Map<String, Set<String>>> a = conditions(kb, PART_A);
            assertEquals(Set.of(A + "CylindricalFaceOutwards_Face1", A + "PlanarFaceOutwards_Face2", A + "PlanarFaceOutwards_Face3",
                    A + "TwoParallelPlanarFacesOutwards_Face2-Face3"), a.keySet());
            assertEquals(Set.of(A + "Face1"), a.get(A + "CylindricalFaceOutwards_Face1").get("face"));
            assertEquals(Set.of("20.0"), a.get(A + "CylindricalFaceOutwards_Face1").get("radius"), "one radius, A's own");
            assertEquals(Set.of(A + "Face2", A + "Face3"), a.get(A + "TwoParallelPlanarFacesOutwards_Face2-Face3").get("face"));
            assertNumber(50, a.get(A + "TwoParallelPlanarFacesOutwards_Face2-Face3").get("distanceEuclidean"), 1e-9);
            assertNumber(400 * PI, a.get(A + "PlanarFaceOutwards_Face2").get("area"), 400 * PI * 5e-4);

            Map<String, Map<String, Set<String>>> b = conditions(kb, PART_B);
            assertEquals(Set.of(B + "CylindricalFaceOutwards_Face1", B + "CylindricalFaceInwards_Face2", B + "PlanarFaceOutwards_Face3",
                    B + "PlanarFaceOutwards_Face4", B + "TwoParallelPlanarFacesOutwards_Face3-Face4"), b.keySet());
            assertEquals(Set.of(B + "Face1"), b.get(B + "CylindricalFaceOutwards_Face1").get("face"));
            assertEquals(Set.of("30.0"), b.get(B + "CylindricalFaceOutwards_Face1").get("radius"), "one radius, B's own");
            assertNumber(15, b.get(B + "TwoParallelPlanarFacesOutwards_Face3-Face4").get("distanceEuclidean"), 1e-9);
            assertNumber(500 * PI, b.get(B + "TwoParallelPlanarFacesOutwards_Face3-Face4").get("overlappingArea"), 500 * PI * 5e-4);

            Map<String, Map<String, Set<String>>> c = conditions(kb, PART_C);
            Set<String> expectedC = new TreeSet<>();
            for (int f = 1; f <= 6; f++) {
                expectedC.add(C + "PlanarFaceOutwards_Face" + f);
            }
            for (int f = 1; f <= 5; f += 2) {
                expectedC.add(C + "TwoParallelPlanarFacesOutwards_Face" + f + "-Face" + (f + 1));
            }
            assertEquals(expectedC, c.keySet());
            for (Map<String, Set<String>> condition : c.values()) {
                assertTrue(condition.get("face").stream().allMatch(f -> f.startsWith(C)), condition::toString);
            }

            // planning: each part's modes are those of the same geometry under its own names
            GraspPlanner planner = new GraspPlanner(kb.connection, kb.files);
            String schunk = DemoKnowledgeBase.SCHUNK;
            assertEquals(modes(planner.plan(object("CylinderBasic"), schunk), "http://kb.local/rest/kb/cad/cylinder-basic.owl#"),
                    modes(planner.plan(PART_A, schunk), A));
            assertEquals(modes(planner.plan(object("CubeBlock"), schunk), "http://kb.local/rest/kb/cad/cube-block.owl#"),
                    modes(planner.plan(PART_C, schunk), C));
            assertFalse(planner.plan(PART_B, schunk).isEmpty());
            for (GraspMode m : planner.plan(PART_B, schunk)) {
                assertTrue(m.condition().startsWith(B) && m.faces().stream().allMatch(f -> f.startsWith(B)), m::toString);
            }

            // deleting A takes nothing of B or C (nor of the CylinderBasic A was copied from)
            Map<String, Map<String, Set<String>>> cylinderBasic = conditions(kb, object("CylinderBasic"));
            delete(kb, PART_A);
            assertEquals(0, statementsMentioning(kb, "http://example.org/a"), "nothing of A's file remains");
            assertEquals(b, conditions(kb, PART_B));
            assertEquals(c, conditions(kb, PART_C));
            assertEquals(cylinderBasic, conditions(kb, object("CylinderBasic")));
            delete(kb, PART_C);
            assertEquals(0, statementsMentioning(kb, "http://example.org/c"), "nothing of C's file remains");
            assertEquals(b, conditions(kb, PART_B));
        }
    }

    @Test
    void annotatingRemovesConditionsNamedTheOldWay() throws IOException {
        try (DemoKnowledgeBase kb = withCopies()) {
            // what the earlier rule (class _ object local name _ face local name) left in a store
            // after annotating A and B: one condition with both Face1s and both radii
            String old = DemoKnowledgeBase.GRASP + "CylindricalFaceOutwards_BearingRing_Face1";
            kb.connection.prepareUpdate("PREFIX cad: <http://kb.local/rest/kb/cad.owl#> "
                    + "PREFIX grasp: <" + DemoKnowledgeBase.GRASP + "> INSERT DATA { <" + old + "> a grasp:CylindricalFaceOutwards ; "
                    + "cad:contains <" + A + "Face1> , <" + B + "Face1> ; cad:radius 20.0 , 30.0 . "
                    + "grasp:PlanarFaceOutwards_BearingRing_Face3 a grasp:PlanarFaceOutwards ; cad:contains <" + B + "Face3> ; cad:area 1.0 }")
                    .execute();

            new Annotator(kb.connection, kb.files).annotate(PART_B);

            assertFalse(kb.connection.hasStatement(kb.connection.getValueFactory().createIRI(old), null, null, false));
            assertFalse(kb.connection.hasStatement(kb.connection.getValueFactory().createIRI(DemoKnowledgeBase.GRASP
                    + "PlanarFaceOutwards_BearingRing_Face3"), null, null, false));
            Map<String, Map<String, Set<String>>> b = conditions(kb, PART_B);
            assertEquals(5, b.size(), b::toString);
            assertTrue(b.keySet().stream().allMatch(k -> k.startsWith(B)), b::toString);
            assertEquals(Set.of("30.0"), b.get(B + "CylindricalFaceOutwards_Face1").get("radius"));
            // a second annotation changes nothing
            long size = kb.connection.size();
            new Annotator(kb.connection, kb.files).annotate(PART_B);
            assertEquals(size, kb.connection.size());
        }
    }

    /** The demo knowledge base plus A and C, renamed copies of two demo part files. */
    private static DemoKnowledgeBase withCopies() throws IOException {
        DemoKnowledgeBase kb = new DemoKnowledgeBase();
        kb.connection.begin();
        kb.connection.add(new StringReader(copy(kb, "cylinder-basic", "CylinderBasic", A, "http://example.org/a")), "", RDFFormat.TURTLE);
        kb.connection.add(new StringReader(copy(kb, "cube-block", "CubeBlock", C, "http://example.org/c")), "", RDFFormat.TURTLE);
        kb.connection.commit();
        return kb;
    }

    private static String copy(DemoKnowledgeBase kb, String stem, String name, String namespace, String document) throws IOException {
        String turtle = Files.readString(kb.files.root().resolveSibling("ontologies").resolve("parts").resolve(stem + ".ttl"));
        String renamed = turtle
                .replace("@prefix : <http://kb.local/rest/kb/cad/" + stem + ".owl#> .", "@prefix : <" + namespace + "> .")
                .replace("<http://kb.local/rest/kb/cad/" + stem + ".owl>", "<" + document + ">")
                .replace("grasp:" + name + " a smerobotics:Part", "<" + namespace + "BearingRing> a smerobotics:Part");
        assertFalse(renamed.contains(stem + ".owl"), "every IRI of the copy is renamed");
        return renamed;
    }

    /** condition IRI → binding name → values (face IRIs, parameters), from annotation/conditions.rq. */
    private static Map<String, Map<String, Set<String>>> conditions(DemoKnowledgeBase kb, String part) {
        String query = SparqlFiles.appendValues(kb.files.read("annotation/conditions.rq"), "?object", List.of(SparqlFiles.iri(part)));
        Map<String, Map<String, Set<String>>> byCondition = new TreeMap<>();
        for (BindingSet row : QueryResults.asList(kb.connection.prepareTupleQuery(query).evaluate())) {
            Map<String, Set<String>> entry = byCondition.computeIfAbsent(row.getValue("geoCondI").stringValue(), k -> new TreeMap<>());
            for (String name : row.getBindingNames()) {
                Value v = row.getValue(name);
                if (!name.equals("object") && !name.equals("geoCondI")) {
                    entry.computeIfAbsent(name, k -> new TreeSet<>()).add(v.stringValue());
                }
            }
        }
        // the radius of a merged condition would show as two values in one set: keep sets, not single values
        for (String condition : byCondition.keySet()) {
            for (String parameter : List.of("radius", "area", "distanceEuclidean", "overlappingArea")) {
                List<String> all = new ArrayList<>();
                kb.connection.getStatements(kb.connection.getValueFactory().createIRI(condition),
                        kb.connection.getValueFactory().createIRI("http://kb.local/rest/kb/" + (parameter.equals("overlappingArea")
                                ? "bd-thesis-dev.owl#" : "cad.owl#") + parameter), null, false)
                        .forEach(s -> all.add(s.getObject().stringValue()));
                if (!all.isEmpty()) {
                    byCondition.get(condition).put(parameter, new TreeSet<>(all));
                }
            }
        }
        return byCondition;
    }

    /** Modes as (capability, condition class, condition local name, face local names, valid), namespace cut off. */
    private static Set<String> modes(List<GraspMode> modes, String namespace) {
        Set<String> out = new TreeSet<>();
        for (GraspMode m : modes) {
            assertTrue(m.condition().startsWith(namespace), m::toString);
            String faces = m.faces().stream().peek(f -> assertTrue(f.startsWith(namespace), f))
                    .map(f -> f.substring(namespace.length())).sorted().collect(Collectors.joining(" "));
            out.add(m.capability() + " " + m.conditionClass() + " " + m.condition().substring(namespace.length()) + " " + faces + " " + m.valid());
        }
        return out;
    }

    private static void delete(DemoKnowledgeBase kb, String part) {
        kb.connection.prepareUpdate(SparqlFiles.fillValues(kb.files.read("parts/delete.ru"), "?object", List.of(SparqlFiles.iri(part))))
                .execute();
    }

    /** Statements whose subject, predicate, object or graph is an IRI starting with {@code prefix}. */
    private static long statementsMentioning(DemoKnowledgeBase kb, String prefix) {
        long n = 0;
        for (Statement s : QueryResults.asList(kb.connection.getStatements(null, null, null, false))) {
            for (Value v : new Value[] {s.getSubject(), s.getPredicate(), s.getObject(), s.getContext()}) {
                if (v != null && v.isIRI() && v.stringValue().startsWith(prefix)) {
                    n++;
                    break;
                }
            }
        }
        return n;
    }

    private static void assertNumber(double expected, Set<String> values, double tolerance) {
        assertEquals(1, values.size(), values::toString);
        assertEquals(expected, Double.parseDouble(values.iterator().next()), tolerance);
    }
}
