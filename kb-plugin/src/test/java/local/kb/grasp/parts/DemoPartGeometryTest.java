package local.kb.grasp.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Stream;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

import local.kb.grasp.vocab.CAD;
import local.kb.grasp.vocab.GRASP;
import local.kb.grasp.vocab.SMEROBOTICS;

/**
 * Geometry of the committed demo part files against the hand-computed numbers of docs/demo-parts.md:
 * face areas, outward normals / orientation flags, triangle winding and closedness of each solid.
 */
class DemoPartGeometryTest {
    static final double PI = Math.PI;

    /** A face as specified: exact area, outward normal (null for cylinders), cylinder outwards?, reversed?. */
    record F(double area, Vec3 n, boolean cylOut, boolean reversed) {}

    static F plane(double area, double x, double y, double z) { return new F(area, new Vec3(x, y, z), false, false); }
    static F planeRev(double area, double x, double y, double z) { return new F(area, new Vec3(x, y, z), false, true); }
    static F cylOut(double area) { return new F(area, null, true, false); }
    static F cylIn(double area) { return new F(area, null, false, false); }

    static Stream<Arguments> parts() {
        double top = 2000 + 136 * PI;
        return Stream.of(
            Arguments.of("cube-block", "CubeBlock", List.of(
                plane(2500, 0, 0, -1), planeRev(2500, 0, 0, 1), plane(2500, -1, 0, 0),
                planeRev(2500, 1, 0, 0), plane(2500, 0, -1, 0), plane(2500, 0, 1, 0))),
            Arguments.of("cylinder-basic", "CylinderBasic", List.of(
                cylOut(2 * PI * 20 * 50), plane(PI * 400, 0, 0, -1), planeRev(PI * 400, 0, 0, 1))),
            Arguments.of("grasp-dev-obj", "GraspDevObj", List.of(
                plane(top, 0, 0, -1), planeRev(top, 0, 0, 1), plane(1200, -1, 0, 0), plane(1800, 0, -1, 0),
                plane(1800, 0, 1, 0), cylOut(PI * 20 * 30), cylIn(2 * PI * 8 * 30), plane(600, 1, 0, 0),
                planeRev(600, -1, 0, 0), plane(600, 0, 1, 0), plane(600, 0, -1, 0))),
            Arguments.of("bearing-ring", "BearingRing", List.of(
                cylOut(2 * PI * 30 * 15), cylIn(2 * PI * 20 * 15), plane(500 * PI, 0, 0, -1), planeRev(500 * PI, 0, 0, 1))),
            Arguments.of("slotted-block", "SlottedBlock", List.of(
                plane(2400, 0, 0, -1), plane(1000, 0, 0, 1), planeRev(1000, 0, 0, 1), plane(400, 0, 0, 1),
                plane(600, 1, 0, 0), plane(600, -1, 0, 0), plane(1200, -1, 0, 0), planeRev(1200, 1, 0, 0),
                plane(1650, 0, -1, 0), plane(1650, 0, 1, 0))),
            Arguments.of("flanged-shaft", "FlangedShaft", List.of(
                plane(900 * PI, 0, 0, -1), cylOut(2 * PI * 30 * 10), plane(800 * PI, 0, 0, 1),
                cylOut(2 * PI * 10 * 60), planeRev(100 * PI, 0, 0, 1))));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource("parts")
    void faceAreasNormalsWindingAndClosedness(String stem, String name, List<F> spec) throws IOException {
        OntoBrepModel g = OntoBrepModel.load(OntoBrepModel.root().resolve("ontologies/parts/" + stem + ".ttl"));
        IRI object = SimpleValueFactory.getInstance().createIRI(GRASP.NAMESPACE + name);
        assertEquals(SMEROBOTICS.NAMESPACE + "Part", g.type(object).stringValue());
        List<Resource> faces = g.faces(object);
        assertEquals(spec.size(), faces.size(), "face count");
        List<Vec3[]> all = new ArrayList<>();
        for (int i = 0; i < faces.size(); i++) {
            Resource face = faces.get(i);
            F f = spec.get(i);
            String label = name + " Face" + (i + 1);
            assertTrue(face.stringValue().endsWith("/cad/" + stem + ".owl#Face" + (i + 1)), face.stringValue());
            List<Vec3[]> tris = g.triangles(face);
            double a = OntoBrepModel.area(tris);
            assertEquals(f.area(), a, f.area() * 0.0005, label + " area");
            boolean forward = g.bool(face, CAD.HAS_FORWARD_ORIENTATION);
            if (f.n() != null) {
                assertTrue(g.isPlane(face), label + " is planar");
                assertEquals(!f.reversed(), forward, label + " orientation flag");
                Vec3 n = g.outwardPlaneNormal(face);
                assertTrue(n.dot(f.n()) > 0.999999, label + " outward normal " + n);
            } else {
                assertEquals(CAD.CYLINDRICAL_SURFACE, g.type(g.obj(face, CAD.REPRESENTED_BY)), label);
                assertEquals(f.cylOut(), forward, label + " forward = radially out");
            }
            assertWinding(g, face, tris, label);
            all.addAll(tris);
        }
        assertClosed(all, name);
    }

    /** Every triangle's right-hand normal agrees with the face's outward normal. */
    static void assertWinding(OntoBrepModel g, Resource face, List<Vec3[]> tris, String label) {
        assertTrue(!tris.isEmpty(), label + " has triangles");
        boolean forward = g.bool(face, CAD.HAS_FORWARD_ORIENTATION);
        Resource surface = g.obj(face, CAD.REPRESENTED_BY);
        if (g.isPlane(face)) {
            Vec3 n = g.outwardPlaneNormal(face);
            for (Vec3[] t : tris) {
                Vec3 tn = OntoBrepModel.normal(t).normalize();
                assertTrue(tn.dot(n) > 0.999, label + " triangle winding " + tn + " vs " + n);
            }
        } else {
            Vec3 p = g.vec(g.obj(surface, CAD.POSITION));
            Vec3 axis = g.vec(g.obj(surface, CAD.DIRECTION_Z)).normalize();
            double r = g.dbl(surface, CAD.RADIUS);
            for (Vec3[] t : tris) {
                Vec3 c = t[0].add(t[1]).add(t[2]).scale(1.0 / 3);
                Vec3 d = c.sub(p);
                Vec3 radial = d.sub(axis.scale(d.dot(axis))).normalize();
                for (Vec3 q : t) {
                    Vec3 dq = q.sub(p);
                    assertEquals(r, dq.sub(axis.scale(dq.dot(axis))).norm(), 1e-6, label + " point on cylinder");
                }
                double s = OntoBrepModel.normal(t).normalize().dot(radial);
                assertTrue(forward ? s > 0.99 : s < -0.99, label + " triangle winding vs axis: " + s);
            }
        }
    }

    /** Closed, consistently oriented surface: every directed edge once, and its reverse once. */
    static void assertClosed(List<Vec3[]> tris, String label) {
        Map<String, Integer> directed = new HashMap<>();
        for (Vec3[] t : tris) {
            for (int k = 0; k < 3; k++) {
                String e = t[k].key() + ">" + t[(k + 1) % 3].key();
                directed.merge(e, 1, Integer::sum);
            }
        }
        for (Map.Entry<String, Integer> e : directed.entrySet()) {
            assertEquals(1, e.getValue(), label + ": directed edge used twice " + e.getKey());
            String[] ab = e.getKey().split(">");
            assertEquals(1, directed.getOrDefault(ab[1] + ">" + ab[0], 0), label + ": open edge " + e.getKey());
        }
    }

    static Stream<Arguments> gripperShapes() {
        return Stream.of(
            Arguments.of("schunk-wsg50-110", "SchunkWSG50-110Gearbox_Body"),
            Arguments.of("schunk-wsg50-110", "SchunkWSG50-110Gearbox_FingerLeft"),
            Arguments.of("schunk-wsg50-110", "SchunkWSG50-110Gearbox_FingerRight"),
            Arguments.of("vacuum-sc30", "VacuumGripperSC30_Body"),
            Arguments.of("vacuum-sc30", "VacuumGripperSC30_SuctionCup"));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource("gripperShapes")
    void gripperShapesAreClosedAndWoundOutwards(String file, String local) throws IOException {
        OntoBrepModel g = OntoBrepModel.load(OntoBrepModel.root().resolve("ontologies/grippers/" + file + ".ttl"));
        IRI object = SimpleValueFactory.getInstance().createIRI(SMEROBOTICS.NAMESPACE + local);
        List<Vec3[]> all = new ArrayList<>();
        int i = 0;
        for (Resource face : g.faces(object)) {
            List<Vec3[]> tris = g.triangles(face);
            assertWinding(g, face, tris, local + " Face" + (++i));
            all.addAll(tris);
        }
        assertClosed(all, local);
    }

    @Test
    void fingerFaceAreas() {
        // numbers from the finger geometry in Grippers' class comment: the left finger's notch (10 mm
        // wide in the inner face, 5 mm deep) runs from its cap at z = 10 to the tip, the right one's from the jaw
        Brep left = Grippers.finger(true), right = Grippers.finger(false);
        double plateSide = 10 * 40, halfDisc = PI * 64 / 2, notchTri = 25;
        // inner plane: the plate's 40 × 40 and the pin's flat 16 × 20, less the notch's 10 mm strip
        double innerLeft = 40 * 40 + 16 * 20 - 10 * 50;
        assertEquals(innerLeft, left.face(5).triangulatedArea(), 1e-6);
        assertEquals(40 * 40 + 16 * 20 - 10 * 60, right.face(5).triangulatedArea() + right.face(6).triangulatedArea(), 1e-6);
        assertEquals(plateSide, left.face(3).triangulatedArea(), 1e-6);
        assertEquals(40 * 10, left.face(1).triangulatedArea(), 1e-6);
        assertEquals(40 * 10 - notchTri, right.face(1).triangulatedArea(), 1e-6);
        assertEquals(notchTri, left.face(8).triangulatedArea(), 1e-9);
        assertEquals(5 * Math.sqrt(2) * 50, left.face(6).triangulatedArea(), 1e-6);
        assertEquals(5 * Math.sqrt(2) * 60, right.face(7).triangulatedArea(), 1e-6);
        assertEquals(PI * 8 * 20, left.face(10).triangulatedArea(), PI * 8 * 20 * 5e-4);
        assertEquals(halfDisc - notchTri, left.face(11).triangulatedArea(), halfDisc * 5e-4);
        assertEquals(halfDisc - notchTri, right.face(11).triangulatedArea(), halfDisc * 5e-4);
        assertEquals(400 - halfDisc, left.face(9).triangulatedArea(), halfDisc * 5e-4);
        // the cap faces the tip: a shaft coming in from there stops on it
        Vec3[] cap = left.face(8).triangles.get(0);
        assertEquals(10, cap[0].z(), 1e-12);
        assertTrue(cap[1].sub(cap[0]).cross(cap[2].sub(cap[0])).z() > 0, "the cap's outward normal is +z");
    }

    @Test
    void regularPrismApi() {
        for (int sides : new int[] {3, 6, 7}) {
            Brep p = Solids.regularPrism(sides, 20, 30);
            assertEquals(sides + 2, p.faces().size());
            double polygon = sides * 0.5 * 400 * Math.sin(2 * PI / sides);
            assertEquals(polygon, p.face(1).triangulatedArea(), 1e-6);
            double side = 2 * 20 * Math.sin(PI / sides) * 30;
            assertEquals(side, p.face(3).triangulatedArea(), 1e-6);
            List<Vec3[]> all = new ArrayList<>();
            for (Brep.Face f : p.faces()) all.addAll(f.triangles);
            assertClosed(all, "prism" + sides);
        }
        String ttl = Solids.regularPrismTurtle("HexPrism", 6, 20, 30);
        assertTrue(OntoBrepWriter.toModel(ttl).contains(
                SimpleValueFactory.getInstance().createIRI(GRASP.NAMESPACE + "HexPrism"), SMEROBOTICS.SHAPE,
                SimpleValueFactory.getInstance().createIRI("http://kb.local/rest/kb/cad/hex-prism.owl#Compound1")));
    }

    @Test
    void regenerationReproducesCommittedFiles() throws IOException {
        Path tmp = Files.createTempDirectory("demo-parts");
        GenerateDemoParts.writeAll(tmp);
        Path committed = OntoBrepModel.root().resolve("ontologies");
        for (String rel : GenerateDemoParts.files().keySet()) {
            assertEquals(Files.readString(committed.resolve(rel)), Files.readString(tmp.resolve(rel)),
                    rel + " differs from a fresh generation: rerun GenerateDemoParts");
        }
        // pillow-block.ttl comes from a STEP file through step-import (its regeneration: step-import/tests/test_demo.py)
        assertEquals(Set.of("cube-block.ttl", "cylinder-basic.ttl", "grasp-dev-obj.ttl", "bearing-ring.ttl",
                "slotted-block.ttl", "flanged-shaft.ttl", "pillow-block.ttl"), Set.copyOf(listTtl(committed.resolve("parts"))));
    }

    static List<String> listTtl(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".ttl")).toList();
        }
    }
}
