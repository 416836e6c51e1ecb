// npm run bench: the knowledge base's scale benchmarks (docs/benchmarks.md). Compiles the
// test classes, then runs local.kb.grasp.bench.AnnotationBenchmark on the product's store
// stack; it prints its figures and the ratios against baselines measured in the same run.
// Then the product itself: kb-server.jar started as `npm start` starts it (warm-up on), the
// benchmark prism uploaded and annotated over HTTP with the requests the GUI's Annotator sends.
// Last, the STEP import (`npm run bench -- --step` runs it alone): STEP files made by OpenCascade
// converted by POST /import/step with a warm worker, against a cold command-line conversion.
// Then many operators at once (`npm run bench -- --load` alone, scripts/bench-load.mjs): readers
// and writers sending the GUI's requests together, against each request kind alone.
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname, delimiter } from 'node:path';
import { fileURLToPath } from 'node:url';
import { benchStore } from './bench-store.mjs';
import { freePort, post, timed } from './bench-lib.mjs';
import { benchPlanning } from './bench-planning.mjs';
import { benchProtocol } from './bench-protocol.mjs';
import { benchLoad } from './bench-load.mjs';
import { ensureStepImportEnv, stepImportDir } from './step-import-env.mjs';
import { serverJvmOptions } from './server-jar.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const plugin = join(root, 'kb-plugin');

function run(cmd, args, cwd) {
  const r = spawnSync(cmd, args, { cwd, stdio: 'inherit', shell: process.platform === 'win32' });
  if (r.status !== 0) process.exit(r.status ?? 1);
}

run('mvn', ['-q', '-B', '-DskipTests', 'package', 'dependency:build-classpath',
  '-Dmdep.outputFile=target/classpath.txt', '-Dmdep.includeScope=test'], plugin);
const classpath = [join(plugin, 'target', 'test-classes'), join(plugin, 'target', 'classes'),
  readFileSync(join(plugin, 'target', 'classpath.txt'), 'utf8').trim()].join(delimiter);
const main = 'local.kb.grasp.bench.AnnotationBenchmark';
// 1. everything in a fresh JVM ("cold" = nothing compiled yet); 2. a second fresh JVM that first
// runs the server's start-up warm-up, then annotates: what an operator meets after `npm start`
// (`npm run bench -- --http-only` runs step 3 alone, `-- --store` step 4 alone, `-- --step` step 5
// alone (the conversion and the GUI's STEP upload), `-- --protocol` the protocol's small requests alone, `-- --load` step 7 alone, `-- --planning` step 8 alone, `-- --poses-only` the pose planner's figures alone)
if (process.argv.includes('--poses-only')) {
  run('java', ['-Xmx4g', '-cp', classpath, `-Dproject.root=${root}`, 'local.kb.grasp.bench.PoseBenchmark'], root);
  process.exit(0);
}
const only = ['--http-only', '--store', '--step', '--protocol', '--load', '--planning'].find((flag) => process.argv.includes(flag));
if (!only) {
  run('java', ['-cp', classpath, `-Dproject.root=${root}`, main], root);
  run('java', ['-cp', classpath, `-Dproject.root=${root}`, main, '--after-warm-up'], root);
  // the pose planner: plan.ru for every demo part and a 100,000-triangle part
  run('java', ['-Xmx4g', '-cp', classpath, `-Dproject.root=${root}`, 'local.kb.grasp.bench.PoseBenchmark'], root);
}
// 3. the same over HTTP, against the real server
if (!only || only === '--http-only') await overHttp();
// 4. the store's write paths (noGrasp, delete, the GUI's upload) at two store sizes
if (!only || only === '--store') {
  const work = mkdtempSync(join(tmpdir(), 'kb-bench-prism-'));
  const prismFile = join(work, 'prism3000.ttl');
  run('java', ['-cp', classpath, main, '--write-prism', prismFile], root);
  try {
    await benchStore({ root, prismFile });
  } finally {
    rmSync(work, { recursive: true, force: true });
  }
}
// 5. the STEP import: file -> Turtle over HTTP, then a file through the GUI to annotated and drawn
// (frontend/bench, headless chromium; the GUI's other figures: `npm run bench:gui`)
if (!only || only === '--step') {
  await stepImport();
  console.log('\n== STEP import through the GUI (frontend/bench/bench.mjs, BENCH_ONLY=step)');
  const gui = spawnSync('npm', ['--prefix', join(root, 'frontend'), 'run', 'bench'], {
    stdio: 'inherit', env: { ...process.env, BENCH_ONLY: 'step', BENCH_STEP_ALL: process.env.BENCH_STEP_ALL ?? '0' },
  });
  if (gui.status !== 0) process.exit(gui.status ?? 1);
}
// 6. one small request of the REST protocol, with and without TCP_NODELAY (`-- --protocol` alone)
if (!only || only === '--protocol') await benchProtocol({ root, jar: join(plugin, 'target', 'kb-server.jar') });
// 7. many clients at once: readers and writers together, each request kind alone first (`-- --load` alone)
if (!only || only === '--load') await benchLoad({ root });
// 8. plan.ru operation by operation on parts with many modes, against plan.ru at a baseline commit
if (!only || only === '--planning') await benchPlanning({ root });

