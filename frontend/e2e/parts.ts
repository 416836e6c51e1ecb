// A small OntoBREP part in Turtle, written by the test (distinct IRI): a box with six
// triangulated planar faces, outward windings.
import { prismTurtle as prism } from '../../scripts/prism.mjs';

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

/** A regular prism (scripts/prism.mjs): Face1 the bottom (z = 0), Face2 the top, Face3… the sides, namespace …/cad/e2e-<name>.owl#. */
export function prismTurtle(name: string, label: string, sides: number, radius: number, height: number): string {
  return prism(name, label, sides, radius, height, `e2e-${name.toLowerCase()}`);
}
