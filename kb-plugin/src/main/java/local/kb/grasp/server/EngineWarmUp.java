package local.kb.grasp.server;

import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.logging.Level;
import java.util.logging.Logger;
import java.util.stream.Stream;

import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.sail.inferencer.fc.SchemaCachingRDFSInferencer;
import org.eclipse.rdf4j.sail.nativerdf.NativeStore;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.parts.Solids;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * Runs the annotation, matching and drawing queries on three generated prisms in a throw-away
 * store of the same kind (NativeStore + RDFS inferencer, in a temporary folder), so that the
 * JVM has compiled the query engine, the store and the plugin functions before an operator's
 * first annotation. Why: in a fresh JVM the first annotation of a 3,000-face part takes about
 * 1 s longer than every later one, just for compilation. The real store is never touched, so
 * the warm-up neither waits for nor blocks any request; it only shares the CPU for a few
 * seconds after start-up.
 */
public final class EngineWarmUp {
    private static final Logger LOG = Logger.getLogger(EngineWarmUp.class.getName());
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String SCHUNK = "http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox";

    private EngineWarmUp() {}

    /** Warms up with the given query files and vocabularies; returns the seconds it took. */
    public static double run(SparqlFiles files, Path ontologiesDir) throws IOException {
        long start = System.nanoTime();
        Path dir = Files.createTempDirectory("kb-warm-up");
        SailRepository repository = new SailRepository(new SchemaCachingRDFSInferencer(new NativeStore(dir.toFile())));
        repository.init();
        try (RepositoryConnection connection = repository.getConnection()) {
            connection.begin();
            try (Stream<Path> walk = Files.walk(ontologiesDir)) {
                // the vocabularies and grippers, not the demo parts
                for (Path p : walk.filter(p -> p.toString().endsWith(".ttl") && !p.startsWith(ontologiesDir.resolve("parts")))
                        .sorted().toList()) {
                    connection.add(p.toFile(), RDFFormat.TURTLE);
                }
            }
            connection.commit();
            Annotator annotator = new Annotator(connection, files);
            for (int i = 0; i < 3; i++) {
                String name = "WarmUpPrism" + i;
                connection.begin();
                connection.add(new StringReader(Solids.regularPrismTurtle(name, 450 + 50 * i, 100, 40)), "", RDFFormat.TURTLE);
                connection.commit();
                annotator.annotate(GRASP + name);
                String values = "(<" + GRASP + name + "> <" + SCHUNK + ">)";
                QueryResults.asList(connection.prepareTupleQuery(SparqlFiles.appendValues(
                        files.read("planning/matches.rq"), "(?object ?gripper)", List.of(values))).evaluate());
                QueryResults.asList(connection.prepareTupleQuery(SparqlFiles.appendValues(
                        files.read("brep/triangles.rq"), "?object", List.of("<" + GRASP + name + ">"))).evaluate());
            }
        } finally {
            repository.shutDown();
            deleteRecursively(dir);
        }
        return (System.nanoTime() - start) / 1e9;
    }

    /** {@link #run} in a background thread of low priority; failures are only logged. */
    static void inBackground(Path ontologiesDir) {
        Thread thread = new Thread(() -> {
            try {
                double seconds = run(SparqlFiles.ofProject(), ontologiesDir);
                LOG.info(String.format("query engine warmed up in %.1f s", seconds));
            } catch (IOException | RuntimeException e) {
                LOG.log(Level.INFO, "query engine warm-up skipped: " + e.getMessage(), e);
            }
        }, "kb-warm-up");
        thread.setDaemon(true);
        thread.setPriority(Thread.MIN_PRIORITY);
        thread.start();
    }

    private static void deleteRecursively(Path dir) throws IOException {
        try (Stream<Path> walk = Files.walk(dir)) {
            for (Path p : walk.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }
}
