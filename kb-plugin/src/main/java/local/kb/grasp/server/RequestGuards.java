package local.kb.grasp.server;

import org.eclipse.rdf4j.query.MalformedQueryException;
import org.eclipse.rdf4j.query.QueryLanguage;
import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.query.algebra.FunctionCall;
import org.eclipse.rdf4j.query.algebra.Load;
import org.eclipse.rdf4j.query.algebra.QueryModelNode;
import org.eclipse.rdf4j.query.algebra.Service;
import org.eclipse.rdf4j.query.algebra.UpdateExpr;
import org.eclipse.rdf4j.query.algebra.helpers.AbstractQueryModelVisitor;
import org.eclipse.rdf4j.query.parser.ParsedQuery;
import org.eclipse.rdf4j.query.parser.ParsedUpdate;
import org.eclipse.rdf4j.query.parser.QueryParserUtil;

/**
 * Parses SPARQL and refuses what would make the store reach out to the network: {@code SERVICE}
 * (federation) in queries and updates, {@code LOAD} in updates. Decided on the parsed algebra.
 */
final class RequestGuards {
    static final String SERVICE_REFUSED =
            "SERVICE (federated query) is not allowed on this endpoint: the store does not contact other servers";
    static final String LOAD_REFUSED =
            "LOAD is not allowed on this endpoint: upload RDF with POST /repositories/kb/statements instead";

    private RequestGuards() {
    }

    /** Parses the query (400 with line/column when malformed) and rejects SERVICE (400). */
    static ParsedQuery parseQuery(String query, String baseUri) {
        ParsedQuery parsed;
        try {
            parsed = QueryParserUtil.parseQuery(QueryLanguage.SPARQL, query, baseUri);
        } catch (MalformedQueryException e) {
            throw syntaxError(e, query);
        }
        reject(parsed.getTupleExpr());
        return parsed;
    }

    /** Parses the update (400 with line/column when malformed) and rejects SERVICE and LOAD (400). */
    static ParsedUpdate parseUpdate(String update, String baseUri) {
        ParsedUpdate parsed;
        try {
            parsed = QueryParserUtil.parseUpdate(QueryLanguage.SPARQL, update, baseUri);
        } catch (MalformedQueryException e) {
            throw syntaxError(e, update);
        }
        for (UpdateExpr expr : parsed.getUpdateExprs()) reject(expr);
        return parsed;
    }

    /** 400 with line/column; "unexpected end of file" errors get the position of the end of the text. */
    private static ApiException syntaxError(MalformedQueryException e, String text) {
        ApiException api = ErrorResponses.toApi(e, 0);
        String msg = String.valueOf(e.getMessage()).toLowerCase(java.util.Locale.ROOT);
        if (api.line < 0 && (msg.contains("end of file") || msg.contains("<eof>") || msg.contains("closing brace missing"))) {
            String[] lines = text.split("\r?\n", -1);
            return new ApiException(400, api.errorType, api.getMessage(), lines.length, lines[lines.length - 1].length() + 1);
        }
        return api;
    }

    /** Whether an operation of the update calls the function {@code function}. */
    static boolean calls(ParsedUpdate parsed, IRI function) {
        String uri = function.stringValue();
        boolean[] found = {false};
        for (UpdateExpr expr : parsed.getUpdateExprs()) {
            expr.visit(new AbstractQueryModelVisitor<RuntimeException>() {
                @Override
                public void meet(FunctionCall call) {
                    if (uri.equals(call.getURI())) found[0] = true;
                    super.meet(call);
                }
            });
        }
        return found[0];
    }

    private static void reject(QueryModelNode node) {
        node.visit(new AbstractQueryModelVisitor<RuntimeException>() {
            @Override
            public void meet(Service service) {
                throw ApiException.badRequest(SERVICE_REFUSED);
            }

            @Override
            public void meet(Load load) {
                throw ApiException.badRequest(LOAD_REFUSED);
            }
        });
    }
}
