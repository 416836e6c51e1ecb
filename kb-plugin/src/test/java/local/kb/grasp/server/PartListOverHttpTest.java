package local.kb.grasp.server;

import static local.kb.grasp.parts.PartListFixture.ASSEMBLY;
import static local.kb.grasp.parts.PartListFixture.BASE;
import static local.kb.grasp.parts.PartListFixture.FILE_NAME;
import static local.kb.grasp.parts.PartListFixture.PIN;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.URI;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;
import java.time.OffsetDateTime;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.vocabulary.XSD;
import org.eclipse.rdf4j.query.BindingSet;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import local.kb.grasp.parts.PartListFixture;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * Where the Part library's file names and dates come from, over HTTP against the real server with
 * the real ontologies: an upload as the GUI makes it (the file into its own graph inside a REST
 * transaction, parts/record-upload.ru there, then the commit) gives each part and its assembly the
 * file's name and the time of the upload, and parts/list.rq answers them with the assembly; the demo
 * parts answer the ontology file they were loaded from; deleting the parts takes the facts along.
 */
class PartListOverHttpTest {
    private static final SparqlFiles FILES = SparqlFiles.ofProject();
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static ServerFixture f;

    @BeforeAll
    static void start() throws Exception {
        f = new ServerFixture(c -> c.withOntologiesDir(FILES.root().resolveSibling("ontologies")));
    }

    @AfterAll
    static void stop() throws Exception {
        f.close();
    }

    /** parts/list.rq's rows by object IRI (asserting one row per part). */
    private static Map<String, BindingSet> list() throws Exception {
        Map<String, BindingSet> rows = new TreeMap<>();
        for (BindingSet b : SparqlOverHttp.select(f.server.baseUri(), FILES.read("parts/list.rq"))) {
            assertNull(rows.put(b.getValue("object").stringValue(), b), "one row per part: " + b);
        }
        return rows;
    }

    private static String text(BindingSet b, String name) {
        Value v = b.getValue(name);
        return v == null ? null : v.stringValue();
    }

    @Test
    void demoPartsNameTheOntologyFileTheyWereLoadedFrom() throws Exception {
        BindingSet cube = list().get(GRASP + "CubeBlock");
        assertEquals("parts/cube-block.ttl", text(cube, "ontologyFile"));
        for (String name : List.of("source", "added", "assembly", "assemblyLabel")) assertNull(cube.getValue(name), name);
        assertEquals("6", text(cube, "faceCount"));
    }

    @Test
    void anUploadRecordsItsFileNameAndTimeOnItsPartsAndAssemblyInTheSameCommit() throws Exception {
        String graph = "urn:kb:upload:part-list-test";
        OffsetDateTime before = OffsetDateTime.now().minusSeconds(1);
        URI txn = URI.create(f.post("/repositories/kb/transactions", "application/x-www-form-urlencoded", "", null)
                .headers().firstValue("Location").orElseThrow());
        assertEquals(200, put(txn, "action=ADD&context=" + ServerFixture.enc("<" + graph + ">"), "text/turtle", PartListFixture.turtle(FILES)).statusCode());
        assertEquals(204, put(txn, "action=UPDATE", "application/sparql-update", PartListFixture.recordUpload(FILES, graph, FILE_NAME)).statusCode());
        // the check the GUI asks in the transaction answers what was recorded, for the list it keeps
        String check = SparqlFiles.appendValues(FILES.read("parts/uploaded-objects.rq"), "?graph", List.of("<" + graph + ">"));
        String checked = put(txn, "action=QUERY", "application/sparql-query", check).body();
        assertTrue(checked.contains(FILE_NAME.replace("\"", "\\\"")) && checked.contains(ASSEMBLY), checked);
        // nothing of it outside the transaction yet
        assertFalse(list().containsKey(BASE));
        assertEquals(200, put(txn, "action=COMMIT", null, null).statusCode());
        OffsetDateTime after = OffsetDateTime.now().plusSeconds(1);

        Map<String, BindingSet> rows = list();
        for (String part : List.of(BASE, PIN)) {
            BindingSet b = rows.get(part);
            assertEquals(FILE_NAME, text(b, "source"), part);
            Literal added = (Literal) b.getValue("added");
            assertEquals(XSD.DATETIME, added.getDatatype());
            OffsetDateTime at = OffsetDateTime.parse(added.getLabel());
            assertTrue(!at.isBefore(before) && !at.isAfter(after), at + " not within the upload");
            assertEquals(ASSEMBLY, text(b, "assembly"));
            assertEquals("Fixture", text(b, "assemblyLabel"));
            assertEquals(FILE_NAME, text(b, "assemblySource"));
            assertEquals(added.getLabel(), text(b, "assemblyAdded"));
            assertNull(b.getValue("ontologyFile"));
        }
        // what the file said about an earlier upload is gone: one source, one date
        List<BindingSet> base = SparqlOverHttp.select(f.server.baseUri(),
                "SELECT ?p ?o WHERE { <" + BASE + "> ?p ?o FILTER (STRSTARTS(STR(?p), 'http://purl.org/dc/terms/')) }");
        assertEquals(2, base.size(), base.toString());
        // the facts are in the upload's graph, with the file
        assertEquals(3, SparqlOverHttp.select(f.server.baseUri(), "SELECT ?s WHERE { GRAPH <" + graph + "> { ?s <http://purl.org/dc/terms/source> ?o } }").size());

        // deleting the parts takes their facts along, the assembly's with the last one
        for (String part : List.of(PIN, BASE)) {
            SparqlOverHttp.update(f.server.baseUri(), SparqlFiles.fillValues(FILES.read("parts/delete.ru"), "?object", List.of("<" + part + ">")));
        }
        assertEquals(0, SparqlOverHttp.select(f.server.baseUri(),
                "SELECT ?s WHERE { ?s <http://purl.org/dc/terms/source>|<http://purl.org/dc/terms/created> ?o FILTER (STRSTARTS(STR(?s), 'http://example.org/')) }").size());
    }

    private static HttpResponse<String> put(URI txn, String query, String contentType, String body) throws Exception {
        HttpRequest.Builder b = HttpRequest.newBuilder(URI.create(txn + "?" + query)).timeout(Duration.ofSeconds(60));
        if (contentType != null) b.header("Content-Type", contentType);
        b.PUT(body == null ? HttpRequest.BodyPublishers.noBody() : HttpRequest.BodyPublishers.ofString(body));
        return f.http.send(b.build(), HttpResponse.BodyHandlers.ofString());
    }
}
