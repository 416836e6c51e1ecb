package local.kb.grasp.server;

import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.model.vocabulary.RDF;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.query.resultio.QueryResultIO;
import org.eclipse.rdf4j.query.resultio.TupleQueryResultFormat;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.Rio;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.io.ByteArrayInputStream;
import java.io.StringReader;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.util.List;

import static local.kb.grasp.server.ServerFixture.EX;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Queries over the two test ontology files (5 explicit triples; ex:g1, ex:g2 are ex:Gripper, a
 * subclass of ex:Device). The store holds asserted statements only: a query asks for the class
 * hierarchy with {@code rdf:type/rdfs:subClassOf*}.
 */
class QueryEndpointTest {
    static ServerFixture f;
    static final String DEVICES = "PREFIX ex: <" + EX + "> PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> "
            + "SELECT ?g WHERE { ?g a/rdfs:subClassOf* ex:Device } ORDER BY ?g";
    static final String CONSTRUCT = "PREFIX ex: <" + EX + "> CONSTRUCT { ?g a ex:Thing } WHERE { ?g a ex:Gripper }";

    @BeforeAll
    static void start() throws Exception {
        f = new ServerFixture();
    }

    @AfterAll
    static void stop() throws Exception {
        f.close();
    }

    private static List<String> column(HttpResponse<String> r, TupleQueryResultFormat format, String var) throws Exception {
        List<BindingSet> rows = QueryResults.asList(QueryResultIO.parseTuple(
                new ByteArrayInputStream(r.body().getBytes(StandardCharsets.UTF_8)), format, null));
        return rows.stream().map(b -> b.getValue(var).stringValue()).toList();
    }

    /**
     * SPARQL 1.1 §18.6: {@code GRAPH ?g {}} has one solution per named graph (rdflib's Dataset.contexts()
     * sends it). The fixture loads two ontology files, each into a graph of its own; the test adds a third.
     */
    @Test
    void anEmptyGraphPatternListsTheNamedGraphs() throws Exception {
        String a = "urn:kb:file:a-classes.ttl", b = "urn:kb:file:sub/b-individuals.ttl", extra = "http://t.example/empty-graph-test";
        assertEquals(204, f.update("INSERT DATA { GRAPH <" + extra + "> { <http://t.example/s> <http://t.example/p> 1 } }").statusCode());
        try {
            String all = "SELECT ?name WHERE { GRAPH ?name {} } ORDER BY ?name";
            assertEquals(List.of(extra, a, b), column(f.query(all, "application/sparql-results+json"), TupleQueryResultFormat.JSON, "name"));
            // white space and a comment inside, lower case, $-variable
            String spaced = "SELECT $name WHERE { graph $name { # nothing\n } } ORDER BY $name";
            assertEquals(List.of(extra, a, b), column(f.query(spaced, "application/sparql-results+json"), TupleQueryResultFormat.JSON, "name"));
            // FROM NAMED narrows the named graphs; FROM alone leaves none
            String named = "SELECT ?name FROM NAMED <" + a + "> FROM NAMED <http://t.example/no-such-graph> WHERE { GRAPH ?name {} }";
            assertEquals(List.of(a), column(f.query(named, "application/sparql-results+json"), TupleQueryResultFormat.JSON, "name"));
            String fromOnly = "SELECT ?name FROM <" + a + "> WHERE { GRAPH ?name {} }";
            assertEquals(List.of(), column(f.query(fromOnly, "application/sparql-results+json"), TupleQueryResultFormat.JSON, "name"));
            // a named graph: one empty solution when it exists, none when not
            assertEquals("true", f.query("ASK { GRAPH <" + a + "> {} }", "text/boolean").body().trim());
            assertEquals("false", f.query("ASK { GRAPH <http://t.example/no-such-graph> {} }", "text/boolean").body().trim());
            // text that only looks like the pattern stays as it is
            String inString = "SELECT ?x WHERE { BIND(\"GRAPH ?g {}\" AS ?x) }";
            assertEquals(List.of("GRAPH ?g {}"), column(f.query(inString, "application/sparql-results+json"), TupleQueryResultFormat.JSON, "x"));
        } finally {
            assertEquals(204, f.update("DROP GRAPH <" + extra + ">").statusCode());
        }
    }

