package local.kb.grasp.server;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.net.URI;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;

import static local.kb.grasp.server.ServerFixture.enc;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The RDF4J REST transaction protocol over plain HTTP: begin, work inside (ADD, DELETE with wildcards,
 * UPDATE, QUERY, SIZE), commit or roll back; isolation from other clients; an abandoned transaction is
 * rolled back; an open one does not hold up other writers; the guards (SERVICE, LOAD, time limit) hold
 * inside a transaction too.
 */
class TransactionProtocolTest {
    ServerFixture f;

    @BeforeEach
    void start() throws Exception {
        f = new ServerFixture();
    }

    @AfterEach
    void stop() throws Exception {
        if (f != null) f.close();
    }

    private URI begin(String form) throws Exception {
        HttpResponse<String> r = f.post("/repositories/kb/transactions", "application/x-www-form-urlencoded", form, null);
        assertEquals(201, r.statusCode(), r.body());
        String location = r.headers().firstValue("Location").orElseThrow();
        assertTrue(location.startsWith(f.uri("/repositories/kb/transactions/").toString()), location);
        return URI.create(location);
    }

    private HttpResponse<String> put(URI txn, String query, String contentType, String body) throws Exception {
        HttpRequest.Builder b = HttpRequest.newBuilder(URI.create(txn + "?" + query)).timeout(Duration.ofSeconds(60));
        if (contentType != null) b.header("Content-Type", contentType);
        b.PUT(body == null ? HttpRequest.BodyPublishers.noBody() : HttpRequest.BodyPublishers.ofString(body));
        return f.http.send(b.build(), HttpResponse.BodyHandlers.ofString());
    }

    private boolean askInside(URI txn, String ask) throws Exception {
        HttpResponse<String> r = put(txn, "action=QUERY", "application/sparql-query", ask);
        assertEquals(200, r.statusCode(), r.body());
        return r.body().contains("true");
    }

    private boolean askOutside(String ask) throws Exception {
        HttpResponse<String> r = f.query(ask, "text/boolean");
        assertEquals(200, r.statusCode(), r.body());
        return Boolean.parseBoolean(r.body().trim());
    }

    @Test
    void workInsideIsSeenOnlyThereUntilCommit() throws Exception {
        long before = f.size();
        URI txn = begin("");
        assertEquals(200, put(txn, "action=ADD", "text/turtle", "<urn:x:a> <urn:x:p> 1 , 2 .").statusCode());
        assertEquals(204, put(txn, "action=UPDATE", "application/sparql-update",
                "INSERT DATA { <urn:x:b> <urn:x:p> 3 }").statusCode());
        String ask = "ASK { <urn:x:a> <urn:x:p> 2 . <urn:x:b> <urn:x:p> 3 }";
        assertTrue(askInside(txn, ask));
        assertTrue(!askOutside(ask), "another client does not see uncommitted work");
        assertEquals(String.valueOf(before + 3), put(txn, "action=SIZE", null, null).body().trim());
        assertEquals(before, f.size());

        assertEquals(200, put(txn, "action=COMMIT", null, null).statusCode());
        assertTrue(askOutside(ask));
        assertEquals(before + 3, f.size());
        assertEquals(404, put(txn, "action=SIZE", null, null).statusCode(), "a committed transaction is gone");
    }

    @Test
    void deleteRollsBack() throws Exception {
        long before = f.size();
        URI txn = begin("");
        put(txn, "action=ADD", "application/n-triples", "<urn:x:a> <urn:x:p> \"gone\" .\n");
        HttpResponse<String> rollback = f.send(HttpRequest.newBuilder(txn).DELETE());
        assertEquals(204, rollback.statusCode());
        assertEquals(before, f.size());
        assertTrue(!askOutside("ASK { <urn:x:a> ?p ?o }"));
        assertEquals(404, put(txn, "action=COMMIT", null, null).statusCode());
    }

