package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.model.base.CoreDatatype;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.RDFParseException;
import org.eclipse.rdf4j.rio.RDFParser;
import org.eclipse.rdf4j.rio.Rio;
import org.eclipse.rdf4j.rio.ntriples.NTriplesParser;
import org.eclipse.rdf4j.rio.trig.TriGParser;
import org.eclipse.rdf4j.rio.turtle.TurtleParser;

import java.io.IOException;
import java.util.function.Supplier;

/**
 * RDF4J's text parsers, made to say where an error lies. RDF4J's Turtle and TriG parsers know the line only, and
 * its N-Triples parser reports a character code as the column ("found: g [line 1, column 103]"): these subclasses
 * count what they read and unread, and remember where the value began whose literal failed its datatype check,
 * so that an upload is refused with the line and column of the fault. They check the datatypes themselves
 * ({@link #verify}); the other formats leave it to RDF4J ({@link RdfDocuments#parserConfig}).
 */
final class LocatingParsers {
    private LocatingParsers() {
    }

    /** A parser that knows where it failed. */
    interface Locating {
        /** The UTF-16 offset of the fault in the parsed text; -1 when unknown. */
        int errorOffset(String text);
    }

    /** The parser for the format: a locating one for Turtle, TriG and N-Triples, RDF4J's own otherwise. */
    static RDFParser create(RDFFormat format, ValueFactory vf) {
        if (format.equals(RDFFormat.TURTLE)) return new Turtle(vf);
        if (format.equals(RDFFormat.TRIG)) return new TriG(vf);
        if (format.equals(RDFFormat.NTRIPLES)) return new NTriples(vf);
        return Rio.createParser(format, vf);
    }

    /**
     * The datatype check of these parsers (instead of RDF4J's, which is 50 times slower on numbers; see
     * {@link WellTypedSail#isWellTyped}), with RDF4J's message.
     */
    private static void verify(String label, CoreDatatype datatype, IRI iri) {
        if (!WellTypedSail.isWellTyped(label, datatype, iri)) {
            throw new RDFParseException("'" + label + "' is not a valid value for datatype " + iri.stringValue());
        }
    }

    /** Where a Turtle-family parser is in its text, pushed-back characters accounted for. */
    private static final class Cursor {
        int offset;
        int valueStart = -1;
        int failedLiteral = -1;

        int read(int codePoint) {
            if (codePoint >= 0) offset += Character.charCount(codePoint);
            return codePoint;
        }

        void unread(int codePoint) {
            if (codePoint >= 0) offset -= Character.charCount(codePoint);
        }

        void unread(String s) {
            offset -= s.length();
        }

        /** A value starts here; returns the start of the enclosing one (a literal's datatype is a value too). */
        int enterValue() {
            int outer = valueStart;
            valueStart = offset;
            return outer;
        }

        int errorOffset() {
            return failedLiteral >= 0 ? failedLiteral : offset;
        }

        /** The parser's value, with where it starts known while it is read (a literal that fails points there). */
        Value value(ValueReading reading) throws IOException {
            int outer = enterValue();
            try {
                return reading.read();
            } finally {
                valueStart = outer;
            }
        }

        /** The literal the parser makes, once its label is checked against its datatype (null: no datatype). */
        Literal literal(String label, CoreDatatype datatype, IRI iri, Supplier<Literal> create) {
            try {
                if (iri != null) verify(label, datatype, iri);
                return create.get();
            } catch (RDFParseException e) {
                failedLiteral = valueStart;
                throw e;
            }
        }
    }

    private interface ValueReading {
        Value read() throws IOException;
    }

    static final class Turtle extends TurtleParser implements Locating {
        private final Cursor at = new Cursor();

        Turtle(ValueFactory vf) {
            super(vf);
        }

        @Override
        protected int readCodePoint() throws IOException {
            return at.read(super.readCodePoint());
        }

        @Override
        protected void unread(int codePoint) throws IOException {
            super.unread(codePoint);
            at.unread(codePoint);
        }

