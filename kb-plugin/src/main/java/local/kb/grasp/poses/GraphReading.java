package local.kb.grasp.poses;

import java.util.ArrayList;
import java.util.List;

import org.eclipse.rdf4j.model.vocabulary.RDF;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.FaceGeometryCache;
import local.kb.grasp.brep.GraphAccess;
import local.kb.grasp.vocab.CAD;
import local.kb.grasp.vocab.SMEROBOTICS;
import local.kb.grasp.vocab.SWDL;

/** What the pose planner reads from a graph besides faces: matrices, directions, types, shapes. */
final class GraphReading<N> {
    private static final String[] ENTRIES = new String[16];

    static {
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) {
                ENTRIES[r * 4 + c] = CAD.NAMESPACE + "a" + (r + 1) + (c + 1);
            }
        }
    }

    final GraphAccess<N> graph;
    /** The cache scope of the faces read (one query evaluation). */
    final Object scope;

    GraphReading(GraphAccess<N> graph, Object scope) {
        this.graph = graph;
        this.scope = scope;
    }

    /** The node's {@code swdl:transformation}, the identity when it has none. */
    Rigid transformation(N node) {
        return transformation(node, SWDL.TRANSFORMATION.stringValue());
    }

    /** The matrix the node's {@code predicate} names, the identity when it has none. */
    Rigid transformation(N node, String predicate) {
        N matrix = graph.object(node, predicate);
        if (matrix == null) {
            return Rigid.IDENTITY;
        }
        List<N> values = graph.firstObjects(matrix, ENTRIES);
        double[] m = new double[16];
        for (int i = 0; i < 16; i++) {
            Double v = values.get(i) == null ? null : graph.number(values.get(i));
            if (v == null) {
                throw new PlanningException("transformation " + matrix + " lacks " + ENTRIES[i]);
            }
            m[i] = v;
        }
        return Rigid.of(m);
    }

    /** The {@code cad:x y z} of a direction or point node, or null. */
    double[] vector(N node) {
        if (node == null || !graph.isResource(node)) {
            return null;
        }
        List<N> xyz = graph.firstObjects(node, CAD.X.stringValue(), CAD.Y.stringValue(), CAD.Z.stringValue());
        double[] v = new double[3];
        for (int i = 0; i < 3; i++) {
            Double d = xyz.get(i) == null ? null : graph.number(xyz.get(i));
            if (d == null) {
                return null;
            }
            v[i] = d;
        }
        return v;
    }

    Double number(N subject, String predicate) {
        N value = graph.object(subject, predicate);
        return value == null ? null : graph.number(value);
    }

    boolean hasType(N subject, String typeIri) {
        for (N type : graph.objects(subject, RDF.TYPE.stringValue())) {
            if (typeIri.equals(graph.iri(type))) {
                return true;
            }
        }
        return false;
    }

    /** The faces of the object's {@code smerobotics:shape} (compound → solids → shells → faces). */
    List<N> shapeFaces(N object) {
        List<N> faces = new ArrayList<>();
        for (N compound : graph.objects(object, SMEROBOTICS.SHAPE.stringValue())) {
            for (N solid : graph.objects(compound, CAD.CONTAINS.stringValue())) {
                for (N shell : graph.objects(solid, CAD.BOUNDED_BY.stringValue())) {
                    faces.addAll(graph.objects(shell, CAD.CONTAINS.stringValue()));
                }
            }
        }
        return faces;
    }

    FaceGeometry face(N face) {
        return FaceGeometryCache.get(scope, graph, face);
    }

    /** All triangles of the given faces, flattened. */
    double[] triangles(List<N> faces) {
        List<double[]> parts = new ArrayList<>();
        int length = 0;
        for (N f : faces) {
            double[] t = face(f).triangleArray();
            parts.add(t);
            length += t.length;
        }
        double[] all = new double[length];
        int at = 0;
        for (double[] t : parts) {
            System.arraycopy(t, 0, all, at, t.length);
            at += t.length;
        }
        return all;
    }
}
