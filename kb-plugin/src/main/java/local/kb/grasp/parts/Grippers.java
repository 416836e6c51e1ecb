package local.kb.grasp.parts;

import java.util.List;
import java.util.Set;

import local.kb.grasp.vocab.CAD;
import local.kb.grasp.vocab.GRASP;
import local.kb.grasp.vocab.SMEROBOTICS;
import local.kb.grasp.vocab.SWDL;

/**
 * The demo grippers (docs/demo-parts.md): Schunk WSG 50-110 with two 3D-printed fingers and the SC30
 * vacuum suction gripper, as OntoBREP plus grasping capabilities, face lists and value checks.
 *
 * <h2>Finger geometry (finger frame; the left finger as is, the right one turned 180° about z)</h2>
 * z runs from the jaw (z = 0) to the finger tip (z = 60). A plate x ∈ [−10,0], y ∈ [−20,20], z ∈ [0,40]:
 * inner face x = 0 (towards the object, +x), outer face x = −10. A 90° V-notch runs along z in the inner
 * face: apex (−5,0), flanks through (0,−5) and (0,5), normals (1,±1)/√2. On z ∈ [40,60] a pin, a half
 * cylinder of radius 8 about the z axis on the outer side (x ≤ 0), flat side in the inner plane: closed
 * fingers form one cylinder of radius 8. Both notches run through the pin to the tip, where a shaft
 * enters them. Right finger: the notch runs the whole length, from the jaw. Left finger: the notch is
 * capped at z = 10 (a triangle, normal +z, towards the tip) — the thesis's capped notch, which stops a
 * shaft end 50 mm deep in the fingers (a restriction along the shaft). An earlier model capped it at
 * z = 40 with the pin solid beyond: the pin then stood in the way of every shaft, since a shaft can
 * only come in from the tip.
 */
public final class Grippers {
    public static final String SCHUNK = SMEROBOTICS.NAMESPACE + "SchunkWSG50-110Gearbox";
    public static final String VACUUM = SMEROBOTICS.NAMESPACE + "VacuumGripperSC30";
    /** Default jaw opening written to the finger transformations: each jaw 40 mm from the centre. */
    public static final double DEFAULT_JAW_OPENING = 40;
    /** Height of the WSG body; the jaws (finger frames) sit at z = 72 in the gripper frame. */
    public static final double SCHUNK_BODY_HEIGHT = 72;
    public static final String RDTM_METHOD = GRASP.NAMESPACE + "RelativeDifferenceToMeanFeasibilityCheck";
    /** Each WSG jaw travels 0–55 mm from the centre (stroke 110 mm): the finger joints' limits. */
    public static final double SCHUNK_JAW_TRAVEL = 55;
    /** WSG 50 data sheet: gripping force up to 80 N. */
    public static final double SCHUNK_GRIP_FORCE = 80;
    /** Printed fingers on metal: a cautious friction coefficient (the planner's default too). */
    public static final double FRICTION = 0.3;
    /**
     * The smallest shaft the V-notch grips: a 90° notch 5 mm deep whose flanks meet the inner face at
     * ±5 mm holds a shaft clear of the other finger only when its centre lies beyond the inner face,
     * r·√2 > 5 (r > 3.54 mm); 3.6 leaves the fingers a little way to close.
     */
    public static final double VNOTCH_MIN_RADIUS = 3.6;
    /** A rubber cup on a dry, clean surface (vacuum suppliers size lateral loads with 0.5). */
    public static final double CUP_FRICTION = 0.5;
    /** SC30 cup: 60 kPa of vacuum on its 30 mm diameter (706.86 mm²): 42.4 N. */
    public static final double SC30_HOLDING_FORCE = 42.4;

    private Grippers() {}

    private static Vec3 v(double x, double y, double z) { return new Vec3(x, y, z); }

    /** Where the left finger's notch is capped (finger frame z, mm): 50 mm below the tip. */
    public static final double NOTCH_CAP_Z = 10;

