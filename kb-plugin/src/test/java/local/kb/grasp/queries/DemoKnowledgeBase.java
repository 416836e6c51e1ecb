package local.kb.grasp.queries;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.sail.memory.MemoryStore;

import local.kb.grasp.sparql.SparqlFiles;

/**
 * A real RDF4J repository that, like the product's store, holds asserted statements only (no
 * inference), with every file of {@code ontologies/}: vocabularies, grippers,
 * workcell and demo parts.
 */
final class DemoKnowledgeBase implements AutoCloseable {
    static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    static final String SMEROBOTICS = "http://kb.local/rest/kb/smerobotics.owl#";
    static final String SCHUNK = SMEROBOTICS + "SchunkWSG50-110Gearbox";
    static final String VACUUM = SMEROBOTICS + "VacuumGripperSC30";

    final SparqlFiles files = SparqlFiles.ofProject();
    final SailRepository repository = new SailRepository(new MemoryStore());
    final RepositoryConnection connection;

    DemoKnowledgeBase() {
        repository.init();
        connection = repository.getConnection();
        connection.begin();
        for (Path file : ontologyFiles(files.root().resolveSibling("ontologies"))) {
            try {
                connection.add(file.toFile(), RDFFormat.TURTLE);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        connection.commit();
    }

    static List<Path> ontologyFiles(Path dir) {
        try (Stream<Path> walk = Files.walk(dir)) {
            return walk.filter(p -> p.toString().endsWith(".ttl")).sorted().collect(Collectors.toList());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The face IRI of a demo part, per docs/demo-parts.md naming. */
    static String face(String fileStem, int number) {
        return "http://kb.local/rest/kb/cad/" + fileStem + ".owl#Face" + number;
    }

    static String object(String name) {
        return GRASP + name;
    }

    @Override
    public void close() {
        connection.close();
        repository.shutDown();
    }
}
