package local.kb.grasp.brep;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.eclipse.rdf4j.model.vocabulary.RDF;

import local.kb.grasp.vocab.CAD;

/**
 * Reads one {@code cad:Face} from a graph, following the OntoBREP contract (docs/design.md).
 * Types are checked on the asserted {@code rdf:type} values or on the surface's own
 * properties, because the store may run without RDFS inference.
 */
final class FaceReader<N> {
    private static final String TYPE = RDF.TYPE.stringValue();

    private static final String X = CAD.X.stringValue(), Y = CAD.Y.stringValue(), Z = CAD.Z.stringValue();
    private static final String FIRST = CAD.FIRST_NODE.stringValue(), SECOND = CAD.SECOND_NODE.stringValue(),
            THIRD = CAD.THIRD_NODE.stringValue();

    private static final String[] FACE_PROPERTIES = {CAD.HAS_FORWARD_ORIENTATION.stringValue(),
            CAD.REPRESENTED_BY.stringValue(), CAD.TRIANGULATED_BY.stringValue()};
    /** What a surface without cad:directionNormal is recognised by (looked up first, on its own). */
    private static final String[] SURFACE_PROPERTIES = {CAD.DIRECTION_Z.stringValue(), CAD.POSITION.stringValue(),
            CAD.RADIUS.stringValue()};

    private final GraphAccess<N> graph;
    /**
     * Points already read: neighbouring triangles share their nodes (a fan of n triangles has
     * n + 2 nodes, not 3n), and so do neighbouring faces when the map is shared across the
     * faces of one query evaluation ({@link FaceGeometryCache}). Each node is read with one
     * scan of its triples; reading points is most of the cost of reading a face.
     */
    private final Map<N, Vector3D> points;

    FaceReader(GraphAccess<N> graph) {
        this(graph, new HashMap<>());
    }

    FaceReader(GraphAccess<N> graph, Map<N, Vector3D> points) {
        this.graph = graph;
        this.points = points;
    }

    FaceGeometry read(N face) {
        if (!graph.isResource(face)) {
            throw new FaceGeometryException("not a face resource: " + face);
        }
        String name = String.valueOf(face);
        // one scan of the face's own triples, one of its surface's
        List<List<N>> properties = graph.allObjects(face, FACE_PROPERTIES);
        Boolean forward = properties.get(0).isEmpty() ? null : graph.bool(properties.get(0).get(0));
        N surface = properties.get(1).isEmpty() ? null : properties.get(1).get(0);
        // A missing orientation means "as the surface says": OntoBREP writers that omit it
        // only ever emit forward faces.
        List<N> triangulations = properties.get(2);
        return new FaceGeometry(name, surface(surface), forward == null || forward, () -> triangles(face, triangulations));
    }

    private Surface surface(N s) {
        if (s == null) {
            return new Surface.Other();
        }
        // The common case, a plane with cad:directionNormal, by one look-up of that triple: a
        // whole-surface scan would also materialise its axes, which nothing here uses.
        Vector3D normal = vector(graph.object(s, CAD.DIRECTION_NORMAL.stringValue()));
        if (normal != null) {
            return new Surface.Plane(normal, lazyVector(s, CAD.POSITION.stringValue()));
        }
        List<N> p = graph.firstObjects(s, SURFACE_PROPERTIES);
        if (hasType(s, CAD.PLANE.stringValue())) {
            Vector3D position = vector(p.get(1));
            return new Surface.Plane(vector(p.get(0)), () -> position);
        }
        Double radius = p.get(2) == null ? null : graph.number(p.get(2));
        if (radius != null || hasType(s, CAD.CYLINDRICAL_SURFACE.stringValue())) {
            return new Surface.Cylinder(vector(p.get(1)), vector(p.get(0)),
                    radius == null ? Double.NaN : radius);
        }
        return new Surface.Other();
    }

    /** All triangles of all triangulations, flattened: 9 doubles (3 points) per triangle. */
    private double[] triangles(N face, List<N> triangulations) {
        List<double[]> points = new ArrayList<>();
        for (N triangulation : triangulations) {
            for (N triangle : graph.objects(triangulation, CAD.CONTAINS.stringValue())) {
                List<N> nodes = graph.firstObjects(triangle, FIRST, SECOND, THIRD);
                Vector3D p1 = point(nodes.get(0));
                Vector3D p2 = point(nodes.get(1));
                Vector3D p3 = point(nodes.get(2));
                if (p1 == null || p2 == null || p3 == null) {
                    throw new FaceGeometryException("triangle " + triangle + " of face " + face
                            + " lacks a node with cad:x, cad:y, cad:z");
                }
                points.add(p1.toArray());
                points.add(p2.toArray());
                points.add(p3.toArray());
            }
        }
        double[] flat = new double[points.size() * 3];
        for (int i = 0; i < points.size(); i++) {
            System.arraycopy(points.get(i), 0, flat, i * 3, 3);
        }
        return flat;
    }

    private Vector3D point(N node) {
        if (node == null) {
            return null;
        }
        Vector3D p = points.get(node);
        if (p == null) {
            p = coordinates(node);
            if (p != null) {
                points.put(node, p); // misses are not kept: they end the face with an error anyway
            }
        }
        return p;
    }

    /** The coordinates behind (subject, predicate), read when first asked for (the plane's position: only pairs need it). */
    private java.util.function.Supplier<Vector3D> lazyVector(N subject, String predicate) {
        return new java.util.function.Supplier<>() {
            private Vector3D value;
            private boolean read;

            @Override
            public synchronized Vector3D get() {
                if (!read) {
                    value = vector(graph.object(subject, predicate));
                    read = true;
                }
                return value;
            }
        };
    }

    private Vector3D vector(N node) {
        return node == null || !graph.isResource(node) ? null : coordinates(node);
    }

    private Vector3D coordinates(N node) {
        List<N> xyz = graph.firstObjects(node, X, Y, Z);
        Double x = xyz.get(0) == null ? null : graph.number(xyz.get(0));
        Double y = xyz.get(1) == null ? null : graph.number(xyz.get(1));
        Double z = xyz.get(2) == null ? null : graph.number(xyz.get(2));
        return x == null || y == null || z == null ? null : new Vector3D(x, y, z);
    }

    private boolean hasType(N subject, String typeIri) {
        for (N type : graph.objects(subject, TYPE)) {
            if (typeIri.equals(graph.iri(type))) {
                return true;
            }
        }
        return false;
    }
}