    /** The finger solid; face numbers: see {@link #LEFT_INNER} / {@link #RIGHT_INNER}. */
    public static Brep finger(boolean capped) {
        Brep b = new Brep();
        double zp = 40, zt = 60;
        Vec3 a0 = v(-10, -20, 0), b0 = v(0, -20, 0), c0 = v(0, -5, 0), d0 = v(-5, 0, 0), e0 = v(0, 5, 0),
                f0 = v(0, 20, 0), g0 = v(-10, 20, 0);
        Vec3 a4 = v(-10, -20, zp), b4 = v(0, -20, zp),
                f4 = v(0, 20, zp), g4 = v(-10, 20, zp), h4 = v(0, -8, zp), k4 = v(0, 8, zp);
        Vec3 c6 = v(0, -5, zt), d6 = v(-5, 0, zt), e6 = v(0, 5, zt), h6 = v(0, -8, zt), k6 = v(0, 8, zt);
        double zc = capped ? NOTCH_CAP_Z : 0; // where the notch starts
        Vec3 cc = v(0, -5, zc), dc = v(-5, 0, zc), ec = v(0, 5, zc);
        Vec3 pinX = Vec3.X.neg(); // angle −π/2 at (0,8), 0 at (−8,0), π/2 at (0,−8)
        Brep.Edge arc4 = b.arc(v(0, 0, zp), Vec3.Z, pinX, 8, -Math.PI / 2, Math.PI / 2);
        Brep.Edge arc6 = b.arc(v(0, 0, zt), Vec3.Z, pinX, 8, -Math.PI / 2, Math.PI / 2);
        Vec3 n1 = v(1, 1, 0).normalize(), n2 = v(1, -1, 0).normalize();

        if (capped) {
            b.polygonFace(Vec3.Z.neg(), false, a0, b0, f0, g0);                  // 1 jaw side
        } else {
            b.polygonFace(Vec3.Z.neg(), false, a0, b0, c0, d0, e0, f0, g0);      // 1 jaw side
        }
        b.polygonFace(Vec3.X.neg(), false, a0, g0, g4, a4);                      // 2 outer
        b.polygonFace(Vec3.Y.neg(), false, a0, b0, b4, a4);                      // 3 side −y
        b.polygonFace(Vec3.Y, false, f0, g0, g4, f4);                            // 4 side +y
        if (capped) {
            b.polygonFace(Vec3.X, false, b0, f0, f4, k4, k6, e6, ec, cc, c6, h6, h4, b4); // 5 inner
            b.polygonFace(n1, false, cc, dc, d6, c6);                            // 6 notch flank
            b.polygonFace(n2, false, dc, ec, e6, d6);                            // 7 notch flank
            b.polygonFace(Vec3.Z, false, cc, dc, ec);                            // 8 cap
        } else {
            b.polygonFace(Vec3.X, false, b0, c0, c6, h6, h4, b4);                // 5 inner, y < 0
            b.polygonFace(Vec3.X, false, e0, f0, f4, k4, k6, e6);                // 6 inner, y > 0
            b.polygonFace(n1, false, c0, d0, d6, c6);                            // 7 notch flank
            b.polygonFace(n2, false, d0, e0, e6, d6);                            // 8 notch flank
        }
        b.planarFace(Vec3.Z, false, null, List.of(List.of(b.line(a4, b4), b.line(b4, h4), arc4,
                b.line(k4, f4), b.line(f4, g4), b.line(g4, a4))));                // 9 plate end
        b.cylindricalFace(v(0, 0, zp), Vec3.Z, pinX, 8, true, arc4, arc6,
                b.line(h4, h6), b.line(k4, k6));                                  // 10 pin
        b.planarFace(Vec3.Z, false, null, List.of(List.of(arc6, b.line(h6, c6), b.line(c6, d6),
                b.line(d6, e6), b.line(e6, k6))));                                // 11 tip
        return b;
    }

    /** Face numbers of the left (capped) finger: inner, outer, notch flanks, cap, pin. */
    public static final int[] LEFT_INNER = {5}, LEFT_OUTER = {2}, LEFT_NOTCH = {6, 7}, LEFT_PIN = {10};
    public static final int LEFT_CAP = 8;
    /** Face numbers of the right finger. */
    public static final int[] RIGHT_INNER = {5, 6}, RIGHT_OUTER = {2}, RIGHT_NOTCH = {7, 8}, RIGHT_PIN = {10};

