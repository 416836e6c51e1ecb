package local.kb.grasp.server;

import java.io.IOException;
import java.net.URI;
import java.net.URLEncoder;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Comparator;
import java.util.stream.Stream;

/**
 * A real server on a loopback ephemeral port over a temporary DATA_DIR, with a small ONTOLOGIES_DIR of
 * two Turtle files (5 triples in all), and an HTTP client to talk to it.
 */
final class ServerFixture implements AutoCloseable {
    static final String EX = "http://example.org/test#";
    /** Number of explicit triples in the two ontology files below. */
    static final int ONTOLOGY_TRIPLES = 5;

    final Path root;
    final Path dataDir;
    final Path ontologiesDir;
    final HttpClient http = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();
    StoreConfig config;
    KnowledgeBaseServer server;

    ServerFixture() throws IOException {
        this(c -> c);
    }

    ServerFixture(java.util.function.UnaryOperator<StoreConfig> tweak) throws IOException {
        root = Files.createTempDirectory("kb-server-test");
        dataDir = root.resolve("data");
        ontologiesDir = root.resolve("ontologies");
        Files.createDirectories(ontologiesDir.resolve("sub"));
        Files.writeString(ontologiesDir.resolve("a-classes.ttl"), """
                @prefix ex: <http://example.org/test#> .
                @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
                ex:Gripper rdfs:subClassOf ex:Device .
                ex:Device rdfs:label "Device" .
                """);
        Files.writeString(ontologiesDir.resolve("sub").resolve("b-individuals.ttl"), """
                @prefix ex: <http://example.org/test#> .
                ex:g1 a ex:Gripper ; ex:fingers 2 .
                ex:g2 a ex:Gripper .
                """);
        Files.writeString(ontologiesDir.resolve("README.md"), "not RDF, must be ignored\n");
        config = tweak.apply(StoreConfig.forTests(dataDir, ontologiesDir));
        start();
    }

    void start() throws IOException {
        server = KnowledgeBaseServer.start(config);
    }

    void restart() throws IOException {
        server.close();
        start();
    }

    URI uri(String pathAndQuery) {
        return server.baseUri().resolve(pathAndQuery);
    }

    static String enc(String s) {
        return URLEncoder.encode(s, StandardCharsets.UTF_8);
    }

    HttpResponse<String> send(HttpRequest.Builder b) throws IOException, InterruptedException {
        return http.send(b.timeout(Duration.ofSeconds(60)).build(), HttpResponse.BodyHandlers.ofString());
    }

    HttpResponse<byte[]> sendForBytes(HttpRequest.Builder b) throws IOException, InterruptedException {
        return http.send(b.timeout(Duration.ofSeconds(60)).build(), HttpResponse.BodyHandlers.ofByteArray());
    }

    HttpResponse<String> get(String path, String accept) throws IOException, InterruptedException {
        HttpRequest.Builder b = HttpRequest.newBuilder(uri(path)).GET();
        if (accept != null) b.header("Accept", accept);
        return send(b);
    }

    HttpResponse<String> query(String sparql, String accept) throws IOException, InterruptedException {
        return get("/repositories/kb?query=" + enc(sparql), accept);
    }

    HttpResponse<String> post(String path, String contentType, String body, String accept)
            throws IOException, InterruptedException {
        HttpRequest.Builder b = HttpRequest.newBuilder(uri(path)).header("Content-Type", contentType)
                .POST(HttpRequest.BodyPublishers.ofString(body));
        if (accept != null) b.header("Accept", accept);
        return send(b);
    }

    HttpResponse<String> update(String sparqlUpdate) throws IOException, InterruptedException {
        return post("/repositories/kb/statements", "application/sparql-update", sparqlUpdate, "application/json");
    }

    HttpResponse<String> upload(String contentType, String body) throws IOException, InterruptedException {
        return post("/repositories/kb/statements", contentType, body, "application/json");
    }

    /** Upload with query parameters, e.g. {@code context=<urn:g>} (encoded). */
    HttpResponse<String> upload(String contentType, String body, String params) throws IOException, InterruptedException {
        return post("/repositories/kb/statements?" + params, contentType, body, "application/json");
    }

    long size() throws IOException, InterruptedException {
        HttpResponse<String> r = get("/repositories/kb/size", null);
        if (r.statusCode() != 200) throw new AssertionError("size: " + r.statusCode() + " " + r.body());
        return Long.parseLong(r.body().trim());
    }

    @Override
    public void close() throws IOException {
        if (server != null) server.close();
        try (Stream<Path> s = Files.walk(root)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        }
    }
}
