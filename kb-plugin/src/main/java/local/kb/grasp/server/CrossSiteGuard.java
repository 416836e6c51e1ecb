package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;

import java.net.URI;
import java.net.URISyntaxException;
import java.util.Locale;
import java.util.Set;
import java.util.regex.Pattern;

/**
 * What a web page in the operator's browser must not do to the store. The server listens on loopback only, but
 * the browser runs there too:
 * <ul>
 * <li><b>DNS rebinding</b>: a page of {@code evil.example} lets its name resolve to 127.0.0.1 and then reads the
 * store as if it were its own origin. Its requests still say {@code Host: evil.example}, so only the bind
 * address, {@code localhost} (and {@code *.localhost}), IP literals and the names of {@code ALLOWED_HOSTS} are
 * answered, as Vite and Jupyter do. An IP literal cannot be rebound: the browser connects to that address.</li>
 * <li><b>Cross-site writes</b>: a form POST ({@code update=INSERT DATA …}) or a {@code text/plain} POST needs no
 * CORS preflight, so any page can send one; the answer is unreadable to it, but the store would be changed.
 * State-changing requests whose {@code Origin} (or, when a browser sends none, {@code Referer}) is neither the
 * server's own origin nor one of {@code CORS_ORIGINS} are refused. Clients that are not browsers (curl, RDF4J's
 * client, rdflib, Jena) send neither header and are unaffected.</li>
 * </ul>
 */
final class CrossSiteGuard {
    private static final Set<String> STATE_CHANGING = Set.of("POST", "PUT", "DELETE", "PATCH");
    private static final Pattern IPV4 = Pattern.compile("(25[0-5]|2[0-4]\\d|1\\d\\d|[1-9]?\\d)(\\.(25[0-5]|2[0-4]\\d|1\\d\\d|[1-9]?\\d)){3}");
    private static final Pattern IPV6 = Pattern.compile("\\[[0-9a-f:.]+(%[0-9a-z._~-]+)?]");

    private final String boundHost;
    private final Set<String> allowedHosts;
    private final Set<String> corsOrigins;

    CrossSiteGuard(StoreConfig config) {
        this.boundHost = normalHost(config.host());
        this.allowedHosts = config.allowedHosts();
        this.corsOrigins = config.corsOrigins().stream().map(o -> o.toLowerCase(Locale.ROOT))
                .collect(java.util.stream.Collectors.toUnmodifiableSet());
    }

    /** Throws a 403 for a foreign Host, or for a state-changing request from a foreign page. */
    void check(HttpExchange ex) {
        String host = ex.getRequestHeaders().getFirst("Host");
        if (host != null && !allowedHost(hostName(host))) {
            throw forbidden("requests for host '" + printable(hostName(host)) + "' are refused (protection against DNS "
                    + "rebinding): this server answers for " + boundHost + ", localhost, IP addresses and the names "
                    + "in ALLOWED_HOSTS");
        }
        // Also a read-only SPARQL query POST to /repositories/kb is refused from a foreign page: that page could
        // not read the answer (no CORS headers for it), so all it could achieve is load on the store; refusing
        // every state-changing method keeps the rule simple and needs no parsing of the request first.
        if (!STATE_CHANGING.contains(ex.getRequestMethod())) return;
        String origin = ex.getRequestHeaders().getFirst("Origin");
        String referer = ex.getRequestHeaders().getFirst("Referer");
        String page = origin != null ? origin.trim() : referer != null ? originOf(referer.trim()) : null;
        if (page == null) return; // not a browser
        if (!allowedOrigin(page, host, ex)) {
            throw forbidden("a web page from " + (page.isEmpty() ? "an unknown origin" : printable(page))
                    + " may not change the store (cross-site request refused); allowed are the server's own origin "
                    + "and the origins in CORS_ORIGINS");
        }
    }

