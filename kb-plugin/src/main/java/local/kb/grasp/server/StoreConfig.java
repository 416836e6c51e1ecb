package local.kb.grasp.server;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.Set;
import java.util.function.Function;

/**
 * Configuration of the embedded knowledge-base server. Every knob is read from a system property of
 * the same name (tests) or else from the environment variable (production); see {@link #fromEnvironment()}.
 *
 * @param host                bind address ({@code HOST}, default 127.0.0.1: loopback only)
 * @param port                TCP port ({@code PORT}, default 7200; 0 = ephemeral)
 * @param dataDir             where the store lives (LMDB, in DATA_DIR/kb) ({@code DATA_DIR}, default ./data)
 * @param ontologiesDir       loaded on first start ({@code ONTOLOGIES_DIR}, default ./ontologies)
 * @param staticDir           GUI files served at / ({@code STATIC_DIR}; default ./frontend/dist/browser if
 *                            it exists); {@code null} = serve the built-in status page
 * @param queryTimeoutSeconds limit per query/update ({@code QUERY_TIMEOUT_SECONDS}, default 30)
 * @param maxBodyBytes        request body limit ({@code MAX_BODY_BYTES}, default 64 MiB)
 * @param corsOrigins         origins answered with CORS headers and allowed to change the store
 *                            ({@code CORS_ORIGINS}, comma separated)
 * @param threads             HTTP threads for the requests that run at once ({@code HTTP_THREADS}, default 8);
 *                            the server adds one per place and waiting place of the planner's and the STEP
 *                            converter's rooms ({@link KnowledgeBaseServer#httpThreads})
 * @param allowedHosts        host names answered besides the bind address, {@code localhost} and IP addresses
 *                            ({@code ALLOWED_HOSTS}, comma separated; {@code .example.org} = the domain and its
 *                            subdomains, {@code *} = any), see {@link CrossSiteGuard}
 * @param planning            how many grasp plans run at once and how many wait ({@code PLAN_WORKERS}, default
 *                            half the cores, at least 1; {@code PLAN_QUEUE}, default 8), see {@link WorkSlots}
 */
