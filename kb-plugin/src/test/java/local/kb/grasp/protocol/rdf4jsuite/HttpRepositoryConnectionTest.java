package local.kb.grasp.protocol.rdf4jsuite;

import org.eclipse.rdf4j.common.transaction.IsolationLevel;
import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.vocabulary.XSD;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryException;
import org.eclipse.rdf4j.repository.http.HTTPRepository;
import org.eclipse.rdf4j.testsuite.repository.RepositoryConnectionTest;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

import java.io.File;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** RDF4J's {@code RepositoryConnectionTest}, through its HTTP client, against the embedded server (see EmptyKnowledgeBase). */
public class HttpRepositoryConnectionTest extends RepositoryConnectionTest {
    @Override
    protected Repository createRepository(File dataDir) {
        return new HTTPRepository(EmptyKnowledgeBase.repositoryUrl());
    }

    /**
     * The one deliberate difference from RDF4J's stores: the knowledge base refuses a literal that is not valid
     * for its datatype (README, "Bad input is refused"), since every query that reads such a number would fail
     * later. RDF4J's test expects {@code "the number four"^^xsd:integer} to be stored; here it is refused and the
     * store holds nothing of it.
     */
    @Override
    @ParameterizedTest
    @MethodSource("parameters")
    public void testGetStatementsMalformedTypedLiteral(IsolationLevel level) {
        setupTest(level);
        Literal invalidIntegerLiteral = vf.createLiteral("the number four", XSD.INTEGER);
        IRI pred = vf.createIRI("urn:pred");
        RepositoryException refused = assertThrows(RepositoryException.class, () -> testCon.add(bob, pred, invalidIntegerLiteral));
        assertTrue(refused.getMessage().contains("'the number four' is not a valid value for datatype"), refused.getMessage());
        assertFalse(testCon.hasStatement(bob, pred, null, false));
    }
}
