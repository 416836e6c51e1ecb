// The knowledge base server jar (kb-plugin/target/kb-server.jar), built when missing or older than
// its sources: shared by npm start, backup and restore.
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = join(dirname(fileURLToPath(import.meta.url)), '..');
export const jar = join(root, 'kb-plugin', 'target', 'kb-server.jar');

/**
 * The JVM options of the embedded server, wherever this project starts it (npm start, the GUI
 * tests, the benchmarks). The parallel collector: a large upload or delete allocates hundreds of
 * megabytes at once, and on a 2-core machine G1's evacuation pauses (0.4-0.6 s each) and its
 * concurrent work with that heap cost a STEP file's way into the store ~0.9 s (4.25 s against 3.3 s;
 * docs/benchmarks.md, "A STEP file to annotated and drawn"). The store's data live outside the
 * heap (LMDB), so the heap's live set stays small and so do full collections.
 * KB_JVM_OPTIONS replaces them.
 */
export const serverJvmOptions = process.env.KB_JVM_OPTIONS !== undefined
  ? process.env.KB_JVM_OPTIONS.split(/\s+/).filter(Boolean) // e.g. "-XX:+UseG1GC -Xmx2g" (the benchmark's baseline)
  : ['-XX:+UseParallelGC'];
const isWindows = process.platform === 'win32';

/** Newest modification time (ms) of a file or of any file below a folder (skipping build output). */
export function newest(path) {
  if (!existsSync(path)) return 0;
  const st = statSync(path);
  if (!st.isDirectory()) return st.mtimeMs;
  let max = 0;
  for (const entry of readdirSync(path)) {
    if (entry === 'node_modules' || entry === 'target' || entry === 'dist' || entry === '.angular') continue;
    max = Math.max(max, newest(join(path, entry)));
  }
  return max;
}

/** Runs a command with inherited output; exits the process when it fails. */
export function run(cmd, args, options = {}) {
  const r = spawnSync(cmd, args, { cwd: root, stdio: 'inherit', shell: isWindows, ...options });
  if (r.error) {
    console.error(`Cannot run ${cmd}: ${r.error.message}`);
    process.exit(1);
  }
  if (r.status !== 0) {
    console.error(`${cmd} ${args.join(' ')} failed (exit code ${r.status}).`);
    process.exit(r.status ?? 1);
  }
}

/** Builds the server jar when it is missing or older than kb-plugin's sources and the poms. */
export function ensureServerJar() {
  const jarTime = existsSync(jar) ? statSync(jar).mtimeMs : 0;
  const sourcesTime = Math.max(
    newest(join(root, 'kb-plugin', 'src')),
    newest(join(root, 'kb-plugin', 'pom.xml')),
    newest(join(root, 'pom.xml')),
  );
  if (jarTime === 0 || jarTime < sourcesTime) {
    console.log(jarTime === 0
      ? 'Building the knowledge base server (first run)…'
      : 'Building the knowledge base server (sources changed)…');
    run('mvn', ['-q', '-B', '-DskipTests', 'package']);
  }
  return jar;
}
