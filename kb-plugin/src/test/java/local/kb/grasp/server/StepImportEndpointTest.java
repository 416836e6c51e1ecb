package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.StringReader;
import java.net.URI;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Collectors;

import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.util.Models;
import org.eclipse.rdf4j.model.vocabulary.RDFS;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.Rio;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import local.kb.grasp.sparql.SparqlFiles;

/**
 * STEP files made with OpenCascade (step_import.samples) through the product's path over HTTP:
 * POST /import/step (nothing stored), the Turtle uploaded, the annotation files run on the
 * part as the GUI runs them, its conditions read and matched with the Schunk gripper. Expected
 * conditions and matches worked out by hand from the samples' geometry (see samples.py):
 *
 * <ul>
 * <li>Block [0,60]×[0,40]×[0,30], bore r 10, pocket x ∈ [35,50], y ∈ [8,32], z ∈ [15,30]:
 *   outwards pairs (distance, overlap) x (60, 1200), y (40, 1800), z (30, 2040 − 100π: the top
 *   with its two openings), floor/bottom (15, 360), x = 0/pocket wall x = 35 (35, 360), pocket
 *   wall x = 50/x = 60 (10, 360), y = 0/wall y = 8 and wall y = 32/y = 40 (8, 225); inwards the
 *   pocket's walls (15, 360) and (24, 225); the bore inwards r 10; 11 planar faces. Schunk:
 *   every outwards pair (0–110 mm), the 24 mm inwards pair (20–130 mm) and the bore (8–63 mm)
 *   are valid, the 15 mm inwards pair is not.</li>
 * <li>Shaft r 15 (z 0–60), cone to r 10 (z 75), bore r 6: one outwards pair (75, the top
 *   annulus 64π), the shaft outwards r 15, the bore inwards r 6, 2 planar faces. Schunk: the
 *   pair and the V-notch on r 15 (3–30) are valid, the bore (r 6 &lt; 8) is not.</li>
 * <li>Plate 100×60×8 with holes r 4…8: pairs z (8, 6000 − 190π), x (100, 480), y (60, 800); five
 *   bores inwards. Schunk: the three pairs and the r 8 bore valid, the r 4–7 bores not.</li>
 * <li>B-spline cylinder r 20, 50 long: the recognised cylinder outwards r 20 and the pair of
 *   discs (50, 400π). Schunk: both valid.</li>
 * </ul>
 */
class StepImportEndpointTest {
    private static final String SCHUNK = "http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox";
    private static final String GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
    private static final double PI = Math.PI;
    private static final SparqlFiles FILES = SparqlFiles.ofProject();
    private static ServerFixture f;

    @BeforeAll
    static void start() throws Exception {
        StepSamples.config();
        f = new ServerFixture(c -> c.withOntologiesDir(FILES.root().resolveSibling("ontologies")));
    }

    @AfterAll
    static void stop() throws Exception {
        f.close();
    }

    // ------------------------------------------------------------------ the requests the GUI makes

    static HttpResponse<String> importStep(String sample, String query) throws Exception {
        return f.send(HttpRequest.newBuilder(f.uri("/import/step" + query)).header("Content-Type", "model/step")
                .POST(HttpRequest.BodyPublishers.ofByteArray(StepSamples.bytes(sample))));
    }

    /** Converts, checks nothing was stored, uploads; returns the object IRIs by label. */
    static Map<String, String> importAndUpload(String sample, String query) throws Exception {
        long before = f.size();
        HttpResponse<String> r = importStep(sample, query);
        assertEquals(200, r.statusCode(), r.body());
        assertTrue(r.headers().firstValue("Content-Type").orElse("").startsWith("text/turtle"));
        assertEquals(before, f.size(), "the import stores nothing");
        assertEquals(204, f.upload("text/turtle", r.body()).statusCode());
        String ns = r.headers().firstValue("X-Import-Namespace").orElseThrow();
        Map<String, String> objects = new TreeMap<>();
        for (BindingSet b : select("PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> "
                + "PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> "
                + "SELECT ?o ?label WHERE { ?o a smerobotics:Part ; rdfs:label ?label ; smerobotics:shape ?c . "
                + "FILTER (STRSTARTS(STR(?o), \"" + ns + "\")) }")) {
            objects.put(b.getValue("label").stringValue(), b.getValue("o").stringValue());
        }
        return objects;
    }

