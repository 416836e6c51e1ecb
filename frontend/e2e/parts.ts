// A small OntoBREP part in Turtle, written by the test (distinct IRI): a box with six
// triangulated planar faces, outward windings.
export const TEST_PART = 'http://kb.local/rest/kb/bd-thesis-dev.owl#E2ETestBox';

export function boxTurtle(name = 'E2ETestBox', label = 'E2E test box', size: [number, number, number] = [30, 20, 10]): string {
  const [X, Y, Z] = size;
  const ns = `http://kb.local/rest/kb/cad/e2e-${name.toLowerCase()}.owl#`;
  const lines = [
    '@prefix cad: <http://kb.local/rest/kb/cad.owl#> .',
    '@prefix grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#> .',
    '@prefix smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> .',
    '@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .',
    `@prefix p: <${ns}> .`,
    `grasp:${name} rdfs:label "${label}" ; smerobotics:shape p:Compound1 .`,
    'p:Compound1 a cad:Compound ; cad:contains p:Solid1 .',
    'p:Solid1 a cad:Solid ; cad:boundedBy p:Shell1 .',
  ];
  // each face: outward normal, and its 4 corners counter-clockwise seen from outside
  const faces: { n: [number, number, number]; c: [number, number, number][] }[] = [
    { n: [0, 0, -1], c: [[0, 0, 0], [0, Y, 0], [X, Y, 0], [X, 0, 0]] },
    { n: [0, 0, 1], c: [[0, 0, Z], [X, 0, Z], [X, Y, Z], [0, Y, Z]] },
    { n: [-1, 0, 0], c: [[0, 0, 0], [0, 0, Z], [0, Y, Z], [0, Y, 0]] },
    { n: [1, 0, 0], c: [[X, 0, 0], [X, Y, 0], [X, Y, Z], [X, 0, Z]] },
    { n: [0, -1, 0], c: [[0, 0, 0], [X, 0, 0], [X, 0, Z], [0, 0, Z]] },
    { n: [0, 1, 0], c: [[0, Y, 0], [0, Y, Z], [X, Y, Z], [X, Y, 0]] },
  ];
  let point = 0;
  faces.forEach((f, i) => {
    const k = i + 1;
    lines.push(`p:Shell1 cad:contains p:Face${k} .`);
    lines.push(`p:Face${k} a cad:Face ; cad:hasForwardOrientation true ; cad:representedBy p:Plane${k} ; cad:triangulatedBy p:Triangulation${k} .`);
    lines.push(`p:Plane${k} a cad:Plane ; cad:position p:PlanePoint${k} ; cad:directionNormal p:Normal${k} .`);
    lines.push(`p:PlanePoint${k} a cad:Point ; cad:x ${f.c[0][0]}.0 ; cad:y ${f.c[0][1]}.0 ; cad:z ${f.c[0][2]}.0 .`);
    lines.push(`p:Normal${k} cad:x ${f.n[0]}.0 ; cad:y ${f.n[1]}.0 ; cad:z ${f.n[2]}.0 .`);
    const ids = f.c.map((c) => {
      point += 1;
      lines.push(`p:Point${point} a cad:Point ; cad:x ${c[0]}.0 ; cad:y ${c[1]}.0 ; cad:z ${c[2]}.0 .`);
      return `p:Point${point}`;
    });
    for (const [t, [a, b, c]] of [[0, 1, 2], [0, 2, 3]].entries()) {
      lines.push(`p:Triangulation${k} cad:contains p:Triangle${k}_${t} .`);
      lines.push(`p:Triangle${k}_${t} a cad:Triangle ; cad:firstNode ${ids[a]} ; cad:secondNode ${ids[b]} ; cad:thirdNode ${ids[c]} .`);
    }
  });
  return lines.join('\n') + '\n';
}

/**
 * A regular prism of `sides` side faces around the z axis (circumradius `radius`, height `height`),
 * triangulated with outward windings: Face1 the bottom (z = 0), Face2 the top, Face3… the sides.
 * With an even number of sides, opposite sides are parallel: `sides / 2` pairs for a parallel
 * gripper, each a grasp mode to plan, so a prism of many sides is a part that takes the planner long.
 */
export function prismTurtle(name: string, label: string, sides: number, radius: number, height: number): string {
  const ns = `http://kb.local/rest/kb/cad/e2e-${name.toLowerCase()}.owl#`;
  const lines = [
    '@prefix cad: <http://kb.local/rest/kb/cad.owl#> .',
    '@prefix grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#> .',
    '@prefix smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> .',
    '@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .',
    `@prefix p: <${ns}> .`,
    `grasp:${name} rdfs:label "${label}" ; smerobotics:shape p:Compound1 .`,
    'p:Compound1 a cad:Compound ; cad:contains p:Solid1 .',
    'p:Solid1 a cad:Solid ; cad:boundedBy p:Shell1 .',
  ];
  const n = (v: number) => v.toFixed(6);
  const corner = (i: number, z: number): [number, number, number] =>
    [radius * Math.cos((2 * Math.PI * i) / sides), radius * Math.sin((2 * Math.PI * i) / sides), z];
  const faces: { normal: [number, number, number]; triangles: [number, number, number][][] }[] = [];
  const fan = (z: number, flip: boolean) => Array.from({ length: sides - 2 }, (_, k) =>
    flip ? [corner(0, z), corner(k + 2, z), corner(k + 1, z)] : [corner(0, z), corner(k + 1, z), corner(k + 2, z)]);
  faces.push({ normal: [0, 0, -1], triangles: fan(0, true) });
  faces.push({ normal: [0, 0, 1], triangles: fan(height, false) });
  for (let i = 0; i < sides; i++) {
    const mid = (2 * Math.PI * (i + 0.5)) / sides;
    const [b0, b1, t0, t1] = [corner(i, 0), corner(i + 1, 0), corner(i, height), corner(i + 1, height)];
    faces.push({ normal: [Math.cos(mid), Math.sin(mid), 0], triangles: [[b0, b1, t1], [b0, t1, t0]] });
  }
  let point = 0;
  faces.forEach((f, i) => {
    const k = i + 1;
    const on = f.triangles[0][0];
    lines.push(`p:Shell1 cad:contains p:Face${k} .`);
    lines.push(`p:Face${k} a cad:Face ; cad:hasForwardOrientation true ; cad:representedBy p:Plane${k} ; cad:triangulatedBy p:Triangulation${k} .`);
    lines.push(`p:Plane${k} a cad:Plane ; cad:position p:PlanePoint${k} ; cad:directionNormal p:Normal${k} .`);
    lines.push(`p:PlanePoint${k} a cad:Point ; cad:x ${n(on[0])} ; cad:y ${n(on[1])} ; cad:z ${n(on[2])} .`);
    lines.push(`p:Normal${k} cad:x ${n(f.normal[0])} ; cad:y ${n(f.normal[1])} ; cad:z ${n(f.normal[2])} .`);
    f.triangles.forEach((t, j) => {
      const ids = t.map((c) => {
        point += 1;
        lines.push(`p:Point${point} a cad:Point ; cad:x ${n(c[0])} ; cad:y ${n(c[1])} ; cad:z ${n(c[2])} .`);
        return `p:Point${point}`;
      });
      lines.push(`p:Triangulation${k} cad:contains p:Triangle${k}_${j} .`);
      lines.push(`p:Triangle${k}_${j} a cad:Triangle ; cad:firstNode ${ids[0]} ; cad:secondNode ${ids[1]} ; cad:thirdNode ${ids[2]} .`);
    });
  });
  return lines.join('\n') + '\n';
}
