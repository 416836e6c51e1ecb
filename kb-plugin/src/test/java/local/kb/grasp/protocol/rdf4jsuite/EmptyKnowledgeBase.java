package local.kb.grasp.protocol.rdf4jsuite;

import local.kb.grasp.server.KnowledgeBaseServer;
import local.kb.grasp.server.StoreConfig;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;

/**
 * The embedded server as RDF4J's own suites see their server: an empty repository {@code kb} (empty
 * DATA_DIR, no ontologies) on a loopback port, started once for all the suite classes of a test run (each
 * test empties the repository itself) and stopped when the JVM ends.
 */
final class EmptyKnowledgeBase {
    private static KnowledgeBaseServer server;

    private EmptyKnowledgeBase() {
    }

    /** e.g. {@code http://127.0.0.1:41234/repositories/kb} */
    static synchronized String repositoryUrl() {
        if (server == null) {
            try {
                Path root = Files.createTempDirectory("kb-rdf4j-suite");
                Path ontologies = Files.createDirectories(root.resolve("no-ontologies"));
                server = KnowledgeBaseServer.start(StoreConfig.forTests(root.resolve("data"), ontologies));
                Runtime.getRuntime().addShutdownHook(new Thread(() -> {
                    server.close();
                    delete(root);
                }, "kb-rdf4j-suite-stop"));
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return server.baseUri().resolve("repositories/" + StoreConfig.REPOSITORY_ID).toString();
    }

    private static void delete(Path root) {
        try (Stream<Path> s = Files.walk(root)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException ignored) {
            // a temporary folder
        }
    }
}
