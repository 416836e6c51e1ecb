package local.kb.grasp.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.stream.Stream;

import org.apache.commons.math3.geometry.euclidean.threed.Rotation;
import org.apache.commons.math3.geometry.euclidean.threed.RotationConvention;
import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.sail.memory.MemoryStore;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.yaml.snakeyaml.Yaml;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import local.kb.grasp.annotation.Annotator;
import local.kb.grasp.planning.GraspPlanner;
import local.kb.grasp.sparql.SparqlFiles;

/**
 * The export of grasps for robot programs (docs/robot-export.md) on a real RDF4J repository with every
 * ontology file, the demo cube annotated and planned with the Schunk gripper and the suction
 * gripper. Expectations come from the store through the product's own queries (grasps.rq,
 * configurations.rq, score-terms.rq) and from the message definitions of ROS 2 (the field names
 * below are typed from moveit_msgs/msg/Grasp.msg, GripperTranslation.msg, trajectory_msgs and
 * geometry_msgs), never from the exporter; the YAML is parsed with SnakeYAML's own loader, the
 * JSON with Jackson's reader.
 */
class GraspExportTest {
    static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    static final String SMEROBOTICS = "http://kb.local/rest/kb/smerobotics.owl#";
    static final String CUBE = GRASP + "CubeBlock";
    static final String CYLINDER = GRASP + "CylinderBasic";
    static final String SCHUNK = SMEROBOTICS + "SchunkWSG50-110Gearbox";
    static final String VACUUM = SMEROBOTICS + "VacuumGripperSC30";
    static final String PAIR = "(<" + CUBE + "> <" + SCHUNK + ">)";

    // ---- the ROS 2 message definitions, field by field
    /** moveit_msgs/msg/Grasp. */
    static final List<String> GRASP_FIELDS = List.of("id", "pre_grasp_posture", "grasp_posture", "grasp_pose", "grasp_quality",
            "pre_grasp_approach", "post_grasp_retreat", "post_place_retreat", "max_contact_force", "allowed_touch_objects");
    /** trajectory_msgs/msg/JointTrajectory. */
    static final Set<String> JOINT_TRAJECTORY = Set.of("header", "joint_names", "points");
    /** trajectory_msgs/msg/JointTrajectoryPoint. */
    static final Set<String> JOINT_TRAJECTORY_POINT = Set.of("positions", "velocities", "accelerations", "effort", "time_from_start");
    /** std_msgs/msg/Header (ROS 2: no seq). */
    static final Set<String> HEADER = Set.of("stamp", "frame_id");
    /** builtin_interfaces/msg/Time and Duration. */
    static final Set<String> TIME = Set.of("sec", "nanosec");
    /** geometry_msgs/msg/PoseStamped, Pose, Point, Quaternion. */
    static final Set<String> POSE_STAMPED = Set.of("header", "pose");
    static final Set<String> POSE = Set.of("position", "orientation");
    static final Set<String> POINT = Set.of("x", "y", "z");
    static final Set<String> QUATERNION = Set.of("x", "y", "z", "w");
    /** moveit_msgs/msg/GripperTranslation, geometry_msgs/msg/Vector3Stamped, Vector3. */
    static final Set<String> GRIPPER_TRANSLATION = Set.of("direction", "desired_distance", "min_distance");
    static final Set<String> VECTOR3_STAMPED = Set.of("header", "vector");

    /** The UR5e's joints as ROS names them (ur_description), in the chain's order. */
    static final List<String> UR_JOINTS = List.of("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
            "wrist_1_joint", "wrist_2_joint", "wrist_3_joint");
    /** schunk-wsg50-110.ttl: smerobotics:gripForce 80 N; the jaws' joints' labels, left finger first. */
    static final double SCHUNK_GRIP_FORCE = 80;
    static final List<String> SCHUNK_JAWS = List.of("Schunk WSG 50-110 left jaw", "Schunk WSG 50-110 right jaw");

    static final ObjectMapper JSON = new ObjectMapper();
    static final SparqlFiles FILES = SparqlFiles.ofProject();
    static SailRepository repository;
    static RepositoryConnection connection;

