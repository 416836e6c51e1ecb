package local.kb.grasp.brep;

import java.util.Collections;
import java.util.Map;
import java.util.WeakHashMap;
import java.util.concurrent.ConcurrentHashMap;

import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;

/**
 * Parsed faces, kept for the duration of one query evaluation.
 *
 * <p>Why: the annotation update calls {@code kbf:overlappingArea} ~25,000 times over a
 * 3,000-face part; reading a face (≈40 triple look-ups) and unioning its triangles on every
 * call would dominate its ~3 s budget. Reading each face once per evaluation makes a call an
 * envelope test plus, rarely, one small JTS intersection.
 *
 * <p>Why keyed by the evaluation scope: the cache must not outlive the data it was read from.
 * The scope is an object that lives exactly as long as one query evaluation: RDF4J 5 makes a
 * new {@code TripleSource} per evaluation, Jena a new {@code FunctionEnv} (execution context)
 * per query execution. Weak keys drop a scope's faces once the engine lets go of it.
 */
public final class FaceGeometryCache {
    private static final Map<Object, Scope> BY_SCOPE = Collections.synchronizedMap(new WeakHashMap<>());

    /**
     * What one evaluation has read: faces, and the points of their triangulations, which
     * neighbouring faces share (each corner of a prism's side face belongs to two sides and a cap).
     */
    private record Scope(Map<Object, FaceGeometry> faces, Map<Object, Vector3D> points) {}

    private FaceGeometryCache() {}

    /** The face's geometry, read through {@code graph} on first request within {@code scope}. */
    @SuppressWarnings("unchecked")
    public static <N> FaceGeometry get(Object scope, GraphAccess<N> graph, N face) {
        Scope cache = BY_SCOPE.computeIfAbsent(scope, s -> new Scope(new ConcurrentHashMap<>(), new ConcurrentHashMap<>()));
        FaceGeometry geometry = cache.faces().get(face);
        if (geometry == null) {
            // Read outside any lock; two threads may both read a face, and either result is right.
            geometry = FaceGeometry.read(graph, face, (Map<N, Vector3D>) (Map<?, Vector3D>) cache.points());
            cache.faces().put(face, geometry);
        }
        return geometry;
    }
}
