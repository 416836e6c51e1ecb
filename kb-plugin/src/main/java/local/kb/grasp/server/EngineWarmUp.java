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

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.parts.Brep;
import local.kb.grasp.planning.GraspPlanner;
import local.kb.grasp.parts.OntoBrepWriter;
import local.kb.grasp.parts.Solids;
import local.kb.grasp.parts.Vec3;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * Runs the annotation, matching, drawing and planning queries on generated prisms and on a fan of
 * nearly antiparallel faces ({@link #antiparallelFan}) in a throw-away store of the same kind
 * (the LMDB store of {@link KnowledgeBaseStore}, in a temporary folder), so that the JVM has compiled the
 * query engine, the store and the plugin functions before an operator's first annotation.
 * Why: in a fresh JVM the first annotation of a 3,000-face part takes 1-2 s longer than every
 * later one, just for compilation. Annotations are repeated as rehearsals
 * ({@link Annotator#rehearse}, rolled back) because the JIT compiles a method fully only after
 * thousands of calls, and a rollback leaves the part ready for the next run without deleting
 * its conditions again. The real store is never
 * touched, so the warm-up neither waits for nor blocks any request; it only shares the CPU
 * for about ten seconds after start-up.
 */
public final class EngineWarmUp {
    private static final Logger LOG = Logger.getLogger(EngineWarmUp.class.getName());
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String SCHUNK = "http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox";
    /** 120 per side: 14,400 candidate pairs, about half a 3,000-sided prism's pair work. */
    static final int FAN_FACES_PER_SIDE = 120;
    /**
     * How often each part is annotated and rolled back before its real annotation. HotSpot
     * compiles a method with its optimising compiler after roughly 10,000-15,000 calls (more
     * while its queue is busy); a 3,000-sided prism calls the per-edge and per-pair methods
     * about that often, so the warm-up runs them two to three times as often.
     */
    private static final int PRISM_REHEARSALS = 2;
    private static final int FAN_REHEARSALS = 5;
    private static final int PLAN_REPETITIONS = 3;

    private EngineWarmUp() {}

    /** Warms up with the given query files and vocabularies; returns the seconds it took. */
    public static double run(SparqlFiles files, Path ontologiesDir) throws IOException {
        long start = System.nanoTime();
        Path dir = Files.createTempDirectory("kb-warm-up");
        SailRepository repository = KnowledgeBaseStore.open(dir);
        try (RepositoryConnection connection = repository.getConnection()) {
            loadVocabularies(connection, ontologiesDir);
            Annotator annotator = new Annotator(connection, files);
            for (int i = 0; i < 3; i++) {
                // the upload, annotation, matching and drawing paths, caps with many corners included
                String name = "WarmUpPrism" + i;
                load(connection, Solids.regularPrismTurtle(name, 450 + 50 * i, 100, 40));
                for (int r = 0; r < PRISM_REHEARSALS; r++) {
                    annotator.rehearse(GRASP + name);
                }
                annotator.annotate(GRASP + name);
                String values = "(<" + GRASP + name + "> <" + SCHUNK + ">)";
                QueryResults.asList(connection.prepareTupleQuery(SparqlFiles.appendValues(
                        files.read("planning/matches.rq"), "(?object ?gripper)", List.of(values))).evaluate());
                QueryResults.asList(connection.prepareTupleQuery(SparqlFiles.appendValues(
                        files.read("brep/triangles.rq"), "?object", List.of("<" + GRASP + name + ">"))).evaluate());
            }
            // The pose planner (plan.ru: sampling, collision checks, scoring) on a small block: the
            // first plan in a fresh JVM is two to three times slower than later ones
            String block = "WarmUpBlock";
            load(connection, Solids.regularPrismTurtle(block, 4, 40, 30));
            annotator.annotate(GRASP + block);
            for (int r = 0; r < PLAN_REPETITIONS; r++) {
                connection.prepareUpdate(GraspPlanner.planUpdate(files, GRASP + block, SCHUNK)).execute();
            }
            // The pair search runs per candidate pair, and a prism of 500 sides has only ~1,000 of
            // them (a 3,000-sided one has 25,501): without this part the pair path stays in the
            // JIT's lower tiers and the first large part pays for its compilation (~1 s).
            String fan = "WarmUpFan";
            load(connection, OntoBrepWriter.partDocument(fan, fan, Solids.stem(fan), antiparallelFan(FAN_FACES_PER_SIDE)));
            for (int r = 0; r < FAN_REHEARSALS; r++) {
                annotator.rehearse(GRASP + fan);
            }
            annotator.annotate(GRASP + fan);
        } finally {
            repository.shutDown();
            deleteRecursively(dir);
        }
        return (System.nanoTime() - start) / 1e9;
    }

    /**
     * Squares of 10 mm, {@code perSide} facing +x and {@code perSide} facing -x, their normals
     * tilted about z by -0.4 to +0.4 degrees: every +x face is antiparallel to every -x face
     * within the 1 degree of the pair search ({@code perSide}² candidate pairs, each needing an
     * overlap computation), but only faces at the same height overlap ({@code perSide}
     * conditions, few statements to insert). Not a solid, and it need not be: the annotation
     * looks at faces only.
     */
    static Brep antiparallelFan(int perSide) {
        Brep brep = new Brep();
        for (int side = 0; side < 2; side++) {
            for (int i = 0; i < perSide; i++) {
                double tilt = Math.toRadians(-0.4 + 0.8 * i / (perSide - 1));
                Vec3 n = new Vec3(Math.cos(tilt), Math.sin(tilt), 0);
                if (side == 1) {
                    n = n.neg();
                }
                Vec3 centre = new Vec3(side == 0 ? 50 : -50, 0, 20 * i);
                Vec3 u = Vec3.Z.cross(n).normalize();
                Vec3 v = n.cross(u); // (u, v, n) right-handed: the corners run counter-clockwise about n
                brep.polygonFace(n, false,
                        centre.add(u.scale(-5)).add(v.scale(-5)), centre.add(u.scale(5)).add(v.scale(-5)),
                        centre.add(u.scale(5)).add(v.scale(5)), centre.add(u.scale(-5)).add(v.scale(5)));
            }
        }
        return brep;
    }

    /** The vocabularies, grippers and workcell of {@code ontologiesDir}, not the demo parts, in one transaction. */
    static void loadVocabularies(RepositoryConnection connection, Path ontologiesDir) throws IOException {
        connection.begin();
        try (Stream<Path> walk = Files.walk(ontologiesDir)) {
            for (Path p : walk.filter(p -> p.toString().endsWith(".ttl") && !p.startsWith(ontologiesDir.resolve("parts")))
                    .sorted().toList()) {
                connection.add(p.toFile(), RDFFormat.TURTLE);
            }
        }
        connection.commit();
    }

    private static void load(RepositoryConnection connection, String turtle) throws IOException {
        connection.begin();
        connection.add(new StringReader(turtle), "", RDFFormat.TURTLE);
        connection.commit();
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