    @Test
    void selectDefaultsToSparqlJson() throws Exception {
        HttpResponse<String> r = f.query(DEVICES, null);
        assertEquals(200, r.statusCode());
        assertTrue(r.headers().firstValue("Content-Type").orElse("").startsWith("application/sparql-results+json"));
        assertEquals(List.of(EX + "g1", EX + "g2"), column(r, TupleQueryResultFormat.JSON, "g"));
    }

    @Test
    void selectInXmlCsvTsv() throws Exception {
        HttpResponse<String> xml = f.query(DEVICES, "application/sparql-results+xml");
        assertTrue(xml.headers().firstValue("Content-Type").orElse("").startsWith("application/sparql-results+xml"));
        assertEquals(List.of(EX + "g1", EX + "g2"), column(xml, TupleQueryResultFormat.SPARQL, "g"));

        HttpResponse<String> csv = f.query(DEVICES, "text/csv");
        assertTrue(csv.headers().firstValue("Content-Type").orElse("").startsWith("text/csv"));
        assertEquals("g\r\n" + EX + "g1\r\n" + EX + "g2\r\n", csv.body());

        HttpResponse<String> tsv = f.query(DEVICES, "text/tab-separated-values");
        assertTrue(tsv.headers().firstValue("Content-Type").orElse("").startsWith("text/tab-separated-values"));
        assertEquals("?g\n<" + EX + "g1>\n<" + EX + "g2>\n", tsv.body());
    }

    @Test
    void acceptWithQualityValuesAndWildcards() throws Exception {
        HttpResponse<String> r = f.query(DEVICES, "text/html;q=0.9, text/csv;q=0.95, */*;q=0.1");
        assertTrue(r.headers().firstValue("Content-Type").orElse("").startsWith("text/csv"));
        HttpResponse<String> any = f.query(DEVICES, "*/*");
        assertTrue(any.headers().firstValue("Content-Type").orElse("").startsWith("application/sparql-results+json"));
        HttpResponse<String> none = f.query(DEVICES, "image/png");
        assertEquals(406, none.statusCode());
    }

    @Test
    void nothingIsInferredWithOrWithoutInferFalse() throws Exception {
        String direct = "PREFIX ex: <" + EX + "> SELECT ?g WHERE { ?g a ex:Device }";
        for (String infer : List.of("", "&infer=true", "&infer=false")) {
            HttpResponse<String> r = f.get("/repositories/kb?query=" + ServerFixture.enc(direct) + infer, null);
            assertEquals(200, r.statusCode());
            assertEquals(List.of(), column(r, TupleQueryResultFormat.JSON, "g"), "no ex:Device is asserted" + infer);
        }
        HttpResponse<String> r = f.get("/repositories/kb?infer=false&query=" + ServerFixture.enc(DEVICES), null);
        assertEquals(List.of(EX + "g1", EX + "g2"), column(r, TupleQueryResultFormat.JSON, "g"));
    }

    @Test
    void postFormAndPostSparqlQueryBody() throws Exception {
        HttpResponse<String> form = f.post("/repositories/kb", "application/x-www-form-urlencoded",
                "query=" + ServerFixture.enc(DEVICES), "text/csv");
        assertEquals(200, form.statusCode());
        assertEquals("g\r\n" + EX + "g1\r\n" + EX + "g2\r\n", form.body());
        HttpResponse<String> direct = f.post("/repositories/kb", "application/sparql-query", DEVICES, "text/csv");
        assertEquals(form.body(), direct.body());
        HttpResponse<String> wrong = f.post("/repositories/kb", "text/plain", DEVICES, null);
        assertEquals(415, wrong.statusCode());
    }

    @Test
    void askInJsonXmlAndText() throws Exception {
        String ask = "PREFIX ex: <" + EX + "> ASK { ex:g1 a ex:Gripper }";
        HttpResponse<String> json = f.query(ask, null);
        assertTrue(json.headers().firstValue("Content-Type").orElse("").startsWith("application/sparql-results+json"));
        assertTrue(json.body().replace(" ", "").contains("\"boolean\":true"), json.body());
        HttpResponse<String> xml = f.query(ask, "application/sparql-results+xml");
        assertTrue(xml.body().contains("<boolean>true</boolean>"), xml.body());
        assertEquals("true", f.query(ask, "text/boolean").body().trim());
        assertEquals("false", f.query("ASK { <urn:x> <urn:y> <urn:z> }", "text/plain").body().trim());
    }

