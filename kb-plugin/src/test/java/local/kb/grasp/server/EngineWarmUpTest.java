package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringReader;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.sail.memory.MemoryStore;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.parts.OntoBrepWriter;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * The warm-up's own part and the rehearsal it relies on: the fan of nearly antiparallel faces
 * gives the pair search perSide² candidates but only perSide conditions, and a rehearsed
 * annotation leaves the store exactly as it was.
 */
class EngineWarmUpTest {
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String PREFIXES = "PREFIX cad: <http://kb.local/rest/kb/cad.owl#> PREFIX grasp: <" + GRASP + "> "
            + "PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> PREFIX kbf: <http://kb.local/rest/kb/functions#> ";
    private static final int PER_SIDE = EngineWarmUp.FAN_FACES_PER_SIDE;

    private final SparqlFiles files = SparqlFiles.ofProject();
    private SailRepository repository;
    private RepositoryConnection connection;
    private final String fan = GRASP + "TestFan";

    @BeforeEach
    void open() throws IOException {
        repository = new SailRepository(new MemoryStore());
        repository.init();
        connection = repository.getConnection();
        EngineWarmUp.loadVocabularies(connection, files.root().resolveSibling("ontologies"));
        connection.begin();
        connection.add(new StringReader(OntoBrepWriter.partDocument("TestFan", "TestFan", "test-fan",
                EngineWarmUp.antiparallelFan(PER_SIDE))), "", RDFFormat.TURTLE);
        connection.commit();
    }

    @AfterEach
    void close() {
        connection.close();
        repository.shutDown();
    }

    @Test
    void everyFaceOfOneSideIsACandidatePartnerOfEveryFaceOfTheOther() {
        // tilts of -0.4..0.4 degrees on both sides: any two opposite faces are at most 0.8 degrees
        // off antiparallel, within the search's 1 degree; faces of one side are parallel, never pairs
        String query = PREFIXES + "SELECT (COUNT(*) AS ?n) WHERE { "
                + "<" + fan + "> smerobotics:shape/cad:contains/cad:boundedBy/cad:contains ?f1 , ?f2 . "
                + "FILTER (STR(?f1) < STR(?f2)) BIND (kbf:antiparallelGap(?f1, ?f2, 1.0) AS ?gap) FILTER (BOUND(?gap)) }";
        long candidates = ((Literal) QueryResults.asList(connection.prepareTupleQuery(query).evaluate()).get(0).getValue("n")).longValue();
        assertEquals((long) PER_SIDE * PER_SIDE, candidates);
    }

    @Test
    void onlyFacesAtTheSameHeightBecomeConditions() {
        new Annotator(connection, files).annotate(fan);

        String query = PREFIXES + "SELECT ?f1 ?f2 ?distance ?overlap WHERE { ?c a grasp:TwoParallelPlanarFacesOutwards ; "
                + "cad:contains ?f1 , ?f2 ; cad:distanceEuclidean ?distance ; grasp:overlappingArea ?overlap . FILTER (STR(?f1) < STR(?f2)) }";
        List<BindingSet> rows = QueryResults.asList(connection.prepareTupleQuery(query).evaluate());
        assertEquals(PER_SIDE, rows.size());
        Set<Integer> heights = new HashSet<>();
        for (BindingSet row : rows) {
            int a = faceNumber(row.getValue("f1").stringValue());
            int b = faceNumber(row.getValue("f2").stringValue());
            // faces 1..perSide face +x, perSide+1..2·perSide face -x, both in order of height
            int i = Math.min(a, b) - 1;
            assertEquals(i + PER_SIDE + 1, Math.max(a, b), row::toString);
            heights.add(i);
            // equal tilts: exactly antiparallel, planes through x = +50 and x = -50
            double tilt = Math.toRadians(-0.4 + 0.8 * i / (PER_SIDE - 1));
            assertEquals(100 * Math.cos(tilt), ((Literal) row.getValue("distance")).doubleValue(), 1e-6, row::toString);
            // seen along their common normal the two 10 mm squares are shifted sideways by the
            // part of the centres' distance (100 mm along x) across the normal: 100·|sin tilt|
            assertEquals(10 * (10 - 100 * Math.abs(Math.sin(tilt))), ((Literal) row.getValue("overlap")).doubleValue(), 1e-6,
                    row::toString);
        }
        assertEquals(PER_SIDE, heights.size());
        assertEquals(0, count(PREFIXES + "SELECT (COUNT(*) AS ?n) { ?c a grasp:TwoParallelPlanarFacesInwards }"));
        assertEquals(2 * PER_SIDE, count(PREFIXES
                + "SELECT (COUNT(*) AS ?n) { ?c a grasp:PlanarFaceOutwards ; cad:area ?a FILTER (ABS(?a - 100) < 1e-6) }"));
    }

    @Test
    void aRehearsedAnnotationLeavesTheStoreAsItWas() {
        long before = connection.size();
        Annotator annotator = new Annotator(connection, files);
        annotator.rehearse(fan);
        assertEquals(before, connection.size());
        assertEquals(0, count(PREFIXES + "SELECT (COUNT(*) AS ?n) { ?c a grasp:TwoParallelPlanarFacesOutwards }"));
        // and the connection is usable afterwards: a real annotation still adds its conditions
        annotator.annotate(fan);
        assertTrue(connection.size() > before);
        assertEquals(PER_SIDE, count(PREFIXES + "SELECT (COUNT(*) AS ?n) { ?c a grasp:TwoParallelPlanarFacesOutwards }"));
    }

    private long count(String query) {
        BindingSet row = QueryResults.asList(connection.prepareTupleQuery(query).evaluate()).get(0);
        assertNotNull(row.getValue("n"));
        return ((Literal) row.getValue("n")).longValue();
    }

    private static int faceNumber(String iri) {
        return Integer.parseInt(iri.substring(iri.lastIndexOf("#Face") + 5));
    }
}
