package local.kb.grasp.parts;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * Parametric solids as {@link Brep}s: boxes, cylinders, rings, stepped shafts, regular prisms and the
 * demo parts of docs/demo-parts.md (face order and reversed faces exactly as specified there).
 * A face is reversed (surface normal into the material, hasForwardOrientation false) when its
 * 1-based number is in {@code reversed}.
 */
public final class Solids {
    private Solids() {}

    private static Vec3 v(double x, double y, double z) { return new Vec3(x, y, z); }

    // ------------------------------------------------------------------ generic solids

    /** Box [x0,x1]×[y0,y1]×[z0,z1]; faces: 1 z=z0, 2 z=z1, 3 x=x0, 4 x=x1, 5 y=y0, 6 y=y1. */
    public static Brep box(double x0, double x1, double y0, double y1, double z0, double z1, Set<Integer> reversed) {
        Brep b = new Brep();
        box(b, x0, x1, y0, y1, z0, z1, reversed);
        return b;
    }

    static void box(Brep b, double x0, double x1, double y0, double y1, double z0, double z1, Set<Integer> rev) {
        b.polygonFace(Vec3.Z.neg(), rev.contains(1), v(x0, y0, z0), v(x1, y0, z0), v(x1, y1, z0), v(x0, y1, z0));
        b.polygonFace(Vec3.Z, rev.contains(2), v(x0, y0, z1), v(x1, y0, z1), v(x1, y1, z1), v(x0, y1, z1));
        b.polygonFace(Vec3.X.neg(), rev.contains(3), v(x0, y0, z0), v(x0, y1, z0), v(x0, y1, z1), v(x0, y0, z1));
        b.polygonFace(Vec3.X, rev.contains(4), v(x1, y0, z0), v(x1, y1, z0), v(x1, y1, z1), v(x1, y0, z1));
        b.polygonFace(Vec3.Y.neg(), rev.contains(5), v(x0, y0, z0), v(x1, y0, z0), v(x1, y0, z1), v(x0, y0, z1));
        b.polygonFace(Vec3.Y, rev.contains(6), v(x0, y1, z0), v(x1, y1, z0), v(x1, y1, z1), v(x0, y1, z1));
    }

    /** Cylinder of radius r, axis z through (cx,cy), z ∈ [z0,z1]; faces: 1 lateral, 2 disc z0, 3 disc z1. */
    public static Brep cylinder(double cx, double cy, double r, double z0, double z1, Set<Integer> reversed) {
        Brep b = new Brep();
        Brep.Edge c0 = circleZ(b, cx, cy, r, z0), c1 = circleZ(b, cx, cy, r, z1);
        lateral(b, cx, cy, r, z0, z1, c0, c1, true);
        b.planarFace(Vec3.Z.neg(), reversed.contains(2), v(cx, cy, z0), List.of(List.of(c0)));
        b.planarFace(Vec3.Z, reversed.contains(3), v(cx, cy, z1), List.of(List.of(c1)));
        return b;
    }

    /**
     * Ring (annulus extruded along z) about the z axis; faces: 1 outer cylinder, 2 inner cylinder (bore),
     * 3 annulus z0, 4 annulus z1.
     */
    public static Brep ring(double rOuter, double rInner, double z0, double z1, Set<Integer> reversed) {
        return ring(new Brep(), rOuter, rInner, z0, z1, reversed);
    }

    /** {@link #ring} into {@code b} (e.g. a Brep with finer circles). */
    public static Brep ring(Brep b, double rOuter, double rInner, double z0, double z1, Set<Integer> reversed) {
        Brep.Edge o0 = circleZ(b, 0, 0, rOuter, z0), o1 = circleZ(b, 0, 0, rOuter, z1);
        Brep.Edge i0 = circleZ(b, 0, 0, rInner, z0), i1 = circleZ(b, 0, 0, rInner, z1);
        lateral(b, 0, 0, rOuter, z0, z1, o0, o1, true);
        lateral(b, 0, 0, rInner, z0, z1, i0, i1, false);
        b.planarFace(Vec3.Z.neg(), reversed.contains(3), v(0, 0, z0), List.of(List.of(o0), List.of(i0)));
        b.planarFace(Vec3.Z, reversed.contains(4), v(0, 0, z1), List.of(List.of(o1), List.of(i1)));
        return b;
    }

