package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * POST /import/step with what an operator might send by mistake, and with the failures of the
 * converter itself: every answer is readable, nothing is stored, and the server (and the
 * converter, restarted) goes on serving.
 */
class StepImportBadInputTest {

    @BeforeAll
    static void environment() {
        StepSamples.config();
    }

    static HttpResponse<String> post(ServerFixture f, String query, String contentType, byte[] body) throws Exception {
        HttpRequest.Builder b = HttpRequest.newBuilder(f.uri("/import/step" + query))
                .POST(HttpRequest.BodyPublishers.ofByteArray(body));
        if (contentType != null) b.header("Content-Type", contentType);
        return f.send(b);
    }

    @Test
    void filesThatAreNotWholeStepFilesAre400AndStoreNothing() throws Exception {
        try (ServerFixture f = new ServerFixture()) {
            long size = f.size();
            HttpResponse<String> notStep = post(f, "", "model/step", "solid cube\nendsolid\n".getBytes(StandardCharsets.UTF_8));
            assertEquals(400, notStep.statusCode(), notStep.body());
            assertTrue(notStep.body().contains("not a STEP file"), notStep.body());

            byte[] block = StepSamples.bytes("block.step");
            HttpResponse<String> truncated = post(f, "", "application/step", Arrays.copyOf(block, block.length / 2));
            assertEquals(400, truncated.statusCode(), truncated.body());
            assertTrue(truncated.body().contains("truncated"), truncated.body());

            HttpResponse<String> wire = post(f, "", "application/octet-stream", StepSamples.bytes("wire-only.step"));
            assertEquals(400, wire.statusCode(), wire.body());
            assertTrue(wire.body().contains("no solid and no face"), wire.body());

            HttpResponse<String> empty = post(f, "", "model/step", new byte[0]);
            assertEquals(400, empty.statusCode(), empty.body());
            assertTrue(empty.body().contains("empty"), empty.body());

            HttpResponse<String> badNumber = post(f, "?deflection=fine", "model/step", block);
            assertEquals(400, badNumber.statusCode(), badNumber.body());
            assertTrue(badNumber.body().contains("'deflection' must be a number"), badNumber.body());
            HttpResponse<String> outOfRange = post(f, "?deflection=2", "model/step", block);
            assertEquals(400, outOfRange.statusCode(), outOfRange.body());
            assertTrue(outOfRange.body().contains("relative deflection"), outOfRange.body());

            HttpResponse<String> turtle = post(f, "", "text/turtle", block);
            assertEquals(415, turtle.statusCode(), turtle.body());
            assertTrue(turtle.body().contains("model/step"), turtle.body());
            HttpResponse<String> get = f.get("/import/step", null);
            assertEquals(405, get.statusCode());

            HttpResponse<String> json = f.send(HttpRequest.newBuilder(f.uri("/import/step")).header("Content-Type", "model/step")
                    .header("Accept", "application/json").POST(HttpRequest.BodyPublishers.ofString("hello")));
            assertEquals(400, json.statusCode());
            assertTrue(json.body().startsWith("{\"error\": \"not a STEP file"), json.body());

            assertEquals(size, f.size());
            // the converter survived all of it
            assertEquals(200, post(f, "", "model/step", block).statusCode());
            assertEquals(size, f.size());
        }
    }

    @Test
    void aBodyOverTheLimitIs413() throws Exception {
        byte[] block = StepSamples.bytes("block.step");
        try (ServerFixture f = new ServerFixture(c -> c.withMaxBodyBytes(block.length - 1))) {
            HttpResponse<String> r = post(f, "", "model/step", block);
            assertEquals(413, r.statusCode(), r.body());
            assertTrue(r.body().contains("exceeds the limit of " + (block.length - 1) + " bytes"), r.body());
            assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size());
        }
    }

    /** The shaft meshed to a micrometre and a milliradian: many seconds of OpenCascade. */
    private static final String SLOW = "?deflection=0.0000001&angularDeflection=0.001";

    @Test
    void aConversionOverTheTimeLimitIsStoppedAnd503AndTheNextFileConverts() throws Exception {
        try (ServerFixture f = new ServerFixture(c -> c.withQueryTimeoutSeconds(3))) {
            byte[] shaft = StepSamples.bytes("shaft.step");
            assertEquals(200, post(f, "", "model/step", shaft).statusCode()); // warm: the limit is for the conversion
            long pid = f.server.stepImport().workerPid();
            long t0 = System.nanoTime();
            HttpResponse<String> slow = post(f, SLOW, "model/step", shaft);
            long millis = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
            assertEquals(503, slow.statusCode(), slow.body());
            assertTrue(slow.body().contains("longer than the time limit of 3 s"), slow.body());
            assertTrue(millis < 8000, "answered after " + millis + " ms");
            assertTrue(ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false) == false, "the stuck worker was stopped");
            // the server answers queries, and a fresh converter the next file
            assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size());
            HttpResponse<String> next = post(f, "", "model/step", shaft);
            assertEquals(200, next.statusCode(), next.body());
            assertNotEquals(pid, f.server.stepImport().workerPid());
        }
    }

    @Test
    void aConverterThatDiesIsAReadable500AndIsRestarted() throws Exception {
        try (ServerFixture f = new ServerFixture(c -> c.withQueryTimeoutSeconds(60))) {
            byte[] shaft = StepSamples.bytes("shaft.step");
            assertEquals(200, post(f, "", "model/step", shaft).statusCode());
            long pid = f.server.stepImport().workerPid();
            CompletableFuture<HttpResponse<String>> running = CompletableFuture.supplyAsync(() -> {
                try {
                    return post(f, SLOW, "model/step", shaft);
                } catch (Exception e) {
                    throw new RuntimeException(e);
                }
            });
            Thread.sleep(1500); // the worker is converting now
            assertTrue(ProcessHandle.of(pid).orElseThrow().destroyForcibly()); // as the kernel's OOM killer would
            HttpResponse<String> r = running.get(30, TimeUnit.SECONDS);
            assertEquals(500, r.statusCode(), r.body());
            assertTrue(r.body().contains("the STEP converter stopped unexpectedly"), r.body());
            assertTrue(r.body().contains("restarted"), r.body());
            assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size());
            HttpResponse<String> next = post(f, "", "model/step", shaft);
            assertEquals(200, next.statusCode(), next.body());
        }
    }

    @Test
    void switchedOffIs503() throws Exception {
        String before = System.getProperty("STEP_IMPORT");
        System.setProperty("STEP_IMPORT", "off");
        try (ServerFixture f = new ServerFixture()) {
            HttpResponse<String> r = post(f, "", "model/step", StepSamples.bytes("block.step"));
            assertEquals(503, r.statusCode(), r.body());
            assertTrue(r.body().contains("switched off"), r.body());
        } finally {
            if (before == null) System.clearProperty("STEP_IMPORT");
            else System.setProperty("STEP_IMPORT", before);
        }
    }
}
