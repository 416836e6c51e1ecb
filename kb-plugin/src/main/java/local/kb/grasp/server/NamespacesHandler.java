package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import org.eclipse.rdf4j.model.Namespace;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.impl.MapBindingSet;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.RepositoryResult;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;

/**
 * The namespace declarations (RDF4J REST API): {@code GET|DELETE /repositories/kb/namespaces} (all of them),
 * {@code GET|PUT|DELETE /repositories/kb/namespaces/{prefix}} (one; PUT's body is the namespace IRI).
 */
final class NamespacesHandler {
    private final Repository repository;
    private final StoreConfig config;

    NamespacesHandler(Repository repository, StoreConfig config) {
        this.repository = repository;
        this.config = config;
    }

    void all(HttpExchange ex) throws IOException {
        switch (ex.getRequestMethod()) {
            case "GET", "HEAD" -> list(ex);
            case "DELETE" -> {
                Transactions.write(repository, conn -> {
                    conn.clearNamespaces();
                    return null;
                });
                Exchanges.noContent(ex, 204);
            }
            default -> throw ApiException.methodNotAllowed(ex.getRequestMethod());
        }
    }

    /** @param prefix the path segment after {@code namespaces/} (decoded) */
    void one(HttpExchange ex, String prefix) throws IOException {
        checkPrefix(prefix);
        switch (ex.getRequestMethod()) {
            case "GET", "HEAD" -> {
                String name;
                try (RepositoryConnection conn = repository.getConnection()) {
                    name = conn.getNamespace(prefix);
                }
                if (name == null) throw ApiException.notFound("no namespace is declared for the prefix '" + prefix + "'");
                Exchanges.sendText(ex, 200, name);
            }
            case "PUT", "POST" -> {
                String name = new String(Exchanges.readBody(ex, config.maxBodyBytes()), Exchanges.charset(ex)).trim();
                if (name.startsWith("<") && name.endsWith(">")) name = name.substring(1, name.length() - 1);
                checkNamespace(name);
                String ns = name;
                Transactions.write(repository, conn -> {
                    conn.setNamespace(prefix, ns);
                    return null;
                });
                Exchanges.noContent(ex, 204);
            }
            case "DELETE" -> {
                Transactions.write(repository, conn -> {
                    conn.removeNamespace(prefix);
                    return null;
                });
                Exchanges.noContent(ex, 204);
            }
            default -> throw ApiException.methodNotAllowed(ex.getRequestMethod());
        }
    }

    private void list(HttpExchange ex) throws IOException {
        List<BindingSet> rows = new ArrayList<>();
        var vf = SimpleValueFactory.getInstance();
        try (RepositoryConnection conn = repository.getConnection();
             RepositoryResult<Namespace> ns = conn.getNamespaces()) {
            for (Namespace n : ns) {
                MapBindingSet b = new MapBindingSet();
                b.addBinding("prefix", vf.createLiteral(n.getPrefix()));
                b.addBinding("namespace", vf.createLiteral(n.getName()));
                rows.add(b);
            }
        }
        RepositoryInfoHandler.table(ex, List.of("prefix", "namespace"), rows);
    }

    /** A Turtle/SPARQL prefix name (PN_PREFIX), so that what is stored can be written back. */
    private static void checkPrefix(String p) {
        if (!p.matches("[\\p{L}_][\\p{L}\\p{N}_\\-.\\u00B7]*") || p.endsWith(".")) {
            throw ApiException.badRequest("'" + p + "' is not a prefix name (letters, digits, '_', '-', '.')");
        }
    }

    private static void checkNamespace(String name) {
        if (name.isEmpty() || !name.contains(":") || name.chars().anyMatch(c -> c <= ' ' || c == '<' || c == '>' || c == '"')) {
            throw ApiException.badRequest("the body must be the namespace's absolute IRI, e.g. http://example.org/ns#");
        }
    }
}