    @Test
    void constructInTurtleNTriplesRdfXmlJsonLd() throws Exception {
        var vf = SimpleValueFactory.getInstance();
        for (RDFFormat fmt : List.of(RDFFormat.TURTLE, RDFFormat.NTRIPLES, RDFFormat.RDFXML, RDFFormat.JSONLD)) {
            HttpResponse<String> r = f.query(CONSTRUCT, fmt == RDFFormat.TURTLE ? null : fmt.getDefaultMIMEType());
            assertEquals(200, r.statusCode(), fmt + ": " + r.body());
            assertTrue(r.headers().firstValue("Content-Type").orElse("").startsWith(fmt.getDefaultMIMEType()), fmt.getName());
            Model m = Rio.parse(new StringReader(r.body()), "", fmt);
            assertEquals(2, m.size(), fmt.getName());
            assertTrue(m.contains(vf.createIRI(EX + "g1"), RDF.TYPE, vf.createIRI(EX + "Thing")), fmt.getName());
        }
    }

    @Test
    void describe() throws Exception {
        HttpResponse<String> r = f.query("DESCRIBE <" + EX + "g1>", "application/n-triples");
        assertEquals(200, r.statusCode());
        Model m = Rio.parse(new StringReader(r.body()), "", RDFFormat.NTRIPLES);
        assertTrue(m.contains(null, SimpleValueFactory.getInstance().createIRI(EX + "fingers"), null));
    }

    @Test
    void malformedQueryIs400WithLineAndColumn() throws Exception {
        HttpResponse<String> r = f.query("SELECT ?x WHERE {\n  ?x ?y \n}}", "application/sparql-results+json");
        assertEquals(400, r.statusCode());
        assertTrue(r.headers().firstValue("Content-Type").orElse("").startsWith("application/json"));
        assertTrue(r.body().contains("\"line\": 3"), r.body());
        assertTrue(r.body().contains("\"column\": 1"), r.body());
        assertTrue(r.body().startsWith("{\"error\": \"malformed SPARQL"), r.body());
        assertTrue(!r.body().contains("at org.eclipse"), "no stack trace");

        HttpResponse<String> plain = f.query("SELECT ?x WHERE {\n  ?x ?y \n}}", null);
        assertEquals(400, plain.statusCode());
        assertTrue(plain.headers().firstValue("Content-Type").orElse("").startsWith("text/plain"));
        assertTrue(plain.body().contains("line 3, column 1"), plain.body());
    }

    @Test
    void missingQueryAndUpdateOnQueryEndpoint() throws Exception {
        assertEquals(400, f.get("/repositories/kb", null).statusCode());
        HttpResponse<String> r = f.post("/repositories/kb", "application/x-www-form-urlencoded",
                "update=" + ServerFixture.enc("INSERT DATA { <urn:a> <urn:b> <urn:c> }"), null);
        assertEquals(400, r.statusCode());
        assertTrue(r.body().contains("/repositories/kb/statements"), r.body());
        assertEquals(405, f.send(HttpRequest.newBuilder(f.uri("/repositories/kb")).DELETE()).statusCode());
    }

    @Test
    void protocolRepositoriesSizeAndUnknownPaths() throws Exception {
        HttpResponse<String> p = f.get("/protocol", null);
        assertEquals(200, p.statusCode());
        assertEquals("12", p.body().trim());
        HttpResponse<String> repos = f.get("/repositories", "application/sparql-results+json");
        assertEquals(200, repos.statusCode());
        assertEquals(List.of("kb"), column(repos, TupleQueryResultFormat.JSON, "id"));
        assertEquals(List.of(f.uri("/repositories/kb").toString()), column(repos, TupleQueryResultFormat.JSON, "uri"));
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size());
        assertEquals(404, f.get("/repositories/other", null).statusCode());
        assertEquals(404, f.get("/repositories/kb/nothing-here", null).statusCode());
    }
}
