package local.kb.grasp.server;

import java.util.List;
import java.util.logging.Logger;

import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.Repository;
import org.eclipse.rdf4j.repository.RepositoryConnection;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * At start-up: annotates again every part whose geometric conditions carry IRIs of an earlier
 * version (named from local names alone, so that parts whose local names coincide shared one
 * condition). Without this, a store kept across the upgrade would keep those conditions until
 * the operator happened to annotate each part again, and a part whose merged condition was
 * removed with another part's annotation would silently lack it. A store in the current form
 * costs one query ({@code annotation/outdated-conditions.rq}).
 */
final class ConditionIriMigration {
    private static final Logger LOG = Logger.getLogger(ConditionIriMigration.class.getName());

    private ConditionIriMigration() {
    }

    /** @return the parts annotated again */
    static List<String> run(Repository repository, SparqlFiles files) {
        try (RepositoryConnection conn = repository.getConnection()) {
            List<String> objects = QueryResults.asList(conn.prepareTupleQuery(files.read("annotation/outdated-conditions.rq"))
                    .evaluate()).stream().map(b -> b.getValue("object").stringValue()).toList();
            Annotator annotator = new Annotator(conn, files);
            for (String object : objects) {
                annotator.annotate(object);
            }
            if (!objects.isEmpty()) {
                LOG.info("annotated " + objects.size() + " part(s) again whose conditions had IRIs of an earlier version: " + objects);
            }
            return objects;
        }
    }
}
