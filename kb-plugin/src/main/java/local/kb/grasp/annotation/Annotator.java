package local.kb.grasp.annotation;

import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

import org.eclipse.rdf4j.query.Update;
import org.eclipse.rdf4j.repository.RepositoryConnection;

import local.kb.grasp.sparql.SparqlFiles;

/**
 * Runs the annotation files of {@code sparql/annotation/} as the GUI's Annotator does: the
 * noGrasp update, then the NN-*.ru sequence that infers the geometric conditions,
 * optionally restricted to one object. Each call is one transaction.
 */
public final class Annotator {
    private final RepositoryConnection connection;
    private final SparqlFiles files;

    public Annotator(RepositoryConnection connection, SparqlFiles files) {
        this.connection = connection;
        this.files = files;
    }

    /** Annotates every object in the store. */
    public void annotateAll() {
        annotate(null);
    }

    /** Annotates one object ({@code objectIri}), or all when it is null. */
    public void annotate(String objectIri) {
        run(objectIri, true);
    }

    /**
     * Runs the same annotation and rolls it back: the store is left as it was. For the
     * start-up warm-up, which needs the engine's hot paths run many times on the same part
     * without deleting its conditions between the runs.
     */
    public void rehearse(String objectIri) {
        run(objectIri, false);
    }

    private void run(String objectIri, boolean keep) {
        connection.begin();
        try {
            for (String file : files.annotationUpdates()) {
                String update = files.read(file);
                if (objectIri != null) {
                    update = SparqlFiles.restrict(update, "object", List.of(objectIri));
                }
                Update operation = connection.prepareUpdate(update);
                // The annotation reads asserted geometry only (JenaPortabilityTest runs it without
                // any inference); leaving the inferred rdf:type rdfs:Resource & co. out of every
                // scan of a face, triangle and point makes a large part's annotation ~15 % faster.
                operation.setIncludeInferred(false);
                operation.execute();
            }
            if (keep) {
                connection.commit();
            } else {
                connection.rollback();
            }
        } catch (RuntimeException e) {
            connection.rollback();
            throw e;
        }
    }

    /** Sets (true) or clears (false) the noGrasp flag of the given faces. */
    public void setNoGrasp(Map<String, Boolean> flagsByFace) {
        if (flagsByFace.isEmpty()) {
            return;
        }
        List<String> rows = flagsByFace.entrySet().stream()
                .map(e -> "(" + SparqlFiles.iri(e.getKey()) + " " + e.getValue() + ")")
                .collect(Collectors.toList());
        connection.prepareUpdate(SparqlFiles.fillValues(files.read("annotation/no-grasp.ru"), "(?face ?noGrasp)", rows))
                .execute();
    }
}