    static void annotate(String object) throws Exception {
        for (String file : FILES.annotationUpdates()) {
            HttpResponse<String> r = f.post("/repositories/kb/statements?infer=false", "application/sparql-update",
                    SparqlFiles.restrict(FILES.read(file), "object", List.of(object)), "application/json");
            assertEquals(204, r.statusCode(), file + ": " + r.body());
        }
    }

    static List<BindingSet> select(String query) throws Exception {
        return SparqlOverHttp.select(f.server.baseUri(), query);
    }

    // ------------------------------------------------------------------ conditions and matches

    /** A condition as "Class distance overlap radius area" with the numbers it has, sorted. */
    record Condition(String kind, double[] values) {}

    static List<Condition> conditions(String object) throws Exception {
        Map<String, Condition> byIri = new TreeMap<>();
        for (BindingSet b : select(SparqlFiles.appendValues(FILES.read("annotation/conditions.rq"), "?object", List.of("<" + object + ">")))) {
            String kind = b.getValue("geoCondClass").stringValue().replace(GRASP, "");
            List<Double> values = new ArrayList<>();
            for (String v : List.of("distanceEuclidean", "overlappingArea", "radius", "area")) {
                if (b.hasBinding(v)) values.add(Double.parseDouble(b.getValue(v).stringValue()));
            }
            byIri.put(b.getValue("geoCondI").stringValue(), new Condition(kind, values.stream().mapToDouble(Double::doubleValue).toArray()));
        }
        List<Condition> list = new ArrayList<>(byIri.values());
        list.sort(Comparator.comparing(Condition::kind).thenComparing(c -> c.values().length > 0 ? c.values()[0] : 0)
                .thenComparing(c -> c.values().length > 1 ? c.values()[1] : 0));
        return list;
    }

    static Condition c(String kind, double... values) {
        return new Condition(kind, values);
    }

    static void assertConditions(List<Condition> expected, List<Condition> actual) {
        List<Condition> sortedExpected = new ArrayList<>(expected);
        sortedExpected.sort(Comparator.comparing(Condition::kind).thenComparing(c -> c.values().length > 0 ? c.values()[0] : 0)
                .thenComparing(c -> c.values().length > 1 ? c.values()[1] : 0));
        assertEquals(sortedExpected.size(), actual.size(), "conditions " + describe(actual));
        for (int i = 0; i < actual.size(); i++) {
            Condition e = sortedExpected.get(i), a = actual.get(i);
            assertEquals(e.kind(), a.kind(), describe(actual));
            assertEquals(e.values().length, a.values().length, e.kind() + " " + describe(actual));
            for (int k = 0; k < e.values().length; k++) {
                // distances and radii exact (to the written 9 decimals); areas from triangulations within 0.1 %
                double tolerance = Math.max(1e-6, Math.abs(e.values()[k]) * 1e-3);
                assertEquals(e.values()[k], a.values()[k], tolerance, e.kind() + " value " + k + " in " + describe(actual));
            }
        }
    }

    static String describe(List<Condition> list) {
        return list.stream().map(c -> c.kind() + java.util.Arrays.toString(c.values())).collect(Collectors.joining(", "));
    }

