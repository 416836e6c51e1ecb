package local.kb.grasp.portability;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;

import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import local.kb.grasp.server.KnowledgeBaseServer;
import local.kb.grasp.server.StoreConfig;
import local.kb.grasp.sparql.SparqlFiles;
import local.kb.grasp.stockserver.StockRdf4jServer;

/**
 * The deployment promise of README/docker-compose: the plugin jar as built
 * ({@code target/kb-plugin-functions.jar}, JTS and commons-math3 relocated inside) dropped
 * into a STOCK RDF4J Server 5.0.3 web app serves the product's query files with the same
 * results as the embedded store. Runs after {@code package} (failsafe), on the real jar.
 */
class StockServerCompatibilityIT {
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String SMEROBOTICS = "http://kb.local/rest/kb/smerobotics.owl#";

    private final SparqlFiles files = SparqlFiles.ofProject();

    @TempDir
    Path tmp;

    @Test
    void annotationMatchingAndPlanningGiveTheSameResultsOnAStockRdf4jServer() throws Exception {
        Path pluginJar = Path.of(System.getProperty("plugin.jar", "target/kb-plugin-functions.jar"));
        assertTrue(Files.isRegularFile(pluginJar), "build the plugin jar first (mvn package): " + pluginJar);
        Path ontologies = files.root().resolveSibling("ontologies");
        List<Path> ontologyFiles;
        try (var walk = Files.walk(ontologies)) {
            ontologyFiles = walk.filter(p -> p.toString().endsWith(".ttl")).sorted().toList();
        }

        try (StockRdf4jServer stock = StockRdf4jServer.startWith(List.of(pluginJar));
                KnowledgeBaseServer embedded = KnowledgeBaseServer.start(StoreConfig.forTests(tmp.resolve("data"), ontologies));
                RepositoryConnection local = embedded.repository().getConnection()) {
            // the configuration docker-compose's init service creates (NativeStore, no inference)
            stock.createRepository("kb", Files.readString(files.root().resolveSibling("deploy").resolve("kb-repository.ttl")));
            // as deploy/init-kb.sh loads them: each file into its graph <urn:kb:file:RELATIVE/PATH>
            for (Path file : ontologyFiles) {
                stock.uploadInto("urn:kb:file:" + ontologies.relativize(file).toString().replace('\\', '/'), Files.readString(file));
            }
            for (String update : files.annotationUpdates()) {
                stock.update(files.read(update));
                local.prepareUpdate(files.read(update)).execute();
            }

            String conditions = files.read("annotation/conditions.rq");
            Set<String> onStock = ResultRows.of(stock.select(conditions));
            assertFalse(onStock.isEmpty());
            assertEquals(ResultRows.of(QueryResults.asList(local.prepareTupleQuery(conditions).evaluate())), onStock,
                    "conditions.rq, stock RDF4J Server 5.0.3 vs embedded store");

            for (String part : List.of("GraspDevObj", "CubeBlock", "SlottedBlock")) {
                for (String gripper : List.of("SchunkWSG50-110Gearbox", "VacuumGripperSC30")) {
                    String matches = SparqlFiles.appendValues(files.read("planning/matches.rq"), "(?object ?gripper)",
                            List.of("(<" + GRASP + part + "> <" + SMEROBOTICS + gripper + ">)"));
                    Set<String> rows = ResultRows.of(stock.select(matches));
                    assertFalse(rows.isEmpty(), part + " x " + gripper);
                    assertEquals(ResultRows.of(QueryResults.asList(local.prepareTupleQuery(matches).evaluate())), rows,
                            "matches.rq for " + part + " x " + gripper);
                }
            }

            // the pose planner inside the stock server: plan.ru, then the robot program's query
            for (String gripper : List.of("SchunkWSG50-110Gearbox", "VacuumGripperSC30")) {
                String pair = "(<" + GRASP + "CubeBlock> <" + SMEROBOTICS + gripper + ">)";
                String plan = SparqlFiles.restrictRows(files.read("planning/plan.ru"), "(?object ?gripper)", List.of(pair));
                stock.update(plan);
                local.prepareUpdate(plan).execute();
                String grasps = SparqlFiles.appendValues(files.read("planning/grasps.rq"), "(?object ?gripper)", List.of(pair));
                Set<String> rows = ResultRows.rounded(ResultRows.of(stock.select(grasps)));
                assertFalse(rows.isEmpty(), "grasps of the cube with " + gripper);
                assertEquals(ResultRows.rounded(ResultRows.of(QueryResults.asList(local.prepareTupleQuery(grasps).evaluate()))), rows,
                        "grasps.rq for the cube with " + gripper);
            }
        }
    }
}
