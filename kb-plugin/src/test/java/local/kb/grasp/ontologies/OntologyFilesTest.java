package local.kb.grasp.ontologies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.Reader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.Statement;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.impl.LinkedHashModel;
import org.eclipse.rdf4j.model.vocabulary.OWL;
import org.eclipse.rdf4j.model.vocabulary.RDF;
import org.eclipse.rdf4j.model.vocabulary.RDFS;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.TupleQueryResult;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.eclipse.rdf4j.rio.Rio;
import org.eclipse.rdf4j.sail.memory.MemoryStore;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** All Turtle files below ontologies/: parse, headers, declarations (no undeclared terms, no punning), store load. */
class OntologyFilesTest {
    static final Set<String> BUILTIN = Set.of(RDF.NAMESPACE, RDFS.NAMESPACE, OWL.NAMESPACE, "http://www.w3.org/2001/XMLSchema#");
    static final Path ONTOLOGIES = Path.of(System.getProperty("project.root", "..")).resolve("ontologies").toAbsolutePath().normalize();
    static final Map<Path, Model> FILES = new HashMap<>();
    static final Model ALL = new LinkedHashModel();

    @BeforeAll
    static void load() throws IOException {
        List<Path> ttl;
        try (Stream<Path> s = Files.walk(ONTOLOGIES)) {
            ttl = s.filter(p -> p.toString().endsWith(".ttl")).sorted().toList();
        }
        for (Path p : ttl) {
            try (Reader r = Files.newBufferedReader(p)) {
                Model m = Rio.parse(r, "", RDFFormat.TURTLE);
                FILES.put(p, m);
                ALL.addAll(m);
            }
        }
    }

    @Test
    void expectedFilesExist() {
        for (String f : List.of("cad.ttl", "grasping.ttl", "smerobotics.ttl", "swdl.ttl", "workcell.ttl",
                "grippers/schunk-wsg50-110.ttl", "grippers/vacuum-sc30.ttl", "parts/cube-block.ttl")) {
            assertTrue(FILES.containsKey(ONTOLOGIES.resolve(f)), f);
        }
    }

    @Test
    void everyFileHasOneOntologyHeader() {
        for (Map.Entry<Path, Model> f : FILES.entrySet()) {
            Set<Resource> onts = f.getValue().filter(null, RDF.TYPE, OWL.ONTOLOGY).subjects();
            assertEquals(1, onts.size(), f.getKey() + " owl:Ontology header");
            assertTrue(onts.iterator().next() instanceof IRI, f.getKey() + " ontology IRI");
        }
    }

    static Set<IRI> typed(IRI type) {
        Set<IRI> out = new HashSet<>();
        for (Resource r : ALL.filter(null, RDF.TYPE, type).subjects()) if (r instanceof IRI i) out.add(i);
        return out;
    }

    static boolean builtin(IRI i) { return BUILTIN.contains(i.getNamespace()); }

    @Test
    void everyUsedTermIsDeclaredOnceWithoutPunning() {
        Set<IRI> classes = typed(OWL.CLASS), objProps = typed(OWL.OBJECTPROPERTY),
                dataProps = typed(OWL.DATATYPEPROPERTY), annProps = typed(OWL.ANNOTATIONPROPERTY);
        // plain rdf:Property: docs/design.md uses swdl:jointValue with a literal (of a joint) and with a
        // value node (of a joint configuration); declared once, as neither kind of OWL property
        Set<IRI> plainProps = typed(RDF.PROPERTY);
        Set<String> problems = new TreeSet<>();
        // no IRI is declared as two kinds of entity
        List<Set<IRI>> kinds = List.of(classes, objProps, dataProps, annProps);
        for (int i = 0; i < kinds.size(); i++) {
            for (int j = i + 1; j < kinds.size(); j++) {
                for (IRI x : kinds.get(i)) if (kinds.get(j).contains(x)) problems.add("punned " + x);
            }
        }
        Set<Resource> individuals = new HashSet<>();
        for (Statement st : ALL) {
            IRI p = st.getPredicate();
            Value o = st.getObject();
            if (p.equals(RDF.TYPE)) {
                IRI t = (IRI) o;
                if (!builtin(t)) {
                    if (!classes.contains(t)) problems.add("undeclared class " + t);
                    individuals.add(st.getSubject());
                }
                continue;
            }
            if (builtin(p)) continue;
            if (objProps.contains(p)) {
                if (!(o instanceof Resource)) problems.add("object property with literal: " + st);
            } else if (dataProps.contains(p)) {
                if (!(o instanceof Literal)) problems.add("data property with resource: " + st);
            } else if (!annProps.contains(p) && !plainProps.contains(p)) {
                problems.add("undeclared property " + p);
            }
        }
        for (Resource ind : individuals) {
            if (classes.contains(ind) || objProps.contains(ind) || dataProps.contains(ind)) problems.add("punned individual " + ind);
            List<Value> types = new ArrayList<>(ALL.filter(ind, RDF.TYPE, null).objects());
            types.removeIf(t -> t.equals(OWL.NAMEDINDIVIDUAL));
            if (types.size() != 1) problems.add(ind + " has " + types.size() + " types " + types);
        }
        // objects of object properties in the data are typed individuals (no dangling references), except ontologies/classes
        for (Statement st : ALL) {
            if (objProps.contains(st.getPredicate()) && st.getObject() instanceof IRI o
                    && !individuals.contains(o) && !classes.contains(o)) {
                problems.add("dangling " + st);
            }
        }
        assertTrue(problems.isEmpty(), String.join("\n", problems.stream().limit(40).toList()));
    }

