package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.rio.RDFFormat;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.logging.Logger;
import java.util.stream.Stream;

/**
 * Loads the ontologies into an empty store on first start: every {@code *.ttl, *.owl, *.rdf, *.jsonld, *.nt}
 * under the folder (recursively, sorted by path), each file into its own named graph
 * {@code <urn:kb:file:RELATIVE/PATH>} (as {@code deploy/init-kb.sh} loads a stock RDF4J Server), in one
 * transaction. A client can then replace one file cleanly: {@code PUT /repositories/kb/statements?context=<urn:kb:file:…>}
 * (or the Graph Store). Queries still see everything: RDF4J's default graph is the union of all graphs,
 * and a DELETE without GRAPH reaches into every graph. A marker file in the data folder records that the
 * load was done, so a restart never loads twice.
 */
final class OntologyLoader {
    private static final Logger LOG = Logger.getLogger(OntologyLoader.class.getName());
    static final String MARKER = "ontologies-loaded.txt";
    /** The named graph of an ontology file: this prefix + its path below the ontologies folder. */
    static final String FILE_GRAPH_PREFIX = "urn:kb:file:";
    private static final Map<String, RDFFormat> FORMATS = Map.of(
            "ttl", RDFFormat.TURTLE, "owl", RDFFormat.RDFXML, "rdf", RDFFormat.RDFXML,
            "jsonld", RDFFormat.JSONLD, "nt", RDFFormat.NTRIPLES);

    private OntologyLoader() {
    }

    /** @return the files loaded (empty when the store was already initialised) */
    static List<Path> loadOnFirstStart(Repository repository, Path ontologiesDir, Path dataDir) throws IOException {
        Path marker = dataDir.resolve(MARKER);
        if (Files.exists(marker)) return List.of();
        boolean empty;
        try (RepositoryConnection conn = repository.getConnection()) {
            empty = !conn.hasStatement(null, null, null, false);
        }
        List<Path> files = empty ? list(ontologiesDir) : List.of();
        if (!files.isEmpty()) {
            Transactions.write(repository, conn -> {
                for (Path f : files) load(conn, f, fileGraph(ontologiesDir, f));
                return null;
            });
            files.forEach(f -> LOG.info("loaded ontology " + f + " into graph <" + fileGraph(ontologiesDir, f) + ">"));
        }
        Files.writeString(marker, "ontologies from " + ontologiesDir.toAbsolutePath() + " loaded: "
                + files.size() + " file(s)\n", StandardCharsets.UTF_8);
        return files;
    }

    static List<Path> list(Path dir) throws IOException {
        if (!Files.isDirectory(dir)) {
            LOG.warning("ontologies folder " + dir.toAbsolutePath() + " does not exist: starting with an empty store");
            return List.of();
        }
        try (Stream<Path> s = Files.walk(dir)) {
            return s.filter(Files::isRegularFile).filter(p -> FORMATS.containsKey(extension(p))).sorted().toList();
        }
    }

    /** {@code <urn:kb:file:parts/cube-block.ttl>}: the file's path below the folder, '/'-separated. */
    static IRI fileGraph(Path ontologiesDir, Path file) {
        StringBuilder rel = new StringBuilder();
        for (Path part : ontologiesDir.relativize(file)) {
            if (rel.length() > 0) rel.append('/');
            rel.append(part.toString().replace("%", "%25").replace(" ", "%20"));
        }
        return SimpleValueFactory.getInstance().createIRI(FILE_GRAPH_PREFIX + rel);
    }

    private static void load(RepositoryConnection conn, Path file, IRI graph) throws IOException {
        RDFFormat format = FORMATS.get(extension(file));
        if (extension(file).equals("owl") && !looksLikeXml(file)) format = RDFFormat.TURTLE;
        try {
            // the same checks as an upload: UTF-8 text, literals valid for their datatypes
            RdfDocuments.add(conn, Files.readAllBytes(file), StandardCharsets.UTF_8, format, file.toUri().toString(), graph);
        } catch (ApiException e) {
            String at = e.line < 0 ? "" : " (line " + e.line + (e.column < 0 ? "" : ", column " + e.column) + ")";
            throw new IOException("cannot load ontology " + file + ": " + e.getMessage() + at, e);
        }
    }

    /** An .owl file may be RDF/XML or OWL in Turtle: look at its first character. */
    private static boolean looksLikeXml(Path file) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            byte[] head = in.readNBytes(512);
            String s = new String(head, StandardCharsets.UTF_8).replace("\uFEFF", "").stripLeading();
            return s.startsWith("<");
        }
    }

    private static String extension(Path p) {
        String n = p.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot < 0 ? "" : n.substring(dot + 1).toLowerCase(Locale.ROOT);
    }
}
