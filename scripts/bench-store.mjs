// The store's write paths over HTTP against kb-server.jar (docs/benchmarks.md, "Store operations"),
// with the requests the GUI sends: clearing a noGrasp flag and deleting a part, in a store of the
// 6 demo parts and again with 50 parts (and 20 concurrent readers), so that the ratio shows whether
// they stay flat in the store's size; and the GUI's upload of the 3,000-face prism (a REST
// transaction: ADD into the file's graph, check, COMMIT) against a plain upload of the same file and
// the older way (temporary graph, check, ADD + DROP into the default graph) in the same run.
// Run: npm run bench -- --store   (prints its figures; asserts nothing)
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { freePort, post, timed } from './bench-lib.mjs';
import { serverJvmOptions } from './server-jar.mjs';

const GRASP = 'http://kb.local/rest/kb/bd-thesis-dev.owl#';
const CAD = 'http://kb.local/rest/kb/cad/';
const DEMO = { 'bearing-ring': 'BearingRing', 'cube-block': 'CubeBlock', 'cylinder-basic': 'CylinderBasic',
  'grasp-dev-obj': 'GraspDevObj', 'slotted-block': 'SlottedBlock', 'flanged-shaft': 'FlangedShaft' };
const RUNS = 5;

/** @param {{ root: string, prismFile: string }} options */
export async function benchStore({ root, prismFile }) {
  const sparql = (f) => readFileSync(join(root, 'sparql', f), 'utf8');
  const annotationFiles = readdirSync(join(root, 'sparql', 'annotation')).filter((f) => /^\d\d-.*\.ru$/.test(f)).sort();
  const work = mkdtempSync(join(tmpdir(), 'kb-bench-store-'));
  const port = await freePort();
  const child = spawn('java', [...serverJvmOptions, '-jar', join(root, 'kb-plugin', 'target', 'kb-server.jar')], {
    cwd: root,
    env: { ...process.env, WARM_UP: 'off', PORT: String(port), HOST: '127.0.0.1', DATA_DIR: join(work, 'data') },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let log = '';
  child.stdout.on('data', (d) => (log += d));
  child.stderr.on('data', (d) => (log += d));
  process.on('exit', () => {
    if (process.exitCode) console.error(`server log (last lines):\n${log.split('\n').slice(-80).join('\n')}`);
  });
  const kb = `http://127.0.0.1:${port}/repositories/kb`;
  const update = (text) => post(`${kb}/statements?infer=false`, 'application/sparql-update', text);
  const query = (text) => post(kb, 'application/sparql-query', text, 'text/csv');
  const annotate = async (object) => {
    for (const f of annotationFiles) {
      await update(sparql(`annotation/${f}`).replace(/^([ \t]*)#@restrict \?object[ \t]*$/gm, (_m, i) => `${i}VALUES ?object { <${object}> }`));
    }
  };
  const noGrasp = (face, flag) => update(sparql('annotation/no-grasp.ru').split('VALUES (?face ?noGrasp) { }')
    .join(`VALUES (?face ?noGrasp) { (<${face}> ${flag}) }`));
  const deletePart = (object) => update(sparql('parts/delete.ru').split('VALUES ?object { }').join(`VALUES ?object { <${object}> }`));
  let copies = 0;
  /** Uploads a renamed copy of a demo part file (its own namespace and object) and annotates it. */
  const addCopy = async (stem) => {
    const n = ++copies;
    const ns = `http://example.org/bench/${stem}-${n}`;
    const turtle = readFileSync(join(root, 'ontologies', 'parts', `${stem}.ttl`), 'utf8')
      .replace(`@prefix : <${CAD}${stem}.owl#> .`, `@prefix : <${ns}#> .`)
      .replace(`<${CAD}${stem}.owl>`, `<${ns}>`)
      .replace(`grasp:${DEMO[stem]} a smerobotics:Part`, `<${ns}#${DEMO[stem]}> a smerobotics:Part`);
    await post(`${kb}/statements`, 'text/turtle', turtle);
    await annotate(`${ns}#${DEMO[stem]}`);
    return { object: `${ns}#${DEMO[stem]}`, face: `${ns}#Face1` };
  };
  /** Median seconds of RUNS runs of: set up (not timed), then the measured request. */
  const median = async (setUp, measured) => {
    const times = [];
    for (let i = 0; i < RUNS; i++) {
      const arg = await setUp();
      times.push(await timed(() => measured(arg)));
    }
    times.sort((a, b) => a - b);
    return times[Math.floor(times.length / 2)];
  };
  const measure = async () => ({
    clearNoGrasp: await median(async () => {
      await noGrasp(`${CAD}cube-block.owl#Face1`, true);
    }, () => noGrasp(`${CAD}cube-block.owl#Face1`, false)),
    deletePart: await median(() => addCopy('bearing-ring'), (part) => deletePart(part.object)),
  });
  const size = async () => Number((await (await fetch(`${kb}/size`)).text()).trim());
  const parts = async () => (await query(sparql('parts/list.rq'))).trim().split(/\r?\n/).length - 1;

  try {
    const deadline = Date.now() + 120_000;
    for (;;) {
      if (child.exitCode !== null) throw new Error(`the server exited (${child.exitCode}):\n${log}`);
      try {
        if ((await fetch(`${kb}/size`)).ok) break;
      } catch { /* not up yet */ }
      if (Date.now() > deadline) throw new Error(`the server did not start:\n${log}`);
      await new Promise((r) => setTimeout(r, 200));
    }
    for (const name of Object.values(DEMO)) await annotate(GRASP + name);
    await measure(); // a first round compiles the paths (the server runs with WARM_UP=off), not counted
    const small = await measure();
    const smallInfo = `${await parts()} parts, ${await size()} statements`;

    const stems = Object.keys(DEMO);
    while ((await parts()) < 50) await addCopy(stems[copies % stems.length]);
    const big = await measure();
    const bigInfo = `${await parts()} parts, ${await size()} statements`;

    // 20 readers asking what the GUI asks (the part list, a part's conditions) while the writes run
    let reading = true;
    let reads = 0;
    // a failed read stops the readers and fails the run after the writes (not as an unhandled
    // rejection that ends node before the server is stopped)
    let readFailure;
    const readers = Array.from({ length: 20 }, async (_x, i) => {
      while (reading) {
        try {
          await query(i % 2 ? sparql('parts/list.rq') : `${sparql('annotation/conditions.rq')}\nVALUES ?object { <${GRASP}GraspDevObj> }`);
        } catch (e) {
          readFailure ??= e;
          return;
        }
        reads++;
      }
    });
    const loaded = await measure();
    reading = false;
    await Promise.all(readers);
    if (readFailure) throw new Error(`a reader failed beside the writes: ${readFailure.message}`);

    // the GUI's upload (frontend/src/app/parts/parts.service.ts) against a plain upload of the same file
    const prism = readFileSync(prismFile, 'utf8');
    const renamed = (k) => prism.replaceAll('regular-prism3000.owl', `regular-prism3000-${k}.owl`)
      .replace(`grasp:RegularPrism3000 a`, `<http://example.org/bench/prism-${k}#RegularPrism3000> a`);
    const check = (graph) => `${sparql('parts/uploaded-objects.rq')}\nVALUES ?graph { <${graph}> }`;
    const prismPart = (k) => `http://example.org/bench/prism-${k}#RegularPrism3000`;
    const plain = await timed(() => post(`${kb}/statements`, 'text/turtle', renamed('plain')));
    await deletePart(prismPart('plain'));
    // the GUI's upload (frontend/src/app/parts/parts.service.ts): one REST transaction
    const steps = {};
    const graph = `urn:kb:upload:bench-${Date.now()}`;
    let txn;
    steps.begin = await timed(async () => {
      const r = await fetch(`${kb}/transactions`, { method: 'POST' });
      if (r.status !== 201) throw new Error(`begin: HTTP ${r.status} ${await r.text()}`);
      txn = r.headers.get('Location');
    });
    const put = async (action, init) => {
      const r = await fetch(`${txn}?action=${action}`, { method: 'PUT', ...init });
      if (!r.ok) throw new Error(`${action}: HTTP ${r.status} ${await r.text()}`);
      return r.text();
    };
    steps.upload = await timed(() => put(`ADD&context=${encodeURIComponent(`<${graph}>`)}`,
      { headers: { 'Content-Type': 'text/turtle' }, body: renamed('gui') }));
    steps.check = await timed(async () => {
      const rows = await put('QUERY', { headers: { 'Content-Type': 'application/sparql-query', Accept: 'text/csv' }, body: check(graph) });
      if (!rows.includes('RegularPrism3000')) throw new Error(`the check does not see the prism: ${rows}`);
    });
    steps.commit = await timed(() => put('COMMIT', {}));
    const gui = steps.begin + steps.upload + steps.check + steps.commit;
    const prismDelete = await timed(() => deletePart(prismPart('gui')));
    // the older way, for stores without REST transactions: a temporary graph moved into the default graph
    const old = {};
    const temporary = `urn:upload:bench-${Date.now()}`;
    old.upload = await timed(() => post(`${kb}/statements?context=${encodeURIComponent(`<${temporary}>`)}`, 'text/turtle', renamed('old')));
    old.check = await timed(() => query(check(temporary)));
    old.accept = await timed(() => update(sparql('parts/accept-upload.ru').split('<urn:upload:the-upload>').join(`<${temporary}>`)));
    const oldTotal = old.upload + old.check + old.accept;
    await deletePart(prismPart('old'));

    const f = (s) => `${s.toFixed(2)} s`;
    console.log('\n== store operations over HTTP (kb-server.jar, LMDB, no inference; medians of 5)');
    console.log(`  ${smallInfo}: clear a noGrasp flag ${f(small.clearNoGrasp)}, delete a part (bearing ring, annotated) ${f(small.deletePart)}`);
    console.log(`  ${bigInfo}: clear a noGrasp flag ${f(big.clearNoGrasp)} (${(big.clearNoGrasp / small.clearNoGrasp).toFixed(2)}x), `
      + `delete a part ${f(big.deletePart)} (${(big.deletePart / small.deletePart).toFixed(2)}x the small store) [targets <= 1 s, flat]`);
    console.log(`  same, with 20 concurrent readers (${reads} reads): clear a noGrasp flag ${f(loaded.clearNoGrasp)}, delete a part ${f(loaded.deletePart)}`);
    console.log(`  GUI upload of the 3,000-face prism: ${f(gui)} (begin ${f(steps.begin)}, ADD ${f(steps.upload)}, check ${f(steps.check)}, `
      + `commit ${f(steps.commit)}); a plain upload of the same file ${f(plain)} (${(gui / plain).toFixed(2)}x) [target <= 15 s]; its delete ${f(prismDelete)}`);
    console.log(`  the older upload (temporary graph; stores without REST transactions): ${f(oldTotal)} (upload ${f(old.upload)}, `
      + `check ${f(old.check)}, ADD + DROP ${f(old.accept)}; ${(oldTotal / plain).toFixed(2)}x the plain upload)`);
  } catch (e) {
    console.error(`server log (last lines):\n${log.split('\n').slice(-60).join('\n')}`);
    throw e;
  } finally {
    child.kill('SIGTERM');
    await new Promise((r) => (child.exitCode !== null ? r() : child.on('exit', r)));
    rmSync(work, { recursive: true, force: true });
  }
}



