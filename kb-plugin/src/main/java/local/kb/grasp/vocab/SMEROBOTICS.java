package local.kb.grasp.vocab;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;

/** IRIs of the `http://kb.local/rest/kb/smerobotics.owl#` vocabulary (docs/design.md, fixed contract). */
public final class SMEROBOTICS {
    public static final String NAMESPACE = "http://kb.local/rest/kb/smerobotics.owl#";

    public static final IRI SHAPE = iri("shape");
    public static final IRI GRIPPER = iri("Gripper");
    public static final IRI MATERIAL = iri("material");
    public static final IRI DENSITY = iri("density");
    public static final IRI MASS = iri("mass");
    /** Of a robot: its published reach (mm), what an operator is told a pose lies beyond. */
    public static final IRI REACH = iri("reach");
    public static final IRI ROBOT = iri("Robot");
    public static final IRI GRIP_FORCE = iri("gripForce");
    public static final IRI FRICTION_COEFFICIENT = iri("frictionCoefficient");
    public static final IRI HOLDING_FORCE = iri("holdingForce");

    private SMEROBOTICS() {}

    private static IRI iri(String localName) {
        return SimpleValueFactory.getInstance().createIRI(NAMESPACE, localName);
    }
}