    @Test
    void deleteActionTakesWildcardsAndTheDefaultGraphMarker() throws Exception {
        assertEquals(204, f.update("INSERT DATA { <urn:x:s> <urn:x:p> 1, 2, 3 . <urn:x:s> <urn:x:q> 4 . "
                + "GRAPH <urn:x:g> { <urn:x:s> <urn:x:q> 5 } }").statusCode());
        URI txn = begin("");
        // remove(<s>, <p>, null) and remove(<s>, <q>, null, (Resource) null) as RDF4J's client sends them
        String body = "<urn:x:s> <urn:x:p> <http://www.openrdf.org/schema/sesame#wildcard> .\n"
                + "<urn:x:s> <urn:x:q> <http://www.openrdf.org/schema/sesame#wildcard> <http://rdf4j.org/schema/rdf4j#nil> .\n";
        assertEquals(200, put(txn, "action=DELETE", "application/n-quads", body).statusCode());
        assertEquals(200, put(txn, "action=COMMIT", null, null).statusCode());
        assertTrue(!askOutside("ASK { <urn:x:s> <urn:x:p> ?o }"));
        assertTrue(!askOutside("ASK { <urn:x:s> <urn:x:q> 4 }"));
        assertTrue(askOutside("ASK { GRAPH <urn:x:g> { <urn:x:s> <urn:x:q> 5 } }"), "the named graph keeps its statement");
    }

    @Test
    void isolationLevelsAreAcceptedAndUnknownSettingsRefused() throws Exception {
        for (String level : new String[]{"NONE", "READ_COMMITTED", "SNAPSHOT_READ", "SNAPSHOT", "SERIALIZABLE"}) {
            URI txn = begin("transaction-setting__org.eclipse.rdf4j.common.transaction.IsolationLevel=" + level);
            assertEquals(204, f.send(HttpRequest.newBuilder(txn).DELETE()).statusCode());
        }
        URI legacy = begin("isolation-level=" + enc("http://www.openrdf.org/schema/sesame#SNAPSHOT"));
        assertEquals(204, f.send(HttpRequest.newBuilder(legacy).DELETE()).statusCode());
        assertEquals(400, f.post("/repositories/kb/transactions", "application/x-www-form-urlencoded",
                "transaction-setting__org.eclipse.rdf4j.common.transaction.IsolationLevel=SOMETIMES", null).statusCode());
        assertEquals(400, f.post("/repositories/kb/transactions", "application/x-www-form-urlencoded",
                "transaction-setting__shacl.validation=disabled", null).statusCode());
        assertEquals(404, put(URI.create(f.uri("/repositories/kb/transactions/") + "00000000-0000-0000-0000-000000000000"),
                "action=PING", null, null).statusCode());
        assertEquals(400, put(URI.create(f.uri("/repositories/kb/transactions/") + "not-a-uuid"), "action=PING", null, null).statusCode());
    }

    @Test
    void anOpenTransactionDoesNotHoldUpOtherWriters() throws Exception {
        long before = f.size();
        URI slow = begin("transaction-setting__org.eclipse.rdf4j.common.transaction.IsolationLevel=NONE");
        put(slow, "action=ADD", "text/turtle", "<urn:x:slow> <urn:x:p> 1 .");
        // while it stays open: a plain update, and a second transaction from start to commit
        assertEquals(204, f.update("INSERT DATA { <urn:x:plain> <urn:x:p> 2 }").statusCode());
        URI quick = begin("");
        put(quick, "action=ADD", "text/turtle", "<urn:x:quick> <urn:x:p> 3 .");
        assertEquals(200, put(quick, "action=COMMIT", null, null).statusCode());
        assertEquals(before + 2, f.size());
        assertTrue(!askOutside("ASK { <urn:x:slow> ?p ?o }"));
        assertEquals(200, put(slow, "action=COMMIT", null, null).statusCode());
        assertEquals(before + 3, f.size());
    }

