// npm test: run every test suite, stream its output, and print as the last line
//   "N passed, N failed" (", N skipped" when some were skipped).
// A suite is { name, run }: run() resolves to { passed, failed, skipped, ok }, where ok = the tool's own
// verdict (exit code). Add suites (frontend vitest, playwright, …) to the SUITES list below.
import { spawn } from 'node:child_process';
import { accessSync, constants, existsSync, readFileSync, readdirSync, rmSync, statSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ensureStepImportEnv, stepImportDir } from './step-import-env.mjs';
import { ensureVenv } from './python-venv.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const isWindows = process.platform === 'win32';

// ---- first, in one line, what a fresh machine lacks (instead of a failure at the end) ----
// the browser of the GUI's end-to-end tests: the same path as frontend/playwright.config.ts
const chromium = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const chromiumMissing = !isExecutableFile(chromium);
if (chromiumMissing) {
  console.log(`Chromium is missing (${chromium || 'CHROMIUM_PATH is empty'}): the GUI end-to-end tests will not run. `
    + 'Install it with "apt-get install chromium" (.ci/run installs it), or point CHROMIUM_PATH at a Chromium binary.');
}

function isExecutableFile(path) {
  try {
    accessSync(path, constants.X_OK);
    return statSync(path).isFile();
  } catch {
    return false;
  }
}

/** Runs a command with inherited output; resolves to its exit code (127 if it cannot start). */
function exec(cmd, args, options = {}) {
  return new Promise((resolve) => {
    const child = spawn(cmd, args, { cwd: root, stdio: 'inherit', shell: isWindows, ...options });
    child.on('error', (e) => {
      console.error(`Cannot run ${cmd}: ${e.message}`);
      resolve(127);
    });
    child.on('exit', (code, signal) => resolve(code ?? (signal ? 128 : 1)));
  });
}

/** All folders named `name` under dir (skipping node_modules and .git). */
function findDirs(dir, name, found = []) {
  let entries;
  try {
    entries = readdirSync(dir, { withFileTypes: true });
  } catch {
    return found;
  }
  for (const e of entries) {
    if (!e.isDirectory() || e.name === 'node_modules' || e.name === '.git') continue;
    const p = join(dir, e.name);
    if (e.name === name) found.push(p);
    else findDirs(p, name, found);
  }
  return found;
}

const REPORT_DIRS = ['surefire-reports', 'failsafe-reports'];

/** Sums tests/failures/errors/skipped over the Surefire and Failsafe XML reports below root. */
function surefireCounts() {
  const c = { tests: 0, failures: 0, errors: 0, skipped: 0, files: 0 };
  for (const dir of REPORT_DIRS.flatMap((name) => findDirs(root, name))) {
    if (!dir.includes('target')) continue;
    for (const f of readdirSync(dir)) {
      if (!/^TEST-.*\.xml$/.test(f)) continue;
      const xml = readFileSync(join(dir, f), 'utf8');
      const tag = xml.match(/<testsuite\b[^>]*>/);
      if (!tag) continue;
      const attr = (n) => Number((tag[0].match(new RegExp(`\\s${n}="(\\d+)"`)) || [0, 0])[1]);
      c.tests += attr('tests');
      c.failures += attr('failures');
      c.errors += attr('errors');
      c.skipped += attr('skipped');
      c.files += 1;
    }
  }
  return c;
}

const maven = {
  name: 'Maven (JUnit)',
  async run() {
    // stale reports of an earlier run must not be counted
    for (const dir of REPORT_DIRS.flatMap((name) => findDirs(root, name))) rmSync(dir, { recursive: true, force: true });
    // verify = unit tests and RDF4J's repository suite (both in the test phase), then package (the shipped jars), then the integration
    // tests on the jars. A failing test does not stop the later ones (they are counted from the reports);
    // a build error still does.
    const code = await exec('mvn', ['-B', 'verify', '-Dmaven.test.failure.ignore=true']);
    const c = surefireCounts();
    const failed = c.failures + c.errors;
    return { passed: c.tests - failed - c.skipped, failed, skipped: c.skipped, ok: code === 0 };
  },
};

