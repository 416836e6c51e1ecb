// npm run bench -- --planning: what each operation of sparql/planning/plan.ru costs on parts with
// many grasp modes, against plan.ru as it was at a baseline commit, in the same run on the same
// store (docs/benchmarks.md, "plan.ru operation by operation").
//   BENCH_BASELINE_REV (default: the commit before the operations 3 and 7 were rewritten)
// Two regular prisms (scripts/prism.mjs): 400 sides of circumradius 100 mm (200 pairs of
// parallel sides 200 mm apart, beyond the Schunk's 110 mm: 200 invalid modes) and 40 sides of
// circumradius 40 mm (20 pairs 80 mm apart: 20 valid modes, each planned with poses).
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { freePort, post, timed } from './bench-lib.mjs';
import { prismTurtle } from './prism.mjs';
import { serverJvmOptions } from './server-jar.mjs';

const SCHUNK = 'http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox';
const GRASP = 'http://kb.local/rest/kb/bd-thesis-dev.owl#';
const DEFAULT_BASELINE = 'a6107a8';

/** plan.ru restricted to one pair, cut into its numbered operations (each with the file's prefixes). */
function operations(planText, object) {
  const text = planText.replace(/^([ \t]*)#@restrict \(\?object \?gripper\)[ \t]*$/gm,
    `$1VALUES (?object ?gripper) { (<${object}> <${SCHUNK}>) }`);
  const start = text.indexOf('\n# 1.');
  const prefixes = text.slice(0, start).split('\n').filter((l) => l.startsWith('PREFIX')).join('\n');
  return text.slice(start).split(/ ;\n\n(?=# \d\.)/).map((op) => ({ name: op.trim().slice(2, 50).split('\n')[0], text: `${prefixes}\n${op}` }));
}

async function startServer(root, dataDir) {
  const port = await freePort();
  const server = spawn('java', [...serverJvmOptions, '-jar', join(root, 'kb-plugin', 'target', 'kb-server.jar')], {
    cwd: root, env: { ...process.env, PORT: String(port), HOST: '127.0.0.1', DATA_DIR: dataDir, STEP_IMPORT: 'off', WARM_UP: 'off', QUERY_TIMEOUT_SECONDS: '600' },
  });
  let log = '';
  server.stdout.on('data', (d) => (log += d));
  server.stderr.on('data', (d) => (log += d));
  const deadline = Date.now() + 120_000;
  while (!/Knowledge base ready/.test(log)) {
    if (server.exitCode !== null || Date.now() > deadline) throw new Error(`the server did not start:\n${log}`);
    await new Promise((r) => setTimeout(r, 200));
  }
  return { kb: `http://127.0.0.1:${port}/repositories/kb`, stop: () => server.kill() };
}

/** @param {{ root: string }} options */
export async function benchPlanning({ root }) {
  const rev = process.env.BENCH_BASELINE_REV ?? DEFAULT_BASELINE;
  const shown = spawnSync('git', ['show', `${rev}:sparql/planning/plan.ru`], { cwd: root, encoding: 'utf8' });
  if (shown.status !== 0) throw new Error(`cannot read plan.ru at ${rev}: ${shown.stderr}`);
  const versions = { baseline: shown.stdout, current: readFileSync(join(root, 'sparql', 'planning', 'plan.ru'), 'utf8') };
  const dataDir = mkdtempSync(join(tmpdir(), 'kb-bench-planning-'));
  const { kb, stop } = await startServer(root, dataDir);
  const update = (text, infer = true) => post(`${kb}/statements${infer ? '' : '?infer=false'}`, 'application/sparql-update', text);
  try {
    for (const [name, sides, radius] of [['PrismInvalid400', 400, 100], ['PrismValid40', 40, 40]]) {
      const object = GRASP + name;
      await post(`${kb}/statements`, 'text/turtle', prismTurtle(name, name, sides, radius, 30));
      for (const file of ['00-remove-stale-conditions.ru', '10-planar-faces.ru', '20-cylindrical-faces.ru', '30-resting-placements.ru']) {
        const text = readFileSync(join(root, 'sparql', 'annotation', file), 'utf8')
          .replace(/^([ \t]*)#@restrict \?object[ \t]*$/gm, `$1VALUES ?object { <${object}> }`);
        await update(text, false);
      }
      console.log(`\n${name} (${sides} sides, circumradius ${radius} mm) with the Schunk, seconds per operation (baseline ${rev}):`);
      // baseline and current alternate, twice each, so that a slower minute hits both alike; the second of each counts
      const seconds = { baseline: [], current: [] };
      for (const round of [0, 1]) {
        for (const version of ['baseline', 'current']) {
          const times = [];
          for (const op of operations(versions[version], object)) {
            const t = await timed(() => update(op.text));
            if (process.env.BENCH_VERBOSE) console.log(`    (${version}, round ${round + 1}) ${op.name}: ${t.toFixed(2)} s`);
            times.push({ name: op.name, seconds: t });
          }
          if (round === 1) seconds[version] = times;
        }
      }
      const sum = (ts) => ts.reduce((s, t) => s + t.seconds, 0);
      seconds.current.forEach((t, i) => {
        const base = seconds.baseline[i]?.seconds ?? NaN;
        console.log(`  ${t.name.padEnd(48)} ${base.toFixed(2).padStart(6)} → ${t.seconds.toFixed(2).padStart(6)}  (${(base / t.seconds).toFixed(1)}×)`);
      });
      console.log(`  ${'plan.ru in all'.padEnd(48)} ${sum(seconds.baseline).toFixed(2).padStart(6)} → ${sum(seconds.current).toFixed(2).padStart(6)}`
        + `  (${(sum(seconds.baseline) / sum(seconds.current)).toFixed(1)}×)`);
    }
  } finally {
    stop();
    rmSync(dataDir, { recursive: true, force: true });
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  await benchPlanning({ root: join(new URL('.', import.meta.url).pathname, '..') });
}
