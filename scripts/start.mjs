// npm start: build what is missing or stale, then run the embedded knowledge base server.
//   java -jar kb-plugin/target/kb-server.jar, with the environment passed through
//   (PORT, HOST, DATA_DIR, ONTOLOGIES_DIR, STATIC_DIR, QUERY_TIMEOUT_SECONDS, MAX_BODY_BYTES, CORS_ORIGINS).
import { spawn } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { root, jar, newest, run, ensureServerJar, serverJvmOptions } from './server-jar.mjs';
import { ensureStepImportEnv } from './step-import-env.mjs';

// 1. The knowledge base server jar.
ensureServerJar();

// 2. ---- FRONTEND BUILD HOOK ----
// When frontend/package.json exists and has a "build" script, build the GUI if its output
// (frontend/dist/browser, served at / by the server) is missing or older than the frontend sources.
const frontend = join(root, 'frontend');
const frontendPkg = join(frontend, 'package.json');
if (existsSync(frontendPkg)) {
  const pkg = JSON.parse(readFileSync(frontendPkg, 'utf8'));
  if (pkg.scripts && pkg.scripts.build) {
    const out = join(frontend, 'dist', 'browser');
    const outTime = existsSync(out) ? newest(out) : 0;
    const srcTime = Math.max(newest(join(frontend, 'src')), newest(frontendPkg), newest(join(root, 'sparql')),
      ...['angular.json', 'tsconfig.json', 'package-lock.json'].map((f) => newest(join(frontend, f))));
    if (outTime === 0 || outTime < srcTime) {
      if (!existsSync(join(frontend, 'node_modules'))) {
        console.log('Installing the GUI dependencies (first run)…');
        run('npm', [existsSync(join(frontend, 'package-lock.json')) ? 'ci' : 'install'], {
          cwd: frontend, env: { ...process.env, PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1' },
        });
      }
      console.log('Building the GUI…');
      run('npm', ['run', 'build'], { cwd: frontend });
    }
  }
}
// ---- END FRONTEND BUILD HOOK ----

// 3. The STEP importer's Python environment (POST /import/step); without it the rest still runs.
if (!ensureStepImportEnv().ok) console.error('Starting without the STEP import (POST /import/step answers 503).');

// 4. Run the server; Ctrl-C reaches it (its shutdown hook stops HTTP and the store cleanly).
const child = spawn('java', [...serverJvmOptions, '-jar', jar], { cwd: root, stdio: 'inherit', env: process.env });
child.on('error', (e) => {
  console.error(`Cannot start java: ${e.message}`);
  process.exit(1);
});
for (const signal of ['SIGINT', 'SIGTERM']) {
  process.on(signal, () => {
    if (child.exitCode === null) child.kill(signal);
  });
}
child.on('exit', (code, signal) => {
  // a JVM stopped by SIGINT/SIGTERM exits 130/143 after its shutdown hook: report that as a clean stop
  if (signal === 'SIGINT' || signal === 'SIGTERM' || code === 130 || code === 143) process.exit(0);
  process.exit(code ?? 1);
});
