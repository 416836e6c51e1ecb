package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.Statement;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.Rio;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import local.kb.grasp.parts.Solids;
import local.kb.grasp.planning.GraspPlanner;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * What a client uploads stays asserted, term for term, until it is deleted; a delete leaves nothing
 * of the part behind. Over HTTP against the real server on the
 * project's ontologies; expectations from the uploaded files themselves (parsed independently with Rio).
 */
class StoredStatementsTest {
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String CAD = "http://kb.local/rest/kb/cad/";
    private static final String SCHUNK = "http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox";
    private static final SparqlFiles FILES = SparqlFiles.ofProject();
    private static final Path ONTOLOGIES = FILES.root().resolveSibling("ontologies");
    private ServerFixture f;

    @BeforeEach
    void start() throws IOException {
        f = new ServerFixture(c -> c.withOntologiesDir(ONTOLOGIES));
    }

    @AfterEach
    void stop() throws IOException {
        f.close();
    }

    @Test
    void fourCopiesOfOnePartStayAssertedExactlyAndDeleteAlone() throws Exception {
        String ring = Files.readString(ONTOLOGIES.resolve("parts").resolve("bearing-ring.ttl"));
        Map<String, Set<Statement>> copies = new LinkedHashMap<>();
        for (int i = 1; i <= 4; i++) {
            String prefix = "http://example.org/copies/f" + i;
            String turtle = ring.replace("@prefix : <" + CAD + "bearing-ring.owl#> .", "@prefix : <" + prefix + "#> .")
                    .replace("<" + CAD + "bearing-ring.owl>", "<" + prefix + ">")
                    .replace("grasp:BearingRing a smerobotics:Part", "<" + prefix + "#BearingRing> a smerobotics:Part");
            assertEquals(204, f.upload("text/turtle", turtle).statusCode());
            copies.put(prefix, new HashSet<>(Rio.parse(new StringReader(turtle), "", RDFFormat.TURTLE)));
            for (String uploaded : copies.keySet()) {
                assertEquals(copies.get(uploaded), statementsOf(uploaded), uploaded + " after uploading copy " + i);
            }
        }
        // an unrelated delete (of another part's label) strips nothing of the copies
        assertEquals(204, f.update("DELETE DATA { <" + GRASP + "CubeBlock> <http://www.w3.org/2000/01/rdf-schema#label> \"Cube block\" }").statusCode());
        assertEquals("false", f.query("ASK { <" + GRASP + "CubeBlock> <http://www.w3.org/2000/01/rdf-schema#label> ?l }", "text/plain").body().trim());
        for (String uploaded : copies.keySet()) {
            assertEquals(copies.get(uploaded), statementsOf(uploaded), uploaded + " after an unrelated DELETE DATA");
        }

        // annotate every copy, flag a face of each, then delete them one after the other
        for (String prefix : copies.keySet()) {
            annotate(prefix + "#BearingRing");
            assertEquals(204, f.update(SparqlFiles.fillValues(FILES.read("annotation/no-grasp.ru"), "(?face ?noGrasp)",
                    List.of("(<" + prefix + "#Face3> true)"))).statusCode());
        }
        long conditionsPerCopy = conditions(copies.keySet().iterator().next());
        assertEquals(5, conditionsPerCopy, "two cylinders, two annuli, one pair (docs/demo-parts.md)");
        List<String> remaining = new java.util.ArrayList<>(copies.keySet());
        while (!remaining.isEmpty()) {
            String gone = remaining.remove(0);
            delete(gone + "#BearingRing");
            assertEquals(0, mentioning(gone), "nothing of " + gone + " remains");
            for (String other : remaining) {
                Set<Statement> now = statementsOf(other);
                assertTrue(now.containsAll(copies.get(other)), other + " keeps every uploaded statement");
                assertEquals(conditionsPerCopy, conditions(other), other + " keeps its conditions");
            }
        }
    }

