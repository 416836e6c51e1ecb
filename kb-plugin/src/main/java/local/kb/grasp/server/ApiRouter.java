package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpHandler;
import org.eclipse.rdf4j.repository.Repository;

import java.io.IOException;
import java.util.Set;
import java.util.concurrent.atomic.AtomicInteger;

/** The one HTTP handler: CORS, the cross-site guard, routing by path, and turning every failure into a clean answer. */
final class ApiRouter implements HttpHandler, AutoCloseable {
    private static final String REPO = "/repositories/" + StoreConfig.REPOSITORY_ID;

    private final StoreConfig config;
    private final QueryHandler query;
    private final StatementsHandler statements;
    private final GraphStoreHandler graphs;
    private final RepositoryInfoHandler info;
    private final NamespacesHandler namespaces;
    private final RepositoryConfigHandler repositoryConfig = new RepositoryConfigHandler();
    private final TransactionHandler transactions;
    private final StaticFilesHandler files;
    private final StepImportHandler stepImport;
    private final RunningRequests running;
    private final GraspExportHandler graspExport;
    private final Set<String> corsOrigins;
    private final CrossSiteGuard crossSite;
    private final AtomicInteger inFlight = new AtomicInteger();

    ApiRouter(Repository repository, StoreConfig config, StaticFilesHandler files) {
        this.config = config;
        this.query = new QueryHandler(repository, config);
        this.running = new RunningRequests(config.threads());
        this.statements = new StatementsHandler(repository, config, running);
        this.graphs = new GraphStoreHandler(repository, config);
        this.info = new RepositoryInfoHandler(repository);
        this.namespaces = new NamespacesHandler(repository, config);
        this.transactions = new TransactionHandler(repository, config, query);
        this.files = files;
        this.stepImport = new StepImportHandler(config, StepImportConfig.fromEnvironment());
        this.graspExport = new GraspExportHandler(repository, config);
        this.corsOrigins = config.corsOrigins();
        this.crossSite = new CrossSiteGuard(config);
    }

    @Override
    public void handle(HttpExchange ex) {
        inFlight.incrementAndGet();
        try {
            running.enter();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            ex.close();
            inFlight.decrementAndGet();
            return;
        }
        try {
            boolean cors = applyCors(ex);
            crossSite.check(ex);
            if (ex.getRequestMethod().equals("OPTIONS")) {
                ex.getResponseHeaders().set("Allow", "GET, POST, PUT, DELETE, HEAD, OPTIONS");
                if (cors) {
                    ex.getResponseHeaders().set("Access-Control-Allow-Methods", "GET, POST, PUT, DELETE, HEAD, OPTIONS");
                    String asked = ex.getRequestHeaders().getFirst("Access-Control-Request-Headers");
                    ex.getResponseHeaders().set("Access-Control-Allow-Headers", asked != null ? asked : "Content-Type, Accept");
                    ex.getResponseHeaders().set("Access-Control-Max-Age", "600");
                }
                Exchanges.noContent(ex, 204);
                return;
            }
            route(ex);
        } catch (Throwable t) {
            ErrorResponses.send(ex, ErrorResponses.toApi(t, config.queryTimeoutSeconds()));
        } finally {
            running.leave();
            ex.close();
            inFlight.decrementAndGet();
        }
    }

    int inFlight() {
        return inFlight.get();
    }

    WorkSlots planning() {
        return statements.planning();
    }

    StepImportHandler stepImport() {
        return stepImport;
    }

    /** Stops what the router started beside the store (the STEP converter's worker process). */
    @Override
    public void close() {
        transactions.close();
        stepImport.close();
    }

    private void route(HttpExchange ex) throws IOException {
        String path = ex.getRequestURI().getPath();
        if (path.length() > 1 && path.endsWith("/")) path = path.substring(0, path.length() - 1);
        if (path.equals("/protocol")) {
            info.protocol(ex);
        } else if (path.equals("/repositories")) {
            info.repositories(ex);
        } else if (path.equals(StepImportHandler.PATH)) {
            running.stepAside(); // the STEP converter's room bounds the files
            stepImport.handle(ex);
        } else if (path.equals(StepImportHandler.PROGRESS_PATH)) {
            stepImport.progress(ex);
        } else if (path.equals(GraspExportHandler.PATH)) {
            graspExport.handle(ex);
        } else if (path.equals(REPO)) {
            query.handle(ex);
        } else if (path.startsWith(REPO + "/")) {
            String rest = path.substring(REPO.length() + 1);
            switch (rest) {
                case "statements" -> statements.handle(ex);
                case "size" -> info.size(ex);
                case "contexts" -> info.contexts(ex);
                case "namespaces" -> namespaces.all(ex);
                case "config" -> repositoryConfig.handle(ex);
                case "transactions" -> transactions.begin(ex);
                default -> {
                    if (rest.startsWith("namespaces/")) {
                        namespaces.one(ex, rest.substring("namespaces/".length()));
                    } else if (rest.startsWith("transactions/")) {
                        transactions.handle(ex, rest.substring("transactions/".length()));
                    } else if (rest.startsWith("rdf-graphs/") && rest.length() > "rdf-graphs/".length()) {
                        graphs.handle(ex, rest.substring("rdf-graphs/".length()));
                    } else if (rest.equals("rdf-graphs")) {
                        info.contexts(ex);
                    } else {
                        throw ApiException.notFound("unknown resource " + path);
                    }
                }
            }
        } else if (path.startsWith("/repositories/")) {
            throw ApiException.notFound("unknown repository '" + path.substring("/repositories/".length())
                    + "'; this store has one repository, '" + StoreConfig.REPOSITORY_ID + "'");
        } else {
            files.handle(ex);
        }
    }

    /** Adds CORS headers when the request's Origin is one of CORS_ORIGINS; true if so. */
    private boolean applyCors(HttpExchange ex) {
        String origin = ex.getRequestHeaders().getFirst("Origin");
        ex.getResponseHeaders().add("Vary", "Origin");
        if (origin == null || !(corsOrigins.contains(origin) || corsOrigins.contains("*"))) return false;
        ex.getResponseHeaders().set("Access-Control-Allow-Origin", origin);
        // a GUI on another origin reads where the transaction it began lives (POST …/transactions → 201 Location)
        ex.getResponseHeaders().set("Access-Control-Expose-Headers", "Location, Retry-After");
        return true;
    }
}