    /** WSG 50 body: x ∈ [−75,75], y ∈ [−25,25], z ∈ [0,72] (flange side z = 0). */
    public static Brep schunkBody() {
        return Solids.box(-75, 75, -25, 25, 0, SCHUNK_BODY_HEIGHT, Set.of());
    }

    /** SC30 body: cylinder r = 20, z ∈ [0,80]. */
    public static Brep vacuumBody() {
        return Solids.cylinder(0, 0, 20, 0, 80, Set.of());
    }

    /** SC30 cup: cylinder r = 15 (30 mm diameter), z ∈ [0,10]; Face3 (z = 10, +z) is the suction face. */
    public static Brep suctionCup() {
        return Solids.cylinder(0, 0, 15, 0, 10, Set.of());
    }

    // ------------------------------------------------------------------ documents

    static String ns(String stem) { return OntoBrepWriter.shapeNamespace(stem); }

    static String face(String stem, int n) { return ns(stem) + "Face" + n; }

    public static String schunkDocument() {
        TurtleDoc doc = TurtleDoc.standard();
        String gns = "http://kb.local/rest/kb/grippers/schunk-wsg50-110.owl#";
        doc.prefix("g", gns);
        doc.prefix("body", ns("schunk-wsg50-110-body"));
        doc.prefix("fingerleft", ns("schunk-wsg50-110-finger-left"));
        doc.prefix("fingerright", ns("schunk-wsg50-110-finger-right"));
        doc.comment("Generated by local.kb.grasp.parts.GenerateDemoParts (see docs/demo-parts.md). Do not edit.");
        doc.comment("Finger frames: z from the jaw to the tip; the left finger at x = -" + Num.fmt(DEFAULT_JAW_OPENING)
                + ", the right one turned 180 degrees about z at x = +" + Num.fmt(DEFAULT_JAW_OPENING)
                + " (default opening), both at z = " + Num.fmt(SCHUNK_BODY_HEIGHT) + " in the gripper frame.");
        header(doc, "http://kb.local/rest/kb/grippers/schunk-wsg50-110.owl", "Schunk WSG 50-110 gripper");

        String body = SCHUNK + "_Body", left = SCHUNK + "_FingerLeft", right = SCHUNK + "_FingerRight";
        doc.type(SCHUNK, SMEROBOTICS.NAMESPACE + "ParallelGripper");
        doc.add(SCHUNK, TurtleDoc.DCTERMS + "title", TurtleDoc.str("Schunk WSG 50-110"));
        doc.add(SCHUNK, TurtleDoc.DCTERMS + "description", TurtleDoc.str(
                "Servo-electric 2-finger parallel gripper, stroke 110 mm (each jaw 0-55 mm), with 3D-printed fingers."));
        String[] caps = {
            GRASP.NAMESPACE + "PlanarParallelFromOutsideGrasp-SchunkWSG50-110",
            GRASP.NAMESPACE + "PlanarParallelFromInsideGrasp-SchunkWSG50-110",
            GRASP.NAMESPACE + "CylindricalParallelFromInsideGrasp-SchunkWSG50-110",
            GRASP.NAMESPACE + "VShapedNotchFromOutsideGrasp-SchunkWSG50-110",
            GRASP.NAMESPACE + "PlanarParallelOnCylinderFromOutsideGrasp-SchunkWSG50-110"};
        for (String c : caps) doc.addIri(SCHUNK, GRASP.HAS_GRASPING_CAPABILITY.stringValue(), c);
        for (String l : new String[] {body, left, right}) doc.addIri(SCHUNK, SWDL.SUCCEEDING_LINK.stringValue(), l);
        approachAxis(doc, SCHUNK, gns + "ApproachAxis");
        doc.add(SCHUNK, SMEROBOTICS.GRIP_FORCE.stringValue(), TurtleDoc.dbl(SCHUNK_GRIP_FORCE));
        doc.add(SCHUNK, SMEROBOTICS.FRICTION_COEFFICIENT.stringValue(), TurtleDoc.dbl(FRICTION));

        link(doc, body, "GripperBody", "Schunk WSG 50-110 body", gns + "BodyTransformation",
                Transform.identity(), "schunk-wsg50-110-body", schunkBody());
        link(doc, left, "GripperFinger", "Schunk WSG 50-110 left finger", gns + "FingerLeftTransformation",
                Transform.translation(-DEFAULT_JAW_OPENING, 0, SCHUNK_BODY_HEIGHT),
                "schunk-wsg50-110-finger-left", finger(true));
        link(doc, right, "GripperFinger", "Schunk WSG 50-110 right finger", gns + "FingerRightTransformation",
                Transform.rotZ180(DEFAULT_JAW_OPENING, 0, SCHUNK_BODY_HEIGHT),
                "schunk-wsg50-110-finger-right", finger(false));
        // each finger on a prismatic joint: growing values open the jaw (move the finger outwards)
        fingerJoint(doc, left, gns + "FingerLeftJoint", "left", -1);
        fingerJoint(doc, right, gns + "FingerRightJoint", "right", 1);

        String fl = "schunk-wsg50-110-finger-left", fr = "schunk-wsg50-110-finger-right";
        capability(doc, caps[0], "PlanarParallelFromOutsideGrasp", "Planar parallel from outside",
                GRASP.NAMESPACE + "SchunkWSG50-110Gearbox_PlanarClosingRange", CAD.DISTANCE_EUCLIDEAN.stringValue(), 0, 110, RDTM_METHOD,
                new FaceList(left, fl, LEFT_INNER, 0), new FaceList(right, fr, RIGHT_INNER, 0));
        capability(doc, caps[1], "PlanarParallelFromInsideGrasp", "Planar parallel from inside",
                GRASP.NAMESPACE + "SchunkWSG50-110Gearbox_PlanarOpeningRange", CAD.DISTANCE_EUCLIDEAN.stringValue(), 20, 130, RDTM_METHOD,
                new FaceList(left, fl, LEFT_OUTER, 0), new FaceList(right, fr, RIGHT_OUTER, 0));
        capability(doc, caps[2], "CylindricalParallelFromInsideGrasp", "Cylindrical parallel from inside",
                GRASP.NAMESPACE + "SchunkWSG50-110Gearbox_CylindricalOpeningRange", CAD.RADIUS.stringValue(), 8, 63, RDTM_METHOD,
                new FaceList(left, fl, LEFT_PIN, 0), new FaceList(right, fr, RIGHT_PIN, 0));
        capability(doc, caps[3], "VShapedNotchFromOutsideGrasp", "V-shaped notch from outside",
                GRASP.NAMESPACE + "SchunkWSG50-110Gearbox_VShapedNotchClosingRange", CAD.RADIUS.stringValue(), VNOTCH_MIN_RADIUS, 30, RDTM_METHOD,
                new FaceList(left, fl, LEFT_NOTCH, LEFT_CAP), new FaceList(right, fr, RIGHT_NOTCH, 0));
        // the flat pads on a shaft: its diameter within the jaw's 0–110 mm, as for two planar faces
        capability(doc, caps[4], "PlanarParallelOnCylinderFromOutsideGrasp", "Flat pads on a cylinder from outside",
                GRASP.NAMESPACE + "SchunkWSG50-110Gearbox_PadsOnCylinderClosingRange", CAD.RADIUS.stringValue(), 0.5,
                SCHUNK_JAW_TRAVEL, RDTM_METHOD, new FaceList(left, fl, LEFT_INNER, 0), new FaceList(right, fr, RIGHT_INNER, 0));

        OntoBrepWriter.writeShape(doc, ns("schunk-wsg50-110-body"), schunkBody());
        OntoBrepWriter.writeShape(doc, ns(fl), finger(true));
        OntoBrepWriter.writeShape(doc, ns(fr), finger(false));
        return doc.render();
    }

