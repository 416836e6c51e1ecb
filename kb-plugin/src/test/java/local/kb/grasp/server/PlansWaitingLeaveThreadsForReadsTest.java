package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;


/**
 * Plans that wait for the planner's place keep their HTTP threads (the JDK's server answers on the thread
 * that handles a request), so the server has a thread for each place and waiting place on top of
 * HTTP_THREADS. Against the real server with HTTP_THREADS=2, one plan at a time and eight waiting: with the
 * place held by the test and eight plans waiting, reads and an update are still answered; before, the first
 * two waiting plans took both threads and everything else waited behind them. Then the plans all run.
 */
class PlansWaitingLeaveThreadsForReadsTest {
    private static final HttpClient HTTP = HttpClient.newHttpClient();

    @TempDir
    static Path data;
    private static KnowledgeBaseServer server;

    @BeforeAll
    static void start() throws Exception {
        server = PlanningSlotsOverHttpTest.startWithTheCubeAnnotated(data,
                c -> c.withThreads(2).withPlanning(new StoreConfig.PlanningLimits(1, 8)));
    }

    @AfterAll
    static void stop() {
        server.close();
    }

    @Test
    void eightWaitingPlansLeaveTheTwoThreadsForEverythingElse() throws Exception {
        PlanningSlotsOverHttpTest.withThePlaceHeld(server, release -> {
            List<CompletableFuture<HttpResponse<String>>> plans = new ArrayList<>();
            for (int i = 0; i < 8; i++) {
                plans.add(HTTP.sendAsync(PlanningSlotsOverHttpTest.plan(server, ""), HttpResponse.BodyHandlers.ofString()));
            }
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
            while (server.planning().waiting() < 8 && System.nanoTime() < deadline) Thread.sleep(10);
            assertEquals(8, server.planning().waiting(), "all eight plans wait for the place");

            // three reads at once and an update, while the eight wait
            List<CompletableFuture<HttpResponse<String>>> reads = new ArrayList<>();
            for (int i = 0; i < 3; i++) {
                reads.add(HTTP.sendAsync(HttpRequest.newBuilder(server.baseUri().resolve("/repositories/kb?query="
                        + java.net.URLEncoder.encode("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }", java.nio.charset.StandardCharsets.UTF_8)))
                        .header("Accept", "application/sparql-results+json").timeout(Duration.ofSeconds(60)).GET().build(),
                        HttpResponse.BodyHandlers.ofString()));
            }
            for (CompletableFuture<HttpResponse<String>> r : reads) {
                HttpResponse<String> answer = r.get(60, TimeUnit.SECONDS);
                assertEquals(200, answer.statusCode(), answer.body());
            }
            SparqlOverHttp.update(server.baseUri(), "INSERT DATA { <urn:test:note> <urn:test:says> \"written beside eight waiting plans\" }");
            for (CompletableFuture<HttpResponse<String>> p : plans) assertFalse(p.isDone(), "the plans still wait");

            release.countDown();
            for (CompletableFuture<HttpResponse<String>> p : plans) {
                HttpResponse<String> planned = p.get(120, TimeUnit.SECONDS);
                assertEquals(204, planned.statusCode(), planned.body());
            }
        });
    }
}
