package local.kb.grasp.stockserver;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.net.URI;
import java.net.URL;
import java.net.URLEncoder;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardCopyOption;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Enumeration;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.jar.Attributes;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import java.util.jar.Manifest;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipInputStream;

import org.apache.catalina.Context;
import org.apache.catalina.LifecycleState;
import org.apache.catalina.WebResourceRoot;
import org.apache.catalina.connector.Connector;
import org.apache.catalina.core.StandardContext;
import org.apache.catalina.startup.ContextConfig;
import org.apache.catalina.startup.Tomcat;
import org.apache.catalina.webresources.FileResourceSet;
import org.apache.catalina.webresources.StandardRoot;
import org.apache.tomcat.util.scan.StandardJarScanFilter;
import org.apache.tomcat.util.scan.StandardJarScanner;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.resultio.sparqljson.SPARQLResultsJSONParser;
import org.eclipse.rdf4j.query.impl.TupleQueryResultBuilder;

/**
 * JUnit test fixture: a <em>stock</em> RDF4J Server web application (the unmodified
 * {@code org.eclipse.rdf4j:rdf4j-http-server} WAR, resolved by Maven into
 * {@code target/stock-rdf4j/}) running in an embedded Tomcat 9 on 127.0.0.1 and an ephemeral
 * port, with extra jars (e.g. the plugin jar) placed into the web application's own
 * {@code /WEB-INF/lib}, exactly as an operator would drop them into a stock deployment.
 *
 * <h2>Class-loader set-up (why this is not trivial)</h2>
 * The test JVM's class path carries RDF4J 5.2.x, Jena, slf4j-simple, our own plugin classes,
 * ... Tomcat's web-app class loader is child-first, but it still <em>adds</em> the parent's
 * resources to {@code getResources()} (so {@code ServiceLoader} would see every
 * {@code META-INF/services} file of the test class path) and it falls back to the parent for
 * classes the WAR lacks (so a class present only on the test class path would be loaded
 * against the 5.2.x API and fail with "not a subtype"). A stock Tomcat's web app sees the JDK
 * and Tomcat's own {@code lib/} only. We reproduce that: the context's parent class loader is
 * an {@link IsolatingLoader} which exposes the JDK plus the classes/resources found in
 * Tomcat's own jars (tomcat-embed-*, tomcat-annotations-api) and hides everything else.
 *
 * <h2>Extra jars</h2>
 * Each extra jar is mounted with a {@link FileResourceSet} at {@code /WEB-INF/lib/<name>}:
 * the same mechanism as a {@code <PostResources>} element in a Tomcat context descriptor, which
 * is also how {@code docker-compose.yml} adds the plugin to the stock image. The exploded WAR
 * itself stays pristine (it is cached next to the WAR and reused across starts).
 *
 * <p>Not thread-safe; one running instance per JVM at a time, because RDF4J Server reads its
 * data directory from the JVM-wide system property {@value #APPDATA_PROPERTY}.
 */
public final class StockRdf4jServer implements AutoCloseable {

	public static final String CONTEXT_PATH = "/rdf4j-server";
	public static final String APPDATA_PROPERTY = "org.eclipse.rdf4j.appdata.basedir";
	/** System property (set by surefire in kb-plugin/pom.xml) naming the stock WAR. */
	public static final String WAR_PROPERTY = "stock.rdf4j.war";

	private static final String SPARQL_JSON = "application/sparql-results+json";

	/** Tomcat logs through java.util.logging; keep it to warnings (strong refs: JUL holds weak ones). */
	private static final List<java.util.logging.Logger> QUIET = Stream
			.of("org.apache.catalina", "org.apache.coyote", "org.apache.tomcat")
			.map(java.util.logging.Logger::getLogger)
			.peek(l -> l.setLevel(java.util.logging.Level.WARNING))
			.toList();

	private final Path war;
	private Path tmp;
	private Tomcat tomcat;
	private Context context;
	private String baseUrl;
	private String defaultRepository;
	private String previousAppdata;
	private boolean appdataSet;
	private long startMillis;
	private final HttpClient http = HttpClient.newBuilder()
			.connectTimeout(Duration.ofSeconds(10))
			.build();

