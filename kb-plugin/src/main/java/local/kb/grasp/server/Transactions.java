package local.kb.grasp.server;

import org.eclipse.rdf4j.common.transaction.IsolationLevel;
import org.eclipse.rdf4j.common.transaction.IsolationLevels;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;

import java.io.IOException;
import java.util.logging.Level;
import java.util.logging.Logger;

/** One request = one transaction: commit on success, roll back on any failure. */
final class Transactions {
    private static final Logger LOG = Logger.getLogger(Transactions.class.getName());

    interface Work<T> {
        T run(RepositoryConnection conn) throws IOException;
    }

    private Transactions() {
    }

    static <T> T write(Repository repository, Work<T> work) throws IOException {
        return write(repository, null, work);
    }

    /**
     * An upload of RDF (statements added, nothing read): without the store's snapshot isolation, so
     * that the additions go straight into the LMDB write transaction instead of being collected in
     * an in-memory change set first (about half the time of a large upload). Still atomic: LMDB makes
     * nothing of the write transaction visible before its commit, and a rollback aborts all of it.
     * Not for SPARQL updates, whose WHERE must not see their own changes.
     */
    static <T> T upload(Repository repository, Work<T> work) throws IOException {
        return write(repository, IsolationLevels.NONE, work);
    }

    private static <T> T write(Repository repository, IsolationLevel isolation, Work<T> work) throws IOException {
        try (RepositoryConnection conn = repository.getConnection()) {
            if (isolation == null) conn.begin();
            else conn.begin(isolation);
            try {
                T result = work.run(conn);
                conn.commit();
                return result;
            } catch (IOException | RuntimeException | Error e) {
                try {
                    if (conn.isActive()) conn.rollback();
                } catch (RuntimeException r) {
                    LOG.log(Level.WARNING, "rollback failed", r);
                }
                throw e;
            }
        }
    }
}