    @Test
    void anUpdateThatFailsPartWayMakesTheTransactionRollbackOnly() throws Exception {
        assertEquals(204, f.update("INSERT DATA { GRAPH <urn:x:g> { <urn:x:s> <urn:x:p> 0 } }").statusCode());
        long before = f.size();
        URI txn = begin("");
        // the first operation inserts, the second fails (CREATE of a graph that exists)
        HttpResponse<String> failed = put(txn, "action=UPDATE", "application/sparql-update",
                "INSERT DATA { <urn:x:half> <urn:x:p> 1 } ; CREATE GRAPH <urn:x:g>");
        assertEquals(400, failed.statusCode(), failed.body());
        HttpResponse<String> commit = put(txn, "action=COMMIT", null, null);
        assertEquals(409, commit.statusCode(), commit.body());
        assertTrue(commit.body().contains("roll it back"), commit.body());
        assertEquals(204, f.send(HttpRequest.newBuilder(txn).DELETE()).statusCode());
        assertEquals(before, f.size());
    }

    @Test
    void aSerializableTransactionThatConflictsIsRefusedAtCommitAndCanBeRolledBack() throws Exception {
        assertEquals(204, f.update("INSERT DATA { <urn:c:s> <urn:c:p> 1 }").statusCode());
        URI txn = begin("transaction-setting__org.eclipse.rdf4j.common.transaction.IsolationLevel=SERIALIZABLE");
        assertTrue(askInside(txn, "ASK { <urn:c:s> <urn:c:p> 1 }"));
        // another client changes what the transaction read, then the transaction writes
        assertEquals(204, f.update("DELETE DATA { <urn:c:s> <urn:c:p> 1 }").statusCode());
        assertEquals(204, put(txn, "action=UPDATE", "application/sparql-update",
                "INSERT { <urn:c:copy> <urn:c:p> ?o } WHERE { <urn:c:s> <urn:c:p> ?o }").statusCode());
        HttpResponse<String> commit = put(txn, "action=COMMIT", null, null);
        assertEquals(409, commit.statusCode(), commit.body());
        assertEquals(204, f.send(HttpRequest.newBuilder(txn).DELETE()).statusCode());
        assertTrue(!askOutside("ASK { <urn:c:copy> ?p ?o }"));
    }

    @Test
    void guardsHoldInsideATransaction() throws Exception {
        URI txn = begin("");
        HttpResponse<String> service = put(txn, "action=QUERY", "application/sparql-query",
                "SELECT * WHERE { SERVICE <http://example.org/sparql> { ?s ?p ?o } }");
        assertEquals(400, service.statusCode());
        assertTrue(service.body().contains("SERVICE"), service.body());
        HttpResponse<String> load = put(txn, "action=UPDATE", "application/sparql-update", "LOAD <http://example.org/data.ttl>");
        assertEquals(400, load.statusCode());
        assertTrue(load.body().contains("LOAD"), load.body());
        HttpResponse<String> malformed = put(txn, "action=ADD", "text/turtle", "<urn:x:a> <urn:x:p> .");
        assertEquals(400, malformed.statusCode());
        assertTrue(malformed.body().startsWith("MALFORMED DATA: "), "RDF4J's client reads the error type: " + malformed.body());
        assertTrue(!malformed.body().contains("at local.") && !malformed.body().contains("Exception"), malformed.body());
        assertEquals(200, put(txn, "action=COMMIT", null, null).statusCode(), "nothing of the refused requests is in it");
    }

