package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.query.Dataset;
import org.eclipse.rdf4j.query.parser.ParsedUpdate;
import org.eclipse.rdf4j.query.QueryLanguage;
import org.eclipse.rdf4j.query.Update;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.rio.RDFFormat;
import local.kb.grasp.vocab.KBF;

import java.io.IOException;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.util.Map;

/** {@code /repositories/kb/statements}: SPARQL update, RDF upload, statement export and removal. */
final class StatementsHandler {
    private final Repository repository;
    private final StoreConfig config;
    /** Updates that call the grasp planner run here, so that plans do not crowd out every other request. */
    private final RunningRequests running;
    private final WorkSlots planning;

    StatementsHandler(Repository repository, StoreConfig config, RunningRequests running) {
        this.repository = repository;
        this.config = config;
        this.running = running;
        this.planning = new WorkSlots("grasp plans", "PLAN_WORKERS, PLAN_QUEUE set how many",
                config.planning().workers(), config.planning().queue());
    }

    /** The grasp planner's room (tests look at it). */
    WorkSlots planning() {
        return planning;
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
        export(ex, p, config.queryTimeoutSeconds(), work -> {
            try (RepositoryConnection conn = repository.getConnection()) {
                work.run(conn);
            }
        });
    }

    /** Where an export reads: a connection of its own, or an open REST transaction's. */
    interface Reader {
        void read(OpenTransaction.Work<Void> work) throws IOException;
    }

    /**
     * {@code GET …/statements}, also a REST transaction's {@code action=GET}: the statements matching
     * {@code subj}, {@code pred}, {@code obj}, {@code context}, in the RDF format the client accepts.
     */
    static void export(HttpExchange ex, Params p, int timeoutSeconds, Reader reader) throws IOException {
        Resource subj = RdfValues.resource("subj", p.first("subj"));
        IRI pred = RdfValues.iri("pred", p.first("pred"));
        Value obj = RdfValues.value("obj", p.first("obj"));
        Resource[] contexts = RdfValues.contexts(p.all("context"));
        boolean infer = p.bool("infer", true);
        var offer = ContentNegotiation.chooseOr406(ex.getRequestHeaders().getFirst("Accept"), Formats.RDF);
        DeferredOutput out = new DeferredOutput(ex, Formats.contentType(offer.value(), offer.contentType()),
                QueryHandler.BUFFER_BYTES);
        reader.read(conn -> {
            QueryHandler.run(out, timeoutSeconds, System.nanoTime(),
                    () -> conn.exportStatements(subj, pred, obj, infer, Formats.writer(offer.value(), out), contexts));
            return null;
        });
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
        String base = ProtocolParameters.baseUri(p) != null ? ProtocolParameters.baseUri(p) : Exchanges.requestUrl(ex);
        Charset charset = Exchanges.charset(ex);
        // RDF4J's client names blank nodes across requests (add(bob, …), then hasStatement(bob, …))
        boolean preserveNodeIds = p.bool("preserveNodeId", false);
        Transactions.write(repository, conn -> {
            if (replace) conn.clear(contexts);
            RdfDocuments.add(conn, body, charset, format, base, preserveNodeIds, contexts);
            return null;
        });
        Exchanges.noContent(ex, 204);
    }

    private void update(HttpExchange ex, Params p, String update) throws IOException {
        UpdateRequest request = updateRequest(p, update, config.queryTimeoutSeconds());
        if (request.plans()) {
            // a plan waits for its place at most as long as it may run; a busy answer comes before any work.
            // The planner's room bounds the plans: this request's place among the others is free meanwhile
            running.stepAside();
            planning.run(request.timeout(), () -> {
                write(request);
                return null;
            });
        } else {
            write(request);
        }
        Exchanges.noContent(ex, 204);
    }

    private void write(UpdateRequest request) throws IOException {
        long start = System.nanoTime();
        try {
            Transactions.write(repository, conn -> {
                request.run(conn);
                return null;
            });
        } catch (RuntimeException e) {
            // the request's own transaction: a timeout rolled everything back, and the answer says so
            throw ErrorResponses.forUpdate(e, request.timeout(), start);
        }
    }

    /**
     * A checked update request: the text and the protocol parameters that change what it does; {@code plans}:
     * it calls the grasp planner ({@code kbf:graspPlan}, as {@code planning/plan.ru} does).
     */
    record UpdateRequest(String update, String baseUri, boolean infer, int timeout, Dataset dataset,
                         Map<String, Value> bindings, boolean plans) {
        /** Runs the update on {@code conn} (inside the caller's transaction); failures as RDF4J throws them. */
        void run(RepositoryConnection conn) {
            Update u = conn.prepareUpdate(QueryLanguage.SPARQL, update, baseUri);
            u.setIncludeInferred(infer);
            u.setMaxExecutionTime(timeout);
            if (dataset != null) u.setDataset(dataset);
            bindings.forEach(u::setBinding);
            u.execute();
        }

        /** {@link #run}, with failures as API errors (a REST transaction's update: the transaction stays open). */
        void execute(RepositoryConnection conn) {
            long start = System.nanoTime();
            try {
                run(conn);
            } catch (RuntimeException e) {
                throw ErrorResponses.toApi(e, timeout, start);
            }
        }
    }

    /** Checks an update and its parameters (400 for anything wrong or unsupported, SERVICE and LOAD refused). */
    static UpdateRequest updateRequest(Params p, String update, int limitSeconds) {
        ProtocolParameters.requireSparql(p);
        String base = ProtocolParameters.baseUri(p);
        ParsedUpdate parsed = RequestGuards.parseUpdate(update, base);
        int timeout = limitSeconds;
        String t = p.first("timeout");
        if (t != null && !t.isBlank()) {
            try {
                int asked = Integer.parseInt(t.trim());
                if (asked > 0 && asked < limitSeconds) timeout = asked;
            } catch (NumberFormatException e) {
                throw ApiException.badRequest("parameter 'timeout' must be a number of seconds");
            }
        }
        return new UpdateRequest(update, base, p.bool("infer", true), timeout,
                ProtocolParameters.updateDataset(p, parsed), ProtocolParameters.bindings(p),
                RequestGuards.calls(parsed, KBF.GRASP_PLAN));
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