	public StockRdf4jServer() {
		this(locateWar());
	}

	public StockRdf4jServer(Path war) {
		this.war = Objects.requireNonNull(war).toAbsolutePath().normalize();
		if (!Files.isRegularFile(war)) {
			throw new IllegalStateException("stock RDF4J Server WAR not found: " + war
					+ " (it is copied by maven-dependency-plugin in generate-test-resources; run via mvn)");
		}
	}

	/** Convenience: new instance, started. */
	public static StockRdf4jServer startWith(List<Path> extraJars) {
		StockRdf4jServer s = new StockRdf4jServer();
		s.start(extraJars);
		return s;
	}

	/** Starts Tomcat and deploys the stock WAR at {@value #CONTEXT_PATH} with {@code extraJars}. */
	public StockRdf4jServer start(List<Path> extraJars) {
		if (tomcat != null) {
			throw new IllegalStateException("already started");
		}
		long t0 = System.nanoTime();
		try {
			Path docBase = explodedWar(war);
			tmp = Files.createTempDirectory("stock-rdf4j-");
			Path base = Files.createDirectories(tmp.resolve("tomcat"));
			Path webapps = Files.createDirectories(base.resolve("webapps"));
			Path appdata = Files.createDirectories(tmp.resolve("appdata"));

			previousAppdata = System.getProperty(APPDATA_PROPERTY);
			appdataSet = true;
			System.setProperty(APPDATA_PROPERTY, appdata.toString());

			tomcat = new Tomcat();
			tomcat.setBaseDir(base.toString());
			tomcat.getHost().setAppBase(webapps.toString());
			tomcat.getHost().setAutoDeploy(false);
			Connector connector = new Connector();
			connector.setPort(0);
			connector.setProperty("address", "127.0.0.1");
			tomcat.setConnector(connector);

			// no Tomcat default web.xml: it would register Jasper's JspServlet (not needed by the
			// REST API, and not on the class path); the default servlet + MIME types are added below
			tomcat.setAddDefaultWebXmlToWebapp(false);
			context = tomcat.addWebapp(tomcat.getHost(), CONTEXT_PATH, docBase.toString(), new ContextConfig());
			Tomcat.addDefaultMimeTypeMappings(context);
			Tomcat.addServlet(context, "default", "org.apache.catalina.servlets.DefaultServlet")
					.setLoadOnStartup(1);
			context.addServletMappingDecoded("/", "default");

			if (context instanceof StandardContext) {
				// leak-detection on stop needs --add-opens on Java 17 and only warns without; not useful here
				StandardContext sc = (StandardContext) context;
				sc.setClearReferencesObjectStreamClassCaches(false);
				sc.setClearReferencesRmiTargets(false);
				sc.setClearReferencesThreadLocals(false);
			}
			context.setParentClassLoader(new IsolatingLoader(StockRdf4jServer.class.getClassLoader()));

			// no jar scanning (TLDs, web-fragments, @HandlesTypes): it would take far longer than the start-up
			StandardJarScanner scanner = new StandardJarScanner();
			scanner.setScanClassPath(false);
			scanner.setScanManifest(false);
			StandardJarScanFilter filter = new StandardJarScanFilter();
			filter.setDefaultTldScan(false);
			filter.setDefaultPluggabilityScan(false);
			filter.setTldSkip("*");
			filter.setPluggabilitySkip("*");
			scanner.setJarScanFilter(filter);
			context.setJarScanner(scanner);

			WebResourceRoot resources = new StandardRoot(context);
			for (Path jar : extraJars) {
				Path abs = jar.toAbsolutePath();
				if (!Files.isRegularFile(abs)) {
					throw new IllegalArgumentException("extra jar not found: " + abs);
				}
				resources.addPostResources(new FileResourceSet(resources,
						"/WEB-INF/lib/" + abs.getFileName(), abs.toString(), "/"));
			}
			context.setResources(resources);

			tomcat.start();
			if (context.getState() != LifecycleState.STARTED) {
				throw new IllegalStateException("RDF4J Server web app failed to start: " + context.getStateName());
			}
			int port = tomcat.getConnector().getLocalPort();
			baseUrl = "http://127.0.0.1:" + port + CONTEXT_PATH;
			// the DispatcherServlet is load-on-startup, but make sure the protocol answers
			String protocol = get("/protocol", "text/plain");
			if (protocol.isBlank()) {
				throw new IllegalStateException("no protocol version from " + baseUrl);
			}
		} catch (Exception e) {
			close();
			throw e instanceof RuntimeException ? (RuntimeException) e : new IllegalStateException(e);
		}
		startMillis = (System.nanoTime() - t0) / 1_000_000;
		return this;
	}

