package local.kb.grasp.server;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;

/**
 * Picks a response format from the Accept header (RFC 9110 §12.5.1): each offer gets the quality of the
 * most specific media range that matches it ({@code type/subtype} over {@code type/*} over {@code *}/{@code *}),
 * and the offer with the highest quality wins. Among equal qualities a format the client named beats one it
 * only reached through a wildcard, then a lossless format beats a lossy one (CSV drops datatypes and
 * language tags: RDF4J's client lists CSV, JSON and XML at the same q), then the client's order decides,
 * then the server's.
 */
final class ContentNegotiation {
    private ContentNegotiation() {
    }

    /**
     * A format the server can produce: the MIME types it answers to (first = the one sent), a value, and
     * whether it carries every term exactly (datatypes, language tags, IRIs vs. strings).
     */
    record Offer<T>(List<String> mimeTypes, T value, boolean lossless) {
        Offer(List<String> mimeTypes, T value) {
            this(mimeTypes, value, true);
        }

        String contentType() {
            return mimeTypes.get(0);
        }
    }

    private record Range(String type, double q, int order) {
        /** 3 = exact type, 2 = {@code type/*}, 1 = {@code *}/{@code *}, 0 = no match. */
        int specificity(String mime) {
            if (type.equals("*/*") || type.equals("*")) return 1;
            if (type.endsWith("/*")) return mime.startsWith(type.substring(0, type.length() - 1)) ? 2 : 0;
            return mime.equals(type) ? 3 : 0;
        }
    }

    /** How well one offer fits the header. */
    private record Fit(double q, int specificity, int order) {
    }

    /**
     * The best offer for {@code accept}; the first offer is the default (absent header, {@code *}/{@code *}).
     * Empty when the client accepts none of them.
     */
    static <T> Optional<Offer<T>> choose(String accept, List<Offer<T>> offers) {
        if (accept == null || accept.isBlank()) return Optional.of(offers.get(0));
        List<Range> ranges = parse(accept);
        Offer<T> best = null;
        Fit bestFit = null;
        for (Offer<T> offer : offers) {
            Fit fit = fit(ranges, offer);
            if (fit == null || fit.q <= 0) continue;
            if (best == null || better(fit, offer, bestFit, best)) {
                best = offer;
                bestFit = fit;
            }
        }
        return Optional.ofNullable(best);
    }

    /** True when {@code a} is preferred over {@code b} (ties keep {@code b}: the server's order). */
    private static boolean better(Fit fa, Offer<?> a, Fit fb, Offer<?> b) {
        if (fa.q != fb.q) return fa.q > fb.q;
        boolean named = fa.specificity == 3, namedB = fb.specificity == 3;
        if (named != namedB) return named;
        if (a.lossless() != b.lossless()) return a.lossless();
        return fa.order < fb.order;
    }

    /** The quality the header gives an offer: that of the most specific range matching one of its types. */
    private static Fit fit(List<Range> ranges, Offer<?> offer) {
        Fit best = null;
        for (String m : offer.mimeTypes()) {
            String mime = m.toLowerCase(Locale.ROOT);
            Range match = null;
            int spec = 0;
            for (Range r : ranges) {
                int s = r.specificity(mime);
                if (s > spec || (s == spec && s > 0 && r.q > match.q)) {
                    match = r;
                    spec = s;
                }
            }
            if (match == null) continue;
            Fit f = new Fit(match.q, spec, match.order);
            if (best == null || f.q > best.q || (f.q == best.q && f.specificity > best.specificity)) best = f;
        }
        return best;
    }

    private static List<Range> parse(String accept) {
        List<Range> ranges = new ArrayList<>();
        String[] parts = accept.split(",");
        for (int i = 0; i < parts.length; i++) {
            String[] bits = parts[i].split(";");
            String type = bits[0].trim().toLowerCase(Locale.ROOT);
            if (type.isEmpty()) continue;
            double q = 1.0;
            for (int j = 1; j < bits.length; j++) {
                String p = bits[j].trim();
                if (p.startsWith("q=") || p.startsWith("Q=")) {
                    try {
                        q = Double.parseDouble(p.substring(2).trim());
                    } catch (NumberFormatException e) {
                        q = 0;
                    }
                }
            }
            ranges.add(new Range(type, q, i));
        }
        return ranges;
    }

    /** True when the client's most preferred media type is a JSON one (errors are then answered in JSON). */
    static boolean prefersJson(String accept) {
        if (accept == null || accept.isBlank()) return false;
        Range top = null;
        for (Range r : parse(accept)) {
            if (r.q > 0 && (top == null || r.q > top.q)) top = r;
        }
        return top != null && top.type.contains("json");
    }

    static <T> Offer<T> chooseOr406(String accept, List<Offer<T>> offers) {
        return choose(accept, offers).orElseThrow(() -> new ApiException(406,
                "none of the accepted formats (" + accept + ") can be produced; available: "
                        + String.join(", ", offers.stream().map(Offer::contentType).toList())));
    }
}