    @Test
    void capabilityClassesRequireTheirConditions() {
        String g = "http://kb.local/rest/kb/bd-thesis-dev.owl#";
        Map<String, String> expected = Map.of(
                "PlanarParallelFromOutsideGrasp", "TwoParallelPlanarFacesOutwards",
                "PlanarParallelFromInsideGrasp", "TwoParallelPlanarFacesInwards",
                "CylindricalParallelFromInsideGrasp", "CylindricalFaceInwards",
                "VShapedNotchFromOutsideGrasp", "CylindricalFaceOutwards",
                "PlanarParallelOnCylinderFromOutsideGrasp", "CylindricalFaceOutwards",
                "PlanarSurfaceVacuumSuctionGrasp", "PlanarFaceOutwards");
        String q = "PREFIX owl: <http://www.w3.org/2002/07/owl#> PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#>\n"
                + "PREFIX grasp: <" + g + ">\n"
                + "SELECT ?cap ?cond WHERE { ?cap rdfs:subClassOf ?r . ?r owl:onProperty grasp:requiresGeometricCondition ;"
                + " owl:onClass ?cond . ?cap rdfs:subClassOf+ grasp:GraspingCapability . ?cond rdfs:subClassOf grasp:GeometricCondition }";
        Map<String, String> found = new HashMap<>();
        withStore(c -> {
            try (TupleQueryResult r = c.prepareTupleQuery(q).evaluate()) {
                for (BindingSet b : r) {
                    found.put(((IRI) b.getValue("cap")).getLocalName(), ((IRI) b.getValue("cond")).getLocalName());
                }
            }
        });
        assertEquals(expected, found);
    }

    @Test
    void grippersCapabilitiesFaceListsAndValueChecks() {
        String q = """
            PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
            PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
            PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>
            PREFIX dcterms: <http://purl.org/dc/terms/>
            SELECT ?gripper ?cap ?title ?faceList ?finger ?face ?vc ?min ?max ?prop ?method ?cap2 WHERE {
              ?gripper grasp:hasGraspingCapability ?cap . ?cap dcterms:title ?title ; cad:contains ?faceList .
              ?faceList a grasp:FaceList ; cad:contains ?face ; cad:containedBy ?finger .
              ?finger smerobotics:shape/cad:contains/cad:boundedBy/cad:contains ?face .
              ?gripper (<http://kb.local/rest/kb/swdl.owl#succeedingLink>) ?finger .
              ?cap grasp:needsValueChecking ?vc . ?vc a grasp:ValueWithinRange ; grasp:rangeMin ?min ; grasp:rangeMax ?max ;
                  grasp:valueToCheckProperty ?prop .
              OPTIONAL { ?vc grasp:valueCheckFeasibilityScoreMethod ?method .
                         ?methodI grasp:hasRuleString ?rule . FILTER(STR(?methodI) = STR(?method)) }
              OPTIONAL { ?faceList grasp:cappedBy ?cap2 }
            }""";
        Map<String, Set<String>> facesPerList = new HashMap<>();
        Set<String> capped = new HashSet<>();
        Map<String, String> ranges = new HashMap<>();
        withStore(c -> {
            try (TupleQueryResult r = c.prepareTupleQuery(q).evaluate()) {
                for (BindingSet b : r) {
                    String fl = ((IRI) b.getValue("faceList")).getLocalName();
                    facesPerList.computeIfAbsent(fl, k -> new TreeSet<>()).add(b.getValue("face").stringValue());
                    if (b.hasBinding("cap2")) capped.add(fl + " " + b.getValue("cap2").stringValue());
                    ranges.put(b.getValue("vc").stringValue().replace("http://kb.local/rest/kb/bd-thesis-dev.owl#", "grasp:"), b.getValue("min").stringValue() + ".."
                            + b.getValue("max").stringValue() + " " + b.getValue("prop").stringValue()
                            + (b.hasBinding("method") ? " scored" : ""));
                }
            }
        });
        assertEquals(11, facesPerList.size(), facesPerList.toString());
        assertEquals(facesPerList.get("PlanarParallelFromOutsideGrasp-SchunkWSG50-110_FaceListFingerRight"),
                facesPerList.get("PlanarParallelOnCylinderFromOutsideGrasp-SchunkWSG50-110_FaceListFingerRight"),
                "the flat pads on a shaft are the pads of the planar grasp");
        assertEquals(Set.of("http://kb.local/rest/kb/cad/schunk-wsg50-110-finger-left.owl#Face6",
                "http://kb.local/rest/kb/cad/schunk-wsg50-110-finger-left.owl#Face7"),
                facesPerList.get("VShapedNotchFromOutsideGrasp-SchunkWSG50-110_FaceListFingerLeft"));
        assertEquals(Set.of("VShapedNotchFromOutsideGrasp-SchunkWSG50-110_FaceListFingerLeft "
                + "http://kb.local/rest/kb/cad/schunk-wsg50-110-finger-left.owl#Face8"), capped);
        String cad = "http://kb.local/rest/kb/cad.owl#";
        assertEquals(Map.of(
                "grasp:SchunkWSG50-110Gearbox_PlanarClosingRange", "0.0..110.0 " + cad + "distanceEuclidean scored",
                "grasp:SchunkWSG50-110Gearbox_PlanarOpeningRange", "20.0..130.0 " + cad + "distanceEuclidean scored",
                "grasp:SchunkWSG50-110Gearbox_CylindricalOpeningRange", "8.0..63.0 " + cad + "radius scored",
                // the notch: 90°, 5 mm deep, its flanks meeting the inner face at ±5 mm: a shaft stays clear of the
                // other finger only when r·√2 > 5 (r > 3.54 mm)
                "grasp:SchunkWSG50-110Gearbox_VShapedNotchClosingRange", "3.6..30.0 " + cad + "radius scored",
                // flat pads on a shaft: its diameter within the jaw's 0–110 mm (r from 0.5 mm up)
                "grasp:SchunkWSG50-110Gearbox_PadsOnCylinderClosingRange", "0.5..55.0 " + cad + "radius scored",
                "grasp:VacuumGripperSC30_SuctionAreaRange", "706.858347..1000000.0 " + cad + "area"), ranges);
    }

