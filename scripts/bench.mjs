// npm run bench: the knowledge base's scale benchmarks (docs/benchmarks.md). Compiles the
// test classes, then runs local.kb.grasp.bench.AnnotationBenchmark on the product's store
// stack; it prints its figures and the ratios against baselines measured in the same run.
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join, dirname, delimiter } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const plugin = join(root, 'kb-plugin');

function run(cmd, args, cwd) {
  const r = spawnSync(cmd, args, { cwd, stdio: 'inherit', shell: process.platform === 'win32' });
  if (r.status !== 0) process.exit(r.status ?? 1);
}

run('mvn', ['-q', '-B', 'test-compile', 'dependency:build-classpath',
  '-Dmdep.outputFile=target/classpath.txt', '-Dmdep.includeScope=test'], plugin);
const classpath = [join(plugin, 'target', 'test-classes'), join(plugin, 'target', 'classes'),
  readFileSync(join(plugin, 'target', 'classpath.txt'), 'utf8').trim()].join(delimiter);
const main = 'local.kb.grasp.bench.AnnotationBenchmark';
// 1. everything in a fresh JVM ("cold" = nothing compiled yet); 2. a second fresh JVM that first
// runs the server's start-up warm-up, then annotates: what an operator meets after `npm start`
run('java', ['-cp', classpath, `-Dproject.root=${root}`, main], root);
run('java', ['-cp', classpath, `-Dproject.root=${root}`, main, '--after-warm-up'], root);
