package local.kb.grasp.server;

import java.util.Map;
import java.util.UUID;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.logging.Logger;

/**
 * The open transactions of the REST protocol. A transaction that gets no request for {@code timeoutSeconds}
 * (RDF4J's client pings an open transaction every half of that, so only an abandoned one goes quiet) is
 * rolled back and forgotten: it holds a connection, a thread and a snapshot of the store, and its changes
 * must not wait for a client that is gone. At most {@code max} are open at once (503 beyond).
 */
final class TransactionRegistry implements AutoCloseable {
    private static final Logger LOG = Logger.getLogger(TransactionRegistry.class.getName());

    private final Map<UUID, OpenTransaction> open = new ConcurrentHashMap<>();
    private final int timeoutSeconds;
    private final int max;
    private final ScheduledExecutorService sweeper;

    TransactionRegistry(int timeoutSeconds, int max) {
        if (timeoutSeconds < 1) throw new IllegalArgumentException("TRANSACTION_TIMEOUT_SECONDS must be >= 1");
        if (max < 1) throw new IllegalArgumentException("MAX_TRANSACTIONS must be >= 1");
        this.timeoutSeconds = timeoutSeconds;
        this.max = max;
        this.sweeper = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "kb-txn-sweeper");
            t.setDaemon(true);
            return t;
        });
        long period = Math.max(100, timeoutSeconds * 1000L / 4);
        sweeper.scheduleWithFixedDelay(this::sweep, period, period, TimeUnit.MILLISECONDS);
    }

    int timeoutSeconds() {
        return timeoutSeconds;
    }

    void register(OpenTransaction txn) {
        synchronized (open) {
            if (open.size() >= max) {
                txn.rollbackAndClose();
                throw new ApiException(503, max + " transactions are open already; commit or roll back one first");
            }
            open.put(txn.id, txn);
        }
    }

    OpenTransaction get(String id) {
        UUID uuid;
        try {
            uuid = UUID.fromString(id);
        } catch (IllegalArgumentException e) {
            throw ApiException.badRequest("'" + id + "' is not a transaction id");
        }
        OpenTransaction txn = open.get(uuid);
        if (txn == null) {
            throw ApiException.notFound("no open transaction " + id + " (it was committed, rolled back, or rolled "
                    + "back after " + timeoutSeconds + " s without a request)");
        }
        return txn;
    }

    /** Forgets the transaction and releases it (rolling back what was not committed). */
    void end(OpenTransaction txn) {
        open.remove(txn.id, txn);
        txn.rollbackAndClose();
    }

    int size() {
        return open.size();
    }

    private void sweep() {
        long limit = TimeUnit.SECONDS.toNanos(timeoutSeconds);
        for (OpenTransaction txn : open.values()) {
            if (txn.idleLongerThan(limit) && open.remove(txn.id, txn)) {
                txn.rollbackAndClose();
                LOG.warning("rolled back transaction " + txn.id + ": no request for " + timeoutSeconds + " s");
            }
        }
    }

    /** Rolls back every open transaction (server shutdown: before the store closes). */
    @Override
    public void close() {
        sweeper.shutdownNow();
        for (OpenTransaction txn : open.values()) {
            if (open.remove(txn.id, txn)) txn.rollbackAndClose();
        }
    }
}
