package local.kb.grasp.protocol.rdf4jsuite;

import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.http.HTTPRepository;
import org.eclipse.rdf4j.testsuite.repository.RepositoryConnectionTest;

import java.io.File;
/** RDF4J's {@code RepositoryConnectionTest}, through its HTTP client, against the embedded server (see EmptyKnowledgeBase). */
public class HttpRepositoryConnectionTest extends RepositoryConnectionTest {
    @Override
    protected Repository createRepository(File dataDir) {
        return new HTTPRepository(EmptyKnowledgeBase.repositoryUrl());
    }
}
