package local.kb.grasp.protocol.rdf4jsuite;

import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.http.HTTPRepository;
import org.eclipse.rdf4j.testsuite.repository.SparqlDatasetTest;

/** RDF4J's {@code SparqlDatasetTest}, through its HTTP client, against the embedded server (see EmptyKnowledgeBase). */
public class HttpSparqlDatasetTest extends SparqlDatasetTest {
    @Override
    protected Repository newRepository() {
        return new HTTPRepository(EmptyKnowledgeBase.repositoryUrl());
    }
}
