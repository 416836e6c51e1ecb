package local.kb.grasp.server;

import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;

import java.io.IOException;
import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * One request = one transaction: commit on success, roll back on any failure. A failure of the work means
 * nothing was applied; a failure of the commit itself comes as {@link CommitFailedException}, so that no caller
 * mistakes it for a failure of the work (a time-out of the evaluation, say).
 */
final class Transactions {
    private static final Logger LOG = Logger.getLogger(Transactions.class.getName());

    interface Work<T> {
        T run(RepositoryConnection conn) throws IOException;
    }

    /** The work was done, its commit failed. */
    static final class CommitFailedException extends RuntimeException {
        CommitFailedException(RuntimeException cause) {
            super("commit failed: " + cause.getMessage(), cause);
        }
    }

    private Transactions() {
    }

    static <T> T write(Repository repository, Work<T> work) throws IOException {
        try (RepositoryConnection conn = repository.getConnection()) {
            conn.begin();
            try {
                T result = work.run(conn);
                try {
                    conn.commit();
                } catch (RuntimeException e) {
                    throw new CommitFailedException(e);
                }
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
