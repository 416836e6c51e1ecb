package local.kb.grasp.server;

import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.model.vocabulary.XSD;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.Rio;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.io.StringReader;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;

import static local.kb.grasp.server.ServerFixture.enc;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class GraphStoreTest {
    static final String G = "http://example.org/graphs/part-1";
    ServerFixture f;

    @BeforeEach
    void start() throws Exception {
        f = new ServerFixture();
    }

    @AfterEach
    void stop() throws Exception {
        f.close();
    }

    private String service(String graph) {
        return "/repositories/kb/rdf-graphs/service?" + (graph == null ? "default" : "graph=" + enc(graph));
    }

    private HttpResponse<String> put(String graph, String turtle) throws Exception {
        return f.send(HttpRequest.newBuilder(f.uri(service(graph))).header("Content-Type", "text/turtle")
                .PUT(HttpRequest.BodyPublishers.ofString(turtle)));
    }

    private HttpResponse<String> delete(String graph) throws Exception {
        return f.send(HttpRequest.newBuilder(f.uri(service(graph))).DELETE());
    }

    private Model get(String graph) throws Exception {
        HttpResponse<String> r = f.get(service(graph), "application/n-triples");
        assertEquals(200, r.statusCode(), r.body());
        return Rio.parse(new StringReader(r.body()), "", RDFFormat.NTRIPLES);
    }

    @Test
    void putGetReplaceDelete() throws Exception {
        long before = f.size();
        assertEquals(404, f.get(service(G), null).statusCode());
        assertEquals(201, put(G, "<urn:a> <urn:p> 1, 2, 3 .").statusCode());
        assertEquals(before + 3, f.size());
        assertEquals(3, get(G).size());
        assertEquals("3", f.get("/repositories/kb/size?context=" + enc("<" + G + ">"), null).body().trim());

        // PUT replaces
        assertEquals(204, put(G, "<urn:b> <urn:p> 4 .").statusCode());
        assertEquals(1, get(G).size());
        assertEquals(before + 1, f.size());

        // POST adds
        HttpResponse<String> post = f.post(service(G), "application/n-triples", "<urn:c> <urn:p> \"5\" .\n", null);
        assertEquals(204, post.statusCode());
        assertEquals(2, get(G).size());

        // the named graph is visible to SPARQL
        HttpResponse<String> q = f.query("SELECT ?s WHERE { GRAPH <" + G + "> { ?s <urn:p> ?o } } ORDER BY ?s", "text/csv");
        assertEquals("s\r\nurn:b\r\nurn:c\r\n", q.body());

        assertEquals(204, delete(G).statusCode());
        assertEquals(404, delete(G).statusCode());
        assertEquals(404, f.get(service(G), null).statusCode());
        assertEquals(before, f.size());
    }

    @Test
    void defaultGraph() throws Exception {
        // the ontology files are loaded into graphs of their own: the default graph starts empty
        assertEquals(0, get(null).size());
        assertEquals(204, f.post(service(null), "text/turtle", "<urn:x> <urn:y> <urn:z> .", null).statusCode());
        assertEquals(1, get(null).size());
        put(G, "<urn:a> <urn:p> 1 .");
        assertEquals(204, delete(null).statusCode());
        assertEquals(0, get(null).size());
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES + 1, f.size(), "the named graphs survive");
    }

    @Test
    void anOntologyFileIsAGraph() throws Exception {
        Model file = get("urn:kb:file:sub/b-individuals.ttl");
        assertEquals(3, file.size());
        assertTrue(file.contains(null, null, SimpleValueFactory.getInstance().createLiteral("2", XSD.INTEGER)));
    }

    @Test
    void badRequests() throws Exception {
        long before = f.size();
        HttpResponse<String> malformed = put(G, "<urn:a> <urn:p> .");
        assertEquals(400, malformed.statusCode());
        assertTrue(malformed.body().contains("line 1"), malformed.body());
        assertEquals(before, f.size());
        assertEquals(400, f.get("/repositories/kb/rdf-graphs/service", null).statusCode());
        assertEquals(400, f.get("/repositories/kb/rdf-graphs/service?graph=relative", null).statusCode());
        assertEquals(415, f.send(HttpRequest.newBuilder(f.uri(service(G))).header("Content-Type", "image/png")
                .PUT(HttpRequest.BodyPublishers.ofString("x"))).statusCode());
    }

    @Test
    void invalidGraphIrisAreRefused() throws Exception {
        long before = f.size();
        String[] invalid = {"http://example.org/a b", "urn:{x}", "<>", ":", "http://example.org/<x>", "urn:a#b#c",
                "urn:100%", "1urn:x", "http://example.org/\"q\"", "urn:a|b", "urn:tab\tx"};
        for (String g : invalid) {
            for (String method : new String[]{"PUT", "POST", "DELETE", "GET"}) {
                HttpRequest.Builder b = HttpRequest.newBuilder(f.uri(service(g))).header("Content-Type", "text/turtle");
                b = method.equals("GET") || method.equals("DELETE") ? b.method(method, HttpRequest.BodyPublishers.noBody())
                        : b.method(method, HttpRequest.BodyPublishers.ofString("<urn:a> <urn:p> 1 ."));
                HttpResponse<String> r = f.send(b);
                assertEquals(400, r.statusCode(), method + " " + g + ": " + r.body());
                assertTrue(r.body().contains("parameter 'graph' is not an absolute IRI"), r.body());
            }
        }
        // the statements endpoint's context parameter
        for (String c : new String[]{"<urn:a b>", "<urn:{x}>", "<:>", "<urn:x%g1>"}) {
            HttpResponse<String> r = f.post("/repositories/kb/statements?context=" + enc(c), "text/turtle", "<urn:a> <urn:p> 1 .", null);
            assertEquals(400, r.statusCode(), c + ": " + r.body());
            assertTrue(r.body().contains("parameter 'context' is not an absolute IRI"), r.body());
        }
        assertEquals(before, f.size());
        assertEquals(400, f.get("/repositories/kb/statements?subj=" + enc("<urn:a b>"), null).statusCode());
        assertEquals(400, f.get("/repositories/kb/size?context=" + enc("<urn:a b>"), null).statusCode());

        // what IRIs may hold: non-ASCII letters, percent escapes, a query, one fragment
        for (String g : new String[]{"urn:uuid:7d0e5c4e-1f1b-4b8a-9a63-2f5b1c3d9e01", "http://example.org/graphs/grün",
                "http://example.org/a%20b?x=1#frag", "<urn:in-brackets>"}) {
            assertEquals(201, put(g, "<urn:a> <urn:p> 1 .").statusCode(), g);
            assertEquals(204, delete(g).statusCode(), g);
        }
        assertEquals(204, f.post("/repositories/kb/statements?context=" + enc("<urn:graph:ok>"), "text/turtle",
                "<urn:a> <urn:p> 1 .", null).statusCode());
        assertEquals(before + 1, f.size());
    }
}
