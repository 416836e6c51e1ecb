package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.URI;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;

/**
 * {@code POST /import/step} (and its {@code GET /import/step/progress}) on its own, without a store: for deployments where the knowledge base
 * is a stock RDF4J Server (or GraphDB), which cannot run the Python converter (docs/deploy.md).
 * The same handler and worker as the embedded server, configured the same way: PORT (default
 * 7201 here), HOST, QUERY_TIMEOUT_SECONDS, MAX_BODY_BYTES, CORS_ORIGINS (the GUI's origin, which
 * differs from this service's), STEP_IMPORT_DIR, STEP_IMPORT_PYTHON.
 * <pre>java -cp kb-plugin/target/kb-server.jar local.kb.grasp.server.StepImportServer</pre>
 */
public final class StepImportServer implements AutoCloseable {
    public static final int DEFAULT_PORT = 7201;

    private final HttpServer http;
    private final StepImportHandler handler;
    private final ExecutorService workers;

    private StepImportServer(HttpServer http, StepImportHandler handler, ExecutorService workers) {
        this.http = http;
        this.handler = handler;
        this.workers = workers;
    }

    public static StepImportServer start(StoreConfig config, StepImportConfig step) throws IOException {
        HttpServer http = HttpServer.create(new InetSocketAddress(config.host(), config.port()), 16);
        StepImportHandler handler = new StepImportHandler(config, step);
        ExecutorService workers = Executors.newFixedThreadPool(Math.max(2, config.threads() / 2), r -> {
            Thread t = new Thread(r, "step-import-http");
            t.setDaemon(true);
            return t;
        });
        http.createContext("/", ex -> serve(ex, config, handler));
        http.setExecutor(workers);
        http.start();
        return new StepImportServer(http, handler, workers);
    }

    private static void serve(HttpExchange ex, StoreConfig config, StepImportHandler handler) {
        try {
            String origin = ex.getRequestHeaders().getFirst("Origin");
            ex.getResponseHeaders().add("Vary", "Origin");
            boolean cors = origin != null && (config.corsOrigins().contains(origin) || config.corsOrigins().contains("*"));
            if (cors) ex.getResponseHeaders().set("Access-Control-Allow-Origin", origin);
            String path = ex.getRequestURI().getPath();
            boolean progress = path.equals(StepImportHandler.PROGRESS_PATH);
            if (!path.equals(StepImportHandler.PATH) && !progress) {
                throw ApiException.notFound("this service answers POST " + StepImportHandler.PATH + " and GET "
                        + StepImportHandler.PROGRESS_PATH + " only");
            }
            if (ex.getRequestMethod().equals("OPTIONS")) {
                String methods = progress ? "GET, HEAD, OPTIONS" : "POST, OPTIONS";
                ex.getResponseHeaders().set("Allow", methods);
                if (cors) {
                    ex.getResponseHeaders().set("Access-Control-Allow-Methods", methods);
                    String asked = ex.getRequestHeaders().getFirst("Access-Control-Request-Headers");
                    ex.getResponseHeaders().set("Access-Control-Allow-Headers", asked != null ? asked : "Content-Type, Accept");
                    ex.getResponseHeaders().set("Access-Control-Max-Age", "600");
                }
                Exchanges.noContent(ex, 204);
                return;
            }
            if (progress) handler.progress(ex);
            else handler.handle(ex);
        } catch (Throwable t) {
            ErrorResponses.send(ex, ErrorResponses.toApi(t, config.queryTimeoutSeconds()));
        } finally {
            ex.close();
        }
    }

    public int port() {
        return http.getAddress().getPort();
    }

    public URI baseUri() {
        return URI.create("http://" + http.getAddress().getAddress().getHostAddress() + ":" + port() + "/");
    }

    /** The worker's process id, -1 when none runs (tests). */
    long workerPid() {
        return handler.workerPid();
    }

    @Override
    public void close() {
        http.stop(0);
        handler.close();
        workers.shutdownNow();
    }

    public static void main(String[] args) {
        StoreConfig config;
        StepImportConfig step;
        try {
            config = StoreConfig.from(name -> {
                String v = Settings.get(name);
                return name.equals("PORT") && v == null ? Integer.toString(DEFAULT_PORT) : v;
            });
            step = StepImportConfig.fromEnvironment();
        } catch (IllegalArgumentException e) {
            System.err.println("Invalid configuration: " + e.getMessage());
            System.exit(2);
            return;
        }
        StepImportServer server;
        try {
            server = start(config, step);
        } catch (IOException | RuntimeException e) {
            System.err.println("Cannot start the STEP import service on " + config.host() + ":" + config.port() + ": " + e.getMessage());
            System.exit(1);
            return;
        }
        Runtime.getRuntime().addShutdownHook(new Thread(server::close, "step-import-shutdown"));
        System.out.println("STEP import service ready at " + server.baseUri() + "import/step (converter in " + step.directory() + ")");
    }
}