    @Test
    void deletingEachDemoPartLeavesNothingOfItAndTakesNothingElse() throws Exception {
        // object IRI -> the namespace of its file (the pillow block comes from the STEP import)
        Map<String, String> parts = new java.util.TreeMap<>();
        for (String[] p : List.of(new String[] {"CubeBlock", "cube-block"}, new String[] {"CylinderBasic", "cylinder-basic"},
                new String[] {"GraspDevObj", "grasp-dev-obj"}, new String[] {"BearingRing", "bearing-ring"},
                new String[] {"SlottedBlock", "slotted-block"}, new String[] {"FlangedShaft", "flanged-shaft"})) {
            parts.put(GRASP + p[0], CAD + p[1] + ".owl");
        }
        String pillow = CAD + "pillow-block-11678baf6cd37bda.owl";
        parts.put(pillow + "#PillowBlock", pillow);
        for (String object : parts.keySet()) {
            annotate(object);
            // planned with the Schunk gripper, the best pose saved: modes, poses and the saved grasp go with the part
            assertEquals(204, f.update(GraspPlanner.planUpdate(FILES, object, SCHUNK)).statusCode());
            List<String> poses = column(FILES.read("planning/grasps.rq"), "(?object ?gripper)", "(<" + object + "> <" + SCHUNK + ">)", "pose");
            if (!poses.isEmpty()) {
                assertEquals(204, f.update(SparqlFiles.fillValues(FILES.read("planning/save-grasp.ru"), "(?object ?gripper ?pose)",
                        List.of("(<" + object + "> <" + SCHUNK + "> <" + poses.get(0) + ">)"))).statusCode());
            }
        }
        assertTrue(count("PREFIX grasp: <" + GRASP + "> SELECT (COUNT(*) AS ?n) WHERE { ?s a grasp:SelectedGrasp }") >= 3,
                "the cube, the slotted block and the grasp development object have executable grasps");
        assertEquals(204, f.update(SparqlFiles.fillValues(FILES.read("annotation/no-grasp.ru"), "(?face ?noGrasp)",
                List.of("(<" + CAD + "cube-block.owl#Face1> true)"))).statusCode());
        for (Map.Entry<String, String> part : parts.entrySet()) {
            String prefix = part.getValue();
            long size = f.size();
            assertEquals(size, count("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }"), "size = COUNT(*)");
            long owned = mentioningEither(prefix, part.getKey());
            delete(part.getKey());
            assertEquals(0, mentioning(prefix), part.getKey() + ": nothing in its namespace remains");
            assertEquals(0, mentioningObject(part.getKey()), part.getKey() + ": nothing names it");
            assertEquals(0, count("PREFIX grasp: <" + GRASP + "> SELECT (COUNT(*) AS ?n) WHERE { ?m grasp:forObject ?o "
                    + "FILTER NOT EXISTS { ?o ?p ?x } }"), part.getKey() + ": no mode or saved grasp of a deleted part");
            assertEquals(size - owned, count("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }"), part.getKey() + ": exactly its own statements went (COUNT)");
            assertEquals(size - owned, f.size(), part.getKey() + ": exactly its own statements went (size)");
        }
    }

    @Test
    void aPartOfFourHundredFacesDeletesCompletely() throws Exception {
        String name = "RegularPrism400";
        assertEquals(204, f.upload("text/turtle", Solids.regularPrismTurtle(name, 400, 200, 50)).statusCode());
        long before = f.size();
        annotate(GRASP + name);
        assertTrue(f.size() > before);
        delete(GRASP + name);
        assertEquals(0, mentioning(CAD + "regular-prism400.owl"));
        assertEquals(0, mentioningObject(GRASP + name));
    }

    private void annotate(String object) throws Exception {
        for (String file : FILES.annotationUpdates()) {
            assertEquals(204, f.update(SparqlFiles.restrict(FILES.read(file), "object", List.of(object))).statusCode());
        }
    }

    private void delete(String object) throws Exception {
        assertEquals(204, f.update(SparqlFiles.fillValues(FILES.read("parts/delete.ru"), "?object", List.of("<" + object + ">"))).statusCode());
    }

