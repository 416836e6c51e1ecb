package local.kb.grasp.server;

import org.junit.jupiter.api.Test;

import java.net.http.HttpResponse;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class LimitsTest {

    /** 400 triples; 4 patterns cross-joined = 2.56e10 rows to count: far beyond a 1 s limit. */
    private static void loadManyTriples(ServerFixture f) throws Exception {
        StringBuilder ttl = new StringBuilder("@prefix ex: <http://example.org/test#> .\n");
        for (int i = 0; i < 400; i++) ttl.append("ex:n").append(i).append(" ex:value ").append(i).append(" .\n");
        assertEquals(204, f.upload("text/turtle", ttl.toString()).statusCode());
    }

    @Test
    void runawayQueryIsCancelledWhileOthersAreAnswered() throws Exception {
        try (ServerFixture f = new ServerFixture(c -> c.withQueryTimeoutSeconds(2))) {
            loadManyTriples(f);
            String runaway = "SELECT (COUNT(*) AS ?n) WHERE { ?a ?p ?b . ?c ?q ?d . ?e ?r ?g . ?h ?s ?i }";
            long t0 = System.nanoTime();
            CompletableFuture<HttpResponse<String>> slow = CompletableFuture.supplyAsync(() -> {
                try {
                    return f.query(runaway, "application/sparql-results+json");
                } catch (Exception e) {
                    throw new RuntimeException(e);
                }
            });
            Thread.sleep(300);
            long q0 = System.nanoTime();
            HttpResponse<String> small = f.query("ASK { <http://example.org/test#g1> a <http://example.org/test#Gripper> }", "text/plain");
            long smallMillis = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - q0);
            assertEquals(200, small.statusCode());
            assertEquals("true", small.body().trim());
            assertTrue(smallMillis < 1500, "small query took " + smallMillis + " ms");
            assertTrue(!slow.isDone(), "the runaway query should still be running");

            HttpResponse<String> r = slow.get(30, TimeUnit.SECONDS);
            long slowMillis = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
            assertEquals(503, r.statusCode(), r.body());
            assertTrue(r.body().contains("query exceeded the time limit of 2 s"), r.body());
            assertTrue(slowMillis < 10_000, "cancelled only after " + slowMillis + " ms");

            // the server still serves
            assertEquals(ServerFixture.ONTOLOGY_TRIPLES + 400, f.size());
        }
    }

    @Test
    void runawayUpdateIsCancelledAndChangesNothing() throws Exception {
        try (ServerFixture f = new ServerFixture(c -> c.withQueryTimeoutSeconds(1))) {
            loadManyTriples(f);
            long before = f.size();
            HttpResponse<String> r = f.update("""
                    PREFIX ex: <http://example.org/test#>
                    INSERT { ex:x ex:count ?n } WHERE {
                      SELECT (COUNT(*) AS ?n) WHERE { ?a ?p ?b . ?c ?q ?d . ?e ?r ?g . ?h ?s ?i } }
                    """);
            assertEquals(503, r.statusCode(), r.body());
            assertTrue(r.body().contains("the update exceeded the time limit of 1 s and was rolled back: nothing was changed"), r.body());
            assertEquals(before, f.size());
        }
    }

    @Test
    void updateOverTheLimitIsRolledBackAndSaysSo() throws Exception {
        try (ServerFixture f = new ServerFixture(c -> c.withQueryTimeoutSeconds(1))) {
            loadManyTriples(f);
            long before = f.size();
            // RDF4J applies a modify's deletions and insertions while it iterates the WHERE clause: 400³ rows with
            // a SHA-512 each take far longer than 1 s, and the first changes are made long before the limit
            HttpResponse<String> r = f.update("""
                    PREFIX ex: <http://example.org/test#>
                    DELETE { ?a ex:value ?v } INSERT { ?a ex:seen ?h } WHERE {
                      ?a ex:value ?v . ?c ex:value ?d . ?e ex:value ?g
                      BIND(SHA512(CONCAT(STR(?v), STR(?d), STR(?g))) AS ?h) }
                    """);
            assertEquals(503, r.statusCode(), r.body());
            assertEquals("{\"error\": \"the update exceeded the time limit of 1 s and was rolled back: nothing was changed\"}\n",
                    r.body());
            assertEquals(before, f.size());
            HttpResponse<String> values = f.query("PREFIX ex: <http://example.org/test#> SELECT (COUNT(*) AS ?n) "
                    + "WHERE { ?a ex:value ?v }", "text/csv");
            assertEquals("n\r\n400\r\n", values.body());
            assertEquals("false", f.query("PREFIX ex: <http://example.org/test#> ASK { ?a ex:seen ?h }", "text/plain").body().trim());
        }
    }

    @Test
    void aFailedCommitIsNeverA503() {
        // even when the limit has long passed: the work was done, its commit failed; the client must not read
        // "rolled back, nothing changed" into it
        long longAgo = System.nanoTime() - 60_000_000_000L;
        ApiException e = ErrorResponses.forUpdate(new Transactions.CommitFailedException(
                new org.eclipse.rdf4j.repository.RepositoryException("disk full")), 1, longAgo);
        assertEquals(500, e.status);
        assertEquals("the store could not commit the change (details are in the server log)", e.getMessage());
        ApiException evaluation = ErrorResponses.forUpdate(new org.eclipse.rdf4j.query.UpdateExecutionException(
                "iteration has been closed"), 1, longAgo);
        assertEquals(503, evaluation.status);
    }

    @Test
    void aClientThatLeftIsNotAServerFailure() {
        // writing to a connection the browser closed: the answer is lost either way, and the log should not cry SEVERE
        assertTrue(ErrorResponses.clientGone(new java.io.IOException("Broken pipe")));
        assertTrue(ErrorResponses.clientGone(new RuntimeException(new java.io.IOException("Connection reset by peer"))));
        assertTrue(!ErrorResponses.clientGone(new java.io.IOException("No space left on device")));
        assertTrue(!ErrorResponses.clientGone(new RuntimeException("Broken pipe")), "only an I/O error of the connection");
    }

    @Test
    void bodyOverTheLimitIs413() throws Exception {
        try (ServerFixture f = new ServerFixture(c -> c.withMaxBodyBytes(1000))) {
            long before = f.size();
            StringBuilder ttl = new StringBuilder();
            for (int i = 0; i < 100; i++) ttl.append("<http://e/s").append(i).append("> <http://e/p> \"").append(i).append("\" .\n");
            HttpResponse<String> r = f.upload("text/turtle", ttl.toString());
            assertEquals(413, r.statusCode(), r.body());
            assertTrue(r.body().contains("exceeds the limit of 1000 bytes"), r.body());
            assertEquals(before, f.size());
            // a large declared body, and a chunked one without Content-Length
            String big = "<http://e/s> <http://e/p> \"" + "x".repeat(2_000_000) + "\" .";
            HttpResponse<String> declared = f.upload("text/turtle", big);
            assertEquals(413, declared.statusCode());
            HttpResponse<String> chunked = f.send(java.net.http.HttpRequest.newBuilder(f.uri("/repositories/kb/statements"))
                    .header("Content-Type", "text/turtle")
                    .POST(java.net.http.HttpRequest.BodyPublishers.ofInputStream(
                            () -> new java.io.ByteArrayInputStream(big.getBytes(java.nio.charset.StandardCharsets.UTF_8)))));
            assertEquals(413, chunked.statusCode());
            assertEquals(before, f.size());
            // a small one still goes through
            assertEquals(204, f.upload("text/turtle", "<http://e/s> <http://e/p> \"o\" .").statusCode());
            assertEquals(before + 1, f.size());
        }
    }
}