    /**
     * A flanged shaft about the z axis: flange radius rf for z ∈ [0,hf], shaft radius rs (&lt; rf) for
     * z ∈ [hf,hTotal]; faces: 1 disc z=0, 2 flange cylinder, 3 annulus z=hf, 4 shaft cylinder, 5 disc z=hTotal.
     */
    public static Brep flangedShaft(double rf, double hf, double rs, double hTotal, Set<Integer> reversed) {
        Brep b = new Brep();
        Brep.Edge f0 = circleZ(b, 0, 0, rf, 0), f1 = circleZ(b, 0, 0, rf, hf);
        Brep.Edge s0 = circleZ(b, 0, 0, rs, hf), s1 = circleZ(b, 0, 0, rs, hTotal);
        b.planarFace(Vec3.Z.neg(), reversed.contains(1), v(0, 0, 0), List.of(List.of(f0)));
        lateral(b, 0, 0, rf, 0, hf, f0, f1, true);
        b.planarFace(Vec3.Z, reversed.contains(3), v(0, 0, hf), List.of(List.of(f1), List.of(s0)));
        lateral(b, 0, 0, rs, hf, hTotal, s0, s1, true);
        b.planarFace(Vec3.Z, reversed.contains(5), v(0, 0, hTotal), List.of(List.of(s1)));
        return b;
    }

    /**
     * A regular prism: a regular polygon with {@code sides} corners on a circle of {@code radius} about the
     * z axis (first corner on +x), z ∈ [0,height]. Faces: 1 bottom (−z), 2 top (+z), 3… the sides in
     * counter-clockwise order, side k between corners k−1 and k. All faces forward.
     */
    public static Brep regularPrism(int sides, double radius, double height) {
        if (sides < 3) throw new IllegalArgumentException("a prism needs at least 3 sides");
        Brep b = new Brep();
        Vec3[] lo = new Vec3[sides], hi = new Vec3[sides];
        for (int i = 0; i < sides; i++) {
            double t = 2 * Math.PI * i / sides;
            lo[i] = v(radius * Math.cos(t), radius * Math.sin(t), 0).rounded();
            hi[i] = v(lo[i].x(), lo[i].y(), height);
        }
        b.polygonFace(Vec3.Z.neg(), false, lo);
        b.polygonFace(Vec3.Z, false, hi);
        for (int i = 0; i < sides; i++) {
            int j = (i + 1) % sides;
            Vec3 mid = lo[i].add(lo[j]).scale(0.5);
            Vec3 n = v(mid.x(), mid.y(), 0).normalize();
            b.polygonFace(n, false, lo[i], lo[j], hi[j], hi[i]);
        }
        return b;
    }

    /** Convenience for the benchmark: the Turtle of a regular prism part {@code grasp:<name>} in cad/<stem>.owl. */
    public static String regularPrismTurtle(String name, int sides, double radius, double height) {
        return OntoBrepWriter.partDocument(name, name, stem(name), regularPrism(sides, radius, height));
    }

    /** "RegularPrism6" → "regular-prism6": the file stem/namespace used for a generated object name. */
    public static String stem(String name) {
        return name.replaceAll("([a-z0-9])([A-Z])", "$1-$2").toLowerCase();
    }

    // ------------------------------------------------------------------ helpers

    static Brep.Edge circleZ(Brep b, double cx, double cy, double r, double z) {
        return b.circle(v(cx, cy, z), Vec3.Z, Vec3.X, r);
    }

    /** Full lateral cylinder face between two circles made by {@link #circleZ}, with the seam at +x. */
    static Brep.Face lateral(Brep b, double cx, double cy, double r, double z0, double z1,
                             Brep.Edge c0, Brep.Edge c1, boolean outward) {
        Brep.Edge seam = b.line(v(cx + r, cy, z0), v(cx + r, cy, z1));
        return b.cylindricalFace(v(cx, cy, z0), Vec3.Z, Vec3.X, r, outward, c0, c1, seam);
    }

    static List<Brep.Edge> lines(Brep b, Vec3... corners) {
        List<Brep.Edge> loop = new ArrayList<>();
        for (int i = 0; i < corners.length; i++) loop.add(b.line(corners[i], corners[(i + 1) % corners.length]));
        return loop;
    }

    // ------------------------------------------------------------------ demo parts (docs/demo-parts.md)

    public static Brep cubeBlock() {
        return box(0, 50, 0, 50, 0, 50, Set.of(2, 4));
    }

    public static Brep cylinderBasic() {
        return cylinder(0, 0, 20, 0, 50, Set.of(3));
    }

    public static Brep bearingRing() {
        return ring(30, 20, 0, 15, Set.of(4));
    }