    @BeforeAll
    static void planTheCube() {
        repository = new SailRepository(new MemoryStore());
        repository.init();
        connection = repository.getConnection();
        connection.begin();
        try (Stream<Path> walk = Files.walk(FILES.root().resolveSibling("ontologies"))) {
            for (Path file : walk.filter(p -> p.toString().endsWith(".ttl")).sorted().toList()) {
                connection.add(file.toFile(), RDFFormat.TURTLE);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        connection.commit();
        new Annotator(connection, FILES).annotateAll();
        GraspPlanner planner = new GraspPlanner(connection, FILES);
        planner.planPoses(CUBE, SCHUNK);
        planner.planPoses(CUBE, VACUUM);
    }

    @AfterAll
    static void close() {
        connection.close();
        repository.shutDown();
    }

    static GraspExport exporter() {
        return new GraspExport(connection, FILES, 0);
    }

    static JsonNode exportJson(String object, String gripper) throws IOException {
        ExportDocument d = exporter().export(object, gripper, ExportFormat.JSON, null, Instant.parse("2030-01-02T03:04:05Z"));
        assertEquals("application/json", d.mediaType());
        return JSON.readTree(d.body());
    }

    static List<BindingSet> select(String query) {
        return QueryResults.asList(connection.prepareTupleQuery(query).evaluate());
    }

    static List<BindingSet> grasps() {
        return select(SparqlFiles.appendValues(FILES.read("planning/grasps.rq"), "(?object ?gripper)", List.of(PAIR)));
    }

    static double d(BindingSet b, String name) {
        return ((Literal) b.getValue(name)).doubleValue();
    }

    /** A row-major 3×3 rotation and a translation from a grasps.rq row ({@code a} or {@code w}). */
    static double[][] rotation(BindingSet b, String prefix) {
        double[][] r = new double[3][3];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) r[i][j] = d(b, prefix + (i + 1) + (j + 1));
        }
        return r;
    }

    static double[] translation(BindingSet b, String prefix) {
        return new double[] {d(b, prefix + "14"), d(b, prefix + "24"), d(b, prefix + "34")};
    }

    static void assertFields(Set<String> expected, JsonNode node, String where) {
        assertTrue(node.isObject(), where + " is an object");
        Set<String> actual = new LinkedHashSet<>();
        node.fieldNames().forEachRemaining(actual::add);
        assertEquals(new java.util.TreeSet<>(expected), new java.util.TreeSet<>(actual), where);
    }

    static void assertHeader(JsonNode header, String frameId, String where) {
        assertFields(HEADER, header, where + ".header");
        assertFields(TIME, header.get("stamp"), where + ".header.stamp");
        assertEquals(0, header.get("stamp").get("sec").asInt());
        assertEquals(0, header.get("stamp").get("nanosec").asInt());
        assertTrue(header.get("frame_id").isTextual());
        if (frameId != null) assertEquals(frameId, header.get("frame_id").asText(), where + ".header.frame_id");
    }

    static void assertPoseStamped(JsonNode p, String frameId, String where) {
        assertFields(POSE_STAMPED, p, where);
        assertHeader(p.get("header"), frameId, where);
        assertFields(POSE, p.get("pose"), where + ".pose");
        assertFields(POINT, p.get("pose").get("position"), where + ".pose.position");
        assertFields(QUATERNION, p.get("pose").get("orientation"), where + ".pose.orientation");
    }

    static void assertGripperTranslation(JsonNode t, String frameId, String where) {
        assertFields(GRIPPER_TRANSLATION, t, where);
        assertFields(VECTOR3_STAMPED, t.get("direction"), where + ".direction");
        assertHeader(t.get("direction").get("header"), frameId, where + ".direction");
        assertFields(POINT, t.get("direction").get("vector"), where + ".direction.vector");
        assertTrue(t.get("desired_distance").isNumber() && t.get("min_distance").isNumber(), where);
    }

