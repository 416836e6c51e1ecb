package local.kb.grasp.server;

import org.junit.jupiter.api.Test;

import java.nio.file.Files;

import static org.junit.jupiter.api.Assertions.assertEquals;

class PersistenceTest {

    @Test
    void restartOnTheSameDataDirKeepsDataAndDoesNotReloadOntologies() throws Exception {
        try (ServerFixture f = new ServerFixture()) {
            assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size());
            f.upload("text/turtle", "<urn:a> <urn:p> 1, 2, 3 .");
            // remove one ontology triple: a reload would bring it back
            f.update("DELETE DATA { <http://example.org/test#g2> a <http://example.org/test#Gripper> }");
            long expected = ServerFixture.ONTOLOGY_TRIPLES + 3 - 1;
            assertEquals(expected, f.size());

            f.restart();
            assertEquals(expected, f.size());
            assertEquals("false", f.query("ASK { <http://example.org/test#g2> a ?t }", "text/plain").body().trim());
            assertEquals("true", f.query("ASK { <urn:a> <urn:p> 3 }", "text/plain").body().trim());

            // even an emptied store is not refilled: the first start has been recorded
            f.send(java.net.http.HttpRequest.newBuilder(f.uri("/repositories/kb/statements")).DELETE());
            assertEquals(0, f.size());
            f.restart();
            assertEquals(0, f.size());
            assertEquals(true, Files.exists(f.dataDir.resolve(OntologyLoader.MARKER)));
        }
    }

    @Test
    void temporaryUploadGraphsLeftByAStoppedServerAreDroppedAtStart() throws Exception {
        try (ServerFixture f = new ServerFixture()) {
            // an upload interrupted between its steps (GUI: upload into <urn:upload:…>, check, move)
            f.upload("text/turtle", "<urn:part> <urn:p> 1, 2 .", "context=" + ServerFixture.enc("<urn:upload:1234>"));
            f.upload("text/turtle", "<urn:keep> <urn:p> 3 .", "context=" + ServerFixture.enc("<urn:other:graph>"));
            assertEquals(ServerFixture.ONTOLOGY_TRIPLES + 3, f.size());
            f.restart();
            assertEquals(ServerFixture.ONTOLOGY_TRIPLES + 1, f.size(), "the temporary graph is gone, the other named graph stays");
            assertEquals("false", f.query("ASK { GRAPH <urn:upload:1234> { ?s ?p ?o } }", "text/plain").body().trim());
            assertEquals("true", f.query("ASK { GRAPH <urn:other:graph> { <urn:keep> ?p 3 } }", "text/plain").body().trim());
        }
    }

    @Test
    void missingOntologyFolderStartsEmpty() throws Exception {
        try (ServerFixture f = new ServerFixture(c -> c.withOntologiesDir(c.ontologiesDir().resolve("does-not-exist")))) {
            assertEquals(0, f.size());
        }
    }
}
