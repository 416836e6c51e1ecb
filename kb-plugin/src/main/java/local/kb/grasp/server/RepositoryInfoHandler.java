package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.impl.MapBindingSet;
import org.eclipse.rdf4j.query.resultio.TupleQueryResultFormat;
import org.eclipse.rdf4j.query.resultio.TupleQueryResultWriter;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.RepositoryResult;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;

/** {@code /protocol}, {@code /repositories}, {@code /repositories/kb/size|contexts}. */
final class RepositoryInfoHandler {
    static final String PROTOCOL_VERSION = "12";
    private static final ValueFactory VF = SimpleValueFactory.getInstance();
    private final Repository repository;

    RepositoryInfoHandler(Repository repository) {
        this.repository = repository;
    }

    static void requireGet(HttpExchange ex) {
        String m = ex.getRequestMethod();
        if (!m.equals("GET") && !m.equals("HEAD")) throw ApiException.methodNotAllowed(m);
    }

    void protocol(HttpExchange ex) throws IOException {
        requireGet(ex);
        Exchanges.sendText(ex, 200, PROTOCOL_VERSION);
    }

    void size(HttpExchange ex) throws IOException {
        requireGet(ex);
        Resource[] contexts = RdfValues.contexts(new Params(Exchanges.queryParams(ex)).all("context"));
        long size;
        try (RepositoryConnection conn = repository.getConnection()) {
            size = conn.size(contexts);
        }
        Exchanges.sendText(ex, 200, Long.toString(size));
    }

    void repositories(HttpExchange ex) throws IOException {
        requireGet(ex);
        MapBindingSet b = new MapBindingSet();
        String url = Exchanges.requestUrl(ex).replaceAll("/+$", "");
        b.addBinding("uri", VF.createIRI(url + "/" + StoreConfig.REPOSITORY_ID));
        b.addBinding("id", VF.createLiteral(StoreConfig.REPOSITORY_ID));
        b.addBinding("title", VF.createLiteral("Grasp planning knowledge base (LMDB store)"));
        b.addBinding("readable", VF.createLiteral(true));
        b.addBinding("writable", VF.createLiteral(true));
        table(ex, List.of("uri", "id", "title", "readable", "writable"), List.of(b));
    }

    void contexts(HttpExchange ex) throws IOException {
        requireGet(ex);
        List<BindingSet> rows = new ArrayList<>();
        try (RepositoryConnection conn = repository.getConnection();
             RepositoryResult<Resource> ids = conn.getContextIDs()) {
            for (Resource r : ids) {
                MapBindingSet b = new MapBindingSet();
                b.addBinding("contextID", r);
                rows.add(b);
            }
        }
        table(ex, List.of("contextID"), rows);
    }

    static void table(HttpExchange ex, List<String> vars, List<BindingSet> rows) throws IOException {
        var offer = ContentNegotiation.chooseOr406(ex.getRequestHeaders().getFirst("Accept"), Formats.TUPLE);
        TupleQueryResultFormat f = offer.value();
        ByteArrayOutputStream buf = new ByteArrayOutputStream();
        TupleQueryResultWriter w = Formats.tupleWriter(f, buf);
        w.startQueryResult(vars);
        for (BindingSet b : rows) w.handleSolution(b);
        w.endQueryResult();
        Exchanges.send(ex, 200, Formats.contentType(f, offer.contentType()), buf.toByteArray());
    }
}
