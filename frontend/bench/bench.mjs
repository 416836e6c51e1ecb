// GUI benchmark (not a test), in headless chromium against the real server:
// - opening a part as an operator does: the click on "Annotate" in the part list to the 3D
//   view's first frame with the part, for the 12-triangle CubeBlock (target <= 0.5 s) and a
//   100,000-triangle part (target <= 2 s); the store's answers to the two brep queries, as the
//   browser saw them, are the baseline of the same run;
// - the Grasp Planner of the cube with the Schunk gripper by a deep link: first frame (against the
//   Annotator's in the same run) and the gripper drawn at its best pose, planning on open or with the plan stored;
// - the 100,000-triangle part from the BrepService.load call to the first frame, against
//   three.js's STLLoader on a binary STL of the same triangles (target <= 4x).
// - a STEP file (the 160-face part with 70 B-spline faces) from "Upload New Part" to annotated
//   and drawn (target <= 5 s, warm converter): bench/step-upload.mjs.
//   npm run bench:gui        (root)   or   npm run bench   (frontend/)
//   BENCH_ONLY=open: the openings only; BENCH_ONLY=step: the STEP upload only
// Needs kb-plugin/target/kb-server.jar, the built GUI (frontend/dist/browser, or
// BENCH_STATIC_DIR) and step-import/.venv; starts the server on a free port with a temporary
// DATA_DIR (its STEP converter ready).
// BENCH_TRACE=file.json writes CDP performance traces of the last openings (file.json: the cube, file-100k.json).
import { build } from 'esbuild';
import { chromium } from '@playwright/test';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../e2e/server.mjs';
import { stepUploadBench } from './step-upload.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const G = 'http://kb.local/rest/kb/bd-thesis-dev.owl#';
const NAME = 'BenchBox100k';
const PART = G + NAME;

/** A box 100 x 75 x 75 mm whose faces are fine grids: 2 x 100x100 + 4 x 100x75 quads = 100,000 triangles. */
function part() {
  const ns = 'http://kb.local/rest/kb/cad/bench-box-100k.owl#';
  const out = [
    '@prefix cad: <http://kb.local/rest/kb/cad.owl#> .', '@prefix grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#> .',
    '@prefix smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> .', '@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .',
    `@prefix p: <${ns}> .`, `grasp:${NAME} rdfs:label "Benchmark box, 100k triangles" ; smerobotics:shape p:Compound1 .`,
    'p:Compound1 cad:contains p:Solid1 .', 'p:Solid1 cad:boundedBy p:Shell1 .',
  ];
  const X = 100, Y = 75, Z = 75;
  // origin, u, v (u x v = outward normal), grid counts
  const faces = [
    { o: [0, 0, 0], u: [0, Y, 0], v: [X, 0, 0], n: [100, 100] }, { o: [0, 0, Z], u: [X, 0, 0], v: [0, Y, 0], n: [100, 100] },
    { o: [0, 0, 0], u: [X, 0, 0], v: [0, 0, Z], n: [100, 75] }, { o: [0, Y, 0], u: [0, 0, Z], v: [X, 0, 0], n: [75, 100] },
    { o: [0, 0, 0], u: [0, 0, Z], v: [0, Y, 0], n: [100, 75] }, { o: [X, 0, 0], u: [0, Y, 0], v: [0, 0, Z], n: [100, 75] },
  ];
  const stl = [];
  let pointId = 0;
  faces.forEach((f, i) => {
    const k = i + 1;
    out.push(`p:Shell1 cad:contains p:Face${k} .`, `p:Face${k} a cad:Face ; cad:triangulatedBy p:T${k} .`);
    const [nu, nv] = f.n;
    const ids = [];
    const at = (a, b) => [0, 1, 2].map((c) => f.o[c] + f.u[c] * (a / nu) + f.v[c] * (b / nv));
    for (let a = 0; a <= nu; a++) {
      for (let b = 0; b <= nv; b++) {
        const q = at(a, b);
        ids.push(`p:P${++pointId}`);
        out.push(`p:P${pointId} cad:x ${q[0].toFixed(4)} ; cad:y ${q[1].toFixed(4)} ; cad:z ${q[2].toFixed(4)} .`);
      }
    }
    const id = (a, b) => a * (nv + 1) + b;
    let t = 0;
    for (let a = 0; a < nu; a++) {
      for (let b = 0; b < nv; b++) {
        for (const tri of [[id(a, b), id(a + 1, b), id(a + 1, b + 1)], [id(a, b), id(a + 1, b + 1), id(a, b + 1)]]) {
          out.push(`p:T${k} cad:contains p:R${k}_${t} . p:R${k}_${t} cad:firstNode ${ids[tri[0]]} ; cad:secondNode ${ids[tri[1]]} ; cad:thirdNode ${ids[tri[2]]} .`);
          t++;
          const pts = tri.map((x) => at(Math.floor(x / (nv + 1)), x % (nv + 1)));
          stl.push(pts);
        }
      }
    }
  });
  return { turtle: out.join('\n') + '\n', triangles: stl };
}