    /** The asserted statements whose subject is the copy's document or in its namespace ({@code prefix#}). */
    private Set<Statement> statementsOf(String prefix) throws Exception {
        return construct("CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o FILTER (STR(?s) = \"" + prefix + "\" || STRSTARTS(STR(?s), \"" + prefix + "#\")) }");
    }

    private Set<Statement> construct(String q) throws Exception {
        var r = f.get("/repositories/kb?infer=false&query=" + ServerFixture.enc(q), "application/n-triples");
        assertEquals(200, r.statusCode(), r.body());
        Model m = Rio.parse(new StringReader(r.body()), "", RDFFormat.NTRIPLES);
        return new HashSet<>(m);
    }

    private long conditions(String prefix) throws Exception {
        String q = "PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> PREFIX grasp: <" + GRASP + "> SELECT (COUNT(DISTINCT ?c) AS ?n) "
                + "WHERE { ?c a ?k . ?k rdfs:subClassOf grasp:GeometricCondition FILTER STRSTARTS(STR(?c), \"" + prefix + "#\") }";
        return count(q);
    }

    /**
     * Statements with an IRI starting with {@code prefix} as subject, predicate or object (RDF4J's default
     * dataset is every graph), plus named graphs whose IRI starts with it.
     */
    private long mentioning(String prefix) throws Exception {
        String q = "SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o "
                + "FILTER (STRSTARTS(STR(?s), \"" + prefix + "\") || STRSTARTS(STR(?p), \"" + prefix + "\") "
                + "|| (isIRI(?o) && STRSTARTS(STR(?o), \"" + prefix + "\"))) }";
        String graphs = "SELECT (COUNT(DISTINCT ?g) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } FILTER STRSTARTS(STR(?g), \"" + prefix + "\") }";
        return count(q) + count(graphs);
    }

    /** Statements that mention an IRI starting with {@code prefix} or name {@code iri}, each counted once. */
    private long mentioningEither(String prefix, String iri) throws Exception {
        // two CONSTRUCTs joined here: one FILTER with both disjunctions counts some rows twice on RDF4J 5.2.0
        Set<Statement> all = new HashSet<>(construct("CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o FILTER (STRSTARTS(STR(?s), \"" + prefix
                + "\") || (isIRI(?o) && STRSTARTS(STR(?o), \"" + prefix + "\"))) }"));
        all.addAll(construct("CONSTRUCT { <" + iri + "> ?p ?o } WHERE { <" + iri + "> ?p ?o }"));
        all.addAll(construct("CONSTRUCT { ?s ?p <" + iri + "> } WHERE { ?s ?p <" + iri + "> }"));
        // what is about it: its grasp modes' and saved grasps' own statements (saved grasps are in grasp:)
        all.addAll(construct("CONSTRUCT { ?s ?p ?o } WHERE { ?s ?q <" + iri + "> ; ?p ?o }"));
        return all.size();
    }

    /** Statements with {@code iri} as subject or object. */
    private long mentioningObject(String iri) throws Exception {
        return count("SELECT (COUNT(*) AS ?n) WHERE { { <" + iri + "> ?p ?o } UNION { ?s ?p <" + iri + "> } }");
    }

    /** One column of a query file's rows for a trailing VALUES restriction. */
    private List<String> column(String query, String variables, String row, String name) throws Exception {
        var r = f.get("/repositories/kb?query=" + ServerFixture.enc(SparqlFiles.appendValues(query, variables, List.of(row))), "text/csv");
        assertEquals(200, r.statusCode(), r.body());
        List<String> lines = r.body().lines().toList();
        int index = List.of(lines.get(0).split(",")).indexOf(name);
        return lines.stream().skip(1).map(l -> l.split(",")[index]).toList();
    }

    private long count(String q) throws Exception {
        var r = f.get("/repositories/kb?infer=false&query=" + ServerFixture.enc(q), "text/csv");
        assertEquals(200, r.statusCode(), r.body());
        return Long.parseLong(r.body().lines().skip(1).findFirst().orElseThrow().trim());
    }
}
