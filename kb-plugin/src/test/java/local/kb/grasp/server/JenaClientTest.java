package local.kb.grasp.server;

import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.query.QueryExecution;
import org.apache.jena.query.QuerySolution;
import org.apache.jena.query.ResultSet;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.apache.jena.sparql.exec.http.GSP;
import org.apache.jena.sparql.exec.http.QueryExecutionHTTP;
import org.apache.jena.sparql.exec.http.UpdateExecutionHTTP;
import org.apache.jena.sparql.graph.GraphFactory;
import org.apache.jena.atlas.web.HttpException;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

import java.net.http.HttpResponse;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Jena 5.6's HTTP clients (QueryExecutionHTTP, UpdateExecutionHTTP, GSP) against the server: every result
 * and RDF format gives back the stored terms (Jena's own parsers read them), the dataset parameters select
 * graphs, and the Graph Store answers a graph's triples in every format (JSON-LD included). The expected
 * terms are those of the N-Triples text below, read by Jena.
 */
class JenaClientTest {
    /** Terms that lossy formats or normalising writers get wrong: language tag, IRI-like string, lexical forms. */
    static final String TERMS = """
            <http://t.example/s> <http://t.example/lang> "Griff"@de .
            <http://t.example/s> <http://t.example/iriLikeString> "http://example.org/not-an-iri" .
            <http://t.example/s> <http://t.example/iri> <http://example.org/an-iri> .
            <http://t.example/s> <http://t.example/bool> "true"^^<http://www.w3.org/2001/XMLSchema#boolean> .
            <http://t.example/s> <http://t.example/boolOne> "1"^^<http://www.w3.org/2001/XMLSchema#boolean> .
            <http://t.example/s> <http://t.example/int> "007"^^<http://www.w3.org/2001/XMLSchema#int> .
            <http://t.example/s> <http://t.example/double> "0.0"^^<http://www.w3.org/2001/XMLSchema#double> .
            <http://t.example/s> <http://t.example/integer007> "007"^^<http://www.w3.org/2001/XMLSchema#integer> .
            <http://t.example/s> <http://t.example/plusInteger> "+5"^^<http://www.w3.org/2001/XMLSchema#integer> .
            <http://t.example/s> <http://t.example/decimal> "1.50"^^<http://www.w3.org/2001/XMLSchema#decimal> .
            <http://t.example/s> <http://t.example/escapes> "tab\\tquote\\"line\\nend" .
            <http://t.example/s> <http://t.example/dateTime> "2020-01-01T00:00:00Z"^^<http://www.w3.org/2001/XMLSchema#dateTime> .
            <http://t.example/s> <http://t.example/custom> "x"^^<http://t.example/datatype> .
            """;
    static final String TERMS_GRAPH = "http://t.example/graph";

    static ServerFixture f;
    static String repo;
    static Graph expected;

    @BeforeAll
    static void start() throws Exception {
        f = new ServerFixture();
        repo = f.uri("/repositories/kb").toString();
        expected = GraphFactory.createDefaultGraph();
        RDFParser.fromString(TERMS, Lang.NTRIPLES).parse(expected);
        assertEquals(204, f.upload("application/n-triples", TERMS).statusCode());
        // the same terms in a named graph, through Jena's Graph Store client
        GSP.service(repo + "/rdf-graphs/service").graphName(TERMS_GRAPH).contentType(org.apache.jena.riot.RDFFormat.NTRIPLES)
                .PUT(expected);
        assertEquals(204, f.update("""
                INSERT DATA {
                  <http://d.example/s> <http://d.example/p> "default" .
                  GRAPH <http://d.example/g1> { <http://d.example/s> <http://d.example/p> "one" }
                  GRAPH <http://d.example/g2> { <http://d.example/s> <http://d.example/p> "two" }
                }""").statusCode());
    }

    @AfterAll
    static void stop() throws Exception {
        f.close();
    }

    private static Map<Node, Node> expectedObjects() {
        Map<Node, Node> m = new HashMap<>();
        expected.find().forEach(t -> m.put(t.getPredicate(), t.getObject()));
        return m;
    }

    @ParameterizedTest
    @ValueSource(strings = {"application/sparql-results+json", "application/sparql-results+xml", "text/tab-separated-values"})
    void selectResultsCarryEveryTermAsStored(String accept) {
        Map<Node, Node> got = new HashMap<>();
        try (QueryExecution qe = QueryExecutionHTTP.service(repo)
                .query("SELECT ?p ?o WHERE { GRAPH <" + TERMS_GRAPH + "> { <http://t.example/s> ?p ?o } }")
                .acceptHeader(accept).build()) {
            ResultSet rs = qe.execSelect();
            while (rs.hasNext()) {
                QuerySolution row = rs.next();
                got.put(row.get("p").asNode(), row.get("o").asNode());
            }
        }
        assertEquals(expectedObjects(), got);
    }

    @ParameterizedTest
    @ValueSource(strings = {"text/turtle", "application/n-triples", "application/n-quads", "application/trig",
            "application/ld+json", "application/rdf+xml"})
    void constructResultsAreTheStoredGraph(String accept) {
        Graph got;
        try (QueryExecution qe = QueryExecutionHTTP.service(repo)
                .query("CONSTRUCT { <http://t.example/s> ?p ?o } WHERE { GRAPH <" + TERMS_GRAPH + "> { <http://t.example/s> ?p ?o } }").acceptHeader(accept).build()) {
            got = qe.execConstruct().getGraph();
        }
        assertTrue(expected.isIsomorphicWith(got), accept + " gave\n" + got);
    }

    @ParameterizedTest
    @ValueSource(strings = {"text/turtle", "application/n-triples", "application/n-quads", "application/trig",
            "application/ld+json", "application/rdf+xml"})
    void graphStoreGetOfANamedGraphAnswersItsTriples(String accept) {
        Graph got = GSP.service(repo + "/rdf-graphs/service").graphName(TERMS_GRAPH).acceptHeader(accept).GET();
        assertEquals(expected.size(), got.size(), accept);
        assertTrue(expected.isIsomorphicWith(got), accept + " gave\n" + got);
    }

    @Test
    void graphStoreJsonLdIsTheTriplesNotAGraphObject() throws Exception {
        HttpResponse<String> r = f.get("/repositories/kb/rdf-graphs/service?graph=" + ServerFixture.enc(TERMS_GRAPH),
                "application/ld+json");
        assertEquals(200, r.statusCode());
        assertTrue(!r.body().contains(TERMS_GRAPH), "the graph's own IRI is not in its content: " + r.body());
        Graph got = GraphFactory.createDefaultGraph();
        RDFParser.fromString(r.body(), Lang.JSONLD).parse(got);
        assertTrue(expected.isIsomorphicWith(got));
    }

    private static Set<String> objects(QueryExecutionHTTP qe) {
        Set<String> out = new HashSet<>();
        try (qe) {
            qe.execSelect().forEachRemaining(row -> out.add(row.getLiteral("o").getLexicalForm()));
        }
        return out;
    }

    @Test
    void defaultGraphUriAndNamedGraphUriSelectTheDataset() {
        String q = "SELECT ?o WHERE { <http://d.example/s> <http://d.example/p> ?o }";
        assertEquals(Set.of("default", "one", "two"), objects(QueryExecutionHTTP.service(repo).query(q).build()),
                "without a dataset the default graph is the union of all graphs (RDF4J)");
        assertEquals(Set.of("one"), objects(QueryExecutionHTTP.service(repo).query(q).addDefaultGraphURI("http://d.example/g1").build()));
        assertEquals(Set.of("one", "two"), objects(QueryExecutionHTTP.service(repo).query(q)
                .addDefaultGraphURI("http://d.example/g1").addDefaultGraphURI("http://d.example/g2").build()));

        String named = "SELECT ?o WHERE { GRAPH ?g { <http://d.example/s> <http://d.example/p> ?o } }";
        assertEquals(Set.of("two"), objects(QueryExecutionHTTP.service(repo).query(named).addNamedGraphURI("http://d.example/g2").build()));
        // the protocol's dataset replaces the query's FROM (SPARQL 1.1 Protocol 2.1.4)
        assertEquals(Set.of("one"), objects(QueryExecutionHTTP.service(repo)
                .query("SELECT ?o FROM <http://d.example/g2> WHERE { <http://d.example/s> <http://d.example/p> ?o }").addDefaultGraphURI("http://d.example/g1").build()));
    }

    @Test
    void usingGraphUriAndUsingNamedGraphUriSelectWhatAnUpdateReads() {
        UpdateExecutionHTTP.service(repo + "/statements").addUsingGraphURI("http://d.example/g1")
                .update("INSERT { <http://d.example/s> <http://d.example/copied> ?o } WHERE { <http://d.example/s> <http://d.example/p> ?o }").build().execute();
        UpdateExecutionHTTP.service(repo + "/statements").addUsingNamedGraphURI("http://d.example/g2")
                .update("INSERT { <http://d.example/s> <http://d.example/fromNamed> ?o } WHERE { GRAPH ?g { <http://d.example/s> <http://d.example/p> ?o } }").build().execute();
        String q = "SELECT ?o WHERE { <http://d.example/s> <http://d.example/copied>|<http://d.example/fromNamed> ?o }";
        try (QueryExecution qe = QueryExecutionHTTP.service(repo)
                .query("SELECT ?p ?o WHERE { <http://d.example/s> ?p ?o FILTER (?p IN (<http://d.example/copied>, <http://d.example/fromNamed>)) }").build()) {
            List<String> rows = new java.util.ArrayList<>();
            qe.execSelect().forEachRemaining(r -> rows.add(r.getResource("p").getURI() + "=" + r.getLiteral("o").getLexicalForm()));
            assertEquals(Set.of("http://d.example/copied=one", "http://d.example/fromNamed=two"), new HashSet<>(rows));
            assertEquals(2, rows.size(), q);
        }
    }

    @Test
    void usingGraphUriWithAnUpdateThatHasItsOwnUsingIsRefused() {
        HttpException e = assertThrows(HttpException.class, () -> UpdateExecutionHTTP.service(repo + "/statements")
                .addUsingGraphURI("http://d.example/g1")
                .update("INSERT { <http://d.example/s> <http://d.example/never> ?o } USING <http://d.example/g2> WHERE { <http://d.example/s> <http://d.example/p> ?o }")
                .build().execute());
        assertEquals(400, e.getStatusCode());
        try (QueryExecution qe = QueryExecutionHTTP.service(repo).query("ASK { ?s <http://d.example/never> ?o }").build()) {
            assertTrue(!qe.execAsk());
        }
    }

    @Test
    void aGraphParameterThatIsNoAbsoluteIriIsRefused() throws Exception {
        String q = ServerFixture.enc("SELECT * WHERE { ?s ?p ?o }");
        assertEquals(400, f.get("/repositories/kb?query=" + q + "&default-graph-uri=relative", null).statusCode());
        assertEquals(400, f.get("/repositories/kb?query=" + q + "&named-graph-uri=" + ServerFixture.enc("urn:a b"), null).statusCode());
    }

    @Test
    void jenaWritesIntoANamedGraphAndReadsItBack() {
        Graph g = GraphFactory.createDefaultGraph();
        g.add(Triple.create(NodeFactory.createURI("http://j.example/s"), NodeFactory.createURI("http://j.example/p"),
                NodeFactory.createLiteralDT("0.10", org.apache.jena.datatypes.xsd.XSDDatatype.XSDdecimal)));
        GSP.service(repo + "/rdf-graphs/service").graphName("http://j.example/g").PUT(g);
        Graph back = GSP.service(repo + "/rdf-graphs/service").graphName("http://j.example/g").acceptHeader("text/turtle").GET();
        assertTrue(g.isIsomorphicWith(back), back.toString());
    }
}
