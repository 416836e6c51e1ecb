package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Statement;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.RDFHandler;
import org.eclipse.rdf4j.rio.helpers.RDFHandlerWrapper;

import java.io.IOException;
import java.nio.charset.Charset;

/**
 * SPARQL 1.1 Graph Store HTTP protocol under {@code /repositories/kb/rdf-graphs/}: indirect
 * ({@code service?graph=<iri>} or {@code service?default}) and direct ({@code rdf-graphs/NAME}, graph IRI =
 * the request URL).
 */
final class GraphStoreHandler {
    private final Repository repository;
    private final StoreConfig config;

    GraphStoreHandler(Repository repository, StoreConfig config) {
        this.repository = repository;
        this.config = config;
    }

    /** @param rest the path after {@code rdf-graphs/}, e.g. "service" or a graph name */
    void handle(HttpExchange ex, String rest) throws IOException {
        Params p = new Params(Exchanges.queryParams(ex));
        Resource graph = target(ex, p, rest);
        switch (ex.getRequestMethod()) {
            case "GET", "HEAD" -> get(ex, p, graph);
            case "PUT" -> put(ex, p, graph, true);
            case "POST" -> put(ex, p, graph, false);
            case "DELETE" -> delete(ex, graph);
            default -> throw ApiException.methodNotAllowed(ex.getRequestMethod());
        }
    }

    /** The graph addressed; {@code null} = the default graph. */
    private static Resource target(HttpExchange ex, Params p, String rest) {
        if (!rest.equals("service")) {
            return SimpleValueFactory.getInstance().createIRI(Exchanges.requestUrl(ex));
        }
        boolean dflt = p.has("default");
        String graph = p.first("graph");
        if (dflt == (graph != null)) {
            throw ApiException.badRequest("give exactly one of the parameters 'graph=<iri>' and 'default'");
        }
        return dflt ? null : RdfValues.graphIri(graph);
    }

    private static boolean exists(RepositoryConnection conn, Resource graph) {
        return graph == null || conn.hasStatement(null, null, null, false, graph);
    }

    private void get(HttpExchange ex, Params p, Resource graph) throws IOException {
        var offer = ContentNegotiation.chooseOr406(ex.getRequestHeaders().getFirst("Accept"), Formats.RDF);
        boolean infer = p.bool("infer", false);
        try (RepositoryConnection conn = repository.getConnection()) {
            if (!exists(conn, graph)) throw ApiException.notFound("graph " + graph + " does not exist");
            DeferredOutput out = new DeferredOutput(ex, Formats.contentType(offer.value(), offer.contentType()),
                    QueryHandler.BUFFER_BYTES);
            QueryHandler.run(out, config.queryTimeoutSeconds(), System.nanoTime(),
                    () -> conn.exportStatements(null, null, null, infer, new TriplesOnly(Formats.writer(offer.value(), out)), graph));
        }
    }

    /**
     * A graph's content is triples (SPARQL 1.1 Graph Store Protocol): the statements are written without their
     * graph name, so JSON-LD is the triples themselves rather than one {@code @graph} object named by the
     * graph's IRI (which rdflib and Jena read as an empty default graph), and TriG/N-Quads carry no name.
     */
    private static final class TriplesOnly extends RDFHandlerWrapper {
        TriplesOnly(RDFHandler writer) {
            super(writer);
        }

        @Override
        public void handleStatement(Statement st) {
            super.handleStatement(st.getContext() == null ? st
                    : SimpleValueFactory.getInstance().createStatement(st.getSubject(), st.getPredicate(), st.getObject()));
        }
    }

    private void put(HttpExchange ex, Params p, Resource graph, boolean replace) throws IOException {
        String type = Exchanges.mediaType(ex);
        RDFFormat format = Formats.parserFormat(type).orElseThrow(() -> Formats.unsupportedMediaType(type));
        byte[] body = Exchanges.readBody(ex, config.maxBodyBytes());
        String base = graph != null ? graph.stringValue() : Exchanges.requestUrl(ex);
        Charset charset = Exchanges.charset(ex);
        boolean created = Transactions.write(repository, conn -> {
            boolean existed = exists(conn, graph);
            if (replace) conn.clear(graph);
            RdfDocuments.add(conn, body, charset, format, base, graph);
            return !existed;
        });
        Exchanges.noContent(ex, created ? 201 : 204);
    }

    private void delete(HttpExchange ex, Resource graph) throws IOException {
        boolean found = Transactions.write(repository, conn -> {
            if (!exists(conn, graph)) return false;
            conn.clear(graph);
            return true;
        });
        if (!found) throw ApiException.notFound("graph " + graph + " does not exist");
        Exchanges.noContent(ex, 204);
    }
}
