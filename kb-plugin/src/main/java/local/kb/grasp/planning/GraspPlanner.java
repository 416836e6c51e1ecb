package local.kb.grasp.planning;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.OptionalDouble;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.query.BindingSet;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;

import local.kb.grasp.sparql.SparqlFiles;

/**
 * The grasp planner's client side, as the GUI runs it (thesis 5.1.2.3–5.1.2.4): the
 * matching query, then the feasibility rules fetched from the store and run on the
 * matches that passed their checks, then grouping and ranking. All knowledge stays in
 * the store; this class only assembles rows into grasp modes.
 */
public final class GraspPlanner {
    private static final String REPLACE_SLOT = "$REPLACE$";

    private final RepositoryConnection connection;
    private final SparqlFiles files;

    public GraspPlanner(RepositoryConnection connection, SparqlFiles files) {
        this.connection = connection;
        this.files = files;
    }

    /** All matches, valid ones first by descending score, then invalid ones. */
    public List<GraspMode> plan(String objectIri, String gripperIri) {
        String query = SparqlFiles.appendValues(files.read("planning/matches.rq"), "(?object ?gripper)",
                List.of("(" + SparqlFiles.iri(objectIri) + " " + SparqlFiles.iri(gripperIri) + ")"));
        Map<String, MatchBuilder> matches = new LinkedHashMap<>();
        for (BindingSet row : QueryResults.asList(connection.prepareTupleQuery(query).evaluate())) {
            String capability = row.getValue("graspCapI").stringValue();
            String condition = row.getValue("geoCondI").stringValue();
            matches.computeIfAbsent(capability + " " + condition,
                    k -> new MatchBuilder(capability, row.getValue("graspCapClass").stringValue(),
                            condition, row.getValue("matchingGeoCond").stringValue()))
                    .add(row);
        }
        Map<String, Set<String>> faces = facesOfConditions(objectIri);
        matches.values().forEach(m -> m.faces.addAll(faces.getOrDefault(m.condition, Set.of())));
        Map<String, Double> scores = feasibilityScores(matches.values());
        return matches.values().stream()
                .map(m -> m.build(scores))
                .sorted(RANKING)
                .collect(Collectors.toList());
    }

    /**
     * Plans and stores the grasp modes and poses of the object with the gripper
     * ({@code sparql/planning/plan.ru}): replaces that pair's earlier result. Read them back with
     * {@code planning/grasps.rq} (robot programs) or {@code planning/modes.rq} and
     * {@code planning/poses.rq} (the GUI).
     */
    public void planPoses(String objectIri, String gripperIri) {
        connection.prepareUpdate(planUpdate(files, objectIri, gripperIri)).execute();
    }

    /** The text of plan.ru restricted to one object and gripper, as a client sends it. */
    public static String planUpdate(SparqlFiles files, String objectIri, String gripperIri) {
        return SparqlFiles.restrictRows(files.read("planning/plan.ru"), "(?object ?gripper)",
                List.of("(" + SparqlFiles.iri(objectIri) + " " + SparqlFiles.iri(gripperIri) + ")"));
    }

    /** Valid before invalid; higher score first; unscored after scored; then by IRIs for a stable order. */
    static final Comparator<GraspMode> RANKING = Comparator
            .comparing((GraspMode m) -> !m.valid())
            .thenComparing(m -> m.score().isPresent() ? -m.score().getAsDouble() : Double.POSITIVE_INFINITY)
            .thenComparing(GraspMode::capability)
            .thenComparing(GraspMode::condition);

    /** condition IRI → its faces, from the annotation's conditions query */
    private Map<String, Set<String>> facesOfConditions(String objectIri) {
        String query = SparqlFiles.appendValues(files.read("annotation/conditions.rq"), "?object",
                List.of(SparqlFiles.iri(objectIri)));
        Map<String, Set<String>> faces = new LinkedHashMap<>();
        for (BindingSet row : QueryResults.asList(connection.prepareTupleQuery(query).evaluate())) {
            faces.computeIfAbsent(row.getValue("geoCondI").stringValue(), k -> new TreeSet<>())
                    .add(row.getValue("face").stringValue());
        }
        return faces;
    }

