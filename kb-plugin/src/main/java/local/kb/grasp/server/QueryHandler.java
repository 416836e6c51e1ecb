package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.query.BooleanQuery;
import org.eclipse.rdf4j.query.Dataset;
import org.eclipse.rdf4j.query.GraphQuery;
import org.eclipse.rdf4j.query.Query;
import org.eclipse.rdf4j.query.QueryLanguage;
import org.eclipse.rdf4j.query.TupleQuery;
import org.eclipse.rdf4j.query.parser.ParsedBooleanQuery;
import org.eclipse.rdf4j.query.parser.ParsedGraphQuery;
import org.eclipse.rdf4j.query.parser.ParsedQuery;
import org.eclipse.rdf4j.query.resultio.BooleanQueryResultFormat;
import org.eclipse.rdf4j.query.resultio.QueryResultIO;
import org.eclipse.rdf4j.query.resultio.TupleQueryResultFormat;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Map;
import java.util.logging.Level;
import java.util.logging.Logger;

/** {@code GET|POST /repositories/kb}: SPARQL query protocol. */
final class QueryHandler {
    private static final Logger LOG = Logger.getLogger(QueryHandler.class.getName());
    static final int BUFFER_BYTES = 8 * 1024 * 1024;

    private final Repository repository;
    private final StoreConfig config;

    QueryHandler(Repository repository, StoreConfig config) {
        this.repository = repository;
        this.config = config;
    }

    void handle(HttpExchange ex) throws IOException {
        Params params = new Params(Exchanges.queryParams(ex));
        String query;
        switch (ex.getRequestMethod()) {
            case "GET", "HEAD" -> query = params.first("query");
            case "POST" -> query = postedQuery(ex, params, config.maxBodyBytes());
            default -> throw ApiException.methodNotAllowed(ex.getRequestMethod());
        }
        Request request = request(params, query);
        try (RepositoryConnection conn = repository.getConnection()) {
            answer(ex, conn, request);
        }
    }

    /**
     * The query of a request with a body: form parameter {@code query} (application/x-www-form-urlencoded,
     * merged into {@code params}) or the body itself (application/sparql-query).
     */
    static String postedQuery(HttpExchange ex, Params params, long maxBodyBytes) throws IOException {
        String type = Exchanges.mediaType(ex);
        byte[] body = Exchanges.readBody(ex, maxBodyBytes);
        if (type.equals("application/x-www-form-urlencoded")) {
            params.merge(Exchanges.parseForm(new String(body, StandardCharsets.US_ASCII), Exchanges.charset(ex)));
            return params.first("query");
        }
        if (type.equals("application/sparql-query")) return new String(body, Exchanges.charset(ex));
        throw new ApiException(415, "send the query as application/sparql-query or as form "
                + "parameter 'query' (application/x-www-form-urlencoded), not '" + type + "'");
    }

    /** A checked query request: the text and every protocol parameter that changes its answer. */
    record Request(String query, ParsedQuery parsed, String baseUri, boolean infer, int timeout, Dataset dataset,
                   Map<String, Value> bindings) {
    }

    /** Checks the query and its parameters (400 for anything wrong or unsupported, SERVICE refused). */
    Request request(Params params, String query) {
        if (query == null || query.isBlank()) {
            if (params.has("update")) {
                throw ApiException.badRequest("SPARQL updates go to POST /repositories/kb/statements");
            }
            throw ApiException.badRequest("missing parameter 'query'");
        }
        ProtocolParameters.requireSparql(params);
        String baseUri = ProtocolParameters.baseUri(params);
        ParsedQuery parsed = RequestGuards.parseQuery(query, baseUri);
        return new Request(query, parsed, baseUri, params.bool("infer", true), timeout(params),
                ProtocolParameters.queryDataset(params), ProtocolParameters.bindings(params));
    }

