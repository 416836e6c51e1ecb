package local.kb.grasp.server;

import local.kb.grasp.parts.Solids;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.sail.Sail;
import org.eclipse.rdf4j.sail.memory.MemoryStore;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
import java.util.stream.Stream;

/**
 * What the upload checks cost: a document added in one transaction as before (RDF4J's {@code conn.add}, no
 * datatype verification, unwrapped store) against the checked path ({@link RdfDocuments#add}: strict decoding,
 * located parsers, datatype verification, into a {@link WellTypedSail}), interleaved, medians after 3 rounds of
 * warm-up, on a memory store (the parse alone, so the largest share) and on the server's stack. Besides the
 * wall-clock time, the CPU time of the uploading thread: on a machine shared with other builds it is the steadier
 * figure (the store's own background threads are not in it).
 * <pre>
 * cd kb-plugin && mvn -q -B -DskipTests test-compile dependency:build-classpath -Dmdep.outputFile=target/classpath.txt -Dmdep.includeScope=test
 * java -cp target/test-classes:target/classes:$(cat target/classpath.txt) local.kb.grasp.server.UploadCheckBenchmark
 * </pre>
 */
public final class UploadCheckBenchmark {
    private static final int WARM_UP = 3;
    private static final java.lang.management.ThreadMXBean THREADS = java.lang.management.ManagementFactory.getThreadMXBean();
    private static final List<Path> TEMP = new ArrayList<>();

    public static void main(String[] args) throws Exception {
        Path root = Path.of(System.getProperty("project.root", "..")).toAbsolutePath().normalize();
        Path largest;
        try (Stream<Path> parts = Files.list(root.resolve("ontologies").resolve("parts"))) {
            largest = parts.filter(p -> p.toString().endsWith(".ttl")).max(Comparator.comparingLong(UploadCheckBenchmark::size)).orElseThrow();
        }
        List<Object[]> documents = List.of(
                new Object[]{"demo part " + largest.getFileName(), Files.readAllBytes(largest)},
                new Object[]{"3,000-face prism", Solids.regularPrismTurtle("RegularPrism3000", 3000, 500, 100).getBytes(StandardCharsets.UTF_8)});
        for (Object[] d : documents) {
            byte[] body = (byte[]) d[1];
            System.out.printf(Locale.ROOT, "%s (%,d bytes)%n", d[0], body.length);
            int rounds = body.length < 1_000_000 ? 31 : 11;
            compare("  memory store          ", body, rounds, MemoryStore::new);
            compare("  LMDB (the server's)   ", body, rounds, () -> {
                try {
                    Path dir = Files.createTempDirectory("kb-upload-bench");
                    TEMP.add(dir);
                    return KnowledgeBaseStore.lmdb(dir);
                } catch (java.io.IOException e) {
                    throw new java.io.UncheckedIOException(e);
                }
            });
        }
        for (Path dir : TEMP) {
            try (Stream<Path> files = Files.walk(dir)) {
                files.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
            }
        }
    }

    private static void compare(String label, byte[] body, int rounds, Supplier<Sail> store) throws Exception {
        SailRepository plain = new SailRepository(store.get());
        SailRepository checked = new SailRepository(new WellTypedSail(store.get()));
        plain.init();
        checked.init();
        List<double[]> before = new ArrayList<>();
        List<double[]> after = new ArrayList<>();
        try {
            for (int i = 0; i < WARM_UP + rounds; i++) {
                double[] a = time(plain, conn -> conn.add(new ByteArrayInputStream(body), "http://example.org/", RDFFormat.TURTLE));
                double[] b = time(checked, conn -> RdfDocuments.add(conn, body, StandardCharsets.UTF_8, RDFFormat.TURTLE, "http://example.org/"));
                if (i >= WARM_UP) {
                    before.add(a);
                    after.add(b);
                }
            }
        } finally {
            plain.shutDown();
            checked.shutDown();
        }
        for (int k = 0; k < 2; k++) {
            int col = k;
            double m0 = median(before.stream().map(t -> t[col]).toList());
            double m1 = median(after.stream().map(t -> t[col]).toList());
            System.out.printf(Locale.ROOT, "%s %s unchecked %7.1f ms, checked %7.1f ms, ratio %.2f (median of %d)%n",
                    label, k == 0 ? "wall" : "cpu ", m0, m1, m1 / m0, rounds);
        }
    }

    interface Upload {
        void into(RepositoryConnection conn) throws Exception;
    }

    /** One upload into an emptied store, in one transaction as the server runs it; {wall, cpu} milliseconds. */
    private static double[] time(SailRepository repository, Upload upload) throws Exception {
        try (RepositoryConnection conn = repository.getConnection()) {
            conn.begin();
            conn.clear();
            conn.commit();
            System.gc();
            long t0 = System.nanoTime();
            long c0 = THREADS.getCurrentThreadCpuTime();
            conn.begin();
            upload.into(conn);
            conn.commit();
            return new double[]{(System.nanoTime() - t0) / 1e6, (THREADS.getCurrentThreadCpuTime() - c0) / 1e6};
        }
    }

    private static double median(List<Double> values) {
        double[] v = values.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return v.length % 2 == 1 ? v[v.length / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
    }

    private static long size(Path p) {
        try {
            return Files.size(p);
        } catch (java.io.IOException e) {
            return 0;
        }
    }

    private UploadCheckBenchmark() {
    }
}
