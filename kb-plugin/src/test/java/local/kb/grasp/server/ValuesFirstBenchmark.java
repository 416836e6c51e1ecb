package local.kb.grasp.server;

import local.kb.grasp.parts.Solids;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.sail.lmdb.LmdbStore;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * What writing a transaction's values ahead costs ({@link ValuesFirstSail}): the 3,000-face prism (306,000
 * statements) added in one transaction into a fresh store as the server opens it, against the same store
 * without ValuesFirstSail, interleaved, medians after one warm-up round each. The ADD includes noting the
 * values, the COMMIT their own commit before the statements'.
 * <pre>
 * cd kb-plugin && mvn -q -B -DskipTests test-compile dependency:build-classpath -Dmdep.outputFile=target/classpath.txt -Dmdep.includeScope=test
 * java -XX:+UseParallelGC -cp target/test-classes:target/classes:$(cat target/classpath.txt) local.kb.grasp.server.ValuesFirstBenchmark
 * </pre>
 */
public final class ValuesFirstBenchmark {
    private static final int ROUNDS = 7;

    public static void main(String[] args) throws Exception {
        byte[] prism = Solids.regularPrismTurtle("RegularPrism3000", 3000, 500, 100).getBytes(StandardCharsets.UTF_8);
        List<double[]> ahead = new ArrayList<>();
        List<double[]> asRdf4jWrites = new ArrayList<>();
        for (int i = 0; i <= ROUNDS; i++) {
            double[] a = upload(prism, true);
            double[] b = upload(prism, false);
            if (i > 0) {
                ahead.add(a);
                asRdf4jWrites.add(b);
            }
        }
        System.out.printf(Locale.ROOT, "3,000-face prism (%,d bytes of Turtle), one transaction into a fresh store, medians of %d:%n",
                prism.length, ROUNDS);
        print("values written ahead (as shipped)", ahead, null);
        print("as RDF4J writes it (baseline)    ", asRdf4jWrites, null);
        print("ratio                            ", ahead, asRdf4jWrites);
    }

    /** @return seconds of the ADD and of the COMMIT */
    private static double[] upload(byte[] turtle, boolean valuesFirst) throws Exception {
        Path dir = Files.createTempDirectory("kb-values-first-bench");
        SailRepository repository;
        if (valuesFirst) {
            repository = KnowledgeBaseStore.open(dir);
        } else {
            LmdbStore lmdb = KnowledgeBaseStore.lmdb(dir);
            repository = new SailRepository(new WellTypedSail(lmdb));
            repository.init();
            LmdbInternals.of(lmdb).writeCommitsOnOneThread();
        }
        try (RepositoryConnection conn = repository.getConnection()) {
            long t0 = System.nanoTime();
            conn.begin();
            conn.add(new ByteArrayInputStream(turtle), "http://example.org/", RDFFormat.TURTLE,
                    SimpleValueFactory.getInstance().createIRI("urn:kb:upload:bench"));
            long t1 = System.nanoTime();
            conn.commit();
            long t2 = System.nanoTime();
            return new double[]{(t1 - t0) / 1e9, (t2 - t1) / 1e9};
        } finally {
            repository.shutDown();
            try (Stream<Path> files = Files.walk(dir)) {
                files.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
            }
        }
    }

    private static void print(String label, List<double[]> runs, List<double[]> baseline) {
        double add = median(runs, 0);
        double commit = median(runs, 1);
        if (baseline == null) {
            System.out.printf(Locale.ROOT, "  %s ADD %.2f s, COMMIT %.2f s, both %.2f s%n", label, add, commit, add + commit);
        } else {
            System.out.printf(Locale.ROOT, "  %s ADD %.2fx, COMMIT %.2fx, both %.2fx%n", label, add / median(baseline, 0),
                    commit / median(baseline, 1), (add + commit) / (median(baseline, 0) + median(baseline, 1)));
        }
    }

    private static double median(List<double[]> runs, int column) {
        double[] v = runs.stream().mapToDouble(r -> r[column]).sorted().toArray();
        return v[v.length / 2];
    }
}