    /** Valid and invalid matches of the Schunk gripper: capability class local name → [valid, invalid]. */
    static Map<String, int[]> schunkMatches(String object) throws Exception {
        Map<String, Boolean> validity = new TreeMap<>();
        Map<String, String> capability = new TreeMap<>();
        for (BindingSet b : select(SparqlFiles.appendValues(FILES.read("planning/matches.rq"), "(?object ?gripper)",
                List.of("(<" + object + "> <" + SCHUNK + ">)")))) {
            String key = b.getValue("graspCapI").stringValue() + " " + b.getValue("geoCondI").stringValue();
            boolean passes = Boolean.parseBoolean(b.getValue("valuePassesCheck").stringValue());
            validity.merge(key, passes, Boolean::logicalAnd);
            capability.put(key, b.getValue("graspCapClass").stringValue().replace(GRASP, ""));
        }
        Map<String, int[]> out = new TreeMap<>();
        validity.forEach((key, valid) -> out.computeIfAbsent(capability.get(key), k -> new int[2])[valid ? 0 : 1]++);
        return out;
    }

    static void assertMatches(Map<String, int[]> expected, Map<String, int[]> actual) {
        assertEquals(expected.keySet(), actual.keySet());
        expected.forEach((k, v) -> assertEquals(List.of(v[0], v[1]), List.of(actual.get(k)[0], actual.get(k)[1]), k + " [valid, invalid]"));
    }

    // ------------------------------------------------------------------ the parts

    static final double BLOCK_TOP = 2040 - 100 * PI;

    static List<Condition> blockConditions() {
        String out = "TwoParallelPlanarFacesOutwards", in = "TwoParallelPlanarFacesInwards", planar = "PlanarFaceOutwards";
        return List.of(c(out, 60, 1200), c(out, 40, 1800), c(out, 30, BLOCK_TOP), c(out, 15, 360), c(out, 35, 360),
                c(out, 10, 360), c(out, 8, 225), c(out, 8, 225), c(in, 15, 360), c(in, 24, 225),
                c("CylindricalFaceInwards", 10),
                c(planar, 225), c(planar, 225), c(planar, 360), c(planar, 360), c(planar, 360), c(planar, 1200),
                c(planar, 1200), c(planar, BLOCK_TOP), c(planar, 1800), c(planar, 1800), c(planar, 2400 - 100 * PI));
    }

    @Test
    void blockWithHoleAndPocket() throws Exception {
        Map<String, String> objects = importAndUpload("block.step", "");
        String block = objects.get("Block with hole and pocket");
        annotate(block);
        assertConditions(blockConditions(), conditions(block));
        assertMatches(Map.of("PlanarParallelFromOutsideGrasp", new int[] {8, 0}, "PlanarParallelFromInsideGrasp", new int[] {1, 1},
                "CylindricalParallelFromInsideGrasp", new int[] {1, 0}), schunkMatches(block));
    }

    /** The same block with every face written as a B-spline surface: recognised, the same conditions and matches. */
    @Test
    void theSameBlockWrittenInBSplines() throws Exception {
        String block = importAndUpload("bspline-block.step", "").get("Block with hole and pocket");
        annotate(block);
        assertConditions(blockConditions(), conditions(block));
        assertMatches(Map.of("PlanarParallelFromOutsideGrasp", new int[] {8, 0}, "PlanarParallelFromInsideGrasp", new int[] {1, 1},
                "CylindricalParallelFromInsideGrasp", new int[] {1, 0}), schunkMatches(block));
    }

    @Test
    void theSameBlockInInchesAndInMetres() throws Exception {
        for (String sample : List.of("block-inch.step", "block-metre.step")) {
            String block = importAndUpload(sample, "").get("Block with hole and pocket");
            annotate(block);
            assertConditions(blockConditions(), conditions(block));
        }
    }

    @Test
    void shaftWithBoreAndCone() throws Exception {
        String shaft = importAndUpload("shaft.step", "").get("Shaft with bore and cone");
        annotate(shaft);
        assertConditions(List.of(c("TwoParallelPlanarFacesOutwards", 75, 64 * PI), c("CylindricalFaceOutwards", 15),
                c("CylindricalFaceInwards", 6), c("PlanarFaceOutwards", 189 * PI), c("PlanarFaceOutwards", 64 * PI)), conditions(shaft));
        assertMatches(Map.of("PlanarParallelFromOutsideGrasp", new int[] {1, 0}, "VShapedNotchFromOutsideGrasp", new int[] {1, 0},
                "PlanarParallelOnCylinderFromOutsideGrasp", new int[] {1, 0},
                "CylindricalParallelFromInsideGrasp", new int[] {0, 1}), schunkMatches(shaft));
    }

