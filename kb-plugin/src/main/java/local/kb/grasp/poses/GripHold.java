package local.kb.grasp.poses;

import java.util.Locale;

/**
 * Whether a grasp that touches also holds: the part's weight and the torque of the weight about the
 * contacts against what the grip can carry, with the gripper's safety factor. Gravity is the table's
 * −z ({@link PartModel#up}); forces in N, lengths in the part's millimetres (converted to metres).
 *
 * <p>Two pads pressed together (parallel grippers): each with the grip force F, so friction carries
 * up to 2μF along the pads and a torque about the closing axis of up to 2μF·r̄, r̄ the pads' mean
 * distance of their contact from its centre (uniform pressure). Force and torque share that capacity
 * (the limit surface, taken as an ellipse): the load is √((W_t / 2μF)² + (τ / 2μF·r̄)²), W_t the weight's
 * part along the pads. The weight's part along the closing axis presses into one pad and is carried
 * by the normal force. A V-notch wedges the shaft and holds more; counted as flat pads (on the safe side).
 *
 * <p>A suction cup with holding force H and radius r: the pull off the face against H, the shear
 * against μH, the peeling moment against H·r/2 and the twist against μH·2r/3, added up.
 *
 * <p>The grip holds when the safety factor times the load is at most 1; the margin 1 − SF·load is
 * the score term {@code gravityMargin}.
 */
final class GripHold {
    /** The verdict on one pose; {@code holdsKg} is the mass the grip carries there with the safety factor. */
    record Verdict(boolean holds, double margin, double holdsKg, String reason) {}

    private GripHold() {}

    /**
     * Two contacts pressed together along {@code closingAxis} (unit, part frame) around {@code centre},
     * their mean radius {@code meanRadius} (mm). Null when the mass or the grip force is not known.
     */
    static Verdict pinch(PartModel part, GraspLimits limits, double[] closingAxis, double[] centre, double meanRadius) {
        double m = part.mass, f = limits.gripForce(), mu = limits.friction();
        if (!(m > 0) || !(f > 0)) {
            return null;
        }
        double weight = m * PartModel.G;
        double[] down = Vec.neg(part.up);
        double[] along = Vec.addScaled(down, closingAxis, -Vec.dot(down, closingAxis));
        double tangential = weight * Vec.norm(along);
        double[] lever = Vec.scale(Vec.sub(part.centreOfMass, centre), 1e-3);
        double torque = Math.abs(Vec.dot(Vec.cross(lever, Vec.scale(down, weight)), closingAxis));
        double friction = 2 * mu * f;
        double twist = friction * Math.max(1e-6, meanRadius * 1e-3);
        double load = Math.hypot(tangential / friction, torque / twist);
        String what = String.format(Locale.ROOT, "two pads at %s N and \u03bc %s", number(f), number(mu));
        double leverMm = Vec.norm(lever) * 1e3;
        String where = torque / twist > tangential / friction
                ? String.format(Locale.ROOT, " (its centre of mass is %.0f mm from the contact)", leverMm) : "";
        return verdict(m, load, limits.safetyFactor(), what, where);
    }

    /** A cup pulling along {@code pull} (unit, from the face into the cup) at {@code centre}, radius {@code radius} mm. */
    static Verdict suction(PartModel part, GraspLimits limits, double[] pull, double[] centre, double radius) {
        double m = part.mass, h = limits.holdingForce(), mu = limits.friction();
        if (!(m > 0) || !(h > 0)) {
            return null;
        }
        double weight = m * PartModel.G;
        double[] down = Vec.neg(part.up);
        double off = Math.max(0, -Vec.dot(down, pull)) * weight;
        double shear = Vec.norm(Vec.addScaled(down, pull, -Vec.dot(down, pull))) * weight;
        double[] lever = Vec.scale(Vec.sub(part.centreOfMass, centre), 1e-3);
        double[] torque = Vec.cross(lever, Vec.scale(down, weight));
        double twist = Math.abs(Vec.dot(torque, pull));
        double peel = Vec.norm(Vec.addScaled(torque, pull, -Vec.dot(torque, pull)));
        double r = Math.max(1e-6, radius * 1e-3);
        double load = off / h + shear / (mu * h) + peel / (h * r / 2) + twist / (mu * h * 2 * r / 3);
        String what = String.format(Locale.ROOT, "the cup at %s N", number(h));
        String where = peel / (h * r / 2) > off / h + shear / (mu * h)
                ? String.format(Locale.ROOT, " (its centre of mass is %.0f mm from the cup)", Vec.norm(lever) * 1e3) : "";
        return verdict(m, load, limits.safetyFactor(), what, where);
    }

    private static Verdict verdict(double mass, double load, double safety, String what, String where) {
        double needed = safety * load;
        double holdsKg = needed > 0 ? mass / needed : Double.POSITIVE_INFINITY;
        boolean holds = needed <= 1;
        String reason = holds ? null : String.format(Locale.ROOT,
                "the part weighs %s kg; %s hold %s kg here with the safety factor %s%s",
                kg(mass), what, kg(holdsKg), number(safety), where);
        return new Verdict(holds, 1 - needed, holdsKg, reason);
    }

    private static String kg(double v) {
        return String.format(Locale.ROOT, v >= 10 ? "%.1f" : "%.2f", v);
    }

    /** 80 → "80", 0.3 → "0.3". */
    static String number(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e9 ? String.valueOf((long) v) : String.valueOf(v);
    }
}
