// Starts the real knowledge base server (kb-plugin/target/kb-server.jar) for tests and benchmarks.
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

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

/**
 * Starts the server on a free port with a fresh DATA_DIR; resolves once it answers.
 * @returns {Promise<{ url: string, stop(): Promise<void> }>}
 */
export async function startServer(staticDir = join(root, 'frontend', 'dist', 'browser')) {
  const jar = join(root, 'kb-plugin', 'target', 'kb-server.jar');
  if (!existsSync(jar)) throw new Error(`${jar} is missing: build it with "mvn -q -B -DskipTests package"`);
  if (!existsSync(join(staticDir, 'index.html'))) throw new Error(`${staticDir} has no built GUI: run "npm run build" in frontend/`);
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), 'kb-e2e-'));
  const child = spawn('java', ['-jar', jar], {
    cwd: root,
    // WARM_UP=off: no start-up warm-up of the query engine competing with the tests for the CPU
    env: { WARM_UP: 'off', ...process.env, PORT: String(port), HOST: '127.0.0.1', DATA_DIR: dataDir, STATIC_DIR: staticDir,
      ONTOLOGIES_DIR: join(root, 'ontologies') },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let log = '';
  child.stdout?.on('data', (d) => (log += d));
  child.stderr?.on('data', (d) => (log += d));
  const url = `http://127.0.0.1:${port}`;
  const deadline = Date.now() + 120_000;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`the server exited (${child.exitCode}):\n${log}`);
    try {
      const r = await fetch(`${url}/repositories/kb/size`);
      if (r.ok) break;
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
