package local.kb.grasp.portability;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.StringReader;
import java.nio.file.Path;
import java.util.Set;
import java.util.TreeSet;

import org.apache.jena.query.Dataset;
import org.apache.jena.query.DatasetFactory;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.apache.jena.riot.RDFParser;
import org.apache.jena.update.UpdateAction;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.sail.memory.MemoryStore;
import org.junit.jupiter.api.Test;

import local.kb.grasp.parts.PartListFixture;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * The Part library's files on two engines: an upload into a temporary graph, parts/record-upload.ru on
 * it, parts/accept-upload.ru (the way of a store without REST transactions), then parts/list.rq. RDF4J
 * and Jena ARQ answer the same rows, the dates aside (each engine's clock); both record one xsd:dateTime.
 */
class PartListPortabilityTest {
    private static final String GRAPH = "urn:upload:portability";
    private final SparqlFiles files = SparqlFiles.ofProject();

    @Test
    void recordingAnUploadAndListingThePartsAgreeBetweenRdf4jAndJena() throws Exception {
        SailRepository rdf4j = new SailRepository(new MemoryStore());
        rdf4j.init();
        Dataset jena = DatasetFactory.createTxnMem();
        String turtle = PartListFixture.turtle(files);
        try (RepositoryConnection connection = rdf4j.getConnection()) {
            for (Path file : ontologyFiles()) {
                connection.add(file.toFile(), RDFFormat.TURTLE);
                RDFDataMgr.read(jena, file.toUri().toString());
            }
            connection.add(new StringReader(turtle), "", RDFFormat.TURTLE, SimpleValueFactory.getInstance().createIRI(GRAPH));
            RDFParser.create().source(new StringReader(turtle)).lang(Lang.TURTLE).parse(jena.getNamedModel(GRAPH).getGraph());
            for (String update : new String[] {PartListFixture.recordUpload(files, GRAPH, PartListFixture.FILE_NAME),
                    PartListFixture.acceptUpload(files, GRAPH)}) {
                connection.prepareUpdate(update).execute();
                UpdateAction.parseExecute(update, jena);
            }
            String list = files.read("parts/list.rq");
            Set<String> fromRdf4j = withoutDates(ResultRows.of(connection, list));
            Set<String> fromJena = withoutDates(ResultRows.of(jena, list));
            assertEquals(fromRdf4j, fromJena, "parts/list.rq");
            String base = fromRdf4j.stream().filter(r -> r.contains("object=" + PartListFixture.BASE + " ")).findFirst().orElseThrow();
            assertTrue(base.contains("assembly=" + PartListFixture.ASSEMBLY + " ") && base.contains("added=<dateTime> ")
                    && base.contains("source=" + PartListFixture.FILE_NAME + " "), base);
            assertEquals(1, fromRdf4j.stream().filter(r -> r.contains("object=" + PartListFixture.PIN + " ")).count(), "the pin placed twice is one row");
        } finally {
            rdf4j.shutDown();
        }
    }

    /** The rows with each xsd:dateTime (the engines' clocks differ) as "<dateTime>", checking it is one. */
    private static Set<String> withoutDates(Set<String> rows) {
        Set<String> out = new TreeSet<>();
        for (String row : rows) {
            out.add(row.replaceAll("(added|assemblyAdded)=\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d(\\.\\d+)?(Z|[+-]\\d\\d:\\d\\d)? ", "$1=<dateTime> "));
        }
        return out;
    }

    private Iterable<Path> ontologyFiles() throws Exception {
        try (var walk = java.nio.file.Files.walk(files.root().resolveSibling("ontologies"))) {
            return walk.filter(p -> p.toString().endsWith(".ttl")).sorted().toList();
        }
    }
}
