package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The import on its own (beside a stock RDF4J Server): the same answers, CORS for the GUI's origin, nothing else served. */
class StepImportServerTest {
    @TempDir
    Path data;

    @Test
    void followsAConversionForTheGuiAcrossOrigins() throws Exception {
        StoreConfig config = StoreConfig.forTests(data, data).withCorsOrigins(Set.of("http://gui.example:4200"));
        HttpClient http = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();
        try (StepImportServer server = StepImportServer.start(config, StepSamples.config())) {
            var progress = server.baseUri().resolve("/import/step/progress?id=gui-conversion-1");
            HttpResponse<String> waiting = http.send(HttpRequest.newBuilder(progress).header("Origin", "http://gui.example:4200").build(),
                    HttpResponse.BodyHandlers.ofString());
            assertEquals(200, waiting.statusCode(), waiting.body());
            assertEquals("{\"stage\":\"waiting\",\"queued\":false}", waiting.body());
            assertEquals("http://gui.example:4200", waiting.headers().firstValue("Access-Control-Allow-Origin").orElse(""));
            HttpResponse<String> preflight = http.send(HttpRequest.newBuilder(progress).method("OPTIONS", HttpRequest.BodyPublishers.noBody())
                    .header("Origin", "http://gui.example:4200").header("Access-Control-Request-Method", "GET").build(),
                    HttpResponse.BodyHandlers.ofString());
            assertEquals("GET, HEAD, OPTIONS", preflight.headers().firstValue("Access-Control-Allow-Methods").orElse(""));

            HttpResponse<String> r = http.send(HttpRequest.newBuilder(server.baseUri().resolve("/import/step?progress=gui-conversion-1"))
                    .header("Content-Type", "model/step").timeout(Duration.ofSeconds(120))
                    .POST(HttpRequest.BodyPublishers.ofByteArray(StepSamples.bytes("shaft.step"))).build(), HttpResponse.BodyHandlers.ofString());
            assertEquals(200, r.statusCode(), r.body());
            HttpResponse<String> done = http.send(HttpRequest.newBuilder(progress).build(), HttpResponse.BodyHandlers.ofString());
            assertTrue(done.body().startsWith("{\"stage\":\"done\",\"seconds\":"), done.body());
        }
    }

    @Test
    void convertsWithCorsForTheGuiAndServesNothingElse() throws Exception {
        StoreConfig config = StoreConfig.forTests(data, data).withCorsOrigins(Set.of("http://gui.example:4200"));
        HttpClient http = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();
        try (StepImportServer server = StepImportServer.start(config, StepSamples.config())) {
            var url = server.baseUri().resolve("/import/step?name=Block");
            HttpResponse<String> preflight = http.send(HttpRequest.newBuilder(url).method("OPTIONS", HttpRequest.BodyPublishers.noBody())
                    .header("Origin", "http://gui.example:4200").header("Access-Control-Request-Method", "POST")
                    .header("Access-Control-Request-Headers", "content-type").build(), HttpResponse.BodyHandlers.ofString());
            assertEquals(204, preflight.statusCode());
            assertEquals("http://gui.example:4200", preflight.headers().firstValue("Access-Control-Allow-Origin").orElse(""));

            HttpResponse<String> r = http.send(HttpRequest.newBuilder(url).header("Content-Type", "model/step")
                    .header("Origin", "http://gui.example:4200").timeout(Duration.ofSeconds(120))
                    .POST(HttpRequest.BodyPublishers.ofByteArray(StepSamples.bytes("block.step"))).build(), HttpResponse.BodyHandlers.ofString());
            assertEquals(200, r.statusCode(), r.body());
            assertTrue(r.body().contains("rdfs:label \"Block\""), r.body().substring(0, 400));
            assertEquals("http://gui.example:4200", r.headers().firstValue("Access-Control-Allow-Origin").orElse(""));
            assertTrue(r.headers().firstValue("Access-Control-Expose-Headers").orElse("").contains("X-Import-Warnings"));

            HttpResponse<String> other = http.send(HttpRequest.newBuilder(server.baseUri().resolve("/repositories/kb")).GET().build(),
                    HttpResponse.BodyHandlers.ofString());
            assertEquals(404, other.statusCode());
            assertTrue(other.body().contains("POST /import/step and GET /import/step/progress only"), other.body());
        }
    }
}