    @Test
    void plateWithFiveHoles() throws Exception {
        String plate = importAndUpload("plate.step", "").get("Plate with five holes");
        annotate(plate);
        double face = 6000 - 190 * PI;
        String out = "TwoParallelPlanarFacesOutwards", planar = "PlanarFaceOutwards", bore = "CylindricalFaceInwards";
        assertConditions(List.of(c(out, 8, face), c(out, 100, 480), c(out, 60, 800), c(bore, 4), c(bore, 5), c(bore, 6), c(bore, 7),
                c(bore, 8), c(planar, face), c(planar, face), c(planar, 480), c(planar, 480), c(planar, 800), c(planar, 800)),
                conditions(plate));
        assertMatches(Map.of("PlanarParallelFromOutsideGrasp", new int[] {3, 0}, "CylindricalParallelFromInsideGrasp", new int[] {1, 4}),
                schunkMatches(plate));
    }

    @Test
    void cylinderWrittenAsBSplines() throws Exception {
        String cylinder = importAndUpload("bspline-cylinder.step", "?name=" + ServerFixture.enc("Round bar")).get("Round bar");
        annotate(cylinder);
        assertConditions(List.of(c("TwoParallelPlanarFacesOutwards", 50, 400 * PI), c("CylindricalFaceOutwards", 20),
                c("PlanarFaceOutwards", 400 * PI), c("PlanarFaceOutwards", 400 * PI)), conditions(cylinder));
        assertMatches(Map.of("PlanarParallelFromOutsideGrasp", new int[] {1, 0}, "VShapedNotchFromOutsideGrasp", new int[] {1, 0},
                "PlanarParallelOnCylinderFromOutsideGrasp", new int[] {1, 0}), schunkMatches(cylinder));
    }

    /**
     * The same Ø40 × 50 cylinder as most exporters write it, in two 180° halves with half discs at
     * its ends (OpenCascade's own reading of the file: 6 faces): imported, the halves are one face,
     * so the conditions and matches are those of the whole cylinder above, one cylindrical
     * condition (not one per half, each of which no shaft grasp could use).
     */
    @Test
    void cylinderWrittenInHalvesArrivesWhole() throws Exception {
        String cylinder = importAndUpload("split-cylinder.step", "").get("Cylinder in halves");
        annotate(cylinder);
        assertConditions(List.of(c("TwoParallelPlanarFacesOutwards", 50, 400 * PI), c("CylindricalFaceOutwards", 20),
                c("PlanarFaceOutwards", 400 * PI), c("PlanarFaceOutwards", 400 * PI)), conditions(cylinder));
        assertMatches(Map.of("PlanarParallelFromOutsideGrasp", new int[] {1, 0}, "VShapedNotchFromOutsideGrasp", new int[] {1, 0},
                "PlanarParallelOnCylinderFromOutsideGrasp", new int[] {1, 0}), schunkMatches(cylinder));
        theVNotchHoldsTheWholeCylinderStandingOnItsEnd(cylinder);
    }

