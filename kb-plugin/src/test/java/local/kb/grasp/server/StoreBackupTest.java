package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;

import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.impl.LinkedHashModel;
import org.eclipse.rdf4j.model.util.Models;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.RDFParseException;
import org.eclipse.rdf4j.rio.Rio;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code npm run backup} / {@code npm run restore}: a TriG dump gives back every graph and every term
 * as stored (lexical forms, language tags, blank nodes up to renaming), a restore replaces the store
 * in one transaction, and a bad file changes nothing.
 */
class StoreBackupTest {
    /** Terms a careless writer or store would rewrite: lexical forms of numbers, language tags, a blank node, graphs. */
    static final String DATA = """
            @prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
            @prefix ex: <http://example.org/backup#> .
            ex:s ex:double "0.0"^^xsd:double , "1.50E2"^^xsd:double ;
                 ex:int "007"^^xsd:int ; ex:decimal "1.50"^^xsd:decimal ; ex:bool "1"^^xsd:boolean ;
                 ex:label "Griff"@de , "grip" ; ex:restriction [ ex:onProperty ex:p ; ex:max 2 ] .
            """;
    static final String GRAPH = """
            <urn:graph:one> { <http://example.org/backup#g> <http://example.org/backup#p> "in a named graph" . }
            """;

    @TempDir
    Path tmp;

    @Test
    void exportAndRestoreGiveBackEveryTermAndGraph() throws IOException {
        Model original = original();
        Path file = tmp.resolve("kb.trig");
        SailRepository source = KnowledgeBaseStore.open(tmp.resolve("a"));
        try (RepositoryConnection c = source.getConnection()) {
            c.add(original);
            assertEquals(original.size(), StoreBackup.export(source, file));
        } finally {
            source.shutDown();
        }
        assertTrue(Files.readString(file).contains("\"0.0\"^^<http://www.w3.org/2001/XMLSchema#double>")
                || Files.readString(file).contains("\"0.0\"^^xsd:double"), "the lexical form is written as stored");

        Path dataDir = tmp.resolve("restored");
        Files.createDirectories(dataDir);
        SailRepository target = KnowledgeBaseStore.open(dataDir.resolve(StoreConfig.REPOSITORY_ID));
        try (RepositoryConnection c = target.getConnection()) {
            c.add(Rio.parse(new StringReader("<urn:old> <urn:p> <urn:o> ."), "", RDFFormat.NTRIPLES));
            assertEquals(original.size(), StoreBackup.restore(target, file, dataDir));
            Model restored = new LinkedHashModel(QueryResults.asList(c.getStatements(null, null, null, false)));
            assertTrue(Models.isomorphic(original, restored), "restored = original (blank nodes up to renaming)");
        } finally {
            target.shutDown();
        }
        assertTrue(Files.exists(dataDir.resolve(OntologyLoader.MARKER)), "a restored store is not loaded with ontologies/ again");
    }

    @Test
    void aFileThatDoesNotParseLeavesTheStoreAsItWas() throws IOException {
        Path broken = tmp.resolve("broken.trig");
        Files.writeString(broken, GRAPH + "\n<urn:a> <urn:b> \"cut off");
        SailRepository repository = KnowledgeBaseStore.open(tmp.resolve("kb"));
        try (RepositoryConnection c = repository.getConnection()) {
            c.add(original());
            long before = c.size();
            try {
                StoreBackup.restore(repository, broken, tmp);
                throw new AssertionError("a broken file must be refused");
            } catch (RDFParseException expected) {
                // refused: the transaction is rolled back
            }
            assertEquals(before, c.size());
        } finally {
            repository.shutDown();
        }
    }

    static Model original() throws IOException {
        Model m = Rio.parse(new StringReader(DATA), "", RDFFormat.TURTLE);
        m.addAll(Rio.parse(new StringReader(GRAPH), "", RDFFormat.TRIG));
        return m;
    }
}
