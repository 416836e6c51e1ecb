// npm run import-step -- FILE.step [--name LABEL] [--deflection R] [--angular-deflection A] > part.ttl
// Converts a STEP file to OntoBREP Turtle (step-import/, see step-import/README.md): the Turtle
// on standard output, a summary and warnings on standard error. Creates the importer's Python
// environment first if needed (its message goes to standard error, away from the Turtle).
import { spawnSync } from 'node:child_process';
import { delimiter } from 'node:path';
import { ensureStepImportEnv, stepImportDir } from './step-import-env.mjs';

// the environment's messages must not end up in part.ttl
const log = console.log;
console.log = console.error;
const env = ensureStepImportEnv();
console.log = log;
if (!env.ok) process.exit(1);
// npm runs scripts in the package root; FILE is relative to where the user typed the command
const r = spawnSync(env.python, ['-m', 'step_import', ...process.argv.slice(2)], {
  cwd: process.env.INIT_CWD || process.cwd(),
  env: { ...process.env, PYTHONPATH: [stepImportDir, process.env.PYTHONPATH].filter(Boolean).join(delimiter) },
  stdio: 'inherit',
});
if (r.error) {
  console.error(`Cannot run the STEP importer: ${r.error.message}`);
  process.exit(1);
}
process.exit(r.status ?? 1);
