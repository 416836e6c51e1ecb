package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.query.Dataset;
import org.eclipse.rdf4j.query.algebra.UpdateExpr;
import org.eclipse.rdf4j.query.impl.SimpleDataset;
import org.eclipse.rdf4j.query.parser.ParsedUpdate;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The request parameters of the SPARQL 1.1 Protocol and the RDF4J REST API that change what a query or
 * update means: the dataset ({@code default-graph-uri}, {@code named-graph-uri}; for updates
 * {@code using-graph-uri}, {@code using-named-graph-uri} and RDF4J's {@code remove-graph-uri},
 * {@code insert-graph-uri}), variable bindings ({@code $name=<N-Triples value>}) and {@code queryLn}.
 * Each is applied or refused with 400; none is ignored, since a client that sends one and gets the
 * answer for the whole store takes a wrong answer for a right one.
 */
final class ProtocolParameters {
    static final String BINDING_PREFIX = "$";

    private ProtocolParameters() {
    }

    /** {@code queryLn}: SPARQL only (any case); anything else is 400 (RDF4J's "UNSUPPORTED QUERY LANGUAGE"). */
    static void requireSparql(Params p) {
        String ln = p.first("queryLn");
        if (ln != null && !ln.isBlank() && !ln.trim().equalsIgnoreCase("sparql")) {
            throw new ApiException(400, "UNSUPPORTED QUERY LANGUAGE",
                    "query language '" + ln + "' is not supported; this store speaks SPARQL", -1, -1);
        }
    }

    /** The query's dataset from {@code default-graph-uri} / {@code named-graph-uri}; null when neither is given. */
    static Dataset queryDataset(Params p) {
        for (String update : List.of("using-graph-uri", "using-named-graph-uri", "remove-graph-uri", "insert-graph-uri")) {
            if (p.has(update)) {
                throw ApiException.badRequest("parameter '" + update + "' belongs to updates; a query's dataset is "
                        + "given with 'default-graph-uri' and 'named-graph-uri'");
            }
        }
        List<String> dflt = p.all("default-graph-uri");
        List<String> named = p.all("named-graph-uri");
        if (dflt.isEmpty() && named.isEmpty()) return null;
        SimpleDataset d = new SimpleDataset();
        for (String g : dflt) d.addDefaultGraph(graph("default-graph-uri", g));
        for (String g : named) d.addNamedGraph(graph("named-graph-uri", g));
        return d;
    }

    /**
     * The update's dataset from {@code using-graph-uri} / {@code using-named-graph-uri} (SPARQL 1.1 Protocol)
     * and {@code remove-graph-uri} / {@code insert-graph-uri} (RDF4J); null when none is given. SPARQL 1.1
     * Protocol §2.2.3: supplying the USING parameters for an update that has its own USING, USING NAMED or
     * WITH clause is an error.
     */
    static Dataset updateDataset(Params p, ParsedUpdate parsed) {
        for (String query : List.of("default-graph-uri", "named-graph-uri")) {
            if (p.has(query)) {
                throw ApiException.badRequest("parameter '" + query + "' belongs to queries; an update's dataset is "
                        + "given with 'using-graph-uri' and 'using-named-graph-uri' (SPARQL 1.1 Protocol 2.2)");
            }
        }
        List<String> using = p.all("using-graph-uri");
        List<String> usingNamed = p.all("using-named-graph-uri");
        List<String> remove = p.all("remove-graph-uri");
        List<String> insert = p.all("insert-graph-uri");
        if (using.isEmpty() && usingNamed.isEmpty() && remove.isEmpty() && insert.isEmpty()) return null;
        if ((!using.isEmpty() || !usingNamed.isEmpty()) && hasOwnDataset(parsed)) {
            throw ApiException.badRequest("the update has its own USING, USING NAMED or WITH clause: it cannot "
                    + "be combined with the parameters 'using-graph-uri' or 'using-named-graph-uri' "
                    + "(SPARQL 1.1 Protocol, section 2.2.3)");
        }
        if (insert.size() > 1) throw ApiException.badRequest("give at most one 'insert-graph-uri'");
        SimpleDataset d = new SimpleDataset();
        for (String g : using) d.addDefaultGraph(graph("using-graph-uri", g));
        for (String g : usingNamed) d.addNamedGraph(graph("using-named-graph-uri", g));
        for (String g : remove) d.addDefaultRemoveGraph(graph("remove-graph-uri", g));
        if (!insert.isEmpty()) d.setDefaultInsertGraph(graph("insert-graph-uri", insert.get(0)));
        return d;
    }

    private static boolean hasOwnDataset(ParsedUpdate parsed) {
        for (Map.Entry<UpdateExpr, Dataset> e : parsed.getDatasetMapping().entrySet()) {
            Dataset d = e.getValue();
            if (d != null && (!d.getDefaultGraphs().isEmpty() || !d.getNamedGraphs().isEmpty()
                    || d.getDefaultInsertGraph() != null || !d.getDefaultRemoveGraphs().isEmpty())) {
                return true;
            }
        }
        return false;
    }

    /** A graph IRI: absolute, plain or in angle brackets; {@code null} (RDF4J) = the default graph. */
    private static IRI graph(String name, String value) {
        String v = value.trim();
        if (v.equals("null")) return null;
        if (v.startsWith("<") && v.endsWith(">")) v = v.substring(1, v.length() - 1);
        if (v.isEmpty() || !v.contains(":") || v.chars().anyMatch(c -> c <= ' ' || c == '<' || c == '>' || c == '"')) {
            throw ApiException.badRequest("parameter '" + name + "' must be an absolute IRI: " + value);
        }
        try {
            return SimpleValueFactory.getInstance().createIRI(v);
        } catch (IllegalArgumentException e) {
            throw ApiException.badRequest("parameter '" + name + "' must be an absolute IRI: " + value);
        }
    }

    /** {@code $name=value} parameters (RDF4J: the value N-Triples encoded), in request order. */
    static Map<String, Value> bindings(Params p) {
        Map<String, Value> out = new LinkedHashMap<>();
        for (String name : p.names()) {
            if (!name.startsWith(BINDING_PREFIX)) continue;
            String var = name.substring(BINDING_PREFIX.length());
            if (var.isEmpty() || !var.matches("[A-Za-z0-9_\\u00B7\\u00C0-\\uFFFF]+")) {
                throw ApiException.badRequest("parameter '" + name + "' does not name a variable");
            }
            List<String> values = p.all(name);
            if (values.size() != 1) throw ApiException.badRequest("give one value for the binding '" + name + "'");
            Value v = RdfValues.value(name, values.get(0));
            if (v == null) throw ApiException.badRequest("the binding '" + name + "' has no value");
            out.put(var, v);
        }
        return out;
    }

    /** {@code baseURI}: plain, or N-Triples encoded as RDF4J's client sends it for uploads ({@code <iri>}). */
    static String baseUri(Params p) {
        String b = p.first("baseURI");
        if (b == null || b.isBlank()) return null;
        b = b.trim();
        return b.startsWith("<") && b.endsWith(">") ? b.substring(1, b.length() - 1) : b;
    }
}
