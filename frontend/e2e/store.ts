// Test set-up straight against the real store (the same sparql/ files the GUI sends), so each
// test makes the state it needs and does not depend on the order of the tests.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { boxTurtle, prismTurtle } from './parts';

const base = () => process.env['E2E_BASE_URL']!;
const here = dirname(fileURLToPath(import.meta.url));
const sparql = (path: string) => readFileSync(join(here, '..', '..', 'sparql', path), 'utf8');
export const G = 'http://kb.local/rest/kb/bd-thesis-dev.owl#';
export const SCHUNK = 'http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox';

async function post(path: string, body: string, type: string): Promise<void> {
  const r = await fetch(base() + '/repositories/kb' + path, { method: 'POST', headers: { 'Content-Type': type }, body });
  if (!r.ok) throw new Error(`${path}: ${r.status} ${await r.text()}`);
}

export const update = (text: string) => post('/statements', text, 'application/sparql-update');

/** A box part `grasp:<name>` (faces `…/cad/e2e-<name>.owl#Face1..6`: 1 z=0, 2 z=top, 3 x=0, 4 x=max, 5 y=0, 6 y=max). */
export interface Box {
  iri: string;
  label: string;
  face(n: number): string;
}

export async function addBox(name: string, label = `E2E ${name}`, size: [number, number, number] = [30, 20, 10]): Promise<Box> {
  await deletePart(G + name);
  await post('/statements', boxTurtle(name, label, size), 'text/turtle');
  const ns = `http://kb.local/rest/kb/cad/e2e-${name.toLowerCase()}.owl#`;
  return { iri: G + name, label, face: (n) => `${ns}Face${n}` };
}

/** A regular prism `grasp:<name>` (parts.ts's prismTurtle: Face1 bottom, Face2 top, Face3… the sides). */
export async function addPrism(name: string, label: string, sides: number, radius: number, height: number): Promise<Box> {
  await deletePart(G + name);
  await post('/statements', prismTurtle(name, label, sides, radius, height), 'text/turtle');
  const ns = `http://kb.local/rest/kb/cad/e2e-${name.toLowerCase()}.owl#`;
  return { iri: G + name, label, face: (n) => `${ns}Face${n}` };
}

/**
 * A copy of a demo part (`ontologies/parts/<file>.ttl`) under its own name and namespace, so that a
 * test plans it without touching the demo part: its faces keep their numbers.
 */
export async function addDemoCopy(file: string, demoName: string, name: string, label = `E2E ${name}`): Promise<Box> {
  await deletePart(G + name);
  const ns = `http://kb.local/rest/kb/cad/e2e-${name.toLowerCase()}.owl`;
  const turtle = readFileSync(join(here, '..', '..', 'ontologies', 'parts', `${file}.ttl`), 'utf8')
    .split(`http://kb.local/rest/kb/cad/${file}.owl`).join(ns)
    .split(`grasp:${demoName} `).join(`grasp:${name} `)
    .replace(/(smerobotics:Part ;\n\s+rdfs:label )"[^"]*"/, `$1${JSON.stringify(label)}`);
  await post('/statements', turtle, 'text/turtle');
  return { iri: G + name, label, face: (n) => `${ns}#Face${n}` };
}

export async function deletePart(iri: string): Promise<void> {
  await deleteParts([iri]);
}

/** Several parts in one update (a STEP file of many parts). */
export async function deleteParts(iris: string[]): Promise<void> {
  const values = iris.map((iri) => `<${iri}>`).join(' ');
  await update(sparql('parts/delete.ru').replace(/VALUES \?object \{\s*\}/g, `VALUES ?object { ${values} }`));
}

/** Sets exactly these faces of the part noGrasp (annotation/no-grasp.ru). */
export async function setNoGrasp(faces: string[], flagged: string[]): Promise<void> {
  const rows = faces.map((f) => `(<${f}> ${flagged.includes(f)})`).join(' ');
  await update(sparql('annotation/no-grasp.ru').replace(/VALUES \(\?face \?noGrasp\) \{\s*\}/g, `VALUES (?face ?noGrasp) { ${rows} }`));
}

/**
 * Runs the annotation sequence on one part, as the Annotator does; `restingPlacements`: its last
 * step too (30-resting-placements.ru), so that the part rests on its most stable face rather than
 * standing as drawn.
 */
