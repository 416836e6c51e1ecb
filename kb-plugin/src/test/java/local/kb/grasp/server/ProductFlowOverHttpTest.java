package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.List;

import org.eclipse.rdf4j.query.BindingSet;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import local.kb.grasp.sparql.SparqlFiles;

/**
 * The operator's flow as the GUI drives it, over HTTP against the real server loaded with
 * the real ontologies: flag a face noGrasp, annotate ONE part (the `#@restrict` markers),
 * read its conditions, match with a gripper. Expected counts by hand (docs/demo-parts.md):
 * the cube has 3 pairs of opposite faces and 6 planar faces; the Schunk gripper's
 * "planar parallel from outside" takes each pair (50 mm in 0–110 mm).
 */
class ProductFlowOverHttpTest {
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String CUBE = GRASP + "CubeBlock";
    private static final String FACE1 = "http://kb.local/rest/kb/cad/cube-block.owl#Face1";
    private static final String SCHUNK = "http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox";

    @TempDir
    static Path data;
    private static KnowledgeBaseServer server;
    private static final SparqlFiles FILES = SparqlFiles.ofProject();

    @BeforeAll
    static void start() throws Exception {
        server = KnowledgeBaseServer.start(StoreConfig.forTests(data, FILES.root().resolveSibling("ontologies")));
    }

    @AfterAll
    static void stop() {
        server.close();
    }

    @Test
    void annotateOnePartAndPlanItsGrasps() throws Exception {
        update(SparqlFiles.fillValues(FILES.read("annotation/no-grasp.ru"), "(?face ?noGrasp)", List.of("(<" + FACE1 + "> true)")));
        for (String file : FILES.annotationUpdates()) {
            update(SparqlFiles.restrict(FILES.read(file), "object", List.of(CUBE)));
        }

        List<BindingSet> cube = select(SparqlFiles.appendValues(FILES.read("annotation/conditions.rq"), "?object", List.of("<" + CUBE + ">")));
        assertEquals(9, cube.stream().map(r -> r.getValue("geoCondI")).distinct().count());
        // the flagged face shows in its pair and in its planar condition
        assertEquals(2, cube.stream().filter(r -> r.getValue("face").stringValue().equals(FACE1)
                && r.getValue("noGrasp").stringValue().equals("true")).count());

        // only the restricted part was annotated
        List<BindingSet> other = select(SparqlFiles.appendValues(FILES.read("annotation/conditions.rq"), "?object", List.of("<" + GRASP + "GraspDevObj>")));
        assertEquals(0, other.size());

        List<BindingSet> matches = select(SparqlFiles.appendValues(FILES.read("planning/matches.rq"), "(?object ?gripper)",
                List.of("(<" + CUBE + "> <" + SCHUNK + ">)")));
        assertEquals(3, matches.stream().map(r -> r.getValue("geoCondI")).distinct().count());
        assertEquals(1, matches.stream().filter(r -> r.getValue("valuePassesCheck").stringValue().equals("false")).count());
    }

    private static void update(String sparql) throws Exception {
        SparqlOverHttp.update(server.baseUri(), sparql);
    }

    private static List<BindingSet> select(String query) throws Exception {
        return SparqlOverHttp.select(server.baseUri(), query);
    }
}
