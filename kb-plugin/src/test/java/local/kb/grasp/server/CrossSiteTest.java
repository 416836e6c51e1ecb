package local.kb.grasp.server;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.Socket;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.util.Set;

import static local.kb.grasp.server.ServerFixture.enc;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A web page in the operator's browser cannot write to the store (foreign Origin or Referer), nor read it by
 * DNS rebinding (foreign Host); the GUI, the Angular dev proxy and clients that are not browsers keep working.
 * The browser's requests are imitated: the headers are what Chromium sends in each case.
 */
class CrossSiteTest {
    static final String EVIL_INSERT = "INSERT DATA { <urn:evil> <urn:p> <urn:o> }";
    static ServerFixture f;
    static String own;

    @BeforeAll
    static void start() throws Exception {
        f = new ServerFixture(c -> c.withCorsOrigins(Set.of("http://localhost:4300"))
                .withAllowedHosts(Set.of("kb.lab.example", ".robots.example")));
        own = "http://127.0.0.1:" + f.server.port();
    }

    @AfterAll
    static void stop() throws Exception {
        f.close();
    }

    private static void assertNotWritten() throws Exception {
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size());
        assertEquals("false", f.query("ASK { <urn:evil> ?p ?o }", "text/plain").body().trim());
    }

    /** A form POST of an update, as a hostile page's auto-submitted form sends it. */
    private static HttpResponse<String> formPost(String header, String value) throws Exception {
        HttpRequest.Builder b = HttpRequest.newBuilder(f.uri("/repositories/kb/statements"))
                .header("Content-Type", "application/x-www-form-urlencoded")
                .POST(HttpRequest.BodyPublishers.ofString("update=" + enc(EVIL_INSERT)));
        if (header != null) b.header(header, value);
        return f.send(b);
    }

    private static void assertCrossSiteRefused(HttpResponse<String> r, String origin) throws Exception {
        assertEquals(403, r.statusCode(), r.body());
        assertEquals("a web page from " + origin + " may not change the store (cross-site request refused); allowed are "
                + "the server's own origin and the origins in CORS_ORIGINS\n", r.body());
        assertNotWritten();
    }

    private static void undo() throws Exception {
        assertEquals(204, f.update("DELETE WHERE { <urn:evil> ?p ?o }").statusCode());
        assertNotWritten();
    }

    @Test
    void foreignOriginFormPostIsRefused() throws Exception {
        assertCrossSiteRefused(formPost("Origin", "http://evil.example"), "http://evil.example");
        // the same origin's host on another port is another origin
        assertCrossSiteRefused(formPost("Origin", "http://127.0.0.1:" + (f.server.port() + 1)),
                "http://127.0.0.1:" + (f.server.port() + 1));
    }

    @Test
    void foreignTextPlainPostIsRefused() throws Exception {
        // text/plain needs no preflight, and the statements endpoint reads it as N-Triples
        HttpResponse<String> r = f.send(HttpRequest.newBuilder(f.uri("/repositories/kb/statements"))
                .header("Content-Type", "text/plain").header("Origin", "https://evil.example")
                .POST(HttpRequest.BodyPublishers.ofString("<urn:evil> <urn:p> <urn:o> .\n")));
        assertCrossSiteRefused(r, "https://evil.example");
        HttpResponse<String> graphStore = f.send(HttpRequest.newBuilder(f.uri("/repositories/kb/rdf-graphs/service?default"))
                .header("Content-Type", "text/plain").header("Origin", "https://evil.example")
                .PUT(HttpRequest.BodyPublishers.ofString("<urn:evil> <urn:p> <urn:o> .\n")));
        assertCrossSiteRefused(graphStore, "https://evil.example");
        HttpResponse<String> delete = f.send(HttpRequest.newBuilder(f.uri("/repositories/kb/statements"))
                .header("Origin", "https://evil.example").DELETE());
        assertEquals(403, delete.statusCode());
        assertEquals(ServerFixture.ONTOLOGY_TRIPLES, f.size(), "nothing deleted");
    }

    @Test
    void originNullIsRefused() throws Exception {
        // sandboxed frames, file: pages and data: URLs send "Origin: null"
        assertCrossSiteRefused(formPost("Origin", "null"), "null");
    }

    @Test
    void foreignRefererWithoutOriginIsRefused() throws Exception {
        assertCrossSiteRefused(formPost("Referer", "http://evil.example/page.html?x=1"), "http://evil.example");
        assertEquals(204, formPost("Referer", own + "/parts").statusCode(), "the server's own page");
        undo();
    }

    @Test
    void aReadOnlyQueryPostFromAForeignPageIsRefusedToo() throws Exception {
        HttpResponse<String> post = f.send(HttpRequest.newBuilder(f.uri("/repositories/kb"))
                .header("Content-Type", "application/x-www-form-urlencoded").header("Origin", "http://evil.example")
                .header("Accept", "application/json")
                .POST(HttpRequest.BodyPublishers.ofString("query=" + enc("ASK { ?s ?p ?o }"))));
        assertEquals(403, post.statusCode());
        assertTrue(post.body().startsWith("{\"error\": \"a web page from http://evil.example may not change the store"), post.body());
        // reading with GET stays possible (the browser does not show a foreign page the answer: no CORS header)
        HttpResponse<String> get = f.send(HttpRequest.newBuilder(f.uri("/repositories/kb?query=" + enc("ASK { ?s ?p ?o }")))
                .header("Origin", "http://evil.example").header("Accept", "text/plain"));
        assertEquals(200, get.statusCode());
        assertTrue(get.headers().firstValue("Access-Control-Allow-Origin").isEmpty());
    }

    @Test
    void ownOriginIsAccepted() throws Exception {
        assertEquals(204, formPost("Origin", own).statusCode());
        undo();
        // the GUI opened as http://localhost:PORT/
        String local = "localhost:" + f.server.port();
        assertEquals(204, status(raw("POST", "/repositories/kb/statements", local,
                "Origin: http://" + local + "\r\nContent-Type: application/sparql-update\r\n", EVIL_INSERT)));
        undo();
    }

    @Test
    void angularDevProxyIsAccepted() throws Exception {
        // `ng serve` on 4200 proxies /repositories to the store and keeps the browser's Host and Origin
        assertEquals(204, status(raw("POST", "/repositories/kb/statements", "localhost:4200",
                "Origin: http://localhost:4200\r\nContent-Type: application/sparql-update\r\n", EVIL_INSERT)));
        undo();
    }

    @Test
    void corsOriginIsAccepted() throws Exception {
        HttpResponse<String> r = formPost("Origin", "http://localhost:4300");
        assertEquals(204, r.statusCode(), r.body());
        assertEquals("http://localhost:4300", r.headers().firstValue("Access-Control-Allow-Origin").orElse(""));
        undo();
    }

    @Test
    void requestsWithoutOriginAreAccepted() throws Exception {
        // curl, RDF4J's HTTPRepository, rdflib and Jena send neither Origin nor Referer
        assertEquals(204, formPost(null, null).statusCode());
        undo();
        assertEquals(204, f.upload("text/plain", "<urn:evil> <urn:p> <urn:o> .\n").statusCode());
        undo();
    }

    @Test
    void foreignHostIsRefusedForReadsAndWrites() throws Exception {
        String refused = "requests for host 'evil.example' are refused (protection against DNS rebinding): this server "
                + "answers for 127.0.0.1, localhost, IP addresses and the names in ALLOWED_HOSTS\n";
        String get = raw("GET", "/repositories/kb?query=" + enc("SELECT * { ?s ?p ?o }"), "evil.example", "", null);
        assertEquals(403, status(get), get);
        assertEquals(refused, body(get));
        String post = raw("POST", "/repositories/kb/statements", "evil.example:" + f.server.port(),
                "Content-Type: application/sparql-update\r\n", EVIL_INSERT);
        assertEquals(403, status(post), post);
        assertEquals(refused, body(post));
        assertEquals(403, status(raw("GET", "/", "evil.example", "", null)), "the GUI too");
        assertEquals(403, status(raw("GET", "/repositories/kb/size", "kb.lab.example.evil.example", "", null)));
        assertEquals(403, status(raw("GET", "/repositories/kb/size", "127.0.0.1.evil.example", "", null)));
        String json = raw("GET", "/repositories/kb/size", "evil.example", "Accept: application/json\r\n", null);
        assertEquals("{\"error\": \"" + refused.strip() + "\"}\n", body(json));
        assertNotWritten();
    }

    @Test
    void boundAddressLocalhostAndIpLiteralsAreAnswered() throws Exception {
        for (String host : new String[]{"127.0.0.1:" + f.server.port(), "localhost:" + f.server.port(), "LOCALHOST",
                "gui.localhost:4200", "192.168.1.20:7200", "[::1]:" + f.server.port(), "10.0.0.1"}) {
            assertEquals(200, status(raw("GET", "/repositories/kb/size", host, "", null)), host);
        }
    }

    @Test
    void allowedHostsNamesAreAnswered() throws Exception {
        String lab = "kb.lab.example:" + f.server.port();
        String size = raw("GET", "/repositories/kb/size", lab, "", null);
        assertEquals(200, status(size), size);
        assertEquals(String.valueOf(ServerFixture.ONTOLOGY_TRIPLES), body(size).trim());
        // its own origin may write
        assertEquals(204, status(raw("POST", "/repositories/kb/statements", lab,
                "Origin: http://" + lab + "\r\nContent-Type: application/sparql-update\r\n", EVIL_INSERT)));
        undo();
        // ".robots.example" allows the domain and its subdomains
        assertEquals(200, status(raw("GET", "/repositories/kb/size", "robots.example", "", null)));
        assertEquals(200, status(raw("GET", "/repositories/kb/size", "cell-3.robots.example:7200", "", null)));
        assertEquals(403, status(raw("GET", "/repositories/kb/size", "evilrobots.example", "", null)));
    }

    /** One request over a plain socket: Java's HTTP client does not let a caller set the Host header. */
    private static String raw(String method, String path, String host, String headers, String body) throws Exception {
        byte[] content = body == null ? new byte[0] : body.getBytes(StandardCharsets.UTF_8);
        try (Socket s = new Socket(InetAddress.getLoopbackAddress(), f.server.port())) {
            s.setSoTimeout(30_000);
            OutputStream out = s.getOutputStream();
            out.write((method + " " + path + " HTTP/1.1\r\nHost: " + host + "\r\n" + headers
                    + (body == null ? "" : "Content-Length: " + content.length + "\r\n")
                    + "Connection: close\r\n\r\n").getBytes(StandardCharsets.US_ASCII));
            out.write(content);
            out.flush();
            InputStream in = s.getInputStream();
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    private static int status(String response) {
        return Integer.parseInt(response.substring("HTTP/1.1 ".length(), "HTTP/1.1 ".length() + 3));
    }

    private static String body(String response) {
        return response.substring(response.indexOf("\r\n\r\n") + 4);
    }
}
