package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.reflect.Field;
import java.nio.file.Path;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.sail.lmdb.LmdbStore;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The product's LMDB store: its commits are written by the committing thread, and all of them stay. */
class KnowledgeBaseStoreTest {
    private static final ValueFactory V = SimpleValueFactory.getInstance();

    /**
     * The switch of {@link KnowledgeBaseStore#writeCommitsOnOneThread} is found in this RDF4J (a later one
     * without it would fall back to the spinning writer thread, and this test says so), and a large commit
     * on one thread keeps every statement, across a reopen.
     */
    @Test
    void commitsAreWrittenOnTheCommittingThreadAndKept(@TempDir Path dir) throws Exception {
        SailRepository repository = KnowledgeBaseStore.open(dir);
        try {
            LmdbStore lmdb = (LmdbStore) ((WellTypedSail) repository.getSail()).getBaseSail();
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
}