        @Override
        protected void unread(String string) throws IOException {
            super.unread(string);
            at.unread(string);
        }

        @Override
        protected Value parseValue() throws IOException {
            return at.value(super::parseValue);
        }

        @Override
        protected Literal createLiteral(String label, String lang, IRI datatype, long line, long column) {
            return at.literal(label, datatype == null ? null : CoreDatatype.from(datatype), datatype,
                    () -> super.createLiteral(label, lang, datatype, line, column));
        }

        @Override
        protected Literal createLiteral(String label, String lang, CoreDatatype datatype, long line, long column) {
            return at.literal(label, datatype, datatype == null ? null : datatype.getIri(),
                    () -> super.createLiteral(label, lang, datatype, line, column));
        }

        @Override
        public int errorOffset(String text) {
            return at.errorOffset();
        }
    }

    /** The same as {@link Turtle} for TriG (a subclass of RDF4J's Turtle parser, so the code is repeated). */
    static final class TriG extends TriGParser implements Locating {
        private final Cursor at = new Cursor();

        TriG(ValueFactory vf) {
            super(vf);
        }

        @Override
        protected int readCodePoint() throws IOException {
            return at.read(super.readCodePoint());
        }

        @Override
        protected void unread(int codePoint) throws IOException {
            super.unread(codePoint);
            at.unread(codePoint);
        }

        @Override
        protected void unread(String string) throws IOException {
            super.unread(string);
            at.unread(string);
        }

        @Override
        protected Value parseValue() throws IOException {
            return at.value(super::parseValue);
        }

        @Override
        protected Literal createLiteral(String label, String lang, IRI datatype, long line, long column) {
            return at.literal(label, datatype == null ? null : CoreDatatype.from(datatype), datatype,
                    () -> super.createLiteral(label, lang, datatype, line, column));
        }

        @Override
        protected Literal createLiteral(String label, String lang, CoreDatatype datatype, long line, long column) {
            return at.literal(label, datatype, datatype == null ? null : datatype.getIri(),
                    () -> super.createLiteral(label, lang, datatype, line, column));
        }

        @Override
        public int errorOffset(String text) {
            return at.errorOffset();
        }
    }

    /** N-Triples is read a line at a time: the position is the line's start plus the index in it. */
    static final class NTriples extends NTriplesParser implements Locating {
        private int objectStart = -1;
        private boolean literalFailed;
        private long lastLine = -1;
        private int lastIndex = -1;

        NTriples(ValueFactory vf) {
            super(vf);
        }

        @Override
        protected void parseObject() {
            objectStart = currentIndex;
            super.parseObject();
        }

        @Override
        protected Literal createLiteral(String label, String lang, IRI datatype, long line, long column) {
            try {
                if (datatype != null) verify(label, CoreDatatype.from(datatype), datatype);
                return super.createLiteral(label, lang, datatype, line, column);
            } catch (RDFParseException e) {
                literalFailed = true;
                throw e;
            }
        }

        @Override
        protected Literal createLiteral(String label, String lang, CoreDatatype datatype, long line, long column) {
            try {
                if (datatype != null) verify(label, datatype, datatype.getIri());
                return super.createLiteral(label, lang, datatype, line, column);
            } catch (RDFParseException e) {
                literalFailed = true;
                throw e;
            }
        }

        /** Where the parser was when it stopped: clear() (called as parse ends, also on failure) resets it. */
        @Override
        protected void clear() {
            lastLine = lineNo;
            lastIndex = currentIndex;
            super.clear();
        }

        @Override
        public int errorOffset(String text) {
            if (lastLine < 1) return -1;
            int start = 0;
            for (long line = 1; line < lastLine; line++) {
                start = text.indexOf('\n', start) + 1;
                if (start == 0) return -1;
            }
            int index = literalFailed ? objectStart : lastIndex;
            return index < 0 ? -1 : Math.min(start + index, text.length());
        }
    }
}
