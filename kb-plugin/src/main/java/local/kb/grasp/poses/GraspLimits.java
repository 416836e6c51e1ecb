package local.kb.grasp.poses;

/**
 * A gripper's physical facts and planning limits, read once from its ontology (MoveIt Grasps keeps
 * the same in its grasp data, apart from the samplers). Absent values take the defaults below;
 * an absent grip force (or, for a cup, holding force) means the weight is not checked.
 *
 * @param gripForce            N each jaw presses its contact with ({@code smerobotics:gripForce}); NaN: unknown
 * @param friction             coefficient between the contact faces and a part ({@code smerobotics:frictionCoefficient})
 * @param holdingForce         N a suction cup holds with ({@code smerobotics:holdingForce} of the cup); NaN: unknown
 * @param minContactArea       mm² a pad must overlap its face with ({@code grasp:minimumContactArea})
 * @param minContactLength     mm the contact must extend along and across the approach ({@code grasp:minimumContactLength})
 * @param tableClearance       mm the gripper's lowest point stays above the table ({@code grasp:tableClearance})
 * @param minApproachClearance mm the gripper keeps from the part away from the contact faces ({@code grasp:minimumApproachClearance})
 * @param safetyFactor         by how much the grip must exceed the load ({@code grasp:safetyFactor})
 */
record GraspLimits(double gripForce, double friction, double holdingForce, double minContactArea,
        double minContactLength, double tableClearance, double minApproachClearance, double safetyFactor) {
    static final double DEFAULT_FRICTION = 0.3;
    static final double DEFAULT_MIN_CONTACT_AREA = 20;
    static final double DEFAULT_MIN_CONTACT_LENGTH = 2;
    static final double DEFAULT_TABLE_CLEARANCE = 1;
    static final double DEFAULT_MIN_APPROACH_CLEARANCE = 0.5;
    static final double DEFAULT_SAFETY_FACTOR = 2;

    /** The defaults, with no force known: what a gripper of the older ontology gets. */
    static final GraspLimits DEFAULTS = new GraspLimits(Double.NaN, DEFAULT_FRICTION, Double.NaN, DEFAULT_MIN_CONTACT_AREA,
            DEFAULT_MIN_CONTACT_LENGTH, DEFAULT_TABLE_CLEARANCE, DEFAULT_MIN_APPROACH_CLEARANCE, DEFAULT_SAFETY_FACTOR);

    static double or(Double value, double fallback) {
        return value == null ? fallback : value;
    }
}