    public static Brep flangedShaft() {
        return flangedShaft(30, 10, 10, 70, Set.of(5));
    }

    public static Brep slottedBlock() {
        Brep b = new Brep();
        b.polygonFace(Vec3.Z.neg(), false, v(0, 0, 0), v(60, 0, 0), v(60, 40, 0), v(0, 40, 0));
        b.polygonFace(Vec3.Z, false, v(0, 0, 30), v(25, 0, 30), v(25, 40, 30), v(0, 40, 30));
        b.polygonFace(Vec3.Z, true, v(35, 0, 30), v(60, 0, 30), v(60, 40, 30), v(35, 40, 30));
        b.polygonFace(Vec3.Z, false, v(25, 0, 15), v(35, 0, 15), v(35, 40, 15), v(25, 40, 15));
        b.polygonFace(Vec3.X, false, v(25, 0, 15), v(25, 40, 15), v(25, 40, 30), v(25, 0, 30));
        b.polygonFace(Vec3.X.neg(), false, v(35, 0, 15), v(35, 40, 15), v(35, 40, 30), v(35, 0, 30));
        b.polygonFace(Vec3.X.neg(), false, v(0, 0, 0), v(0, 40, 0), v(0, 40, 30), v(0, 0, 30));
        b.polygonFace(Vec3.X, true, v(60, 0, 0), v(60, 40, 0), v(60, 40, 30), v(60, 0, 30));
        for (double y : new double[] {0, 40}) {
            b.polygonFace(y == 0 ? Vec3.Y.neg() : Vec3.Y, false,
                    v(0, y, 0), v(60, y, 0), v(60, y, 30), v(35, y, 30), v(35, y, 15), v(25, y, 15),
                    v(25, y, 30), v(0, y, 30));
        }
        return b;
    }

    public static Brep graspDevObj() {
        Brep b = new Brep();
        double h = 30;
        Vec3 arcX = Vec3.Y.neg(); // arc angle 0 at (60,0), π/2 at (80,20), π at (60,40)
        Brep.Edge[] arc = new Brep.Edge[2], bore = new Brep.Edge[2];
        List<List<Brep.Edge>> caps = new ArrayList<>();
        for (int k = 0; k < 2; k++) {
            double z = k * h;
            arc[k] = b.arc(v(60, 20, z), Vec3.Z, arcX, 20, 0, Math.PI);
            bore[k] = circleZ(b, 15, 20, 8, z);
            List<Brep.Edge> outline = List.of(b.line(v(0, 0, z), v(60, 0, z)), arc[k],
                    b.line(v(60, 40, z), v(0, 40, z)), b.line(v(0, 40, z), v(0, 0, z)));
            List<Brep.Edge> window = lines(b, v(30, 10, z), v(50, 10, z), v(50, 30, z), v(30, 30, z));
            caps.add(outline);
            caps.add(List.of(bore[k]));
            caps.add(window);
        }
        b.planarFace(Vec3.Z.neg(), false, null, caps.subList(0, 3));
        b.planarFace(Vec3.Z, true, null, caps.subList(3, 6));
        b.polygonFace(Vec3.X.neg(), false, v(0, 0, 0), v(0, 40, 0), v(0, 40, h), v(0, 0, h));
        b.polygonFace(Vec3.Y.neg(), false, v(0, 0, 0), v(60, 0, 0), v(60, 0, h), v(0, 0, h));
        b.polygonFace(Vec3.Y, false, v(0, 40, 0), v(60, 40, 0), v(60, 40, h), v(0, 40, h));
        b.cylindricalFace(v(60, 20, 0), Vec3.Z, arcX, 20, true, arc[0], arc[1],
                b.line(v(60, 40, 0), v(60, 40, h)), b.line(v(60, 0, 0), v(60, 0, h)));
        lateral(b, 15, 20, 8, 0, h, bore[0], bore[1], false);
        b.polygonFace(Vec3.X, false, v(30, 10, 0), v(30, 30, 0), v(30, 30, h), v(30, 10, h));
        b.polygonFace(Vec3.X.neg(), true, v(50, 10, 0), v(50, 30, 0), v(50, 30, h), v(50, 10, h));
        b.polygonFace(Vec3.Y, false, v(30, 10, 0), v(50, 10, 0), v(50, 10, h), v(30, 10, h));
        b.polygonFace(Vec3.Y.neg(), false, v(30, 30, 0), v(50, 30, 0), v(50, 30, h), v(30, 30, h));
        return b;
    }
}
