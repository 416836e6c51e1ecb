package local.kb.grasp.brep;

/**
 * A face whose geometry is missing or unusable for the asked computation (no triangulation,
 * not planar, zero normal, ...), or a pair that is not one (not antiparallel). The SPARQL
 * functions turn it into an evaluation error, so a BIND leaves its variable unbound instead
 * of killing the query.
 *
 * <p>Without a stack trace: it is the functions' way of saying "no value", thrown for most of
 * the ~50,000 candidate pairs of a large part's pair search, and only its message ever reaches
 * anyone. Filling in a stack trace deep in the query engine costs microseconds each time.
 */
public class FaceGeometryException extends RuntimeException {
    public FaceGeometryException(String message) {
        super(message, null, false, false);
    }
}
