package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import java.io.OutputStream;
import java.net.InetAddress;
import java.net.Socket;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.UUID;
import java.util.concurrent.CompletableFuture;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The converter's progress over HTTP: {@code POST /import/step?progress=<id>} of a real file to the
 * real server and worker, polled on {@code GET /import/step/progress?id=<id>} while it converts.
 */
class StepImportProgressTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final String GUI = "http://gui.example:4200";
    /** The stages in the order a conversion goes through them ("waiting": the server holds nothing yet). */
    private static final List<String> STAGES = List.of("waiting", "receiving", "queued", "starting", "reading", "joining faces",
            "meshing", "writing", "done", "failed");
    private static final List<String> WORKER_STAGES = STAGES.subList(4, 8);
    private static ServerFixture f;

    @BeforeAll
    static void start() throws Exception {
        StepSamples.config();
        f = new ServerFixture(c -> c.withCorsOrigins(Set.of(GUI)));
    }

    @AfterAll
    static void stop() throws Exception {
        f.close();
    }

    private static String newId() {
        return UUID.randomUUID().toString();
    }

    private static CompletableFuture<HttpResponse<String>> importStep(String sample, String id) {
        return f.http.sendAsync(HttpRequest.newBuilder(f.uri("/import/step?progress=" + id)).header("Content-Type", "model/step")
                .timeout(Duration.ofSeconds(120)).POST(HttpRequest.BodyPublishers.ofByteArray(StepSamples.bytes(sample))).build(),
                HttpResponse.BodyHandlers.ofString());
    }

    private static JsonNode progress(String id) throws Exception {
        HttpResponse<String> r = f.get("/import/step/progress?id=" + id, "application/json");
        assertEquals(200, r.statusCode(), r.body());
        assertEquals("application/json", r.headers().firstValue("Content-Type").orElse(""));
        assertEquals("no-store", r.headers().firstValue("Cache-Control").orElse(""));
        return JSON.readTree(r.body());
    }

    /** Every state the endpoint gave while the POST ran (in a tight loop), then the one after it answered. */
    private static List<JsonNode> follow(String id, CompletableFuture<HttpResponse<String>> post) throws Exception {
        List<JsonNode> states = new ArrayList<>();
        while (!post.isDone()) {
            states.add(progress(id));
            Thread.sleep(5);
        }
        assertEquals(200, post.get().statusCode(), post.get().body());
        states.add(progress(id));
        return states;
    }

    @Test
    void pollingARealConversionGivesItsStagesInOrderWithGrowingCountsAndEndsDone() throws Exception {
        String id = newId();
        // 26 parts, 160 faces (the benchmark's as1-tu-203-like file)
        List<JsonNode> states = follow(id, importStep("bench-bsplines-160.step", id));
        JsonNode previous = null;
        for (JsonNode s : states) {
            String stage = s.path("stage").asText();
            assertTrue(STAGES.contains(stage), s.toString());
            assertFalse(s.path("queued").asBoolean(true), s.toString());
            if (s.has("total")) {
                long done = s.get("done").asLong(), total = s.get("total").asLong();
                assertTrue(WORKER_STAGES.contains(stage), s.toString());
                assertTrue(0 <= done && done <= total && total > 0, s.toString());
                assertEquals((double) done / total, s.get("fraction").asDouble(), 1e-9, s.toString());
                assertTrue(1 <= s.get("part").asInt() && s.get("part").asInt() <= s.get("parts").asInt(), s.toString());
                assertEquals(26, s.get("parts").asInt(), s.toString());
            }
            if (previous != null) {
                String before = previous.path("stage").asText();
                assertTrue(STAGES.indexOf(before) <= STAGES.indexOf(stage), before + " then " + stage);
                if (before.equals(stage) && s.has("done")) {
                    assertTrue(previous.get("done").asLong() <= s.get("done").asLong(), previous + " then " + s);
                    assertTrue(previous.get("part").asInt() <= s.get("part").asInt(), previous + " then " + s);
                    assertEquals(previous.get("total"), s.get("total"), previous + " then " + s);
                }
                if (previous.has("seconds")) assertTrue(previous.get("seconds").asDouble() <= s.get("seconds").asDouble());
            }
            previous = s;
        }
        assertTrue(states.stream().anyMatch(s -> WORKER_STAGES.contains(s.path("stage").asText())),
                "the converter's own stages are seen while it converts: " + states);
        assertTrue(states.stream().anyMatch(s -> s.path("stage").asText().equals("writing") && s.has("total")),
                "the writing of faces is counted: " + states);
        JsonNode last = states.get(states.size() - 1);
        assertEquals("done", last.get("stage").asText());
        assertFalse(last.has("total"));
        assertTrue(last.get("seconds").asDouble() > 0);
    }

    @Test
    void aFileThatArrivesWhileTheWorkerConvertsAnotherIsQueuedAndTheRunningIdCannotBeTakenOver() throws Exception {
        String first = newId(), second = newId();
        CompletableFuture<HttpResponse<String>> big = importStep("bench-bsplines-160.step", first);
        while (!WORKER_STAGES.contains(progress(first).path("stage").asText()) && !big.isDone()) Thread.sleep(5);
        HttpResponse<String> taken = f.send(HttpRequest.newBuilder(f.uri("/import/step?progress=" + first))
                .header("Content-Type", "model/step").POST(HttpRequest.BodyPublishers.ofByteArray(StepSamples.bytes("block.step"))));
        assertEquals(409, taken.statusCode(), taken.body());
        List<JsonNode> states = follow(second, importStep("block.step", second));
        assertEquals(200, big.get().statusCode());
        assertTrue(states.stream().anyMatch(s -> s.path("stage").asText().equals("queued") && s.path("queued").asBoolean()),
                "the second file waits its turn: " + states);
        assertEquals("done", states.get(states.size() - 1).get("stage").asText());
        assertEquals("done", progress(first).get("stage").asText(), "the refused take-over left the first conversion alone");
    }

    @Test
    void anIdTheServerHoldsNothingUnderIsWaitingAndMalformedIdsAreRefused() throws Exception {
        assertEquals(JSON.readTree("{\"stage\": \"waiting\", \"queued\": false}"), progress(newId()));
        for (String bad : List.of("", "short", "a".repeat(65), "has%20space", "semi%3Bcolon", "%C3%BCmlaut-id", "..%2F..%2Fetc")) {
            HttpResponse<String> r = f.get("/import/step/progress?id=" + bad, "application/json");
            assertEquals(400, r.statusCode(), bad + ": " + r.body());
            assertTrue(r.body().contains("8 to 64 characters"), r.body());
        }
        assertEquals(400, f.get("/import/step/progress", "application/json").statusCode());
        HttpResponse<String> post = f.send(HttpRequest.newBuilder(f.uri("/import/step/progress?id=" + newId()))
                .POST(HttpRequest.BodyPublishers.ofString("")));
        assertEquals(405, post.statusCode());
        // a conversion named with a malformed id is refused before anything is converted
        HttpResponse<String> named = f.send(HttpRequest.newBuilder(f.uri("/import/step?progress=no"))
                .header("Content-Type", "model/step").POST(HttpRequest.BodyPublishers.ofByteArray(StepSamples.bytes("block.step"))));
        assertEquals(400, named.statusCode(), named.body());
        assertTrue(named.body().contains("parameter 'progress'"), named.body());
    }

    @Test
    void aRefusedFileEndsFailedAndTheServerRemembersAtMostAHundredConversions() throws Exception {
        List<String> ids = new ArrayList<>();
        for (int k = 0; k <= ConversionProgress.MAX_ENTRIES; k++) {
            String id = newId();
            ids.add(id);
            HttpResponse<String> r = f.send(HttpRequest.newBuilder(f.uri("/import/step?progress=" + id))
                    .header("Content-Type", "model/step").POST(HttpRequest.BodyPublishers.noBody()));
            assertEquals(400, r.statusCode(), r.body());
        }
        // the first made room for the 101st; the others end "failed", with nothing of the request in them
        assertEquals("waiting", progress(ids.get(0)).get("stage").asText());
        for (String id : ids.subList(1, ids.size())) {
            JsonNode s = progress(id);
            assertEquals("failed", s.get("stage").asText(), s.toString());
            assertEquals(List.of("stage", "seconds", "queued"), iterable(s.fieldNames()));
        }
    }

    @Test
    void theProgressIsReadableByTheGuisOriginOnlyAndNotForAForeignHost() throws Exception {
        String path = "/import/step/progress?id=" + newId();
        HttpResponse<String> gui = f.send(HttpRequest.newBuilder(f.uri(path)).header("Origin", GUI).GET());
        assertEquals(GUI, gui.headers().firstValue("Access-Control-Allow-Origin").orElse(""));
        HttpResponse<String> foreign = f.send(HttpRequest.newBuilder(f.uri(path)).header("Origin", "http://evil.example").GET());
        assertEquals(200, foreign.statusCode());
        assertTrue(foreign.headers().firstValue("Access-Control-Allow-Origin").isEmpty(), "a foreign page cannot read it");
        assertTrue(rawGet(path, "evil.example").startsWith("HTTP/1.1 403"), "DNS rebinding is refused here as everywhere");
    }

    /** A GET over a plain socket: Java's HTTP client does not let a caller set the Host header. */
    private static String rawGet(String path, String host) throws Exception {
        try (Socket s = new Socket(InetAddress.getLoopbackAddress(), f.server.port())) {
            s.setSoTimeout(30_000);
            OutputStream out = s.getOutputStream();
            out.write(("GET " + path + " HTTP/1.1\r\nHost: " + host + "\r\nConnection: close\r\n\r\n").getBytes(StandardCharsets.US_ASCII));
            out.flush();
            return new String(s.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    private static List<String> iterable(java.util.Iterator<String> it) {
        List<String> out = new ArrayList<>();
        it.forEachRemaining(out::add);
        return out;
    }
}