public record StoreConfig(String host, int port, Path dataDir, Path ontologiesDir, Path staticDir,
                          int queryTimeoutSeconds, long maxBodyBytes, Set<String> corsOrigins, int threads,
                          Set<String> allowedHosts, PlanningLimits planning) {

    /** The grasp planner's room ({@link WorkSlots}): plans running at once, plans waiting. */
    public record PlanningLimits(int workers, int queue) {
        public PlanningLimits {
            if (workers < 1) throw new IllegalArgumentException("PLAN_WORKERS must be >= 1");
            if (queue < 0) throw new IllegalArgumentException("PLAN_QUEUE must be >= 0");
        }

        /** Half the cores plan (a plan keeps one core busy), the others answer reads, annotation and deletes. */
        public static PlanningLimits defaults() {
            return new PlanningLimits(Math.max(1, Runtime.getRuntime().availableProcessors() / 2), 8);
        }
    }

    public static final String REPOSITORY_ID = "kb";
    public static final int DEFAULT_PORT = 7200;
    public static final String DEFAULT_HOST = "127.0.0.1";
    public static final long DEFAULT_MAX_BODY_BYTES = 64L * 1024 * 1024;

    public StoreConfig {
        if (port < 0 || port > 65535) throw new IllegalArgumentException("PORT out of range: " + port);
        if (queryTimeoutSeconds < 1) throw new IllegalArgumentException("QUERY_TIMEOUT_SECONDS must be >= 1");
        if (maxBodyBytes < 1) throw new IllegalArgumentException("MAX_BODY_BYTES must be >= 1");
        if (threads < 1) throw new IllegalArgumentException("HTTP_THREADS must be >= 1");
        if (planning == null) planning = PlanningLimits.defaults();
        corsOrigins = Set.copyOf(corsOrigins);
        allowedHosts = Set.copyOf(allowedHosts);
    }

    /** {@link #fromEnvironment()} for a command's {@code main}: a bad setting is one line on stderr and exit code 2. */
    static StoreConfig fromEnvironmentOrExit() {
        try {
            return fromEnvironment();
        } catch (IllegalArgumentException e) {
            System.err.println("Invalid configuration: " + e.getMessage());
            System.exit(2);
            throw e; // not reached
        }
    }

    /** System property of the same name first, then the environment variable ({@link Settings}). */
    public static StoreConfig fromEnvironment() {
        return from(Settings::get);
    }

    /** Builds a configuration from a lookup (name → value or null); unset or blank values take the defaults. */
    public static StoreConfig from(Function<String, String> lookup) {
        Function<String, String> get = name -> {
            String v = lookup.apply(name);
            return v == null || v.isBlank() ? null : v.trim();
        };
        String host = orDefault(get.apply("HOST"), DEFAULT_HOST);
        int port = intValue("PORT", get.apply("PORT"), DEFAULT_PORT);
        Path dataDir = Path.of(orDefault(get.apply("DATA_DIR"), "data"));
        Path ontologies = Path.of(orDefault(get.apply("ONTOLOGIES_DIR"), "ontologies"));
        String staticValue = get.apply("STATIC_DIR");
        Path staticDir;
        if (staticValue != null) {
            staticDir = Path.of(staticValue);
        } else {
            Path dflt = Path.of("frontend", "dist", "browser");
            staticDir = Files.isDirectory(dflt) ? dflt : null;
        }
        int timeout = intValue("QUERY_TIMEOUT_SECONDS", get.apply("QUERY_TIMEOUT_SECONDS"), 30);
        long maxBody = longValue("MAX_BODY_BYTES", get.apply("MAX_BODY_BYTES"), DEFAULT_MAX_BODY_BYTES);
        Set<String> cors = new LinkedHashSet<>();
        list(get.apply("CORS_ORIGINS")).map(StoreConfig::stripTrailingSlash).forEach(cors::add);
        int threads = intValue("HTTP_THREADS", get.apply("HTTP_THREADS"), 8);
        Set<String> hosts = new LinkedHashSet<>();
        list(get.apply("ALLOWED_HOSTS")).map(h -> h.toLowerCase(java.util.Locale.ROOT)).forEach(hosts::add);
        PlanningLimits dflt = PlanningLimits.defaults();
        PlanningLimits planning = new PlanningLimits(intValue("PLAN_WORKERS", get.apply("PLAN_WORKERS"), dflt.workers()),
                intValue("PLAN_QUEUE", get.apply("PLAN_QUEUE"), dflt.queue()));
        return new StoreConfig(host, port, dataDir, ontologies, staticDir, timeout, maxBody, cors, threads, hosts, planning);
    }

    /** The non-empty, trimmed items of a comma-separated value (none when unset). */
    private static java.util.stream.Stream<String> list(String value) {
        if (value == null) return java.util.stream.Stream.empty();
        return Arrays.stream(value.split(",")).map(String::trim).filter(s -> !s.isEmpty());
    }

    /** Defaults for tests: loopback, ephemeral port, the given data and ontology folders, no GUI files. */
    public static StoreConfig forTests(Path dataDir, Path ontologiesDir) {
        return new StoreConfig(DEFAULT_HOST, 0, dataDir, ontologiesDir, null, 30, DEFAULT_MAX_BODY_BYTES, Set.of(), 8, Set.of(), PlanningLimits.defaults());
    }

    public StoreConfig withHost(String h) { return new StoreConfig(h, port, dataDir, ontologiesDir, staticDir, queryTimeoutSeconds, maxBodyBytes, corsOrigins, threads, allowedHosts, planning); }
    public StoreConfig withPort(int p) { return new StoreConfig(host, p, dataDir, ontologiesDir, staticDir, queryTimeoutSeconds, maxBodyBytes, corsOrigins, threads, allowedHosts, planning); }
    public StoreConfig withDataDir(Path d) { return new StoreConfig(host, port, d, ontologiesDir, staticDir, queryTimeoutSeconds, maxBodyBytes, corsOrigins, threads, allowedHosts, planning); }
    public StoreConfig withOntologiesDir(Path o) { return new StoreConfig(host, port, dataDir, o, staticDir, queryTimeoutSeconds, maxBodyBytes, corsOrigins, threads, allowedHosts, planning); }
    public StoreConfig withStaticDir(Path s) { return new StoreConfig(host, port, dataDir, ontologiesDir, s, queryTimeoutSeconds, maxBodyBytes, corsOrigins, threads, allowedHosts, planning); }
    public StoreConfig withQueryTimeoutSeconds(int t) { return new StoreConfig(host, port, dataDir, ontologiesDir, staticDir, t, maxBodyBytes, corsOrigins, threads, allowedHosts, planning); }
    public StoreConfig withMaxBodyBytes(long m) { return new StoreConfig(host, port, dataDir, ontologiesDir, staticDir, queryTimeoutSeconds, m, corsOrigins, threads, allowedHosts, planning); }
    public StoreConfig withCorsOrigins(Set<String> c) { return new StoreConfig(host, port, dataDir, ontologiesDir, staticDir, queryTimeoutSeconds, maxBodyBytes, c, threads, allowedHosts, planning); }
    public StoreConfig withThreads(int n) { return new StoreConfig(host, port, dataDir, ontologiesDir, staticDir, queryTimeoutSeconds, maxBodyBytes, corsOrigins, n, allowedHosts, planning); }
    public StoreConfig withAllowedHosts(Set<String> a) { return new StoreConfig(host, port, dataDir, ontologiesDir, staticDir, queryTimeoutSeconds, maxBodyBytes, corsOrigins, threads, a, planning); }

    public StoreConfig withPlanning(PlanningLimits p) { return new StoreConfig(host, port, dataDir, ontologiesDir, staticDir, queryTimeoutSeconds, maxBodyBytes, corsOrigins, threads, allowedHosts, p); }

    private static String orDefault(String v, String d) { return v == null ? d : v; }

    private static String stripTrailingSlash(String s) { return s.endsWith("/") ? s.substring(0, s.length() - 1) : s; }

    private static int intValue(String name, String v, int d) {
        long l = longValue(name, v, d);
        if (l > Integer.MAX_VALUE) throw new IllegalArgumentException(name + " is too large: " + v);
        return (int) l;
    }

    private static long longValue(String name, String v, long d) {
        if (v == null) return d;
        try {
            return Long.parseLong(v);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(name + " must be a number, got '" + v + "'");
        }
    }
}
