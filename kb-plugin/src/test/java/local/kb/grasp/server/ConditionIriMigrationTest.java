package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import local.kb.grasp.sparql.SparqlFiles;

/**
 * A store kept from an earlier version (conditions named grasp:Class_ObjectLocalName_FaceLocalName)
 * is brought to docs/design.md's rule at start-up: each part with such conditions is annotated again,
 * and afterwards every condition is minted in its face's namespace. On the product's own store.
 */
class ConditionIriMigrationTest {
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final String CUBE = "http://kb.local/rest/kb/cad/cube-block.owl#";
    private static final String RING = "http://kb.local/rest/kb/cad/bearing-ring.owl#";
    private final SparqlFiles files = SparqlFiles.ofProject();

    @TempDir
    Path tmp;

    @Test
    void partsWithConditionsOfAnEarlierVersionAreAnnotatedAgain() throws IOException {
        SailRepository repository = KnowledgeBaseStore.open(tmp.resolve("kb"));
        try (RepositoryConnection conn = repository.getConnection()) {
            Path ontologies = files.root().resolveSibling("ontologies");
            EngineWarmUp.loadVocabularies(conn, ontologies);
            conn.begin();
            for (String part : List.of("cube-block", "bearing-ring", "cylinder-basic")) {
                conn.add(Files.newInputStream(ontologies.resolve("parts").resolve(part + ".ttl")), "", RDFFormat.TURTLE);
            }
            // the earlier version's conditions of CubeBlock (one pair, one face) and BearingRing (one cylinder)
            conn.prepareUpdate("PREFIX cad: <http://kb.local/rest/kb/cad.owl#> PREFIX grasp: <" + GRASP + "> INSERT DATA { "
                    + "grasp:TwoParallelPlanarFacesOutwards_CubeBlock_Face1-Face2 a grasp:TwoParallelPlanarFacesOutwards ; "
                    + "  cad:contains <" + CUBE + "Face1> , <" + CUBE + "Face2> ; cad:distanceEuclidean 50.0 ; grasp:overlappingArea 2500.0 . "
                    + "grasp:PlanarFaceOutwards_CubeBlock_Face3 a grasp:PlanarFaceOutwards ; cad:contains <" + CUBE + "Face3> ; cad:area 2500.0 . "
                    + "grasp:CylindricalFaceOutwards_BearingRing_Face1 a grasp:CylindricalFaceOutwards ; cad:contains <" + RING + "Face1> ; cad:radius 30.0 . }")
                    .execute();
            conn.commit();

            List<String> migrated = ConditionIriMigration.run(repository, files);

            assertEquals(Set.of(GRASP + "CubeBlock", GRASP + "BearingRing"), Set.copyOf(migrated), "CylinderBasic was never annotated");
            assertEquals(Set.of(), conditionIris(conn, GRASP), "no condition in the grasp: namespace is left");
            Set<String> cube = conditionIris(conn, CUBE);
            // 6 faces (PlanarFaceOutwards) + 3 opposite pairs, docs/demo-parts.md
            assertEquals(9, cube.size(), cube::toString);
            assertTrue(cube.contains(CUBE + "TwoParallelPlanarFacesOutwards_Face1-Face2"), cube::toString);
            // 2 cylinders, 2 annuli, 1 pair
            assertEquals(5, conditionIris(conn, RING).size());
            assertEquals(Set.of(), conditionIris(conn, "http://kb.local/rest/kb/cad/cylinder-basic.owl#"));
            // in the current form, a second start does nothing
            assertEquals(List.of(), ConditionIriMigration.run(repository, files));
        } finally {
            repository.shutDown();
        }
    }

    private static Set<String> conditionIris(RepositoryConnection conn, String namespace) {
        String q = "PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> PREFIX grasp: <" + GRASP + "> "
                + "SELECT DISTINCT ?c WHERE { ?c a ?k . ?k rdfs:subClassOf grasp:GeometricCondition "
                + "FILTER (STRSTARTS(STR(?c), \"" + namespace + "\")) }";
        Set<String> out = new TreeSet<>();
        QueryResults.asList(conn.prepareTupleQuery(q).evaluate()).forEach(b -> out.add(b.getValue("c").stringValue()));
        return out;
    }
}
