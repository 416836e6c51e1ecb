package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.reflect.Field;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.stream.Stream;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.model.vocabulary.RDFS;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.sail.lmdb.LmdbStore;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The product's LMDB store: its commits are written by the committing thread, all of them stay, and a kill
 * between the two halves of a commit leaves a store that opens.
 */
class KnowledgeBaseStoreTest {
    private static final ValueFactory V = SimpleValueFactory.getInstance();

    /**
     * The switch of {@link LmdbInternals#writeCommitsOnOneThread} is found in this RDF4J (a later one
     * without it would fall back to the spinning writer thread, and this test says so), and a large commit
     * on one thread keeps every statement, across a reopen.
     */
    @Test
    void commitsAreWrittenOnTheCommittingThreadAndKept(@TempDir Path dir) throws Exception {
        SailRepository repository = KnowledgeBaseStore.open(dir);
        try {
            LmdbStore lmdb = (LmdbStore) valuesFirst(repository).getBaseSail();
            Field backing = LmdbStore.class.getDeclaredField("backingStore");
            backing.setAccessible(true);
            Object store = backing.get(lmdb);
            Field multiThreading = store.getClass().getDeclaredField("enableMultiThreading");
            multiThreading.setAccessible(true);
            assertFalse(multiThreading.getBoolean(store), "LMDB's second writer thread is switched off");

            IRI graph = V.createIRI("urn:kb:upload:test");
            try (RepositoryConnection conn = repository.getConnection()) {
                conn.begin();
                for (int i = 0; i < 20_000; i++) {
                    // more statements than LMDB's ring of 1,024 writes, new values and repeated ones
                    conn.add(V.createIRI("urn:s" + i), V.createIRI("urn:p" + i % 7), V.createLiteral(i % 1000), graph);
                }
                conn.commit();
            }
        } finally {
            repository.shutDown();
        }
        SailRepository reopened = KnowledgeBaseStore.open(dir);
        try (RepositoryConnection conn = reopened.getConnection()) {
            assertEquals(20_000, conn.size());
            assertTrue(conn.hasStatement(V.createIRI("urn:s19999"), V.createIRI("urn:p" + 19999 % 7), V.createLiteral(999), false));
        } finally {
            reopened.shutDown();
        }
    }

    /**
     * LMDB commits a transaction's statements, then its values (two LMDB environments, each synced). The state
     * a {@code kill -9} leaves between the two is put together from the files: the statements' environment
     * after the commit, the values' environment as it was on disk just before the statements' commit. With the
     * values written ahead ({@link ValuesFirstSail}) that store opens and holds the whole transaction, and
     * later transactions work on it. Without them (the values' environment from before the transaction) RDF4J
     * 5.2.0 leaves statements whose values cannot be read: the reason for {@link ValuesFirstSail}. Should that
     * half fail, RDF4J writes values first by itself and {@link ValuesFirstSail} can go.
     */
    @Test
    void aKillBetweenTheStatementsAndTheValuesCommitLeavesAWholeStore(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("kb");
        Path valuesBefore = tmp.resolve("values-before-the-transaction");
        Path valuesAhead = tmp.resolve("values-before-the-statements-commit");
        IRI graph = V.createIRI("urn:upload:kill-test"); // a new value itself, like an upload's graph
        SailRepository repository = KnowledgeBaseStore.open(dir);
        try (RepositoryConnection conn = repository.getConnection()) {
            conn.add(V.createIRI("urn:kb:old"), RDFS.LABEL, V.createLiteral("there before"));
            copyEnvironment(dir.resolve("values"), valuesBefore);
            valuesFirst(repository).afterValuesStored(() -> copyEnvironment(dir.resolve("values"), valuesAhead));
            conn.begin();
            for (int i = 0; i < 3_000; i++) {
                conn.add(V.createIRI("urn:kb:face" + i), V.createIRI("urn:kb:area"), V.createLiteral(i + 0.5), graph);
            }
            conn.add(V.createIRI("urn:kb:old"), RDFS.COMMENT, V.createLiteral("a long comment ".repeat(20), "en"), graph);
            conn.commit();
        } finally {
            repository.shutDown();
        }
        assertTrue(Files.isDirectory(valuesAhead), "the values were written ahead of the statements");

        Path killed = tmp.resolve("killed-with-values-ahead");
        copyStore(dir, killed, valuesAhead);
        SailRepository reopened = KnowledgeBaseStore.open(killed);
        try (RepositoryConnection conn = reopened.getConnection()) {
            assertEquals(3_002, conn.size(), "the whole transaction and the statement before it");
            assertTrue(conn.hasStatement(V.createIRI("urn:kb:face2999"), V.createIRI("urn:kb:area"), V.createLiteral(2999.5), false, graph));
            assertTrue(conn.hasStatement(V.createIRI("urn:kb:old"), RDFS.COMMENT, V.createLiteral("a long comment ".repeat(20), "en"), false, graph));
            try (var contexts = conn.getContextIDs()) {
                assertEquals(List.of(graph.stringValue()), contexts.stream().map(Value::stringValue).toList());
            }
            // values created after the restart take ids of their own: nothing read before changes meaning
            conn.add(V.createIRI("urn:kb:new"), RDFS.LABEL, V.createLiteral("after the restart"));
            assertEquals(3_003, conn.size());
            assertTrue(conn.hasStatement(V.createIRI("urn:kb:face0"), V.createIRI("urn:kb:area"), V.createLiteral(0.5), false, graph));
            assertTrue(conn.hasStatement(V.createIRI("urn:kb:old"), RDFS.LABEL, V.createLiteral("there before"), false));
        } finally {
            reopened.shutDown();
        }

        Path unprotected = tmp.resolve("killed-with-values-before");
        copyStore(dir, unprotected, valuesBefore);
        SailRepository broken = KnowledgeBaseStore.open(unprotected);
        try (RepositoryConnection conn = broken.getConnection()) {
            boolean unreadable;
            try (var contexts = conn.getContextIDs(); var statements = conn.getStatements(null, null, null, false)) {
                unreadable = contexts.stream().anyMatch(c -> c.stringValue() == null)
                        || statements.stream().anyMatch(st -> st.getSubject().stringValue() == null
                        || st.getObject().stringValue() == null);
            } catch (RuntimeException e) {
                unreadable = true;
            }
            assertTrue(unreadable, "RDF4J writes statements before values: without ValuesFirstSail a kill leaves unreadable statements");
            // the server's start says what to do with such a store (an older version's), not a NullPointerException
            IllegalStateException refused = assertThrows(IllegalStateException.class, () -> KnowledgeBaseStore.dropTemporaryUploadGraphs(broken));
            assertTrue(refused.getMessage().contains("restore your last backup"), refused.getMessage());
        } finally {
            broken.shutDown();
        }
    }