    @Test
    void aQueryInATransactionHasTheTimeLimit() throws Exception {
        f.close();
        f = new ServerFixture(c -> c.withQueryTimeoutSeconds(1));
        StringBuilder ttl = new StringBuilder();
        for (int i = 0; i < 400; i++) ttl.append("<urn:n:").append(i).append("> <urn:n:value> ").append(i).append(" .\n");
        URI txn = begin("");
        put(txn, "action=ADD", "text/turtle", ttl.toString());
        HttpResponse<String> r = put(txn, "action=QUERY", "application/sparql-query",
                "SELECT (COUNT(*) AS ?n) WHERE { ?a ?p ?b . ?c ?q ?d . ?e ?r ?g . ?h ?s ?i }");
        assertEquals(503, r.statusCode(), r.body());
        assertTrue(r.body().contains("time limit of 1 s"), r.body());
        assertEquals("405", put(txn, "action=SIZE", null, null).body().trim(), "the transaction is still usable");
    }

    /** A server whose transactions time out after one second without a request. */
    private void restartWithOneSecondTimeout() throws Exception {
        f.close();
        System.setProperty("TRANSACTION_TIMEOUT_SECONDS", "1");
        try {
            f = new ServerFixture();
        } finally {
            System.clearProperty("TRANSACTION_TIMEOUT_SECONDS");
        }
    }

    @Test
    void aBodyStillArrivingKeepsItsTransactionAlive() throws Exception {
        restartWithOneSecondTimeout();
        URI txn = begin("");
        byte[] doc = "<urn:x:slow> <urn:x:p> 1 .\n".getBytes(StandardCharsets.UTF_8);
        // one byte every 100 ms: the body takes 2.7 s to arrive, longer than the time-out of 1 s
        InputStream slow = new InputStream() {
            int next;

            @Override
            public int read() throws IOException {
                if (next == doc.length) return -1;
                try {
                    Thread.sleep(100);
                } catch (InterruptedException e) {
                    throw new IOException(e);
                }
                return doc[next++];
            }

            @Override
            public int read(byte[] b, int off, int len) throws IOException {
                // one byte per read, so that the client sends each as it comes (InputStream's own
                // read(byte[]) would wait for the whole document before anything is sent)
                int c = read();
                if (c < 0) return -1;
                b[off] = (byte) c;
                return 1;
            }
        };
        HttpRequest add = HttpRequest.newBuilder(URI.create(txn + "?action=ADD")).timeout(Duration.ofSeconds(60))
                .header("Content-Type", "text/turtle").PUT(HttpRequest.BodyPublishers.ofInputStream(() -> slow)).build();
        HttpResponse<String> r = f.http.send(add, HttpResponse.BodyHandlers.ofString());
        assertEquals(200, r.statusCode(), r.body());
        assertEquals(200, put(txn, "action=COMMIT", null, null).statusCode());
        assertTrue(askOutside("ASK { <urn:x:slow> <urn:x:p> 1 }"));
    }

    @Test
    void anAbandonedTransactionIsRolledBack() throws Exception {
        restartWithOneSecondTimeout();
        long before = f.size();
        URI txn = begin("");
        assertEquals("1000", put(txn, "action=PING", null, null).body().trim(), "PING answers the timeout in ms");
        put(txn, "action=ADD", "text/turtle", "<urn:x:abandoned> <urn:x:p> 1 .");
        // the client goes away: a second after its last request (sweeps every 250 ms) it is rolled back. Each
        // look keeps it alive again, so look after ever longer silences (slow machine: later sweeps).
        int status = 200;
        for (int i = 0; i < 5 && status != 404; i++) {
            Thread.sleep(2000 + 1000L * i);
            status = put(txn, "action=SIZE", null, null).statusCode();
        }
        assertEquals(404, status, "rolled back and forgotten");
        assertEquals(before, f.size());
        // and the store takes writes as before
        assertEquals(204, f.update("INSERT DATA { <urn:x:after> <urn:x:p> 1 }").statusCode());
    }

    @Test
    void anOpenTransactionIsRolledBackWhenTheServerStops() throws Exception {
        long before = f.size();
        URI txn = begin("");
        put(txn, "action=ADD", "text/turtle", "<urn:x:atStop> <urn:x:p> 1 .");
        f.restart();
        assertEquals(before, f.size());
    }
}
