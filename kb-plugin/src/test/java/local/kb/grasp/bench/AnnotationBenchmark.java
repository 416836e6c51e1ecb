package local.kb.grasp.bench;

import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.parts.Brep;
import local.kb.grasp.parts.OntoBrepWriter;
import local.kb.grasp.parts.Solids;
import local.kb.grasp.parts.Vec3;
import local.kb.grasp.server.EngineWarmUp;
import local.kb.grasp.server.KnowledgeBaseStore;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * The scale targets of the knowledge base (docs/benchmarks.md), measured on the product's
 * store ({@link KnowledgeBaseStore}: LMDB, no inference) with the product's query files, each against
 * a baseline run on the same store in the same run. Prints its figures; asserts nothing
 * about time. Run: {@code npm run bench}.
 */
public final class AnnotationBenchmark {
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String SCHUNK = "http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox";
    private static final String COUNT_PAIR_CONDITIONS = "PREFIX grasp: <" + GRASP + "> SELECT (COUNT(DISTINCT ?c) AS ?n) "
            + "{ { ?c a grasp:TwoParallelPlanarFacesOutwards } UNION { ?c a grasp:TwoParallelPlanarFacesInwards } }";
    /** Conditions and the face/normal relations the annotation asserts: the state before annotating. */
    private static final String DROP_CONDITIONS = "PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> "
            + "PREFIX grasp: <" + GRASP + "> DELETE { ?c ?p ?o } WHERE { ?c a ?k . ?k rdfs:subClassOf grasp:GeometricCondition . ?c ?p ?o } ; "
            + "DELETE { ?a ?r ?b } WHERE { VALUES ?r { grasp:isOppositeDirectionOf grasp:isBackToBackParallelTo grasp:isFrontToFrontParallelTo } ?a ?r ?b }";

    private final SparqlFiles files = SparqlFiles.ofProject();
    private final List<String> report = new ArrayList<>();

    /**
     * No argument: the full benchmark in a fresh JVM; {@code --after-warm-up}: the first
     * annotations after the server's start-up warm-up; {@code --write-prism FILE}: the prism's
     * Turtle only.
     */
    public static void main(String[] args) throws Exception {
        if (args.length == 2 && args[0].equals("--write-prism")) {
            // for scripts/bench.mjs's HTTP step: the same part, uploaded to a running server
            Files.writeString(Path.of(args[1]), Solids.regularPrismTurtle("RegularPrism3000", 3000, 500, 100));
            return;
        }
        new AnnotationBenchmark().run(Arrays.asList(args).contains("--after-warm-up"));
    }

    private void run(boolean afterWarmUp) throws Exception {
        if (afterWarmUp) {
            // what KnowledgeBaseServer.main does right after start-up, in its own throw-away store
            double seconds = EngineWarmUp.run(files, files.root().resolveSibling("ontologies"));
            report.add(String.format(Locale.ROOT, "after the server's start-up warm-up (%.1f s, in the background):", seconds));
        }
        Path dir = Files.createTempDirectory("kb-bench");
        SailRepository repository = KnowledgeBaseStore.open(dir);
        try (RepositoryConnection connection = repository.getConnection()) {
            loadVocabularies(connection);
            if (afterWarmUp) {
                firstAnnotations(connection);
            } else {
                prism(connection);
                facetedPart(connection);
                matching(connection);
            }
        } finally {
            repository.shutDown();
            deleteRecursively(dir);
        }
        System.out.println();
        System.out.println("== summary (LMDB store, no inference, " + Runtime.getRuntime().availableProcessors() + " cores)");
        report.forEach(System.out::println);
    }

    /** 3,000-sided prism: 25,501 antiparallel pairs within 1 degree; ours vs the thesis's pairwise query. */
    private void prism(RepositoryConnection connection) {
        String object = GRASP + "RegularPrism3000";
        load(connection, Solids.regularPrismTurtle("RegularPrism3000", 3000, 500, 100));
        Annotator annotator = new Annotator(connection, files);
        // cold: the first annotation in this store and JVM; warm: again from scratch, as the
        // long-running server does for every further part
        double ours = seconds(() -> annotator.annotate(object));
        long pairs = count(connection, COUNT_PAIR_CONDITIONS);
        double again = seconds(() -> annotator.annotate(object));
        update(connection, DROP_CONDITIONS);
        double warm = seconds(() -> annotator.annotate(object));
        update(connection, DROP_CONDITIONS);
        double thesis = seconds(() -> update(connection, resource("bench/thesis-two-parallel-planar-faces.ru")));
        long thesisPairs = count(connection, COUNT_PAIR_CONDITIONS);
        update(connection, DROP_CONDITIONS);
        report.add(String.format(Locale.ROOT,
                "prism 3000 sides (3002 faces): all annotation updates cold %.2f s, warm %.2f s (%d face-pair conditions, expected 1501; "
                        + "second run %.2f s); thesis pairwise formulation %.2f s (%d pairs): ours is %.1fx (cold) / %.1fx (warm) "
                        + "faster [target <= 3 s and >= 20x]",
                ours, warm, pairs, again, thesis, thesisPairs, thesis / ours, thesis / warm));
        deletePart(connection, object);
    }