    public static String vacuumDocument() {
        TurtleDoc doc = TurtleDoc.standard();
        String gns = "http://kb.local/rest/kb/grippers/vacuum-sc30.owl#";
        doc.prefix("g", gns);
        doc.prefix("body", ns("vacuum-sc30-body"));
        doc.prefix("cup", ns("vacuum-sc30-suction-cup"));
        doc.comment("Generated by local.kb.grasp.parts.GenerateDemoParts (see docs/demo-parts.md). Do not edit.");
        header(doc, "http://kb.local/rest/kb/grippers/vacuum-sc30.owl", "Vacuum suction gripper SC30");
        String body = VACUUM + "_Body", cup = VACUUM + "_SuctionCup";
        String cap = GRASP.NAMESPACE + "PlanarSurfaceVacuumSuctionGrasp-SC30";
        doc.type(VACUUM, SMEROBOTICS.NAMESPACE + "VacuumGripper");
        doc.add(VACUUM, TurtleDoc.DCTERMS + "title", TurtleDoc.str("Vacuum suction gripper SC30"));
        doc.add(VACUUM, TurtleDoc.DCTERMS + "description", TurtleDoc.str("One suction cup of 30 mm diameter."));
        doc.addIri(VACUUM, GRASP.HAS_GRASPING_CAPABILITY.stringValue(), cap);
        doc.addIri(VACUUM, SWDL.SUCCEEDING_LINK.stringValue(), body);
        doc.addIri(VACUUM, SWDL.SUCCEEDING_LINK.stringValue(), cup);
        approachAxis(doc, VACUUM, gns + "ApproachAxis");
        doc.add(VACUUM, SMEROBOTICS.FRICTION_COEFFICIENT.stringValue(), TurtleDoc.dbl(CUP_FRICTION));
        doc.add(cup, SMEROBOTICS.HOLDING_FORCE.stringValue(), TurtleDoc.dbl(SC30_HOLDING_FORCE));
        link(doc, body, "GripperBody", "SC30 body", gns + "BodyTransformation", Transform.identity(),
                "vacuum-sc30-body", vacuumBody());
        link(doc, cup, "SuctionCup", "SC30 suction cup", gns + "SuctionCupTransformation",
                Transform.translation(0, 0, 80), "vacuum-sc30-suction-cup", suctionCup());
        capability(doc, cap, "PlanarSurfaceVacuumSuctionGrasp", "Planar surface vacuum suction",
                GRASP.NAMESPACE + "VacuumGripperSC30_SuctionAreaRange", CAD.AREA.stringValue(), 706.858347, 1000000, null,
                new FaceList(cup, "vacuum-sc30-suction-cup", new int[] {3}, 0));
        OntoBrepWriter.writeShape(doc, ns("vacuum-sc30-body"), vacuumBody());
        OntoBrepWriter.writeShape(doc, ns("vacuum-sc30-suction-cup"), suctionCup());
        return doc.render();
    }

