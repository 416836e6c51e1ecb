package local.kb.grasp.poses;

import java.util.ArrayList;
import java.util.List;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.query.BindingSet;

/**
 * The tests' own geometry, written apart from the planner (which uses separating axes and a
 * hierarchy): triangles read straight from the OntoBREP triples, an edge-crossing test for
 * penetration, ray parity for containment, plain loops.
 */
final class IndependentGeometry {
    /** Touching is no collision: an edge must cross a triangle's plane by more than this (mm). */
    static final double EPS = 1e-6;

    private IndependentGeometry() {}

    /** Triangles (each {p1, p2, p3}) of the shape of an object or link, or of one face. */
    static List<double[][]> triangles(PlanningStore kb, String owner, boolean isFace) {
        String start = isFace ? "BIND (<" + owner + "> AS ?face)"
                : "<" + owner + "> smerobotics:shape/cad:contains/cad:boundedBy/cad:contains ?face .";
        List<double[][]> out = new ArrayList<>();
        for (BindingSet b : kb.select("""
                PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
                PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>
                SELECT ?x1 ?y1 ?z1 ?x2 ?y2 ?z2 ?x3 ?y3 ?z3 WHERE {
                """ + start + """
                  ?face cad:triangulatedBy/cad:contains ?t .
                  ?t cad:firstNode ?p1 ; cad:secondNode ?p2 ; cad:thirdNode ?p3 .
                  ?p1 cad:x ?x1 ; cad:y ?y1 ; cad:z ?z1 . ?p2 cad:x ?x2 ; cad:y ?y2 ; cad:z ?z2 .
                  ?p3 cad:x ?x3 ; cad:y ?y3 ; cad:z ?z3 .
                }""")) {
            out.add(new double[][] {
                {d(b, "x1"), d(b, "y1"), d(b, "z1")}, {d(b, "x2"), d(b, "y2"), d(b, "z2")}, {d(b, "x3"), d(b, "y3"), d(b, "z3")}});
        }
        return out;
    }

    static double d(BindingSet b, String name) {
        return ((Literal) b.getValue(name)).doubleValue();
    }

