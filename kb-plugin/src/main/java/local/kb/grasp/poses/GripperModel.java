package local.kb.grasp.poses;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.vocab.CAD;
import local.kb.grasp.vocab.GRASP;
import local.kb.grasp.vocab.SMEROBOTICS;
import local.kb.grasp.vocab.SWDL;

/**
 * A gripper as its ontology describes it: the links below its root frame (where its kinematic
 * chain starts) with their shapes, the prismatic joints that move the fingers, the approach
 * axis, and per capability the contact faces of each finger. Everything in the root frame.
 */
final class GripperModel {
    /** A link with a shape; {@code placement} maps its shape into the root frame at the joint's drawn value. */
    record Link(String iri, Rigid placement, TriangleMesh mesh, Joint joint) {
        /** The placement with the finger's joint at {@code value}. */
        Rigid at(double value) {
            return joint == null ? placement : placement.translated(Vec.scale(joint.axis(), value - joint.drawnValue()));
        }
    }

    /** A prismatic joint: {@code axis} (unit, root frame) is where growing values move the link. */
    record Joint(double[] axis, double drawnValue, double lower, double upper) {}

    /** The contact faces of one finger (or cup) for one capability, in the link's own frame. */
    record Pad(Link link, List<FaceGeometry> faces) {
        double[] triangles() {
            int n = 0;
            for (FaceGeometry f : faces) {
                n += f.triangleArray().length;
            }
            double[] all = new double[n];
            int at = 0;
            for (FaceGeometry f : faces) {
                System.arraycopy(f.triangleArray(), 0, all, at, f.triangleArray().length);
                at += f.triangleArray().length;
            }
            return all;
        }

        /** Area-weighted centroid of the contact faces' triangles (link frame). */
        double[] centroid() {
            double[] t = triangles();
            double area = 0;
            double[] c = new double[3];
            for (int i = 0; i < t.length; i += 9) {
                double[] a = Vec.at(t, i), b = Vec.at(t, i + 3), d = Vec.at(t, i + 6);
                double w = Vec.norm(Vec.cross(Vec.sub(b, a), Vec.sub(d, a))) / 2;
                area += w;
                for (int k = 0; k < 3; k++) {
                    c[k] += w * (a[k] + b[k] + d[k]) / 3;
                }
            }
            return Vec.scale(c, 1 / area);
        }

        double area() {
            double s = 0;
            for (FaceGeometry f : faces) {
                s += f.area();
            }
            return s;
        }
    }

    final String iri;
    final List<Link> links;
    final double[] approachAxis;
    /** Forces and limits: what the gripper holds, how close it may come. */
    final GraspLimits limits;
    /** capability IRI → its pads, one per face list, in the order the store lists them. */
    private final Map<String, List<Pad>> pads = new java.util.concurrent.ConcurrentHashMap<>();
    private final GraphReading<?> reading;

    private GripperModel(String iri, List<Link> links, double[] approachAxis, GraspLimits limits, GraphReading<?> reading) {
        this.iri = iri;
        this.links = links;
        this.approachAxis = approachAxis;
        this.limits = limits;
        this.reading = reading;
    }

    /** A gripper made of the given links (no capabilities): for checking placements alone. */
    static GripperModel of(String iri, List<Link> links, double[] approachAxis) {
        return new GripperModel(iri, List.copyOf(links), Vec.unit(approachAxis), GraspLimits.DEFAULTS, null);
    }

    static <N> GripperModel read(GraphReading<N> g, N gripper) {
        String iri = g.graph.iri(gripper);
        double[] axis = g.vector(g.graph.object(gripper, GRASP.APPROACH_AXIS.stringValue()));
        if (axis == null) {
            throw new PlanningException("gripper " + iri + " has no grasp:approachAxis");
        }
        List<Link> links = new ArrayList<>();
        List<Double> holdingForces = new ArrayList<>();
        collect(g, gripper, Rigid.IDENTITY, links, holdingForces, 0);
        if (links.isEmpty()) {
            throw new PlanningException("gripper " + iri + " has no link with a shape");
        }
        // in IRI order: every engine lists the chain in its own order, the plan must not depend on it
        links.sort(java.util.Comparator.comparing(Link::iri));
        return new GripperModel(iri, links, Vec.unit(axis), limits(g, gripper, holdingForces), g);
    }

