package local.kb.grasp.server;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static local.kb.grasp.server.ServerFixture.enc;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * What the store must never hold is refused with 400, nothing of the request applied, and where the input is a
 * document, with the line and column of the fault (counted by hand in each case below).
 */
class BadInputTest {
    static final String XSD = "http://www.w3.org/2001/XMLSchema#";
    static final String G = "http://example.org/graphs/bad-input";
    static ServerFixture f;

    @BeforeAll
    static void start() throws Exception {
        f = new ServerFixture();
    }

    @AfterAll
    static void stop() throws Exception {
        f.close();
    }

    /** The store is as the fixture loaded it (the test methods share one server and must leave it so). */
    private static void assertUnchanged() throws Exception {
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size());
        // no graph besides the ontology files' own (each file is loaded into <urn:kb:file:PATH>)
        assertEquals("false", f.query("ASK { GRAPH ?g { ?s ?p ?o } FILTER(!STRSTARTS(STR(?g), 'urn:kb:file:')) }",
                "text/plain").body().trim(), "no named graph but the ontology files'");
    }

    /** 400, JSON with the position in its fields (and not in the message), the store unchanged. */
    private static String assertRefusedAt(HttpResponse<String> r, int line, int column) throws Exception {
        assertEquals(400, r.statusCode(), r.body());
        assertTrue(r.body().contains("\"line\": " + line + ", \"column\": " + column + "}"), r.body());
        String error = error(r);
        assertFalse(error.matches("(?s).*line \\d.*"), "the position is in the fields only: " + error);
        assertNoJavaText(r.body());
        assertUnchanged();
        return error;
    }

    private static String error(HttpResponse<String> r) {
        Matcher m = Pattern.compile("\"error\": \"((?:[^\"\\\\]|\\\\.)*)\"").matcher(r.body());
        assertTrue(m.find(), r.body());
        return m.group(1);
    }

    static void assertNoJavaText(String body) {
        assertFalse(body.matches("(?s).*\\b\\w*(Exception|Error)\\b.*"), "a Java exception name in: " + body);
        assertFalse(body.matches("(?s).*\\b(java|org|com)\\.[a-z]+\\..*"), "a Java class name in: " + body);
        assertFalse(body.contains("\tat "), "a stack trace in: " + body);
    }

    private static HttpResponse<String> send(String method, String path, String contentType, byte[] body) throws Exception {
        return f.send(HttpRequest.newBuilder(f.uri(path)).header("Content-Type", contentType)
                .header("Accept", "application/json").method(method, HttpRequest.BodyPublishers.ofByteArray(body)));
    }

    private static byte[] utf8(String s) {
        return s.getBytes(StandardCharsets.UTF_8);
    }

    // "<urn:s> <urn:q> " is 16 characters: the object starts in column 17
    static final String ILL_TYPED = """
            @prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
            <urn:s> <urn:p> 1 .
            <urn:s> <urn:q> "abc"^^xsd:double .
            """;

    @Test
    void illTypedLiteralIsRefusedOnEveryUploadPath() throws Exception {
        String[][] paths = {
                {"POST", "/repositories/kb/statements"},
                {"PUT", "/repositories/kb/statements"},
                {"POST", "/repositories/kb/statements?context=" + enc("<" + G + ">")},
                {"PUT", "/repositories/kb/rdf-graphs/service?graph=" + enc(G)},
                {"POST", "/repositories/kb/rdf-graphs/service?graph=" + enc(G)},
                {"POST", "/repositories/kb/rdf-graphs/service?default"},
                {"PUT", "/repositories/kb/rdf-graphs/bad-input"},
        };
        for (String[] p : paths) {
            String error = assertRefusedAt(send(p[0], p[1], "text/turtle", utf8(ILL_TYPED)), 3, 17);
            assertEquals("malformed RDF: 'abc' is not a valid value for datatype " + XSD + "double", error, p[0] + " " + p[1]);
        }
    }

    @Test
    void emptyIntegerAndMissingObjectAreRefused() throws Exception {
        // RDF4J's Turtle parser reads the '.' of "<s> <p> .\n" as an integer without digits: ""^^xsd:integer
        String missing = assertRefusedAt(f.upload("text/turtle", "<urn:s> <urn:p> .\n<urn:t> <urn:p> <urn:o> .\n"), 1, 17);
        assertEquals("malformed RDF: Object for statement missing", missing);
        String atEnd = assertRefusedAt(f.upload("text/turtle", "<urn:s> <urn:p> ."), 1, 17);
        assertEquals("malformed RDF: Object for statement missing", atEnd);
        String empty = assertRefusedAt(f.upload("text/turtle", "<urn:s> <urn:p> \"\"^^<" + XSD + "integer> .\n"), 1, 17);
        assertEquals("malformed RDF: '' is not a valid value for datatype " + XSD + "integer", empty);
    }

    @Test
    void illTypedLiteralInOtherFormats() throws Exception {
        assertRefusedAt(f.upload("application/n-triples", "<urn:s> <urn:p> \"1\"^^<" + XSD + "integer> .\n"
                + "<urn:s> <urn:p> \"abc\"^^<" + XSD + "double> .\n"), 2, 17);
        assertRefusedAt(f.upload("application/trig", "<urn:g> {\n  <urn:s> <urn:p> \"x1\"^^<" + XSD + "int> .\n}\n"), 2, 19);
        // "  \"urn:p\": {\"@value\": " is 22 characters: the value starts in column 23
        assertRefusedAt(f.upload("application/ld+json", """
                {
                  "@id": "urn:s",
                  "urn:p": {"@value": "abc", "@type": "http://www.w3.org/2001/XMLSchema#double"}
                }
                """), 3, 23);
        HttpResponse<String> xml = f.upload("application/rdf+xml", """
                <?xml version="1.0"?>
                <rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#">
                  <rdf:Description rdf:about="urn:s"><p xmlns="urn:" rdf:datatype="http://www.w3.org/2001/XMLSchema#double">abc</p></rdf:Description>
                </rdf:RDF>
                """);
        assertEquals(400, xml.statusCode(), xml.body());
        assertTrue(xml.body().contains("\"line\": 3, \"column\": "), xml.body()); // the XML parser's column
        assertUnchanged();
    }

    @Test
    void wellTypedLiteralsAreStored() throws Exception {
        assertEquals(204, f.upload("text/turtle", """
                @prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
                <urn:ok> <urn:p> 1, -2.5, 3e-2, true, "NaN"^^xsd:double, "INF"^^xsd:float, "2024-01-31"^^xsd:date,
                    "abc"^^<urn:my-datatype>, "text", "Text"@en .
                """).statusCode());
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES + 10, f.size());
        assertEquals(204, f.update("DELETE WHERE { <urn:ok> ?p ?o }").statusCode());
        assertUnchanged();
    }

    @Test
    void updatesThatWouldStoreIllTypedLiteralsAreRefused() throws Exception {
        String[] updates = {
                "INSERT DATA { <urn:s> <urn:p> \"abc\"^^<" + XSD + "double> }",
                "INSERT { <urn:s> <urn:p> ?x } WHERE { BIND(STRDT(\"\", <" + XSD + "integer>) AS ?x) }",
                // the first operation is fine: the whole request is one transaction, so it is not applied either
                "INSERT DATA { <urn:fine> <urn:p> 1 } ; INSERT DATA { GRAPH <" + G + "> { <urn:s> <urn:p> \"1.5\"^^<" + XSD + "integer> } }",
        };
        for (String u : updates) {
            HttpResponse<String> r = f.update(u);
            assertEquals(400, r.statusCode(), r.body());
            assertTrue(error(r).matches("refused: '[^']*' is not a valid value for datatype " + Pattern.quote(XSD)
                    + "\\w+; nothing was changed"), r.body());
            assertNoJavaText(r.body());
            assertUnchanged();
        }
        assertEquals("false", f.query("ASK { <urn:fine> ?p ?o }", "text/plain").body().trim());
    }

    @Test
    void nonUtf8BytesAreRefusedAtTheFirstBadByte() throws Exception {
        // Latin-1: the first bad byte is the 'ü' (0xFC) after "<urn:a> <urn:p> \"gr", 19 characters
        byte[] latin1 = "<urn:a> <urn:p> \"grün\" .\n<urn:s> <urn:p> \"café\" .\n".getBytes(StandardCharsets.ISO_8859_1);
        for (String type : new String[]{"text/turtle", "application/n-triples", "application/trig"}) {
            String error = assertRefusedAt(send("POST", "/repositories/kb/statements", type, latin1), 1, 20);
            assertTrue(error.contains("not UTF-8 text (byte 0xFC)"), error);
        }
        // valid UTF-8 up to the bad byte, which follows "<urn:s> <urn:p> \"caf" (20 characters) on line 2
        byte[] mixed = concat(utf8("<urn:a> <urn:p> \"grün\" .\n<urn:s> <urn:p> \"caf"), new byte[]{(byte) 0xE9}, utf8("\" .\n"));
        assertRefusedAt(send("POST", "/repositories/kb/statements", "text/turtle", mixed), 2, 21);
        assertRefusedAt(send("PUT", "/repositories/kb/rdf-graphs/service?graph=" + enc(G), "text/turtle", mixed), 2, 21);
        assertRefusedAt(send("POST", "/repositories/kb/statements", "application/ld+json",
                concat(utf8("{\"@id\": \"urn:s\", \"urn:p\": \"caf"), new byte[]{(byte) 0xE9}, utf8("\"}"))), 1, 31);

        // the same bytes are fine when the request says they are Latin-1
        HttpResponse<String> declared = send("POST", "/repositories/kb/statements", "text/turtle; charset=ISO-8859-1", latin1);
        assertEquals(204, declared.statusCode(), declared.body());
        assertEquals("true", f.query("ASK { <urn:s> <urn:p> \"café\" . <urn:a> <urn:p> \"grün\" }", "text/plain").body().trim());
        assertEquals(204, f.update("DELETE WHERE { ?s <urn:p> ?o }").statusCode());
        // a UTF-8 byte order mark is no content
        byte[] bom = concat(new byte[]{(byte) 0xEF, (byte) 0xBB, (byte) 0xBF}, utf8("<urn:s> <urn:p> \"x\" .\n"));
        assertEquals(204, send("POST", "/repositories/kb/statements", "text/turtle", bom).statusCode());
        assertEquals(204, f.update("DELETE WHERE { ?s <urn:p> ?o }").statusCode());
        assertUnchanged();
    }

    @Test
    void truncatedUploadsAreLocatedAtTheEndOfTheDocument() throws Exception {
        // "ex:a ex:b \"unterminated" is 23 characters: the end is column 24
        String error = assertRefusedAt(f.upload("text/turtle", "@prefix ex: <http://example.org/> .\nex:a ex:b \"unterminated"), 2, 24);
        assertEquals("malformed RDF: Unexpected end of file", error);
        // trailing blank lines do not count: the end is after "ex:a ex:b [ ex:c 1" (18 characters)
        assertRefusedAt(f.upload("text/turtle", "@prefix ex: <http://example.org/> .\nex:a ex:b [ ex:c 1\n\n"), 2, 19);
        // a line break inside a short string is the fault: "ex:d ex:e \"unterminated ." is 25 characters
        String newline = assertRefusedAt(f.upload("text/turtle",
                "@prefix ex: <http://example.org/> .\nex:a ex:b ex:c .\nex:d ex:e \"unterminated .\n"), 3, 26);
        assertEquals("malformed RDF: Illegal carriage return or new line in literal", newline);
        assertRefusedAt(f.upload("application/n-triples", "<urn:s> <urn:p> <urn:o> .\n<urn:s> <urn:p> <urn:o>"), 2, 24);
        assertRefusedAt(f.upload("application/trig", "<urn:g> {\n  <urn:s> <urn:p> <urn:o> ."), 2, 28);
    }

    @Test
    void garbageNamesItsPositionOnce() throws Exception {
        HttpResponse<String> json = f.upload("text/turtle", "this is not turtle");
        assertEquals(400, json.statusCode());
        assertTrue(json.body().contains("\"line\": 1, \"column\": "), json.body());
        assertFalse(error(json).matches("(?s).*line \\d.*"), json.body());

        HttpResponse<String> text = f.post("/repositories/kb/statements", "text/turtle", "this is not turtle", null);
        assertEquals(400, text.statusCode());
        assertTrue(text.headers().firstValue("Content-Type").orElse("").startsWith("text/plain"));
        assertEquals(1, text.body().split("line", -1).length - 1, "one position: " + text.body());
        // the text form starts with RDF4J's error type, so that RDF4J's client raises an RDFParseException
        assertTrue(text.body().matches("MALFORMED DATA: malformed RDF: .+ \\(line 1, column \\d+\\)\n"), text.body());
        assertFalse(text.body().contains("["), text.body());

        // RDF4J's N-Triples parser names a character code as the column ("column 103" for a 'g'): the real one is 17
        assertRefusedAt(f.upload("application/n-triples", "<urn:s> <urn:p> garbage .\n"), 1, 17);
        // the JSON parser's own words, where RDF4J only says "Could not parse JSONLD"
        String json2 = assertRefusedAt(f.upload("application/ld+json", "{\"@id\": \"urn:s\",\n \"urn:p\": nonsense}"), 2, 11);
        assertTrue(json2.startsWith("malformed RDF: invalid JSON: Unrecognized token 'nonsense'"), json2);
        assertUnchanged();
    }

    @Test
    void remoteJsonLdContextsAreNotFetched() throws Exception {
        // on RDF4J's default list of contexts it would fetch from the network
        HttpResponse<String> r = f.upload("application/ld+json", "{\"@context\": \"https://schema.org/\", \"@id\": \"urn:s\", \"name\": \"x\"}");
        assertEquals(400, r.statusCode(), r.body());
        assertTrue(error(r).contains("remote JSON-LD contexts are not loaded"), r.body());
        assertNoJavaText(r.body());
        assertUnchanged();
    }

    @Test
    void queryErrorsCarryNoJavaText() throws Exception {
        HttpResponse<String> r = f.query("SELECT (?x + 1 AS ?y) { VALUES ?x { \"abc\"^^<" + XSD + "integer> } }", "application/json");
        assertEquals(400, r.statusCode(), r.body());
        assertEquals("query evaluation failed: 'abc' is not a valid number", error(r));
        HttpResponse<String> abs = f.query("SELECT (ABS(\"abc\"^^<" + XSD + "double>) AS ?y) {}", "text/csv");
        assertEquals(400, abs.statusCode(), abs.body());
        assertEquals("query evaluation failed: 'abc' is not a valid number\n", abs.body());
    }

    @Test
    void clientTextDropsJavaNames() {
        assertEquals("query evaluation failed: 'abc' is not a valid number", ErrorResponses.clientText(
                "query evaluation failed: org.eclipse.rdf4j.query.algebra.evaluation.ValueExprEvaluationException: "
                        + "java.lang.NumberFormatException: For input string: \"abc\"", false));
        assertEquals("update failed: invalid number: Zero length BigInteger",
                ErrorResponses.clientText("update failed: java.lang.NumberFormatException: Zero length BigInteger", false));
        assertEquals("bad thing", ErrorResponses.clientText("java.lang.IllegalStateException: bad thing\n"
                + "\tat org.example.Foo.bar(Foo.java:12)\n\tat org.example.Foo.main(Foo.java:3)\n", false));
        assertEquals("Expected ':', found ' '", ErrorResponses.clientText("Expected ':', found ' ' [line 1]", true));
    }

    @Test
    void ontologyFileWithAnIllTypedLiteralIsNotLoaded() throws Exception {
        java.nio.file.Path root = java.nio.file.Files.createTempDirectory("kb-bad-ontology");
        try {
            java.nio.file.Path ontologies = java.nio.file.Files.createDirectories(root.resolve("ontologies"));
            java.nio.file.Files.writeString(ontologies.resolve("bad.ttl"),
                    "<urn:s> <urn:p> 1 .\n<urn:s> <urn:p> \"x\"^^<" + XSD + "decimal> .\n");
            StoreConfig config = StoreConfig.forTests(root.resolve("data"), ontologies);
            java.io.IOException e = org.junit.jupiter.api.Assertions.assertThrows(java.io.IOException.class,
                    () -> KnowledgeBaseServer.start(config).close());
            assertTrue(e.getMessage().matches("cannot load ontology .*bad\\.ttl: malformed RDF: 'x' is not a valid value "
                    + "for datatype " + Pattern.quote(XSD) + "decimal \\(line 2, column 17\\)"), e.getMessage());
            // nothing recorded as loaded: a corrected file is loaded on the next start
            assertFalse(java.nio.file.Files.exists(root.resolve("data").resolve(OntologyLoader.MARKER)));
        } finally {
            try (var files = java.nio.file.Files.walk(root)) {
                files.sorted(java.util.Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
            }
        }
    }

    private static byte[] concat(byte[]... parts) {
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
        for (byte[] p : parts) out.writeBytes(p);
        return out.toByteArray();
    }
}
