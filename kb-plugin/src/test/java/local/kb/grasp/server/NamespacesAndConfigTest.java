package local.kb.grasp.server;

import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.repository.config.RepositoryConfig;
import org.eclipse.rdf4j.repository.config.RepositoryConfigUtil;
import org.eclipse.rdf4j.repository.sail.config.SailRepositoryConfig;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.Rio;
import org.eclipse.rdf4j.sail.lmdb.config.LmdbStoreConfig;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.io.StringReader;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;

import static local.kb.grasp.server.ServerFixture.EX;
import static local.kb.grasp.server.ServerFixture.enc;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** {@code /namespaces}, {@code /namespaces/{prefix}}, {@code /config}, and protocol parameters refused with 400. */
class NamespacesAndConfigTest {
    ServerFixture f;

    @BeforeEach
    void start() throws Exception {
        f = new ServerFixture();
    }

    @AfterEach
    void stop() throws Exception {
        f.close();
    }

    private HttpResponse<String> send(String method, String path, String body) throws Exception {
        return f.send(HttpRequest.newBuilder(f.uri(path)).header("Content-Type", "text/plain")
                .method(method, body == null ? HttpRequest.BodyPublishers.noBody() : HttpRequest.BodyPublishers.ofString(body)));
    }

    @Test
    void oneNamespaceIsReadSetAndRemoved() throws Exception {
        HttpResponse<String> ex = f.get("/repositories/kb/namespaces/ex", null);
        assertEquals(200, ex.statusCode());
        assertEquals(EX, ex.body().trim(), "declared by the test ontology files");

        assertEquals(204, send("PUT", "/repositories/kb/namespaces/cad", "http://kb.local/rest/kb/cad.owl#").statusCode());
        assertEquals("http://kb.local/rest/kb/cad.owl#", f.get("/repositories/kb/namespaces/cad", null).body().trim());
        assertTrue(f.get("/repositories/kb/namespaces", "text/csv").body().contains("cad,http://kb.local/rest/kb/cad.owl#"));

        assertEquals(204, send("DELETE", "/repositories/kb/namespaces/cad", null).statusCode());
        assertEquals(404, f.get("/repositories/kb/namespaces/cad", null).statusCode());

        assertEquals(400, send("PUT", "/repositories/kb/namespaces/no%20prefix", "http://x/").statusCode());
        assertEquals(400, send("PUT", "/repositories/kb/namespaces/rel", "not an iri").statusCode());
    }

    @Test
    void allNamespacesAreRemoved() throws Exception {
        assertEquals(204, send("DELETE", "/repositories/kb/namespaces", null).statusCode());
        assertEquals("prefix,namespace\r\n", f.get("/repositories/kb/namespaces", "text/csv").body());
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size(), "the statements stay");
    }

    @Test
    void theConfigurationIsTheLmdbStoreWithoutInference() throws Exception {
        HttpResponse<String> r = f.get("/repositories/kb/config", "text/turtle");
        assertEquals(200, r.statusCode(), r.body());
        Model model = Rio.parse(new StringReader(r.body()), "", RDFFormat.TURTLE);
        RepositoryConfig config = RepositoryConfigUtil.getRepositoryConfig(model, "kb");
        assertEquals("kb", config.getID());
        SailRepositoryConfig sail = (SailRepositoryConfig) config.getRepositoryImplConfig();
        LmdbStoreConfig lmdb = (LmdbStoreConfig) sail.getSailImplConfig();
        assertEquals("spoc,posc,ospc,cspo", lmdb.getTripleIndexes());
        assertEquals(405, send("POST", "/repositories/kb/config", "").statusCode());
    }

    @Test
    void malformedOrUnsupportedProtocolParametersAre400() throws Exception {
        String q = enc("SELECT * WHERE { ?s ?p ?o }");
        assertEquals(400, f.get("/repositories/kb?query=" + q + "&" + enc("$s") + "=" + enc("not n-triples"), null).statusCode());
        assertEquals(400, f.get("/repositories/kb?query=" + q + "&queryLn=serql", null).statusCode());
        HttpResponse<String> bound = f.get("/repositories/kb?query=" + enc("SELECT ?o WHERE { ?s ?p ?o }")
                + "&" + enc("$s") + "=" + enc("<" + EX + "g2>"), "text/csv");
        assertEquals("o\r\n" + EX + "Gripper\r\n", bound.body(), "one statement has subject ex:g2");
        HttpResponse<String> update = f.post("/repositories/kb/statements", "application/x-www-form-urlencoded",
                "update=" + enc("INSERT { ?s <urn:x:tagged> true } WHERE { ?s a ?c }") + "&" + enc("$s") + "=" + enc("<" + EX + "g1>"), null);
        assertEquals(204, update.statusCode(), update.body());
        assertEquals("s\r\n" + EX + "g1\r\n", f.query("SELECT ?s WHERE { ?s <urn:x:tagged> true }", "text/csv").body());
    }
}
