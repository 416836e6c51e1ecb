package local.kb.grasp.poses;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.DoubleUnaryOperator;

import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.locationtech.jts.algorithm.construct.MaximumInscribedCircle;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;

import local.kb.grasp.robot.Reachability;
import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.PlanarProjection;
import local.kb.grasp.brep.Polygons;
import local.kb.grasp.brep.Surface;
import local.kb.grasp.vocab.GRASP;

/**
 * Turns one valid grasp mode (a capability of a gripper matched with a condition of a part) into
 * concrete gripper poses: candidates sampled in the freedom the mode leaves, the jaw opening from
 * the fingers' joints, the staged collision check, and a score with its terms.
 *
 * <ul>
 * <li>Two parallel planar faces (from outside or inside): the jaw closes along the faces' normal;
 * the jaw centre (midway between the pads' centroids) lies on the mid-plane at points of the
 * faces' overlap region kept {@link #MARGIN} (at most half its inradius) from its boundary; the
 * approach turns about the closing axis in {@link #ANGLE_STEPS} steps, with both fingers on
 * either face (the 180° flip).</li>
 * <li>A cylindrical face (pins in a bore, V-notch on a shaft): the jaw centre on the axis, at
 * positions along the face's extent (kept a margin from its ends), the closing direction turning
 * about the axis, approaching along the axis from either end.</li>
 * <li>Suction on a planar face: the cup's axis along the face's inward normal, its centre at points
 * where the whole cup lies on the face region (no hole or edge under it).</li>
 * </ul>
 */
public final class PosePlanner {
    /** Distance (mm) the jaw centre keeps from the edge of the region it is sampled in. */
    static final double MARGIN = 5;
    /** Approach directions (planar) or closing directions (cylindrical) per turn: 22.5° steps. */
    static final int ANGLE_STEPS = 16;
    /** How far (mm) each finger stands off its contact before closing: the pre-grasp opening. */
    static final double RELEASE = 10;
    /** At most this many poses that hold are planned per mode (the most promising first). */
    static final int MAX_POSES = 24;
    /** A joint this far (rad) from its limits counts as free of them in the score. */
    static final double JOINT_LIMIT_SCALE = Math.PI;
    /** Clearances (mm) are measured up to this; from half of it on the approach counts as free. */
    static final double CLEARANCE_CAP = 10;

    /** Planner settings: the preferred approach direction (object frame) and the approach distance. */
    public record Settings(double[] idealApproach, double approachDistance) {
        public Settings {
            idealApproach = Vec.unit(idealApproach);
            if (!(approachDistance >= 0)) {
                throw new IllegalArgumentException("approach distance must be >= 0");
            }
        }
    }

    /** A geometric condition: its class and faces (ordered by IRI), with the faces' IRIs. */
    record Condition(String classIri, List<FaceGeometry> faces, List<String> faceIris) {}

    private record Candidate(String id, Rigid pose, double q, double qPre, double[] approach, double[] jawCentre) {
        Candidate shifted(double[] by) {
            return Vec.norm(by) == 0 ? this : new Candidate(id, pose.translated(by), q, qPre, approach, Vec.add(jawCentre, by));
        }
    }

    private final PartModel part;
    private final GripperModel gripper;
    private final Settings settings;
    private final Collisions collisions;
    /** The preferred approach in the part's frame: the settings' one is in the table's frame. */
    private final double[] idealApproach;

    /** The workcell's arm for the part where it stands; null: reachability is not checked. */
    private final Reachability reachability;

    PosePlanner(PartModel part, GripperModel gripper, Settings settings, Reachability reachability) {
        this.part = part;
        this.gripper = gripper;
        this.settings = settings;
        this.collisions = new Collisions(part, gripper);
        this.idealApproach = part.fromTable(settings.idealApproach());
        this.reachability = reachability;
    }

    GripperModel gripper() {
        return gripper;
    }

    /** The plan of one mode; a mode the planner cannot place says why in its reason. */
    ModePlan plan(String capabilityClass, List<GripperModel.Pad> pads, Condition condition) {
        try {
            if (capabilityClass.equals(GRASP.PLANAR_PARALLEL_FROM_OUTSIDE_GRASP.stringValue())
                    || capabilityClass.equals(GRASP.PLANAR_PARALLEL_FROM_INSIDE_GRASP.stringValue())) {
                return new PlanarPair(pads, condition).plan();
            }
            if (capabilityClass.equals(GRASP.CYLINDRICAL_PARALLEL_FROM_INSIDE_GRASP.stringValue())) {
                return new AlongAxis(pads, condition, true).plan();
            }
            if (capabilityClass.equals(GRASP.VSHAPED_NOTCH_FROM_OUTSIDE_GRASP.stringValue())) {
                return new AlongAxis(pads, condition, false).plan();
            }
            if (capabilityClass.equals(GRASP.PLANAR_PARALLEL_ON_CYLINDER_FROM_OUTSIDE_GRASP.stringValue())) {
                return new PadsOnCylinder(pads, condition).plan();
            }
            if (capabilityClass.equals(GRASP.PLANAR_SURFACE_VACUUM_SUCTION_GRASP.stringValue())) {
                return new Suction(pads, condition).plan();
            }
            return notExecutable("the pose planner knows no poses for capabilities of class " + capabilityClass, 0);
        } catch (PlanningException e) {
            return notExecutable(e.getMessage(), 0);
        }
    }

    private ModePlan notExecutable(String reason, int candidates) {
        return modePlan(false, reason, List.of(), candidates);
    }

    private ModePlan modePlan(boolean executable, String reason, List<ModePlan.Pose> poses, int candidates) {
        return new ModePlan(executable, reason, linkIris(), poses, candidates,
                reachability == null ? List.of() : reachability.arm().jointIris(),
                new ModePlan.Retreat(part.fromTable(new double[] {0, 0, 1}), Reachability.LIFT));
    }

    private List<String> linkIris() {
        List<String> iris = new ArrayList<>();
        for (GripperModel.Link l : gripper.links) {
            iris.add(l.iri());
        }
        return iris;
    }

    // ------------------------------------------------------------------ shared pieces

    /** What each kind of mode supplies to the common loop: candidates, contact quality, jaw data. */
    /**
     * What a candidate's pads make of the faces: the contact term (its raw value and quality), the
     * grasp depth (planar pads: how far along the approach the contact reaches; NaN for other
     * kinds), where the contact is and about which axis the grip closes (for the weight), and
     * whether it is enough to grip with (the gripper's minimum contact area and length).
     */
    record Contact(ModePlan.Term term, double quality, double depth, double depthQuality, double[] centre,
            double[] closingAxis, double meanRadius, boolean enough) {}

    /** What each kind of mode supplies to the common loop: candidates, contact, the weight check. */
    private abstract class Kind {
        final Condition condition;
        /** The condition's faces in the part's mesh: what the clearance leaves out. */
        final int[] contactTriangles;
        final List<Candidate> candidates = new ArrayList<>();
        /** Reasons candidates were dropped before the collision check (contact missing the face…). */
        final Map<String, Integer> dropped = new LinkedHashMap<>();
        GripperModel.Joint joint;

        Kind(Condition condition) {
            this.condition = condition;
            this.contactTriangles = part.triangleRanges(condition.faceIris());
        }

        abstract void sample();

        abstract Contact contact(Candidate c);

        /** Why candidates with too little contact were dropped: {@code count} of them, the best of which had {@code best}. */
        abstract String tooLittleContact(int count, double best);

        /** The weight check of a pose with this contact; null when not checked (mass or force unknown). */
        GripHold.Verdict hold(Candidate c, Contact contact) {
            return GripHold.pinch(part, gripper.limits, contact.closingAxis(), contact.centre(), contact.meanRadius());
        }

        void drop(String why) {
            dropped.merge(why, 1, Integer::sum);
        }