    /** A posture's trajectory: one point with the given positions, or no point when {@code positions} is null. */
    static void assertPosture(JsonNode t, List<String> joints, double[] positions, String where) {
        assertFields(JOINT_TRAJECTORY, t, where);
        assertHeader(t.get("header"), null, where);
        List<String> names = new ArrayList<>();
        t.get("joint_names").forEach(n -> names.add(n.asText()));
        assertEquals(joints, names, where + ".joint_names");
        if (positions == null) {
            assertEquals(0, t.get("points").size(), where + ": no point");
            return;
        }
        assertEquals(1, t.get("points").size(), where + ": one point");
        JsonNode point = t.get("points").get(0);
        assertFields(JOINT_TRAJECTORY_POINT, point, where + ".points[0]");
        assertFields(TIME, point.get("time_from_start"), where + ".points[0].time_from_start");
        for (String empty : List.of("velocities", "accelerations", "effort")) {
            assertTrue(point.get(empty).isArray() && point.get(empty).isEmpty(), where + "." + empty + " empty");
        }
        assertEquals(positions.length, point.get("positions").size());
        for (int i = 0; i < positions.length; i++) {
            assertEquals(positions[i], point.get("positions").get(i).asDouble(), 1e-12, where + ".positions[" + i + "]");
        }
    }

    /** A quaternion's rotation, built from its axis and angle by commons-math3 (as a vector operator). */
    static Rotation rotationOf(JsonNode q) {
        double x = q.get("x").asDouble(), y = q.get("y").asDouble(), z = q.get("z").asDouble(), w = q.get("w").asDouble();
        double sinHalf = Math.sqrt(x * x + y * y + z * z);
        if (sinHalf < 1e-12) return Rotation.IDENTITY;
        double angle = 2 * Math.atan2(sinHalf, w);
        return new Rotation(new Vector3D(x / sinHalf, y / sinHalf, z / sinHalf), angle, RotationConvention.VECTOR_OPERATOR);
    }

    /** The quaternion's rotation against a stored 3×3 rotation: each image of a unit axis is a column. */
    static void assertRotation(double[][] stored, JsonNode q, String where) {
        double norm = Math.sqrt(Math.pow(q.get("x").asDouble(), 2) + Math.pow(q.get("y").asDouble(), 2)
                + Math.pow(q.get("z").asDouble(), 2) + Math.pow(q.get("w").asDouble(), 2));
        assertEquals(1, norm, 1e-9, where + ": a unit quaternion");
        Rotation r = rotationOf(q);
        Vector3D[] axes = {Vector3D.PLUS_I, Vector3D.PLUS_J, Vector3D.PLUS_K};
        for (int j = 0; j < 3; j++) {
            Vector3D image = r.applyTo(axes[j]);
            assertEquals(stored[0][j], image.getX(), 1e-9, where + " column " + j);
            assertEquals(stored[1][j], image.getY(), 1e-9, where + " column " + j);
            assertEquals(stored[2][j], image.getZ(), 1e-9, where + " column " + j);
        }
    }

    static double[] vector(JsonNode v) {
        return new double[] {v.get("x").asDouble(), v.get("y").asDouble(), v.get("z").asDouble()};
    }