    /** The first annotation of each benchmark part, as an operator's first annotations after the server started. */
    private void firstAnnotations(RepositoryConnection connection) {
        String prism = GRASP + "RegularPrism3000";
        load(connection, Solids.regularPrismTurtle("RegularPrism3000", 3000, 500, 100));
        double prismSeconds = seconds(() -> new Annotator(connection, files).annotate(prism));
        long prismPairs = count(connection, COUNT_PAIR_CONDITIONS);
        String faceted = GRASP + "FacetedPart10000";
        load(connection, OntoBrepWriter.partDocument("FacetedPart10000", "Faceted part", "faceted-part10000", facetedBrep()));
        double facetedSeconds = seconds(() -> new Annotator(connection, files).annotate(faceted));
        report.add(String.format(Locale.ROOT,
                "  prism 3000 sides, first annotation %.2f s (%d face-pair conditions); faceted part 10,000 faces, "
                        + "first annotation %.2f s (%d face-pair conditions in the store) [target <= 3 s]",
                prismSeconds, prismPairs, facetedSeconds, count(connection, COUNT_PAIR_CONDITIONS)));
    }

    /** 10,000 planar faces with exactly 500 antiparallel pairs (normals on a sphere, see facetedBrep). */
    private void facetedPart(RepositoryConnection connection) {
        String object = GRASP + "FacetedPart10000";
        load(connection, OntoBrepWriter.partDocument("FacetedPart10000", "Faceted part", "faceted-part10000", facetedBrep()));
        Annotator annotator = new Annotator(connection, files);
        double ours = seconds(() -> annotator.annotate(object));
        long pairs = count(connection, COUNT_PAIR_CONDITIONS);
        update(connection, DROP_CONDITIONS);
        double warm = seconds(() -> annotator.annotate(object));
        report.add(String.format(Locale.ROOT,
                "faceted part 10,000 faces: all annotation updates %.2f s, again from scratch %.2f s "
                        + "(%d face-pair conditions, expected 500) [target <= 3 s]",
                ours, warm, pairs));
        update(connection, DROP_CONDITIONS);
        deletePart(connection, object);
    }

    /** The match query for the Schunk gripper on a part with about 1,000 conditions; ours vs the thesis's listing 6. */
    private void matching(RepositoryConnection connection) {
        // 666 sides: 668 planar faces + 333 side pairs + the caps' pair = 1,002 conditions
        String object = GRASP + "RegularPrism666";
        load(connection, Solids.regularPrismTurtle("RegularPrism666", 666, 200, 80));
        new Annotator(connection, files).annotate(object);
        long conditions = count(connection, "PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> PREFIX grasp: <" + GRASP + "> "
                + "SELECT (COUNT(DISTINCT ?c) AS ?n) { ?c a ?k . ?k rdfs:subClassOf grasp:GeometricCondition . FILTER(?k != grasp:GeometricCondition) }");
        String values = "(<" + object + "> <" + SCHUNK + ">)";
        String ours = SparqlFiles.appendValues(files.read("planning/matches.rq"), "(?object ?gripper)", List.of(values));
        String thesis = SparqlFiles.appendValues(resource("bench/thesis-matches.rq"), "(?object ?gripper)", List.of(values));
        int[] rows = new int[2];
        double oursMs = medianMillis(() -> rows[0] = QueryResults.asList(connection.prepareTupleQuery(ours).evaluate()).size());
        double thesisMs = medianMillis(() -> rows[1] = QueryResults.asList(connection.prepareTupleQuery(thesis).evaluate()).size());
        report.add(String.format(Locale.ROOT,
                "match query, Schunk WSG 50-110 x prism with %d conditions: %.0f ms median of 7 (%d rows); "
                        + "thesis listing 6 %.0f ms (%d rows): ratio %.2f [target <= 200 ms]",
                conditions, oursMs, rows[0], thesisMs, rows[1], thesisMs / oursMs));
        update(connection, DROP_CONDITIONS);
        deletePart(connection, object);
    }

