package local.kb.grasp.server;

import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.RDFParseException;

import java.io.BufferedInputStream;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/**
 * Backup and restore of the store in {@code DATA_DIR} as one TriG file (every graph, every term as
 * stored), for {@code npm run backup} / {@code npm run restore} while the server is stopped (the LMDB
 * store is opened by one process at a time; a running server is backed up over HTTP instead, see
 * scripts/backup.mjs). A restore replaces the whole store in one transaction: a file that does not
 * parse leaves the store as it was.
 * <pre>
 *   java -cp kb-server.jar local.kb.grasp.server.StoreBackup export FILE.trig
 *   java -cp kb-server.jar local.kb.grasp.server.StoreBackup restore FILE.trig
 * </pre>
 */
public final class StoreBackup {
    private StoreBackup() {
    }

    /** Writes every statement of the store to {@code file} (TriG); returns the number written. */
    static long export(SailRepository repository, Path file) throws IOException {
        Path partial = file.resolveSibling(file.getFileName() + ".partial");
        long n;
        try (RepositoryConnection conn = repository.getConnection();
                OutputStream out = new BufferedOutputStream(Files.newOutputStream(partial))) {
            n = conn.size();
            conn.exportStatements(null, null, null, false, Formats.writer(RDFFormat.TRIG, out));
        }
        // only a complete file takes the name: an interrupted backup never looks like a good one
        Files.move(partial, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        return n;
    }

    /** Replaces the store's content with {@code file} (TriG, N-Quads or any RDF format by extension). */
    static long restore(SailRepository repository, Path file, Path dataDir) throws IOException {
        RDFFormat format = RDFFormat.matchFileName(file.getFileName().toString(), java.util.List.of(RDFFormat.TRIG,
                RDFFormat.NQUADS, RDFFormat.TURTLE, RDFFormat.NTRIPLES, RDFFormat.RDFXML, RDFFormat.JSONLD)).orElse(RDFFormat.TRIG);
        long n = Transactions.write(repository, conn -> {
            conn.clear();
            try (InputStream in = new BufferedInputStream(Files.newInputStream(file))) {
                conn.add(in, file.toUri().toString(), format);
            }
            return conn.size();
        });
        // a restored store is initialised: the next start must not load ontologies/ on top of it
        Files.writeString(dataDir.resolve(OntologyLoader.MARKER), "restored from " + file.toAbsolutePath() + "\n",
                StandardCharsets.UTF_8);
        return n;
    }

    public static void main(String[] args) {
        if (args.length != 2 || !(args[0].equals("export") || args[0].equals("restore"))) {
            System.err.println("usage: StoreBackup export|restore FILE   (DATA_DIR says which store; the server must be stopped)");
            System.exit(2);
        }
        StoreConfig config = StoreConfig.fromEnvironmentOrExit();
        Path file = Path.of(args[1]);
        Path store = config.dataDir().resolve(StoreConfig.REPOSITORY_ID);
        if (args[0].equals("export") && !Files.isDirectory(store)) {
            System.err.println("No store in " + config.dataDir().toAbsolutePath() + " (DATA_DIR): nothing to back up.");
            System.exit(1);
        }
        if (args[0].equals("restore") && !Files.isRegularFile(file)) {
            System.err.println("No such file: " + file.toAbsolutePath());
            System.exit(1);
        }
        SailRepository repository;
        try {
            Files.createDirectories(config.dataDir());
            repository = KnowledgeBaseStore.open(store);
        } catch (IOException | RuntimeException e) {
            System.err.println("Cannot open the store in " + config.dataDir().toAbsolutePath()
                    + " (is the server still running? stop it first): " + e.getMessage());
            System.exit(1);
            return;
        }
        try {
            if (args[0].equals("export")) {
                long n = export(repository, file);
                System.out.println("Backed up " + n + " statements to " + file.toAbsolutePath());
            } else {
                long n = restore(repository, file, config.dataDir());
                System.out.println("Restored " + n + " statements from " + file.toAbsolutePath() + " into "
                        + config.dataDir().toAbsolutePath());
            }
        } catch (RDFParseException e) {
            String where = e.getLineNumber() > 0 ? "line " + e.getLineNumber() + (e.getColumnNumber() > 0 ? ", column " + e.getColumnNumber() : "")
                    : "it ends early: cut off?";
            System.err.println("The store is unchanged: " + file + " is not valid RDF (" + where + "): " + e.getMessage());
            System.exit(1);
        } catch (IOException | RuntimeException e) {
            System.err.println(args[0].equals("restore") ? "The store is unchanged: " + e.getMessage() : "Backup failed: " + e.getMessage());
            System.exit(1);
        } finally {
            repository.shutDown();
        }
    }
}