    /**
     * The operator stands the cylinder on an end disc (lying is more stable: the placement ranked 1;
     * the two ends tie behind it) and plans: the V-notch on the whole lateral face is executable, with
     * poses (the notches come down over it from above). On one half, no shaft grasp ever was.
     */
    private static void theVNotchHoldsTheWholeCylinderStandingOnItsEnd(String cylinder) throws Exception {
        String end = null;
        for (BindingSet b : select(SparqlFiles.appendValues(FILES.read("planning/placements.rq"), "?object",
                List.of("<" + cylinder + ">")))) {
            if (Integer.parseInt(b.getValue("rank").stringValue()) > 1) {
                end = b.getValue("placement").stringValue();
            }
        }
        assertTrue(end != null, "a placement on an end disc");
        HttpResponse<String> chosen = f.post("/repositories/kb/statements?infer=false", "application/sparql-update",
                SparqlFiles.restrictRows(FILES.read("planning/choose-placement.ru"), "(?object ?placement)",
                        List.of("(<" + cylinder + "> <" + end + ">)")), "application/json");
        assertEquals(204, chosen.statusCode(), chosen.body());
        HttpResponse<String> planned = f.post("/repositories/kb/statements?infer=false", "application/sparql-update",
                local.kb.grasp.planning.GraspPlanner.planUpdate(FILES, cylinder, SCHUNK), "application/json");
        assertEquals(204, planned.statusCode(), planned.body());
        boolean notch = false;
        for (BindingSet b : select(SparqlFiles.appendValues(FILES.read("planning/modes.rq"), "(?object ?gripper)",
                List.of("(<" + cylinder + "> <" + SCHUNK + ">)")))) {
            if (b.getValue("capability").stringValue().contains("VShapedNotchFromOutsideGrasp")) {
                assertEquals("true", b.getValue("isExecutable").stringValue(), String.valueOf(b.getValue("reason")));
                assertTrue(Integer.parseInt(b.getValue("poseCount").stringValue()) > 0);
                assertEquals(end, b.getValue("placement").stringValue());
                notch = true;
            }
        }
        assertTrue(notch, "a V-notch grasp on the cylinder");
    }

    /**
     * A block 80 × 60 × 40 with a bore r 15 through it that the file writes as two 180° faces:
     * imported, the bore is one face, one inward cylindrical condition, and the Schunk's pins in it
     * (a bore 40 mm deep for pins 20 mm long) are executable, with collision-free poses.
     */
    @Test
    void theWholeBoreOfAFileThatSplitsItTakesThePins() throws Exception {
        String block = importAndUpload("block-with-split-bore.step", "").get("Block with bore in halves");
        annotate(block);
        assertEquals(1, conditions(block).stream().filter(c -> c.kind().equals("CylindricalFaceInwards")).count());
        HttpResponse<String> planned = f.post("/repositories/kb/statements?infer=false", "application/sparql-update",
                local.kb.grasp.planning.GraspPlanner.planUpdate(FILES, block, SCHUNK), "application/json");
        assertEquals(204, planned.statusCode(), planned.body());
        boolean pins = false;
        for (BindingSet b : select(SparqlFiles.appendValues(FILES.read("planning/modes.rq"), "(?object ?gripper)",
                List.of("(<" + block + "> <" + SCHUNK + ">)")))) {
            if (b.getValue("capability").stringValue().contains("CylindricalParallelFromInsideGrasp")) {
                assertEquals("true", b.getValue("isExecutable").stringValue(), String.valueOf(b.getValue("reason")));
                assertTrue(Integer.parseInt(b.getValue("poseCount").stringValue()) > 0);
                pins = true;
            }
        }
        assertTrue(pins, "a pin grasp in the bore");
    }

    /**
     * The report in the answer (X-Import-Report, exposed to the GUI's origin): the halves joined, 6 − 3 = 3
     * faces; and a product named "(Unsaved)" labelled after the file's name the client sends.
     */
    @Test
    void theAnswerReportsTheJoinedFacesAndTheFileNameLabelsAnUnnamedPart() throws Exception {
        HttpResponse<String> r = importStep("unnamed-split-cylinder.step", "?file=" + ServerFixture.enc("nema17 rod.STEP"));
        assertEquals(200, r.statusCode(), r.body());
        String report = r.headers().firstValue("X-Import-Report").orElseThrow();
        assertTrue(report.startsWith("[\"nema17 rod: 3 faces of the file lay on one surface with others and were joined"), report);
        assertTrue(report.endsWith(": 3 faces\"]"), report);
        assertTrue(r.headers().firstValue("Access-Control-Expose-Headers").orElse("").contains("X-Import-Report"));
        assertTrue(r.body().contains("rdfs:label \"nema17 rod\""), "labelled after the file");
    }

