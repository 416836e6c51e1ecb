package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import org.eclipse.rdf4j.common.transaction.IsolationLevel;
import org.eclipse.rdf4j.common.transaction.IsolationLevels;
import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Statement;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.model.vocabulary.RDF4J;
import org.eclipse.rdf4j.model.vocabulary.SESAME;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.helpers.StatementCollector;
import org.eclipse.rdf4j.sail.SailConflictException;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Locale;
import java.util.Map;

/**
 * The RDF4J REST transaction protocol (what {@code HTTPRepository} uses for {@code begin}/{@code commit}, and
 * for {@code remove} and {@code clear} even outside an explicit transaction):
 * <ul>
 * <li>{@code POST /repositories/kb/transactions} (optionally {@code transaction-setting__…IsolationLevel=LEVEL})
 * begins one: 201 with its URL in {@code Location};</li>
 * <li>{@code PUT|POST …/transactions/{id}?action=ADD|DELETE|UPDATE|QUERY|GET|SIZE|PREPARE|COMMIT|PING|ROLLBACK}
 * works in it; {@code DELETE …/transactions/{id}} rolls it back.</li>
 * </ul>
 * Everything a transaction changes stays in it until COMMIT: other readers and writers do not wait for it
 * (isolation level NONE is run as READ_COMMITTED: on the LMDB store NONE writes into the store's single
 * write transaction, which would stall every other writer until this client commits). A transaction left
 * without requests for {@code TRANSACTION_TIMEOUT_SECONDS} (default 60, as RDF4J Server) is rolled back.
 */
final class TransactionHandler implements AutoCloseable {
    private static final String SETTING_PREFIX = "transaction-setting__";

    private final Repository repository;
    private final StoreConfig config;
    private final QueryHandler query;
    private final TransactionRegistry registry;

    TransactionHandler(Repository repository, StoreConfig config, QueryHandler query) {
        this.repository = repository;
        this.config = config;
        this.query = query;
        this.registry = new TransactionRegistry(Settings.integer("TRANSACTION_TIMEOUT_SECONDS", 60), Settings.integer("MAX_TRANSACTIONS", 32));
    }

    /** {@code POST /repositories/kb/transactions}. */
    void begin(HttpExchange ex) throws IOException {
        if (!ex.getRequestMethod().equals("POST")) throw ApiException.methodNotAllowed(ex.getRequestMethod());
        Params p = new Params(Exchanges.queryParams(ex));
        byte[] body = Exchanges.readBody(ex, config.maxBodyBytes());
        if (Exchanges.mediaType(ex).equals("application/x-www-form-urlencoded")) {
            p.merge(Exchanges.parseForm(new String(body, StandardCharsets.US_ASCII), Exchanges.charset(ex)));
        }
        OpenTransaction txn = OpenTransaction.begin(repository, isolationLevel(p));
        registry.register(txn);
        ex.getResponseHeaders().set("Location", Exchanges.requestUrl(ex).replaceAll("/+$", "") + "/" + txn.id);
        Exchanges.noContent(ex, 201);
    }