    @Test
    void feasibilityRuleStringRunsInTheStore() {
        String rule = ALL.filter(null, org.eclipse.rdf4j.model.impl.SimpleValueFactory.getInstance()
                .createIRI("http://kb.local/rest/kb/bd-thesis-dev.owl#hasRuleString"), null)
                .objects().iterator().next().stringValue();
        String gc = "http://kb.local/rest/kb/bd-thesis-dev.owl#TestCondition";
        String vc = "http://kb.local/rest/kb/bd-thesis-dev.owl#SchunkWSG50-110Gearbox_PlanarClosingRange";
        String q = rule.replace("$REPLACE$", "(<" + gc + "> <" + vc + ">)");
        withStore(c -> {
            c.prepareUpdate("INSERT DATA { <" + gc + "> <http://kb.local/rest/kb/cad.owl#distanceEuclidean> 50.0 }").execute();
            try (TupleQueryResult r = c.prepareTupleQuery(q).evaluate()) {
                BindingSet b = r.next();
                assertEquals(1 - 5.0 / 55, ((Literal) b.getValue("feasibilityScore")).doubleValue(), 1e-9);
                assertFalse(r.hasNext());
            }
        });
    }

    @Test
    void workcellChainReachesBothGrippersAndEveryNodeHasAMatrix() {
        String q = """
            PREFIX swdl: <http://kb.local/rest/kb/swdl.owl#>
            PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
            SELECT ?node (COUNT(?a) AS ?n) WHERE {
              <http://kb.local/rest/kb/workcell.owl#DemoWorkcell> (swdl:succeedingJoint|swdl:succeedingLink)+ ?node .
              OPTIONAL { ?node swdl:transformation ?t . ?t a cad:TransformationMatrix ; ?p ?a .
                         FILTER(STRSTARTS(STR(?p), STR(cad:a))) }
            } GROUP BY ?node""";
        Map<String, Integer> nodes = new HashMap<>();
        withStore(c -> {
            try (TupleQueryResult r = c.prepareTupleQuery(q).evaluate()) {
                for (BindingSet b : r) nodes.put(((IRI) b.getValue("node")).getLocalName(), ((Literal) b.getValue("n")).intValue());
            }
        });
        for (String n : List.of("SchunkWSG50-110Gearbox", "SchunkWSG50-110Gearbox_FingerLeft",
                "SchunkWSG50-110Gearbox_FingerRight", "SchunkWSG50-110Gearbox_Body", "VacuumGripperSC30",
                "VacuumGripperSC30_SuctionCup", "VacuumGripperSC30_Body", "Flange", "ToolStation")) {
            assertTrue(nodes.containsKey(n), n + " in chain " + nodes.keySet());
        }
        nodes.forEach((n, count) -> assertEquals(16, count, n + " has a 4x4 matrix"));
    }

    interface ConnectionUser { void use(RepositoryConnection c); }

    static void withStore(ConnectionUser u) {
        SailRepository repo = new SailRepository(new MemoryStore());
        try (RepositoryConnection c = repo.getConnection()) {
            c.add(ALL);
            u.use(c);
        } finally {
            repo.shutDown();
        }
    }

    @Test
    void allFilesLoadIntoAMemoryStore() {
        withStore(c -> assertEquals(ALL.size(), c.size()));
    }
}
