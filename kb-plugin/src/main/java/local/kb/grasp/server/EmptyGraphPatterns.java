package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Resource;

import java.util.List;
import java.util.function.Supplier;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * {@code GRAPH ?g {}} answered as SPARQL 1.1 says (§18.6: one solution per named graph of the dataset),
 * which RDF4J does not: its parser turns the empty group into a single empty solution and forgets the graph
 * variable, so {@code SELECT ?name WHERE { GRAPH ?name {} }} (what rdflib's {@code Dataset.contexts()} sends)
 * answered one row without a graph instead of one row per graph.
 *
 * <p>The query text is rewritten before RDF4J parses it: {@code GRAPH ?g {}} becomes {@code VALUES ?g { <g1>
 * <g2> … }} over the named graphs, and {@code GRAPH <iri> {}} a test that the graph has a statement (a named
 * graph of this store exists while it holds statements). Strings, IRIs and comments are skipped, so text that
 * only looks like the pattern is left alone; a query without it is returned as it is.
 */
final class EmptyGraphPatterns {
    private EmptyGraphPatterns() {}

    /** GRAPH, a variable or an IRI or prefixed name, then an empty group (white space and comments inside). */
    private static final Pattern EMPTY_GRAPH = Pattern.compile(
            "(?i:GRAPH)(?![\\w:])(?:\\s|#[^\\n]*\\n)*([?$][A-Za-z0-9_\\u00B7\\u00C0-\\uFFFF]+|<[^<>\"{}|^`\\\\\\s]*>|[A-Za-z][\\w.\\-]*?:[\\w.\\-:%]*|:[\\w.\\-:%]*)"
                    + "(?:\\s|#[^\\n]*\\n)*\\{(?:\\s|#[^\\n]*\\n)*}");
    private static final Pattern IRI_REF = Pattern.compile("<[^<>\"{}|^`\\\\\\x00-\\x20]*>");

    /**
     * The query with every empty GRAPH pattern replaced; {@code namedGraphs} (asked once, only when needed):
     * the graphs a {@code GRAPH ?g} ranges over.
     */
    static String rewrite(String query, Supplier<List<Resource>> namedGraphs) {
        if (!containsIgnoreCase(query, "graph")) return query;
        StringBuilder out = null;
        List<Resource> graphs = null;
        int copied = 0;
        int i = 0;
        int n = query.length();
        while (i < n) {
            char c = query.charAt(i);
            if (c == '#') {
                int end = query.indexOf('\n', i);
                i = end < 0 ? n : end + 1;
            } else if (c == '"' || c == '\'') {
                i = endOfString(query, i);
            } else if (c == '<') {
                Matcher iri = IRI_REF.matcher(query).region(i, n);
                i = iri.lookingAt() ? iri.end() : i + 1;
            } else if ((c == 'g' || c == 'G') && wordStart(query, i)) {
                Matcher m = EMPTY_GRAPH.matcher(query).region(i, n);
                if (m.lookingAt()) {
                    if (out == null) out = new StringBuilder(query.length() + 64);
                    out.append(query, copied, i);
                    String term = m.group(1);
                    if (term.charAt(0) == '?' || term.charAt(0) == '$') {
                        if (graphs == null) graphs = namedGraphs.get();
                        out.append(values(term, graphs));
                    } else {
                        // one solution if the graph holds a statement, none otherwise
                        out.append("FILTER EXISTS { GRAPH ").append(term).append(" { ?kb_empty_graph_s ?kb_empty_graph_p ?kb_empty_graph_o } }");
                    }
                    i = m.end();
                    copied = i;
                } else {
                    i++;
                }
            } else {
                i++;
            }
        }
        if (out == null) return query;
        return out.append(query, copied, n).toString();
    }

    private static String values(String variable, List<Resource> graphs) {
        StringBuilder b = new StringBuilder("VALUES ").append(variable).append(" {");
        for (Resource g : graphs) {
            // a blank node cannot be written into a query; graphs are named by IRIs in this store
            if (g instanceof IRI iri) b.append(" <").append(iri.stringValue()).append('>');
        }
        return b.append(" }").toString();
    }

    private static boolean wordStart(String s, int i) {
        return i == 0 || !(Character.isLetterOrDigit(s.charAt(i - 1)) || s.charAt(i - 1) == '_' || s.charAt(i - 1) == ':'
                || s.charAt(i - 1) == '?' || s.charAt(i - 1) == '$');
    }

    /** The index after the string literal starting at {@code i} (short or long, either quote, escapes). */
    private static int endOfString(String s, int i) {
        char q = s.charAt(i);
        boolean isLong = s.startsWith(String.valueOf(q).repeat(3), i);
        int j = i + (isLong ? 3 : 1);
        while (j < s.length()) {
            char c = s.charAt(j);
            if (c == '\\') {
                j += 2;
            } else if (isLong ? s.startsWith(String.valueOf(q).repeat(3), j) : c == q) {
                return j + (isLong ? 3 : 1);
            } else if (!isLong && (c == '\n' || c == '\r')) {
                return j; // not a valid string: let the parser say so
            } else {
                j++;
            }
        }
        return j;
    }

    private static boolean containsIgnoreCase(String s, String word) {
        for (int i = 0; i + word.length() <= s.length(); i++) {
            if (s.regionMatches(true, i, word, 0, word.length())) return true;
        }
        return false;
    }
}
