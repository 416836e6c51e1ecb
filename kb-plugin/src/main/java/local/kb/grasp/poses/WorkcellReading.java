package local.kb.grasp.poses;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.Deque;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.eclipse.rdf4j.model.vocabulary.RDFS;

import local.kb.grasp.robot.ArmModel;
import local.kb.grasp.vocab.GRASP;
import local.kb.grasp.vocab.SMEROBOTICS;
import local.kb.grasp.vocab.SWDL;

/**
 * Reads the workcell's arm from its kinematic chain (docs/design.md "Placement, physical facts and the arm"): the nodes below the
 * workcell with their poses in its frame, the table (the workcell's first link), the robot that
 * carries the gripper (else the workcell's first robot, which takes the gripper from its station
 * with a tool changer: then the gripper's own mounting is the tool transform), its six revolute
 * joints and the tool transform from its flange to the gripper's root.
 */
final class WorkcellReading {
    private static final String SUCCEEDING_LINK = SWDL.SUCCEEDING_LINK.stringValue();
    private static final String SUCCEEDING_JOINT = SWDL.SUCCEEDING_JOINT.stringValue();

    private WorkcellReading() {}

    /** The arm, or why there is none the planner can solve (then {@code arm} is null). */
    record Found(ArmModel arm, String why) {}

    static <N> Found arm(GraphReading<N> reading, N workcell, N gripper) {
        var graph = reading.graph;
        Map<String, Rigid> poseOf = new HashMap<>();
        Map<String, N> nodeOf = new HashMap<>();
        Map<String, String> parentOf = new HashMap<>();
        Deque<N> open = new ArrayDeque<>();
        String root = graph.iri(workcell);
        poseOf.put(root, Rigid.IDENTITY);
        nodeOf.put(root, workcell);
        open.add(workcell);
        List<String> robots = new ArrayList<>();
        while (!open.isEmpty()) {
            N n = open.poll();
            String iri = graph.iri(n);
            for (N next : successors(graph, n)) {
                String nextIri = graph.iri(next);
                if (nextIri == null || poseOf.containsKey(nextIri)) {
                    continue;
                }
                poseOf.put(nextIri, poseOf.get(iri).then(reading.transformation(next)));
                nodeOf.put(nextIri, next);
                parentOf.put(nextIri, iri);
                open.add(next);
                if (reading.hasType(next, SMEROBOTICS.ROBOT.stringValue())) {
                    robots.add(nextIri);
                }
            }
        }
        String gripperIri = graph.iri(gripper);
        if (robots.isEmpty()) {
            return new Found(null, "the workcell " + root + " has no robot");
        }
        robots.sort(Comparator.naturalOrder());
        String robot = robots.get(0);
        for (String r : robots) {
            if (isAbove(parentOf, r, gripperIri)) {
                robot = r;
                break;
            }
        }
        N tableNode = graph.object(workcell, SUCCEEDING_LINK);
        Rigid table = tableNode == null ? Rigid.IDENTITY : poseOf.get(graph.iri(tableNode));
        N robotNode = nodeOf.get(robot);
        String robotName = label(reading, robotNode, robot);
        Double reach = reading.number(robotNode, SMEROBOTICS.REACH.stringValue());
        // the six joints: from the robot down, each the one revolute joint after the link before it
        List<ArmModel.JointRow> joints = new ArrayList<>();
        N link = robotNode;
        while (true) {
            N joint = null;
            for (N j : graph.objects(link, SUCCEEDING_JOINT)) {
                if (reading.hasType(j, SWDL.REVOLUTE_JOINT.stringValue())) {
                    joint = j;
                    break;
                }
            }
            if (joint == null) {
                break;
            }
            N driven = graph.object(joint, SUCCEEDING_LINK);
            if (driven == null) {
                return new Found(null, "the revolute joint " + graph.iri(joint) + " drives no link");
            }
            double[] axis = reading.vector(graph.object(joint, SWDL.AXIS.stringValue()));
            Double lower = reading.number(joint, SWDL.LOWER_LIMIT.stringValue());
            Double upper = reading.number(joint, SWDL.UPPER_LIMIT.stringValue());
            Double value = reading.number(joint, SWDL.JOINT_VALUE.stringValue());
            String name = label(reading, joint, graph.iri(joint));
            if (axis == null || lower == null || upper == null) {
                return new Found(null, "the joint " + name + " lacks its axis or limits");
            }
            joints.add(new ArmModel.JointRow(graph.iri(joint), name, reading.transformation(joint).entries(), axis,
                    lower, upper, value == null ? 0 : value, reading.transformation(driven).entries()));
            link = driven;
        }
        String flange = graph.iri(link);
        Rigid tool;
        if (isAbove(parentOf, flange, gripperIri)) {
            tool = poseOf.get(flange).inverse().then(poseOf.get(gripperIri));
        } else {
            tool = reading.transformation(gripper);
        }
        try {
            return new Found(ArmModel.fromChain(robot, robotName, reach == null ? Double.NaN : reach, joints,
                    poseOf.get(robot).entries(), table.entries(), tool.entries()), null);
        } catch (IllegalArgumentException e) {
            return new Found(null, e.getMessage());
        }
    }

    /** The part's pick location: its own {@code grasp:pickLocation}, else the workcell's, else the table's origin. */
    static <N> Rigid pickLocation(GraphReading<N> reading, N object, N workcell) {
        var graph = reading.graph;
        if (graph.object(object, GRASP.PICK_LOCATION.stringValue()) != null) {
            return reading.transformation(object, GRASP.PICK_LOCATION.stringValue());
        }
        return reading.transformation(workcell, GRASP.PICK_LOCATION.stringValue());
    }

    private static <N> List<N> successors(local.kb.grasp.brep.GraphAccess<N> graph, N node) {
        List<N> out = new ArrayList<>(graph.objects(node, SUCCEEDING_LINK));
        out.addAll(graph.objects(node, SUCCEEDING_JOINT));
        out.removeIf(n -> !graph.isResource(n));
        out.sort(Comparator.comparing(n -> String.valueOf(graph.iri(n))));
        return out;
    }

    /** Whether {@code upper} lies on the chain's path from the workcell to {@code lower} (or is it). */
    private static boolean isAbove(Map<String, String> parentOf, String upper, String lower) {
        for (String n = lower; n != null; n = parentOf.get(n)) {
            if (n.equals(upper)) {
                return true;
            }
        }
        return false;
    }

    private static <N> String label(GraphReading<N> reading, N node, String fallback) {
        N label = reading.graph.object(node, RDFS.LABEL.stringValue());
        if (label != null && !reading.graph.isResource(label)) {
            String text = reading.graph.text(label);
            if (text != null && !text.isBlank()) {
                return text;
            }
        }
        return fallback.contains("#") ? fallback.substring(fallback.indexOf('#') + 1) : fallback;
    }
}
