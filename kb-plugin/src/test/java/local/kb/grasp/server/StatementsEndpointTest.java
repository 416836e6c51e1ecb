package local.kb.grasp.server;

import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.Rio;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.io.StringReader;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.util.Set;

import static local.kb.grasp.server.ServerFixture.EX;
import static local.kb.grasp.server.ServerFixture.enc;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Uploads, updates and statement export/removal; each request is one transaction. */
class StatementsEndpointTest {
    ServerFixture f;

    @BeforeEach
    void start() throws Exception {
        f = new ServerFixture();
    }

    @AfterEach
    void stop() throws Exception {
        f.close();
    }

    @Test
    void uploadEachRdfFormatAddsItsTriples() throws Exception {
        long size = f.size();
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES, size);

        assertEquals(204, f.upload("text/turtle", """
                @prefix ex: <http://example.org/up#> .
                ex:t1 ex:p 1 , 2 ; ex:q "three" .
                """).statusCode());
        assertEquals(size += 3, f.size());

        assertEquals(204, f.upload("application/rdf+xml", """
                <?xml version="1.0"?>
                <rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:ex="http://example.org/up#">
                  <rdf:Description rdf:about="http://example.org/up#x1">
                    <ex:p>1</ex:p><ex:p>2</ex:p><ex:q rdf:resource="http://example.org/up#x2"/>
                  </rdf:Description>
                </rdf:RDF>
                """).statusCode());
        assertEquals(size += 3, f.size());

        assertEquals(204, f.upload("application/n-triples", """
                <http://example.org/up#n1> <http://example.org/up#p> "a" .
                <http://example.org/up#n1> <http://example.org/up#p> "b" .
                <http://example.org/up#n1> <http://example.org/up#p> "c"@en .
                """).statusCode());
        assertEquals(size += 3, f.size());

        assertEquals(204, f.upload("application/ld+json", """
                {"@context": {"ex": "http://example.org/up#"},
                 "@id": "ex:j1", "ex:p": [1, 2], "ex:q": {"@id": "ex:j2"}}
                """).statusCode());
        assertEquals(size += 3, f.size());

        // the same triples again: a set, nothing new
        assertEquals(204, f.upload("application/n-triples",
                "<http://example.org/up#n1> <http://example.org/up#p> \"a\" .\n").statusCode());
        assertEquals(size, f.size());