        ModePlan plan() {
            sample();
            if (candidates.isEmpty()) {
                String why = dropped.isEmpty() ? "no candidate pose" : String.join("; ", dropped.keySet());
                return notExecutable(why, 0);
            }
            List<ModePlan.Pose> holding = new ArrayList<>();
            List<ModePlan.Pose> slipping = new ArrayList<>();
            Map<String, int[]> hits = new LinkedHashMap<>();
            Map<String, Candidate> example = new LinkedHashMap<>();
            Candidate furthest = null;
            Collisions.Hit furthestHit = null;
            int littleContact = 0;
            double bestLittle = 0;
            // poses the arm cannot reach, by reason; the first (most promising) of them shows why
            Map<Reachability.Kind, int[]> unreachable = new java.util.EnumMap<>(Reachability.Kind.class);
            Map<Reachability.Kind, String> unreachableExample = new java.util.EnumMap<>(Reachability.Kind.class);
            Candidate firstUnreachable = null;
            Reachability.Reach firstUnreachableReach = null;
            GraspLimits limits = gripper.limits;
            for (Candidate c : inPromisingOrder()) {
                if (holding.size() >= MAX_POSES) {
                    break;
                }
                // the contact first: it is cheap next to the swept collision checks
                Contact contact = contact(c);
                if (!contact.enough()) {
                    littleContact++;
                    bestLittle = Math.max(bestLittle, contact.term().value());
                    continue;
                }
                // then the arm: a few closed-form solutions, still cheap next to the collision checks
                Reachability.Reach reach = reachability == null ? null
                        : reachability.check(c.pose().entries(), c.approach(), settings.approachDistance());
                if (reach != null && !reach.reachable()) {
                    unreachable.computeIfAbsent(reach.kind(), k -> new int[1])[0]++;
                    unreachableExample.putIfAbsent(reach.kind(), reach.reason());
                    if (firstUnreachable == null) {
                        firstUnreachable = c;
                        firstUnreachableReach = reach;
                    }
                    continue;
                }
                Collisions.Hit hit = collisions.check(c.pose(), c.q(), c.qPre(), c.approach(), settings.approachDistance());
                if (hit == null) {
                    Clearance clearance = clearance(c);
                    if (clearance.distance() < limits.minApproachClearance()) {
                        // touching on the way is no clearance: refused like a collision, with the distance
                        String key = String.format(Locale.ROOT, "%s comes within %s mm of the part at the end of the approach (at least %s mm needed)",
                                name(clearance.link()), round(clearance.distance()), GripHold.number(limits.minApproachClearance()));
                        hits.computeIfAbsent(key, k -> new int[1])[0]++;
                        example.putIfAbsent(key, c);
                        continue;
                    }
                    GripHold.Verdict verdict = hold(c, contact);
                    ModePlan.Pose pose = pose(c, contact, clearance.distance(), verdict, true, null,
                            verdict == null || verdict.holds() ? null : verdict.reason(), reach);
                    (verdict == null || verdict.holds() ? holding : slipping).add(pose);
                } else {
                    String key = name(hit.link()) + " hits the " + hit.obstacle() + " " + hit.stage().phrase;
                    hits.computeIfAbsent(key, k -> new int[1])[0]++;
                    example.putIfAbsent(key, c);
                    if (furthestHit == null || hit.stage().ordinal() > furthestHit.stage().ordinal()) {
                        furthest = c;
                        furthestHit = hit;
                    }
                }
            }
            int total = candidates.size();
            if (!holding.isEmpty()) {
                return modePlan(true, "", best(holding), total);
            }
            if (!slipping.isEmpty()) {
                // touches without collision but cannot carry the part: the best such pose shows why
                List<ModePlan.Pose> sorted = best(slipping);
                return modePlan(false, sorted.get(0).reason(), List.of(sorted.get(0)), total);
            }
            int unreachableCount = unreachable.values().stream().mapToInt(n -> n[0]).sum();
            if (hits.isEmpty() && unreachableCount > 0) {
                // every pose with contact lies where the arm cannot take it: say where, and show the most promising one
                StringBuilder why = new StringBuilder("the " + reachability.arm().robotName + " reaches none of the "
                        + unreachableCount + " poses with contact");
                appendUnreachable(why, unreachable, unreachableExample);
                if (littleContact > 0) {
                    why.append("; ").append(tooLittleContact(littleContact, bestLittle));
                }
                ModePlan.Pose shown = pose(firstUnreachable, contact(firstUnreachable), clearance(firstUnreachable).distance(), null,
                        false, null, firstUnreachableReach.reason(), firstUnreachableReach);
                return modePlan(false, why.toString(), List.of(shown), total);
            }
            // the head counts the poses its causes count: the candidates and those sampled but dropped before
            // ("none of the 12 candidate poses" stood beside a cause of 84 poses: PlanningQueriesTest)
            int sampled = total + dropped.values().stream().mapToInt(Integer::intValue).sum();
            StringBuilder why = new StringBuilder(littleContact == 0
                    ? "no collision-free pose among " + sampled + " candidates" : tooLittleContact(littleContact, bestLittle));
            if (littleContact > 0 && !hits.isEmpty()) {
                why.append("; the other ").append(total - littleContact - unreachableCount).append(" candidates collide");
            }
            if (unreachableCount > 0) {
                why.append("; the ").append(reachability.arm().robotName).append(" cannot reach ").append(unreachableCount).append(" poses");
                appendUnreachable(why, unreachable, unreachableExample);
            }
            hits.entrySet().stream().sorted((a, b) -> b.getValue()[0] - a.getValue()[0]).forEach(e -> why
                    .append("; ").append(e.getKey()).append(" (").append(e.getValue()[0]).append(" poses, e.g. approaching along ")
                    .append(direction(example.get(e.getKey()).approach())).append(')'));
            dropped.forEach((k, n) -> why.append("; ").append(k).append(" (").append(n).append(" poses)"));
            List<ModePlan.Pose> shown = new ArrayList<>();
            if (furthest != null) {
                String poseWhy = name(furthestHit.link()) + " hits the " + furthestHit.obstacle() + " "
                        + furthestHit.stage().phrase + " approaching along " + direction(furthest.approach());
                shown.add(pose(furthest, contact(furthest), clearance(furthest).distance(), null, false, furthestHit.link(), poseWhy,
                        reachability == null ? null : reachability.check(furthest.pose().entries(), furthest.approach(), settings.approachDistance())));
            }
            return modePlan(false, why.toString(), shown, total);
        }

        /** "; beyond the arm's reach (12 poses, e.g. 1,020 mm from the robot's base: beyond its 850 mm reach)" per kind, most first. */
        private void appendUnreachable(StringBuilder why, Map<Reachability.Kind, int[]> counts, Map<Reachability.Kind, String> examples) {
            counts.entrySet().stream().sorted((a, b) -> b.getValue()[0] - a.getValue()[0]).forEach(e -> why
                    .append("; ").append(e.getKey().phrase).append(" (").append(e.getValue()[0])
                    .append(e.getValue()[0] == 1 ? " pose: " : " poses, e.g. ").append(examples.get(e.getKey())).append(')'));
        }

        /**
         * The candidates by what is known of them before any check: the approach's angle from the
         * ideal one and the jaw centre's distance from the centre of mass, the two terms of the score
         * that need no geometry (then by id: the same order on every engine). Checked in this order,
         * the planner stops at {@link #MAX_POSES} poses that hold: the best of the rest would rarely
         * rank first, and checking them cost most of a plan (the swept collision checks).
         */
        private List<Candidate> inPromisingOrder() {
            List<Candidate> ordered = new ArrayList<>(candidates);
            ordered.sort(Comparator.comparingLong((Candidate c) -> -Math.round(prior(c) * 1e9)).thenComparing(Candidate::id));
            return ordered;
        }

        private double prior(Candidate c) {
            double cos = Math.max(-1, Math.min(1, Vec.dot(c.approach(), idealApproach)));
            double com = Vec.norm(Vec.sub(c.jawCentre(), part.centreOfMass));
            return (1 + cos) / 2 + (1 - Math.min(1, com / part.halfDiagonal));
        }

        /**
         * Best first: scores equal to 1e-9 tie (rounding differs with the order an engine hands over
         * the triangles), then the sample id decides: ranks are the same on every engine.
         */
        private List<ModePlan.Pose> best(List<ModePlan.Pose> poses) {
            poses.sort(Comparator.comparingLong((ModePlan.Pose p) -> -Math.round(p.score() * 1e9)).thenComparing(ModePlan.Pose::id));
            return poses;
        }

