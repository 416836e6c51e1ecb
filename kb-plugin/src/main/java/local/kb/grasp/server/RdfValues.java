package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.rio.helpers.NTriplesUtil;

import java.util.List;

/** Values in request parameters, N-Triples encoded as in the RDF4J protocol ({@code <iri>}, {@code "lit"^^<dt>}, {@code _:b}). */
final class RdfValues {
    private static final ValueFactory VF = SimpleValueFactory.getInstance();

    private RdfValues() {
    }

    static Resource resource(String name, String v) {
        if (v == null || v.isEmpty()) return null;
        try {
            return checked(name, NTriplesUtil.parseResource(v.trim(), VF));
        } catch (IllegalArgumentException e) {
            throw ApiException.badRequest("parameter '" + name + "' is not an N-Triples IRI or blank node: " + v);
        }
    }

    static IRI iri(String name, String v) {
        if (v == null || v.isEmpty()) return null;
        try {
            return checked(name, NTriplesUtil.parseURI(v.trim(), VF));
        } catch (IllegalArgumentException e) {
            throw ApiException.badRequest("parameter '" + name + "' is not an N-Triples IRI (<...>): " + v);
        }
    }

    static Value value(String name, String v) {
        if (v == null || v.isEmpty()) return null;
        try {
            return checked(name, NTriplesUtil.parseValue(v.trim(), VF));
        } catch (IllegalArgumentException e) {
            throw ApiException.badRequest("parameter '" + name + "' is not an N-Triples value: " + v);
        }
    }

    /** The value itself when it is not an IRI or a valid absolute one; else 400. */
    private static <V extends Value> V checked(String name, V value) {
        if (value instanceof IRI iri && !isAbsoluteIri(iri.stringValue())) throw invalidIri(name, "<" + iri.stringValue() + ">");
        return value;
    }

    private static ApiException invalidIri(String name, String v) {
        return ApiException.badRequest("parameter '" + name + "' is not an absolute IRI (a scheme such as http: or "
                + "urn:, then no spaces, controls or any of <>\"{}|\\^`): " + v);
    }

    /**
     * Whether {@code s} is an absolute IRI in the sense of RFC 3987: {@code scheme ":" rest}, the rest free of
     * spaces, control characters and {@code <>"{}|\^`}, percent signs followed by two hex digits, at most one
     * {@code #}. (Not a full grammar check: enough that nothing the store holds breaks a Turtle or SPARQL writer.)
     */
    static boolean isAbsoluteIri(String s) {
        int colon = s.indexOf(':');
        if (colon < 1 || !isAsciiLetter(s.charAt(0))) return false;
        for (int i = 1; i < colon; i++) {
            char c = s.charAt(i);
            boolean ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
            if (!ok) return false;
        }
        boolean fragment = false;
        for (int i = colon + 1; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c <= 0x20 || (c >= 0x7f && c <= 0x9f) || "<>\"{}|\\^`".indexOf(c) >= 0) return false;
            if (c == '%' && (i + 2 >= s.length() || !isHex(s.charAt(i + 1)) || !isHex(s.charAt(i + 2)))) return false;
            if (c == '#') {
                if (fragment) return false;
                fragment = true;
            }
        }
        return true;
    }

    private static boolean isAsciiLetter(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    }

    private static boolean isHex(char c) {
        return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
    }

    /** The {@code context} parameters: "null" = the default graph; none = all graphs (empty array). */
    static Resource[] contexts(List<String> values) {
        Resource[] out = new Resource[values.size()];
        for (int i = 0; i < out.length; i++) {
            String v = values.get(i).trim();
            out[i] = v.equals("null") ? null : resource("context", v);
            if (out[i] == null && !v.equals("null")) throw ApiException.badRequest("empty 'context' parameter");
        }
        return out;
    }

    /** A graph IRI as the Graph Store protocol gives it: plain ({@code http://...}) or in angle brackets. */
    static IRI graphIri(String v) {
        String s = v.trim();
        if (s.startsWith("<") && s.endsWith(">")) s = s.substring(1, s.length() - 1);
        if (!isAbsoluteIri(s)) throw invalidIri("graph", v);
        return VF.createIRI(s);
    }
}