    static double[] apply(double[] m, double[] p) {
        return new double[] {
            m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3],
            m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7],
            m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11]};
    }

    static double[] rotate(double[] m, double[] d) {
        return new double[] {m[0] * d[0] + m[1] * d[1] + m[2] * d[2], m[4] * d[0] + m[5] * d[1] + m[6] * d[2],
            m[8] * d[0] + m[9] * d[1] + m[10] * d[2]};
    }

    static List<double[][]> placed(double[] m, List<double[][]> tris, double[] shift) {
        List<double[][]> out = new ArrayList<>(tris.size());
        for (double[][] t : tris) {
            double[][] p = new double[3][];
            for (int i = 0; i < 3; i++) {
                p[i] = add(apply(m, t[i]), shift);
            }
            out.add(p);
        }
        return out;
    }

    static double[] add(double[] a, double[] b) {
        return new double[] {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
    }

    static double[] sub(double[] a, double[] b) {
        return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    static double[] scale(double[] a, double s) {
        return new double[] {a[0] * s, a[1] * s, a[2] * s};
    }

    static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    static double norm(double[] a) {
        return Math.sqrt(dot(a, a));
    }

    static double[] normal(double[][] t) {
        double[] n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
        return scale(n, 1 / norm(n));
    }

    /** Whether some edge of either triangle passes through the other's interior (penetration, not touching). */
    static boolean penetrate(double[][] a, double[][] b) {
        if (!boxesOverlap(a, b)) {
            return false;
        }
        for (int i = 0; i < 3; i++) {
            if (segmentCrosses(a[i], a[(i + 1) % 3], b) || segmentCrosses(b[i], b[(i + 1) % 3], a)) {
                return true;
            }
        }
        return false;
    }

    private static boolean boxesOverlap(double[][] a, double[][] b) {
        for (int k = 0; k < 3; k++) {
            double amin = Math.min(a[0][k], Math.min(a[1][k], a[2][k])), amax = Math.max(a[0][k], Math.max(a[1][k], a[2][k]));
            double bmin = Math.min(b[0][k], Math.min(b[1][k], b[2][k])), bmax = Math.max(b[0][k], Math.max(b[1][k], b[2][k]));
            if (amax < bmin - EPS || bmax < amin - EPS) {
                return false;
            }
        }
        return true;
    }

    /** The segment p–q crosses the triangle's plane strictly and at a point strictly inside it. */
    private static boolean segmentCrosses(double[] p, double[] q, double[][] t) {
        double[] n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
        double len = norm(n);
        if (len < 1e-12) {
            return false;
        }
        n = scale(n, 1 / len);
        double dp = dot(n, sub(p, t[0])), dq = dot(n, sub(q, t[0]));
        if (!((dp > EPS && dq < -EPS) || (dp < -EPS && dq > EPS))) {
            return false;
        }
        double s = dp / (dp - dq);
        double[] x = add(p, scale(sub(q, p), s));
        return strictlyInside(x, t, n);
    }

    private static boolean strictlyInside(double[] x, double[][] t, double[] n) {
        for (int i = 0; i < 3; i++) {
            double[] e = sub(t[(i + 1) % 3], t[i]);
            double[] inward = cross(n, e);
            double dist = dot(inward, sub(x, t[i])) / norm(inward);
            if (dist <= EPS) {
                return false;
            }
        }
        return true;
    }

    /** Ray parity (a ray in a direction no demo part's edge lies along). */
    static boolean inside(double[] p, List<double[][]> mesh) {
        double[] dir = {0.4472, 0.5345, 0.7171};
        int crossings = 0;
        for (double[][] t : mesh) {
            double[] n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
            double denom = dot(n, dir);
            if (Math.abs(denom) < 1e-14) {
                continue;
            }
            double s = dot(n, sub(t[0], p)) / denom;
            if (s <= 0) {
                continue;
            }
            double[] x = add(p, scale(dir, s));
            double[] un = scale(n, 1 / norm(n));
            boolean in = true;
            for (int i = 0; i < 3 && in; i++) {
                double[] inward = cross(un, sub(t[(i + 1) % 3], t[i]));
                in = dot(inward, sub(x, t[i])) >= 0;
            }
            if (in) {
                crossings++;
            }
        }
        return crossings % 2 == 1;
    }

    /** A point just inside a closed, outward-wound mesh: behind the centroid of its largest triangle. */
    static double[] innerPoint(List<double[][]> mesh) {
        double[][] best = mesh.get(0);
        double bestArea = 0;
        for (double[][] t : mesh) {
            double a = norm(cross(sub(t[1], t[0]), sub(t[2], t[0])));
            if (a > bestArea) {
                bestArea = a;
                best = t;
            }
        }
        double[] c = scale(add(best[0], add(best[1], best[2])), 1.0 / 3);
        return sub(c, scale(normal(best), 0.01));
    }

    static double minZ(List<double[][]> mesh) {
        double z = Double.POSITIVE_INFINITY;
        for (double[][] t : mesh) {
            for (double[] p : t) {
                z = Math.min(z, p[2]);
            }
        }
        return z;
    }

    /** The first collision of the placed link with the part or the table, or null. */
    static String collision(List<double[][]> link, List<double[][]> part, double table) {
        if (minZ(link) < table - EPS) {
            return "table";
        }
        for (double[][] a : link) {
            for (double[][] b : part) {
                if (penetrate(a, b)) {
                    return "part";
                }
            }
        }
        if (inside(innerPoint(link), part) || inside(innerPoint(part), link)) {
            return "containment";
        }
        return null;
    }

    /** Points spread over a triangle (a barycentric grid, edges included). */
    static List<double[]> samples(double[][] t, int n) {
        List<double[]> out = new ArrayList<>();
        for (int i = 0; i <= n; i++) {
            for (int j = 0; i + j <= n; j++) {
                double a = (double) i / n, b = (double) j / n, c = 1 - a - b;
                out.add(add(add(scale(t[0], a), scale(t[1], b)), scale(t[2], c)));
            }
        }
        return out;
    }

    /** Whether the point, projected along {@code n}, lies strictly inside the triangle. */
    static boolean overTriangle(double[] x, double[][] t, double[] n, double margin) {
        for (int i = 0; i < 3; i++) {
            double[] inward = cross(n, sub(t[(i + 1) % 3], t[i]));
            double len = norm(inward);
            if (len < 1e-12) {
                return false;
            }
            if (dot(inward, sub(x, t[i])) / len <= margin) {
                return false;
            }
        }
        return true;
    }
}