        private ModePlan.Pose pose(Candidate c, Contact contact, double clearance, GripHold.Verdict verdict, boolean free,
                String colliding, String why, Reachability.Reach reach) {
            List<ModePlan.Term> terms = new ArrayList<>();
            double com = Vec.norm(Vec.sub(c.jawCentre(), part.centreOfMass));
            terms.add(new ModePlan.Term("centreOfMassDistance", com));
            terms.add(contact.term());
            double sum = (1 - Math.min(1, com / part.halfDiagonal)) + contact.quality();
            int n = 2;
            if (!Double.isNaN(contact.depth())) {
                terms.add(new ModePlan.Term("graspDepth", contact.depth()));
                sum += contact.depthQuality();
                n++;
            }
            terms.add(new ModePlan.Term("approachClearance", clearance));
            double cos = Math.max(-1, Math.min(1, Vec.dot(c.approach(), idealApproach)));
            terms.add(new ModePlan.Term("approachAngle", Math.acos(cos)));
            sum += Math.min(1, clearance / (CLEARANCE_CAP / 2)) + (1 + cos) / 2;
            n += 2;
            double jaw = Double.NaN, pre = Double.NaN;
            if (joint != null) {
                double margin = Math.min(c.q() - joint.lower(), joint.upper() - c.q());
                terms.add(new ModePlan.Term("jawOpeningMargin", margin));
                sum += Math.max(0, Math.min(1, margin / RELEASE));
                n++;
                jaw = 2 * c.q();
                pre = 2 * c.qPre();
            }
            if (verdict != null) {
                terms.add(new ModePlan.Term("gravityMargin", verdict.margin()));
                sum += Math.max(0, Math.min(1, verdict.margin()));
                n++;
            }
            ModePlan.Arm arm = null;
            if (reach != null) {
                if (reach.reachable()) {
                    // far from singularities and from the joint limits (sparql/README.md, "Score terms")
                    terms.add(new ModePlan.Term("manipulability", reach.manipulability()));
                    terms.add(new ModePlan.Term("jointLimitMargin", reach.limitMargin()));
                    sum += reach.quality() + Math.min(1, reach.limitMargin() / JOINT_LIMIT_SCALE);
                    n += 2;
                }
                arm = new ModePlan.Arm(reach.reachable(), Rigid.of(reach.workcellPose()), reach.configurations());
            }
            List<Rigid> placements = new ArrayList<>();
            for (GripperModel.Link l : gripper.links) {
                placements.add(c.pose().then(l.at(c.q())));
            }
            return new ModePlan.Pose(c.id(), free, verdict == null ? null : verdict.holds(), sum / n, jaw, pre,
                    settings.approachDistance(), c.approach(), c.pose(), placements, terms, colliding, why, arm);
        }

        /**
         * How close (mm, capped at {@link #CLEARANCE_CAP}) the gripper's corners come to the part at
         * the end of the approach, where it is nearest: at the grasp position, jaw at the pre-grasp
         * opening. The condition's own faces are left out: the pads and the cup are meant to touch
         * them (a cup on its face is at 0 mm from it, and that is no lack of clearance).
         */
        private Clearance clearance(Candidate c) {
            double best = CLEARANCE_CAP;
            String nearest = gripper.links.get(0).iri();
            for (GripperModel.Link l : gripper.links) {
                double[] v = c.pose().then(l.at(c.qPre())).points(l.mesh().corners());
                double[] p = new double[3];
                for (int i = 0; i < v.length; i += 3) {
                    p[0] = v[i];
                    p[1] = v[i + 1];
                    p[2] = v[i + 2];
                    double d = part.mesh.distance(p, best, contactTriangles);
                    if (d < best) {
                        best = d;
                        nearest = l.iri();
                    }
                }
            }
            return new Clearance(best, nearest);
        }
    }

    /** How close a pose comes to the part away from its contact faces, and which link comes closest. */
    private record Clearance(double distance, String link) {}

    private static String round(double mm) {
        return String.format(Locale.ROOT, mm < 0.1 ? "%.3f" : "%.2f", mm);
    }

    /**
     * The shift (part frame) that puts the gripper's lowest point {@link GraspLimits#tableClearance}
     * above the table, moving it along {@code freedom} (a direction that keeps the contact: across
     * the faces of a planar pair, along a shaft's axis); zero when it is high enough already or when
     * {@code freedom} does not rise (then the collision check says the table is hit). This is how the
     * pads come to overhang a face smaller than them, as a person grips a flat nut: the finger tips
     * stop short of the table and the pads overlap what there is of the face.
     */
    double[] lift(Rigid pose, double q, double qPre, double[] approach, double[] freedom) {
        double lowest = Double.POSITIVE_INFINITY;
        double backRise = -settings.approachDistance() * Vec.dot(approach, part.up);
        double[] p = new double[3];
        for (GripperModel.Link l : gripper.links) {
            for (int s = 0; s < 2; s++) {
                double[] v = pose.then(l.at(s == 0 ? q : qPre)).points(l.mesh().corners());
                for (int i = 0; i < v.length; i += 3) {
                    p[0] = v[i];
                    p[1] = v[i + 1];
                    p[2] = v[i + 2];
                    double h = part.height(p);
                    lowest = Math.min(lowest, s == 1 ? Math.min(h, h + backRise) : h);
                }
            }
        }
        double deficit = gripper.limits.tableClearance() - lowest;
        double rise = Vec.dot(freedom, part.up);
        if (deficit <= 1e-9 || Math.abs(rise) < 0.05) {
            return new double[3];
        }
        return Vec.scale(freedom, deficit / rise);
    }

    private static String name(String iri) {
        int i = Math.max(iri.lastIndexOf('#'), iri.lastIndexOf('/'));
        return iri.substring(i + 1);
    }

    private static String direction(double[] d) {
        return String.format(Locale.ROOT, "(%.3f, %.3f, %.3f)", clean(d[0]), clean(d[1]), clean(d[2]));
    }

    private static double clean(double v) {
        return Math.abs(v) < 5e-4 ? 0 : v;
    }

