package local.kb.grasp.vocab;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;

/** IRIs of the `http://kb.local/rest/kb/swdl.owl#` vocabulary (docs/design.md, fixed contract). */
public final class SWDL {
    public static final String NAMESPACE = "http://kb.local/rest/kb/swdl.owl#";

    public static final IRI SUCCEEDING_JOINT = iri("succeedingJoint");
    public static final IRI SUCCEEDING_LINK = iri("succeedingLink");
    public static final IRI TRANSFORMATION = iri("transformation");
    /** Joints that move a link (a finger) relative to its parent: see ontologies/swdl.ttl. */
    public static final IRI PRISMATIC_JOINT = iri("PrismaticJoint");
    /** Arm joints: turn the link they drive about their axis; values in radians. */
    public static final IRI REVOLUTE_JOINT = iri("RevoluteJoint");
    public static final IRI DRIVEN_BY = iri("drivenBy");
    public static final IRI AXIS = iri("axis");
    public static final IRI JOINT_VALUE = iri("jointValue");
    public static final IRI LOWER_LIMIT = iri("lowerLimit");
    public static final IRI UPPER_LIMIT = iri("upperLimit");

    private SWDL() {}

    private static IRI iri(String localName) {
        return SimpleValueFactory.getInstance().createIRI(NAMESPACE, localName);
    }
}
