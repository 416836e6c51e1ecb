package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.model.impl.LinkedHashModel;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.model.util.Models;
import org.eclipse.rdf4j.model.vocabulary.RDFS;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.query.TupleQuery;
import org.eclipse.rdf4j.query.resultio.QueryResultIO;
import org.eclipse.rdf4j.query.resultio.TupleQueryResultFormat;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.http.HTTPRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.Rio;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.io.ByteArrayInputStream;
import java.io.StringReader;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import static local.kb.grasp.server.ServerFixture.EX;
import static local.kb.grasp.server.ServerFixture.enc;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * RDF4J 5.2's own client (HTTPRepository) and binary formats against the server, on the points where a
 * stock client used to get silently wrong answers: CSV chosen for its Accept header, bindings ignored, no
 * namespaces, no writes outside SPARQL. Expected values come from the test's own N-Triples, read by Rio.
 */
class Rdf4jClientTest {
    static ServerFixture f;
    static HTTPRepository repository;
    static final ValueFactory VF = SimpleValueFactory.getInstance();

    @BeforeAll
    static void start() throws Exception {
        f = new ServerFixture();
        assertEquals(204, f.upload("application/n-triples", JenaClientTest.TERMS, "context=" + enc("<http://t.example/graph>")).statusCode());
        repository = new HTTPRepository(f.uri("/repositories/kb").toString());
    }

    @AfterAll
    static void stop() throws Exception {
        repository.shutDown();
        f.close();
    }

    private static Model expected() throws Exception {
        return Rio.parse(new StringReader(JenaClientTest.TERMS), "", RDFFormat.NTRIPLES);
    }

    @Test
    void theIssuesAcceptHeaderGetsALosslessFormat() throws Exception {
        String query = "SELECT ?x WHERE { VALUES ?x { \"Griff\"@de } }";
        HttpResponse<byte[]> r = f.http.send(HttpRequest.newBuilder(f.uri("/repositories/kb?query=" + enc(query)))
                .header("Accept", "text/csv;q=0.8, application/sparql-results+json;q=0.8, application/x-binary-rdf-results-table")
                .build(), HttpResponse.BodyHandlers.ofByteArray());
        assertEquals("application/x-binary-rdf-results-table", r.headers().firstValue("Content-Type").orElse(""));
        List<BindingSet> rows = QueryResults.asList(QueryResultIO.parseTuple(new ByteArrayInputStream(r.body()),
                TupleQueryResultFormat.BINARY, null));
        assertEquals(VF.createLiteral("Griff", "de"), rows.get(0).getValue("x"));
    }

    @Test
    void binaryResultsCarryEveryTermAsStored() throws Exception {
        Map<Value, Value> want = new HashMap<>();
        expected().forEach(st -> want.put(st.getPredicate(), st.getObject()));
        Map<Value, Value> got = new HashMap<>();
        try (RepositoryConnection conn = repository.getConnection()) {
            conn.prepareTupleQuery("SELECT ?p ?o WHERE { GRAPH <http://t.example/graph> { <http://t.example/s> ?p ?o } }").evaluate()
                    .forEach(b -> got.put(b.getValue("p"), b.getValue("o")));
        }
        assertEquals(want, got);
    }

    /**
     * TSV, the one text format RDF4J's client reads numbers and booleans from bare: its parser takes a
     * bare {@code true} for a plain string and a bare {@code 007} for the integer 7, so only a term that
     * reads back as itself may be written bare.
     */
    @Test
    void tsvResultsCarryEveryTermAsStored() throws Exception {
        Map<Value, Value> want = new HashMap<>();
        expected().forEach(st -> want.put(st.getPredicate(), st.getObject()));
        HTTPRepository tsv = new HTTPRepository(f.uri("/repositories/kb").toString());
        tsv.setPreferredTupleQueryResultFormat(TupleQueryResultFormat.TSV);
        Map<Value, Value> got = new HashMap<>();
        try (RepositoryConnection conn = tsv.getConnection()) {
            conn.prepareTupleQuery("SELECT ?p ?o WHERE { GRAPH <http://t.example/graph> { <http://t.example/s> ?p ?o } }").evaluate()
                    .forEach(b -> got.put(b.getValue("p"), b.getValue("o")));
        } finally {
            tsv.shutDown();
        }
        assertEquals(want, got);
    }

    @Test
    void binaryRdfCarriesTheGraph() throws Exception {
        try (RepositoryConnection conn = repository.getConnection()) {
            Model constructed = QueryResults.asModel(conn.prepareGraphQuery(
                    "CONSTRUCT { <http://t.example/s> ?p ?o } WHERE { GRAPH <http://t.example/graph> { <http://t.example/s> ?p ?o } }").evaluate());
            assertTrue(Models.isomorphic(expected(), constructed), constructed.toString());
            Model triples = new LinkedHashModel();
            conn.getStatements(null, null, null, VF.createIRI("http://t.example/graph"))
                    .forEach(st -> triples.add(st.getSubject(), st.getPredicate(), st.getObject()));
            assertTrue(Models.isomorphic(expected(), triples), triples.toString());
        }
    }

    @Test
    void setBindingRestrictsTheQuery() {
        try (RepositoryConnection conn = repository.getConnection()) {
            TupleQuery q = conn.prepareTupleQuery("SELECT ?p ?o WHERE { ?s ?p ?o }");
            long all = q.evaluate().stream().count();
            q.setBinding("s", VF.createIRI(EX + "g2"));
            List<BindingSet> rows = QueryResults.asList(q.evaluate());
            assertTrue(all > 1);
            assertEquals(1, rows.size(), "ex:g2 has one statement (ServerFixture), the store " + all);
            assertEquals(VF.createIRI(EX + "Gripper"), rows.get(0).getValue("o"));
        }
    }

    @Test
    void namespacesOfTheOntologyFilesAreListed() {
        try (RepositoryConnection conn = repository.getConnection()) {
            assertEquals(EX, conn.getNamespace("ex"), "declared in the test ontology files");
            assertTrue(conn.getNamespaces().stream().anyMatch(n -> n.getPrefix().equals("rdfs")
                    && n.getName().equals(RDFS.NAMESPACE)));
        }
    }

    @Test
    void statementsAreAddedAndRemovedOutsideAndInsideTransactions() {
        IRI s = VF.createIRI("urn:w:s");
        IRI p = VF.createIRI("urn:w:p");
        IRI g = VF.createIRI("urn:w:g");
        try (RepositoryConnection conn = repository.getConnection()) {
            conn.add(s, p, VF.createLiteral("0.0", VF.createIRI("http://www.w3.org/2001/XMLSchema#double")), g);
            conn.add(VF.createStatement(s, p, VF.createLiteral("b")));
            assertEquals(2, conn.getStatements(s, p, null).stream().count());
            conn.remove(s, p, VF.createLiteral("b"));
            assertEquals(1, conn.getStatements(s, p, null).stream().count());
            assertTrue(conn.hasStatement(s, p, VF.createLiteral("0.0", VF.createIRI("http://www.w3.org/2001/XMLSchema#double")), false, g));
            conn.clear(g);
            assertEquals(0, conn.size(g));

            conn.begin();
            conn.add(s, p, VF.createLiteral("in a transaction"));
            // the default graph was empty (the ontology files are in graphs of their own)
            assertEquals(1, conn.size((Resource) null), "seen inside the transaction");
            conn.rollback();
            assertTrue(!conn.hasStatement(s, p, null, false));
            assertEquals(0, conn.size((Resource) null));
        }
    }
}