    /** Face list of one finger: faces (numbers in the finger's shape namespace) and an optional cap face. */
    record FaceList(String finger, String stem, int[] faces, int capFace) {}

    private static void header(TurtleDoc doc, String ont, String label) {
        doc.type(ont, TurtleDoc.OWL + "Ontology");
        doc.addIri(ont, TurtleDoc.OWL + "imports", "http://kb.local/rest/kb/bd-thesis-dev.owl");
        doc.addIri(ont, TurtleDoc.OWL + "imports", "http://kb.local/rest/kb/smerobotics.owl");
        doc.add(ont, TurtleDoc.RDFS + "label", TurtleDoc.str(label));
    }

    /** The gripper moves along its root frame's +z to reach a grasp (fingers and cup point along +z). */
    private static void approachAxis(TurtleDoc doc, String gripper, String direction) {
        doc.addIri(gripper, GRASP.APPROACH_AXIS.stringValue(), direction);
        doc.type(direction, CAD.NAMESPACE + "Direction");
        doc.add(direction, CAD.X.stringValue(), TurtleDoc.dbl(0));
        doc.add(direction, CAD.Y.stringValue(), TurtleDoc.dbl(0));
        doc.add(direction, CAD.Z.stringValue(), TurtleDoc.dbl(1));
    }