async function overHttp() {
  const work = mkdtempSync(join(tmpdir(), 'kb-bench-http-'));
  const prism = join(work, 'prism3000.ttl');
  run('java', ['-cp', classpath, main, '--write-prism', prism], root);
  const port = await freePort();
  const child = spawn('java', [...serverJvmOptions, '-jar', join(plugin, 'target', 'kb-server.jar')], {
    cwd: root,
    env: { ...process.env, WARM_UP: 'on', PORT: String(port), HOST: '127.0.0.1', DATA_DIR: join(work, 'data') },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let log = '';
  child.stdout.on('data', (d) => (log += d));
  child.stderr.on('data', (d) => (log += d));
  try {
    // the operator's first annotation comes after the warm-up: wait for it (its log line)
    const deadline = Date.now() + 180_000;
    while (!/query engine warmed up|warm-up skipped/.test(log)) {
      if (child.exitCode !== null) throw new Error(`the server exited (${child.exitCode}):\n${log}`);
      if (Date.now() > deadline) throw new Error(`no warm-up log line after 180 s:\n${log}`);
      await new Promise((r) => setTimeout(r, 200));
    }
    const kb = `http://127.0.0.1:${port}/repositories/kb`;
    const uploadSeconds = await timed(() => request(`${kb}/statements`, 'text/turtle', readFileSync(prism)));
    const object = 'http://kb.local/rest/kb/bd-thesis-dev.owl#RegularPrism3000';
    const steps = [];
    // as frontend/src/app/annotator/annotation.service.ts: one request per file, restricted, infer=false
    for (const file of readdirSync(join(root, 'sparql', 'annotation')).filter((f) => /^\d\d-.*\.ru$/.test(f)).sort()) {
      const text = readFileSync(join(root, 'sparql', 'annotation', file), 'utf8')
        .replace(/^([ \t]*)#@restrict \?object[ \t]*$/gm, (_m, indent) => `${indent}VALUES ?object { <${object}> }`);
      steps.push([file, await timed(() => request(`${kb}/statements?infer=false`, 'application/sparql-update', text))]);
    }
    const count = await fetch(kb, {
      method: 'POST',
      headers: { 'Content-Type': 'application/sparql-query', Accept: 'text/csv' },
      body: 'PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#> SELECT (COUNT(*) AS ?n) '
        + '{ { ?c a grasp:TwoParallelPlanarFacesOutwards } UNION { ?c a grasp:TwoParallelPlanarFacesInwards } }',
    }).then((r) => r.text());
    const total = steps.reduce((sum, [, s]) => sum + s, 0);
    console.log('\n== over HTTP (kb-server.jar as `npm start` runs it, after its start-up warm-up)');
    console.log(`  prism 3000 sides: upload ${uploadSeconds.toFixed(2)} s; first annotation ${total.toFixed(2)} s `
      + `(${steps.map(([f, s]) => `${f} ${s.toFixed(2)} s`).join(', ')}; `
      + `${count.trim().split(/\r?\n/)[1]} face-pair conditions, expected 1501) [target <= 3 s]`);
  } finally {
    child.kill('SIGTERM');
    await new Promise((r) => (child.exitCode !== null ? r() : child.on('exit', r)));
    rmSync(work, { recursive: true, force: true });
  }
}

/** The server started as `npm start` starts it, on a free loopback port; resolves when `ready` matches its log. */
async function startServer(work, env, ready) {
  const port = await freePort();
  const child = spawn('java', [...serverJvmOptions, '-jar', join(plugin, 'target', 'kb-server.jar')], {
    cwd: root,
    env: { ...process.env, ...env, PORT: String(port), HOST: '127.0.0.1', DATA_DIR: join(work, 'data') },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  const server = { child, log: '', url: `http://127.0.0.1:${port}` };
  child.stdout.on('data', (d) => (server.log += d));
  child.stderr.on('data', (d) => (server.log += d));
  const deadline = Date.now() + 180_000;
  while (!ready.test(server.log)) {
    if (child.exitCode !== null) throw new Error(`the server exited (${child.exitCode}):\n${server.log}`);
    if (Date.now() > deadline) throw new Error(`no ${ready} in the log after 180 s:\n${server.log}`);
    await new Promise((r) => setTimeout(r, 200));
  }
  return server;
}

async function stopServer(server) {
  server.child.kill('SIGTERM');
  await new Promise((r) => (server.child.exitCode !== null ? r() : server.child.on('exit', r)));
}

function median(xs) {
  return [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
}

/**
 * The STEP import: file -> Turtle over HTTP (POST /import/step, the warm worker of kb-server.jar)
 * for the as1-tu-203-like part (160 faces, 70 B-splines), planar parts of 501 to 4,001 faces (one
 * plate whose top face carries every pocket as a hole) and of 2,014 and 4,028 faces (19 and 38
 * plates of 20 pockets: no face with many holes), each converted 5 times (median, min-max); the baseline is the same 160-face file converted by a
 * fresh command-line process (`python -m step_import`, what the import costs without a warm worker).
 */
async function stepImport() {
  const env = ensureStepImportEnv();
  if (!env.ok) process.exit(1);
  const work = mkdtempSync(join(tmpdir(), 'kb-bench-step-'));
  try {
    console.log('\n== STEP import: making the benchmark parts with OpenCascade (step_import.samples --bench)…');
    run(env.python, ['-m', 'step_import.samples', '--bench', work], stepImportDir);
    const files = readdirSync(work).filter((f) => f.endsWith('.step'))
      .sort((a, b) => Number(a.match(/(\d+)\.step$/)[1]) - Number(b.match(/(\d+)\.step$/)[1]));
    const mixed = join(work, 'bench-bsplines-160.step');
    const cold = [];
    for (let i = 0; i < 3; i++) {
      const t = performance.now();
      const r = spawnSync(env.python, ['-m', 'step_import', mixed], { cwd: stepImportDir, stdio: ['ignore', 'ignore', 'pipe'] });
      if (r.status !== 0) throw new Error(`python -m step_import failed: ${r.stderr}`);
      cold.push((performance.now() - t) / 1000);
    }
    const server = await startServer(work, { WARM_UP: 'off', STEP_IMPORT: 'on' }, /STEP import ready/);
    const rows = [];
    try {
      for (const file of files) {
        const body = readFileSync(join(work, file));
        const times = [];
        const inWorker = [];
        const phases = [];
        let size = 0;
        for (let i = 0; i < 5; i++) {
          const t = performance.now();
          const r = await fetch(`${server.url}/import/step`, { method: 'POST', headers: { 'Content-Type': 'model/step' }, body });
          const text = await r.text();
          if (!r.ok) throw new Error(`${file}: HTTP ${r.status} ${text}`);
          times.push((performance.now() - t) / 1000);
          inWorker.push(Number(r.headers.get('X-Import-Seconds')));
          phases.push(Object.fromEntries((r.headers.get('Server-Timing') ?? '').split(', ')
            .map((p) => p.split(';dur=')).map(([k, v]) => [k, Number(v) / 1000])));
          size = text.length;
        }
        const faces = file === 'bench-bsplines-160.step' ? 160 : Number(file.match(/(\d+)\.step$/)[1]);
        rows.push({ file, faces, times, inWorker, phases, size, stepBytes: body.length });
      }
    } finally {
      await stopServer(server);
    }
    console.log('== STEP import over HTTP (POST /import/step, warm worker of kb-server.jar), 5 runs each');
    for (const r of rows) {
      const target = r.file === 'bench-bsplines-160.step' ? ' [target <= 2 s]' : r.faces === 2001 ? ' [target <= 10 s]' : '';
      console.log(`  ${r.file}: ${r.faces} faces, STEP ${(r.stepBytes / 1e6).toFixed(1)} MB -> Turtle ${(r.size / 1e6).toFixed(1)} MB: `
        + `median ${median(r.times).toFixed(2)} s (${Math.min(...r.times).toFixed(2)}-${Math.max(...r.times).toFixed(2)}), `
        + `of which converting ${median(r.inWorker).toFixed(2)} s (${['read', 'mesh', 'write']
          .map((k) => `${k} ${median(r.phases.map((p) => p[k])).toFixed(2)}`).join(', ')})${target}`);
    }
    const m = rows.find((r) => r.file === 'bench-bsplines-160.step');
    console.log(`  baseline: the 160-face file by a fresh command-line process (python -m step_import): median `
      + `${median(cold).toFixed(2)} s (${cold.map((x) => x.toFixed(2)).join(', ')}); warm worker ${(median(cold) / median(m.times)).toFixed(1)}x faster`);
    const pairs = [];
    for (const prefix of ['bench-faces-', 'bench-spread-']) {
      const series = rows.filter((r) => r.file.startsWith(prefix));
      for (let i = 1; i < series.length; i++) pairs.push([series[i - 1], series[i]]);
    }
    for (const [a, b] of pairs) {
      const phase = (r, k) => median(r.phases.map((p) => p[k]));
      console.log(`  growth ${a.file.replace(/-\d+\.step$/, '')} ${a.faces} -> ${b.faces} faces (x${(b.faces / a.faces).toFixed(1)}): time x${(median(b.times) / median(a.times)).toFixed(2)}`
        + ` (read x${(phase(b, 'read') / phase(a, 'read')).toFixed(2)}, mesh + write x${((phase(b, 'mesh') + phase(b, 'write')) / (phase(a, 'mesh') + phase(a, 'write'))).toFixed(2)})`);
    }
  } finally {
    rmSync(work, { recursive: true, force: true });
  }
}

/** POSTs a body, ignoring the answer. */
async function request(url, contentType, body) {
  await post(url, contentType, body);
}