    /**
     * The graphs {@code GRAPH ?g} ranges over: the dataset's named graphs that hold statements when the
     * request or the query names a dataset (none when it names only default graphs), else every graph.
     */
    static List<Resource> namedGraphs(RepositoryConnection conn, Dataset dataset) {
        if (dataset != null && !(dataset.getNamedGraphs().isEmpty() && dataset.getDefaultGraphs().isEmpty())) {
            return dataset.getNamedGraphs().stream().filter(g -> conn.hasStatement(null, null, null, false, g))
                    .map(g -> (Resource) g).toList();
        }
        try (var ids = conn.getContextIDs()) {
            return ids.stream().toList();
        }
    }

    /** Evaluates the request on {@code conn} and writes the answer in the format the client accepts. */
    static void answer(HttpExchange ex, RepositoryConnection conn, Request r) throws IOException {
        String accept = ex.getRequestHeaders().getFirst("Accept");
        int timeout = r.timeout();
        long start = System.nanoTime();
        String text = EmptyGraphPatterns.rewrite(r.query(), () -> namedGraphs(conn, r.dataset() != null ? r.dataset() : r.parsed().getDataset()));
        Query q = conn.prepareQuery(QueryLanguage.SPARQL, text, r.baseUri());
        q.setIncludeInferred(r.infer());
        q.setMaxExecutionTime(timeout);
        if (r.dataset() != null) q.setDataset(r.dataset());
        r.bindings().forEach(q::setBinding);
        if (r.parsed() instanceof ParsedBooleanQuery) {
            answerBoolean(ex, (BooleanQuery) q, accept, timeout, start);
        } else if (r.parsed() instanceof ParsedGraphQuery) {
            var offer = ContentNegotiation.chooseOr406(accept, Formats.RDF);
            DeferredOutput out = new DeferredOutput(ex, Formats.contentType(offer.value(), offer.contentType()), BUFFER_BYTES);
            run(out, timeout, start, () -> ((GraphQuery) q).evaluate(Formats.writer(offer.value(), out)));
        } else {
            var offer = ContentNegotiation.chooseOr406(accept, Formats.TUPLE);
            TupleQueryResultFormat f = offer.value();
            DeferredOutput out = new DeferredOutput(ex, Formats.contentType(f, offer.contentType()), BUFFER_BYTES);
            run(out, timeout, start, () -> ((TupleQuery) q).evaluate(Formats.tupleWriter(f, out)));
        }
    }

    private static void answerBoolean(HttpExchange ex, BooleanQuery q, String accept, int timeout, long start)
            throws IOException {
        var offer = ContentNegotiation.chooseOr406(accept, Formats.BOOLEAN);
        boolean value;
        try {
            value = q.evaluate();
        } catch (RuntimeException e) {
            throw ErrorResponses.toApi(e, timeout, start);
        }
        BooleanQueryResultFormat f = offer.value();
        if (f == null) {
            Exchanges.send(ex, 200, "text/boolean; charset=UTF-8", Boolean.toString(value).getBytes(StandardCharsets.UTF_8));
            return;
        }
        java.io.ByteArrayOutputStream buf = new java.io.ByteArrayOutputStream();
        QueryResultIO.writeBoolean(value, f, buf);
        Exchanges.send(ex, 200, Formats.contentType(f, offer.contentType()), buf.toByteArray());
    }

    /** Runs an evaluation into a deferred output; failures before anything was sent become error answers. */
    static void run(DeferredOutput out, int timeout, long start, Runnable evaluation) throws IOException {
        try {
            evaluation.run();
        } catch (RuntimeException e) {
            if (!out.committed()) throw ErrorResponses.toApi(e, timeout, start);
            LOG.log(Level.WARNING, "result stream cut after a failure: " + e.getMessage(), e);
            out.abort();
            return;
        }
        out.finish();
    }

    /** The configured limit, or the client's smaller {@code timeout} parameter (seconds). */
    int timeout(Params params) {
        int limit = config.queryTimeoutSeconds();
        String t = params.first("timeout");
        if (t != null && !t.isBlank()) {
            try {
                int asked = Integer.parseInt(t.trim());
                if (asked > 0 && asked < limit) return asked;
            } catch (NumberFormatException e) {
                throw ApiException.badRequest("parameter 'timeout' must be a number of seconds");
            }
        }
        return limit;
    }
}
