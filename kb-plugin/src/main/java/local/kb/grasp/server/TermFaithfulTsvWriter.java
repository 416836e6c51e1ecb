package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.vocabulary.XSD;
import org.eclipse.rdf4j.query.resultio.text.tsv.SPARQLResultsTSVWriter;

import java.io.IOException;
import java.io.OutputStream;
import java.util.regex.Pattern;

/**
 * SPARQL TSV results with every literal as stored. RDF4J's TSV writer normalises numbers
 * ({@code "0.0"^^xsd:double} becomes {@code 0.0E0}, {@code "007"^^xsd:integer} becomes {@code 7}), so a
 * client reading the result does not get the stored term back. Here a number is written bare only when its
 * lexical form is already one that Turtle reads back as the same literal; otherwise, like every other
 * literal, in full ({@code "lexical"^^<datatype>}, {@code "text"@lang}). Booleans are always written in
 * full: Turtle reads a bare {@code true} as a boolean, but RDF4J's TSV parser reads it as a plain string
 * (its client, asking for TSV, got {@code "true"} back for {@code "true"^^xsd:boolean}).
 */
final class TermFaithfulTsvWriter extends SPARQLResultsTSVWriter {
    private static final Pattern INTEGER = Pattern.compile("[+-]?[0-9]+");
    private static final Pattern DECIMAL = Pattern.compile("[+-]?[0-9]*\\.[0-9]+");
    private static final Pattern DOUBLE = Pattern.compile("[+-]?([0-9]+\\.[0-9]*|\\.[0-9]+|[0-9]+)[eE][+-]?[0-9]+");

    TermFaithfulTsvWriter(OutputStream out) {
        super(out);
    }

    @Override
    protected void writeValue(Value value) throws IOException {
        if (!(value instanceof Literal literal)) {
            super.writeValue(value);
            return;
        }
        String label = literal.getLabel();
        IRI datatype = literal.getDatatype();
        if (bareInTurtle(label, datatype)) {
            writer.write(label);
            return;
        }
        writer.write('"');
        writer.write(escape(label));
        writer.write('"');
        if (literal.getLanguage().isPresent()) {
            writer.write('@');
            writer.write(literal.getLanguage().get());
        } else if (!XSD.STRING.equals(datatype)) {
            writer.write("^^<");
            writer.write(datatype.stringValue());
            writer.write('>');
        }
    }

    /** A lexical form that Turtle's short number syntax (and RDF4J's TSV parser) gives back unchanged with the same datatype. */
    private static boolean bareInTurtle(String label, IRI datatype) {
        if (XSD.INTEGER.equals(datatype)) return INTEGER.matcher(label).matches();
        if (XSD.DECIMAL.equals(datatype)) return DECIMAL.matcher(label).matches();
        if (XSD.DOUBLE.equals(datatype)) return DOUBLE.matcher(label).matches();
        return false;
    }

    /** The escapes of the TSV results format (a tab or a line break would break the row). */
    private static String escape(String s) {
        StringBuilder b = new StringBuilder(s.length() + 8);
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '\\' -> b.append("\\\\");
                case '\t' -> b.append("\\t");
                case '\n' -> b.append("\\n");
                case '\r' -> b.append("\\r");
                case '"' -> b.append("\\\"");
                default -> b.append(c);
            }
        }
        return b.toString();
    }
}
