// npm run bench: the knowledge base's scale benchmarks (docs/benchmarks.md). Compiles the
// test classes, then runs local.kb.grasp.bench.AnnotationBenchmark on the product's store
// stack; it prints its figures and the ratios against baselines measured in the same run.
// Last, the product itself: kb-server.jar started as `npm start` starts it (warm-up on), the
// benchmark prism uploaded and annotated over HTTP with the requests the GUI's Annotator sends.
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join, dirname, delimiter } from 'node:path';
import { fileURLToPath } from 'node:url';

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
// (`npm run bench -- --http-only` runs step 3 alone, `-- --poses-only` the pose planner's figures alone)
if (process.argv.includes('--poses-only')) {
  run('java', ['-Xmx4g', '-cp', classpath, `-Dproject.root=${root}`, 'local.kb.grasp.bench.PoseBenchmark'], root);
  process.exit(0);
}
if (!process.argv.includes('--http-only')) {
  run('java', ['-cp', classpath, `-Dproject.root=${root}`, main], root);
  run('java', ['-cp', classpath, `-Dproject.root=${root}`, main, '--after-warm-up'], root);
  // the pose planner (issue 9): plan.ru for every demo part and a 100,000-triangle part
  run('java', ['-Xmx4g', '-cp', classpath, `-Dproject.root=${root}`, 'local.kb.grasp.bench.PoseBenchmark'], root);
}
// 3. the same over HTTP, against the real server
await overHttp();

async function overHttp() {
  const work = mkdtempSync(join(tmpdir(), 'kb-bench-http-'));
  const prism = join(work, 'prism3000.ttl');
  run('java', ['-cp', classpath, main, '--write-prism', prism], root);
  const port = await freePort();
  const child = spawn('java', ['-jar', join(plugin, 'target', 'kb-server.jar')], {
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

async function request(url, contentType, body) {
  const r = await fetch(url, { method: 'POST', headers: { 'Content-Type': contentType }, body });
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status} ${await r.text()}`);
}

async function timed(work) {
  const start = performance.now();
  await work();
  return (performance.now() - start) / 1000;
}

function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.on('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}
