package local.kb.grasp.server;

import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.sail.SailException;
import org.eclipse.rdf4j.sail.lmdb.LmdbStore;

import java.lang.reflect.Field;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.util.Collection;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.locks.ReadWriteLock;
import java.util.concurrent.locks.ReentrantLock;
import java.util.logging.Logger;

/**
 * The two places where the product reaches into RDF4J 5.2.0's LMDB store, which has no setting for either.
 * Both are found by reflection once, when the store opens; should a later RDF4J lack a field or method, the
 * store runs as it comes and the log says which part is missing ({@code KnowledgeBaseStoreTest} fails then, so
 * an upgrade cannot lose them unnoticed).
 * <ul>
 * <li>{@link #writeCommitsOnOneThread}: speed (a commit's writer thread spins away the core its reader needs).</li>
 * <li>{@link #storeValuesAhead}: crash safety. LMDB keeps the statements (ids) and the values (what an id
 * stands for) in two LMDB environments, and a commit writes the statements' environment first and the values'
 * second, each synced on its own. A {@code kill -9} between the two leaves statements whose ids name no value:
 * the store no longer opens ("Could not resolve value"), and a value created later may take such an id. Writing
 * a transaction's new values in a commit of their own before its statements closes that gap: a kill before the
 * statements' commit leaves unused values (harmless), a kill after it leaves a complete store.</li>
 * </ul>
 */
final class LmdbInternals {
    private static final Logger LOG = Logger.getLogger(LmdbInternals.class.getName());
    /** How long a commit waits for another one holding the value environment (a store without isolation). */
    private static final long WAIT_FOR_OTHER_COMMIT_NANOS = 5_000_000_000L;

    private final Object sailStore;
    private final ValueStoreAccess values;

    private LmdbInternals(Object sailStore, ValueStoreAccess values) {
        this.sailStore = sailStore;
        this.values = values;
    }

    /** The internals of an initialised store, or {@code null} (logged) when this RDF4J hides even the store. */
    static LmdbInternals of(LmdbStore lmdb) {
        Object sailStore;
        try {
            sailStore = field(LmdbStore.class, "backingStore").get(lmdb);
        } catch (ReflectiveOperationException | RuntimeException e) {
            LOG.warning("LMDB's internals are not where RDF4J 5.2.0 keeps them: commits stay on two threads and "
                    + "a statement may be written before its values (" + e + ")");
            return null;
        }
        return new LmdbInternals(sailStore, ValueStoreAccess.of(sailStore));
    }

    /**
     * LMDB hands a commit's statements to a second thread that writes the indexes, the two meeting in a
     * ring of 1,024 slots where each side busy-waits for the other (spinning, yielding). On a machine of
     * two cores shared with the browser that draws the part, the spinning side takes the core the writing
     * side needs: a 242,000-statement commit took 1.0-1.7 s from the GUI against 0.4 s alone. On one
     * thread nothing waits.
     *
     * @return whether the switch was set
     */
    boolean writeCommitsOnOneThread() {
        try {
            field(sailStore.getClass(), "enableMultiThreading").setBoolean(sailStore, false);
            return true;
        } catch (ReflectiveOperationException | RuntimeException e) {
            LOG.warning("LMDB commits stay on two threads (this RDF4J has no LmdbSailStore.enableMultiThreading): " + e);
            return false;
        }
    }

    /** Whether {@link #storeValuesAhead} can do its work in this RDF4J. */
    boolean storesValuesAhead() {
        return values != null;
    }

    /**
     * Writes the values in a commit of LMDB's value environment of their own, before the transaction that
     * uses them commits (see the class comment). Values already stored cost a look-up. Waits while another
     * transaction's commit holds the value environment open; skipped (the commit then runs as RDF4J writes
     * it) when that lasts beyond 5 s, as a transaction without isolation does, which writes as it goes.
     *
     * @return whether the values were written ahead
     */
    boolean storeValuesAhead(Collection<? extends Value> newValues) {
        return values != null && !newValues.isEmpty() && values.storeAhead(newValues);
    }

    private static Field field(Class<?> type, String name) throws NoSuchFieldException {
        Field f = type.getDeclaredField(name);
        f.setAccessible(true);
        return f;
    }

    /**
     * LmdbSailStore's ValueStore, the lock its commits take ({@code sinkLock}) and the one its readers take
     * ({@code readersLock}): while the value environment has a write transaction open, ValueStore reads
     * through it on every thread, and reads alongside its writes return values that are not there (a query
     * of 8 readers beside a writer failed within seconds, "Could not resolve value"). The values' commit
     * therefore keeps readers out while it writes (~0.1 s for a large upload's 60,000 new values).
     */
    private record ValueStoreAccess(Object valueStore, ReentrantLock sinkLock, AtomicBoolean storeTxnStarted,
                                    ReadWriteLock readersLock, Method startTransaction, Method storeValue,
                                    Method commit, Method rollback) {

        static ValueStoreAccess of(Object sailStore) {
            try {
                Class<?> type = sailStore.getClass();
                Object valueStore = field(type, "valueStore").get(sailStore);
                Class<?> vs = valueStore.getClass();
                return new ValueStoreAccess(valueStore,
                        (ReentrantLock) field(type, "sinkStoreAccessLock").get(sailStore),
                        (AtomicBoolean) field(type, "storeTxnStarted").get(sailStore),
                        (ReadWriteLock) field(vs, "txnLock").get(valueStore),
                        method(vs, "startTransaction", boolean.class), method(vs, "storeValue", Value.class),
                        method(vs, "commit"), method(vs, "rollback"));
            } catch (ReflectiveOperationException | RuntimeException e) {
                LOG.warning("LMDB may write a statement before its values (a kill between the two leaves a store "
                        + "that does not open): this RDF4J's LmdbSailStore is not 5.2.0's (" + e + ")");
                return null;
            }
        }

        private static Method method(Class<?> type, String name, Class<?>... parameters) throws NoSuchMethodException {
            Method m = type.getDeclaredMethod(name, parameters);
            m.setAccessible(true);
            return m;
        }

        boolean storeAhead(Collection<? extends Value> newValues) {
            long deadline = System.nanoTime() + WAIT_FOR_OTHER_COMMIT_NANOS;
            while (true) {
                // the lock every LMDB sink operation takes; another transaction's commit holds the value
                // environment open between its operations, so wait for it outside the lock
                sinkLock.lock();
                try {
                    if (!storeTxnStarted.get()) {
                        storeWithReadersOut(newValues);
                        return true;
                    }
                } finally {
                    sinkLock.unlock();
                }
                if (System.nanoTime() > deadline) return false;
                try {
                    Thread.sleep(1);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return false;
                }
            }
        }

        private void storeWithReadersOut(Collection<? extends Value> newValues) {
            readersLock.writeLock().lock();
            try {
                startTransaction.invoke(valueStore, true);
                try {
                    for (Value v : newValues) storeValue.invoke(valueStore, v);
                    commit.invoke(valueStore);
                } catch (InvocationTargetException | RuntimeException e) {
                    rollback.invoke(valueStore);
                    throw e;
                }
            } catch (InvocationTargetException e) {
                throw new SailException("cannot store the transaction's values: " + e.getCause(), e.getCause());
            } catch (IllegalAccessException e) {
                throw new SailException(e);
            } finally {
                readersLock.writeLock().unlock();
            }
        }
    }
}
