// The STEP importer's Python environment (step-import/.venv, ignored by git): created and
// filled from step-import/requirements.txt on first use by `npm start`, `npm test` and
// `npm run import-step`, and again whenever requirements.txt changes. Nothing is installed
// by hand. `node scripts/step-import-env.mjs` does it on its own (exit code 1 when it cannot).
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const isWindows = process.platform === 'win32';
export const stepImportDir = join(root, 'step-import');
const venv = join(stepImportDir, '.venv');
const requirements = join(stepImportDir, 'requirements.txt');
const stamp = join(venv, '.requirements-sha256');
/** The venv's interpreter: what the server's worker, the tests and the command line run. */
export const venvPython = isWindows ? join(venv, 'Scripts', 'python.exe') : join(venv, 'bin', 'python');

// cadquery-ocp-novtk 8.0.1.1.0 has wheels for CPython 3.11 to 3.14
const MIN = [3, 11];
const MAX = [3, 14];

function requirementsHash() {
  return createHash('sha256').update(readFileSync(requirements)).digest('hex');
}

/** The first Python 3 on the PATH with a version the wheels exist for: { cmd, version } or { error }. */
function findPython() {
  const candidates = isWindows ? ['py', 'python', 'python3'] : ['python3', 'python3.13', 'python3.12', 'python3.11', 'python3.14', 'python'];
  let tooOld = null;
  for (const cmd of candidates) {
    const args = cmd === 'py' ? ['-3', '-c'] : ['-c'];
    const r = spawnSync(cmd, [...args, 'import sys; print("%d.%d" % sys.version_info[:2])'], { encoding: 'utf8' });
    if (r.error || r.status !== 0) continue;
    const version = r.stdout.trim();
    const [major, minor] = version.split('.').map(Number);
    if (major === 3 && minor >= MIN[1] && minor <= MAX[1]) return { cmd, pre: cmd === 'py' ? ['-3'] : [], version };
    tooOld ??= `${cmd} is Python ${version}`;
  }
  const wanted = `Python ${MIN.join('.')} to ${MAX.join('.')}`;
  return {
    error: tooOld
      ? `The STEP import needs ${wanted} (${tooOld}): install one, e.g. \`apt-get install python3 python3-venv\`.`
      : `The STEP import needs ${wanted}, and no python3 was found: install it, e.g. \`apt-get install python3 python3-venv\`.`,
  };
}

/**
 * Makes sure step-import/.venv exists and holds step-import/requirements.txt.
 * Returns { ok: true, python } or { ok: false, error } (the error already printed).
 */
export function ensureStepImportEnv() {
  const hash = requirementsHash();
  if (existsSync(venvPython) && existsSync(stamp) && readFileSync(stamp, 'utf8').trim() === hash) {
    return { ok: true, python: venvPython };
  }
  const fail = (error) => {
    console.error(error);
    return { ok: false, error };
  };
  const python = findPython();
  if (python.error) return fail(python.error);
  console.log(`Installing the STEP importer (OpenCascade for Python ${python.version}, a ~70 MB download, `
    + 'into step-import/.venv; first run only, this takes a minute or two)…');
  if (!existsSync(venvPython)) {
    const made = spawnSync(python.cmd, [...python.pre, '-m', 'venv', venv], { stdio: ['ignore', 'ignore', 'pipe'], encoding: 'utf8' });
    if (made.status !== 0) {
      rmSync(venv, { recursive: true, force: true });
      const hint = /ensurepip|venv/.test(made.stderr ?? '') ? ' (on Debian/Ubuntu: `apt-get install python3-venv`)' : '';
      return fail(`Cannot create the STEP importer's Python environment with ${python.cmd} -m venv${hint}:\n${(made.stderr ?? '').trim()}`);
    }
  }
  const pip = spawnSync(venvPython, ['-m', 'pip', 'install', '-q', '--disable-pip-version-check', '-r', requirements],
    { stdio: ['ignore', 2, 2] }); // pip's output is diagnostics: stderr (stdout may be a Turtle file)
  if (pip.status !== 0) {
    rmSync(stamp, { force: true });
    return fail('Installing the STEP importer failed (pip, see above); it is tried again on the next run.');
  }
  writeFileSync(stamp, hash + '\n');
  return { ok: true, python: venvPython };
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  process.exit(ensureStepImportEnv().ok ? 0 : 1);
}