    /** R · v with the test's own loops. */
    static double[] times(double[][] r, double[] v) {
        double[] out = new double[3];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) out[i] += r[i][j] * v[j];
        }
        return out;
    }

    static double[][] transposed(double[][] r) {
        double[][] t = new double[3][3];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) t[i][j] = r[j][i];
        }
        return t;
    }

    static void assertVector(double[] expected, JsonNode actual, double tolerance, String where) {
        double[] a = vector(actual);
        for (int i = 0; i < 3; i++) assertEquals(expected[i], a[i], tolerance, where + " [" + i + "]");
    }

    /** configurations.rq: pose → stage → joint values in the chain's order. */
    static Map<String, Map<String, double[]>> configurations() {
        Map<String, Map<String, double[]>> out = new LinkedHashMap<>();
        for (BindingSet b : select(SparqlFiles.appendValues(FILES.read("planning/configurations.rq"), "(?object ?gripper)", List.of(PAIR)))) {
            double[] q = out.computeIfAbsent(b.getValue("pose").stringValue(), k -> new LinkedHashMap<>())
                    .computeIfAbsent(b.getValue("stage").stringValue(), k -> new double[6]);
            q[((Literal) b.getValue("jointIndex")).intValue() - 1] = d(b, "radians");
        }
        return out;
    }

    static void assertValues(double[] expected, JsonNode actual, String where) {
        assertEquals(expected.length, actual.size(), where);
        for (int i = 0; i < expected.length; i++) assertEquals(expected[i], actual.get(i).asDouble(), 0, where + "[" + i + "]");
    }

    // ------------------------------------------------------------------ the grasps

    @Test
    void everyGraspCarriesEveryFieldOfTheMessagesInTheStoresOrder() throws IOException {
        JsonNode doc = exportJson(CUBE, SCHUNK);
        for (String key : List.of("schema", "message_type", "exported_at", "units", "frames", "part", "gripper", "workcell", "arm", "grasps")) {
            assertTrue(doc.has(key), "top level has " + key);
        }
        assertEquals("moveit_msgs/msg/Grasp", doc.get("message_type").asText());
        assertEquals("2030-01-02T03:04:05Z", doc.get("exported_at").asText());
        assertEquals("m", doc.get("units").get("length").asText());
        assertEquals("DemoWorkcell", doc.get("frames").get("frame_id").asText());
        assertEquals("http://kb.local/rest/kb/workcell.owl#DemoWorkcell", doc.get("frames").get("iris").get("DemoWorkcell").asText());
        assertEquals(CUBE, doc.get("part").get("iri").asText());
        assertEquals(SCHUNK, doc.get("gripper").get("iri").asText());
        assertEquals("http://kb.local/rest/kb/workcell.owl#UR5e", doc.get("arm").get("iri").asText());
        List<String> armJoints = new ArrayList<>();
        doc.get("arm").get("joint_names").forEach(n -> armJoints.add(n.asText()));
        assertEquals(UR_JOINTS, armJoints);
        assertFalse(doc.has("note"), "a note only when there is no grasp");

        List<String> expectedOrder = new ArrayList<>(new LinkedHashSet<>(grasps().stream().map(b -> b.getValue("pose").stringValue()).toList()));
        JsonNode list = doc.get("grasps");
        assertEquals(expectedOrder.size(), list.size());
        assertEquals(expectedOrder.size(), doc.get("grasp_count").asInt());
        for (int i = 0; i < list.size(); i++) {
            JsonNode g = list.get(i);
            String where = "grasps[" + i + "]";
            List<String> keys = new ArrayList<>();
            g.fieldNames().forEachRemaining(keys::add);
            List<String> expectedKeys = new ArrayList<>(GRASP_FIELDS);
            expectedKeys.add("provenance");
            assertEquals(expectedKeys, keys, where + ": Grasp.msg's fields in its order, then provenance");
            assertEquals(expectedOrder.get(i), g.get("provenance").get("pose").asText(), where + " in grasps.rq's order");
            assertTrue(g.get("id").isTextual() && !g.get("id").asText().isEmpty());
            assertTrue(expectedOrder.get(i).endsWith("#" + g.get("id").asText()), "id: the pose's local name");
            assertPoseStamped(g.get("grasp_pose"), "DemoWorkcell", where + ".grasp_pose");
            assertGripperTranslation(g.get("pre_grasp_approach"), "DemoWorkcell", where + ".pre_grasp_approach");
            assertGripperTranslation(g.get("post_grasp_retreat"), "DemoWorkcell", where + ".post_grasp_retreat");
            assertGripperTranslation(g.get("post_place_retreat"), "", where + ".post_place_retreat");
            assertTrue(g.get("grasp_quality").isNumber());
            assertEquals(SCHUNK_GRIP_FORCE, g.get("max_contact_force").asDouble(), 0);
            assertTrue(g.get("allowed_touch_objects").isArray() && g.get("allowed_touch_objects").isEmpty());
            assertPoseStamped(g.get("provenance").get("in_part_frame").get("grasp_pose"), "CubeBlock", where + " in the part's frame");
        }
    }

    @Test
    void posesAreTheStoredOnesInMetresWithUnitQuaternions() throws IOException {
        JsonNode doc = exportJson(CUBE, SCHUNK);
        Map<String, BindingSet> rows = new LinkedHashMap<>();
        grasps().forEach(b -> rows.putIfAbsent(b.getValue("pose").stringValue(), b));
        Map<String, Map<String, double[]>> configurations = configurations();
        Map<String, Map<String, Double>> terms = new LinkedHashMap<>();
        for (BindingSet b : select(SparqlFiles.appendValues(FILES.read("planning/score-terms.rq"), "?pose",
                rows.keySet().stream().map(SparqlFiles::iri).toList()))) {
            terms.computeIfAbsent(b.getValue("pose").stringValue(), k -> new TreeMap<>()).put(b.getValue("term").stringValue(), d(b, "value"));
        }
        for (JsonNode g : doc.get("grasps")) {
            String pose = g.get("provenance").get("pose").asText();
            BindingSet b = rows.get(pose);
            assertNotNull(b, pose);
            // the workcell pose: metres, and the quaternion's rotation is the stored one
            JsonNode p = g.get("grasp_pose").get("pose");
            double[] w = translation(b, "w");
            assertEquals(w[0] / 1000, p.get("position").get("x").asDouble(), 1e-12);
            assertEquals(w[1] / 1000, p.get("position").get("y").asDouble(), 1e-12);
            assertEquals(w[2] / 1000, p.get("position").get("z").asDouble(), 1e-12);
            assertRotation(rotation(b, "w"), p.get("orientation"), pose + " in the workcell");
            // the part's frame
            JsonNode inPart = g.get("provenance").get("in_part_frame");
            double[] a = translation(b, "a");
            JsonNode pp = inPart.get("grasp_pose").get("pose");
            assertEquals(a[0] / 1000, pp.get("position").get("x").asDouble(), 1e-12);
            assertEquals(a[1] / 1000, pp.get("position").get("y").asDouble(), 1e-12);
            assertEquals(a[2] / 1000, pp.get("position").get("z").asDouble(), 1e-12);
            assertRotation(rotation(b, "a"), pp.get("orientation"), pose + " in the part");
            // approach and retreat: stored in the part's frame, exported in the workcell's (R_w · R_aᵀ)
            double[] approach = {d(b, "approachX"), d(b, "approachY"), d(b, "approachZ")};
            double[][] rw = rotation(b, "w"), raT = transposed(rotation(b, "a"));
            double[] approachInWorkcell = times(rw, times(raT, approach));
            assertVector(approachInWorkcell, g.get("pre_grasp_approach").get("direction").get("vector"), 1e-12, pose + " approach");
            assertVector(approach, inPart.get("approach_direction").get("vector"), 0, pose + " approach in the part");
            assertEquals(d(b, "approachDistance") / 1000, g.get("pre_grasp_approach").get("desired_distance").asDouble(), 1e-15);
            assertEquals(d(b, "approachDistance") / 2000, g.get("pre_grasp_approach").get("min_distance").asDouble(), 1e-15);
            // the lift: the table's +z, which is the workcell's (workcell.ttl: the table is not turned), 100 mm
            assertVector(new double[] {0, 0, 1}, g.get("post_grasp_retreat").get("direction").get("vector"), 1e-9, pose + " retreat");
            assertEquals(0.1, g.get("post_grasp_retreat").get("desired_distance").asDouble(), 1e-12);
            assertEquals(0.05, g.get("post_grasp_retreat").get("min_distance").asDouble(), 1e-12);
            // postures: each of the two fingers at half the jaw opening, m
            double pre = d(b, "preGraspJawOpening") / 2000, at = d(b, "jawOpening") / 2000;
            assertPosture(g.get("pre_grasp_posture"), SCHUNK_JAWS, new double[] {pre, pre}, pose + " pre_grasp_posture");
            assertPosture(g.get("grasp_posture"), SCHUNK_JAWS, new double[] {at, at}, pose + " grasp_posture");
            assertEquals(d(b, "poseScore"), g.get("grasp_quality").asDouble(), 0);
            // provenance: what the messages do not carry
            JsonNode prov = g.get("provenance");
            assertEquals(b.getValue("condition").stringValue(), prov.get("condition").get("iri").asText());
            assertEquals(GRASP + "TwoParallelPlanarFacesOutwards", prov.get("condition").get("class").asText());
            assertEquals(2, prov.get("condition").get("faces").size(), "a pair of faces");
            assertEquals(b.getValue("capability").stringValue(), prov.get("capability").get("iri").asText());
            assertEquals("Planar parallel from outside", prov.get("capability").get("title").asText());
            assertEquals(b.getValue("mode").stringValue(), prov.get("mode").asText());
            assertEquals(((Literal) b.getValue("modeRank")).intValue(), prov.get("mode_rank").asInt());
            assertEquals(((Literal) b.getValue("poseRank")).intValue(), prov.get("pose_rank").asInt());
            assertEquals(b.getValue("placement").stringValue(), prov.get("placement").get("iri").asText());
            assertTrue(prov.get("reachable").asBoolean());
            JsonNode arm = prov.get("arm_configurations");
            List<String> names = new ArrayList<>();
            arm.get("joint_names").forEach(n -> names.add(n.asText()));
            assertEquals(UR_JOINTS, names);
            assertValues(configurations.get(pose).get("grasp"), arm.get("grasp"), pose + " grasp");
            assertValues(configurations.get(pose).get("preGrasp"), arm.get("pre_grasp"), pose + " pre-grasp");
            assertValues(configurations.get(pose).get("lift"), arm.get("lift"), pose + " lift");
            for (int i = 0; i < 6; i++) assertEquals(d(b, "q" + (i + 1)), arm.get("grasp").get(i).asDouble(), 0, "grasps.rq's ?q" + (i + 1));
            Map<String, Double> exportedTerms = new TreeMap<>();
            prov.get("score_terms").fields().forEachRemaining(e -> exportedTerms.put(e.getKey(), e.getValue().asDouble()));
            assertEquals(terms.get(pose), exportedTerms, pose + " score terms");
        }
    }

    @Test
    void theYamlIsTheSameTreeAsTheJson() throws IOException {
        Instant at = Instant.parse("2030-01-02T03:04:05Z");
        ExportDocument yaml = exporter().export(CUBE, SCHUNK, ExportFormat.YAML, null, at);
        ExportDocument json = exporter().export(CUBE, SCHUNK, ExportFormat.JSON, null, at);
        assertEquals("application/yaml", yaml.mediaType());
        assertEquals("CubeBlock-SchunkWSG50-110Gearbox-grasps.yaml", yaml.fileName());
        assertEquals("CubeBlock-SchunkWSG50-110Gearbox-grasps.json", json.fileName());
        String text = new String(yaml.body(), StandardCharsets.UTF_8);
        Object fromYaml = new Yaml().load(text);
        Object fromJson = JSON.readValue(json.body(), Object.class);
        assertSameTree(fromJson, fromYaml, "$");
        // block style, strings quoted: an id never turns into something else
        assertTrue(text.contains("\ngrasps:\n- id: \""), "block style with quoted strings");
        Map<?, ?> doc = (Map<?, ?>) fromYaml;
        assertFalse(((List<?>) doc.get("grasps")).isEmpty());
    }

    /** Equal trees: maps with the same keys in the same order, lists, strings, booleans, nulls, numbers of equal value. */
    static void assertSameTree(Object expected, Object actual, String path) {
        if (expected instanceof Map<?, ?> e) {
            assertInstanceOf(Map.class, actual, path);
            Map<?, ?> a = (Map<?, ?>) actual;
            assertEquals(new ArrayList<>(e.keySet()), new ArrayList<>(a.keySet()), path);
            e.forEach((k, v) -> assertSameTree(v, a.get(k), path + "." + k));
        } else if (expected instanceof List<?> e) {
            assertInstanceOf(List.class, actual, path);
            List<?> a = (List<?>) actual;
            assertEquals(e.size(), a.size(), path);
            Iterator<?> i = a.iterator();
            int n = 0;
            for (Object v : e) assertSameTree(v, i.next(), path + "[" + n++ + "]");
        } else if (expected instanceof Number e) {
            assertInstanceOf(Number.class, actual, path);
            assertEquals(e.doubleValue(), ((Number) actual).doubleValue(), 0, path);
        } else if (expected == null) {
            assertNull(actual, path);
        } else {
            assertEquals(expected, actual, path);
        }
    }

    @Test
    void theSavedGraspComesFirst() throws IOException {
        List<String> poses = new ArrayList<>(new LinkedHashSet<>(grasps().stream().map(b -> b.getValue("pose").stringValue()).toList()));
        String chosen = poses.get(poses.size() - 1);
        connection.prepareUpdate(SparqlFiles.fillValues(FILES.read("planning/save-grasp.ru"), "(?object ?gripper ?pose)",
                List.of("(<" + CUBE + "> <" + SCHUNK + "> <" + chosen + ">)"))).execute();
        try {
            JsonNode doc = exportJson(CUBE, SCHUNK);
            JsonNode first = doc.get("grasps").get(0);
            assertEquals(chosen, first.get("provenance").get("pose").asText());
            assertTrue(first.get("provenance").get("selected").asBoolean());
            assertEquals(poses.size(), doc.get("grasps").size(), "every grasp still there, once");
            for (int i = 1; i < doc.get("grasps").size(); i++) {
                assertFalse(doc.get("grasps").get(i).get("provenance").get("selected").asBoolean());
            }
            JsonNode task = JSON.readTree(exporter().export(CUBE, SCHUNK, ExportFormat.TASK, null, Instant.now()).body());
            assertEquals(chosen, task.get("grasp").get("pose").asText());
            assertEquals("the operator's saved grasp", task.get("grasp").get("chosen").asText());
        } finally {
            connection.prepareUpdate(SparqlFiles.fillValues(FILES.read("planning/clear-grasp.ru"), "(?object ?gripper)",
                    List.of(PAIR))).execute();
        }
    }

    // ------------------------------------------------------------------ the pick task

    @Test
    void thePickTasksStagesRunInOrderWithTheStoredConfigurations() throws IOException {
        ExportDocument d = exporter().export(CUBE, SCHUNK, ExportFormat.TASK, null, Instant.now());
        assertEquals("application/json", d.mediaType());
        assertEquals("CubeBlock-SchunkWSG50-110Gearbox-pick-task.json", d.fileName());
        JsonNode task = JSON.readTree(d.body());
        BindingSet best = grasps().get(0);
        String pose = best.getValue("pose").stringValue();
        assertEquals(pose, task.get("grasp").get("pose").asText());
        assertEquals("the best-ranked executable grasp", task.get("grasp").get("chosen").asText());
        JsonNode stages = task.get("stages");
        List<String> names = new ArrayList<>();
        stages.forEach(s -> names.add(s.get("name").asText()));
        assertEquals(List.of("open", "move_to_pre_grasp", "approach", "close", "lift", "retreat"), names);
        for (int i = 0; i < stages.size(); i++) assertEquals(i + 1, stages.get(i).get("index").asInt());
        Map<String, double[]> q = configurations().get(pose);

        JsonNode open = stages.get(0);
        assertEquals("gripper", open.get("motion").asText());
        double pre = d(best, "preGraspJawOpening") / 2000;
        assertValues(new double[] {pre, pre}, open.get("target").get("positions"), "open");
        assertEquals(d(best, "preGraspJawOpening") / 1000, open.get("target").get("jaw_opening").asDouble(), 1e-15);

        JsonNode move = stages.get(1);
        assertEquals("joint", move.get("motion").asText());
        assertValues(q.get("preGrasp"), move.get("target").get("positions"), "move to pre-grasp");
        List<String> joints = new ArrayList<>();
        move.get("target").get("joint_names").forEach(n -> joints.add(n.asText()));
        assertEquals(UR_JOINTS, joints);

        // the approach, in the workcell's frame: the grasp position minus approach × distance is where it starts
        double[] approach = times(rotation(best, "w"), times(transposed(rotation(best, "a")),
                new double[] {d(best, "approachX"), d(best, "approachY"), d(best, "approachZ")}));
        double[] grasp = translation(best, "w");
        double distance = d(best, "approachDistance");
        JsonNode prePosition = move.get("target").get("pose").get("pose").get("position");
        for (int i = 0; i < 3; i++) {
            assertEquals((grasp[i] - approach[i] * distance) / 1000, vector(prePosition)[i], 1e-12, "pre-grasp position " + i);
        }
        JsonNode approachStage = stages.get(2);
        assertEquals("cartesian", approachStage.get("motion").asText());
        assertVector(approach, approachStage.get("direction").get("vector"), 1e-12, "approach direction");
        assertEquals("DemoWorkcell", approachStage.get("direction").get("header").get("frame_id").asText());
        assertEquals(distance / 1000, approachStage.get("distance").asDouble(), 1e-15);
        assertValues(q.get("grasp"), approachStage.get("target").get("positions"), "approach ends at the grasp");
        assertVector(new double[] {grasp[0] / 1000, grasp[1] / 1000, grasp[2] / 1000},
                approachStage.get("target").get("pose").get("pose").get("position"), 1e-12, "grasp position");

        JsonNode close = stages.get(3);
        double at = d(best, "jawOpening") / 2000;
        assertValues(new double[] {at, at}, close.get("target").get("positions"), "close");
        assertEquals(SCHUNK_GRIP_FORCE, close.get("target").get("max_contact_force").asDouble(), 0);

        JsonNode lift = stages.get(4);
        assertEquals("cartesian", lift.get("motion").asText());
        assertVector(new double[] {0, 0, 1}, lift.get("direction").get("vector"), 1e-9, "lift: up");
        assertEquals(0.1, lift.get("distance").asDouble(), 1e-12);
        assertValues(q.get("lift"), lift.get("target").get("positions"), "lift configuration");
        assertVector(new double[] {grasp[0] / 1000, grasp[1] / 1000, grasp[2] / 1000 + 0.1},
                lift.get("target").get("pose").get("pose").get("position"), 1e-12, "lifted position");

        JsonNode retreat = stages.get(5);
        assertVector(new double[] {-approach[0], -approach[1], -approach[2]}, retreat.get("direction").get("vector"), 1e-12, "retreat: back out");
        assertEquals(distance / 1000, retreat.get("distance").asDouble(), 1e-15);
    }

    @Test
    void aPickTaskForAGivenPoseAndForOneThatIsNone() throws IOException {
        List<BindingSet> rows = grasps();
        String third = rows.get(2).getValue("pose").stringValue();
        JsonNode task = JSON.readTree(exporter().export(CUBE, SCHUNK, ExportFormat.TASK, third, Instant.now()).body());
        assertEquals(third, task.get("grasp").get("pose").asText());
        assertEquals("asked for", task.get("grasp").get("chosen").asText());
        assertValues(configurations().get(third).get("grasp"), task.get("stages").get(2).get("target").get("positions"), "its grasp configuration");
        assertThrows(UnknownSubjectException.class,
                () -> exporter().export(CUBE, SCHUNK, ExportFormat.TASK, GRASP + "NoSuchPose", Instant.now()));
    }

    // ------------------------------------------------------------------ other pairs

    @Test
    void aSuctionGripperHasNoFingerPostureAndNoForce() throws IOException {
        JsonNode doc = exportJson(CUBE, VACUUM);
        assertTrue(doc.get("grasps").size() > 0, "the cube's top face: the suction gripper's executable grasps");
        assertEquals(0, doc.get("gripper").get("finger_joint_names").size());
        for (JsonNode g : doc.get("grasps")) {
            assertPosture(g.get("pre_grasp_posture"), List.of(), null, "suction pre_grasp_posture");
            assertPosture(g.get("grasp_posture"), List.of(), null, "suction grasp_posture");
            assertEquals(0, g.get("max_contact_force").asDouble(), 0, "vacuum-sc30.ttl states no grip force");
            assertEquals(GRASP + "PlanarFaceOutwards", g.get("provenance").get("condition").get("class").asText());
            assertPoseStamped(g.get("grasp_pose"), "DemoWorkcell", "suction grasp_pose");
        }
    }

    @Test
    void aPairNotPlannedHasNoGraspsAndANoteToPlanFirst() throws IOException {
        JsonNode doc = exportJson(CYLINDER, SCHUNK);
        assertEquals(0, doc.get("grasps").size());
        assertEquals(0, doc.get("grasp_count").asInt());
        assertTrue(doc.get("note").asText().contains("plan it first"), doc.get("note").asText());
        JsonNode task = JSON.readTree(exporter().export(CYLINDER, SCHUNK, ExportFormat.TASK, null, Instant.now()).body());
        assertTrue(task.get("grasp").isNull());
        assertEquals(0, task.get("stages").size());
        assertTrue(task.get("note").asText().contains("plan it first"));
    }

    @Test
    void anUnknownPartOrGripperIsNotFound() {
        UnknownSubjectException part = assertThrows(UnknownSubjectException.class,
                () -> exporter().export(GRASP + "NoSuchPart", SCHUNK, ExportFormat.JSON, null, Instant.now()));
        assertTrue(part.getMessage().contains("no part"), part.getMessage());
        UnknownSubjectException gripper = assertThrows(UnknownSubjectException.class,
                () -> exporter().export(CUBE, CUBE, ExportFormat.JSON, null, Instant.now()));
        assertTrue(gripper.getMessage().contains("no gripper"), gripper.getMessage());
    }
}
