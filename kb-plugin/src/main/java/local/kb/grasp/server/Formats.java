package local.kb.grasp.server;

import org.eclipse.rdf4j.query.resultio.BooleanQueryResultFormat;
import org.eclipse.rdf4j.query.resultio.QueryResultIO;
import org.eclipse.rdf4j.query.resultio.TupleQueryResultWriter;
import org.eclipse.rdf4j.query.resultio.TupleQueryResultFormat;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.RDFParserRegistry;
import org.eclipse.rdf4j.rio.RDFWriter;
import org.eclipse.rdf4j.rio.Rio;
import org.eclipse.rdf4j.rio.turtle.TurtleWriterSettings;

import java.io.OutputStream;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;

/** The result and RDF formats the endpoint offers, default first. */
final class Formats {
    private Formats() {
    }

    /**
     * SELECT results. CSV is the one lossy format (no datatypes or language tags, IRIs and strings look
     * alike): among formats of equal quality it comes last. Binary is what RDF4J's own client prefers.
     */
    static final List<ContentNegotiation.Offer<TupleQueryResultFormat>> TUPLE = List.of(
            offer(TupleQueryResultFormat.JSON),
            offer(TupleQueryResultFormat.SPARQL),
            offer(TupleQueryResultFormat.BINARY),
            offer(TupleQueryResultFormat.TSV),
            new ContentNegotiation.Offer<>(TupleQueryResultFormat.CSV.getMIMETypes(), TupleQueryResultFormat.CSV, false));

    /** ASK: JSON, XML, or plain "true"/"false" (value null). */
    static final List<ContentNegotiation.Offer<BooleanQueryResultFormat>> BOOLEAN = List.of(
            offer(BooleanQueryResultFormat.JSON),
            offer(BooleanQueryResultFormat.SPARQL),
            new ContentNegotiation.Offer<>(List.of("text/boolean", "text/plain"), null));

    /**
     * RDF (CONSTRUCT/DESCRIBE, statements, graphs). RDF/XML cannot write every predicate IRI (one without
     * a local name, e.g. {@code <urn:p>}): among formats of equal quality it comes last.
     */
    static final List<ContentNegotiation.Offer<RDFFormat>> RDF = List.of(
            offer(RDFFormat.TURTLE),
            offer(RDFFormat.NTRIPLES),
            offer(RDFFormat.NQUADS),
            offer(RDFFormat.TRIG),
            new ContentNegotiation.Offer<>(List.of("application/ld+json", "application/json"), RDFFormat.JSONLD),
            offer(RDFFormat.BINARY),
            new ContentNegotiation.Offer<>(RDFFormat.RDFXML.getMIMETypes(), RDFFormat.RDFXML, false));

    private static <F extends org.eclipse.rdf4j.common.lang.FileFormat> ContentNegotiation.Offer<F> offer(F f) {
        List<String> mimes = new ArrayList<>(f.getMIMETypes());
        return new ContentNegotiation.Offer<>(mimes, f);
    }

    /**
     * A writer that writes every term as stored: Rio's Turtle and TriG writers abbreviate numbers by
     * default, which rewrites lexical forms ({@code "0.0"^^xsd:double} becomes {@code 0.0E0}), so a
     * client's isomorphism check, or a restored backup, would not give back what was uploaded.
     */
    static RDFWriter writer(RDFFormat format, OutputStream out) {
        RDFWriter writer = Rio.createWriter(format, out);
        writer.getWriterConfig().set(TurtleWriterSettings.ABBREVIATE_NUMBERS, false);
        return writer;
    }

    /** A writer of SELECT results that writes every term as stored (see {@link TermFaithfulTsvWriter}). */
    static TupleQueryResultWriter tupleWriter(TupleQueryResultFormat format, OutputStream out) {
        if (format.equals(TupleQueryResultFormat.TSV)) return new TermFaithfulTsvWriter(out);
        return QueryResultIO.createTupleWriter(format, out);
    }

    /** Content-Type header value for a format (with charset where the format is text). */
    static String contentType(org.eclipse.rdf4j.common.lang.FileFormat f, String mime) {
        return f != null && f.hasCharset() ? mime + "; charset=UTF-8" : mime;
    }

    /** The RDF parser format for a request Content-Type ("" → empty). */
    static Optional<RDFFormat> parserFormat(String mediaType) {
        if (mediaType.isEmpty()) return Optional.empty();
        String m = mediaType.toLowerCase(Locale.ROOT);
        if (m.equals("application/json")) return Optional.of(RDFFormat.JSONLD);
        if (m.equals("text/plain")) return Optional.of(RDFFormat.NTRIPLES);
        return RDFParserRegistry.getInstance().getFileFormatForMIMEType(m);
    }

    static ApiException unsupportedMediaType(String mediaType) {
        return new ApiException(415, ErrorResponses.UNSUPPORTED_FILE_FORMAT, "unsupported Content-Type '" + mediaType + "'; send text/turtle, "
                + "application/rdf+xml, application/n-triples, application/n-quads, application/ld+json, "
                + "application/trig or application/x-binary-rdf", -1, -1);
    }
}
