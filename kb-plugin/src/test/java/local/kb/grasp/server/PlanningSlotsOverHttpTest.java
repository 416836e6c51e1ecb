package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import org.eclipse.rdf4j.model.Literal;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import local.kb.grasp.planning.GraspPlanner;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * The grasp planner's room over HTTP, against the real server with the real ontologies and plan.ru as the
 * GUI sends it: one plan at a time and one waiting (PLAN_WORKERS=1, PLAN_QUEUE=1). The test holds the one
 * place itself (so that nothing depends on how long a plan takes), then: a plan waits; a second one is
 * answered 503 at once, with Retry-After, and changes nothing; reads and other updates go on; once the place
 * is free the waiting plan runs. And a plan that waits longer than its time limit is refused, not run late.
 */
class PlanningSlotsOverHttpTest {
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String CUBE = GRASP + "CubeBlock";
    private static final String SCHUNK = "http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox";
    private static final String MODES = "PREFIX grasp: <" + GRASP + ">\nSELECT (COUNT(?mode) AS ?n) WHERE { ?mode a grasp:GraspMode ; "
            + "grasp:forObject <" + CUBE + "> ; grasp:forGripper <" + SCHUNK + "> }";
    private static final HttpClient HTTP = HttpClient.newHttpClient();

    @TempDir
    static Path data;
    private static KnowledgeBaseServer server;
    private static final SparqlFiles FILES = SparqlFiles.ofProject();

    @BeforeAll
    static void start() throws Exception {
        server = startWithTheCubeAnnotated(data, c -> c.withPlanning(new StoreConfig.PlanningLimits(1, 1)));
    }

    /** A real server on the real ontologies (settings as {@code tweak} makes them), the demo cube annotated. */
    static KnowledgeBaseServer startWithTheCubeAnnotated(Path data, java.util.function.UnaryOperator<StoreConfig> tweak) throws Exception {
        KnowledgeBaseServer s = KnowledgeBaseServer.start(tweak.apply(StoreConfig.forTests(data, FILES.root().resolveSibling("ontologies"))));
        for (String file : FILES.annotationUpdates()) {
            SparqlOverHttp.update(s.baseUri(), SparqlFiles.restrict(FILES.read(file), "object", List.of(CUBE)));
        }
        return s;
    }

    @AfterAll
    static void stop() {
        server.close();
    }

    @Test
    void aFullRoomAnswers503WithRetryAfterWhileReadsAndOtherUpdatesGoOn() throws Exception {
        withThePlaceHeld(release -> {
            // the first plan waits for the place (the queue holds one)
            CompletableFuture<HttpResponse<String>> waitingPlan = HTTP.sendAsync(plan(""), HttpResponse.BodyHandlers.ofString());
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
            while (server.planning().waiting() < 1 && System.nanoTime() < deadline) Thread.sleep(10);
            assertEquals(1, server.planning().waiting(), "the first plan waits");

            // the second finds the place taken and the queue full: 503 at once, with when to try again
            HttpResponse<String> refused = HTTP.send(plan(""), HttpResponse.BodyHandlers.ofString());
            assertEquals(503, refused.statusCode(), refused.body());
            // answered at once, not after waiting: the place is still held and the first plan still waits
            assertEquals(1, server.planning().waiting(), "the first plan still waits");
            int retryAfter = Integer.parseInt(refused.headers().firstValue("Retry-After").orElseThrow());
            assertTrue(retryAfter >= 1 && retryAfter <= WorkSlots.MAX_RETRY_AFTER_SECONDS, "Retry-After " + retryAfter);
            assertTrue(refused.body().contains("busy with other grasp plans"), refused.body());
            assertTrue(refused.body().contains("\"retryAfter\": " + retryAfter), refused.body());
            assertTrue(refused.body().contains("nothing was changed"), refused.body());

            // meanwhile the store answers reads and updates that do not plan
            assertEquals(0, modes(), "no plan ran yet");
            SparqlOverHttp.update(server.baseUri(), "INSERT DATA { <urn:test:note> <urn:test:says> \"written beside a full room\" }");
            assertFalse(waitingPlan.isDone(), "the waiting plan still waits");

            release.countDown();
            HttpResponse<String> planned = waitingPlan.get(60, TimeUnit.SECONDS);
            assertEquals(204, planned.statusCode(), planned.body());
            // by hand: a cube has three pairs of parallel faces, one mode each with the Schunk
            assertEquals(3, modes());
        });
    }

    @Test
    void aPlanThatWaitsBeyondItsTimeLimitIsRefusedNotRunLate() throws Exception {
        withThePlaceHeld(release -> {
            HttpResponse<String> refused = HTTP.send(plan("?timeout=1"), HttpResponse.BodyHandlers.ofString());
            assertEquals(503, refused.statusCode(), refused.body());
            // it waited (it was not refused for a full queue: there is room for one) and gave up at its limit
            assertTrue(refused.body().contains("none of the 1 running finished within 1 s"), refused.body());
            assertTrue(refused.headers().firstValue("Retry-After").isPresent());
            assertEquals(0, server.planning().waiting(), "it left the queue");
        });
    }

    interface WhileHeld {
        void run(CountDownLatch release) throws Exception;
    }

    private static void withThePlaceHeld(WhileHeld body) throws Exception {
        withThePlaceHeld(server, body);
    }

    /** Runs {@code body} while a thread of the test's own holds the server's planner's one place (until {@code release}). */
    static void withThePlaceHeld(KnowledgeBaseServer server, WhileHeld body) throws Exception {
        CountDownLatch held = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        CompletableFuture<Void> holder = CompletableFuture.runAsync(() -> {
            try {
                server.planning().run(30, () -> {
                    held.countDown();
                    try {
                        release.await(60, TimeUnit.SECONDS);
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    }
                    return null;
                });
            } catch (java.io.IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        });
        try {
            assertTrue(held.await(10, TimeUnit.SECONDS));
            body.run(release);
        } finally {
            release.countDown();
            holder.get(60, TimeUnit.SECONDS);
        }
    }

    private static HttpRequest plan(String query) {
        return plan(server, query);
    }

    /** plan.ru for the cube and the Schunk gripper, as the GUI sends it. */
    static HttpRequest plan(KnowledgeBaseServer server, String query) {
        return HttpRequest.newBuilder(server.baseUri().resolve("/repositories/kb/statements" + query))
                .timeout(Duration.ofSeconds(90))
                .header("Content-Type", "application/sparql-update")
                .header("Accept", "application/json")
                .POST(HttpRequest.BodyPublishers.ofString(GraspPlanner.planUpdate(FILES, CUBE, SCHUNK))).build();
    }

    private static int modes() throws Exception {
        return ((Literal) SparqlOverHttp.select(server.baseUri(), MODES).get(0).getValue("n")).intValue();
    }
}