    boolean allowedHost(String name) {
        if (name.isEmpty()) return false;
        if (name.equals(boundHost) || name.equals("localhost") || name.endsWith(".localhost")) return true;
        if (IPV4.matcher(name).matches() || IPV6.matcher(name).matches()) return true;
        if (allowedHosts.contains("*") || allowedHosts.contains(name)) return true;
        for (String a : allowedHosts) {
            if (a.startsWith(".") && (name.endsWith(a) || name.equals(a.substring(1)))) return true;
        }
        return false;
    }

    /**
     * An origin is allowed when it is one of CORS_ORIGINS, or the server's own: the same host and port as the
     * request's Host header (which a browser sets from the URL it loaded; without a port it means the default
     * port of the origin's scheme), or as the socket the request came in on when there is no Host header.
     * {@code Origin: null} (sandboxed frames, file: pages) is never allowed.
     */
    private boolean allowedOrigin(String origin, String hostHeader, HttpExchange ex) {
        String o = origin.endsWith("/") ? origin.substring(0, origin.length() - 1) : origin;
        String lower = o.toLowerCase(Locale.ROOT);
        if (corsOrigins.contains("*") || corsOrigins.contains(lower)) return true;
        URI uri;
        try {
            uri = new URI(lower);
        } catch (URISyntaxException e) {
            return false;
        }
        String scheme = uri.getScheme();
        if (uri.getHost() == null || !("http".equals(scheme) || "https".equals(scheme))) return false;
        int port = uri.getPort() >= 0 ? uri.getPort() : scheme.equals("https") ? 443 : 80;
        String host = normalHost(uri.getHost());
        if (hostHeader == null) {
            return host.equals(normalHost(ex.getLocalAddress().getAddress().getHostAddress()))
                    && port == ex.getLocalAddress().getPort();
        }
        int headerPort = hostPort(hostHeader);
        return host.equals(hostName(hostHeader))
                && (headerPort >= 0 ? headerPort == port : port == (scheme.equals("https") ? 443 : 80));
    }

    /** scheme://host[:port] of a Referer URL; "" when it is not an absolute http(s) URL. */
    private static String originOf(String url) {
        try {
            URI u = new URI(url);
            if (u.getScheme() == null || u.getRawAuthority() == null) return "";
            return u.getScheme() + "://" + u.getRawAuthority().replaceFirst("^.*@", "");
        } catch (URISyntaxException e) {
            return "";
        }
    }

    /** The host part of a Host header value, lower case, without port and trailing dot; IPv6 in brackets. */
    static String hostName(String hostHeader) {
        String h = hostHeader.trim().toLowerCase(Locale.ROOT);
        if (h.startsWith("[")) {
            int end = h.indexOf(']');
            return end < 0 ? h : h.substring(0, end + 1);
        }
        int colon = h.lastIndexOf(':');
        if (colon >= 0) h = h.substring(0, colon);
        return h.endsWith(".") ? h.substring(0, h.length() - 1) : h;
    }

    /** The port of a Host header value, -1 when it names none (or not a number). */
    private static int hostPort(String hostHeader) {
        String h = hostHeader.trim();
        int colon = h.lastIndexOf(':');
        if (colon < 0 || colon < h.lastIndexOf(']')) return -1;
        try {
            return Integer.parseInt(h.substring(colon + 1));
        } catch (NumberFormatException e) {
            return -1;
        }
    }

    /** A bind address or URI host as {@link #hostName} gives it: IPv6 in brackets, lower case. */
    private static String normalHost(String host) {
        String h = host.toLowerCase(Locale.ROOT);
        return h.contains(":") && !h.startsWith("[") ? "[" + h + "]" : h;
    }

    private static String printable(String s) {
        String t = s.length() > 200 ? s.substring(0, 200) + "…" : s;
        return t.replaceAll("[\\p{Cntrl}]", "?");
    }

    private static ApiException forbidden(String message) {
        return new ApiException(403, message);
    }
}