	/** e.g. {@code http://127.0.0.1:41234/rdf4j-server} */
	public String baseUrl() {
		requireStarted();
		return baseUrl;
	}

	/** Wall-clock start-up time of the last {@link #start} in ms (incl. WAR explosion on first use). */
	public long startupMillis() {
		return startMillis;
	}

	/** The web application's own class loader (to check what the web app really loads). */
	public ClassLoader webAppClassLoader() {
		requireStarted();
		return context.getLoader().getClassLoader();
	}

	/** {@code GET /protocol}: the RDF4J REST protocol version. */
	public String protocolVersion() {
		return get("/protocol", "text/plain").trim();
	}

	/**
	 * Creates repository {@code id} (memory store + RDFS inferencer) through the REST API
	 * ({@code PUT /repositories/{id}}) and makes it the default for {@link #upload}, {@link #select},
	 * {@link #update}.
	 */
	public void createRepository(String id) {
		createRepository(id, memoryRdfsConfig(id));
	}

	/** {@code PUT /repositories/{id}} with a Turtle repository configuration. */
	public void createRepository(String id, String configTurtle) {
		send(HttpRequest.newBuilder(uri("/repositories/" + enc(id)))
				.header("Content-Type", "text/turtle")
				.PUT(HttpRequest.BodyPublishers.ofString(configTurtle)), 200, 204);
		defaultRepository = id;
	}

	/** Repository configuration: {@code SchemaCachingRDFSInferencer} over a {@code MemoryStore}. */
	public static String memoryRdfsConfig(String id) {
		return "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#>.\n"
				+ "@prefix config: <tag:rdf4j.org,2023:config/>.\n"
				+ "[] a config:Repository ;\n"
				+ "   config:rep.id \"" + id + "\" ;\n"
				+ "   rdfs:label \"" + id + " (memory + RDFS)\" ;\n"
				+ "   config:rep.impl [\n"
				+ "      config:rep.type \"openrdf:SailRepository\" ;\n"
				+ "      config:sail.impl [\n"
				+ "         config:sail.type \"rdf4j:SchemaCachingRDFSInferencer\" ;\n"
				+ "         config:delegate [ config:sail.type \"openrdf:MemoryStore\" ]\n"
				+ "      ]\n"
				+ "   ] .\n";
	}

	/** Adds Turtle data to the default repository ({@code POST /repositories/{id}/statements}). */
	public void upload(String turtle) {
		upload(repo(), turtle);
	}

	public void upload(String repositoryId, String turtle) {
		send(HttpRequest.newBuilder(uri("/repositories/" + enc(repositoryId) + "/statements"))
				.header("Content-Type", "text/turtle; charset=UTF-8")
				.POST(HttpRequest.BodyPublishers.ofString(turtle, StandardCharsets.UTF_8)), 200, 204);
	}

	/**
	 * Replaces a named graph of the default repository with Turtle data, as {@code deploy/init-kb.sh} loads an
	 * ontology file ({@code PUT /repositories/{id}/statements?context=<graph>}).
	 */
	public void uploadInto(String graph, String turtle) {
		send(HttpRequest.newBuilder(uri("/repositories/" + enc(repo()) + "/statements?context=" + enc("<" + graph + ">")))
				.header("Content-Type", "text/turtle; charset=UTF-8")
				.PUT(HttpRequest.BodyPublishers.ofString(turtle, StandardCharsets.UTF_8)), 200, 204);
	}

