package local.kb.grasp.brep;

import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.locationtech.jts.geom.Geometry;

/**
 * What the plugin knows about one {@code cad:Face}: its surface, its orientation and its
 * triangulation. The triangulation is the face's region: it already contains holes and
 * curved boundaries exactly as the part is rendered, whereas the arcs of OntoBREP wires have
 * ambiguous directions. Immutable apart from the lazily built planar region.
 */
public final class FaceGeometry {
    private final String name;
    private final Surface surface;
    private final boolean forward;
    /**
     * Read on first use: the pair search needs only the surface of every planar face, the
     * triangles only of the few faces whose normals pair up (500 of 10,000 on a faceted part).
     */
    private final java.util.function.Supplier<double[]> triangleReader;
    /** Built on first use; a benign race at worst builds them twice. */
    private volatile double[] triangles;
    private volatile PlanarRegion planarRegion;

    FaceGeometry(String name, Surface surface, boolean forward, java.util.function.Supplier<double[]> triangleReader) {
        this.name = name;
        this.surface = surface;
        this.forward = forward;
        this.triangleReader = triangleReader;
    }

    /** The triangles' corners, flattened: 9 doubles (x y z of three nodes) per triangle. */
    private double[] triangles() {
        double[] t = triangles;
        if (t == null) {
            t = triangleReader.get();
            triangles = t;
        }
        return t;
    }

    /** Reads a face from any engine's graph. */
    public static <N> FaceGeometry read(GraphAccess<N> graph, N face) {
        return new FaceReader<>(graph).read(face);
    }

    /** Reads a face, taking already read points from (and adding new ones to) {@code points}. */
    static <N> FaceGeometry read(GraphAccess<N> graph, N face, java.util.Map<N, Vector3D> points) {
        return new FaceReader<>(graph, points).read(face);
    }

    public String name() {
        return name;
    }

    public Surface surface() {
        return surface;
    }

    /** {@code cad:hasForwardOrientation}; true when absent. */
    public boolean forwardOrientation() {
        return forward;
    }

    /**
     * The triangles' corners as text, 9 numbers (x y z of three nodes, wound outwards) per
     * triangle separated by spaces: what the GUI draws (sparql/brep/triangles.rq). Integral
     * millimetres print without ".0", which keeps a big part's JSON shorter.
     */
    public String packedTriangleCoordinates() {
        double[] triangles = triangles();
        StringBuilder text = new StringBuilder(triangles.length * 8);
        for (int i = 0; i < triangles.length; i++) {
            if (i > 0) {
                text.append(' ');
            }
            double v = triangles[i];
            if (v == Math.rint(v) && Math.abs(v) < 1e15) {
                text.append((long) v);
            } else {
                text.append(v);
            }
        }
        return text.toString();
    }

    /**
     * The triangles' corners, flattened: 9 doubles (x y z of three nodes, wound outwards) per
     * triangle. The array is shared: callers must not change it.
     */
    public double[] triangleArray() {
        return triangles();
    }

    public int triangleCount() {
        return triangles().length / 9;
    }

    public boolean isPlanar() {
        return surface instanceof Surface.Plane;
    }

    /**
     * The unit outward normal of a planar face: the plane's normal, negated for a reversed face
     * (docs/design.md "Orientation"). Needs the surface only, not the triangles.
     */
    public Vector3D outwardNormal() {
        if (!(surface instanceof Surface.Plane plane) || plane.normal() == null || plane.normal().getNorm() < 1e-12) {
            throw new FaceGeometryException("face " + name + " is not planar or its plane has no normal");
        }
        Vector3D n = plane.normal().normalize();
        return forward ? n : n.negate();
    }

    /** A point of a planar face's plane: its {@code cad:position}, else a corner of its triangulation. */
    public Vector3D planePoint() {
        if (surface instanceof Surface.Plane plane && plane.position().get() != null) {
            return plane.position().get();
        }
        requireTriangles();
        double[] t = triangles();
        return new Vector3D(t[0], t[1], t[2]);
    }

    /**
     * Area in mm²: of the planar region for a plane (overlapping or duplicated triangles count
     * once), else the sum of the 3D triangle areas.
     */
    public double area() {
        if (isPlanar()) {
            return region().getArea();
        }
        requireTriangles();
        double sum = 0;
        double[] t = triangles();
        for (int i = 0; i < t.length; i += 9) {
            Vector3D a = new Vector3D(t[i], t[i + 1], t[i + 2]);
            Vector3D b = new Vector3D(t[i + 3], t[i + 4], t[i + 5]);
            Vector3D c = new Vector3D(t[i + 6], t[i + 7], t[i + 8]);
            sum += Vector3D.crossProduct(b.subtract(a), c.subtract(a)).getNorm() / 2;
        }
        return sum;
    }

    /** Area of the intersection of both regions, projected into this face's plane. */
    public double overlappingArea(FaceGeometry other) {
        return FaceOverlap.area(this, other);
    }

    /** The 2D frame of this planar face. */
    public PlanarProjection projection() {
        return planar().projection();
    }

    /** The face's region in its own {@link #projection()} frame. */
    public Geometry region() {
        return planar().region();
    }

    private PlanarRegion planar() {
        PlanarRegion r = planarRegion;
        if (r == null) {
            r = buildPlanarRegion();
            planarRegion = r;
        }
        return r;
    }

    private PlanarRegion buildPlanarRegion() {
        if (!(surface instanceof Surface.Plane plane)) {
            throw new FaceGeometryException("face " + name + " is not planar");
        }
        requireTriangles();
        Vector3D firstPoint = new Vector3D(triangles()[0], triangles()[1], triangles()[2]);
        PlanarProjection projection;
        try {
            projection = PlanarProjection.of(plane, firstPoint);
        } catch (FaceGeometryException e) {
            throw new FaceGeometryException("face " + name + ": " + e.getMessage());
        }
        Geometry region = Polygons.regionOfTriangles(projection.project(triangles()));
        if (region.isEmpty()) {
            throw new FaceGeometryException("face " + name + " has only degenerate triangles");
        }
        return new PlanarRegion(projection, region);
    }

    private void requireTriangles() {
        if (triangles().length == 0) {
            throw new FaceGeometryException("face " + name + " has no triangulation");
        }
    }

    private record PlanarRegion(PlanarProjection projection, Geometry region) {}
}
