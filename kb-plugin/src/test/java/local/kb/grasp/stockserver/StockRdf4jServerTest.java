package local.kb.grasp.stockserver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.query.BindingSet;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import local.kb.grasp.stockserver.fixture.TwiceFunction;
import local.kb.grasp.stockserver.fixture.WhereFunction;

/** Self-check of {@link StockRdf4jServer}: a function jar dropped into a stock RDF4J Server. */
class StockRdf4jServerTest {

	private static final String FUNCTION_SPI = "org.eclipse.rdf4j.query.algebra.evaluation.function.Function";
	private static final String STOCK_VERSION = "5.0.3";

	private static final String DATA = "@prefix ex: <urn:ex:> .\n"
			+ "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
			+ "ex:Gripper rdfs:subClassOf ex:Device .\n"
			+ "ex:g1 a ex:Gripper ; ex:fingers 2 .\n"
			+ "ex:g2 a ex:Gripper ; ex:fingers 3 .\n";

	@TempDir
	Path tmp;

	@Test
	void pluginFunctionWorksInStockServer() {
		Path jar = StockRdf4jServer.buildJar(tmp.resolve("test-functions.jar"),
				Map.of(FUNCTION_SPI, List.of(TwiceFunction.class, WhereFunction.class)),
				List.of(TwiceFunction.class, WhereFunction.class));

		try (StockRdf4jServer server = StockRdf4jServer.startWith(List.of(jar))) {
			System.out.println("[stock-rdf4j] started " + server.baseUrl() + " in " + server.startupMillis()
					+ " ms, protocol " + server.protocolVersion());

			// class-loader check from the outside: the web app's own loader resolves RDF4J from WEB-INF/lib
			String fromLoader = codeSource(server.webAppClassLoader(), FUNCTION_SPI);
			System.out.println("[stock-rdf4j] web-app loader: Function <- " + fromLoader);
			assertTrue(fromLoader.contains("rdf4j-queryalgebra-evaluation-" + STOCK_VERSION + ".jar"), fromLoader);

			server.createRepository("kb");
			server.upload(DATA);

			List<BindingSet> twice = server.select("SELECT (<" + TwiceFunction.IRI + ">(21) AS ?v) {}");
			assertEquals(1, twice.size());
			assertEquals(42, ((Literal) twice.get(0).getValue("v")).intValue());

			// ... and from the inside: what the function itself was linked against
			String where = server.select("SELECT (<" + WhereFunction.IRI + ">() AS ?w) {}")
					.get(0).getValue("w").stringValue();
			System.out.println("[stock-rdf4j] inside the server: " + where);
			assertTrue(where.contains("rdf4j-queryalgebra-evaluation-" + STOCK_VERSION + ".jar"), where);
			assertTrue(where.contains("rdf4j-model-api-" + STOCK_VERSION + ".jar"), where);
			// the plugin class comes from the mounted jar, through the web app's own class loader
			assertTrue(where.contains("test-functions.jar"), where);
			assertTrue(where.contains("plugin-loader=org.apache.catalina.loader."), where);
			assertFalse(where.contains("5.2."), where);

			// standard query over the uploaded data (5 explicit triples)
			List<BindingSet> count = server.select(
					"SELECT (COUNT(*) AS ?n) { ?s ?p ?o FILTER(STRSTARTS(STR(?s), 'urn:ex:')) "
							+ "FILTER(?p != <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> || STRSTARTS(STR(?o), 'urn:ex:')) }");
			assertTrue(((Literal) count.get(0).getValue("n")).intValue() >= 5);
			// explicit ex: triples exactly: the uploaded 5 (RDFS adds only rdf:type/subClassOf closure)
			List<BindingSet> fingers = server.select(
					"SELECT (COUNT(*) AS ?n) (SUM(?f) AS ?sum) { ?g <urn:ex:fingers> ?f }");
			assertEquals(2, ((Literal) fingers.get(0).getValue("n")).intValue());
			// RDFS inferencer really is on: g1, g2 are inferred Devices
			List<BindingSet> devices = server.select("SELECT ?d { ?d a <urn:ex:Device> } ORDER BY ?d");
			assertEquals(2, devices.size());

			// plugin function over data, after an update
			server.update("INSERT DATA { <urn:ex:g3> a <urn:ex:Gripper> ; <urn:ex:fingers> 5 }");
			List<BindingSet> doubled = server.select(
					"SELECT ?g (<" + TwiceFunction.IRI + ">(?f) AS ?v) { ?g <urn:ex:fingers> ?f } ORDER BY ?g");
			assertEquals(List.of(4, 6, 10), doubled.stream()
					.map(b -> ((Literal) b.getValue("v")).intValue()).toList());
		}
	}

	@Test
	void withoutTheJarTheFunctionIsUnknown() {
		try (StockRdf4jServer server = StockRdf4jServer.startWith(List.of())) {
			System.out.println("[stock-rdf4j] (no extra jars) started in " + server.startupMillis() + " ms");
			server.createRepository("kb");
			// the fixture classes ARE on the test class path: they must still be invisible to the web app
			try {
				List<BindingSet> rows = server.select("SELECT (<" + TwiceFunction.IRI + ">(21) AS ?v) {}");
				assertEquals(1, rows.size());
				assertFalse(rows.get(0).hasBinding("v"), "unknown function must not yield a value: " + rows);
			} catch (StockRdf4jServer.ServerError e) {
				System.out.println("[stock-rdf4j] expected error without the jar: HTTP " + e.status() + " "
						+ e.body().lines().findFirst().orElse(""));
				assertTrue(e.status() >= 400 && e.status() < 600);
				assertTrue(e.body().toLowerCase().contains("unknown function")
						|| e.body().contains(TwiceFunction.IRI), e.body());
			}
			try {
				server.webAppClassLoader().loadClass(TwiceFunction.class.getName());
				fail("test-class-path class leaked into the web app");
			} catch (ClassNotFoundException expected) {
				// isolated
			}
		}
	}

	/** The repository configuration docker-compose's init service uses is accepted by the stock server. */
	@Test
	void composeRepositoryConfigWorks() throws Exception {
		Path config = Path.of(System.getProperty("project.root", ".."), "deploy", "kb-repository.ttl");
		try (StockRdf4jServer server = StockRdf4jServer.startWith(List.of())) {
			long t0 = System.nanoTime();
			server.createRepository("kb", Files.readString(config));
			server.upload(DATA);
			// asserted statements only: g1, g2 are Grippers, and nothing infers them Devices
			assertEquals(2, server.select("SELECT ?d { ?d a <urn:ex:Gripper> }").size());
			assertEquals(0, server.select("SELECT ?d { ?d a <urn:ex:Device> }").size());
			assertEquals(2, server.select("SELECT ?d { ?d a/<http://www.w3.org/2000/01/rdf-schema#subClassOf>* <urn:ex:Device> }").size());
			System.out.println("[stock-rdf4j] deploy/kb-repository.ttl: started in " + server.startupMillis()
					+ " ms, create+upload+query " + (System.nanoTime() - t0) / 1_000_000 + " ms");
			t0 = System.nanoTime();
			server.close();
			System.out.println("[stock-rdf4j] stopped in " + (System.nanoTime() - t0) / 1_000_000 + " ms");
		}
	}

	private static String codeSource(ClassLoader cl, String className) {
		try {
			return String.valueOf(Class.forName(className, false, cl).getProtectionDomain().getCodeSource().getLocation());
		} catch (ClassNotFoundException e) {
			throw new AssertionError(e);
		}
	}
}