    /**
     * An extruded sketch with a B-spline edge: OpenCascade's mesher leaves its round side (a surface of
     * extrusion) without triangles, the import meshes it again on its own, the round side is a cylinder
     * r 20 (recognised), and the answer's report says both. The half disc extruded 50 mm: its round side
     * π·20·50 by hand, so the whole cylinder's pads and notch find a face with triangles.
     */
    @Test
    void aFaceTheMesherLeftEmptyArrivesMeshedAndTheReportSaysSo() throws Exception {
        HttpResponse<String> r = importStep("extruded-spline.step", "");
        assertEquals(200, r.statusCode(), r.body());
        String report = r.headers().firstValue("X-Import-Report").orElseThrow();
        assertTrue(report.contains("1 face written as free-form surface (1 surface of extrusion) was recognised as what it is: 1 cylinder"), report);
        assertTrue(report.contains("OpenCascade's mesher left 1 face without triangles; meshed again on its own: Face"), report);
        assertEquals("[]", r.headers().firstValue("X-Import-Warnings").orElse("[]"));
        String part = importAndUpload("extruded-spline.step", "").get("Extruded spline profile");
        annotate(part);
        // by hand: the ends 50 apart (half discs, π·20²/2 each, overlapping wholly), the flat side
        // 40 × 50, the round side r 20; the flat side has no parallel partner
        assertConditions(List.of(c("TwoParallelPlanarFacesOutwards", 50, 200 * PI), c("CylindricalFaceOutwards", 20),
                c("PlanarFaceOutwards", 2000), c("PlanarFaceOutwards", 200 * PI), c("PlanarFaceOutwards", 200 * PI)), conditions(part));
    }

    @Test
    void assemblyOfTwoSolidsOneOfThemTwice() throws Exception {
        Map<String, String> objects = importAndUpload("assembly.step", "");
        assertEquals(List.of("Base", "Pin"), List.copyOf(objects.keySet()));
        Map<String, Integer> faces = new TreeMap<>();
        for (BindingSet b : select(FILES.read("parts/list.rq"))) {
            if (objects.containsValue(b.getValue("object").stringValue())) {
                faces.put(b.getValue("label").stringValue(), Integer.parseInt(b.getValue("faceCount").stringValue()));
            }
        }
        assertEquals(Map.of("Base", 6, "Pin", 3), faces);
        List<BindingSet> occurrences = select("PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> "
                + "PREFIX swdl: <http://kb.local/rest/kb/swdl.owl#> PREFIX cad: <http://kb.local/rest/kb/cad.owl#> "
                + "SELECT ?part ?x WHERE { ?a a smerobotics:Assembly ; smerobotics:hasOccurrence ?o . "
                + "?o smerobotics:occurrenceOf ?part ; swdl:transformation/cad:a14 ?x . VALUES ?part { <" + objects.get("Pin") + "> <"
                + objects.get("Base") + "> } } ORDER BY ?x");
        assertEquals(List.of("Base 0.0", "Pin 20.0", "Pin 80.0"), occurrences.stream().map(b ->
                (b.getValue("part").stringValue().equals(objects.get("Pin")) ? "Pin " : "Base ")
                        + Double.parseDouble(b.getValue("x").stringValue())).toList());
        String pin = objects.get("Pin");
        annotate(pin);
        assertConditions(List.of(c("TwoParallelPlanarFacesOutwards", 20, 25 * PI), c("CylindricalFaceOutwards", 5),
                c("PlanarFaceOutwards", 25 * PI), c("PlanarFaceOutwards", 25 * PI)), conditions(pin));
    }

