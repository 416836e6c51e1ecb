// GUI benchmark, STEP upload (the target: "file to annotated and drawn in the GUI <= 5 s" for the
// 160-face part with 70 B-spline faces, with a warm worker). In headless chromium against the
// real server (its STEP worker started and reported ready, and one file converted before the
// runs): the file chosen in "Upload New Part" -> converted (POST /import/step) -> uploaded,
// checked, added -> the "Next" link -> the Annotator's first frame -> "Skip no-grasp
// annotations" -> the conditions listed. The operator's two clicks are made as soon as their
// controls show. Baselines of the same run, just before each GUI run, from node: the same file
// converted over HTTP (what `npm run bench -- --step` measures), and its Turtle uploaded once,
// plainly, into a graph of its own (what the store needs at least to take the part in).
// BENCH_ONLY=step npm run bench:gui   runs this alone; BENCH_STEP_ALL=0 skips annotating every
// part of the file (the benchmark file has 26 solids, so 26 parts).
import { chromium } from '@playwright/test';
import { readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { makeStepSamples, root } from '../e2e/server.mjs';

const FILE = 'bench-bsplines-160.step';
const sparql = (path) => readFileSync(join(root, 'sparql', path), 'utf8');

/** Marks in the page: the file chosen, every click, each upload stage, the notice, the conditions. */
function pageMarks() {
  document.addEventListener('change', (e) => e.target instanceof HTMLInputElement && e.target.type === 'file' && performance.mark('bench-file'), true);
  document.addEventListener('click', () => performance.mark('bench-click'), true);
  let stage = '';
  const shown = new Set();
  new MutationObserver(() => {
    const m = /Step (\d) of \d/.exec(document.querySelector('[data-testid=upload-progress]')?.textContent ?? '');
    if (m && m[1] !== stage) performance.mark(`bench-stage ${(stage = m[1])}`);
    for (const [selector, name] of [['[data-testid=upload-done]', 'bench-added'], ['[data-testid=categories]', 'bench-annotated']]) {
      if (!document.querySelector(selector)) shown.delete(name);
      else if (!shown.has(name)) {
        shown.add(name);
        performance.mark(name);
      }
    }
  }).observe(document, { subtree: true, childList: true, characterData: true });
}

async function post(url, type, body, accept = 'application/json') {
  const r = await fetch(url, { method: 'POST', headers: { 'Content-Type': type, Accept: accept }, body });
  if (!r.ok) throw new Error(`${url}: ${r.status} ${await r.text()}`);
  return r;
}

/** The parts of the file in the store (parts/in-namespace.rq), and deleting them (parts/delete.ru). */
async function partsOf(kb, namespace) {
  const r = await post(kb, 'application/x-www-form-urlencoded',
    new URLSearchParams({ query: `${sparql('parts/in-namespace.rq')}\nVALUES ?namespace { "${namespace}" }\n` }), 'application/sparql-results+json');
  return (await r.json()).results.bindings.map((b) => ({ iri: b.object.value, label: b.label?.value }));
}

async function deleteParts(kb, namespace) {
  for (const { iri } of await partsOf(kb, namespace)) {
    await post(`${kb}/statements`, 'application/sparql-update', sparql('parts/delete.ru').replace(/VALUES \?object \{\s*\}/g, `VALUES ?object { <${iri}> }`));
  }
}

/** One conversion over HTTP from node: { ms, namespace, parts, inWorker, turtle }. */
async function convertOverHttp(url, step) {
  const t = performance.now();
  const r = await post(`${url}/import/step`, 'model/step', step, 'text/turtle');
  const turtle = Buffer.from(await r.arrayBuffer());
  return { ms: performance.now() - t, namespace: r.headers.get('X-Import-Namespace'), parts: Number(r.headers.get('X-Import-Parts')),
    inWorker: Number(r.headers.get('X-Import-Seconds')) * 1000, turtle };
}

/** The store taking in the same Turtle from node, one plain upload into a graph of its own (dropped afterwards, not timed). */
async function ingestOverHttp(kb, turtle) {
  const graph = `urn:bench:ingest-${Date.now()}`;
  const t = performance.now();
  await post(`${kb}/statements?context=${encodeURIComponent(`<${graph}>`)}`, 'text/turtle', turtle);
  const ms = performance.now() - t;
  await post(`${kb}/statements`, 'application/sparql-update', `DROP SILENT GRAPH <${graph}>`);
  return ms;
}

export async function stepUploadBench(server, median) {
  const dir = makeStepSamples([FILE]);
  const kb = `${server.url}/repositories/kb`;
  try {
    const step = readFileSync(join(dir, FILE));
    // the worker's first file (module imports, caches): not what an operator meets after start-up
    const first = await convertOverHttp(server.url, step);
    console.log(`\n== STEP upload in the GUI: ${FILE} (${(step.length / 1e6).toFixed(2)} MB, ${first.parts} parts); `
      + `the worker's first conversion ${first.ms.toFixed(0)} ms`);
    const browser = await chromium.launch({
      executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
      args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
    });
    const runs = [];
    let everyPart;
    try {
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      await page.addInitScript(pageMarks);
      const count = Number(process.env.BENCH_RUNS ?? 3);
      for (let i = 0; i < count; i++) {
        await deleteParts(kb, first.namespace);
        const baseline = await convertOverHttp(server.url, step);
        const ingest = await ingestOverHttp(kb, baseline.turtle);
        await page.goto(`${server.url}/parts`);
        await page.locator('[data-testid=parts-table] tbody tr[data-part]').first().waitFor({ timeout: 60_000 });
        // a moment to read the list, as in the opening benchmark (the Annotator's code and a renderer get ready meanwhile)
        await page.waitForTimeout(Number(process.env.BENCH_READ_MS ?? 1500));
        const t0 = performance.now();
        await page.getByTestId('upload-input').setInputFiles({ name: FILE, mimeType: '', buffer: step });
        const next = page.getByRole('link', { name: /^Next: mark/ });
        await next.waitFor({ timeout: 120_000 });
        await next.click();
        await page.locator('app-part-viewer .viewer[data-rendered=true]').waitFor({ timeout: 120_000 });
        await page.getByRole('button', { name: 'Find the geometric conditions' }).click();
        await page.getByTestId('categories').waitFor({ timeout: 120_000 });
        const nodeMs = performance.now() - t0;
        const r = await page.evaluate(() => {
          const at = (n) => performance.getEntriesByName(n).map((e) => e.startTime);
          const file = at('bench-file')[0];
          const clicks = at('bench-click').filter((t) => t > file);
          const stage = (n) => at(`bench-stage ${n}`)[0] - file;
          const request = (part) => {
            const e = performance.getEntriesByType('resource').find((x) => x.name.includes(part));
            return e ? e.responseEnd - e.startTime : NaN;
          };
          return {
            convert: stage(2) - stage(1), upload: stage(3) - stage(2), check: stage(4) - stage(3),
            added: at('bench-added')[0] - file, add: at('bench-added')[0] - file - stage(4),
            clickNext: clicks[0] - file, firstFrame: at('viewer-first-frame')[0] - file,
            clickSkip: clicks[1] - file, annotated: at('bench-annotated')[0] - file,
            importRequest: request('/import/step'), addRequest: request('action=ADD'), commitRequest: request('action=COMMIT'),
          };
        });
        // what the operator's two clicks waited for nothing but Playwright's reaction
        const reaction = (r.clickNext - r.added) + (r.clickSkip - r.firstFrame);
        const run = { ...r, total: r.annotated, nodeMs, machine: r.annotated - reaction, baseline: baseline.ms, inWorker: baseline.inWorker, ingest };
        runs.push(run);
        console.log(`run ${i + 1}: file -> annotated and drawn ${run.total.toFixed(0)} ms (without the clicks' reaction ${run.machine.toFixed(0)} ms; `
          + `node saw ${nodeMs.toFixed(0)} ms): converting ${r.convert.toFixed(0)} (its request ${r.importRequest.toFixed(0)}), uploading ${r.upload.toFixed(0)} (its ADD ${r.addRequest.toFixed(0)}), `
          + `checking ${r.check.toFixed(0)}, adding ${r.add.toFixed(0)} (its COMMIT ${r.commitRequest.toFixed(0)}) -> notice at ${r.added.toFixed(0)}; Next clicked at ${r.clickNext.toFixed(0)}, `
          + `first frame at ${r.firstFrame.toFixed(0)}; Skip clicked at ${r.clickSkip.toFixed(0)}, conditions at ${r.annotated.toFixed(0)} ms. `
          + `Baselines from node: POST /import/step ${baseline.ms.toFixed(0)} ms (in the worker ${baseline.inWorker.toFixed(0)} ms), `
          + `the store taking in its Turtle (${(baseline.turtle.length / 1e6).toFixed(1)} MB, one plain upload) ${ingest.toFixed(0)} ms`);
      }
      if (process.env.BENCH_STEP_ALL !== '0') everyPart = await annotateEveryPart(page, kb, first.namespace, server.url);
    } finally {
      await browser.close();
    }
    const m = (k) => median(runs.map((r) => r[k]));
    console.log(`\nmedian of ${runs.length}: ${FILE}, file -> annotated and drawn in the GUI ${(m('total') / 1000).toFixed(2)} s (target <= 5 s; `
      + `without the clicks' reaction ${(m('machine') / 1000).toFixed(2)} s) = ${(m('total') / m('baseline')).toFixed(1)}x the file -> Turtle `
      + `conversion over HTTP alone (${(m('baseline') / 1000).toFixed(2)} s), ${(m('total') / (m('baseline') + m('ingest'))).toFixed(1)}x the conversion `
      + `plus one plain upload of its Turtle (${((m('baseline') + m('ingest')) / 1000).toFixed(2)} s)`);
    console.log(`  stages (median): converting ${m('convert').toFixed(0)} ms, uploading ${m('upload').toFixed(0)}, checking ${m('check').toFixed(0)}, `
      + `adding ${m('add').toFixed(0)} (COMMIT ${m('commitRequest').toFixed(0)}); opening (click -> first frame) ${(median(runs.map((r) => r.firstFrame - r.clickNext))).toFixed(0)}; `
      + `annotating (click -> conditions) ${(median(runs.map((r) => r.annotated - r.clickSkip))).toFixed(0)} ms`);
    if (everyPart) {
      console.log(`  the file's other parts (${everyPart.parts}) opened from the list and annotated in the Annotator, one after the other: `
        + `${(everyPart.ms / 1000).toFixed(1)} s (${(everyPart.ms / everyPart.parts).toFixed(0)} ms a part; `
        + `of it the annotation requests ${(everyPart.annotateMs / 1000).toFixed(1)} s)`);
    }
    await deleteParts(kb, first.namespace);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The operator's way through the rest of the file: the list, "Annotate", "Skip", the breadcrumb back, for each part not annotated yet. */
async function annotateEveryPart(page, kb, namespace, url) {
  const parts = await partsOf(kb, namespace);
  let annotateMs = 0;
  let annotated = 0;
  await page.goto(`${url}/parts`);
  const t0 = performance.now();
  for (const { iri } of parts) {
    const row = page.locator(`tr[data-part="${iri}"]`);
    await row.waitFor({ timeout: 60_000 });
    if ((await row.locator('td[data-label=Annotated]').textContent()).includes('yes')) continue;
    await row.getByRole('link', { name: 'Annotate' }).click();
    await page.locator('app-part-viewer .viewer[data-rendered=true]').waitFor({ timeout: 120_000 });
    const a0 = performance.now();
    await page.getByRole('button', { name: 'Find the geometric conditions' }).click();
    await page.getByTestId('categories').waitFor({ timeout: 120_000 });
    annotateMs += performance.now() - a0;
    annotated++;
    await page.getByRole('navigation', { name: 'Breadcrumb' }).getByRole('link', { name: 'Parts' }).click();
  }
  return { parts: annotated, ms: performance.now() - t0, annotateMs };
}
