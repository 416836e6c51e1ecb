package local.kb.grasp.protocol.rdf4jsuite;

import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.http.HTTPRepository;
import org.eclipse.rdf4j.testsuite.repository.SparqlAggregatesTest;

/** RDF4J's {@code SparqlAggregatesTest}, through its HTTP client, against the embedded server (see EmptyKnowledgeBase). */
public class HttpSparqlAggregatesTest extends SparqlAggregatesTest {
    @Override
    protected Repository newRepository() {
        return new HTTPRepository(EmptyKnowledgeBase.repositoryUrl());
    }
}
