package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.query.QueryLanguage;
import org.eclipse.rdf4j.query.Update;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.rio.RDFFormat;

import java.io.IOException;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;

/** {@code /repositories/kb/statements}: SPARQL update, RDF upload, statement export and removal. */
final class StatementsHandler {
    private final Repository repository;
    private final StoreConfig config;

    StatementsHandler(Repository repository, StoreConfig config) {
        this.repository = repository;
        this.config = config;
    }

    void handle(HttpExchange ex) throws IOException {
        Params params = new Params(Exchanges.queryParams(ex));
        switch (ex.getRequestMethod()) {
            case "GET", "HEAD" -> export(ex, params);
            case "POST" -> post(ex, params, false);
            case "PUT" -> post(ex, params, true);
            case "DELETE" -> delete(ex, params);
            default -> throw ApiException.methodNotAllowed(ex.getRequestMethod());
        }
    }

    private void export(HttpExchange ex, Params p) throws IOException {
        Resource subj = RdfValues.resource("subj", p.first("subj"));
        IRI pred = RdfValues.iri("pred", p.first("pred"));
        Value obj = RdfValues.value("obj", p.first("obj"));
        Resource[] contexts = RdfValues.contexts(p.all("context"));
        boolean infer = p.bool("infer", true);
        var offer = ContentNegotiation.chooseOr406(ex.getRequestHeaders().getFirst("Accept"), Formats.RDF);
        DeferredOutput out = new DeferredOutput(ex, Formats.contentType(offer.value(), offer.contentType()),
                QueryHandler.BUFFER_BYTES);
        try (RepositoryConnection conn = repository.getConnection()) {
            QueryHandler.run(out, config.queryTimeoutSeconds(), System.nanoTime(),
                    () -> conn.exportStatements(subj, pred, obj, infer, Formats.writer(offer.value(), out), contexts));
        }
    }

    private void post(HttpExchange ex, Params p, boolean replace) throws IOException {
        String type = Exchanges.mediaType(ex);
        byte[] body = Exchanges.readBody(ex, config.maxBodyBytes());
        if (!replace && type.equals("application/sparql-update")) {
            update(ex, p, new String(body, Exchanges.charset(ex)));
            return;
        }
        if (!replace && type.equals("application/x-www-form-urlencoded")) {
            p.merge(Exchanges.parseForm(new String(body, StandardCharsets.US_ASCII), Exchanges.charset(ex)));
            String update = p.first("update");
            if (update == null || update.isBlank()) throw ApiException.badRequest("missing parameter 'update'");
            update(ex, p, update);
            return;
        }
        RDFFormat format = Formats.parserFormat(type).orElseThrow(() -> Formats.unsupportedMediaType(type));
        Resource[] contexts = RdfValues.contexts(p.all("context"));
        String base = p.first("baseURI") != null ? p.first("baseURI") : Exchanges.requestUrl(ex);
        Charset charset = Exchanges.charset(ex);
        Transactions.write(repository, conn -> {
            if (replace) conn.clear(contexts);
            RdfDocuments.add(conn, body, charset, format, base, contexts);
            return null;
        });
        Exchanges.noContent(ex, 204);
    }

    private void update(HttpExchange ex, Params p, String update) throws IOException {
        String base = p.first("baseURI");
        RequestGuards.parseUpdate(update, base);
        boolean infer = p.bool("infer", true);
        int timeout = config.queryTimeoutSeconds();
        long start = System.nanoTime();
        try {
            Transactions.write(repository, conn -> {
                Update u = conn.prepareUpdate(QueryLanguage.SPARQL, update, base);
                u.setIncludeInferred(infer);
                u.setMaxExecutionTime(timeout);
                u.execute();
                return null;
            });
        } catch (RuntimeException e) {
            throw ErrorResponses.forUpdate(e, timeout, start);
        }
        Exchanges.noContent(ex, 204);
    }

    private void delete(HttpExchange ex, Params p) throws IOException {
        Resource subj = RdfValues.resource("subj", p.first("subj"));
        IRI pred = RdfValues.iri("pred", p.first("pred"));
        Value obj = RdfValues.value("obj", p.first("obj"));
        Resource[] contexts = RdfValues.contexts(p.all("context"));
        Transactions.write(repository, conn -> {
            conn.remove(subj, pred, obj, contexts);
            return null;
        });
        Exchanges.noContent(ex, 204);
    }
}
