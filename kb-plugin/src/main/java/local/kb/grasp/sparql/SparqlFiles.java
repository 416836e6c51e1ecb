package local.kb.grasp.sparql;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/**
 * The product's queries and updates live as files in {@code sparql/} and are sent
 * unchanged, apart from the VALUES restrictions each file documents in its header
 * (see {@code sparql/README.md}). This class reads them and applies those restrictions,
 * for the Java side (tests, benchmarks, robot programs) exactly as the GUI does.
 */
public final class SparqlFiles {
    /** A line {@code #@restrict ?var} marks where {@code VALUES ?var { … }} may be inserted. */
    private static final String RESTRICT_MARKER = "#@restrict ?";

    private final Path root;

    public SparqlFiles(Path root) {
        this.root = root;
    }

    /** The {@code sparql/} folder of a checkout, found from the working directory upwards. */
    public static SparqlFiles ofProject() {
        String configured = System.getProperty("project.root");
        Path start = configured != null ? Path.of(configured) : Path.of("").toAbsolutePath();
        for (Path dir = start.toAbsolutePath().normalize(); dir != null; dir = dir.getParent()) {
            if (Files.isDirectory(dir.resolve("sparql")) && Files.isDirectory(dir.resolve("ontologies"))) {
                return new SparqlFiles(dir.resolve("sparql"));
            }
        }
        throw new IllegalStateException("no sparql/ folder above " + start);
    }

    public Path root() {
        return root;
    }

    /** The text of one file, e.g. {@code read("planning/matches.rq")}. */
    public String read(String relativePath) {
        try {
            return Files.readString(root.resolve(relativePath));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read sparql/" + relativePath, e);
        }
    }

    /** The annotation sequence: {@code annotation/NN-*.ru} in name order. */
    public List<String> annotationUpdates() {
        try (Stream<Path> files = Files.list(root.resolve("annotation"))) {
            return files.map(p -> p.getFileName().toString())
                    .filter(name -> name.matches("\\d\\d-.*\\.ru"))
                    .sorted()
                    .map(name -> "annotation/" + name)
                    .collect(Collectors.toList());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Inserts {@code VALUES ?var { <iri> … }} at every {@code #@restrict ?var} line. */
    public static String restrict(String text, String variable, List<String> iris) {
        String values = "VALUES ?" + variable + " { " + iriList(iris) + " }";
        String marker = RESTRICT_MARKER + variable;
        return text.lines()
                .map(line -> line.strip().equals(marker) ? line.replace(marker, values) : line)
                .collect(Collectors.joining("\n", "", "\n"));
    }

    /** Fills every empty {@code VALUES ?var { }} block with the given rows (already in SPARQL syntax). */
    public static String fillValues(String text, String variables, List<String> rows) {
        String empty = "VALUES " + variables + " { }";
        if (!text.contains(empty)) {
            throw new IllegalArgumentException("no '" + empty + "' block to fill");
        }
        return text.replace(empty, "VALUES " + variables + " { " + String.join(" ", rows) + " }");
    }

    /**
     * Replaces every {@code <placeholder>} IRI with {@code <iri>}: for updates whose operations take an
     * IRI, not a variable (ADD, DROP: {@code parts/accept-upload.ru} names {@code <urn:upload:the-upload>}).
     */
    public static String replaceIri(String text, String placeholder, String iri) {
        String marked = iri(placeholder);
        if (!text.contains(marked)) {
            throw new IllegalArgumentException("no " + marked + " to replace");
        }
        return text.replace(marked, iri(iri));
    }

    /** Appends a trailing VALUES clause to a query (SPARQL allows one after the query). */
    public static String appendValues(String query, String variables, List<String> rows) {
        return query.stripTrailing() + "\nVALUES " + variables + " { " + String.join(" ", rows) + " }\n";
    }

    public static String iri(String iri) {
        if (iri.indexOf('>') >= 0 || iri.indexOf('<') >= 0 || iri.indexOf(' ') >= 0) {
            throw new IllegalArgumentException("not an IRI: " + iri);
        }
        return "<" + iri + ">";
    }

    private static String iriList(List<String> iris) {
        return iris.stream().map(SparqlFiles::iri).collect(Collectors.joining(" "));
    }
}