function binaryStl(triangles) {
  const buf = Buffer.alloc(84 + triangles.length * 50);
  buf.writeUInt32LE(triangles.length, 80);
  triangles.forEach((t, i) => {
    let o = 84 + i * 50 + 12; // normal left 0: STLLoader computes nothing, three shades by attribute
    for (const p of t) for (const c of p) { buf.writeFloatLE(c, o); o += 4; }
  });
  return buf;
}

const { turtle, triangles } = part();
console.log(`part: ${triangles.length} triangles, Turtle ${(turtle.length / 1e6).toFixed(1)} MB`);
if (process.env.BENCH_TURTLE_OUT) {
  // only write the part (for timing the queries by hand)
  (await import('node:fs')).writeFileSync(process.env.BENCH_TURTLE_OUT, turtle);
  process.exit(0);
}
const only = process.env.BENCH_ONLY; // 'open': opening parts only, 'step': the STEP upload only
const server = await startServer(process.env.BENCH_STATIC_DIR || undefined);
const CUBE = G + 'CubeBlock';
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
try {
  if (only !== 'step') await openingBench();
  if (only !== 'open') await stepUploadBench(server, median);
} finally {
  await server.stop();
}

/** Opening parts (the cube, the 100k part) and the 100k part against STLLoader. */
async function openingBench() {
  const t0 = Date.now();
  const up = await fetch(`${server.url}/repositories/kb/statements`, { method: 'POST', headers: { 'Content-Type': 'text/turtle' }, body: turtle });
  if (!up.ok) throw new Error(`upload failed: ${up.status} ${await up.text()}`);
  console.log(`uploaded in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  // the same query from node, for comparison with what the browser sees
  const { readFileSync } = await import('node:fs');
  const triQuery = readFileSync(join(here, '..', '..', 'sparql', 'brep', 'triangles.rq'), 'utf8') + `\nVALUES ?object { <${PART}> }\n`;
  for (let i = 0; i < Number(process.env.BENCH_WARMUP ?? 2); i++) {
    const q0 = Date.now();
    const r = await fetch(`${server.url}/repositories/kb`, { method: 'POST', headers: { 'Content-Type': 'application/x-www-form-urlencoded', Accept: 'application/sparql-results+json' },
      body: new URLSearchParams({ query: triQuery, infer: 'false' }) });
    await r.text();
    console.log(`triangles.rq from node (warm-up ${i + 1}): ${Date.now() - q0} ms`);
  }
  const stl = binaryStl(triangles);
  const bundle = await build({ entryPoints: [join(here, 'stl-page.js')], bundle: true, write: false, format: 'iife', minify: true });
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
  });
  const results = [];
  try {
    const runs = Number(process.env.BENCH_RUNS ?? 3);
    // BENCH_PIXEL_RATIOS=1,2: the opening measured at each device pixel ratio in turn, in one run (a
    // laptop's 2 draws four times the pixels); the Grasp Planner below is measured at the last one
    const ratios = (process.env.BENCH_PIXEL_RATIOS ?? '1').split(',').map(Number);
    let page;
    for (const ratio of ratios) {
      page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: ratio });
      // the click, as the page saw it
      await page.addInitScript(() => document.addEventListener('click', () => performance.mark('bench-click'), { capture: true }));
      /** The part list, a moment to read it (the Annotator's code and a renderer get ready meanwhile), the click, the first frame. */
      const open = async (iri, trace) => {
        await page.goto(`${server.url}/parts`);
        await page.locator(`tr[data-part="${iri}"]`).waitFor({ timeout: 60_000 });
        await page.waitForTimeout(Number(process.env.BENCH_READ_MS ?? 1500));
        if (trace) await browser.startTracing(page, { path: trace, categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'v8.execute', 'disabled-by-default-v8.cpu_profiler', 'blink.user_timing'] });
        await page.locator(`tr[data-part="${iri}"]`).getByRole('link', { name: 'Annotate' }).click();
        await page.locator('app-part-viewer .viewer[data-rendered=true]').waitFor({ timeout: 120_000 });
        if (trace) await browser.stopTracing();
        return page.evaluate((iri) => {
          const at = (n) => performance.getEntriesByName(n).at(-1)?.startTime ?? NaN;
          const click = at('bench-click');
          const start = at(`brep-load-start ${iri}`);
          const queries = performance.getEntriesByType('resource').filter((e) => e.name.endsWith('/repositories/kb') && e.startTime >= click);
          const storeMs = Math.max(...queries.map((e) => e.duration));
          return { totalMs: at('viewer-first-frame') - click, storeMs, loadStart: start - click, loaded: at(`brep-load-end ${iri}`) - click,
            objects: at('viewer-objects') - click };
        }, iri);
      };
      const opened = { cube: [], big: [] };
      for (let i = 0; i < runs; i++) {
        const cube = await open(CUBE, i === runs - 1 ? process.env.BENCH_TRACE : undefined);
        const big = await open(PART, i === runs - 1 && process.env.BENCH_TRACE ? process.env.BENCH_TRACE.replace(/(\.json)?$/, '-100k.json') : undefined);
        opened.cube.push(cube);
        opened.big.push(big);
        const line = (r) => `${r.totalMs.toFixed(0)} ms (shape requested at ${r.loadStart.toFixed(0)}, parsed at ${r.loaded.toFixed(0)}, `
          + `in the view at ${r.objects.toFixed(0)} ms; longest store answer ${r.storeMs.toFixed(0)} ms)`;
        console.log(`run ${i + 1}: click -> first frame: CubeBlock ${line(cube)}; 100k part ${line(big)}`);
      }
      const cubeMs = median(opened.cube.map((r) => r.totalMs)), cubeStore = median(opened.cube.map((r) => r.storeMs));
      const bigMs = median(opened.big.map((r) => r.totalMs)), bigStore = median(opened.big.map((r) => r.storeMs));
      console.log(`\nmedian of ${runs}, click -> first frame: CubeBlock ${(cubeMs / 1000).toFixed(2)} s (target <= 0.5 s; `
        + `the store's longest answer ${cubeStore.toFixed(0)} ms = ${(cubeMs / cubeStore).toFixed(1)}x of it); 100k part ${(bigMs / 1000).toFixed(2)} s `
        + `(target <= 2 s; the store's longest answer ${(bigStore / 1000).toFixed(2)} s = ${(bigMs / bigStore).toFixed(1)}x of it)`
        + ` at device pixel ratio ${ratio}\n`);
      if (ratio !== ratios.at(-1)) await page.close();
    }
    // the Grasp Planner of the cube with the Schunk gripper, opened by a deep link (a reload): the first frame
    // (the part) against the Annotator's of the same part in the same run, and the gripper drawn at its best
    // pose, once with planning on open (the plan dropped first) and once with the plan stored
    const sparql = (f) => readFileSync(join(here, '..', '..', 'sparql', f), 'utf8');
    const post = async (body) => {
      const r = await fetch(`${server.url}/repositories/kb/statements`, { method: 'POST', headers: { 'Content-Type': 'application/sparql-update' }, body });
      if (!r.ok) throw new Error(`update failed: ${r.status} ${await r.text()}`);
    };
    for (const f of ['00-remove-stale-conditions.ru', '10-planar-faces.ru', '20-cylindrical-faces.ru']) {
      await post(sparql(`annotation/${f}`).replace(/^([ \t]*)#@restrict \?object[ \t]*$/gm, `$1VALUES ?object { <${CUBE}> }`));
    }
    const SCHUNK = 'http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox';
    const openPlanner = async (drop) => {
      if (drop) await post(sparql('planning/forget.ru').replace(/VALUES \?object \{\s*\}/g, `VALUES ?object { <${CUBE}> }`));
      await page.goto(`${server.url}/parts/${encodeURIComponent(CUBE)}/plan?gripper=${encodeURIComponent(SCHUNK)}`);
      await page.locator('app-part-viewer .viewer[data-rendered=true]').waitFor({ timeout: 120_000 });
      await page.waitForFunction(() => !document.querySelector('.progress'), null, { timeout: 120_000 });
      // (an older build, BENCH_STATIC_DIR, may have no grasp card: its first frame is measured alone)
      if (await page.locator('[data-testid=grasp]').count()) {
        await page.locator('[data-testid=grasp] [data-testid=pose-position]').waitFor({ timeout: 120_000 });
      }
      return page.evaluate(() => {
        const at = (n) => performance.getEntriesByName(n).at(-1)?.startTime ?? NaN;
        return { frame: at('viewer-first-frame'), planStart: at('planner-plan-start'), planEnd: at('planner-plan-end'), pose: at('planner-pose-shown') };
      });
    };
    const annotatorFrame = async () => {
      await page.goto(`${server.url}/parts/${encodeURIComponent(CUBE)}/annotate`);
      await page.locator('app-part-viewer .viewer[data-rendered=true]').waitFor({ timeout: 60_000 });
      return page.evaluate(() => performance.getEntriesByName('viewer-first-frame').at(-1).startTime);
    };
    const planner = { annotator: [], planning: [], stored: [] };
    for (let i = 0; i < runs; i++) {
      const a = await annotatorFrame(), p = await openPlanner(true), s = await openPlanner(false);
      planner.annotator.push(a);
      planner.planning.push(p);
      planner.stored.push(s);
      console.log(`planner run ${i + 1}: deep link -> first frame: Annotator ${a.toFixed(0)} ms, Planner planning on open ${p.frame.toFixed(0)} ms `
        + `(plan.ru ${p.planStart.toFixed(0)}-${p.planEnd.toFixed(0)} ms, gripper at its pose ${p.pose.toFixed(0)} ms), Planner with the plan stored `
        + `${s.frame.toFixed(0)} ms (gripper at its pose ${s.pose.toFixed(0)} ms)`);
    }
    const am = median(planner.annotator), pm = median(planner.planning.map((r) => r.frame)), sm = median(planner.stored.map((r) => r.frame));
    console.log(`\nmedian of ${runs}, CubeBlock x Schunk, deep link -> first frame: Grasp Planner planning on open ${(pm / 1000).toFixed(2)} s `
      + `(${(pm / am).toFixed(2)}x the Annotator's ${(am / 1000).toFixed(2)} s), with the plan stored ${(sm / 1000).toFixed(2)} s (${(sm / am).toFixed(2)}x); `
      + `gripper drawn at its best pose ${(median(planner.planning.map((r) => r.pose)) / 1000).toFixed(2)} s planning on open `
      + `(plan.ru ${(median(planner.planning.map((r) => r.planEnd - r.planStart)) / 1000).toFixed(2)} s), `
      + `${(median(planner.stored.map((r) => r.pose)) / 1000).toFixed(2)} s with the plan stored\n`);
    await page.route('**/bench/stl-page.js', (r) => r.fulfill({ contentType: 'text/javascript', body: bundle.outputFiles[0].text }));
    await page.route('**/bench/part.stl', (r) => r.fulfill({ contentType: 'application/octet-stream', body: stl }));
    for (let i = 0; i < runs; i++) {
      await page.goto(`${server.url}/parts/${encodeURIComponent(PART)}/annotate`);
      await page.locator('app-part-viewer .viewer[data-rendered=true]').waitFor({ timeout: 120_000 });
      const gui = await page.evaluate((iri) => {
        const start = performance.getEntriesByName(`brep-load-start ${iri}`)[0].startTime;
        const loaded = performance.getEntriesByName(`brep-load-end ${iri}`)[0].startTime;
        const frame = performance.getEntriesByName('viewer-first-frame')[0].startTime;
        const deepLinkMs = frame; // from the navigation's start (a deep link or reload into the Annotator)
        // the two brep queries (faces.rq, triangles.rq) as the browser saw them
        const queries = performance.getEntriesByType('resource').filter((e) => e.name.endsWith('/repositories/kb') && e.startTime >= start);
        const storeMs = Math.max(...queries.map((e) => e.responseEnd)) - start;
        const m = (n) => (performance.getEntriesByName(n)[0]?.startTime ?? NaN) - start;
        const detail = `objects@${m('viewer-objects').toFixed(0)} render@${m('viewer-first-render-start').toFixed(0)} ` + queries.map((e) => `${(e.startTime - start).toFixed(0)}+${e.duration.toFixed(0)}ms ${(e.encodedBodySize / 1e6).toFixed(1)}MB`).join(', ');
        return { loadMs: loaded - start, storeMs, totalMs: frame - start, deepLinkMs, detail };
      }, PART);
      await page.addScriptTag({ url: `${server.url}/bench/stl-page.js` });
      const stlResult = await page.evaluate((u) => window.runStlBench(u), `${server.url}/bench/part.stl`);
      results.push({ gui, stl: stlResult });
      console.log(`run ${i + 1}: deep link -> first frame ${gui.deepLinkMs.toFixed(0)} ms; GUI store -> first frame ${gui.totalMs.toFixed(0)} ms (store answered after ${gui.storeMs.toFixed(0)} ms, parsed at ${gui.loadMs.toFixed(0)} ms; requests ${gui.detail}); `
        + `STLLoader fetch + parse + frame ${stlResult.totalMs.toFixed(0)} ms (parse ${stlResult.parseMs.toFixed(0)} ms, ${stlResult.triangles} triangles)`);
    }
  } finally {
    await browser.close();
  }
  const gui = median(results.map((r) => r.gui.totalMs));
  const stlMs = median(results.map((r) => r.stl.totalMs));
  const storeMs = median(results.map((r) => r.gui.storeMs));
  const clientMs = median(results.map((r) => r.gui.totalMs - r.gui.storeMs));
  console.log(`\nmedian of ${results.length}: GUI ${(gui / 1000).toFixed(2)} s (target <= 2 s), STLLoader ${(stlMs / 1000).toFixed(2)} s, `
    + `ratio ${(gui / stlMs).toFixed(1)}x (target <= 4x)`);
  console.log(`  a deep link (reload) into the 100k part's Annotator: navigation start -> first frame ${(median(results.map((r) => r.gui.deepLinkMs)) / 1000).toFixed(2)} s`);
  console.log(`  of which the store's answers (faces.rq + triangles.rq) ${(storeMs / 1000).toFixed(2)} s; the GUI after the answers `
    + `(JSON, parse, first frame) ${(clientMs / 1000).toFixed(2)} s = ${(clientMs / stlMs).toFixed(1)}x STLLoader's fetch + parse + frame`);
}
