package local.kb.grasp.protocol.rdf4jsuite;

import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.http.HTTPRepository;
import org.eclipse.rdf4j.testsuite.repository.TupleQueryResultTest;
import org.junit.jupiter.api.Disabled;
import org.junit.jupiter.api.Test;

/** RDF4J's {@code TupleQueryResultTest}, through its HTTP client, against the embedded server (see EmptyKnowledgeBase). */
public class HttpTupleQueryResultTest extends TupleQueryResultTest {
    @Override
    protected Repository newRepository() {
        return new HTTPRepository(EmptyKnowledgeBase.repositoryUrl());
    }

    /** Disabled as in RDF4J's own HTTPTupleQueryResultTest: see docs/protocol.md. */
    @Override
    @Test
    @Disabled("a store-side check of an embedded connection: over HTTP the result is read by the client, "
            + "the server's connection is closed when the answer is sent (RDF4J disables it for HTTPRepository too)")
    public void testNotClosingResultThrowsException() {
    }
}
