package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.base.CoreDatatype;
import org.eclipse.rdf4j.model.datatypes.XMLDatatypeUtil;
import org.eclipse.rdf4j.sail.Sail;
import org.eclipse.rdf4j.sail.SailConnection;
import org.eclipse.rdf4j.sail.SailException;
import org.eclipse.rdf4j.sail.UpdateContext;
import org.eclipse.rdf4j.sail.helpers.SailConnectionWrapper;
import org.eclipse.rdf4j.sail.helpers.SailWrapper;

/**
 * The store holds only well-typed literals: a statement whose object is an XSD-typed literal with a lexical form
 * its datatype does not allow ({@code "abc"^^xsd:double}, {@code ""^^xsd:integer}) is refused, whatever adds it
 * (a SPARQL update's {@code INSERT DATA} or {@code STRDT}, an upload). Such a literal would make later queries
 * fail when they compare or compute with it. Uploads are checked by the parser first, which knows the line and
 * column ({@link RdfDocuments}); this is the check for everything else.
 */
final class WellTypedSail extends SailWrapper {

    /** A statement with an ill-typed literal; nothing of its transaction is applied (it is rolled back). */
    static final class IllTypedLiteralException extends SailException {
        IllTypedLiteralException(Literal literal) {
            super("'" + literal.getLabel() + "' is not a valid value for datatype " + literal.getDatatype().stringValue());
        }
    }

    WellTypedSail(Sail base) {
        super(base);
    }

    @Override
    public SailConnection getConnection() throws SailException {
        return new SailConnectionWrapper(super.getConnection()) {
            @Override
            public void addStatement(Resource subj, IRI pred, Value obj, Resource... contexts) throws SailException {
                check(obj);
                super.addStatement(subj, pred, obj, contexts);
            }

            @Override
            public void addStatement(UpdateContext op, Resource subj, IRI pred, Value obj, Resource... contexts)
                    throws SailException {
                check(obj);
                super.addStatement(op, subj, pred, obj, contexts);
            }
        };
    }

    static void check(Value obj) {
        if (obj instanceof Literal literal && !isWellTyped(literal.getLabel(), literal.getCoreDatatype(), literal.getDatatype())) {
            throw new IllTypedLiteralException(literal);
        }
    }

    /**
     * Whether the lexical form is valid for the datatype: XSD datatypes by RDF4J's {@link XMLDatatypeUtil}, any
     * other datatype is accepted. The forms that make up most of a part's data ({@code 12}, {@code -0.5},
     * {@code 1.5E-3}, {@code true}) are recognised first by a plain scan: XMLDatatypeUtil's regular expressions
     * cost about 1.5 µs a literal, half the time of parsing a part with 80,000 coordinates.
     */
    static boolean isWellTyped(String label, CoreDatatype datatype, IRI iri) {
        if (!datatype.isXSDDatatype()) return true;
        // (short forms only: XMLDatatypeUtil refuses some numbers out of range, e.g. 1E999 as double, 1E39 as float)
        boolean plain = label.length() <= 20 && switch ((CoreDatatype.XSD) datatype) {
            case STRING -> true;
            case INTEGER -> isNumber(label, false, 0);
            case DECIMAL -> isNumber(label, true, 0);
            case DOUBLE -> isNumber(label, true, 2);
            case FLOAT -> isNumber(label, true, 1);
            case BOOLEAN -> label.equals("true") || label.equals("false") || label.equals("1") || label.equals("0");
            default -> false;
        };
        return plain || datatype == CoreDatatype.XSD.STRING || XMLDatatypeUtil.isValidValue(label, iri);
    }

    /** {@code [+-]?digits(.digits)?([eE][+-]?digits)?}, a fraction if allowed, an exponent of at most the digits given. */
    private static boolean isNumber(String s, boolean fraction, int exponentDigits) {
        int i = 0;
        int n = s.length();
        if (i < n && (s.charAt(i) == '+' || s.charAt(i) == '-')) i++;
        int digits = skipDigits(s, i);
        if (digits == i) return false;
        i = digits;
        if (fraction && i < n && s.charAt(i) == '.') {
            digits = skipDigits(s, i + 1);
            if (digits == i + 1) return false;
            i = digits;
        }
        if (exponentDigits > 0 && i < n && (s.charAt(i) == 'e' || s.charAt(i) == 'E')) {
            i++;
            if (i < n && (s.charAt(i) == '+' || s.charAt(i) == '-')) i++;
            digits = skipDigits(s, i);
            if (digits == i || digits - i > exponentDigits) return false;
            i = digits;
        }
        return i == n;
    }

    private static int skipDigits(String s, int i) {
        while (i < s.length() && s.charAt(i) >= '0' && s.charAt(i) <= '9') i++;
        return i;
    }
}
