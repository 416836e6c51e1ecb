package local.kb.grasp.server;

import java.util.HashSet;
import java.util.Set;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.sail.SailConnection;
import org.eclipse.rdf4j.sail.SailException;
import org.eclipse.rdf4j.sail.UpdateContext;
import org.eclipse.rdf4j.sail.helpers.SailConnectionWrapper;
import org.eclipse.rdf4j.sail.helpers.SailWrapper;
import org.eclipse.rdf4j.sail.lmdb.LmdbStore;

/**
 * A transaction's values reach the disk before its statements do, so that a {@code kill -9} at any moment of a
 * commit leaves a store that opens (see {@link LmdbInternals}): each connection notes the values of the
 * statements it adds, whatever adds them (an upload, a REST transaction, a SPARQL update), and has them
 * written just before its commit.
 */
final class ValuesFirstSail extends SailWrapper {
    private final LmdbStore lmdb;
    private volatile LmdbInternals internals;
    /** Runs between the values' commit and the statements' (tests take the store's state there). */
    private volatile Runnable afterValuesStored = () -> { };

    ValuesFirstSail(LmdbStore lmdb) {
        super(lmdb);
        this.lmdb = lmdb;
    }

    @Override
    public void init() throws SailException {
        super.init();
        internals = LmdbInternals.of(lmdb); // the store's parts exist once it is initialised
    }

    void afterValuesStored(Runnable action) {
        afterValuesStored = action;
    }

    /** LMDB's internals, {@code null} before {@link #init} or where this RDF4J hides them. */
    LmdbInternals internals() {
        return internals;
    }

    @Override
    public SailConnection getConnection() throws SailException {
        SailConnection connection = super.getConnection();
        LmdbInternals internals = this.internals;
        if (internals == null || !internals.storesValuesAhead()) return connection;
        return new SailConnectionWrapper(connection) {
            /** The values of this transaction's added statements (the store drops what it has already). */
            private final Set<Value> added = new HashSet<>();

            @Override
            public void addStatement(Resource subj, IRI pred, Value obj, Resource... contexts) throws SailException {
                note(subj, pred, obj, contexts);
                super.addStatement(subj, pred, obj, contexts);
            }

            @Override
            public void addStatement(UpdateContext op, Resource subj, IRI pred, Value obj, Resource... contexts)
                    throws SailException {
                note(subj, pred, obj, contexts);
                super.addStatement(op, subj, pred, obj, contexts);
            }

            private void note(Resource subj, IRI pred, Value obj, Resource... contexts) {
                added.add(subj);
                added.add(pred);
                added.add(obj);
                for (Resource c : contexts) {
                    if (c != null) added.add(c);
                }
            }

            @Override
            public void commit() throws SailException {
                try {
                    if (internals.storeValuesAhead(added)) afterValuesStored.run();
                } finally {
                    added.clear();
                }
                super.commit();
            }

            @Override
            public void rollback() throws SailException {
                added.clear();
                super.rollback();
            }
        };
    }
}