    /** The rotation taking the orthonormal pair (a, b) onto the orthonormal pair (c, d). */
    static double[][] rotation(double[] a, double[] b, double[] c, double[] d) {
        double[] a3 = Vec.cross(a, b), c3 = Vec.cross(c, d);
        double[][] r = new double[3][3];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                r[i][j] = c[i] * a[j] + d[i] * b[j] + c3[i] * a3[j];
            }
        }
        return r;
    }

    static Rigid place(double[][] r, double[] jawCentreInGripper, double[] target) {
        double[] rj = {
            r[0][0] * jawCentreInGripper[0] + r[0][1] * jawCentreInGripper[1] + r[0][2] * jawCentreInGripper[2],
            r[1][0] * jawCentreInGripper[0] + r[1][1] * jawCentreInGripper[1] + r[1][2] * jawCentreInGripper[2],
            r[2][0] * jawCentreInGripper[0] + r[2][1] * jawCentreInGripper[1] + r[2][2] * jawCentreInGripper[2]};
        double[] t = Vec.sub(target, rj);
        return Rigid.fromColumns(new double[] {r[0][0], r[1][0], r[2][0]}, new double[] {r[0][1], r[1][1], r[2][1]},
                new double[] {r[0][2], r[1][2], r[2][2]}, t);
    }

    /** Orthonormalises {@code b} against the unit {@code a}. */
    static double[] orthogonalTo(double[] a, double[] b) {
        return Vec.unit(Vec.addScaled(b, a, -Vec.dot(a, b)));
    }

    /**
     * The root of the increasing {@code h} on the joint's range: where closing fingers first touch
     * (or opening ones, from inside). NaN when {@code h} has no root there.
     */
    static double solve(DoubleUnaryOperator h, double lower, double upper) {
        double lo = lower, hi = upper;
        double hl = h.applyAsDouble(lo), hh = h.applyAsDouble(hi);
        if (hl > 1e-9 || hh < -1e-9) {
            return Double.NaN;
        }
        for (int i = 0; i < 100 && hi - lo > 1e-12; i++) {
            double mid = (lo + hi) / 2;
            if (h.applyAsDouble(mid) < 0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return (lo + hi) / 2;
    }

    /** Two fingers with joints: the common joint (both move together, each by half the jaw opening). */
    private static GripperModel.Joint fingerJoint(List<GripperModel.Pad> pads) {
        if (pads.size() != 2) {
            throw new PlanningException("a parallel grasp needs two face lists (one per finger), found " + pads.size());
        }
        GripperModel.Joint j = pads.get(0).link().joint();
        GripperModel.Joint k = pads.get(1).link().joint();
        if (j == null || k == null) {
            throw new PlanningException("the fingers of a parallel grasp need prismatic joints (swdl:drivenBy)");
        }
        return new GripperModel.Joint(j.axis(), j.drawnValue(), Math.max(j.lower(), k.lower()), Math.min(j.upper(), k.upper()));
    }

    /** The pre-grasp joint value: the fingers stand off their contacts by {@link #RELEASE}. */
    private static double preGrasp(double q, boolean releaseByOpening, GripperModel.Joint joint) {
        return releaseByOpening ? Math.min(joint.upper(), q + RELEASE) : Math.max(joint.lower(), q - RELEASE);
    }

    /**
     * Sample points of a 2D region: its innermost point (the centre of its largest inscribed
     * circle) and a 3×3 grid, all at least {@code margin} inside; a negative margin means half the
     * inradius, capped at {@link #MARGIN}. Empty when the region leaves no such point.
     */
    static List<double[]> samplePoints(Geometry region, double margin) {
        List<double[]> points = new ArrayList<>();
        if (region.isEmpty() || region.getArea() <= 0) {
            return points;
        }
        // normalised (canonical ring order and start), so that the same face read in another triple
        // order gives the same samples: pose IRIs are minted from the sample numbers
        region = region.norm();
        var box = region.getEnvelopeInternal();
        // the circle's precision: a coarse one is as good a sample and far cheaper to find
        double tolerance = Math.max(0.05, Math.max(box.getWidth(), box.getHeight()) / 400);
        MaximumInscribedCircle circle = new MaximumInscribedCircle(region, tolerance);
        double radius = circle.getRadiusLine().getLength();
        if (margin < 0) {
            margin = Math.min(MARGIN, radius / 2);
        }
        if (radius < margin) {
            return points;
        }
        Coordinate centre = circle.getCenter().getCoordinate();
        points.add(new double[] {centre.x, centre.y});
        Geometry eroded = margin > 0 ? region.buffer(-margin, 8) : region;
        if (eroded.isEmpty()) {
            return points;
        }
        var env = eroded.getEnvelopeInternal();
        double e = 1e-6;
        var located = new org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator(eroded);
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                double x = env.getMinX() + e + (env.getWidth() - 2 * e) * i / 2.0;
                double y = env.getMinY() + e + (env.getHeight() - 2 * e) * j / 2.0;
                if (located.locate(new Coordinate(x, y)) != org.locationtech.jts.geom.Location.EXTERIOR
                        && Math.hypot(x - centre.x, y - centre.y) > Math.max(1, 4 * tolerance)) {
                    points.add(new double[] {x, y});
                }
            }
        }
        return points;
    }

    private static double[] v(Vector3D v) {
        return new double[] {v.getX(), v.getY(), v.getZ()};
    }

    /** The region of a pad (its planar faces, united) in the frame of its first face. */
    private static Geometry padRegion(GripperModel.Pad pad) {
        FaceGeometry first = pad.faces().get(0);
        Geometry union = first.region();
        for (int i = 1; i < pad.faces().size(); i++) {
            FaceGeometry f = pad.faces().get(i);
            union = union.union(Polygons.transform(f.region(), f.projection().affineInto(first.projection())));
        }
        return union;
    }

    /**
     * The affine map from the 2D frame of {@code source} (a pad face, placed by {@code placement})
     * to the 2D frame of {@code target} (a part face), for pads lying in the part face's plane.
     */
    private static double[] map(PlanarProjection source, Rigid placement, PlanarProjection target) {
        double[][] p = new double[3][];
        double[][] uv = {{0, 0}, {1, 0}, {0, 1}};
        for (int i = 0; i < 3; i++) {
            double[] world = placement.point(v(source.point(uv[i][0], uv[i][1])));
            p[i] = target.project(world[0], world[1], world[2]);
        }
        return new double[] {p[1][0] - p[0][0], p[2][0] - p[0][0], p[0][0], p[1][1] - p[0][1], p[2][1] - p[0][1], p[0][1]};
    }

    /** Area of the pad's region (placed) that lies on the face region. */
    private static double contactArea(Geometry padRegion, FaceGeometry padFace, Rigid placement, FaceGeometry face) {
        Geometry mapped = Polygons.transform(padRegion, map(padFace.projection(), placement, face.projection()));
        return mapped.intersection(face.region()).getArea();
    }

    // ------------------------------------------------------------------ planar parallel

    private final class PlanarPair extends Kind {
        private final List<GripperModel.Pad> pads;
        private Geometry[] padRegions;
        /** The outward normal of the condition's first face: the closing axis. */
        private double[] nA;
        /** How far the pads reach along the gripper's approach axis (the shorter pad). */
        private double padLength;

        PlanarPair(List<GripperModel.Pad> pads, Condition condition) {
            super(condition);
            this.pads = pads;
        }

        @Override
        void sample() {
            if (condition.faces().size() != 2) {
                throw new PlanningException("a planar parallel grasp needs a condition of two faces");
            }
            joint = fingerJoint(pads);
            FaceGeometry a = condition.faces().get(0), b = condition.faces().get(1);
            nA = v(a.outwardNormal());
            if (Math.abs(Vec.dot(nA, part.up)) > Math.cos(Math.toRadians(10))) {
                // closing up and down: one finger would have to reach under the part, into the table
                drop("the faces lie flat on top of each other: one finger would have to go under the part, "
                        + "into the table (rest the part on another face to grip these)");
                return;
            }
            PlanarProjection frame = a.projection();
            Geometry overlap = a.region().intersection(Polygons.transform(b.region(), b.projection().affineInto(frame)));
            double gap = Vec.dot(nA, Vec.sub(v(b.planePoint()), v(a.planePoint())));
            double distance = Math.abs(gap);
            GripperModel.Pad left = pads.get(0), right = pads.get(1);
            double[] c = left.link().placement().direction(v(left.faces().get(0).outwardNormal()));
            double[] cl = left.centroid(), cr = right.centroid();
            DoubleUnaryOperator separation = q -> Math.abs(Vec.dot(c,
                    Vec.sub(right.link().at(q).point(cr), left.link().at(q).point(cl))));
            double q = solve(x -> separation.applyAsDouble(x) - distance, joint.lower(), joint.upper());
            if (Double.isNaN(q)) {
                drop(String.format(Locale.ROOT, "the faces are %.3f mm apart, beyond what the fingers' joints reach", distance));
                return;
            }
            // the pad pushes along its outward normal; against the opening direction it is released by opening
            boolean releaseByOpening = Vec.dot(c, left.link().joint().axis()) < 0;
            double qPre = preGrasp(q, releaseByOpening, joint);
            double[] jaw = Vec.scale(Vec.add(left.link().at(q).point(cl), right.link().at(q).point(cr)), 0.5);
            double[] approachAxis = orthogonalTo(c, gripper.approachAxis);
            padRegions = new Geometry[] {padRegion(left), padRegion(right)};
            padLength = Math.min(extent(left.link().at(q).points(left.triangles()), gripper.approachAxis),
                    extent(right.link().at(q).points(right.triangles()), gripper.approachAxis));
            List<double[]> points = samplePoints(overlap, -1);
            if (points.isEmpty()) {
                drop("the faces do not overlap");
                return;
            }
            // the pads may slide across the faces (not along the normal) to keep the tips off the table
            double[] across = Vec.addScaled(part.up, nA, -Vec.dot(part.up, nA));
            across = Vec.norm(across) < 1e-9 ? across : Vec.unit(across);
            // horizontal in the faces' plane: sliding along it keeps the height the lift gave
            double[] sideways = Vec.cross(nA, part.up);
            sideways = Vec.norm(sideways) < 1e-9 ? sideways : Vec.unit(sideways);
            double[] u0 = Vec.addScaled(idealApproach, nA, -Vec.dot(idealApproach, nA));
            u0 = Vec.norm(u0) < 1e-9 ? Vec.perpendicular(nA) : Vec.unit(u0);
            java.util.Set<String> seen = new java.util.HashSet<>();
            for (int p = 0; p < points.size(); p++) {
                double[] onA = v(frame.point(points.get(p)[0], points.get(p)[1]));
                double[] mid = Vec.addScaled(onA, nA, gap / 2);
                for (int k = 0; k < ANGLE_STEPS; k++) {
                    double[] approach = Vec.rotate(u0, nA, 2 * Math.PI * k / ANGLE_STEPS);
                    for (int flip = 0; flip < 2; flip++) {
                        // the left pad's outward normal goes against the outward normal of the face it lies on
                        double[] leftOnto = flip == 0 ? Vec.neg(nA) : nA;
                        double[][] r = rotation(c, approachAxis, leftOnto, approach);
                        Rigid pose = place(r, jaw, mid);
                        Candidate cand = new Candidate(String.format(Locale.ROOT, "s%d-r%02d-%s", p + 1, k, flip == 0 ? "a" : "b"),
                                pose, q, qPre, approach, mid);
                        double[] lifted = lift(pose, q, qPre, approach, across);
                        cand = cand.shifted(lifted);
                        // lifted samples of a low face often meet at one pose: plan it once
                        double[] j = cand.jawCentre();
                        if (!seen.add(String.format(Locale.ROOT, "%.3f %.3f %.3f %d %d", j[0], j[1], j[2], k, flip))) {
                            continue;
                        }
                        if (Vec.norm(lifted) > 0 && padAreas(cand) < gripper.limits.minContactArea()) {
                            // lifted, the pads overhang the face's low edge: slide them sideways to where they touch most
                            cand = slideToMostContact(cand, sideways);
                        }
                        candidates.add(cand);
                    }
                }
            }
        }

        /**
         * The candidate slid along {@code sideways} (unit, horizontal in the faces' plane) to where the
         * smaller of the two pads' contact areas is largest (on a grid over the face's and the pads'
         * width; ties to the smallest slide): a pad with a notch in it grips a narrow face beside the
         * notch, not across it.
         */
        private Candidate slideToMostContact(Candidate cand, double[] sideways) {
            if (Vec.norm(sideways) == 0) {
                return cand;
            }
            double padWidth = 0;
            for (GripperModel.Pad pad : pads) {
                padWidth = Math.max(padWidth, extent(cand.pose().then(pad.link().at(cand.q())).points(pad.triangles()), sideways));
            }
            double faceWidth = extent(condition.faces().get(0).triangleArray(), sideways);
            double reach = (padWidth + faceWidth) / 2;
            int steps = 12;
            Candidate best = cand;
            double bestArea = padAreas(cand);
            for (int i = 1; i <= steps; i++) {
                for (int sign = -1; sign <= 1; sign += 2) {
                    Candidate moved = cand.shifted(Vec.scale(sideways, sign * reach * i / steps));
                    double area = padAreas(moved);
                    if (area > bestArea + 1e-9) {
                        best = moved;
                        bestArea = area;
                    }
                }
            }
            return best;
        }

        /** The smaller of the two pads' contact areas. */
        private double padAreas(Candidate cand) {
            boolean flip = cand.id().endsWith("-b");
            FaceGeometry[] faces = {condition.faces().get(flip ? 1 : 0), condition.faces().get(flip ? 0 : 1)};
            double area = Double.POSITIVE_INFINITY;
            for (int i = 0; i < 2; i++) {
                GripperModel.Pad pad = pads.get(i);
                area = Math.min(area, contactArea(padRegions[i], pad.faces().get(0), cand.pose().then(pad.link().at(cand.q())), faces[i]));
            }
            return area;
        }

        @Override
        Contact contact(Candidate cand) {
            boolean flip = cand.id().endsWith("-b");
            FaceGeometry[] faces = {condition.faces().get(flip ? 1 : 0), condition.faces().get(flip ? 0 : 1)};
            double area = Double.POSITIVE_INFINITY, depth = Double.POSITIVE_INFINITY, width = Double.POSITIVE_INFINITY;
            double faceDepth = Double.POSITIVE_INFINITY;
            double[] centre = new double[3];
            double[] across = Vec.cross(nA, cand.approach());
            for (int i = 0; i < 2; i++) {
                GripperModel.Pad pad = pads.get(i);
                Rigid placement = cand.pose().then(pad.link().at(cand.q()));
                PlanarProjection frame = faces[i].projection();
                Geometry mapped = Polygons.transform(padRegions[i], map(pad.faces().get(0).projection(), placement, frame));
                Geometry patch = mapped.intersection(faces[i].region());
                area = Math.min(area, patch.getArea());
                double[] along2 = direction2d(frame, cand.approach()), across2 = direction2d(frame, across);
                depth = Math.min(depth, extent2d(patch, along2));
                width = Math.min(width, extent2d(patch, across2));
                faceDepth = Math.min(faceDepth, extent2d(faces[i].region(), along2));
                if (patch.getArea() > 0) {
                    var c2 = patch.getCentroid().getCoordinate();
                    centre = Vec.addScaled(centre, v(frame.point(c2.x, c2.y)), 0.5);
                }
            }
            double padArea = Math.min(padRegions[0].getArea(), padRegions[1].getArea());
            GraspLimits limits = gripper.limits;
            boolean enough = area >= limits.minContactArea() && depth >= limits.minContactLength()
                    && width >= limits.minContactLength();
            if (area <= 0) {
                depth = 0;
                centre = cand.jawCentre();
            }
            double depthQuality = Math.min(1, depth / Math.max(1e-9, Math.min(faceDepth, padLength)));
            // the patches' mean radius (for the friction torque) only where the weight is checked: see hold
            return new Contact(new ModePlan.Term("padContactArea", area), Math.min(1, area / padArea), depth, depthQuality,
                    centre, nA, Double.NaN, enough);
        }

        @Override
        GripHold.Verdict hold(Candidate cand, Contact contact) {
            boolean flip = cand.id().endsWith("-b");
            FaceGeometry[] faces = {condition.faces().get(flip ? 1 : 0), condition.faces().get(flip ? 0 : 1)};
            double radius = 0;
            for (int i = 0; i < 2; i++) {
                GripperModel.Pad pad = pads.get(i);
                Rigid placement = cand.pose().then(pad.link().at(cand.q()));
                Geometry patch = Polygons.transform(padRegions[i], map(pad.faces().get(0).projection(), placement, faces[i].projection()))
                        .intersection(faces[i].region());
                radius += patch.getArea() > 0 ? meanDistance(patch) / 2 : 0;
            }
            return GripHold.pinch(part, gripper.limits, contact.closingAxis(), contact.centre(), radius);
        }

        @Override
        String tooLittleContact(int count, double best) {
            GraspLimits limits = gripper.limits;
            if (best <= 1e-9) {
                // "at most 0 mm²" says nothing an operator can use: say that they do not reach
                return String.format(Locale.ROOT, "the pads reach the faces nowhere with the finger tips %s mm above the table "
                        + "(%d candidate poses)", GripHold.number(limits.tableClearance()), count);
            }
            return String.format(Locale.ROOT, "the pads touch the faces too little: at most %s mm\u00b2 with the finger tips "
                    + "%s mm above the table, at least %s mm\u00b2 (and %s mm along and across) needed "
                    + "(%d candidate poses)", round(best), GripHold.number(limits.tableClearance()),
                    GripHold.number(limits.minContactArea()), GripHold.number(limits.minContactLength()), count);
        }
    }

    /** The 2D direction (unit, in the plane's frame) of a 3D direction lying in the plane. */
    private static double[] direction2d(PlanarProjection frame, double[] d) {
        double[] o = frame.project(0, 0, 0), e = frame.project(d[0], d[1], d[2]);
        double x = e[0] - o[0], y = e[1] - o[1], n = Math.hypot(x, y);
        return n < 1e-12 ? new double[] {1, 0} : new double[] {x / n, y / n};
    }

    /** The extent of a 2D region along a unit 2D direction. */
    private static double extent2d(Geometry g, double[] d) {
        if (g.isEmpty()) {
            return 0;
        }
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
        for (Coordinate c : g.getCoordinates()) {
            double t = c.x * d[0] + c.y * d[1];
            lo = Math.min(lo, t);
            hi = Math.max(hi, t);
        }
        return hi - lo;
    }

    /** The extent of flattened 3D points along a unit direction. */
    private static double extent(double[] points, double[] d) {
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < points.length; i += 3) {
            double t = points[i] * d[0] + points[i + 1] * d[1] + points[i + 2] * d[2];
            lo = Math.min(lo, t);
            hi = Math.max(hi, t);
        }
        return hi > lo ? hi - lo : 0;
    }

    /**
     * The mean distance of a contact patch's points from its centroid: what turns uniform pressure
     * into a friction torque (a 12 × 12 grid over its box; the patch is a few polygons).
     */
    private static double meanDistance(Geometry patch) {
        var env = patch.getEnvelopeInternal();
        var centre = patch.getCentroid().getCoordinate();
        var located = new org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator(patch);
        double sum = 0;
        int n = 0;
        for (int i = 0; i < 12; i++) {
            for (int j = 0; j < 12; j++) {
                double x = env.getMinX() + env.getWidth() * (i + 0.5) / 12, y = env.getMinY() + env.getHeight() * (j + 0.5) / 12;
                if (located.locate(new Coordinate(x, y)) != org.locationtech.jts.geom.Location.EXTERIOR) {
                    sum += Math.hypot(x - centre.x, y - centre.y);
                    n++;
                }
            }
        }
        return n == 0 ? 0 : sum / n;
    }

    // ------------------------------------------------------------------ along a cylinder's axis

    /** The face's cylinder, with the axis and position a shaft or bore grasp needs. */
    private static Surface.Cylinder cylinderOf(FaceGeometry face) {
        if (!(face.surface() instanceof Surface.Cylinder cyl) || cyl.axis() == null || cyl.position() == null) {
            throw new PlanningException("face " + face.name() + " is not on a cylinder with an axis");
        }
        return cyl;
    }

    /** {from, to}: where the face's mesh lies along the axis through {@code p0} along the unit {@code u}. */
    private static double[] axialExtent(FaceGeometry face, double[] p0, double[] u) {
        double[] tri = face.triangleArray();
        double t0 = Double.POSITIVE_INFINITY, t1 = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < tri.length; i += 3) {
            double t = Vec.dot(Vec.sub(Vec.at(tri, i), p0), u);
            t0 = Math.min(t0, t);
            t1 = Math.max(t1, t);
        }
        return new double[] {t0, t1};
    }

    private final class AlongAxis extends Kind {
        private final List<GripperModel.Pad> pads;
        /** Pins in a bore (pads convex cylinders pressing outwards), else a V-notch on a shaft. */
        private final boolean pins;
        private double padLength;
        private double t0, t1;

        AlongAxis(List<GripperModel.Pad> pads, Condition condition, boolean pins) {
            super(condition);
            this.pads = pads;
            this.pins = pins;
        }

        @Override
        void sample() {
            FaceGeometry face = condition.faces().get(0);
            Surface.Cylinder cyl = cylinderOf(face);
            joint = fingerJoint(pads);
            double[] u = Vec.unit(v(cyl.axis()));
            double[] p0 = v(cyl.position());
            double r = cyl.radius();
            double[] extent = axialExtent(face, p0, u);
            t0 = extent[0];
            t1 = extent[1];
            GripperModel.Pad left = pads.get(0), right = pads.get(1);
            double[] a = gripper.approachAxis;
            double[] c = orthogonalTo(a, left.link().joint().axis());
            double[] b = Vec.cross(a, c);
            double[] cl = left.centroid(), cr = right.centroid();
            java.util.function.DoubleFunction<double[]> jawAt = q ->
                    Vec.scale(Vec.add(left.link().at(q).point(cl), right.link().at(q).point(cr)), 0.5);
            DoubleUnaryOperator h = pins
                    ? q -> {
                        double[] j = jawAt.apply(q);
                        double reach = Double.NEGATIVE_INFINITY;
                        for (GripperModel.Pad pad : pads) {
                            for (FaceGeometry f : pad.faces()) {
                                if (f.surface() instanceof Surface.Cylinder pin) {
                                    double[] axisPoint = pad.link().at(q).point(v(pin.position()));
                                    double[] off = Vec.sub(axisPoint, j);
                                    reach = Math.max(reach, Math.hypot(Vec.dot(off, c), Vec.dot(off, b)) + pin.radius());
                                }
                            }
                        }
                        return reach - r;
                    }
                    : q -> {
                        double[] j = jawAt.apply(q);
                        double nearest = Double.POSITIVE_INFINITY;
                        for (GripperModel.Pad pad : pads) {
                            for (FaceGeometry f : pad.faces()) {
                                nearest = Math.min(nearest, distanceToSection(pad.link().at(q).points(f.triangleArray()), j, c, b));
                            }
                        }
                        return nearest - r;
                    };
            if (pins && pads.stream().flatMap(p -> p.faces().stream()).noneMatch(f -> f.surface() instanceof Surface.Cylinder)) {
                throw new PlanningException("the pins of a cylindrical grasp must be cylindrical faces");
            }
            double q = solve(h, joint.lower(), joint.upper());
            if (Double.isNaN(q)) {
                drop(String.format(Locale.ROOT, "a %s of radius %.3f mm is beyond what the fingers' joints reach",
                        pins ? "bore" : "shaft", r));
                return;
            }
            double qPre = preGrasp(q, !pins, joint);
            double[] jaw = jawAt.apply(q);
            // axial extent of the pads relative to the jaw centre, along the approach axis
            padLength = Double.POSITIVE_INFINITY;
            double[][] extents = new double[2][];
            for (int i = 0; i < 2; i++) {
                double[] t = pads.get(i).link().at(q).points(pads.get(i).triangles());
                double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
                for (int k = 0; k < t.length; k += 3) {
                    double e = Vec.dot(Vec.sub(Vec.at(t, k), jaw), a);
                    lo = Math.min(lo, e);
                    hi = Math.max(hi, e);
                }
                extents[i] = new double[] {lo, hi};
                padLength = Math.min(padLength, hi - lo);
            }
            double length = t1 - t0;
            double m = Math.min(MARGIN, length / 4);
            List<Double> positions = new ArrayList<>();
            for (double t : new double[] {t0 + m, (t0 + t1) / 2, t1 - m}) {
                if (positions.stream().noneMatch(x -> Math.abs(x - t) < 1e-6)) {
                    positions.add(t);
                }
            }
            double[] w0 = Vec.perpendicular(u);
            double[] jaw2 = jaw;
            for (int p = 0; p < positions.size(); p++) {
                double t = positions.get(p);
                double[] centre = Vec.addScaled(p0, u, t);
                for (int k = 0; k < ANGLE_STEPS; k++) {
                    double[] w = Vec.rotate(w0, u, 2 * Math.PI * k / ANGLE_STEPS);
                    for (int s = 0; s < 2; s++) {
                        double[] approach = s == 0 ? Vec.neg(u) : u;
                        double[][] rot = rotation(c, a, w, approach);
                        Rigid pose = place(rot, jaw2, centre);
                        String id = String.format(Locale.ROOT, "t%d-r%02d-%s", p + 1, k, s == 0 ? "a" : "b");
                        // slid along the axis to keep the finger tips off the table (an upright shaft)
                        Candidate cand = new Candidate(id, pose, q, qPre, approach, centre);
                        double[] lifted = lift(pose, q, qPre, approach, u);
                        cand = cand.shifted(lifted);
                        if (!contactsOnFace(cand.pose(), q, face, r, cand.jawCentre(), u)) {
                            // an operator can act on where the fingers went, not on "contacts"
                            drop(Vec.norm(lifted) > 0
                                    ? "the fingers would reach below the table; raised above it, they no longer reach the face"
                                    : (pins ? "the pins" : "the notches") + " miss the face here");
                            continue;
                        }
                        candidates.add(cand);
                    }
                }
            }
        }

        /** The contact points of the fingers at the jaw centre's cross-section lie on the face. */
        private boolean contactsOnFace(Rigid pose, double q, FaceGeometry face, double r, double centre[], double[] u) {
            double tolerance = Math.max(0.05, 0.01 * r);
            // the cross-section halfway along where the pads and the face overlap on the axis (a slid-up
            // pose holds a low bore or flange near the pads' ends, not at the jaw centre)
            Surface.Cylinder cyl = (Surface.Cylinder) face.surface();
            double tc = Vec.dot(Vec.sub(centre, v(cyl.position())), u);
            double lo = t0 - tc, hi = t1 - tc;
            for (GripperModel.Pad pad : pads) {
                double[] t = pose.then(pad.link().at(q)).points(pad.triangles());
                double plo = Double.POSITIVE_INFINITY, phi = Double.NEGATIVE_INFINITY;
                for (int i = 0; i < t.length; i += 3) {
                    double e = Vec.dot(Vec.sub(Vec.at(t, i), centre), u);
                    plo = Math.min(plo, e);
                    phi = Math.max(phi, e);
                }
                lo = Math.max(lo, plo);
                hi = Math.min(hi, phi);
            }
            if (hi < lo) {
                return false;
            }
            double[] section = Vec.addScaled(centre, u, (lo + hi) / 2);
            for (GripperModel.Pad pad : pads) {
                Rigid placement = pose.then(pad.link().at(q));
                double[] t = placement.points(pad.triangles());
                // the pad's point nearest to (pins: farthest from) the axis, in the cross-section
                double[] best = null;
                double bestD = pins ? Double.NEGATIVE_INFINITY : Double.POSITIVE_INFINITY;
                for (int i = 0; i < t.length; i += 3) {
                    double[] off = Vec.sub(Vec.at(t, i), centre);
                    double[] radial = Vec.addScaled(off, u, -Vec.dot(off, u));
                    double d = Vec.norm(radial);
                    if (pins ? d > bestD : d < bestD) {
                        bestD = d;
                        best = radial;
                    }
                }
                if (best == null || Vec.norm(best) < 1e-9) {
                    return false;
                }
                double[] contact = Vec.addScaled(section, Vec.unit(best), r);
                if (distanceToFace(contact, face, 2 * tolerance) > tolerance) {
                    return false;
                }
            }
            return true;
        }

        @Override
        Contact contact(Candidate cand) {
            Surface.Cylinder cyl = (Surface.Cylinder) condition.faces().get(0).surface();
            double[] u = Vec.unit(v(cyl.axis()));
            double[] p0 = v(cyl.position());
            double length = Double.POSITIVE_INFINITY, from = t0, to = t1;
            for (GripperModel.Pad pad : pads) {
                double[] t = cand.pose().then(pad.link().at(cand.q())).points(pad.triangles());
                double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
                for (int i = 0; i < t.length; i += 3) {
                    double e = Vec.dot(Vec.sub(Vec.at(t, i), p0), u);
                    lo = Math.min(lo, e);
                    hi = Math.max(hi, e);
                }
                length = Math.min(length, Math.max(0, Math.min(hi, t1) - Math.max(lo, t0)));
                from = Math.max(from, lo);
                to = Math.min(to, hi);
            }
            // line contacts: the centre halfway along them on the axis, the friction torque's mean arm a quarter of their length
            double[] centre = Vec.addScaled(p0, u, (Math.max(from, t0) + Math.min(to, t1)) / 2);
            double[] closing = cand.pose().direction(orthogonalTo(gripper.approachAxis, pads.get(0).link().joint().axis()));
            return new Contact(new ModePlan.Term("padContactLength", length), Math.min(1, length / padLength), Double.NaN, Double.NaN,
                    length > 0 ? centre : cand.jawCentre(), closing, length / 4, length >= minLineContact());
        }

        /** Line contacts need the length a square of the minimum contact area has, and at least the minimum length. */
        private double minLineContact() {
            return Math.max(gripper.limits.minContactLength(), Math.sqrt(gripper.limits.minContactArea()));
        }

        @Override
        String tooLittleContact(int count, double best) {
            return String.format(Locale.ROOT, "the %s touch the %s along at most %s mm with the finger tips %s mm above the table, "
                    + "at least %s mm needed (%d candidate poses)", pins ? "pins" : "notches", pins ? "bore" : "shaft",
                    round(best), GripHold.number(gripper.limits.tableClearance()), round(minLineContact()), count);
        }
    }

    /** Distance, in the cross-section (basis c, b) through {@code centre}, from the centre to the points' hull segment. */
    private static double distanceToSection(double[] points, double[] centre, double[] c, double[] b) {
        // a flank parallel to the axis is a segment in the cross-section: its extreme points
        double[][] p2 = new double[points.length / 3][];
        for (int i = 0; i < p2.length; i++) {
            double[] off = Vec.sub(Vec.at(points, i * 3), centre);
            p2[i] = new double[] {Vec.dot(off, c), Vec.dot(off, b)};
        }
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i < p2.length; i++) {
            for (int j = i + 1; j < p2.length; j++) {
                best = Math.min(best, segmentDistance(p2[i], p2[j]));
            }
        }
        return best;
    }

    private static double segmentDistance(double[] p, double[] q) {
        double dx = q[0] - p[0], dy = q[1] - p[1];
        double len2 = dx * dx + dy * dy;
        double s = len2 < 1e-18 ? 0 : Math.max(0, Math.min(1, -(p[0] * dx + p[1] * dy) / len2));
        return Math.hypot(p[0] + s * dx, p[1] + s * dy);
    }

    /** Meshes of the condition faces (a bore of a fine part has tens of thousands of triangles). */
    private final Map<FaceGeometry, TriangleMesh> faceMeshes = new java.util.concurrent.ConcurrentHashMap<>();

    private double distanceToFace(double[] point, FaceGeometry face, double cap) {
        return faceMeshes.computeIfAbsent(face, f -> new TriangleMesh(f.triangleArray())).distance(point, cap);
    }

    // ------------------------------------------------------------------ flat pads on a shaft

    /**
     * Flat pads pinching a shaft from outside: the closing direction w turns about the axis, the pads
     * touch the shaft along the two lines at ±r·w; the gripper approaches across the axis (±u × w) or
     * along it (±u), at positions along the face's extent. Slid along the axis (or back along the
     * approach, for a shaft lying down) to keep the tips off the table, and sideways where the line
     * would run in a pad's notch.
     */
    private final class PadsOnCylinder extends Kind {
        private final List<GripperModel.Pad> pads;
        private Geometry[] padRegions;
        private double[] u, p0;
        private double r, t0, t1;

        PadsOnCylinder(List<GripperModel.Pad> pads, Condition condition) {
            super(condition);
            this.pads = pads;
        }

        @Override
        void sample() {
            FaceGeometry face = condition.faces().get(0);
            Surface.Cylinder cyl = cylinderOf(face);
            joint = fingerJoint(pads);
            u = Vec.unit(v(cyl.axis()));
            p0 = v(cyl.position());
            r = cyl.radius();
            double[] extent = axialExtent(face, p0, u);
            t0 = extent[0];
            t1 = extent[1];
            GripperModel.Pad left = pads.get(0), right = pads.get(1);
            double[] c = left.link().placement().direction(v(left.faces().get(0).outwardNormal()));
            double[] cl = left.centroid(), cr = right.centroid();
            DoubleUnaryOperator separation = q -> Math.abs(Vec.dot(c,
                    Vec.sub(right.link().at(q).point(cr), left.link().at(q).point(cl))));
            double q = solve(x -> separation.applyAsDouble(x) - 2 * r, joint.lower(), joint.upper());
            if (Double.isNaN(q)) {
                drop(String.format(Locale.ROOT, "a shaft of diameter %.3f mm is beyond what the fingers' joints reach", 2 * r));
                return;
            }
            boolean releaseByOpening = Vec.dot(c, left.link().joint().axis()) < 0;
            double qPre = preGrasp(q, releaseByOpening, joint);
            double[] jaw = Vec.scale(Vec.add(left.link().at(q).point(cl), right.link().at(q).point(cr)), 0.5);
            double[] approachAxis = orthogonalTo(c, gripper.approachAxis);
            padRegions = new Geometry[] {padRegion(left), padRegion(right)};
            double length = t1 - t0;
            double m = Math.min(MARGIN, length / 4);
            List<Double> positions = new ArrayList<>();
            for (double t : new double[] {t0 + m, (t0 + t1) / 2, t1 - m}) {
                if (positions.stream().noneMatch(x -> Math.abs(x - t) < 1e-6)) {
                    positions.add(t);
                }
            }
            double[] w0 = Vec.perpendicular(u);
            java.util.Set<String> seen = new java.util.HashSet<>();
            for (int p = 0; p < positions.size(); p++) {
                double[] centre = Vec.addScaled(p0, u, positions.get(p));
                for (int k = 0; k < ANGLE_STEPS; k++) {
                    double[] w = Vec.rotate(w0, u, 2 * Math.PI * k / ANGLE_STEPS);
                    double[] across = Vec.cross(u, w);
                    double[][] approaches = {across, Vec.neg(across), Vec.neg(u), u};
                    for (int s = 0; s < approaches.length; s++) {
                        double[] approach = approaches[s];
                        // the left pad lies on the +w side, facing the axis
                        double[][] rot = rotation(c, approachAxis, Vec.neg(w), approach);
                        Rigid pose = place(rot, jaw, centre);
                        Candidate cand = new Candidate(String.format(Locale.ROOT, "p%d-r%02d-%c", p + 1, k, "xyab".charAt(s)),
                                pose, q, qPre, approach, centre);
                        double[] freedom = Math.abs(Vec.dot(u, part.up)) > 0.05 ? u : approach;
                        cand = cand.shifted(lift(pose, q, qPre, approach, freedom));
                        double[] j = cand.jawCentre();
                        if (!seen.add(String.format(Locale.ROOT, "%.3f %.3f %.3f %d %d", j[0], j[1], j[2], k, s))) {
                            continue;
                        }
                        if (lineContact(cand, w) < minLineContact()) {
                            // the line runs in a notch of a pad: beside it (along the pads' width)
                            double[] sideways = Vec.cross(approach, w);
                            if (Math.abs(Vec.dot(sideways, part.up)) < 0.05) {
                                cand = slide(cand, w, sideways);
                            }
                        }
                        candidates.add(cand);
                    }
                }
            }
        }

        /** Slid along {@code dir} (within ±22 mm, 2 mm steps) to where the shorter contact line is longest. */
        private Candidate slide(Candidate cand, double[] w, double[] dir) {
            Candidate best = cand;
            double bestLength = lineContact(cand, w);
            for (int i = 1; i <= 11; i++) {
                for (int sign = -1; sign <= 1; sign += 2) {
                    Candidate moved = cand.shifted(Vec.scale(dir, sign * 2.0 * i));
                    double length = lineContact(moved, w);
                    if (length > bestLength + 1e-9) {
                        best = moved;
                        bestLength = length;
                    }
                }
            }
            return best;
        }

        /** The closing direction of a candidate: where the left pad lies from the axis. */
        private double[] closing(Candidate cand) {
            GripperModel.Pad left = pads.get(0);
            return Vec.neg(cand.pose().then(left.link().at(cand.q())).direction(v(left.faces().get(0).outwardNormal())));
        }

        /** The shorter of the two pads' contact lines with the shaft (mm): the lines at ±r·w clipped by each pad. */
        private double lineContact(Candidate cand, double[] w) {
            double shortest = Double.POSITIVE_INFINITY;
            for (int i = 0; i < 2; i++) {
                shortest = Math.min(shortest, line(cand, i, w).getLength());
            }
            return shortest;
        }

        /** Pad i's contact with the shaft: the line at (i = 0: +, 1: −) r·w, clipped by the pad's region (its face's 2D frame). */
        private Geometry line(Candidate cand, int i, double[] w) {
            GripperModel.Pad pad = pads.get(i);
            Rigid toLink = cand.pose().then(pad.link().at(cand.q())).inverse();
            double side = i == 0 ? r : -r;
            PlanarProjection frame = pad.faces().get(0).projection();
            Coordinate[] ends = new Coordinate[2];
            double[] ts = {t0, t1};
            for (int e = 0; e < 2; e++) {
                double[] pt = toLink.point(Vec.addScaled(Vec.addScaled(p0, u, ts[e]), w, side));
                double[] ab = frame.project(pt[0], pt[1], pt[2]);
                ends[e] = new Coordinate(ab[0], ab[1]);
            }
            return padRegions[i].intersection(padRegions[i].getFactory().createLineString(ends));
        }

        private double minLineContact() {
            return Math.max(gripper.limits.minContactLength(), Math.sqrt(gripper.limits.minContactArea()));
        }

        @Override
        Contact contact(Candidate cand) {
            double[] w = closing(cand);
            double shortest = Double.POSITIVE_INFINITY;
            double[] centre = new double[3];
            for (int i = 0; i < 2; i++) {
                Geometry g = line(cand, i, w);
                shortest = Math.min(shortest, g.getLength());
            }
            // the contact's centre: on the axis, halfway along the left pad's line
            Geometry g = line(cand, 0, w);
            if (!g.isEmpty()) {
                var c2 = g.getCentroid().getCoordinate();
                GripperModel.Pad pad = pads.get(0);
                double[] onPad = cand.pose().then(pad.link().at(cand.q())).point(v(pad.faces().get(0).projection().point(c2.x, c2.y)));
                centre = Vec.addScaled(onPad, w, -r);
            } else {
                centre = cand.jawCentre();
            }
            // both lines must lie on the face: a partial cylinder holds them only where it is
            double tolerance = Math.max(0.05, 0.01 * r);
            boolean enough = shortest >= minLineContact()
                    && distanceToFace(Vec.addScaled(centre, w, r), condition.faces().get(0), 1) <= tolerance
                    && distanceToFace(Vec.addScaled(centre, w, -r), condition.faces().get(0), 1) <= tolerance;
            double padLength = Math.min(padRegions[0].getEnvelopeInternal().getWidth(), padRegions[0].getEnvelopeInternal().getHeight());
            return new Contact(new ModePlan.Term("padContactLength", shortest), Math.min(1, shortest / Math.max(1e-9, Math.min(t1 - t0, padLength))),
                    Double.NaN, Double.NaN, centre, w, shortest / 4, enough);
        }

        @Override
        String tooLittleContact(int count, double best) {
            return String.format(Locale.ROOT, "the pads touch the shaft along at most %s mm with the finger tips "
                    + "%s mm above the table, at least %s mm needed (%d candidate poses)", round(best),
                    GripHold.number(gripper.limits.tableClearance()), round(minLineContact()), count);
        }
    }

    // ------------------------------------------------------------------ vacuum suction

    private final class Suction extends Kind {
        private final List<GripperModel.Pad> pads;
        private Geometry cup;
        private double cupRadius;

        Suction(List<GripperModel.Pad> pads, Condition condition) {
            super(condition);
            this.pads = pads;
        }

        @Override
        void sample() {
            if (pads.size() != 1) {
                throw new PlanningException("a suction grasp needs one face list (the cup), found " + pads.size());
            }
            FaceGeometry face = condition.faces().get(0);
            GripperModel.Pad pad = pads.get(0);
            double[] nFace = v(face.outwardNormal());
            double[] nCup = pad.link().placement().direction(v(pad.faces().get(0).outwardNormal()));
            double[] cupCentre = pad.link().placement().point(pad.centroid());
            double radius = 0;
            double[] t = pad.link().placement().points(pad.triangles());
            for (int i = 0; i < t.length; i += 3) {
                double[] off = Vec.sub(Vec.at(t, i), cupCentre);
                radius = Math.max(radius, Vec.norm(Vec.addScaled(off, nCup, -Vec.dot(off, nCup))));
            }
            cup = padRegion(pad);
            cupRadius = radius;
            if (Vec.dot(nFace, part.up) < -Math.cos(Math.toRadians(10)) && part.height(v(face.planePoint())) < 0.5) {
                drop("the face lies on the table: the cup cannot reach it (rest the part on another face to grip this one)");
                return;
            }
            List<double[]> points = samplePoints(face.region(), radius + 1e-3);
            if (points.isEmpty()) {
                // in numbers: how wide the face is where it is widest, against the cup (to 0.1 mm: a finer
                // circle costs more than the whole plan on a face with a finely divided hole)
                double widest = face.region().isEmpty() ? 0
                        : new MaximumInscribedCircle(face.region(), 0.02).getRadiusLine().getLength();
                drop(widest >= radius - 0.05
                        ? String.format(Locale.ROOT, "the cup (\u00d8 %.1f mm) is as wide as the face where it is widest (%.1f mm): "
                                + "its rim would sit on the face's edges, with nothing to spare for a seal", 2 * radius, 2 * widest)
                        : String.format(Locale.ROOT, "the cup (radius %.1f mm) fits nowhere on the face clear of holes and edges: "
                                + "the face's widest spot holds a circle of radius %.1f mm", radius, widest));
                return;
            }
            double[] e = Vec.perpendicular(nCup);
            double[] ref = Vec.perpendicular(nFace);
            double[] approach = Vec.neg(nFace);
            PlanarProjection frame = face.projection();
            for (int p = 0; p < points.size(); p++) {
                double[] s = v(frame.point(points.get(p)[0], points.get(p)[1]));
                for (int k = 0; k < 4; k++) {
                    double[] target = Vec.rotate(ref, nFace, Math.PI / 2 * k);
                    double[][] r = rotation(nCup, e, Vec.neg(nFace), target);
                    Rigid pose = place(r, cupCentre, s);
                    candidates.add(new Candidate(String.format(Locale.ROOT, "c%d-r%d", p + 1, k), pose, 0, 0, approach, s));
                }
            }
        }

        @Override
        Contact contact(Candidate cand) {
            GripperModel.Pad pad = pads.get(0);
            Rigid placement = cand.pose().then(pad.link().at(0));
            double covered = contactArea(cup, pad.faces().get(0), placement, condition.faces().get(0)) / cup.getArea();
            // a seal needs the whole rim on the face: the samples keep the cup inside it, this keeps them honest
            return new Contact(new ModePlan.Term("suctionCoverage", covered), Math.min(1, covered), Double.NaN, Double.NaN,
                    cand.jawCentre(), Vec.neg(cand.approach()), 0, covered >= 0.999);
        }

        @Override
        String tooLittleContact(int count, double best) {
            return String.format(Locale.ROOT, "the cup covers at most %s %% of its area on the face (%d poses): it would not seal",
                    round(best * 100), count);
        }

        @Override
        GripHold.Verdict hold(Candidate c, Contact contact) {
            return GripHold.suction(part, gripper.limits, contact.closingAxis(), contact.centre(), cupRadius);
        }
    }
}
