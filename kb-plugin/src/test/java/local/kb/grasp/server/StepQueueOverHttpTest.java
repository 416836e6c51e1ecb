package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;
import java.util.List;
import java.util.UUID;
import java.util.concurrent.CompletableFuture;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import com.fasterxml.jackson.databind.ObjectMapper;

/**
 * The STEP converter's queue over HTTP, on a real server with STEP_QUEUE=0: while one file converts, the
 * next is answered 503 at once with Retry-After, saying what is busy and which setting
 * sizes the queue, and is not converted; once the first is done the same file converts.
 */
class StepQueueOverHttpTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final List<String> CONVERTING = List.of("starting", "reading", "joining faces", "meshing", "writing");
    private static ServerFixture f;

    @BeforeAll
    static void start() throws Exception {
        StepSamples.config();
        System.setProperty("STEP_QUEUE", "0");
        try {
            f = new ServerFixture();
        } finally {
            System.clearProperty("STEP_QUEUE");
        }
    }

    @AfterAll
    static void stop() throws Exception {
        f.close();
    }

    private static CompletableFuture<HttpResponse<String>> importStep(String sample, String query) {
        return f.http.sendAsync(HttpRequest.newBuilder(f.uri("/import/step" + query)).header("Content-Type", "model/step")
                .timeout(Duration.ofSeconds(120)).POST(HttpRequest.BodyPublishers.ofByteArray(StepSamples.bytes(sample))).build(),
                HttpResponse.BodyHandlers.ofString());
    }

    @Test
    void aFileBeyondTheQueueIsRefusedAtOnceWithRetryAfterAndConvertsLater() throws Exception {
        String id = UUID.randomUUID().toString();
        // the 2,001-face file converts for seconds (docs/benchmarks.md): the place is taken while the next one comes
        CompletableFuture<HttpResponse<String>> big = importStep("bench-faces-2001.step", "?progress=" + id);
        String stage = "";
        while (!big.isDone() && !CONVERTING.contains(stage)) {
            stage = JSON.readTree(f.get("/import/step/progress?id=" + id, "application/json").body()).path("stage").asText();
            Thread.sleep(5);
        }
        assertTrue(!big.isDone(), "the first file is still converting: " + stage);
        HttpResponse<String> refused = importStep("block.step", "").get();
        // refused at once, not after waiting for the converter: the first file still converts
        boolean firstStillConverting = !big.isDone();
        assertEquals(503, refused.statusCode(), refused.body());
        assertTrue(firstStillConverting, "the refusal came only after the first file was done");
        int after = Integer.parseInt(refused.headers().firstValue("Retry-After").orElseThrow());
        assertTrue(after >= 1 && after <= WorkSlots.MAX_RETRY_AFTER_SECONDS, "Retry-After " + after);
        // the import's errors are text (its answers are RDF); the GUI reads the header
        String error = refused.body();
        assertTrue(error.contains("busy with other STEP files") && error.contains("STEP_QUEUE"), error);
        assertTrue(error.contains("try again in " + after + " s"), error);
        assertEquals(200, big.get().statusCode());
        HttpResponse<String> later = importStep("block.step", "").get();
        assertEquals(200, later.statusCode(), later.body());
        assertTrue(later.body().contains("cad:Face"), "converted");
    }
}
