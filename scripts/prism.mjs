// A test part written by code: a regular prism as OntoBREP (GUI tests and benchmarks).
const GRASP = 'http://kb.local/rest/kb/bd-thesis-dev.owl#';

/**
 * A regular prism of `sides` side faces about the z axis (circumradius `radius`, height `height`) as
 * OntoBREP Turtle, triangulated with outward windings: Face1 the bottom (z = 0), Face2 the top,
 * Face3… the sides, in the namespace http://kb.local/rest/kb/cad/<stem>.owl#; the part is `object`
 * (default grasp:<name>). With an even number of
 * sides, opposite sides are parallel: `sides / 2` pairs for a parallel gripper, each a grasp mode, so
 * a prism of many sides is a part with many modes. (The caps are fans of long thin triangles: a
 * hard case for the collision checks, unlike a CAD mesher's.)
 */
export function prismTurtle(name, label, sides, radius, height, stem = `bench-${name.toLowerCase()}`, object = `${GRASP}${name}`) {
  const ns = `http://kb.local/rest/kb/cad/${stem}.owl#`;
  const lines = ['@prefix cad: <http://kb.local/rest/kb/cad.owl#> .', `@prefix grasp: <${GRASP}> .`,
    '@prefix smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> .', '@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .',
    `@prefix p: <${ns}> .`, `<${object}> a smerobotics:Part ; rdfs:label ${JSON.stringify(label)} ; smerobotics:shape p:Compound1 .`,
    'p:Compound1 a cad:Compound ; cad:contains p:Solid1 .', 'p:Solid1 a cad:Solid ; cad:boundedBy p:Shell1 .'];
  const n = (v) => v.toFixed(6);
  const corner = (i, z) => [radius * Math.cos((2 * Math.PI * i) / sides), radius * Math.sin((2 * Math.PI * i) / sides), z];
  // each face: its outward normal and triangles wound counter-clockwise seen from outside
  const fan = (z, flip) => Array.from({ length: sides - 2 }, (_, k) =>
    flip ? [corner(0, z), corner(k + 2, z), corner(k + 1, z)] : [corner(0, z), corner(k + 1, z), corner(k + 2, z)]);
  const faces = [{ normal: [0, 0, -1], triangles: fan(0, true) }, { normal: [0, 0, 1], triangles: fan(height, false) }];
  for (let i = 0; i < sides; i++) {
    const mid = (2 * Math.PI * (i + 0.5)) / sides;
    const [b0, b1, t0, t1] = [corner(i, 0), corner(i + 1, 0), corner(i, height), corner(i + 1, height)];
    faces.push({ normal: [Math.cos(mid), Math.sin(mid), 0], triangles: [[b0, b1, t1], [b0, t1, t0]] });
  }
  let point = 0;
  faces.forEach((f, i) => {
    const k = i + 1, on = f.triangles[0][0];
    lines.push(`p:Shell1 cad:contains p:Face${k} .`,
      `p:Face${k} a cad:Face ; cad:hasForwardOrientation true ; cad:representedBy p:Plane${k} ; cad:triangulatedBy p:Triangulation${k} .`,
      `p:Plane${k} a cad:Plane ; cad:position p:PlanePoint${k} ; cad:directionNormal p:Normal${k} .`,
      `p:PlanePoint${k} a cad:Point ; cad:x ${n(on[0])} ; cad:y ${n(on[1])} ; cad:z ${n(on[2])} .`,
      `p:Normal${k} cad:x ${n(f.normal[0])} ; cad:y ${n(f.normal[1])} ; cad:z ${n(f.normal[2])} .`);
    f.triangles.forEach((t, j) => {
      const ids = t.map((c) => {
        point += 1;
        lines.push(`p:Point${point} a cad:Point ; cad:x ${n(c[0])} ; cad:y ${n(c[1])} ; cad:z ${n(c[2])} .`);
        return `p:Point${point}`;
      });
      lines.push(`p:Triangulation${k} cad:contains p:Triangle${k}_${j} .`,
        `p:Triangle${k}_${j} a cad:Triangle ; cad:firstNode ${ids[0]} ; cad:secondNode ${ids[1]} ; cad:thirdNode ${ids[2]} .`);
    });
  });
  return lines.join('\n') + '\n';
}
