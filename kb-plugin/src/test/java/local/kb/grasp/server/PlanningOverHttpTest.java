package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.query.BindingSet;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import local.kb.grasp.planning.GraspPlanner;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * plan.ru and grasps.rq as a client sends them, over HTTP against the real server with the real
 * ontologies: annotate the cube, plan it with the Schunk gripper, read the grasps, save one.
 * By hand: the cube's x and y pairs (50 mm) are reachable, its z pair has a face on the table.
 */
class PlanningOverHttpTest {
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String CUBE = GRASP + "CubeBlock";
    private static final String SCHUNK = "http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox";
    private static final String PAIR = "(<" + CUBE + "> <" + SCHUNK + ">)";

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
    void planTheCubeReadItsGraspsAndSaveOne() throws Exception {
        for (String file : FILES.annotationUpdates()) {
            update(SparqlFiles.restrict(FILES.read(file), "object", List.of(CUBE)));
        }
        update(GraspPlanner.planUpdate(FILES, CUBE, SCHUNK));
        List<BindingSet> grasps = select(SparqlFiles.appendValues(FILES.read("planning/grasps.rq"), "(?object ?gripper)", List.of(PAIR)));
        assertFalse(grasps.isEmpty());
        int previousMode = 0, previousPose = 0;
        for (BindingSet b : grasps) {
            int mode = ((Literal) b.getValue("modeRank")).intValue(), pose = ((Literal) b.getValue("poseRank")).intValue();
            assertTrue(mode > previousMode || (mode == previousMode && pose > previousPose), "rank order");
            previousMode = mode;
            previousPose = pose;
            assertFalse(b.getValue("condition").stringValue().isEmpty());
            // outside grasps of a 50 mm cube: the jaw closes to 50 mm, from 20 mm wider
            assertEquals(50, ((Literal) b.getValue("jawOpening")).doubleValue(), 1e-6);
            assertEquals(70, ((Literal) b.getValue("preGraspJawOpening")).doubleValue(), 1e-6);
        }
        List<BindingSet> modes = select(SparqlFiles.appendValues(FILES.read("planning/modes.rq"), "(?object ?gripper)", List.of(PAIR)));
        assertEquals(3, modes.stream().map(b -> b.getValue("mode")).distinct().count(), "the cube's three pairs");
        assertEquals(2, modes.stream().filter(b -> ((Literal) b.getValue("isExecutable")).booleanValue()).count());

        String chosen = grasps.get(grasps.size() - 1).getValue("pose").stringValue();
        update(SparqlFiles.fillValues(FILES.read("planning/save-grasp.ru"), "(?object ?gripper ?pose)",
                List.of("(<" + CUBE + "> <" + SCHUNK + "> <" + chosen + ">)")));
        List<BindingSet> again = select(SparqlFiles.appendValues(FILES.read("planning/grasps.rq"), "(?object ?gripper)", List.of(PAIR)));
        assertEquals(chosen, again.get(0).getValue("pose").stringValue());
        assertTrue(((Literal) again.get(0).getValue("selected")).booleanValue());
        assertEquals(grasps.size(), again.size());

        // planning again replaces the pair's result: as many poses, the saved grasp still first
        update(GraspPlanner.planUpdate(FILES, CUBE, SCHUNK));
        List<BindingSet> replanned = select(SparqlFiles.appendValues(FILES.read("planning/grasps.rq"), "(?object ?gripper)", List.of(PAIR)));
        assertEquals(grasps.size(), replanned.size());
        assertEquals(chosen, replanned.get(0).getValue("pose").stringValue());
    }

    private static void update(String sparql) throws Exception {
        SparqlOverHttp.update(server.baseUri(), sparql);
    }

    private static List<BindingSet> select(String query) throws Exception {
        return SparqlOverHttp.select(server.baseUri(), query);
    }
}
