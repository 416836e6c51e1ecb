package local.kb.grasp.vocab;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;

/** IRIs of the grasp plugin's own SPARQL functions (prefix {@code kbf:}). */
public final class KBF {
    public static final String NAMESPACE = "http://kb.local/rest/kb/functions#";

    public static final IRI FACE_AREA = iri("faceArea");
    public static final IRI OVERLAPPING_AREA = iri("overlappingArea");
    public static final IRI TRIANGLE_COORDINATES = iri("triangleCoordinates");
    public static final IRI OUTWARD_NORMAL_CELL = iri("outwardNormalCell");
    public static final IRI PARTNER_NORMAL_CELL = iri("partnerNormalCell");
    public static final IRI ANTIPARALLEL_GAP = iri("antiparallelGap");
    public static final IRI GRASP_PLAN = iri("graspPlan");
    public static final IRI PLAN_VALUE = iri("planValue");
    public static final IRI RESTING_PLACEMENTS = iri("restingPlacements");
    public static final IRI PLACEMENT_VALUE = iri("placementValue");

    private KBF() {}

    private static IRI iri(String localName) {
        return SimpleValueFactory.getInstance().createIRI(NAMESPACE, localName);
    }
}