// ---- the GUI (frontend/): dependencies on first run, build, vitest, playwright ----
const frontend = join(root, 'frontend');
const npm = isWindows ? 'npm.cmd' : 'npm';

/**
 * Installs the GUI's dependencies when node_modules is missing or older than package-lock.json
 * (a dependency was added since: npm writes node_modules/.package-lock.json on every install);
 * never downloads a browser.
 */
async function frontendDeps() {
  const installed = join(frontend, 'node_modules', '.package-lock.json');
  const lockFile = join(frontend, 'package-lock.json');
  if (existsSync(join(frontend, 'node_modules', '.bin')) && existsSync(installed)
    && (!existsSync(lockFile) || statSync(installed).mtimeMs >= statSync(lockFile).mtimeMs)) return true;
  console.log('Installing the GUI dependencies (first run, or package-lock.json changed)…');
  const lock = existsSync(join(frontend, 'package-lock.json'));
  return (await exec(npm, [lock ? 'ci' : 'install', '--no-audit', '--no-fund'], {
    cwd: frontend, env: { ...process.env, PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1' },
  })) === 0;
}

function readJson(path) {
  try {
    return JSON.parse(readFileSync(path, 'utf8'));
  } catch {
    return null;
  }
}

const vitest = {
  name: 'GUI unit tests (vitest)',
  async run() {
    if (!(await frontendDeps())) return { passed: 0, failed: 0, skipped: 0, ok: false };
    const report = join(frontend, 'test-results', 'vitest.json');
    rmSync(report, { force: true });
    const code = await exec(npm, ['run', 'test:unit'], { cwd: frontend });
    const r = readJson(report);
    if (!r) return { passed: 0, failed: 0, skipped: 0, ok: false };
    return { passed: r.numPassedTests, failed: r.numFailedTests, skipped: r.numPendingTests + (r.numTodoTests ?? 0), ok: code === 0 };
  },
};

const playwright = {
  name: 'GUI end-to-end (playwright, chromium, real server)',
  async run() {
    if (chromiumMissing) return { passed: 0, failed: 0, skipped: 0, ok: false, notRun: `Chromium is missing: ${chromium}` };
    if (!(await frontendDeps())) return { passed: 0, failed: 0, skipped: 0, ok: false };
    // always build: the e2e tests run against the GUI the server serves
    if ((await exec(npm, ['run', 'build'], { cwd: frontend })) !== 0) return { passed: 0, failed: 0, skipped: 0, ok: false };
    const report = join(frontend, 'test-results', 'playwright.json');
    // written by e2e/global-setup.ts when the run ends: the server's log lines of store trouble
    const storeLog = join(frontend, 'test-results', 'store-log-check.json');
    rmSync(report, { force: true });
    rmSync(storeLog, { force: true });
    const code = await exec(npm, ['run', 'test:e2e'], { cwd: frontend });
    const r = readJson(report);
    if (!r || !r.stats) return { passed: 0, failed: 0, skipped: 0, ok: false };
    const s = r.stats;
    const trouble = readJson(storeLog)?.trouble ?? [];
    if (trouble.length) console.log(`The store's log told of LMDB trouble during the run (counted as 1 failed test):\n  ${trouble.join('\n  ')}`);
    return { passed: s.expected + (s.flaky ?? 0), failed: s.unexpected + (trouble.length ? 1 : 0), skipped: s.skipped, ok: code === 0 };
  },
};

// ---- the STEP importer (step-import/): pytest in its virtual environment ----
// The environment is made before any suite runs: the Maven suite's STEP endpoint tests need it too.
const stepEnv = ensureStepImportEnv();

const pytest = {
  name: 'STEP importer (pytest, OpenCascade)',
  async run() {
    if (!stepEnv.ok) return { passed: 0, failed: 0, skipped: 0, ok: false };
    const report = join(stepImportDir, 'test-results', 'pytest.xml');
    rmSync(report, { force: true });
    const code = await exec(stepEnv.python, ['-m', 'pytest', 'tests', '-q', '-p', 'no:cacheprovider', `--junitxml=${report}`],
      { cwd: stepImportDir });
    if (!existsSync(report)) return { passed: 0, failed: 0, skipped: 0, ok: false };
    const tag = readFileSync(report, 'utf8').match(/<testsuite\b[^>]*>/);
    const attr = (n) => Number(((tag ? tag[0] : '').match(new RegExp(`\\s${n}="(\\d+)"`)) || [0, 0])[1]);
    const failed = attr('failures') + attr('errors');
    return { passed: attr('tests') - failed - attr('skipped'), failed, skipped: attr('skipped'), ok: code === 0 };
  },
};

// ---- the store's protocol with Python's clients (client-tests/python): rdflib and SPARQLWrapper ----
// against the kb-server.jar that the Maven suite built, in their own virtual environment.
const clientTestsDir = join(root, 'client-tests', 'python');

/** Counts of a pytest JUnit XML report, or null when there is none. */
function junitCounts(report) {
  if (!existsSync(report)) return null;
  const tag = readFileSync(report, 'utf8').match(/<testsuite\b[^>]*>/);
  const attr = (n) => Number(((tag ? tag[0] : '').match(new RegExp(`\\s${n}="(\\d+)"`)) || [0, 0])[1]);
  const failed = attr('failures') + attr('errors');
  return { passed: attr('tests') - failed - attr('skipped'), failed, skipped: attr('skipped') };
}

const pythonClients = {
  name: 'Python clients of the store (pytest: rdflib, SPARQLWrapper)',
  async run() {
    const env = ensureVenv({ dir: join(clientTestsDir, '.venv'), requirements: join(clientTestsDir, 'requirements.txt'),
      purpose: 'the Python client tests (rdflib, SPARQLWrapper)' });
    if (!env.ok) return { passed: 0, failed: 0, skipped: 0, ok: false };
    const report = join(clientTestsDir, 'test-results', 'pytest.xml');
    rmSync(report, { force: true });
    const code = await exec(env.python, ['-m', 'pytest', '.', '-q', '-p', 'no:cacheprovider', `--junitxml=${report}`],
      { cwd: clientTestsDir });
    const c = junitCounts(report);
    return c ? { ...c, ok: code === 0 } : { passed: 0, failed: 0, skipped: 0, ok: false };
  },
};

// ---- SUITES: add more here ----
const SUITES = [maven, pythonClients, pytest, vitest, playwright];

const total = { passed: 0, failed: 0, skipped: 0 };
const broken = [];
const notRun = [];
for (const suite of SUITES) {
  console.log(`\n=== ${suite.name} ===`);
  let r;
  try {
    r = await suite.run();
  } catch (e) {
    console.error(`${suite.name} could not run: ${e.message}`);
    r = { passed: 0, failed: 0, skipped: 0, ok: false };
  }
  total.passed += r.passed;
  total.failed += r.failed;
  total.skipped += r.skipped;
  if (r.notRun) {
    console.log(`${suite.name}: NOT RUN (${r.notRun})`);
    notRun.push(suite.name);
    continue;
  }
  console.log(`${suite.name}: ${r.passed} passed, ${r.failed} failed${r.skipped ? `, ${r.skipped} skipped` : ''}`
    + (r.ok ? '' : ' (the suite reported failure)'));
  if (!r.ok) broken.push(suite.name);
}
if (broken.length) console.log(`Failed suites: ${broken.join(', ')}`);
if (notRun.length) console.log(`Suites not run: ${notRun.join(', ')}${chromiumMissing ? ' (Chromium is missing, see the first line)' : ''}`);
console.log(`${total.passed} passed, ${total.failed} failed${total.skipped ? `, ${total.skipped} skipped` : ''}`
  + (notRun.length ? `, ${notRun.length} suite${notRun.length > 1 ? 's' : ''} not run` : ''));
process.exit(total.failed > 0 || broken.length > 0 || notRun.length > 0 ? 1 : 0);
