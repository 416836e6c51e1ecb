package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.io.StringReader;
import java.net.ServerSocket;
import java.net.URI;
import java.net.URLEncoder;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.security.MessageDigest;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.eclipse.rdf4j.model.Statement;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.Rio;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.rio.ParserConfig;
import org.eclipse.rdf4j.rio.helpers.BasicParserSettings;
import org.eclipse.rdf4j.rio.helpers.NTriplesUtil;
import org.eclipse.rdf4j.rio.helpers.ParseErrorLogger;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import local.kb.grasp.parts.Solids;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * The store survives {@code kill -9}: the shipped server
 * ({@code target/kb-server.jar}, its own JVM) is killed at random moments of the GUI's upload, an
 * annotation, a noGrasp change and a part delete, 20 times in all. Every restart opens, and the
 * store then equals the state before or after one of the operation's requests (every statement of
 * every graph, compared as sorted N-Quads), with no temporary upload graph left behind. The states
 * a request may leave come from a reference run of the same requests without a kill. Every second
 * kill falls in the last quarter of a request, where its commit writes the store; the exact moment
 * between LMDB's two writes of a commit is {@code KnowledgeBaseStoreTest}'s.
 */
class CrashRecoveryIT {
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String PART = "CrashPrism";
    private static final int KILLS_PER_OPERATION = 5;
    private static final SparqlFiles FILES = SparqlFiles.ofProject();
    private static final Path ROOT = FILES.root().getParent();
    private static final HttpClient HTTP = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();

    @TempDir
    Path tmp;

    /** One HTTP request of an operation: query (read-only) or update/upload. */
    record Step(String what, String path, String contentType, String body) {
    }

    @Test
    void everyKillLeavesTheStateBeforeOrAfterARequest() throws Exception {
        Path jar = ROOT.resolve("kb-plugin").resolve("target").resolve("kb-server.jar");
        assertTrue(Files.isRegularFile(jar), "build the server jar first (mvn package): " + jar);
        String object = GRASP + PART;
        String prism = Solids.regularPrismTurtle(PART, 200, 200, 50);
        String face = "http://kb.local/rest/kb/cad/" + Solids.stem(PART) + ".owl#Face";

        List<Step> upload = List.of(
                new Step("upload into a temporary graph", "repositories/kb/statements?context="
                        + enc("<urn:upload:crash-test>"), "text/turtle", prism),
                new Step("check the upload", "repositories/kb", "application/x-www-form-urlencoded",
                        "query=" + enc(SparqlFiles.appendValues(FILES.read("parts/uploaded-objects.rq"), "?graph", List.of("<urn:upload:crash-test>")))),
                new Step("accept the upload", "repositories/kb/statements", "application/sparql-update",
                        SparqlFiles.replaceIri(FILES.read("parts/accept-upload.ru"), "urn:upload:the-upload", "urn:upload:crash-test")));
        List<Step> annotation = new ArrayList<>();
        for (String file : FILES.annotationUpdates()) {
            annotation.add(new Step(file, "repositories/kb/statements", "application/sparql-update",
                    SparqlFiles.restrict(FILES.read(file), "object", List.of(object))));
        }
        List<String> flags = new ArrayList<>();
        for (int f = 1; f <= 202; f++) {
            flags.add("(<" + face + f + "> " + (f % 2 == 0) + ")");
        }
        List<Step> noGrasp = List.of(new Step("flag every second face noGrasp", "repositories/kb/statements",
                "application/sparql-update", SparqlFiles.fillValues(FILES.read("annotation/no-grasp.ru"), "(?face ?noGrasp)", flags)));
        List<Step> delete = List.of(new Step("delete the part", "repositories/kb/statements", "application/sparql-update",
                SparqlFiles.fillValues(FILES.read("parts/delete.ru"), "?object", List.of("<" + object + ">"))));

        // the starting store of each operation is what the reference run of the one before left
        // the vocabularies, grippers and workcell without the demo parts: a smaller store to compare
        Path vocabularies = tmp.resolve("vocabularies");
        try (Stream<Path> walk = Files.walk(ROOT.resolve("ontologies"))) {
            for (Path p : walk.filter(p -> p.toString().endsWith(".ttl") && !p.getParent().endsWith("parts")).toList()) {
                Path target = vocabularies.resolve(ROOT.resolve("ontologies").relativize(p).toString());
                Files.createDirectories(target.getParent());
                Files.copy(p, target);
            }
        }
        Path empty = tmp.resolve("base-ontologies");
        try (Server s = Server.start(jar, empty, vocabularies)) {
            // first start: loads ontologies/
        }
        Random random = new Random(20261215L);
        Path base = empty;
        int kills = 0;
        for (List<Step> operation : List.of(upload, annotation, noGrasp, delete)) {
            Path reference = tmp.resolve("reference-" + kills);
            copy(base, reference);
            List<String> states = new ArrayList<>();
            // the requests' own times, so that the kills fall while they run
            List<Long> starts = new ArrayList<>();
            List<Long> durations = new ArrayList<>();
            long millis = 0;
            try (Server s = Server.start(jar, reference)) {
                states.add(s.fingerprint());
                for (Step step : operation) {
                    long t0 = System.nanoTime();
                    s.send(step);
                    long took = (System.nanoTime() - t0) / 1_000_000;
                    starts.add(millis);
                    durations.add(took);
                    millis += took;
                    states.add(s.fingerprint());
                }
            }
            for (int k = 0; k < KILLS_PER_OPERATION; k++, kills++) {
                Path data = tmp.resolve("kill-" + kills);
                copy(base, data);
                // every second kill in the last quarter of a request, where its commit writes the store
                int step = random.nextInt(operation.size());
                long delay = k % 2 == 0 ? (long) (random.nextDouble() * millis)
                        : starts.get(step) + (long) ((0.75 + 0.25 * random.nextDouble()) * durations.get(step));
                String killedDuring;
                try (Server s = Server.start(jar, data)) {
                    killedDuring = s.killDuring(operation, delay);
                }
                try (Server s = Server.start(jar, data)) {
                    String state = s.fingerprint();
                    int found = states.indexOf(state);
                    if (found < 0) {
                        fail("kill " + (kills + 1) + " after " + delay + " ms (" + killedDuring + "): the store after the restart "
                                + "is none of the states before or after a request (" + s.size() + " statements)");
                    }
                    assertEquals("false", s.ask("ASK { GRAPH ?g { ?s ?p ?o } FILTER STRSTARTS(STR(?g), \"urn:upload:\") }"),
                            "kill " + (kills + 1) + ": a temporary upload graph was left behind");
                    System.out.println("[crash-test] kill " + (kills + 1) + " after " + delay + " ms (" + killedDuring + "): restart opens,"
                            + " state after request " + found + " of " + operation.size());
                }
                deleteRecursively(data);
            }
            base = reference;
        }
        assertEquals(20, kills);
    }