    /**
     * Squares of 10 mm on a sphere of radius 1000 mm, facing outwards. 9,500 candidate normals
     * on a Fibonacci spiral over the upper cap (z >= 0.05, so no two of them are antiparallel);
     * every 19th is paired with a face of the opposite normal on the lower half (500 pairs,
     * projections coinciding: overlap 100 mm²); candidates within 1.05 degrees of a paired
     * normal are dropped so the pairs are exactly 500; 9,000 of the rest fill up to 10,000 faces.
     */
    static Brep facetedBrep() {
        int candidates = 9700;
        List<Vec3> paired = new ArrayList<>();
        List<Vec3> others = new ArrayList<>();
        double golden = Math.PI * (3 - Math.sqrt(5));
        for (int i = 0; i < candidates; i++) {
            double z = 0.05 + 0.95 * (i + 0.5) / candidates;
            double r = Math.sqrt(1 - z * z);
            Vec3 n = new Vec3(r * Math.cos(i * golden), r * Math.sin(i * golden), z);
            if (i % 19 == 0 && paired.size() < 500) {
                paired.add(n);
            } else {
                others.add(n);
            }
        }
        double cosLimit = Math.cos(Math.toRadians(1.05));
        List<Vec3> kept = new ArrayList<>();
        for (Vec3 n : others) {
            if (kept.size() < 9000 && paired.stream().noneMatch(p -> p.dot(n) > cosLimit)) {
                kept.add(n);
            }
        }
        if (kept.size() < 9000) {
            throw new IllegalStateException("only " + kept.size() + " unpaired faces");
        }
        Brep brep = new Brep();
        for (Vec3 n : paired) {
            square(brep, n, n.scale(1000));
            square(brep, n.neg(), n.scale(-1000));
        }
        for (Vec3 n : kept) {
            square(brep, n, n.scale(1000));
        }
        return brep;
    }

    /** A 10 mm square with outward normal n centred at c; its in-plane axes depend on the line of n only. */
    private static void square(Brep brep, Vec3 n, Vec3 c) {
        Vec3 line = n.z() < 0 ? n.neg() : n;
        Vec3 u = new Vec3(0, 0, 1).cross(line).normalize();
        Vec3 v = line.cross(u).normalize();
        Vec3[] corners = {c.add(u.scale(-5)).add(v.scale(-5)), c.add(u.scale(5)).add(v.scale(-5)),
                c.add(u.scale(5)).add(v.scale(5)), c.add(u.scale(-5)).add(v.scale(5))};
        if (n.dot(u.cross(v)) < 0) {
            Collections.reverse(Arrays.asList(corners));
        }
        brep.polygonFace(n, false, corners);
    }

    // --- plumbing ----------------------------------------------------------------------------

    private void loadVocabularies(RepositoryConnection connection) throws IOException {
        Path ontologies = files.root().resolveSibling("ontologies");
        connection.begin();
        try (var walk = Files.walk(ontologies)) {
            for (Path p : walk.filter(p -> p.toString().endsWith(".ttl") && !p.toString().contains("/parts/")).sorted().toList()) {
                connection.add(p.toFile(), RDFFormat.TURTLE);
            }
        }
        connection.commit();
    }

    private static void load(RepositoryConnection connection, String turtle) {
        connection.begin();
        try {
            connection.add(new StringReader(turtle), "", RDFFormat.TURTLE);
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
        connection.commit();
    }

    private void deletePart(RepositoryConnection connection, String object) {
        update(connection, SparqlFiles.fillValues(files.read("parts/delete.ru"), "?object", List.of("<" + object + ">")));
    }

    private static void update(RepositoryConnection connection, String update) {
        connection.begin();
        connection.prepareUpdate(update).execute();
        connection.commit();
    }

    private static long count(RepositoryConnection connection, String query) {
        return Long.parseLong(QueryResults.asList(connection.prepareTupleQuery(query).evaluate()).get(0).getValue("n").stringValue());
    }

    private static String resource(String name) {
        try (InputStream in = AnnotationBenchmark.class.getClassLoader().getResourceAsStream(name)) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }

    private static double seconds(Runnable work) {
        long start = System.nanoTime();
        work.run();
        return (System.nanoTime() - start) / 1e9;
    }

    private static double medianMillis(Runnable work) {
        work.run(); // warm-up
        double[] ms = new double[7];
        for (int i = 0; i < ms.length; i++) {
            ms[i] = seconds(work) * 1000;
        }
        Arrays.sort(ms);
        return ms[ms.length / 2];
    }

    private static void deleteRecursively(Path dir) throws IOException {
        try (var walk = Files.walk(dir)) {
            for (Path p : walk.sorted((a, b) -> b.compareTo(a)).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }
}
