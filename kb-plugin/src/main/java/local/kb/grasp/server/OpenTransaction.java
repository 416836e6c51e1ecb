package local.kb.grasp.server;

import org.eclipse.rdf4j.common.transaction.IsolationLevel;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;

import java.io.IOException;
import java.util.UUID;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * One transaction of the RDF4J REST protocol: a connection and the one thread that works on it. A
 * connection's transaction belongs to the thread that began it (RDF4J's connections are not thread-safe,
 * and the store's locks are held per thread), while the requests of one transaction arrive on any of the
 * HTTP worker threads: each request hands its work to this thread and waits for it, as RDF4J Server does.
 */
final class OpenTransaction {
    private static final Logger LOG = Logger.getLogger(OpenTransaction.class.getName());

    interface Work<T> {
        T run(RepositoryConnection conn) throws IOException;
    }

    final UUID id = UUID.randomUUID();
    final IsolationLevel isolationLevel;
    private final ExecutorService thread;
    private final RepositoryConnection connection;
    private final AtomicInteger running = new AtomicInteger();
    private final AtomicBoolean ended = new AtomicBoolean();
    private volatile long lastUsedNanos = System.nanoTime();
    /** Why COMMIT is refused: an operation failed after it had changed part of the transaction. */
    private volatile String rollbackOnly;

    private OpenTransaction(Repository repository, IsolationLevel isolationLevel) throws IOException {
        this.isolationLevel = isolationLevel;
        String name = "kb-txn-" + id.toString().substring(0, 8);
        this.thread = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, name);
            t.setDaemon(true);
            return t;
        });
        RepositoryConnection conn;
        try {
            conn = call(() -> {
                RepositoryConnection c = repository.getConnection();
                try {
                    if (isolationLevel == null) c.begin();
                    else c.begin(isolationLevel);
                } catch (RuntimeException e) {
                    c.close();
                    throw e;
                }
                return c;
            });
        } catch (IOException | RuntimeException e) {
            thread.shutdownNow();
            throw e;
        }
        this.connection = conn;
    }

    /** Opens a connection and begins a transaction on it ({@code null} level: the store's default). */
    static OpenTransaction begin(Repository repository, IsolationLevel level) throws IOException {
        return new OpenTransaction(repository, level);
    }

    /** Runs {@code work} on the transaction's thread and connection, and waits for it. */
    <T> T run(Work<T> work) throws IOException {
        if (ended.get()) throw ended();
        return call(() -> work.run(connection));
    }

    private <T> T call(Callable<T> task) throws IOException {
        running.incrementAndGet();
        lastUsedNanos = System.nanoTime();
        try {
            Future<T> f;
            try {
                f = thread.submit(task);
            } catch (java.util.concurrent.RejectedExecutionException e) {
                throw ended();
            }
            try {
                return f.get();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                f.cancel(true);
                throw new ApiException(503, "the server is stopping");
            } catch (ExecutionException e) {
                Throwable c = e.getCause();
                if (c instanceof IOException io) throw io;
                if (c instanceof RuntimeException r) throw r;
                if (c instanceof Error err) throw err;
                throw new IllegalStateException(c);
            }
        } finally {
            lastUsedNanos = System.nanoTime();
            running.decrementAndGet();
        }
    }

    private ApiException ended() {
        return ApiException.notFound("transaction " + id + " has ended (committed, rolled back, or rolled back "
                + "after it was left without requests)");
    }

    /** A request on the transaction begins: it is not idle until {@link #leave()}. */
    void enter() {
        running.incrementAndGet();
        lastUsedNanos = System.nanoTime();
    }

    /** The request that {@link #enter()} began has ended. */
    void leave() {
        lastUsedNanos = System.nanoTime();
        running.decrementAndGet();
    }

    /** A request that keeps the transaction alive without working on it (RDF4J's client's PING). */
    void touch() {
        if (ended.get()) throw ended();
        lastUsedNanos = System.nanoTime();
    }

    /** No request is running on it, and the last one ended more than {@code nanos} ago. */
    boolean idleLongerThan(long nanos) {
        return running.get() == 0 && System.nanoTime() - lastUsedNanos > nanos;
    }

    /** Marks the transaction as one that may only be rolled back (see {@link #checkCommittable()}). */
    void rollbackOnly(String reason) {
        rollbackOnly = reason;
    }

    /** 409 when an operation failed part-way: committing would store half of it. */
    void checkCommittable() {
        String reason = rollbackOnly;
        if (reason != null) {
            throw new ApiException(409, "this transaction cannot be committed: " + reason
                    + "; roll it back (DELETE the transaction) and try again");
        }
    }

    /** Commits; the transaction stays open when the commit fails (e.g. a conflict), so that it can be rolled back. */
    void commit() throws IOException {
        checkCommittable();
        run(conn -> {
            conn.commit();
            return null;
        });
    }

    /** Rolls back (when still active) and releases the connection and the thread; idempotent. */
    void rollbackAndClose() {
        if (!ended.compareAndSet(false, true)) return;
        Future<?> f = null;
        try {
            f = thread.submit(() -> {
                try {
                    if (connection.isActive()) connection.rollback();
                } finally {
                    connection.close();
                }
                return null;
            });
            f.get(30, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (Exception e) {
            LOG.log(Level.WARNING, "closing transaction " + id + " failed", e);
        } finally {
            thread.shutdown();
        }
    }

    /** After a successful commit: releases the connection and the thread. */
    void close() {
        rollbackAndClose();
    }
}