    /** Deleting the parts of an imported assembly one by one: each takes its placements; the last leaves nothing of the file. */
    @Test
    void deletingTheImportedPartsLeavesNothingOfTheFile() throws Exception {
        // a copy of the assembly file with a comment more: another file, so its own namespace (the
        // same file would give the IRIs of the other assembly test's upload)
        byte[] copy = new String(StepSamples.bytes("assembly.step"), StandardCharsets.ISO_8859_1)
                .replaceFirst("ISO-10303-21;", "ISO-10303-21;\n/* the copy to delete */").getBytes(StandardCharsets.ISO_8859_1);
        HttpResponse<String> r = f.send(HttpRequest.newBuilder(f.uri("/import/step")).header("Content-Type", "model/step")
                .POST(HttpRequest.BodyPublishers.ofByteArray(copy)));
        assertEquals(200, r.statusCode(), r.body());
        assertEquals(204, f.upload("text/turtle", r.body()).statusCode());
        String namespace = r.headers().firstValue("X-Import-Namespace").orElseThrow().replaceAll("#$", "");
        String base = namespace + "#Base";
        String pin = namespace + "#Pin";
        assertEquals(List.of("1"), column(select("SELECT (COUNT(*) AS ?n) WHERE { <" + pin + "> a ?t }"), "n"), r.body().substring(0, 300));
        for (String part : List.of(base, pin)) {
            annotate(part);
        }
        assertEquals(204, f.update(SparqlFiles.fillValues(FILES.read("annotation/no-grasp.ru"), "(?face ?noGrasp)",
                List.of("(<" + namespace + "#Face1> true)"))).statusCode());
        delete(base);
        String smerobotics = "PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> ";
        assertEquals(List.of("2"), column(select(smerobotics + "SELECT (COUNT(?o) AS ?n) WHERE { ?a a smerobotics:Assembly ; "
                + "smerobotics:hasOccurrence ?o . ?o smerobotics:occurrenceOf <" + pin + "> FILTER STRSTARTS(STR(?a), \"" + namespace
                + "\") }"), "n"), "the assembly keeps the pin's two placements");
        assertEquals(List.of("0"), column(select("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p <" + base + "> }"), "n"));
        delete(pin);
        assertEquals(List.of("0"), column(select("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o FILTER (STRSTARTS(STR(?s), \"" + namespace
                + "\") || (isIRI(?o) && STRSTARTS(STR(?o), \"" + namespace + "\"))) }"), "n"), "nothing of the imported file remains");
    }

    private static void delete(String object) throws Exception {
        assertEquals(204, f.update(SparqlFiles.fillValues(FILES.read("parts/delete.ru"), "?object", List.of("<" + object + ">"))).statusCode());
    }

    private static List<String> column(List<BindingSet> rows, String name) {
        return rows.stream().map(b -> b.getValue(name).stringValue()).toList();
    }

    /** The demo part from STEP (ontologies/parts/pillow-block.ttl, docs/demo-parts.md), as the server loaded it. */
    @Test
    void demoPillowBlock() throws Exception {
        List<BindingSet> found = select("PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> "
                + "SELECT ?o WHERE { ?o rdfs:label \"Pillow block\" . FILTER (STRSTARTS(STR(?o), \"http://kb.local/rest/kb/cad/pillow-block-\")) }");
        assertEquals(1, found.size());
        String block = found.get(0).getValue("o").stringValue();
        annotate(block);
        String out = "TwoParallelPlanarFacesOutwards", planar = "PlanarFaceOutwards", bore = "CylindricalFaceInwards";
        double baseTop = 1000 - 25 * PI, side = 2550 - 100 * PI;
        assertConditions(List.of(c(out, 45, 1600), c(out, 15, baseTop), c(out, 15, baseTop), c(out, 90, 600), c(out, 40, 1200),
                c(out, 40, side), c(bore, 10), c(bore, 5), c(bore, 5),
                c(planar, 3600 - 50 * PI), c(planar, baseTop), c(planar, baseTop), c(planar, 600), c(planar, 600), c(planar, side),
                c(planar, side), c(planar, 1600), c(planar, 1200), c(planar, 1200)), conditions(block));
        assertMatches(Map.of("PlanarParallelFromOutsideGrasp", new int[] {6, 0}, "CylindricalParallelFromInsideGrasp", new int[] {1, 2}),
                schunkMatches(block));
    }

