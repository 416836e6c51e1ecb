package local.kb.grasp.server;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** Request parameters from the query string and, for form posts, the body. */
final class Params {
    private final Map<String, List<String>> values = new LinkedHashMap<>();

    Params(Map<String, List<String>> query) {
        values.putAll(query);
    }

    Params merge(Map<String, List<String>> more) {
        more.forEach((k, v) -> values.merge(k, v, (a, b) -> {
            List<String> all = new java.util.ArrayList<>(a);
            all.addAll(b);
            return all;
        }));
        return this;
    }

    String first(String name) {
        List<String> v = values.get(name);
        return v == null || v.isEmpty() ? null : v.get(0);
    }

    List<String> all(String name) {
        return values.getOrDefault(name, List.of());
    }

    /** The parameter names, in request order. */
    java.util.Set<String> names() {
        return values.keySet();
    }

    boolean has(String name) {
        return values.containsKey(name);
    }

    /** Boolean parameter: absent → default; "true"/"false" (any case) else 400. */
    boolean bool(String name, boolean dflt) {
        String v = first(name);
        if (v == null || v.isEmpty()) return dflt;
        if (v.equalsIgnoreCase("true")) return true;
        if (v.equalsIgnoreCase("false")) return false;
        throw ApiException.badRequest("parameter '" + name + "' must be true or false, got '" + v + "'");
    }
}