export async function annotate(iri: string, { restingPlacements = false } = {}): Promise<void> {
  const files = ['00-remove-stale-conditions.ru', '10-planar-faces.ru', '20-cylindrical-faces.ru'];
  if (restingPlacements) files.push('30-resting-placements.ru');
  for (const f of files) {
    const text = sparql('annotation/' + f).replace(/^([ \t]*)#@restrict \?object[ \t]*$/gm, `$1VALUES ?object { <${iri}> }`);
    await post('/statements?infer=false', text, 'application/sparql-update');
  }
}

export function boxFaces(box: Box): string[] {
  return [1, 2, 3, 4, 5, 6].map((n) => box.face(n));
}

/** The store's statement count (GET /repositories/kb/size): unchanged after a refused upload. */
export async function storeSize(): Promise<number> {
  const r = await fetch(base() + '/repositories/kb/size');
  if (!r.ok) throw new Error(`size: ${r.status}`);
  return Number(await r.text());
}

/** A STEP file the global setup made with OpenCascade (step_import.samples), by name. */
export function stepSample(name: string): Buffer {
  return readFileSync(join(process.env['E2E_STEP_DIR']!, name));
}

/** The committed demo STEP file (its part is a demo part of the store). */
export function demoStep(): Buffer {
  return readFileSync(join(here, '..', '..', 'step-import', 'demo', 'pillow-block.step'));
}

/** The namespace a STEP file gets (POST /import/step, nothing stored). */
export async function stepNamespace(step: Buffer): Promise<string> {
  const r = await fetch(base() + '/import/step', { method: 'POST', headers: { 'Content-Type': 'model/step' }, body: new Uint8Array(step) });
  if (!r.ok) throw new Error(`/import/step: ${r.status} ${await r.text()}`);
  await r.arrayBuffer();
  return r.headers.get('X-Import-Namespace')!;
}

/** The parts stored from a STEP file (by its namespace): IRI → label. */
export async function partsOfStepFile(step: Buffer): Promise<Map<string, string>> {
  return partsInNamespace(await stepNamespace(step));
}

/** The parts whose shape lives in a converted file's namespace (X-Import-Namespace): IRI → label. */
export async function partsInNamespace(namespace: string): Promise<Map<string, string>> {
  const query = sparql('parts/in-namespace.rq') + `\nVALUES ?namespace { "${namespace}" }\n`;
  const r = await fetch(base() + '/repositories/kb', { method: 'POST',
    headers: { 'Content-Type': 'application/x-www-form-urlencoded', Accept: 'application/sparql-results+json' }, body: new URLSearchParams({ query }) });
  if (!r.ok) throw new Error(`in-namespace.rq: ${r.status} ${await r.text()}`);
  const rows = (await r.json()).results.bindings as { object: { value: string }; label?: { value: string } }[];
  return new Map(rows.map((b) => [b.object.value, b.label?.value ?? '']));
}

/** Deletes whatever a STEP file put into the store, so that a test starts without it. */
export async function deleteStepFile(step: Buffer): Promise<void> {
  for (const iri of (await partsOfStepFile(step)).keys()) await deletePart(iri);
}

/** A SELECT against the store: the rows as plain values. */
export async function select(text: string): Promise<Record<string, string>[]> {
  const r = await fetch(base() + '/repositories/kb', {
    method: 'POST', headers: { 'Content-Type': 'application/x-www-form-urlencoded', Accept: 'application/sparql-results+json' },
    body: new URLSearchParams({ query: text }),
  });
  if (!r.ok) throw new Error(`query: ${r.status} ${await r.text()}`);
  const json = (await r.json()) as { results: { bindings: Record<string, { value: string }>[] } };
  return json.results.bindings.map((b) => Object.fromEntries(Object.entries(b).map(([k, v]) => [k, v.value])));
}

export const VACUUM = 'http://kb.local/rest/kb/smerobotics.owl#VacuumGripperSC30';

/** A planning query (grasps.rq, modes.rq) of the part with a gripper (the Schunk unless told). */
export const planned = (file: 'grasps.rq' | 'modes.rq', part: string, gripper = SCHUNK) =>
  select(`${sparql('planning/' + file)}\nVALUES (?object ?gripper) { (<${part}> <${gripper}>) }\n`);

/** planning/plan.ru for the part and a gripper (the Schunk unless told), straight to the store as another client sends it. */
export async function plan(part: string, gripper = SCHUNK): Promise<Response> {
  const text = sparql('planning/plan.ru').replace(/^([ \t]*)#@restrict \(\?object \?gripper\)[ \t]*$/gm,
    `$1VALUES (?object ?gripper) { (<${part}> <${gripper}>) }`);
  return fetch(base() + '/repositories/kb/statements', { method: 'POST', headers: { 'Content-Type': 'application/sparql-update' }, body: text });
}
