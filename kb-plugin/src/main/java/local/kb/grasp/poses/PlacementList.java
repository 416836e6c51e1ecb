package local.kb.grasp.poses;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.WeakHashMap;

import local.kb.grasp.brep.GraphAccess;

/**
 * The stable resting placements of an object ({@link RestingPlacements}), as the annotation update
 * {@code sparql/annotation/30-resting-placements.ru} reads them: computed once per query evaluation
 * and object, packed into one string ({@code kbf:restingPlacements}) that
 * {@code kbf:placementValue} reads field by field (a SPARQL function returns one value; see
 * {@link ModePlan} for the same pattern).
 */
public final class PlacementList {
    private static final Map<Object, Map<String, String>> BY_SCOPE = Collections.synchronizedMap(new WeakHashMap<>());

    private final List<RestingPlacements.Placement> placements;

    private PlacementList(List<RestingPlacements.Placement> placements) {
        this.placements = placements;
    }

    /** The packed placements of the object's shape (none for an object without triangles). */
    public static <N> String of(Object scope, GraphAccess<N> graph, N object) {
        String iri = graph.iri(object);
        if (iri == null) {
            throw new PlanningException("the object must be an IRI, not " + object);
        }
        Map<String, String> cache = BY_SCOPE.computeIfAbsent(scope, s -> new java.util.concurrent.ConcurrentHashMap<>());
        return cache.computeIfAbsent(iri, k -> {
            GraphReading<N> reading = new GraphReading<>(graph, scope);
            Map<String, double[]> faces = new LinkedHashMap<>();
            for (N f : reading.shapeFaces(object)) {
                String faceIri = graph.iri(f);
                if (faceIri != null) {
                    faces.put(faceIri, reading.face(f).triangleArray());
                }
            }
            double[] all = reading.triangles(reading.shapeFaces(object));
            if (all.length == 0) {
                return pack(List.of());
            }
            return pack(RestingPlacements.compute(all, new TriangleMesh(all).centreOfMass(), faces));
        });
    }

    static String pack(List<RestingPlacements.Placement> placements) {
        StringBuilder s = new StringBuilder("placements 1\n");
        for (RestingPlacements.Placement p : placements) {
            s.append(p.rank()).append(' ').append(p.stability()).append(' ').append(p.tippingAngle());
            for (double d : p.toTable().entries()) {
                s.append(' ').append(d);
            }
            for (String f : p.supportFaces()) {
                s.append(' ').append(f);
            }
            s.append('\n');
        }
        return s.toString();
    }

    private static final Map<String, PlacementList> PARSED = Collections.synchronizedMap(new LinkedHashMap<>(16, 0.75f, true) {
        private static final long serialVersionUID = 1L;

        @Override
        protected boolean removeEldestEntry(Map.Entry<String, PlacementList> eldest) {
            return size() > 16;
        }
    });

    public static PlacementList parse(String text) {
        return PARSED.computeIfAbsent(text, PlacementList::parseText);
    }

    private static PlacementList parseText(String text) {
        String[] lines = text.split("\n");
        if (lines.length < 1 || !lines[0].equals("placements 1")) {
            throw new IllegalArgumentException("not a list of resting placements");
        }
        List<RestingPlacements.Placement> out = new ArrayList<>();
        for (int i = 1; i < lines.length; i++) {
            String[] f = lines[i].split(" ");
            double[] m = new double[16];
            for (int k = 0; k < 16; k++) {
                m[k] = Double.parseDouble(f[3 + k]);
            }
            List<String> faces = new ArrayList<>(List.of(f).subList(19, f.length));
            out.add(new RestingPlacements.Placement(null, Rigid.of(m), faces, Double.parseDouble(f[1]),
                    Double.parseDouble(f[2]), Integer.parseInt(f[0])));
        }
        return new PlacementList(out);
    }

    /**
     * One field, as {@code kbf:placementValue(?list, name, rank?, j?)} gives it: {@code count};
     * per placement (rank from 1) {@code stability}, {@code tippingAngle}, {@code matrix} j (entry
     * 1…16 of the map into the table's frame, row-major), {@code supportFaceCount}, {@code supportFace}
     * j (an IRI). Null where there is no such value.
     */
    public Object value(String name, int[] index) {
        if (name.equals("count")) {
            return placements.size();
        }
        if (index.length < 1 || index[0] < 1 || index[0] > placements.size()) {
            return null;
        }
        RestingPlacements.Placement p = placements.get(index[0] - 1);
        int j = index.length >= 2 ? index[1] : 0;
        switch (name) {
            case "stability": return p.stability();
            case "tippingAngle": return p.tippingAngle();
            case "matrix": return j >= 1 && j <= 16 ? p.toTable().entries()[j - 1] : null;
            case "supportFaceCount": return p.supportFaces().size();
            case "supportFace": return j >= 1 && j <= p.supportFaces().size() ? new ModePlan.Iri(p.supportFaces().get(j - 1)) : null;
            default: throw new IllegalArgumentException("a resting placement has no field '" + name + "'");
        }
    }
}
