// Starts the real knowledge base server (kb-plugin/target/kb-server.jar) for tests and benchmarks.
import { spawn, spawnSync } from 'node:child_process';
import { appendFileSync, existsSync, mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serverJvmOptions } from '../../scripts/server-jar.mjs';

export const root = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');

/** @returns {Promise<number>} */
export function freePort() {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const port = s.address().port;
      s.close(() => ok(port));
    });
  });
}

/** The STEP importer's interpreter (step-import/.venv, made by scripts/step-import-env.mjs). */
export const stepPython = join(root, 'step-import', '.venv', process.platform === 'win32' ? 'Scripts/python.exe' : 'bin/python');

/** Throws a clear error when the STEP importer's environment is missing: the GUI tests upload STEP files. */
export function requireStepImport() {
  if (!existsSync(stepPython)) {
    throw new Error(`${stepPython} is missing: the GUI tests and benchmarks convert STEP files, so the server needs the STEP importer's `
      + 'Python environment. Create it with "node scripts/step-import-env.mjs" at the top of the checkout (npm test does it).');
  }
}

/**
 * Writes STEP files made with OpenCascade (step_import.samples: the test parts; with `names`
 * only those of the test or benchmark parts, e.g. ['bench-bsplines-160.step']) into a fresh
 * temporary folder and returns it.
 * @param {string[]} [names]
 */
export function makeStepSamples(names) {
  requireStepImport();
  const dir = mkdtempSync(join(tmpdir(), 'kb-e2e-step-'));
  const args = names
    ? ['-c', 'import os, sys\nfrom step_import import samples\nfrom step_import.quiet import claim_stdout\nclaim_stdout()\n'
      + 'parts = {**samples.TEST_PARTS, **samples.BENCH_PARTS}\n'
      + 'for name in sys.argv[2:]:\n    open(os.path.join(sys.argv[1], name), "wb").write(parts[name]())\n', dir, ...names]
    : ['-m', 'step_import.samples', dir];
  const r = spawnSync(stepPython, args, { cwd: join(root, 'step-import'), encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`step_import.samples failed (${r.status}): ${r.stderr || r.error}`);
  return dir;
}

/**
 * Starts the server on a free port with a fresh DATA_DIR; resolves once it answers and its
 * STEP converter (a warm worker) is ready.
 * @returns {Promise<{ url: string, stop(): Promise<void> }>}
 */
export async function startServer(staticDir = join(root, 'frontend', 'dist', 'browser')) {
  const jar = join(root, 'kb-plugin', 'target', 'kb-server.jar');
  if (!existsSync(jar)) throw new Error(`${jar} is missing: build it with "mvn -q -B -DskipTests package"`);
  if (!existsSync(join(staticDir, 'index.html'))) throw new Error(`${staticDir} has no built GUI: run "npm run build" in frontend/`);
  requireStepImport();
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), 'kb-e2e-'));
  const child = spawn('java', [...serverJvmOptions, '-jar', jar], {
    cwd: root,
    // WARM_UP=off: no start-up warm-up of the query engine competing with the tests for the CPU
    // PLAN_WORKERS=1, PLAN_QUEUE=0: one plan at a time and none waiting, so that a test can fill the planner with
    // one plan of its own and see the GUI told to wait (grasp-poses.spec.ts)
    env: { WARM_UP: 'off', PLAN_WORKERS: '1', PLAN_QUEUE: '0', ...process.env, PORT: String(port), HOST: '127.0.0.1', DATA_DIR: dataDir, STATIC_DIR: staticDir,
      ONTOLOGIES_DIR: join(root, 'ontologies'), STEP_IMPORT: 'on', STEP_IMPORT_DIR: join(root, 'step-import') },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let log = '';
  // E2E_SERVER_LOG=<file>: the server's whole output, to read after a failed run (the suite keeps only its start)
  const keep = process.env.E2E_SERVER_LOG ? (d) => appendFileSync(process.env.E2E_SERVER_LOG, d) : () => {};
  child.stdout?.on('data', (d) => { log += d; keep(d); });
  child.stderr?.on('data', (d) => { log += d; keep(d); });
  const url = `http://127.0.0.1:${port}`;
  const deadline = Date.now() + 120_000;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`the server exited (${child.exitCode}):\n${log}`);
    // the STEP converter loads OpenCascade in the background: the tests (and the benchmark's warm worker) want it ready
    if (/STEP import: |STEP converter could not start/.test(log)) {
      child.kill('SIGTERM');
      throw new Error(`the server's STEP converter did not start:\n${log}`);
    }
    try {
      const r = await fetch(`${url}/repositories/kb/size`);
      // with WARM_UP=on (a benchmark of the first request after `npm start`): once the warm-up is done
      const warm = process.env.WARM_UP !== 'on' || /query engine warmed up|query engine warm-up skipped/.test(log);
      if (r.ok && /STEP import ready/.test(log) && warm) break;
    } catch {
      /* not up yet */
    }
    if (Date.now() > deadline) {
      child.kill('SIGTERM');
      throw new Error(`the server did not start within 120 s:\n${log}`);
    }
    await new Promise((r) => setTimeout(r, 300));
  }
  return {
    url,
    /** The server's log lines that tell of store trouble (RDF4J's LMDB failing a read), at most 20. */
    storeTrouble() {
      return log.split('\n').filter((l) => STORE_TROUBLE.test(l)).slice(0, 20);
    },
    async stop() {
      if (child.exitCode === null) {
        const exited = new Promise((r) => child.once('exit', r));
        child.kill('SIGTERM');
        await Promise.race([exited, new Promise((r) => setTimeout(r, 15_000))]);
        if (child.exitCode === null) child.kill('SIGKILL');
      }
      rmSync(dataDir, { recursive: true, force: true });
    },
  };
}

