package local.kb.grasp.server;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Statement;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.util.RDFInserter;
import org.eclipse.rdf4j.rio.ParserConfig;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.RDFHandler;
import org.eclipse.rdf4j.rio.RDFHandlerException;
import org.eclipse.rdf4j.rio.RDFParseException;
import org.eclipse.rdf4j.rio.RDFParser;
import org.eclipse.rdf4j.rio.Rio;
import org.eclipse.rdf4j.rio.helpers.AbstractRDFHandler;
import org.eclipse.rdf4j.rio.helpers.BasicParserSettings;
import org.eclipse.rdf4j.rio.jsonld.JSONLDSettings;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.Charset;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.Locale;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Adds an RDF document (an upload, an ontology file) to a connection, refusing what the store must never hold;
 * every refusal is a 400 with the line and column of the fault:
 * <ul>
 * <li>bytes that are not text in the document's charset (UTF-8 unless the request declares another). RDF/XML
 * goes to the XML parser as bytes: it decodes by the XML declaration and locates bad bytes itself;</li>
 * <li>literals that are not valid for their XSD datatype ({@code "abc"^^xsd:double}, and the
 * {@code ""^^xsd:integer} RDF4J's Turtle parser makes of a missing object followed by a line break): RDF4J's
 * datatype verification, which also sees to it that queries never meet a literal they cannot read;</li>
 * <li>remote JSON-LD contexts: never fetched (the server fetches no URLs; RDF4J's default list of allowed
 * contexts is emptied).</li>
 * </ul>
 * The position comes from the parser where it knows it (RDF/XML), from {@link LocatingParsers} for Turtle, TriG
 * and N-Triples, from Jackson for JSON-LD, and is the end of the text when the document ended too early.
 */
final class RdfDocuments {
    private static final Pattern INVALID_VALUE = Pattern.compile("^'(.*)' is not a valid value for datatype (\\S+)$", Pattern.DOTALL);
    private static final Pattern UNRECOGNIZED_TOKEN = Pattern.compile("^Unrecognized token '([^']*)'");
    private static final String XSD_INTEGER = "http://www.w3.org/2001/XMLSchema#integer";

    private RdfDocuments() {
    }

    /** Adds the document's statements to the connection (in its transaction), in the given contexts. */
    static void add(RepositoryConnection conn, byte[] body, Charset charset, RDFFormat format, String base,
                    Resource... contexts) {
        add(conn, body, charset, format, base, false, contexts);
    }

    /**
     * As {@link #add(RepositoryConnection, byte[], Charset, RDFFormat, String, Resource...)}; with
     * {@code preserveNodeIds} blank nodes keep the document's labels (RDF4J's {@code preserveNodeId} parameter:
     * its client names a blank node in one request and asks for it in the next).
     */
    static void add(RepositoryConnection conn, byte[] body, Charset charset, RDFFormat format, String base,
                    boolean preserveNodeIds, Resource... contexts) {
        RDFInserter inserter = new RDFInserter(conn);
        inserter.enforceContext(contexts);
        inserter.setPreserveBNodeIDs(preserveNodeIds);
        try {
            parse(body, charset, format, base, preserveNodeIds, conn.getValueFactory(), inserter);
        } catch (RDFHandlerException e) {
            // the store refused a statement (RDFInserter wraps what the connection throws)
            if (e.getCause() instanceof RuntimeException r) throw r;
            throw e;
        }
    }

    /**
     * Parses the document into {@code handler} with the same checks as {@link #add} (a REST transaction's ADD
     * and DELETE parse into a model first, so that a malformed body changes nothing in the transaction).
     */
    static void parse(byte[] body, Charset charset, RDFFormat format, String base, boolean preserveNodeIds,
                      ValueFactory values, RDFHandler handler) {
        // RDF4J's client sends gzip and zip files as they are (RepositoryConnection.add unpacks them)
        if (CompressedDocuments.isGzip(body)) body = CompressedDocuments.gunzip(body);
        if (CompressedDocuments.isZip(body)) {
            handler.startRDF();
            RDFHandler entries = new AbstractRDFHandler() {
                @Override public void handleStatement(Statement st) { handler.handleStatement(st); }
                @Override public void handleNamespace(String prefix, String uri) { handler.handleNamespace(prefix, uri); }
            };
            for (CompressedDocuments.Entry e : CompressedDocuments.unzip(body)) {
                RDFFormat entryFormat = Rio.getParserFormatForFileName(e.name()).orElse(format);
                parse(e.bytes(), charset, entryFormat, base, preserveNodeIds, values, entries);
            }
            handler.endRDF();
            return;
        }
        RDFParser parser = LocatingParsers.create(format, values);
        ParserConfig config = parserConfig(!(parser instanceof LocatingParsers.Locating));
        if (preserveNodeIds) config.set(BasicParserSettings.PRESERVE_BNODE_IDS, true);
        parser.setParserConfig(config);
        parser.setRDFHandler(handler);
        boolean text = format.hasCharset() && !isXml(format);
        int start = text ? requireText(body, charset, format) : 0;
        try {
            if (text) {
                parser.parse(new InputStreamReader(new ByteArrayInputStream(body, start, body.length - start), charset), base);
            } else {
                parser.parse(new ByteArrayInputStream(body), base);
            }
        } catch (RDFParseException e) {
            String doc = new String(body, start, body.length - start, text ? charset : StandardCharsets.UTF_8);
            throw refusal(e, parser, format, doc);
        } catch (IOException e) {
            throw new UncheckedIOException(e); // reading bytes in memory
        }
    }

    /**
     * RDF4J's defaults (as conn.add uses them), no remote JSON-LD context fetched, and datatypes verified by RDF4J
     * when asked (the locating parsers verify them themselves, faster).
     */
    static ParserConfig parserConfig(boolean verifyDatatypes) {
        ParserConfig config = new ParserConfig();
        config.set(BasicParserSettings.VERIFY_DATATYPE_VALUES, verifyDatatypes);
        config.set(JSONLDSettings.SECURE_MODE, true);
        config.set(JSONLDSettings.WHITELIST, Set.of());
        return config;
    }

    private static boolean isXml(RDFFormat format) {
        return format.equals(RDFFormat.RDFXML) || format.equals(RDFFormat.TRIX);
    }

    /**
     * Checks that the bytes are text in the charset (400 at the first byte that is not); returns where the text
     * starts (after a UTF-8 byte order mark, which the Turtle parser would otherwise take for content).
     */
    static int requireText(byte[] body, Charset charset, RDFFormat format) {
        int start = 0;
        if (charset.equals(StandardCharsets.UTF_8) && body.length >= 3
                && (body[0] & 0xff) == 0xef && (body[1] & 0xff) == 0xbb && (body[2] & 0xff) == 0xbf) {
            start = 3;
        }
        CharsetDecoder decoder = charset.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(body, start, body.length - start);
        CharBuffer out = CharBuffer.allocate(64 * 1024);
        int line = 1;
        int column = 1;
        while (true) {
            CoderResult result = decoder.decode(in, out, true);
            if (result.isUnderflow()) result = decoder.flush(out);
            out.flip();
            while (out.hasRemaining()) {
                char c = out.get();
                if (c == '\n') {
                    line++;
                    column = 1;
                } else if (!Character.isLowSurrogate(c)) {
                    column++;
                }
            }
            out.clear();
            if (result.isError()) {
                int bad = body[in.position()] & 0xff;
                throw new ApiException(400, ErrorResponses.MALFORMED_DATA, "malformed RDF: the document is not " + charset.name() + " text (byte 0x"
                        + String.format(Locale.ROOT, "%02X", bad) + "); " + format.getName() + " is read as "
                        + charset.name() + (charset.equals(StandardCharsets.UTF_8)
                        ? " (declare another charset in the Content-Type if the file has one)" : ""), line, column);
            }
            if (result.isUnderflow()) return start;
        }
    }

    /** The 400 for a parse failure, with the position of the fault and a message that carries no position. */
    private static ApiException refusal(RDFParseException e, RDFParser parser, RDFFormat format, String text) {
        String message = ErrorResponses.withoutPosition(e.getMessage());
        int line = (int) e.getLineNumber();
        int column = (int) e.getColumnNumber();
        int offset = -1;
        Matcher invalid = INVALID_VALUE.matcher(message);
        if (message.toLowerCase(Locale.ROOT).contains("end of file")) {
            offset = text.stripTrailing().length(); // where the missing rest should have been
        } else if (parser instanceof LocatingParsers.Locating locating) {
            offset = locating.errorOffset(text);
            // the parser read the offending line break, or the '.' where an object should be: point at it
            if (offset > 0 && (text.charAt(offset - 1) == '\n'
                    || (message.equals("Object for statement missing") && text.charAt(offset - 1) == '.'))) {
                offset--;
            }
        }
        if (offset >= 0) {
            int[] at = lineColumn(text, offset);
            line = at[0];
            column = at[1];
            if (invalid.matches() && invalid.group(1).isEmpty() && invalid.group(2).equals(XSD_INTEGER)
                    && offset < text.length() && text.charAt(offset) == '.') {
                // "<s> <p> .\n": the Turtle parser reads the '.' as a number without digits
                message = "Object for statement missing";
            }
        } else if (format.equals(RDFFormat.JSONLD)) {
            int[] at = jsonPosition(text, invalid.matches() ? invalid.group(1) : null);
            if (at != null) {
                line = at[0];
                column = at[1];
            }
            message = jsonMessage(text, message);
        }
        if (message.startsWith("Could not load document from")) {
            message = "remote JSON-LD contexts are not loaded (the server fetches no URLs): put the @context into the "
                    + "document";
        }
        return new ApiException(400, ErrorResponses.MALFORMED_DATA, "malformed RDF: " + message, line, column);
    }

    /**
     * Where a JSON-LD document fails: the first string token equal to the invalid lexical value, or the
     * position of a JSON syntax error; {line, column}, or null.
     */
    private static int[] jsonPosition(String text, String invalidValue) {
        try (JsonParser p = new JsonFactory().createParser(text)) {
            JsonToken t;
            while ((t = p.nextToken()) != null) {
                if (invalidValue != null && t == JsonToken.VALUE_STRING && p.getText().equals(invalidValue)) {
                    JsonLocation l = p.getTokenLocation();
                    return new int[]{l.getLineNr(), l.getColumnNr()};
                }
            }
            return null;
        } catch (JsonProcessingException e) {
            JsonLocation l = e.getLocation();
            if (l == null) return null;
            // Jackson stands after a token it does not know: point at its start
            Matcher token = UNRECOGNIZED_TOKEN.matcher(String.valueOf(e.getOriginalMessage()));
            int back = token.find() ? token.group(1).length() : 0;
            return new int[]{l.getLineNr(), Math.max(1, l.getColumnNr() - back)};
        } catch (IOException e) {
            return null;
        }
    }

    /** RDF4J says "Could not parse JSONLD" for any JSON syntax error: Jackson says what is wrong. */
    private static String jsonMessage(String text, String message) {
        if (!message.startsWith("Could not parse JSONLD")) return message;
        try (JsonParser p = new JsonFactory().createParser(text)) {
            while (p.nextToken() != null) {
                // read to the end: a syntax error throws
            }
            return message;
        } catch (JsonProcessingException e) {
            return "invalid JSON: " + e.getOriginalMessage();
        } catch (IOException e) {
            return message;
        }
    }

    /** 1-based line and column (in characters) of a UTF-16 offset in the text. */
    static int[] lineColumn(String text, int offset) {
        int end = Math.min(offset, text.length());
        int line = 1;
        int lineStart = 0;
        for (int i = text.indexOf('\n'); i >= 0 && i < end; i = text.indexOf('\n', i + 1)) {
            line++;
            lineStart = i + 1;
        }
        return new int[]{line, text.codePointCount(lineStart, end) + 1};
    }
}