    /**
     * A finger's prismatic joint along the gripper's x axis ({@code sign}: where the finger moves
     * when the jaw opens), drawn at {@link #DEFAULT_JAW_OPENING}, limits 0–{@link #SCHUNK_JAW_TRAVEL}.
     * The jaw opening is the sum of both joints' values.
     */
    private static void fingerJoint(TurtleDoc doc, String finger, String joint, String side, int sign) {
        doc.addIri(finger, SWDL.DRIVEN_BY.stringValue(), joint);
        doc.type(joint, SWDL.PRISMATIC_JOINT.stringValue());
        doc.add(joint, TurtleDoc.RDFS + "label", TurtleDoc.str("Schunk WSG 50-110 " + side + " jaw"));
        doc.addIri(joint, SWDL.AXIS.stringValue(), joint + "Axis");
        doc.add(joint, SWDL.JOINT_VALUE.stringValue(), TurtleDoc.dbl(DEFAULT_JAW_OPENING));
        doc.add(joint, SWDL.LOWER_LIMIT.stringValue(), TurtleDoc.dbl(0));
        doc.add(joint, SWDL.UPPER_LIMIT.stringValue(), TurtleDoc.dbl(SCHUNK_JAW_TRAVEL));
        doc.type(joint + "Axis", CAD.NAMESPACE + "Direction");
        doc.add(joint + "Axis", CAD.X.stringValue(), TurtleDoc.dbl(sign));
        doc.add(joint + "Axis", CAD.Y.stringValue(), TurtleDoc.dbl(0));
        doc.add(joint + "Axis", CAD.Z.stringValue(), TurtleDoc.dbl(0));
    }

    private static void link(TurtleDoc doc, String iri, String cls, String label, String trafo, double[] m,
                             String stem, Brep shape) {
        doc.type(iri, SMEROBOTICS.NAMESPACE + cls);
        doc.add(iri, TurtleDoc.RDFS + "label", TurtleDoc.str(label));
        doc.addIri(iri, SMEROBOTICS.SHAPE.stringValue(), ns(stem) + "Compound1");
        doc.addIri(iri, SWDL.TRANSFORMATION.stringValue(), trafo);
        Transform.write(doc, trafo, m);
    }

    private static void capability(TurtleDoc doc, String cap, String cls, String title, String check,
                                   String property, double min, double max, String method, FaceList... lists) {
        doc.type(cap, GRASP.NAMESPACE + cls);
        doc.add(cap, TurtleDoc.DCTERMS + "title", TurtleDoc.str(title));
        String capLocal = cap.substring(GRASP.NAMESPACE.length());
        for (FaceList fl : lists) {
            String side = fl.finger().substring(fl.finger().lastIndexOf('_') + 1);
            doc.addIri(cap, CAD.CONTAINS.stringValue(), GRASP.NAMESPACE + capLocal + "_FaceList" + side);
        }
        doc.addIri(cap, GRASP.NEEDS_VALUE_CHECKING.stringValue(), check);
        for (FaceList fl : lists) {
            String side = fl.finger().substring(fl.finger().lastIndexOf('_') + 1);
            String l = GRASP.NAMESPACE + capLocal + "_FaceList" + side;
            doc.type(l, GRASP.FACE_LIST.stringValue());
            for (int f : fl.faces()) doc.addIri(l, CAD.CONTAINS.stringValue(), face(fl.stem(), f));
            doc.addIri(l, CAD.CONTAINED_BY.stringValue(), fl.finger());
            if (fl.capFace() > 0) doc.addIri(l, GRASP.CAPPED_BY.stringValue(), face(fl.stem(), fl.capFace()));
        }
        doc.type(check, GRASP.VALUE_WITHIN_RANGE.stringValue());
        doc.add(check, GRASP.RANGE_MIN.stringValue(), TurtleDoc.dbl(min));
        doc.add(check, GRASP.RANGE_MAX.stringValue(), TurtleDoc.dbl(max));
        doc.add(check, GRASP.VALUE_TO_CHECK_PROPERTY.stringValue(), TurtleDoc.anyUri(property));
        if (method != null) {
            doc.add(check, GRASP.VALUE_CHECK_FEASIBILITY_SCORE_METHOD.stringValue(), TurtleDoc.anyUri(method));
        }
    }
}