    /** The gripper's forces and limits; of several cups the weakest holds. */
    private static <N> GraspLimits limits(GraphReading<N> g, N gripper, List<Double> holdingForces) {
        Double holding = holdingForces.stream().min(Double::compare).orElse(null);
        return new GraspLimits(
                GraspLimits.or(g.number(gripper, SMEROBOTICS.GRIP_FORCE.stringValue()), Double.NaN),
                GraspLimits.or(g.number(gripper, SMEROBOTICS.FRICTION_COEFFICIENT.stringValue()), GraspLimits.DEFAULT_FRICTION),
                GraspLimits.or(holding, Double.NaN),
                GraspLimits.or(g.number(gripper, GRASP.MINIMUM_CONTACT_AREA.stringValue()), GraspLimits.DEFAULT_MIN_CONTACT_AREA),
                GraspLimits.or(g.number(gripper, GRASP.MINIMUM_CONTACT_LENGTH.stringValue()), GraspLimits.DEFAULT_MIN_CONTACT_LENGTH),
                GraspLimits.or(g.number(gripper, GRASP.TABLE_CLEARANCE.stringValue()), GraspLimits.DEFAULT_TABLE_CLEARANCE),
                GraspLimits.or(g.number(gripper, GRASP.MINIMUM_APPROACH_CLEARANCE.stringValue()), GraspLimits.DEFAULT_MIN_APPROACH_CLEARANCE),
                GraspLimits.or(g.number(gripper, GRASP.SAFETY_FACTOR.stringValue()), GraspLimits.DEFAULT_SAFETY_FACTOR));
    }

    private static <N> void collect(GraphReading<N> g, N parent, Rigid parentPlacement, List<Link> links,
            List<Double> holdingForces, int depth) {
        if (depth > 16) {
            throw new PlanningException("the kinematic chain below " + parent + " is deeper than 16");
        }
        for (String p : new String[] {SWDL.SUCCEEDING_LINK.stringValue(), SWDL.SUCCEEDING_JOINT.stringValue()}) {
            for (N child : g.graph.objects(parent, p)) {
                Rigid placement = parentPlacement.then(g.transformation(child));
                List<N> faces = g.shapeFaces(child);
                if (!faces.isEmpty()) {
                    N jointNode = g.graph.object(child, SWDL.DRIVEN_BY.stringValue());
                    Joint joint = jointNode == null ? null : joint(g, jointNode, parentPlacement);
                    links.add(new Link(g.graph.iri(child), placement, new TriangleMesh(g.triangles(faces)), joint));
                    Double holding = g.number(child, SMEROBOTICS.HOLDING_FORCE.stringValue());
                    if (holding != null) {
                        holdingForces.add(holding);
                    }
                }
                collect(g, child, placement, links, holdingForces, depth + 1);
            }
        }
    }

    private static <N> Joint joint(GraphReading<N> g, N joint, Rigid parentPlacement) {
        double[] axis = g.vector(g.graph.object(joint, SWDL.AXIS.stringValue()));
        Double value = g.number(joint, SWDL.JOINT_VALUE.stringValue());
        Double lower = g.number(joint, SWDL.LOWER_LIMIT.stringValue());
        Double upper = g.number(joint, SWDL.UPPER_LIMIT.stringValue());
        if (axis == null || value == null || lower == null || upper == null) {
            throw new PlanningException("joint " + joint + " needs swdl:axis, swdl:jointValue, swdl:lowerLimit, swdl:upperLimit");
        }
        return new Joint(Vec.unit(parentPlacement.direction(axis)), value, lower, upper);
    }

    /** The pads of a capability: per face list its finger (a link of this gripper) and faces. */
    @SuppressWarnings("unchecked")
    <N> List<Pad> pads(N capability) {
        GraphReading<N> g = (GraphReading<N>) reading;
        String key = g.graph.iri(capability);
        List<Pad> known = pads.get(key);
        if (known != null) {
            return known;
        }
        List<Pad> result = new ArrayList<>();
        for (N list : g.graph.objects(capability, CAD.CONTAINS.stringValue())) {
            Link link = null;
            for (N owner : g.graph.objects(list, CAD.CONTAINED_BY.stringValue())) {
                link = link(g.graph.iri(owner));
                if (link != null) {
                    break;
                }
            }
            if (link == null) {
                continue; // not a face list of one of this gripper's links
            }
            List<FaceGeometry> faces = new ArrayList<>();
            for (N face : g.graph.objects(list, CAD.CONTAINS.stringValue())) {
                faces.add(g.face(face));
            }
            if (!faces.isEmpty()) {
                result.add(new Pad(link, faces));
            }
        }
        result.sort(java.util.Comparator.comparing(p -> p.link().iri()));
        pads.put(key, result);
        return result;
    }

    Link link(String linkIri) {
        for (Link l : links) {
            if (l.iri().equals(linkIri)) {
                return l;
            }
        }
        return null;
    }
}