    /**
     * What the GUI asks for: the same statements in RDF4J's binary RDF, read by RDF4J's own parser (the step
     * importer writes the format itself), labels with quotes and non-ASCII letters included; stored through a
     * REST transaction's ADD like the GUI stores it.
     */
    @Test
    void binaryRdfOnRequestHoldsTheSameStatementsAsTheTurtle() throws Exception {
        String query = "?name=" + ServerFixture.enc("Operator's \"Zahnrad\" \u00e4\u00df, M6");
        HttpResponse<String> turtle = importStep("assembly.step", query);
        HttpResponse<byte[]> binary = f.sendForBytes(HttpRequest.newBuilder(f.uri("/import/step" + query))
                .header("Content-Type", "model/step").header("Accept", "application/x-binary-rdf, text/turtle;q=0.9")
                .POST(HttpRequest.BodyPublishers.ofByteArray(StepSamples.bytes("assembly.step"))));
        assertEquals(200, binary.statusCode());
        assertEquals("application/x-binary-rdf", binary.headers().firstValue("Content-Type").orElseThrow());
        assertEquals("Accept", binary.headers().firstValue("Vary").orElseThrow());
        Model fromTurtle = Rio.parse(new StringReader(turtle.body()), "",
                RDFFormat.TURTLE);
        Model fromBinary = Rio.parse(new ByteArrayInputStream(binary.body()), "",
                RDFFormat.BINARY);
        assertTrue(fromTurtle.size() > 100, "the assembly has statements: " + fromTurtle.size());
        assertTrue(Models.isomorphic(fromTurtle, fromBinary), "the same statements in both formats");
        assertTrue(fromBinary.filter(null, RDFS.LABEL, null).objects().stream()
                .anyMatch(l -> l.stringValue().equals("Operator's \"Zahnrad\" \u00e4\u00df, M6")), "the label as given");

        long before = f.size();
        HttpResponse<String> open = f.post("/repositories/kb/transactions", "application/x-www-form-urlencoded", "", null);
        assertEquals(201, open.statusCode(), open.body());
        String txn = open.headers().firstValue("Location").orElseThrow();
        HttpResponse<String> add = f.send(HttpRequest.newBuilder(URI.create(txn + "?action=ADD&context="
                + ServerFixture.enc("<urn:kb:upload:binary-test>"))).header("Content-Type", "application/x-binary-rdf")
                .PUT(HttpRequest.BodyPublishers.ofByteArray(binary.body())));
        assertEquals(200, add.statusCode(), add.body());
        assertEquals(200, f.send(HttpRequest.newBuilder(URI.create(txn + "?action=COMMIT"))
                .PUT(HttpRequest.BodyPublishers.noBody())).statusCode());
        assertEquals(before + fromTurtle.size(), f.size());
        assertEquals(204, f.update("CLEAR GRAPH <urn:kb:upload:binary-test>").statusCode());
        assertEquals(before, f.size());

        // a client that accepts neither format (only JSON, for errors) still gets Turtle
        HttpResponse<String> json = f.send(HttpRequest.newBuilder(f.uri("/import/step")).header("Content-Type", "model/step")
                .header("Accept", "application/json").POST(HttpRequest.BodyPublishers.ofByteArray(StepSamples.bytes("shaft.step"))));
        assertTrue(json.headers().firstValue("Content-Type").orElse("").startsWith("text/turtle"));
    }

    @Test
    void sameFileSameAnswerAndAFaceThatCannotBeTriangulatedIsNamed() throws Exception {
        HttpResponse<String> first = importStep("shaft.step", ""), second = importStep("shaft.step", "");
        assertEquals(first.body(), second.body());
        assertEquals("[]", first.headers().firstValue("X-Import-Warnings").orElseThrow());
        HttpResponse<String> sliver = importStep("sliver-surface-model.step", "");
        assertEquals(200, sliver.statusCode(), sliver.body());
        String warnings = sliver.headers().firstValue("X-Import-Warnings").orElseThrow();
        assertTrue(warnings.matches("\\[.*\"Face\\d+ of part \\\\\"Cube faces and a sliver\\\\\" could not be triangulated.*\\]"), warnings);
    }
}
