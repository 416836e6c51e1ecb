package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.ByteArrayInputStream;
import java.net.URI;
import java.net.URLEncoder;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.util.List;

import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.resultio.helpers.QueryResultCollector;
import org.eclipse.rdf4j.query.resultio.sparqljson.SPARQLResultsJSONParser;

/** The product's files sent as the GUI sends them: a query as a form POST (SPARQL JSON back), an update as its body. */
final class SparqlOverHttp {
    private static final HttpClient HTTP = HttpClient.newHttpClient();

    private SparqlOverHttp() {
    }

    /** {@code POST base/repositories/kb}; the rows, asserting 200. */
    static List<BindingSet> select(URI base, String query) throws Exception {
        HttpResponse<byte[]> response = HTTP.send(HttpRequest.newBuilder(base.resolve("/repositories/kb"))
                .header("Content-Type", "application/x-www-form-urlencoded")
                .header("Accept", "application/sparql-results+json")
                .POST(HttpRequest.BodyPublishers.ofString("query=" + URLEncoder.encode(query, StandardCharsets.UTF_8))).build(),
                HttpResponse.BodyHandlers.ofByteArray());
        assertEquals(200, response.statusCode(), new String(response.body(), StandardCharsets.UTF_8));
        SPARQLResultsJSONParser parser = new SPARQLResultsJSONParser();
        QueryResultCollector collector = new QueryResultCollector();
        parser.setQueryResultHandler(collector);
        parser.parseQueryResult(new ByteArrayInputStream(response.body()));
        return collector.getBindingSets();
    }

    /** {@code POST base/repositories/kb/statements} with an update, asserting 204. */
    static void update(URI base, String update) throws Exception {
        HttpResponse<String> response = HTTP.send(HttpRequest.newBuilder(base.resolve("/repositories/kb/statements"))
                .header("Content-Type", "application/sparql-update")
                .POST(HttpRequest.BodyPublishers.ofString(update)).build(), HttpResponse.BodyHandlers.ofString());
        assertEquals(204, response.statusCode(), response.body());
    }
}
