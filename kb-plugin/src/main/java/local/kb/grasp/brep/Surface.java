package local.kb.grasp.brep;

import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;

/** The surface a face lies on ({@code cad:representedBy}), as far as the geometry needs it. */
public sealed interface Surface {

    /**
     * A {@code cad:Plane}: its surface normal ({@code cad:directionNormal}, else
     * {@code cad:directionZ}) and its {@code cad:position}, read on first use (it may give null).
     * Its in-plane axes are not read: areas and overlaps do not depend on the 2D frame. Why so
     * frugal: a 10,000-face part reads every face for its area, and each triple read from the
     * NativeStore costs a value decoding.
     */
    record Plane(Vector3D normal, java.util.function.Supplier<Vector3D> position) implements Surface {}

    /** A {@code cad:CylindricalSurface}: a point on the axis, the axis direction and the radius. */
    record Cylinder(Vector3D position, Vector3D axis, double radius) implements Surface {}

    /** Any other surface (or none given): only its triangulation is known. */
    record Other() implements Surface {}
}
