package local.kb.grasp.vocab;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;

/** IRIs of the `http://kb.local/rest/kb/bd-thesis-dev.owl#` vocabulary (docs/design.md, fixed contract). */
public final class GRASP {
    public static final String NAMESPACE = "http://kb.local/rest/kb/bd-thesis-dev.owl#";

    public static final IRI GEOMETRIC_CONDITION = iri("GeometricCondition");
    public static final IRI TWO_PARALLEL_PLANAR_FACES_OUTWARDS = iri("TwoParallelPlanarFacesOutwards");
    public static final IRI TWO_PARALLEL_PLANAR_FACES_INWARDS = iri("TwoParallelPlanarFacesInwards");
    public static final IRI CYLINDRICAL_FACE_OUTWARDS = iri("CylindricalFaceOutwards");
    public static final IRI CYLINDRICAL_FACE_INWARDS = iri("CylindricalFaceInwards");
    public static final IRI PLANAR_FACE_OUTWARDS = iri("PlanarFaceOutwards");
    public static final IRI GRASPING_CAPABILITY = iri("GraspingCapability");
    public static final IRI PLANAR_PARALLEL_FROM_OUTSIDE_GRASP = iri("PlanarParallelFromOutsideGrasp");
    public static final IRI PLANAR_PARALLEL_FROM_INSIDE_GRASP = iri("PlanarParallelFromInsideGrasp");
    public static final IRI CYLINDRICAL_PARALLEL_FROM_INSIDE_GRASP = iri("CylindricalParallelFromInsideGrasp");
    public static final IRI VSHAPED_NOTCH_FROM_OUTSIDE_GRASP = iri("VShapedNotchFromOutsideGrasp");
    public static final IRI PLANAR_PARALLEL_ON_CYLINDER_FROM_OUTSIDE_GRASP = iri("PlanarParallelOnCylinderFromOutsideGrasp");
    public static final IRI PLANAR_SURFACE_VACUUM_SUCTION_GRASP = iri("PlanarSurfaceVacuumSuctionGrasp");
    public static final IRI FACE_LIST = iri("FaceList");
    public static final IRI VALUE_CHECK = iri("ValueCheck");
    public static final IRI VALUE_WITHIN_RANGE = iri("ValueWithinRange");
    public static final IRI FEASIBILITY_CHECK = iri("FeasibilityCheck");
    public static final IRI RELATIVE_DIFFERENCE_TO_MEAN_FEASIBILITY_CHECK = iri("RelativeDifferenceToMeanFeasibilityCheck");
    public static final IRI OVERLAPPING_AREA = iri("overlappingArea");
    public static final IRI IS_BACK_TO_BACK_PARALLEL_TO = iri("isBackToBackParallelTo");
    public static final IRI IS_FRONT_TO_FRONT_PARALLEL_TO = iri("isFrontToFrontParallelTo");
    public static final IRI IS_OPPOSITE_DIRECTION_OF = iri("isOppositeDirectionOf");
    public static final IRI REQUIRES_GEOMETRIC_CONDITION = iri("requiresGeometricCondition");
    public static final IRI HAS_GRASPING_CAPABILITY = iri("hasGraspingCapability");
    public static final IRI NEEDS_VALUE_CHECKING = iri("needsValueChecking");
    public static final IRI RANGE_MIN = iri("rangeMin");
    public static final IRI RANGE_MAX = iri("rangeMax");
    public static final IRI VALUE_TO_CHECK_PROPERTY = iri("valueToCheckProperty");
    public static final IRI VALUE_CHECK_FEASIBILITY_SCORE_METHOD = iri("valueCheckFeasibilityScoreMethod");
    public static final IRI HAS_RULE_STRING = iri("hasRuleString");
    public static final IRI CAPPED_BY = iri("cappedBy");
    /** The direction, in a gripper's root frame, in which it moves to reach a grasp. */
    public static final IRI APPROACH_AXIS = iri("approachAxis");

    public static final IRI HOLDS_WEIGHT = iri("holdsWeight");
    /** Where a part stands on the table (of an object; of a workcell: the default). */
    public static final IRI PICK_LOCATION = iri("pickLocation");
    public static final IRI IS_REACHABLE = iri("isReachable");
    public static final IRI RESTING_PLACEMENT = iri("RestingPlacement");
    public static final IRI PLACEMENT_OF = iri("placementOf");
    public static final IRI SUPPORT_FACE = iri("supportFace");
    public static final IRI CHOSEN_PLACEMENT = iri("chosenPlacement");
    public static final IRI STABILITY_RANK = iri("stabilityRank");
    public static final IRI TRANSFORMATION = iri("transformation");
    /** A gripper's planning limits (defaults in {@code GraspLimits} when absent). */
    public static final IRI MINIMUM_CONTACT_AREA = iri("minimumContactArea");
    public static final IRI MINIMUM_CONTACT_LENGTH = iri("minimumContactLength");
    public static final IRI TABLE_CLEARANCE = iri("tableClearance");
    public static final IRI MINIMUM_APPROACH_CLEARANCE = iri("minimumApproachClearance");
    public static final IRI SAFETY_FACTOR = iri("safetyFactor");

    private GRASP() {}

    private static IRI iri(String localName) {
        return SimpleValueFactory.getInstance().createIRI(NAMESPACE, localName);
    }
}
