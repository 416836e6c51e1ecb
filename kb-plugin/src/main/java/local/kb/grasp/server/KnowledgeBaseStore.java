package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.sail.lmdb.LmdbStore;
import org.eclipse.rdf4j.sail.lmdb.config.LmdbStoreConfig;

import java.nio.file.Path;
import java.util.List;
import java.util.logging.Logger;

/**
 * The store behind repository {@code kb}: RDF4J's LMDB store, asserted statements only.
 * <ul>
 * <li><b>LMDB</b>, not the NativeStore: LMDB commits are atomic and survive a {@code kill -9} at any
 * moment (the NativeStore cannot reopen after a kill during a commit, RDF4J GH-5843); every commit is
 * synced to disk before the request is answered. RDF4J's LMDB store writes a commit in two LMDB
 * environments, statements before values; {@link ValuesFirstSail} writes the values ahead, so that a
 * kill between the two leaves a whole store.</li>
 * <li><b>No inference</b> (like GraphDB's "empty" ruleset): no query of the product needs it (the Jena
 * portability test runs them all without any), and the RDFS inferencer re-inferred the whole store on
 * every removal (a part delete took 20-50 s) and turned explicit statements into inferred-only ones.
 * A query that wants the class hierarchy says {@code rdf:type/rdfs:subClassOf*}.</li>
 * <li>Indexes {@code spoc, posc, ospc, cspo}: {@code ospc} answers "what points at this node" (a part
 * delete asks it for every node of the part's shape) without a scan of the whole store, so deletes
 * stay flat in the store's size; {@code cspo} serves named graphs (uploads go through one).</li>
 * </ul>
 */
public final class KnowledgeBaseStore {
    private static final Logger LOG = Logger.getLogger(KnowledgeBaseStore.class.getName());
    static final String TRIPLE_INDEXES = "spoc,posc,ospc,cspo";
    /** The initial size of LMDB's value and triple maps (see {@link #lmdb}). */
    static final long MAP_BYTES = 1L << 30;
    /** The Part library uploads into {@code <urn:upload:uuid>} and moves the file out after its checks. */
    static final String UPLOAD_GRAPH_PREFIX = "urn:upload:";

    private KnowledgeBaseStore() {
    }

    /** Opens (or creates) the store in {@code directory}. */
    public static SailRepository open(Path directory) {
        // ValuesFirstSail: a kill -9 during a commit leaves a store that opens (LMDB writes statements before values)
        ValuesFirstSail valuesFirst = new ValuesFirstSail(lmdb(directory));
        // WellTypedSail: SPARQL updates cannot store ill-typed literals either (uploads are checked by their parser)
        SailRepository repository = new SailRepository(new WellTypedSail(valuesFirst));
        repository.init();
        LmdbInternals internals = valuesFirst.internals();
        if (internals != null) internals.writeCommitsOnOneThread();
        return repository;
    }

    /** The bare LMDB store with the product's settings (not initialised). */
    static LmdbStore lmdb(Path directory) {
        LmdbStoreConfig config = new LmdbStoreConfig(TRIPLE_INDEXES);
        config.setForceSync(true);
        // LMDB's map is address space, not disk: the files grow with the data either way. Starting at
        // RDF4J's 10 MiB, a large upload's commit stops to grow the maps step by step (242,000
        // statements into a fresh store: commit 0.8-1.4 s, with 1 GiB maps 0.4-0.5 s; over HTTP
        // 0.75-1.4 s against 1.1-2.1 s). RDF4J still grows them beyond that.
        config.setValueDBSize(MAP_BYTES);
        config.setTripleDBSize(MAP_BYTES);
        return new LmdbStore(directory.toFile(), config);
    }

    /**
     * Drops the temporary upload graphs a stopped server left behind (an upload interrupted between
     * its steps, by a crash or a closed browser): they hold no accepted data, and nothing else names
     * them. Run at start-up, before any request.
     *
     * @return how many graphs were dropped
     */
    static int dropTemporaryUploadGraphs(Repository repository) {
        try (RepositoryConnection conn = repository.getConnection()) {
            List<Resource> stale;
            try (var contexts = conn.getContextIDs()) {
                stale = contexts.stream().filter(c -> c instanceof IRI && isUploadGraph(c)).toList();
            }
            if (stale.isEmpty()) return 0;
            conn.begin();
            conn.clear(stale.toArray(Resource[]::new));
            conn.commit();
            LOG.info("dropped " + stale.size() + " temporary upload graph(s) left by an interrupted upload");
            return stale.size();
        }
    }

    private static boolean isUploadGraph(Resource graph) {
        String name = graph.stringValue();
        if (name == null) {
            // LMDB could not read a graph's name: written by a version without ValuesFirstSail, killed mid-commit
            throw new IllegalStateException("the store has statements whose values are missing (left by a kill "
                    + "during a commit, by a version that wrote values after statements): move DATA_DIR aside and "
                    + "restore your last backup into a new one (npm run restore -- FILE.trig)");
        }
        return name.startsWith(UPLOAD_GRAPH_PREFIX);
    }
}