	/** SPARQL SELECT on the default repository; rows parsed from SPARQL/JSON results. */
	public List<BindingSet> select(String query) {
		return select(repo(), query);
	}

	public List<BindingSet> select(String repositoryId, String query) {
		String json = send(HttpRequest.newBuilder(uri("/repositories/" + enc(repositoryId)))
				.header("Content-Type", "application/x-www-form-urlencoded")
				.header("Accept", SPARQL_JSON)
				.POST(HttpRequest.BodyPublishers.ofString("query=" + enc(query))), 200);
		TupleQueryResultBuilder rows = new TupleQueryResultBuilder();
		SPARQLResultsJSONParser parser = new SPARQLResultsJSONParser(SimpleValueFactory.getInstance());
		parser.setQueryResultHandler(rows);
		try {
			parser.parseQueryResult(new ByteArrayInputStream(json.getBytes(StandardCharsets.UTF_8)));
		} catch (Exception e) {
			throw new IllegalStateException("unparseable SPARQL/JSON result: " + json, e);
		}
		List<BindingSet> out = new ArrayList<>();
		rows.getQueryResult().forEach(out::add);
		return out;
	}

	/** SPARQL UPDATE on the default repository ({@code POST /repositories/{id}/statements}). */
	public void update(String sparqlUpdate) {
		update(repo(), sparqlUpdate);
	}

	public void update(String repositoryId, String sparqlUpdate) {
		send(HttpRequest.newBuilder(uri("/repositories/" + enc(repositoryId) + "/statements"))
				.header("Content-Type", "application/x-www-form-urlencoded")
				.POST(HttpRequest.BodyPublishers.ofString("update=" + enc(sparqlUpdate))), 200, 204);
	}

	/** {@code GET path} (relative to {@link #baseUrl()}), expecting 200. */
	public String get(String path, String accept) {
		return send(HttpRequest.newBuilder(uri(path)).header("Accept", accept).GET(), 200);
	}

	@Override
	public void close() {
		try {
			if (tomcat != null) {
				try {
					tomcat.stop();
				} finally {
					tomcat.destroy();
				}
			}
		} catch (Exception e) {
			System.err.println("[stock-rdf4j] stopping Tomcat: " + e);
		} finally {
			tomcat = null;
			context = null;
			baseUrl = null;
			if (tmp != null) {
				deleteRecursively(tmp);
				tmp = null;
			}
			if (appdataSet) { // close() is idempotent: restore only once
				if (previousAppdata == null) {
					System.clearProperty(APPDATA_PROPERTY);
				} else {
					System.setProperty(APPDATA_PROPERTY, previousAppdata);
				}
				appdataSet = false;
				previousAppdata = null;
			}
		}
	}

	// ---------------------------------------------------------------- plugin-jar helper

	/**
	 * Builds a jar from compiled classes (their {@code .class} files, incl. nested classes, as
	 * found on the test class path) plus {@code META-INF/services} entries
	 * ({@code service interface name -> implementation class names}).
	 */
	public static Path buildJar(Path jar, Map<String, List<Class<?>>> services, List<Class<?>> classes) {
		Manifest mf = new Manifest();
		mf.getMainAttributes().put(Attributes.Name.MANIFEST_VERSION, "1.0");
		try (JarOutputStream out = new JarOutputStream(Files.newOutputStream(jar), mf)) {
			for (Class<?> c : classes) {
				for (Map.Entry<String, byte[]> e : classFiles(c).entrySet()) {
					out.putNextEntry(new JarEntry(e.getKey()));
					out.write(e.getValue());
					out.closeEntry();
				}
			}
			for (Map.Entry<String, List<Class<?>>> s : services.entrySet()) {
				StringBuilder sb = new StringBuilder();
				s.getValue().forEach(c -> sb.append(c.getName()).append('\n'));
				out.putNextEntry(new JarEntry("META-INF/services/" + s.getKey()));
				out.write(sb.toString().getBytes(StandardCharsets.UTF_8));
				out.closeEntry();
			}
		} catch (IOException e) {
			throw new UncheckedIOException(e);
		}
		return jar;
	}