    /**
     * The isolation level asked for: RDF4J 3+ sends {@code transaction-setting__<IsolationLevel class>=NAME},
     * older clients {@code isolation-level=<level IRI>}. Other transaction settings are refused (400).
     */
    static IsolationLevel isolationLevel(Params p) {
        String asked = null;
        for (String name : p.names()) {
            if (name.startsWith(SETTING_PREFIX)) {
                String setting = name.substring(SETTING_PREFIX.length());
                if (!setting.equals(IsolationLevel.NAME) && !setting.equals("isolation-level")) {
                    throw ApiException.badRequest("transaction setting '" + setting + "' is not supported");
                }
                asked = p.first(name);
            }
        }
        if (asked == null) asked = p.first("isolation-level");
        if (asked == null || asked.isBlank()) return null;
        String localName = asked.trim().replaceAll("^.*[#/]", "");
        IsolationLevels level;
        try {
            level = IsolationLevels.valueOf(localName.toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw ApiException.badRequest("unknown isolation level '" + asked + "'; use one of NONE, READ_UNCOMMITTED, "
                    + "READ_COMMITTED, SNAPSHOT_READ, SNAPSHOT, SERIALIZABLE");
        }
        // a stronger level is always allowed in place of the one asked for
        return level == IsolationLevels.NONE ? IsolationLevels.READ_COMMITTED : level;
    }

    /** {@code …/transactions/{id}}. */
    void handle(HttpExchange ex, String id) throws IOException {
        OpenTransaction txn = registry.get(id);
        String method = ex.getRequestMethod();
        if (method.equals("DELETE")) {
            registry.end(txn);
            Exchanges.noContent(ex, 204);
            return;
        }
        if (!method.equals("PUT") && !method.equals("POST")) throw ApiException.methodNotAllowed(method);
        // a request in progress keeps the transaction alive, also while its body is still arriving (a large
        // upload over a slow network can take longer than the time-out)
        txn.enter();
        try {
            act(ex, txn);
        } finally {
            txn.leave();
        }
    }

    private void act(HttpExchange ex, OpenTransaction txn) throws IOException {
        Params p = new Params(Exchanges.queryParams(ex));
        String action = p.first("action");
        if (action == null || action.isBlank()) {
            throw ApiException.badRequest("missing parameter 'action' (ADD, DELETE, UPDATE, QUERY, GET, SIZE, "
                    + "PREPARE, COMMIT, PING, ROLLBACK); DELETE the transaction to roll it back");
        }
        switch (action.trim().toUpperCase(Locale.ROOT)) {
            case "ADD" -> add(ex, p, txn);
            case "DELETE" -> remove(ex, p, txn);
            case "UPDATE" -> update(ex, p, txn);
            case "QUERY" -> query(ex, p, txn);
            case "GET" -> export(ex, p, txn);
            case "SIZE" -> {
                Resource[] contexts = RdfValues.contexts(p.all("context"));
                long size = txn.run(conn -> conn.size(contexts));
                Exchanges.sendText(ex, 200, Long.toString(size));
            }
            case "PREPARE" -> {
                txn.run(conn -> {
                    conn.prepare();
                    return null;
                });
                Exchanges.noContent(ex, 200);
            }
            case "COMMIT" -> {
                try {
                    txn.commit();
                } catch (RuntimeException e) {
                    throw commitFailure(e);
                }
                registry.end(txn);
                Exchanges.noContent(ex, 200);
            }
            case "ROLLBACK" -> {
                registry.end(txn);
                Exchanges.noContent(ex, 204);
            }
            case "PING" -> {
                txn.touch();
                Exchanges.sendText(ex, 200, Long.toString(registry.timeoutSeconds() * 1000L));
            }
            default -> throw ApiException.badRequest("unknown action '" + action + "'");
        }
    }

    private static RuntimeException commitFailure(RuntimeException e) {
        for (Throwable c = e; c != null; c = c.getCause() == c ? null : c.getCause()) {
            if (c instanceof SailConflictException) {
                return new ApiException(409, "the transaction conflicts with a change committed since it began ("
                        + c.getMessage() + "); roll it back and try again");
            }
        }
        return e;
    }

    /** ADD: the body's RDF is parsed completely first, so that malformed data adds nothing to the transaction. */
    private void add(HttpExchange ex, Params p, OpenTransaction txn) throws IOException {
        StatementCollector parsed = parseBody(ex, p);
        Resource[] contexts = RdfValues.contexts(p.all("context"));
        txn.run(conn -> {
            for (Map.Entry<String, String> ns : parsed.getNamespaces().entrySet()) {
                if (conn.getNamespace(ns.getKey()) == null) conn.setNamespace(ns.getKey(), ns.getValue());
            }
            conn.add(parsed.getStatements(), contexts);
            return null;
        });
        Exchanges.noContent(ex, 200);
    }

    /**
     * DELETE: removes the body's statements; {@code sesame:wildcard} in a position matches anything (how
     * RDF4J's client sends {@code remove(s, null, null)}), a statement without a graph removes from every
     * graph, one in {@code rdf4j:nil} (or {@code sesame:nil}) from the default graph only.
     */
    private void remove(HttpExchange ex, Params p, OpenTransaction txn) throws IOException {
        StatementCollector parsed = parseBody(ex, p);
        txn.run(conn -> {
            for (Statement st : parsed.getStatements()) {
                Resource s = SESAME.WILDCARD.equals(st.getSubject()) ? null : st.getSubject();
                IRI pr = SESAME.WILDCARD.equals(st.getPredicate()) ? null : st.getPredicate();
                Value o = SESAME.WILDCARD.equals(st.getObject()) ? null : st.getObject();
                Resource c = st.getContext();
                if (c == null) {
                    conn.remove(s, pr, o);
                } else if (RDF4J.NIL.equals(c) || SESAME.NIL.equals(c)) {
                    conn.remove(s, pr, o, (Resource) null);
                } else {
                    conn.remove(s, pr, o, c);
                }
            }
            return null;
        });
        Exchanges.noContent(ex, 200);
    }

    /** The body's statements in a list (a GUI upload of 300,000 statements: an indexed model cost seconds). */
    private StatementCollector parseBody(HttpExchange ex, Params p) throws IOException {
        String type = Exchanges.mediaType(ex);
        RDFFormat format = Formats.parserFormat(type).orElseThrow(() -> Formats.unsupportedMediaType(type));
        byte[] body = Exchanges.readBody(ex, config.maxBodyBytes());
        String base = ProtocolParameters.baseUri(p) != null ? ProtocolParameters.baseUri(p) : Exchanges.requestUrl(ex);
        StatementCollector parsed = new StatementCollector(new ArrayList<>());
        // the upload's checks (text in its charset, valid literals, no remote JSON-LD context fetched);
        // RDF4J's client names blank nodes across requests (add(bob, …), then remove(bob, …)): keep their ids
        RdfDocuments.parse(body, Exchanges.charset(ex), format, base, p.bool("preserveNodeId", false),
                SimpleValueFactory.getInstance(), parsed);
        return parsed;
    }

    /** UPDATE: the update in the body (application/sparql-update) or form parameter {@code update}. */
    private void update(HttpExchange ex, Params p, OpenTransaction txn) throws IOException {
        String type = Exchanges.mediaType(ex);
        byte[] body = Exchanges.readBody(ex, config.maxBodyBytes());
        String text;
        if (type.equals("application/x-www-form-urlencoded")) {
            p.merge(Exchanges.parseForm(new String(body, StandardCharsets.US_ASCII), Exchanges.charset(ex)));
            text = p.first("update");
        } else if (type.equals("application/sparql-update")) {
            text = new String(body, Exchanges.charset(ex));
        } else {
            text = p.first("update");
        }
        if (text == null || text.isBlank()) throw ApiException.badRequest("missing update (body or parameter 'update')");
        StatementsHandler.UpdateRequest request = StatementsHandler.updateRequest(p, text, config.queryTimeoutSeconds());
        txn.run(conn -> {
            try {
                request.execute(conn);
            } catch (RuntimeException e) {
                txn.rollbackOnly("an update failed after it may have changed part of the transaction");
                throw e;
            }
            return null;
        });
        Exchanges.noContent(ex, 204);
    }

    /** QUERY: evaluated in the transaction (it sees the transaction's own changes). */
    private void query(HttpExchange ex, Params p, OpenTransaction txn) throws IOException {
        String text = Exchanges.mediaType(ex).isEmpty() ? p.first("query")
                : QueryHandler.postedQuery(ex, p, config.maxBodyBytes());
        QueryHandler.Request request = query.request(p, text);
        txn.run(conn -> {
            QueryHandler.answer(ex, conn, request);
            return null;
        });
    }

    /** GET: the transaction's statements matching {@code subj}, {@code pred}, {@code obj}, {@code context}. */
    private void export(HttpExchange ex, Params p, OpenTransaction txn) throws IOException {
        StatementsHandler.export(ex, p, config.queryTimeoutSeconds(), txn::run);
    }

    int openTransactions() {
        return registry.size();
    }

    /** Rolls back what is still open (before the store shuts down). */
    @Override
    public void close() {
        registry.close();
    }
}