/**
 * What RDF4J 5.2.0's LMDB store logs when a read fails (docs/upgrading-rdf4j.md, section 3): a line of these in
 * an e2e run is a failure of the store, whatever the tests saw.
 */
const STORE_TROUBLE = /Possible LMDB error|Failed to get statements|Unable to get statements/;

/**
 * Starts the STEP import on its own (`StepImportServer`, as it runs beside a stock RDF4J Server,
 * docs/deploy.md) on a free port with `env` (CORS_ORIGINS, MAX_BODY_BYTES, STEP_IMPORT, …);
 * resolves once it is ready (with STEP_IMPORT=on: once its converter is).
 * @param {Record<string, string>} env
 * @returns {Promise<{ url: string, stop(): Promise<void> }>}
 */
export async function startStepImportService(env) {
  const jar = join(root, 'kb-plugin', 'target', 'kb-server.jar');
  requireStepImport();
  const port = await freePort();
  const child = spawn('java', ['-cp', jar, 'local.kb.grasp.server.StepImportServer'], {
    cwd: root,
    env: { ...process.env, STEP_IMPORT: 'on', ...env, PORT: String(port), HOST: '127.0.0.1', STEP_IMPORT_DIR: join(root, 'step-import') },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let log = '';
  child.stdout?.on('data', (d) => (log += d));
  child.stderr?.on('data', (d) => (log += d));
  const ready = (env.STEP_IMPORT ?? 'on') === 'on' ? /STEP import ready/ : /STEP import service ready/;
  const deadline = Date.now() + 120_000;
  while (!ready.test(log)) {
    if (child.exitCode !== null) throw new Error(`the STEP import service exited (${child.exitCode}):\n${log}`);
    if (/STEP import: /.test(log) || Date.now() > deadline) {
      child.kill('SIGTERM');
      throw new Error(`the STEP import service did not get ready:\n${log}`);
    }
    await new Promise((r) => setTimeout(r, 200));
  }
  return {
    url: `http://127.0.0.1:${port}/import/step`,
    async stop() {
      if (child.exitCode !== null) return;
      const exited = new Promise((r) => child.once('exit', r));
      child.kill('SIGTERM');
      await Promise.race([exited, new Promise((r) => setTimeout(r, 15_000))]);
      if (child.exitCode === null) child.kill('SIGKILL');
    },
  };
}