	private static Map<String, byte[]> classFiles(Class<?> c) throws IOException {
		Map<String, byte[]> files = new java.util.LinkedHashMap<>();
		String entry = c.getName().replace('.', '/') + ".class";
		URL url = c.getClassLoader().getResource(entry);
		if (url == null) {
			throw new IllegalStateException("no class file for " + c);
		}
		try (InputStream in = url.openStream()) {
			files.put(entry, in.readAllBytes());
		}
		if ("file".equals(url.getProtocol())) { // nested classes next to it (target/test-classes)
			Path self = Paths.get(URI.create(url.toString()));
			String prefix = c.getSimpleName() + "$";
			try (Stream<Path> siblings = Files.list(self.getParent())) {
				for (Path p : (Iterable<Path>) siblings::iterator) {
					String n = p.getFileName().toString();
					if (n.startsWith(prefix) && n.endsWith(".class")) {
						files.put(entry.substring(0, entry.lastIndexOf('/') + 1) + n, Files.readAllBytes(p));
					}
				}
			}
		}
		return files;
	}

	// ---------------------------------------------------------------- internals

	private String repo() {
		if (defaultRepository == null) {
			throw new IllegalStateException("no repository: call createRepository(id) first");
		}
		return defaultRepository;
	}

	private void requireStarted() {
		if (tomcat == null || baseUrl == null) {
			throw new IllegalStateException("not started");
		}
	}

	private URI uri(String path) {
		requireStarted();
		return URI.create(baseUrl + path);
	}

	private String send(HttpRequest.Builder req, int... ok) {
		HttpRequest r = req.timeout(Duration.ofSeconds(60)).build();
		HttpResponse<String> resp;
		try {
			resp = http.send(r, HttpResponse.BodyHandlers.ofString(StandardCharsets.UTF_8));
		} catch (IOException e) {
			throw new UncheckedIOException(r.method() + " " + r.uri(), e);
		} catch (InterruptedException e) {
			Thread.currentThread().interrupt();
			throw new IllegalStateException(e);
		}
		for (int code : ok) {
			if (resp.statusCode() == code) {
				return resp.body();
			}
		}
		throw new ServerError(r.method() + " " + r.uri(), resp.statusCode(), resp.body());
	}

	private static String enc(String s) {
		return URLEncoder.encode(s, StandardCharsets.UTF_8);
	}

	/** An HTTP error answer of the server. */
	public static final class ServerError extends RuntimeException {
		private final int status;
		private final String body;

		ServerError(String request, int status, String body) {
			super(request + " -> HTTP " + status + ": " + body);
			this.status = status;
			this.body = body;
		}

		public int status() {
			return status;
		}

		public String body() {
			return body;
		}
	}

	static Path locateWar() {
		String p = System.getProperty(WAR_PROPERTY);
		if (p != null && !p.isBlank()) {
			return Paths.get(p);
		}
		return Paths.get("target", "stock-rdf4j", "rdf4j-http-server.war");
	}

	/**
	 * Explodes the WAR once into {@code <war>.exploded/} (reused while the WAR is unchanged);
	 * concurrent JVMs explode into a temp sibling and rename atomically.
	 */
	static synchronized Path explodedWar(Path war) throws IOException {
		Path dir = war.resolveSibling(war.getFileName() + ".exploded");
		String stamp = Files.size(war) + "@" + Files.getLastModifiedTime(war).toMillis();
		Path marker = dir.resolve(".exploded-from");
		if (Files.isRegularFile(marker) && Files.readString(marker).equals(stamp)) {
			return dir;
		}
		Path fresh = Files.createTempDirectory(war.getParent(), ".exploding-");
		try (ZipInputStream zin = new ZipInputStream(Files.newInputStream(war))) {
			for (ZipEntry e; (e = zin.getNextEntry()) != null;) {
				Path target = fresh.resolve(e.getName()).normalize();
				if (!target.startsWith(fresh)) {
					throw new IOException("bad WAR entry " + e.getName());
				}
				if (e.isDirectory()) {
					Files.createDirectories(target);
				} else {
					Files.createDirectories(target.getParent());
					Files.copy(zin, target, StandardCopyOption.REPLACE_EXISTING);
				}
			}
		}
		Files.writeString(fresh.resolve(".exploded-from"), stamp);
		if (Files.exists(dir)) {
			deleteRecursively(dir);
		}
		try {
			Files.move(fresh, dir, StandardCopyOption.ATOMIC_MOVE);
		} catch (IOException raced) {
			deleteRecursively(fresh);
			if (!Files.isRegularFile(marker)) {
				throw raced;
			}
		}
		return dir;
	}