    /** The shipped server in a JVM of its own on a free loopback port. */
    static final class Server implements AutoCloseable {
        private final Process process;
        private final String url;

        private Server(Process process, String url) {
            this.process = process;
            this.url = url;
        }

        static Server start(Path jar, Path dataDir) throws Exception {
            return start(jar, dataDir, ROOT.resolve("ontologies"));
        }

        static Server start(Path jar, Path dataDir, Path ontologies) throws Exception {
            int port;
            try (ServerSocket socket = new ServerSocket(0)) {
                port = socket.getLocalPort();
            }
            ProcessBuilder pb = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-jar", jar.toString());
            pb.directory(ROOT.toFile());
            pb.environment().put("PORT", Integer.toString(port));
            pb.environment().put("HOST", "127.0.0.1");
            pb.environment().put("DATA_DIR", dataDir.toString());
            pb.environment().put("ONTOLOGIES_DIR", ontologies.toString());
            Path noGui = Files.createDirectories(dataDir.resolveSibling("no-gui"));
            pb.environment().put("STATIC_DIR", noGui.toString());
            pb.environment().put("WARM_UP", "off");
            pb.environment().put("STEP_IMPORT", "off"); // no converter worker competing with 40 restarts for the CPU
            pb.redirectErrorStream(true);
            pb.redirectOutput(dataDir.resolveSibling(dataDir.getFileName() + ".log").toFile());
            Process process = pb.start();
            Server server = new Server(process, "http://127.0.0.1:" + port + "/");
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(90);
            while (true) {
                if (!process.isAlive()) {
                    throw new AssertionError("the server did not open its store (exit " + process.exitValue() + "):\n"
                            + Files.readString(dataDir.resolveSibling(dataDir.getFileName() + ".log")));
                }
                try {
                    if (server.get("repositories/kb/size").statusCode() == 200) return server;
                } catch (IOException notYet) {
                    // not listening yet
                }
                if (System.nanoTime() > deadline) throw new AssertionError("the server did not start within 90 s");
                Thread.sleep(100);
            }
        }

