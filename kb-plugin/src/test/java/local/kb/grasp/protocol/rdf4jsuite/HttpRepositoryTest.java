package local.kb.grasp.protocol.rdf4jsuite;

import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.http.HTTPRepository;
import org.eclipse.rdf4j.testsuite.repository.RepositoryTest;

/** RDF4J's {@code RepositoryTest}, through its HTTP client, against the embedded server (see EmptyKnowledgeBase). */
public class HttpRepositoryTest extends RepositoryTest {
    @Override
    protected Repository createRepository() {
        return new HTTPRepository(EmptyKnowledgeBase.repositoryUrl());
    }
}