        assertEquals(415, f.upload("application/x-unknown", "whatever").statusCode());
    }

    @Test
    void uploadIntoNamedGraphAndSizePerContext() throws Exception {
        HttpResponse<String> r = f.post("/repositories/kb/statements?context=" + enc("<urn:graph:one>"),
                "text/turtle", "<urn:a> <urn:b> <urn:c> , <urn:d> .", null);
        assertEquals(204, r.statusCode());
        assertEquals("2", f.get("/repositories/kb/size?context=" + enc("<urn:graph:one>"), null).body().trim());
        // the ontology files are in their own graphs (ServerFixture: 2 + 3 triples), the default graph is empty
        assertEquals("0", f.get("/repositories/kb/size?context=null", null).body().trim());
        assertEquals("2", f.get("/repositories/kb/size?context=" + enc("<urn:kb:file:a-classes.ttl>"), null).body().trim());
        assertEquals("3", f.get("/repositories/kb/size?context=" + enc("<urn:kb:file:sub/b-individuals.ttl>"), null).body().trim());
        HttpResponse<String> contexts = f.get("/repositories/kb/contexts", "text/csv");
        assertEquals(Set.of("urn:graph:one", "urn:kb:file:a-classes.ttl", "urn:kb:file:sub/b-individuals.ttl"),
                Set.of(contexts.body().replaceFirst("^contextID\r\n", "").split("\r\n")));
    }

    @Test
    void anOntologyFileIsReplacedThroughItsGraph() throws Exception {
        // the new version of a-classes.ttl: ex:Gripper is no longer a subclass of ex:Device
        HttpResponse<String> r = f.send(HttpRequest.newBuilder(f.uri("/repositories/kb/statements?context="
                        + enc("<urn:kb:file:a-classes.ttl>"))).header("Content-Type", "text/turtle")
                .PUT(HttpRequest.BodyPublishers.ofString("<" + EX + "Device> <http://www.w3.org/2000/01/rdf-schema#label> \"Gerät\"@de .")));
        assertEquals(204, r.statusCode(), r.body());
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES - 2 + 1, f.size());
        HttpResponse<String> devices = f.query("PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> SELECT ?g WHERE { ?g a/rdfs:subClassOf* <"
                + EX + "Device> }", "text/csv");
        assertEquals("g\r\n", devices.body(), "no subclass statement is left of the old file");
        assertEquals(3, Integer.parseInt(f.get("/repositories/kb/size?context=" + enc("<urn:kb:file:sub/b-individuals.ttl>"), null).body().trim()));
    }

    @Test
    void malformedTurtleIs400WithLineAndColumnAndChangesNothing() throws Exception {
        long before = f.size();
        // the first half is valid: the whole upload must still leave nothing behind
        HttpResponse<String> r = f.upload("text/turtle", """
                @prefix ex: <http://example.org/up#> .
                ex:a ex:p 1 .
                ex:b ex:p 2 .
                ex:c ex:p ;
                """);
        assertEquals(400, r.statusCode(), r.body());
        assertTrue(r.headers().firstValue("Content-Type").orElse("").startsWith("application/json"));
        // "ex:c ex:p ;": the ';' stands where the object should be, column 11
        assertTrue(r.body().contains("\"line\": 4, \"column\": 11"), r.body());
        assertTrue(r.body().contains("malformed RDF"), r.body());
        assertEquals(before, f.size());
        HttpResponse<String> ask = f.query("ASK { <http://example.org/up#a> ?p ?o }", "text/plain");
        assertEquals("false", ask.body().trim());

        HttpResponse<String> xml = f.upload("application/rdf+xml", """
                <?xml version="1.0"?>
                <rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:ex="http://example.org/up#">
                  <rdf:Description rdf:about="http://example.org/up#x1"><ex:p>1</ex:p></rdf:Description>
                  <rdf:Description rdf:about="http://example.org/up#x2"><ex:p>2</ex:q></rdf:Description>
                </rdf:RDF>
                """);
        assertEquals(400, xml.statusCode(), xml.body());
        assertTrue(xml.body().contains("\"line\": 4"), xml.body());
        assertTrue(xml.body().matches("(?s).*\"column\": \\d+.*"), xml.body());
        assertEquals(before, f.size());
    }

    @Test
    void sparqlUpdateAsBodyAndAsForm() throws Exception {
        long before = f.size();
        assertEquals(204, f.update("PREFIX ex: <" + EX + "> INSERT DATA { ex:g3 a ex:Gripper ; ex:fingers 3 }").statusCode());
        assertEquals(before + 2, f.size());
        HttpResponse<String> form = f.post("/repositories/kb/statements", "application/x-www-form-urlencoded",
                "update=" + enc("PREFIX ex: <" + EX + "> DELETE WHERE { ex:g3 ex:fingers ?n }"), null);
        assertEquals(204, form.statusCode(), form.body());
        assertEquals(before + 1, f.size());
        assertEquals("true", f.query("PREFIX ex: <" + EX + "> ASK { ex:g3 a ex:Gripper }", "text/plain").body().trim());
        assertEquals("false", f.query("PREFIX ex: <" + EX + "> ASK { ex:g3 ex:fingers ?n }", "text/plain").body().trim());
        assertEquals(400, f.post("/repositories/kb/statements", "application/x-www-form-urlencoded", "foo=bar", null).statusCode());
    }

    @Test
    void malformedUpdateIs400WithLineAndColumn() throws Exception {
        HttpResponse<String> r = f.update("PREFIX ex: <" + EX + ">\nINSERT DATA { ex:a ex:b ex:c }}");
        assertEquals(400, r.statusCode());
        assertTrue(r.body().contains("\"line\": 2"), r.body());
        assertTrue(r.body().contains("\"column\": "), r.body());
        // an update cut short: the position is the end of the text
        HttpResponse<String> cut = f.update("INSERT DATA {\n  <urn:a> <urn:b> <urn:c>");
        assertEquals(400, cut.statusCode());
        assertTrue(cut.body().contains("\"line\": 2, \"column\": 26"), cut.body());
    }

    @Test
    void failingUpdateLeavesNothing() throws Exception {
        assertEquals(204, f.update("INSERT DATA { GRAPH <urn:g> { <urn:s> <urn:p> <urn:o> } }").statusCode());
        long before = f.size();
        // valid syntax; the first operation succeeds, the second fails (the graph exists): all rolled back
        HttpResponse<String> r = f.update("""
                INSERT DATA { <urn:new> <urn:p> "first operation" } ;
                CREATE GRAPH <urn:g>
                """);
        assertEquals(400, r.statusCode(), r.body());
        assertTrue(r.body().contains("update failed"), r.body());
        assertEquals(before, f.size());
        assertEquals("false", f.query("ASK { <urn:new> ?p ?o }", "text/plain").body().trim());
    }

    @Test
    void getStatementsWithFilters() throws Exception {
        f.upload("text/turtle", """
                <urn:s1> <urn:p> "x" , "y"^^<urn:dt> .
                <urn:s2> <urn:p> "x" .
                <urn:s2> <urn:q> <urn:s1> .
                """);
        Model bySubject = statements("subj=" + enc("<urn:s1>") + "&infer=false", "application/n-triples");
        assertEquals(2, bySubject.size());
        // nothing is inferred: no <urn:s1> a rdfs:Resource, with or without infer=false
        assertEquals(2, statements("subj=" + enc("<urn:s1>"), "application/n-triples").size());
        Model byObject = statements("obj=" + enc("\"x\""), null);
        assertEquals(2, byObject.size());
        Model typed = statements("obj=" + enc("\"y\"^^<urn:dt>"), null);
        assertEquals(1, typed.size());
        Model byPred = statements("pred=" + enc("<urn:q>") + "&obj=" + enc("<urn:s1>"), "application/ld+json");
        assertEquals(1, byPred.size());
        // asserted statements only: ex:g2 is a Gripper, not (inferred) a Device
        var vf = SimpleValueFactory.getInstance();
        Model g2 = statements("subj=" + enc("<" + EX + "g2>"), null);
        assertEquals(1, g2.size());
        assertTrue(g2.contains(vf.createIRI(EX + "g2"), null, vf.createIRI(EX + "Gripper")));
        assertEquals(400, f.get("/repositories/kb/statements?subj=notAnIri", null).statusCode());
    }

    @Test
    void deleteStatementsWithFilters() throws Exception {
        f.upload("text/turtle", "<urn:s1> <urn:p> 1, 2, 3 . <urn:s2> <urn:p> 1 .");
        long before = f.size();
        HttpResponse<String> r = f.send(HttpRequest.newBuilder(f.uri("/repositories/kb/statements?subj="
                + enc("<urn:s1>") + "&obj=" + enc("\"2\"^^<http://www.w3.org/2001/XMLSchema#integer>"))).DELETE());
        assertEquals(204, r.statusCode());
        assertEquals(before - 1, f.size());
        f.send(HttpRequest.newBuilder(f.uri("/repositories/kb/statements?pred=" + enc("<urn:p>"))).DELETE());
        assertEquals(before - 4, f.size());
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size());
        assertFalse(f.query("ASK { ?s <urn:p> ?o }", "text/plain").body().contains("true"));
    }

    private Model statements(String query, String accept) throws Exception {
        HttpResponse<String> r = f.get("/repositories/kb/statements?" + query, accept);
        assertEquals(200, r.statusCode(), r.body());
        RDFFormat fmt = Rio.getParserFormatForMIMEType(r.headers().firstValue("Content-Type").orElseThrow().split(";")[0])
                .orElseThrow();
        return Rio.parse(new StringReader(r.body()), "", fmt);
    }
}