    /**
     * Readers beside a writer read every value of what they find: writing a transaction's values ahead keeps
     * the readers out of the value environment while it writes (they would read through its open write
     * transaction, and reads alongside its writes returned "Could not resolve value" within seconds). The
     * writer adds parts of new values and deletes older ones, as uploads and deletes do.
     */
    @Test
    void readersBesideTheWriterReadEveryValue(@TempDir Path dir) throws Exception {
        SailRepository repository = KnowledgeBaseStore.open(dir);
        IRI area = V.createIRI("urn:kb:area");
        AtomicBoolean writing = new AtomicBoolean(true);
        AtomicLong rows = new AtomicLong();
        List<String> unreadable = Collections.synchronizedList(new ArrayList<>());
        List<Thread> readers = new ArrayList<>();
        try {
            for (int t = 0; t < 6; t++) {
                Thread reader = new Thread(() -> {
                    while (writing.get()) {
                        try (RepositoryConnection conn = repository.getConnection();
                             var result = conn.prepareTupleQuery("SELECT ?face ?value { ?face <urn:kb:area> ?value } LIMIT 3000").evaluate()) {
                            for (var row : result) {
                                if (row.getValue("face").stringValue() == null || row.getValue("value").stringValue() == null) {
                                    unreadable.add("a value without its text");
                                }
                                rows.incrementAndGet();
                            }
                        } catch (RuntimeException e) {
                            unreadable.add(e.toString());
                        }
                    }
                });
                reader.start();
                readers.add(reader);
            }
            for (int round = 0; round < 120; round++) {
                try (RepositoryConnection conn = repository.getConnection()) {
                    conn.begin();
                    for (int i = 0; i < 2_000; i++) {
                        conn.add(V.createIRI("urn:kb:part" + round + "#Face" + i), area, V.createLiteral("area " + round + "." + i),
                                V.createIRI("urn:kb:upload:" + round));
                    }
                    conn.commit();
                    if (round >= 2) conn.clear(V.createIRI("urn:kb:upload:" + (round - 2)));
                }
            }
        } finally {
            writing.set(false);
            for (Thread reader : readers) reader.join();
            repository.shutDown();
        }
        assertTrue(rows.get() > 0, "the readers read");
        assertEquals(List.of(), unreadable.subList(0, Math.min(5, unreadable.size())), unreadable.size() + " failed reads");
    }

    private static ValuesFirstSail valuesFirst(SailRepository repository) {
        return (ValuesFirstSail) ((WellTypedSail) repository.getSail()).getBaseSail();
    }

    /** An LMDB environment's data file (its lock file is the opening process's own). */
    private static void copyEnvironment(Path from, Path to) {
        try {
            Files.createDirectories(to);
            Files.copy(from.resolve("data.mdb"), to.resolve("data.mdb"), StandardCopyOption.REPLACE_EXISTING);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The closed store in {@code from}, its values' environment replaced by {@code values}. */
    private static void copyStore(Path from, Path to, Path values) throws IOException {
        try (Stream<Path> files = Files.walk(from)) {
            for (Path p : files.toList()) {
                Path target = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) Files.createDirectories(target);
                else if (!p.getFileName().toString().equals("lock.mdb")) Files.copy(p, target);
            }
        }
        copyEnvironment(values, to.resolve("values"));
    }
}