        HttpResponse<String> get(String path) throws IOException, InterruptedException {
            return HTTP.send(HttpRequest.newBuilder(URI.create(url + path)).timeout(Duration.ofSeconds(120)).GET().build(),
                    HttpResponse.BodyHandlers.ofString());
        }

        void send(Step step) throws IOException, InterruptedException {
            HttpResponse<String> r = HTTP.send(HttpRequest.newBuilder(URI.create(url + step.path())).timeout(Duration.ofSeconds(120))
                    .header("Content-Type", step.contentType()).POST(HttpRequest.BodyPublishers.ofString(step.body())).build(),
                    HttpResponse.BodyHandlers.ofString());
            assertTrue(r.statusCode() == 200 || r.statusCode() == 204, step.what() + ": " + r.statusCode() + " " + r.body());
        }

        /** Sends the steps in the background and kills the JVM ({@code kill -9}) after {@code delayMillis}. */
        String killDuring(List<Step> steps, long delayMillis) throws Exception {
            String[] current = {"before the first request"};
            Thread client = new Thread(() -> {
                try {
                    for (Step step : steps) {
                        current[0] = step.what();
                        send(step);
                        current[0] = "after " + step.what();
                    }
                } catch (IOException | InterruptedException | AssertionError cut) {
                    // the server died under the request: expected
                }
            });
            client.start();
            Thread.sleep(delayMillis);
            String during = current[0];
            process.destroyForcibly(); // SIGKILL: no shutdown hook, no clean close of the store
            process.waitFor(30, TimeUnit.SECONDS);
            client.join(30_000);
            return during;
        }

        String ask(String query) throws IOException, InterruptedException {
            return HTTP.send(HttpRequest.newBuilder(URI.create(url + "repositories/kb?query=" + enc(query)))
                    .header("Accept", "text/boolean").GET().build(), HttpResponse.BodyHandlers.ofString()).body().trim();
        }

        long size() throws IOException, InterruptedException {
            return Long.parseLong(get("repositories/kb/size").body().trim());
        }

        /** Every statement of every graph, as sorted N-Quads lines, hashed. */
        String fingerprint() throws Exception {
            HttpResponse<String> r = HTTP.send(HttpRequest.newBuilder(URI.create(url + "repositories/kb/statements?infer=false"))
                    .timeout(Duration.ofSeconds(120)).header("Accept", "application/trig").GET().build(), HttpResponse.BodyHandlers.ofString());
            assertEquals(200, r.statusCode(), r.body());
            List<String> lines = new ArrayList<>();
            // the store's own blank-node labels (stable across restarts), not fresh ones per parse
            ParserConfig keepLabels = new ParserConfig().set(BasicParserSettings.PRESERVE_BNODE_IDS, true);
            for (Statement s : Rio.parse(new StringReader(r.body()), "", RDFFormat.TRIG, keepLabels,
                    SimpleValueFactory.getInstance(), new ParseErrorLogger())) {
                lines.add(term(s.getSubject()) + " " + term(s.getPredicate()) + " " + term(s.getObject()) + " " + term(s.getContext()));
            }
            lines.sort(null);
            MessageDigest sha = MessageDigest.getInstance("SHA-256");
            for (String line : lines) sha.update((line + "\n").getBytes(StandardCharsets.UTF_8));
            return lines.size() + ":" + HexFormat.of().formatHex(sha.digest());
        }

        private static String term(Value v) {
            return v == null ? "-" : NTriplesUtil.toNTriplesString(v);
        }

        @Override
        public void close() throws Exception {
            if (process.isAlive()) {
                process.destroy(); // SIGTERM: the server's shutdown hook closes the store
                if (!process.waitFor(30, TimeUnit.SECONDS)) process.destroyForcibly().waitFor();
            }
        }
    }

    private static String enc(String s) {
        return URLEncoder.encode(s, StandardCharsets.UTF_8);
    }

    private static void copy(Path from, Path to) throws IOException {
        try (Stream<Path> walk = Files.walk(from)) {
            for (Path p : walk.toList()) {
                Path target = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) Files.createDirectories(target);
                else Files.copy(p, target, StandardCopyOption.REPLACE_EXISTING);
            }
        }
    }

    private static void deleteRecursively(Path dir) throws IOException {
        if (!Files.exists(dir)) return;
        try (Stream<Path> walk = Files.walk(dir)) {
            for (Path p : walk.sorted(java.util.Comparator.reverseOrder()).toList()) Files.deleteIfExists(p);
        }
    }
}
