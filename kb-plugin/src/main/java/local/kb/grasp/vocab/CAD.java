package local.kb.grasp.vocab;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;

/** IRIs of the `http://kb.local/rest/kb/cad.owl#` vocabulary (docs/design.md, fixed contract). */
public final class CAD {
    public static final String NAMESPACE = "http://kb.local/rest/kb/cad.owl#";

    public static final IRI FACE = iri("Face");
    public static final IRI WIRE = iri("Wire");
    public static final IRI EDGE = iri("Edge");
    public static final IRI VERTEX = iri("Vertex");
    public static final IRI POINT = iri("Point");
    public static final IRI PLANE = iri("Plane");
    public static final IRI CYLINDRICAL_SURFACE = iri("CylindricalSurface");
    public static final IRI LINE = iri("Line");
    public static final IRI CIRCLE = iri("Circle");
    public static final IRI TRIANGULATION = iri("Triangulation");
    public static final IRI TRIANGLE = iri("Triangle");
    public static final IRI COMPOUND = iri("Compound");
    public static final IRI SOLID = iri("Solid");
    public static final IRI SHELL = iri("Shell");
    public static final IRI CONTAINS = iri("contains");
    public static final IRI CONTAINED_BY = iri("containedBy");
    public static final IRI FIRST_ELEMENT = iri("firstElement");
    public static final IRI BOUNDED_BY = iri("boundedBy");
    public static final IRI BOUNDS = iri("bounds");
    public static final IRI REPRESENTED_BY = iri("representedBy");
    public static final IRI REPRESENTS = iri("represents");
    public static final IRI TRIANGULATED_BY = iri("triangulatedBy");
    public static final IRI HAS_FORWARD_ORIENTATION = iri("hasForwardOrientation");
    public static final IRI X = iri("x");
    public static final IRI Y = iri("y");
    public static final IRI Z = iri("z");
    public static final IRI POSITION = iri("position");
    public static final IRI DIRECTION_NORMAL = iri("directionNormal");
    public static final IRI DIRECTION_X = iri("directionX");
    public static final IRI DIRECTION_Y = iri("directionY");
    public static final IRI DIRECTION_Z = iri("directionZ");
    public static final IRI DIRECTION = iri("direction");
    public static final IRI RADIUS = iri("radius");
    public static final IRI FIRST_NODE = iri("firstNode");
    public static final IRI SECOND_NODE = iri("secondNode");
    public static final IRI THIRD_NODE = iri("thirdNode");
    public static final IRI NO_GRASP = iri("noGrasp");
    public static final IRI DISTANCE_EUCLIDEAN = iri("distanceEuclidean");
    public static final IRI AREA = iri("area");
    public static final IRI A11 = iri("a11");
    public static final IRI A12 = iri("a12");
    public static final IRI A13 = iri("a13");
    public static final IRI A14 = iri("a14");
    public static final IRI A21 = iri("a21");
    public static final IRI A22 = iri("a22");
    public static final IRI A23 = iri("a23");
    public static final IRI A24 = iri("a24");
    public static final IRI A31 = iri("a31");
    public static final IRI A32 = iri("a32");
    public static final IRI A33 = iri("a33");
    public static final IRI A34 = iri("a34");
    public static final IRI A41 = iri("a41");
    public static final IRI A42 = iri("a42");
    public static final IRI A43 = iri("a43");
    public static final IRI A44 = iri("a44");

    private CAD() {}

    private static IRI iri(String localName) {
        return SimpleValueFactory.getInstance().createIRI(NAMESPACE, localName);
    }
}