	private static void deleteRecursively(Path root) {
		if (!Files.exists(root)) {
			return;
		}
		try (Stream<Path> walk = Files.walk(root)) {
			walk.sorted(Collections.reverseOrder()).forEach(p -> {
				try {
					Files.deleteIfExists(p);
				} catch (IOException ignored) {
					// best effort (e.g. a file still open on some platform)
				}
			});
		} catch (IOException ignored) {
			// best effort
		}
	}

	/**
	 * Parent class loader for the web app: the JDK (platform loader) plus whatever lives in
	 * Tomcat's own jars (the "common" loader of a stock Tomcat: servlet API, annotations API,
	 * Catalina); everything else on the test class path (RDF4J 5.2.x, Jena, slf4j, plugin
	 * classes, their META-INF/services) is invisible to the web app.
	 */
	static final class IsolatingLoader extends ClassLoader {
		static {
			registerAsParallelCapable();
		}

		private final ClassLoader app;
		private final List<String> allowedPrefixes = new ArrayList<>();

		IsolatingLoader(ClassLoader app) {
			super("stock-tomcat-common", ClassLoader.getPlatformClassLoader());
			this.app = app;
			for (String marker : new String[] { "org.apache.catalina.startup.Tomcat", // tomcat-embed-core
					"javax.servlet.Servlet", // in tomcat-embed-core for the embedded distribution
					"javax.annotation.PostConstruct", // tomcat-annotations-api
					"javax.el.ExpressionFactory", // tomcat-embed-el, if present
					"org.apache.jasper.servlet.JspServlet" }) { // tomcat-embed-jasper, if present
				URL u = app.getResource(marker.replace('.', '/') + ".class");
				if (u != null) {
					String s = u.toString();
					String prefix = s.startsWith("jar:") ? s.substring(0, s.indexOf("!/") + 2)
							: s.substring(0, s.length() - (marker.replace('.', '/') + ".class").length());
					if (!allowedPrefixes.contains(prefix)) {
						allowedPrefixes.add(prefix);
					}
				}
			}
		}

		private boolean allowed(URL u) {
			String s = u.toString();
			for (String p : allowedPrefixes) {
				if (s.startsWith(p)) {
					return true;
				}
			}
			return false;
		}

		@Override
		protected Class<?> findClass(String name) throws ClassNotFoundException {
			URL u = app.getResource(name.replace('.', '/') + ".class");
			if (u != null && allowed(u)) {
				return app.loadClass(name); // the very same Class objects the container uses
			}
			throw new ClassNotFoundException(name);
		}

		@Override
		protected URL findResource(String name) {
			Enumeration<URL> e = findResources(name);
			return e.hasMoreElements() ? e.nextElement() : null;
		}

		@Override
		protected Enumeration<URL> findResources(String name) {
			List<URL> out = new ArrayList<>();
			try {
				for (Enumeration<URL> e = app.getResources(name); e.hasMoreElements();) {
					URL u = e.nextElement();
					if (allowed(u)) {
						out.add(u);
					}
				}
			} catch (IOException ignored) {
				// treat as not found
			}
			return Collections.enumeration(out);
		}

		@Override
		public String toString() {
			return "IsolatingLoader" + allowedPrefixes;
		}
	}
}
