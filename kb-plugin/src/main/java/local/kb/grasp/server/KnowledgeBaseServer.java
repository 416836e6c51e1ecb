package local.kb.grasp.server;

import com.sun.net.httpserver.HttpServer;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.sail.SailRepository;

import local.kb.grasp.sparql.SparqlFiles;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Files;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * The embedded knowledge base: an LMDB store without inference (repository {@code kb}, see
 * {@link KnowledgeBaseStore}) behind the RDF4J
 * REST protocol, plus the GUI at {@code /}. Start from code with {@link #start(StoreConfig)} (port 0 for
 * an ephemeral port, then {@link #port()}), or from the command line with {@link #main(String[])}.
 */
public final class KnowledgeBaseServer implements AutoCloseable {
    static {
        if (System.getProperty("java.util.logging.SimpleFormatter.format") == null) {
            System.setProperty("java.util.logging.SimpleFormatter.format", "[%1$tT] %4$s %3$s: %5$s%6$s%n");
        }
        // The JDK's HTTP server writes a response's headers and body in separate packets; without TCP_NODELAY
        // the body waits for the client's delayed ACK of the headers: ~40 ms per request on a kept-alive
        // connection (RDF4J's client: 46 ms per getStatements, 0.x ms with it). Read once, when the first
        // HttpServer is created.
        if (System.getProperty("sun.net.httpserver.nodelay") == null) {
            System.setProperty("sun.net.httpserver.nodelay", "true");
        }
    }

    private static final Logger LOG = Logger.getLogger(KnowledgeBaseServer.class.getName());

    private final StoreConfig config;
    private final Repository repository;
    private final HttpServer http;
    private final ApiRouter router;
    private final ExecutorService workers;
    private final AtomicInteger closed = new AtomicInteger();

    private KnowledgeBaseServer(StoreConfig config, Repository repository, HttpServer http, ApiRouter router,
                                ExecutorService workers) {
        this.config = config;
        this.repository = repository;
        this.http = http;
        this.router = router;
        this.workers = workers;
    }

    /** Opens (or creates) the store, loads the ontologies on first start and starts listening. */
    public static KnowledgeBaseServer start(StoreConfig config) throws IOException {
        Files.createDirectories(config.dataDir());
        SailRepository repository = KnowledgeBaseStore.open(config.dataDir().resolve(StoreConfig.REPOSITORY_ID));
        HttpServer http = null;
        ExecutorService workers = null;
        ApiRouter router;
        try {
            OntologyLoader.loadOnFirstStart(repository, config.ontologiesDir(), config.dataDir());
            KnowledgeBaseStore.dropTemporaryUploadGraphs(repository);
            migrateConditionIris(repository);
            http = HttpServer.create(new InetSocketAddress(config.host(), config.port()), 64);
            workers = Executors.newFixedThreadPool(httpThreads(config, StepImportConfig.fromEnvironment()), threadFactory());
            String hint = "/repositories/" + StoreConfig.REPOSITORY_ID;
            router = new ApiRouter(repository, config, new StaticFilesHandler(config.staticDir(), hint));
            http.createContext("/", router);
            http.setExecutor(workers);
            http.start();
        } catch (IOException | RuntimeException e) {
            if (http != null) http.stop(0);
            if (workers != null) workers.shutdownNow();
            repository.shutDown();
            throw e;
        }
        return new KnowledgeBaseServer(config, repository, http, router, workers);
    }

    /**
     * The HTTP threads: HTTP_THREADS for the requests that run at once (queries, uploads, annotation,
     * deletes), plus one for every request the heavy rooms may hold: the grasp plans running and waiting
     * (PLAN_WORKERS + PLAN_QUEUE) and the STEP files converting and waiting (1 + STEP_QUEUE). A request
     * that waits for its room keeps its thread (the JDK's server answers on the thread that handles it),
     * so without these the waiting plans of a few operators would take every thread, and a read would
     * wait for a thread behind them, beyond any time limit (the limit starts when it runs). How many of
     * the other requests run at once stays HTTP_THREADS ({@link RunningRequests}).
     */
    static int httpThreads(StoreConfig config, StepImportConfig step) {
        return config.threads() + config.planning().workers() + config.planning().queue() + 1 + step.queue();
    }

    /** {@link ConditionIriMigration}, when the server runs in a checkout (it needs the sparql/ files). */
    private static void migrateConditionIris(Repository repository) {
        SparqlFiles files;
        try {
            files = SparqlFiles.ofProject();
        } catch (IllegalStateException e) {
            LOG.warning("no sparql/ folder found from the working directory: conditions of earlier versions are not renamed");
            return;
        }
        ConditionIriMigration.run(repository, files);
    }

    private static ThreadFactory threadFactory() {
        AtomicInteger n = new AtomicInteger();
        return r -> {
            Thread t = new Thread(r, "kb-http-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        };
    }

    /** The port actually bound (useful with port 0). */
    public int port() {
        return http.getAddress().getPort();
    }

    /** The address actually bound. */
    public InetSocketAddress address() {
        return http.getAddress();
    }

    /** e.g. {@code http://127.0.0.1:7200/} */
    public URI baseUri() {
        String host = http.getAddress().getAddress().getHostAddress();
        if (host.contains(":")) host = "[" + host + "]";
        return URI.create("http://" + host + ":" + port() + "/");
    }

    public Repository repository() {
        return repository;
    }

    public StoreConfig config() {
        return config;
    }

    /** The grasp planner's room (tests hold its places to see a plan refused). */
    WorkSlots planning() {
        return router.planning();
    }

    /** The STEP import's handler (tests reach its worker process through it). */
    StepImportHandler stepImport() {
        return router.stepImport();
    }

    /** Stops HTTP (letting running exchanges finish for up to 2 s), then shuts the repository down. */
    @Override
    public void close() {
        if (closed.getAndIncrement() > 0) return;
        // HttpServer.stop(n) of JDK 17 waits the full n seconds: wait only when requests are running
        http.stop(router.inFlight() > 0 ? 2 : 0);
        router.close();
        workers.shutdown();
        try {
            if (!workers.awaitTermination(5, TimeUnit.SECONDS)) workers.shutdownNow();
        } catch (InterruptedException e) {
            workers.shutdownNow();
            Thread.currentThread().interrupt();
        }
        repository.shutDown();
    }

    public static void main(String[] args) {
        StoreConfig config = StoreConfig.fromEnvironmentOrExit();
        KnowledgeBaseServer server;
        try {
            server = start(config);
        } catch (IOException | RuntimeException e) {
            LOG.log(Level.FINE, "start failed", e);
            System.err.println("Cannot start the knowledge base on " + config.host() + ":" + config.port()
                    + ": " + e.getMessage());
            System.exit(1);
            return;
        }
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
            System.out.println("Stopping the knowledge base…");
            server.close();
            System.out.println("Knowledge base stopped.");
        }, "kb-shutdown"));
        System.out.println("Knowledge base ready at " + server.baseUri() + " (SPARQL endpoint /repositories/"
                + StoreConfig.REPOSITORY_ID + ")");
        if (!"off".equalsIgnoreCase(Settings.get("WARM_UP"))) {
            EngineWarmUp.inBackground(config.ontologiesDir()); // WARM_UP=off skips it
        }
    }
}
