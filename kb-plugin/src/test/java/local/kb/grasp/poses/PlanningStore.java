package local.kb.grasp.poses;

import java.io.IOException;
import java.io.StringReader;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.sail.memory.MemoryStore;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.planning.GraspPlanner;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * A real RDF4J repository without inference (asserted triples only, like the product's store)
 * holding every file of {@code ontologies/} plus any test parts, annotated, for the planning tests.
 */
final class PlanningStore implements AutoCloseable {
    static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    static final String SMEROBOTICS = "http://kb.local/rest/kb/smerobotics.owl#";
    static final String SCHUNK = SMEROBOTICS + "SchunkWSG50-110Gearbox";
    static final String VACUUM = SMEROBOTICS + "VacuumGripperSC30";
    static final List<String> DEMO_PARTS = List.of("CubeBlock", "CylinderBasic", "GraspDevObj", "BearingRing",
            "SlottedBlock", "FlangedShaft");

    final SparqlFiles files = SparqlFiles.ofProject();
    final SailRepository repository = new SailRepository(new MemoryStore());
    final RepositoryConnection connection;

    PlanningStore(String... extraTurtle) {
        repository.init();
        connection = repository.getConnection();
        connection.begin();
        try (Stream<Path> walk = Files.walk(files.root().resolveSibling("ontologies"))) {
            for (Path file : walk.filter(p -> p.toString().endsWith(".ttl")).sorted().toList()) {
                connection.add(file.toFile(), RDFFormat.TURTLE);
            }
            for (String turtle : extraTurtle) {
                connection.add(new StringReader(turtle), "", RDFFormat.TURTLE);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        connection.commit();
        new Annotator(connection, files).annotateAll();
    }

    GraspPlanner planner() {
        return new GraspPlanner(connection, files);
    }

    void plan(String object, String gripper) {
        planner().planPoses(object, gripper);
    }

    List<BindingSet> select(String query) {
        return QueryResults.asList(connection.prepareTupleQuery(query).evaluate());
    }

    void update(String update) {
        connection.prepareUpdate(update).execute();
    }

    /** A file of sparql/ with a trailing {@code VALUES (?object ?gripper) { (<o> <g>) }}. */
    List<BindingSet> forPair(String file, String object, String gripper) {
        return select(SparqlFiles.appendValues(files.read(file), "(?object ?gripper)",
                List.of("(<" + object + "> <" + gripper + ">)")));
    }

    @Override
    public void close() {
        connection.close();
        repository.shutDown();
    }
}
