// A Python virtual environment filled from a requirements file, made on first use and again whenever
// the file changes (a hash of it is kept in the environment). Nothing is installed by hand.
//   ensureVenv({ dir, requirements, purpose }) -> { ok: true, python } | { ok: false, error }
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const isWindows = process.platform === 'win32';

/** The first python3 on the PATH whose version is at least `min` ([major, minor]). */
function findPython(min) {
  const candidates = isWindows ? ['py', 'python', 'python3'] : ['python3', 'python'];
  for (const cmd of candidates) {
    const pre = cmd === 'py' ? ['-3'] : [];
    const r = spawnSync(cmd, [...pre, '-c', 'import sys; print("%d.%d" % sys.version_info[:2])'], { encoding: 'utf8' });
    if (r.error || r.status !== 0) continue;
    const [major, minor] = r.stdout.trim().split('.').map(Number);
    if (major === min[0] && minor >= min[1]) return { cmd, pre, version: r.stdout.trim() };
  }
  return null;
}

export function ensureVenv({ dir, requirements, purpose, min = [3, 9] }) {
  const python = isWindows ? join(dir, 'Scripts', 'python.exe') : join(dir, 'bin', 'python');
  const stamp = join(dir, '.requirements-sha256');
  const hash = createHash('sha256').update(readFileSync(requirements)).digest('hex');
  if (existsSync(python) && existsSync(stamp) && readFileSync(stamp, 'utf8').trim() === hash) return { ok: true, python };
  const fail = (error) => {
    console.error(error);
    return { ok: false, error };
  };
  const found = findPython(min);
  if (!found) return fail(`${purpose} needs Python ${min.join('.')}+ with venv (e.g. \`apt-get install python3 python3-venv\`).`);
  console.log(`Installing ${purpose} (Python ${found.version}, from PyPI into ${dir}; first run only)…`);
  if (!existsSync(python)) {
    const made = spawnSync(found.cmd, [...found.pre, '-m', 'venv', dir], { stdio: ['ignore', 'ignore', 'pipe'], encoding: 'utf8' });
    if (made.status !== 0) {
      rmSync(dir, { recursive: true, force: true });
      return fail(`Cannot create the Python environment for ${purpose} (${found.cmd} -m venv):\n${(made.stderr ?? '').trim()}`);
    }
  }
  const pip = spawnSync(python, ['-m', 'pip', 'install', '-q', '--disable-pip-version-check', '-r', requirements], { stdio: ['ignore', 2, 2] });
  if (pip.status !== 0) {
    rmSync(stamp, { force: true });
    return fail(`Installing ${purpose} failed (pip, see above); it is tried again on the next run.`);
  }
  writeFileSync(stamp, hash + '\n');
  return { ok: true, python };
}