    /** Runs each method's rule string once for all its (condition, value check) pairs. */
    private Map<String, Double> feasibilityScores(Iterable<MatchBuilder> matches) {
        Map<String, Set<String>> pairsByMethod = new LinkedHashMap<>();
        for (MatchBuilder match : matches) {
            if (match.valid()) {
                match.scoredChecks.forEach((check, method) -> pairsByMethod
                        .computeIfAbsent(method, k -> new TreeSet<>())
                        .add("(" + SparqlFiles.iri(match.condition) + " " + SparqlFiles.iri(check) + ")"));
            }
        }
        Map<String, Double> scores = new LinkedHashMap<>();
        if (pairsByMethod.isEmpty()) {
            return scores;
        }
        String methodsQuery = SparqlFiles.appendValues(files.read("planning/feasibility-methods.rq"), "?method",
                pairsByMethod.keySet().stream().map(SparqlFiles::iri).collect(Collectors.toList()));
        for (BindingSet method : QueryResults.asList(connection.prepareTupleQuery(methodsQuery).evaluate())) {
            String rule = method.getValue("ruleString").stringValue();
            String rows = String.join(" ", pairsByMethod.get(method.getValue("method").stringValue()));
            for (BindingSet score : QueryResults.asList(
                    connection.prepareTupleQuery(rule.replace(REPLACE_SLOT, rows)).evaluate())) {
                scores.put(key(score.getValue("geoCondI").stringValue(), score.getValue("valueWithinRange").stringValue()),
                        ((Literal) score.getValue("feasibilityScore")).doubleValue());
            }
        }
        return scores;
    }

    private static String key(String condition, String valueCheck) {
        return condition + " " + valueCheck;
    }

    /** Collects the rows of one (capability, condition) match. */
    private static final class MatchBuilder {
        final String capability;
        final String capabilityClass;
        final String condition;
        final String conditionClass;
        final Set<String> faces = new TreeSet<>();
        final Set<String> reasons = new LinkedHashSet<>();
        /** value check IRI → feasibility method IRI, for checks that name one */
        final Map<String, String> scoredChecks = new LinkedHashMap<>();

        MatchBuilder(String capability, String capabilityClass, String condition, String conditionClass) {
            this.capability = capability;
            this.capabilityClass = capabilityClass;
            this.condition = condition;
            this.conditionClass = conditionClass;
        }

        void add(BindingSet row) {
            Value noGraspFace = row.getValue("noGraspFace");
            if (noGraspFace != null) {
                reasons.add("face " + noGraspFace.stringValue() + " is noGrasp");
            }
            Value check = row.getValue("valueCheckingType");
            if (check == null) {
                return; // the capability has no value checks
            }
            if (!((Literal) row.getValue("valueCheckPasses")).booleanValue()) {
                String parameter = row.getValue("valueToCheckProperty").stringValue();
                Value value = row.getValue("geoCondParamValue");
                String range = "[" + row.getValue("rangeMin").stringValue() + ", " + row.getValue("rangeMax").stringValue() + "]";
                reasons.add(value == null
                        ? check.stringValue() + ": " + parameter + " is missing (range " + range + ")"
                        : check.stringValue() + ": " + parameter + " = " + value.stringValue() + " is outside " + range);
            }
            Value method = row.getValue("valueCheckFeasibilityScoreMethod");
            if (method != null) {
                scoredChecks.put(check.stringValue(), method.stringValue());
            }
        }

        boolean valid() {
            return reasons.isEmpty();
        }

        GraspMode build(Map<String, Double> scores) {
            OptionalDouble score = valid()
                    ? scoredChecks.keySet().stream()
                            .map(check -> scores.get(key(condition, check)))
                            .filter(s -> s != null)
                            .mapToDouble(Double::doubleValue)
                            .average()
                    : OptionalDouble.empty();
            return new GraspMode(capability, capabilityClass, condition, conditionClass, Set.copyOf(faces),
                    valid(), List.copyOf(new ArrayList<>(reasons)), score);
        }
    }
}
