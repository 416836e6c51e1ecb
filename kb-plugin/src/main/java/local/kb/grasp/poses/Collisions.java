package local.kb.grasp.poses;

import java.util.List;

/**
 * The staged collision check of one candidate pose against the part and the table, cheap
 * stages first: 1. each finger at the pre-grasp opening; 2. the fingers closing
 * onto the faces, up to {@link #CONTACT_SAG} short of the grasp (pads touching the contact faces
 * is allowed: touching is no overlap, see {@link Separation}), and the rigid links at the grasp,
 * with full containment caught; 3. every
 * link swept along the approach from the pre-grasp pose. Swept links are tested exactly: a
 * triangle moving along a line sweeps a convex prism.
 */
final class Collisions {
    /** Which stage found a collision, for the reasons a mode gives. */
    enum Stage {
        PRE_GRASP_OPENING("at the pre-grasp opening"),
        GRASP("at the grasp"),
        APPROACH("on the approach");

        final String phrase;

        Stage(String phrase) {
            this.phrase = phrase;
        }
    }

    /** A collision: {@code link} hits {@code obstacle} ("part" or "table"). */
    record Hit(Stage stage, String link, String obstacle) {}

    /**
     * How far (mm) short of the grasp the closing fingers are checked: the jaw opening is solved so
     * that the pads touch the exact surface, and a curved face's mesh lies inside it by its chords'
     * sag (0.02 mm for a bore of r 15 meshed at 0.1 rad, at most the mesh's linear deflection), as do
     * the edges of the faces around it (the hole in a bored block's top): a pad that touches the
     * surface dips into them by as much. No collision: the grasp itself.
     */
    static final double CONTACT_SAG = 0.1;

    private final PartModel part;
    private final List<GripperModel.Link> links;

    Collisions(PartModel part, GripperModel gripper) {
        this.part = part;
        this.links = gripper.links;
    }

    /**
     * The first collision of the gripper placed by {@code pose} (root frame in the part's frame),
     * fingers at {@code q} at the grasp and {@code qPre} before it, approaching along the unit
     * {@code approach} over {@code distance} mm; null when it is free.
     */
    Hit check(Rigid pose, double q, double qPre, double[] approach, double distance) {
        for (GripperModel.Link link : links) {
            if (link.joint() != null) {
                double[] t = pose.then(link.at(qPre)).points(link.mesh().triangles());
                String obstacle = obstacle(t, null);
                if (obstacle != null) {
                    return new Hit(Stage.PRE_GRASP_OPENING, link.iri(), obstacle);
                }
            }
        }
        for (GripperModel.Link link : links) {
            Rigid atGrasp = pose.then(link.at(q));
            String obstacle;
            if (link.joint() != null && q != qPre) {
                double[] start = pose.then(link.at(qPre)).points(link.mesh().triangles());
                double travel = Math.abs(q - qPre);
                double[] sweep = pose.direction(Vec.scale(link.joint().axis(), (q - qPre) * Math.max(0, travel - CONTACT_SAG) / travel));
                obstacle = obstacle(start, sweep);
            } else {
                obstacle = obstacle(atGrasp.points(link.mesh().triangles()), null);
            }
            if (obstacle == null && contained(link, atGrasp)) {
                obstacle = "part";
            }
            if (obstacle != null) {
                return new Hit(Stage.GRASP, link.iri(), obstacle);
            }
        }
        double[] back = Vec.scale(approach, -distance);
        double[] sweep = Vec.scale(approach, distance);
        Rigid preGrasp = pose.translated(back);
        for (GripperModel.Link link : links) {
            double[] start = preGrasp.then(link.at(qPre)).points(link.mesh().triangles());
            String obstacle = obstacle(start, sweep);
            if (obstacle != null) {
                return new Hit(Stage.APPROACH, link.iri(), obstacle);
            }
        }
        return null;
    }

    /**
     * "table" when a vertex lies below the table plane (at the start or, swept, at the end: a
     * straight sweep is lowest at one of them), "part" when a triangle (or its sweep) overlaps the
     * part, else null.
     */
    private String obstacle(double[] t, double[] sweep) {
        double floor = -Separation.TOUCH;
        double rise = sweep == null ? 0 : Math.min(0, Vec.dot(sweep, part.up));
        double[] p = new double[3];
        for (int i = 0; i < t.length; i += 3) {
            p[0] = t[i];
            p[1] = t[i + 1];
            p[2] = t[i + 2];
            if (part.height(p) + rise < floor) {
                return "table";
            }
        }
        // the whole (swept) link's box first: most links of most candidates are nowhere near the part
        double[] box = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
            Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int i = 0; i < t.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                double c = t[i + k], e = sweep == null ? c : c + sweep[k];
                box[k] = Math.min(box[k], Math.min(c, e));
                box[k + 3] = Math.max(box[k + 3], Math.max(c, e));
            }
        }
        if (!part.mesh.touchesBox(box)) {
            return null;
        }
        for (int i = 0; i < t.length; i += 9) {
            if (sweep == null ? part.mesh.overlapsTriangle(t, i) : part.mesh.sweptTriangleOverlaps(t, i, sweep)) {
                return "part";
            }
        }
        return null;
    }

    /** A link inside the part, or the part inside a link: no triangles cross, one holds the other. */
    private boolean contained(GripperModel.Link link, Rigid placement) {
        double[] linkPoint = placement.point(link.mesh().innerPoint(1e-3));
        if (part.mesh.contains(linkPoint)) {
            return true;
        }
        return link.mesh().contains(placement.inverse().point(part.innerPoint));
    }
}
