// npm run bench -- --load: the store under many operators at once (docs/benchmarks.md, "Many
// clients at once"). kb-server.jar is started as `npm start` starts it (a fresh DATA_DIR with the
// demo ontologies, STEP import and warm-up on, loopback, a free port). The demo parts are first
// annotated and planned with the Schunk gripper, as an operator would have left them. Then every
// request kind runs alone (one client: the baseline), then readers and writers run together for a
// while, each sending exactly what the GUI sends: the sparql/ files, filled by the GUI's VALUES
// rules (frontend/src/app/sparql/sparql-text.ts). Prints per request kind the count, errors and
// p50/p95/p99/max latency with the ratio to the baseline, the targets with PASS/FAIL, and what the
// server's log says about LMDB trouble, with the requests that were in flight when it said it.
// A benchmark, not a test: it asserts nothing, and fails only when the server cannot start.
//
// Settings (environment):
//   BENCH_LOAD_SECONDS=120      how long readers and writers run together
//   BENCH_LOAD_READERS=18       clients that read the demo parts
//   BENCH_LOAD_WRITERS=2        clients that upload, annotate, plan and delete small parts
//   BENCH_LOAD_TX_UPLOADS=1     writers upload in a REST transaction (the GUI's way on this store);
//                               otherwise through a temporary graph and parts/accept-upload.ru
//                               (the GUI's way on a store without REST transactions)
//   BENCH_LOAD_SEED=21          the seed of every random choice (same seed, same choices)
//   BENCH_LOAD_BASELINE_RUNS=3  repetitions of each request kind alone
//   BENCH_LOAD_LOG=<file>       also write the server's whole log there (its temporary folder is deleted)
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { availableParallelism, loadavg, tmpdir, totalmem } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { freePort } from './bench-lib.mjs';
import { operatorPath } from './kb-url.mjs';
import { serverJvmOptions } from './server-jar.mjs';
import { ensureStepImportEnv } from './step-import-env.mjs';
import { prismTurtle } from './prism.mjs';

const SCHUNK = 'http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox';
/** What the GUI waits for an answer before it gives up (knowledge-base.service.ts). */
const REQUEST_TIMEOUT_MS = 120_000;
/** Server log lines that tell of trouble in the store (the LMDB read errors seen under concurrency). */
const TROUBLE = /Possible LMDB error|Failed to get statements|Unable to get statements|execution took too long|Exception/;
/** A stack trace's frame: part of the trouble its first line told of, not trouble of its own. */
const STACK_FRAME = /^\s+(at |\.\.\. \d+ more)/;

/** The settings from the environment (the header lists them). */
function readSettings() {
  return {
    seconds: numberSetting('BENCH_LOAD_SECONDS', 120),
    readers: numberSetting('BENCH_LOAD_READERS', 18),
    writers: numberSetting('BENCH_LOAD_WRITERS', 2),
    transactionUploads: process.env.BENCH_LOAD_TX_UPLOADS === '1',
    seed: numberSetting('BENCH_LOAD_SEED', 21),
    baselineRuns: numberSetting('BENCH_LOAD_BASELINE_RUNS', 3),
    // relative to the folder npm was started from, as the other scripts' file arguments
    logFile: process.env.BENCH_LOAD_LOG ? operatorPath(process.env.BENCH_LOAD_LOG) : null,
  };
}

function numberSetting(name, fallback) {
  const value = process.env[name];
  if (value === undefined || value === '') return fallback;
  const n = Number(value);
  if (!Number.isFinite(n) || n < 0) throw new Error(`${name} must be a number >= 0, got '${value}'`);
  return n;
}

// ---- The GUI's VALUES rules: the twins of frontend/src/app/sparql/sparql-text.ts ----

/** `<iri>`, refusing characters that would break out of an IRI reference. */
function iri(value) {
  if (/[<>"{}|^`\\\s]/.test(value)) throw new Error(`not an IRI: ${value}`);
  return `<${value}>`;
}

/** `(<a> <b>)` */
function row(...terms) {
  return `(${terms.join(' ')})`;
}

/** Inserts `VALUES ?var { <iri> … }` on every `#@restrict ?var` line. */
function restrict(text, variable, iris) {
  const marker = new RegExp(`^([ \\t]*)#@restrict \\?${variable}[ \\t]*$`, 'gm');
  if (!marker.test(text)) throw new Error(`no "#@restrict ?${variable}" line in the query`);
  return text.replace(marker, (_m, indent) => `${indent}VALUES ?${variable} { ${iris.map(iri).join(' ')} }`);
}

/** Inserts `VALUES (?a ?b) { rows }` on every `#@restrict (?a ?b)` line. */
function restrictRows(text, variables, rows) {
  const escaped = variables.replace(/[()?]/g, (c) => '\\' + c).replace(/ +/g, '[ \\t]+');
  const marker = new RegExp(`^([ \\t]*)#@restrict ${escaped}[ \\t]*$`, 'gm');
  if (!marker.test(text)) throw new Error(`no "#@restrict ${variables}" line in the update`);
  return text.replace(marker, (_m, indent) => `${indent}VALUES ${variables} { ${rows.join(' ')} }`);
}

/** Fills every empty `VALUES vars { }` block with rows. */
function fillValues(text, vars, rows) {
  const escaped = vars.replace(/[()?]/g, (c) => '\\' + c).replace(/ +/g, '\\s+');
  const block = new RegExp(`VALUES\\s+${escaped}\\s*\\{\\s*\\}`, 'g');
  if (!block.test(text)) throw new Error(`no empty "VALUES ${vars} { }" block in the update`);
  return text.replace(block, `VALUES ${vars} { ${rows.join(' ')} }`);
}

/** Appends a trailing `VALUES vars { rows }` clause to a query. */
function appendValues(text, vars, rows) {
  return `${text.trimEnd()}\nVALUES ${vars} { ${rows.join(' ')} }\n`;
}

/** Replaces every `<placeholder>` IRI with `<value>`. */
function replaceIri(text, placeholder, value) {
  const marked = iri(placeholder);
  if (!text.includes(marked)) throw new Error(`no ${marked} in the update`);
  return text.split(marked).join(iri(value));
}

// ---- The store over HTTP, as the GUI's KnowledgeBase and StoreTransaction send it ----

/** A request that got an HTTP error status, a network error or no answer in time. */
class RequestFailure extends Error {}

/**
 * The HTTP requests: those on their way, by what each one is (`faces`, `upload: ADD`, …), so that
 * a log line or a failure can be read next to the mix of requests the server was answering then;
 * and each one's latency under its name (`steps`), which shows where a step of several requests
 * (an upload, the annotation sequence) spends its time.
 */
class Traffic {
  inFlight = new Map();
  next = 0;
  steps = new Recorder(this);

  /** Runs one request's `work`, in flight meanwhile and timed under `what`. */
  async carry(what, work) {
    const sentAmong = this.mix();
    const id = this.next++;
    this.inFlight.set(id, what);
    const start = performance.now();
    try {
      const value = await work();
      this.steps.record(what, start);
      return value;
    } catch (e) {
      this.steps.record(what, start, e, sentAmong);
      throw e;
    } finally {
      this.inFlight.delete(id);
    }
  }

  /** e.g. "faces x3, plan x1, upload: COMMIT x1" */
  mix() {
    const counts = new Map();
    for (const what of this.inFlight.values()) counts.set(what, (counts.get(what) ?? 0) + 1);
    return [...counts].sort((a, b) => b[1] - a[1]).map(([what, n]) => `${what} x${n}`).join(', ') || 'nothing';
  }
}

/** One client's connection to the repository; every answer is read to its end, as a browser does. */
class StoreClient {
  constructor(repositoryUrl, traffic) {
    this.url = repositoryUrl;
    this.traffic = traffic;
  }

  /** POST, form-encoded, asking for SPARQL JSON: the answer's text. */
  query(text, what, { infer } = {}) {
    const body = new URLSearchParams({ query: text });
    if (infer === false) body.set('infer', 'false');
    return this.send(this.url, {
      method: 'POST',
      headers: { 'Content-Type': 'application/x-www-form-urlencoded', Accept: 'application/sparql-results+json' },
      body,
    }, what);
  }

  update(text, what, { infer } = {}) {
    return this.send(`${this.url}/statements${infer === false ? '?infer=false' : ''}`, {
      method: 'POST', headers: { 'Content-Type': 'application/sparql-update', Accept: 'application/json' }, body: text,
    }, what);
  }

  /** RDF into a named graph (`context`), as the GUI's upload without transactions. */
  upload(turtle, graph, what) {
    return this.send(`${this.url}/statements?context=${encodeURIComponent(iri(graph))}`, {
      method: 'POST', headers: { 'Content-Type': 'text/turtle', Accept: 'application/json' }, body: turtle,
    }, what);
  }

  /** Begins a REST transaction: its URL (from `Location`). */
  async begin(what) {
    let location;
    await this.send(`${this.url}/transactions`, { method: 'POST' }, what, (r) => (location = r.headers.get('Location')));
    if (!location) throw new RequestFailure(`${what}: no Location in the answer`);
    return location;
  }

  /** One action on a transaction's URL (`ADD`, `QUERY`, `COMMIT`, …). */
  action(transaction, name, more, init, what) {
    return this.send(`${transaction}${transaction.includes('?') ? '&' : '?'}action=${name}${more}`, init, what);
  }

  /** One request, its answer read to the end: the answer's text, or a RequestFailure. */
  send(url, init, what, onResponse) {
    return this.traffic.carry(what, async () => {
      let r;
      let text;
      try {
        r = await fetch(url, { ...init, signal: AbortSignal.timeout(REQUEST_TIMEOUT_MS) });
        text = await r.text();
      } catch (e) {
        const why = e.name === 'TimeoutError' ? `no answer after ${REQUEST_TIMEOUT_MS / 1000} s`
          : `${e.message}${e.cause ? ` (${e.cause.message ?? e.cause})` : ''}`;
        throw new RequestFailure(`${what}: ${why}`);
      }
      if (r.status >= 400) throw new RequestFailure(`${what}: HTTP ${r.status} ${text.trim().slice(0, 400)}`);
      onResponse?.(r);
      return text;
    });
  }
}

/** The rows of a SPARQL JSON answer as plain values. */
function rowsOf(answer) {
  return JSON.parse(answer).results.bindings.map((b) => Object.fromEntries(Object.entries(b).map(([k, v]) => [k, v.value])));
}

// ---- What the GUI does, step by step (the services named at each) ----

/**
 * The GUI's store operations for one client: part library (parts.service.ts), drawing
 * (brep-owl-loader.ts), Annotator (annotation.service.ts) and Grasp Planner
 * (grasp-planner.service.ts), with the same files, filling rules and protocol parameters.
 */
function guiOperations(store, files) {
  const pair = (part, gripper) => row(iri(part), iri(gripper));
  /** A query file with a trailing VALUES clause, as the GUI appends it. */
  const ask = (what, file, vars, rows, options) => store.query(appendValues(files.get(file), vars, rows), what, options);
  // geometry is asserted data: the GUI's loader asks for it with infer=false
  const geometry = { infer: false };
  return {
    partList: () => store.query(files.get('parts/list.rq'), 'list'),
    faces: (part) => ask('faces', 'brep/faces.rq', '?object', [iri(part)], geometry),
    triangles: (part) => ask('triangles', 'brep/triangles.rq', '?object', [iri(part)], geometry),
    edges: (part) => ask('edges', 'brep/edges.rq', '?object', [iri(part)], geometry),
    conditions: (part) => ask('conditions', 'annotation/conditions.rq', '?object', [iri(part)]),
    gripper: (gripper) => ask('gripper', 'planning/gripper.rq', '?gripper', [iri(gripper)]),
    matches: (part, gripper) => ask('matches', 'planning/matches.rq', '(?object ?gripper)', [pair(part, gripper)]),
    modes: (part, gripper) => ask('modes', 'planning/modes.rq', '(?object ?gripper)', [pair(part, gripper)]),
    poses: (mode) => ask('poses', 'planning/poses.rq', '?mode', [iri(mode)]),
    grasps: (part, gripper) => ask('grasps', 'planning/grasps.rq', '(?object ?gripper)', [pair(part, gripper)]),

    /** Every annotation/NN-*.ru in name order, restricted to the part, infer=false. */
    async annotate(part) {
      for (const file of files.annotationSequence) {
        const text = files.get(file);
        await store.update(text.includes('#@restrict ?object') ? restrict(text, 'object', [part]) : text,
          `annotate: ${file.replace('annotation/', '')}`, { infer: false });
      }
    },
    /** Rows `(<face> true|false)`: the faces whose flag the operator decided on. */
    setNoGrasp: (rows) => store.update(fillValues(files.get('annotation/no-grasp.ru'), '(?face ?noGrasp)', rows), 'noGrasp'),
    plan: (part, gripper) => store.update(restrictRows(files.get('planning/plan.ru'), '(?object ?gripper)', [pair(part, gripper)]), 'plan'),
    deletePart: (part) => store.update(fillValues(files.get('parts/delete.ru'), '?object', [iri(part)]), 'delete'),

    /**
     * The part library's upload of a Turtle file (PartsService.upload): the shapes already stored,
     * then the file staged (a REST transaction, or a temporary graph), checked there for new
     * OntoBREP parts, and kept; dropped when the check fails.
     */
    async upload(turtle, { transactional }) {
      const shaped = await store.query(files.get('parts/shaped-objects.rq'), 'upload: shaped-objects');
      const stored = new Set(rowsOf(shaped).map((r) => r.object));
      const staging = transactional ? await transactionStaging(store) : temporaryGraphStaging(store, files);
      try {
        await staging.add(turtle);
        const check = appendValues(files.get('parts/uploaded-objects.rq'), '?graph', [iri(staging.graph)]);
        const found = rowsOf(await staging.query(check)).filter((r) => Number(r.faceCount ?? 0) > 0);
        if (found.length === 0) throw new RequestFailure('upload: the check found no OntoBREP part in the file');
        if (found.some((r) => stored.has(r.object))) throw new RequestFailure('upload: the part is already in the store');
        await staging.keep();
      } catch (e) {
        // the GUI ignores a failed rollback (the error before it matters more); the benchmark says so
        await staging.drop().catch((d) => (e.message += `; dropping the upload failed too: ${d.message}`));
        throw e;
      }
    },
  };
}

/** An upload waiting in a REST transaction (the GUI's way on this store): ADD, QUERY, then COMMIT or roll back. */
async function transactionStaging(store) {
  const transaction = await store.begin('upload: begin');
  const graph = `urn:kb:upload:${crypto.randomUUID()}`;
  let ended = false;
  return {
    graph,
    add: (turtle) => store.action(transaction, 'ADD', `&context=${encodeURIComponent(iri(graph))}`,
      { method: 'PUT', headers: { 'Content-Type': 'text/turtle', Accept: 'application/json' }, body: turtle }, 'upload: ADD'),
    query: (text) => store.action(transaction, 'QUERY', '', {
      method: 'POST',
      headers: { 'Content-Type': 'application/x-www-form-urlencoded', Accept: 'application/sparql-results+json' },
      body: new URLSearchParams({ query: text }),
    }, 'upload: check'),
    keep: () => {
      ended = true;
      return store.action(transaction, 'COMMIT', '', { method: 'PUT', headers: { Accept: 'application/json' } }, 'upload: COMMIT');
    },
    drop: async () => {
      if (ended) return;
      ended = true;
      await store.send(transaction, { method: 'DELETE' }, 'upload: rollback');
    },
  };
}

/** An upload waiting in a temporary graph (the GUI's way on a store without REST transactions). */
function temporaryGraphStaging(store, files) {
  const graph = `urn:upload:${crypto.randomUUID()}`;
  const placeholder = 'urn:upload:the-upload';
  return {
    graph,
    add: (turtle) => store.upload(turtle, graph, 'upload: POST into a temporary graph'),
    query: (text) => store.query(text, 'upload: check'),
    keep: () => store.update(replaceIri(files.get('parts/accept-upload.ru'), placeholder, graph), 'upload: accept-upload.ru'),
    drop: () => store.update(replaceIri(files.get('parts/discard-upload.ru'), placeholder, graph), 'upload: discard-upload.ru'),
  };
}

/** The sparql/ files, read once (the GUI caches them too). */
function queryFiles(root) {
  const dir = join(root, 'sparql');
  const cache = new Map();
  return {
    get(path) {
      if (!cache.has(path)) cache.set(path, readFileSync(join(dir, path), 'utf8'));
      return cache.get(path);
    },
    annotationSequence: readdirSync(join(dir, 'annotation')).filter((f) => /^\d\d-.*\.ru$/.test(f)).sort().map((f) => `annotation/${f}`),
  };
}

// ---- The parts the writers upload ----

/** A regular prism (scripts/prism.mjs) in a namespace of its own, so that every upload is a new part. */
function prismPart(name, sides, radius = 25, height = 30) {
  const stem = name.toLowerCase();
  const ns = `http://kb.local/rest/kb/cad/${stem}.owl#`;
  const turtle = prismTurtle(name, `Load ${name}`, sides, radius, height, stem, `${ns}${name}`);
  return { iri: `${ns}${name}`, faces: sides + 2, turtle, face: (k) => `${ns}Face${k}` };
}

// ---- Random choices that repeat with the seed ----

/** mulberry32: a small seeded generator of numbers in [0, 1). */
function seededRandom(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const pick = (random, items) => items[Math.floor(random() * items.length)];

// ---- Latencies per request kind ----

/** Latencies and failures per request kind; a failed request's latency counts too (a time-out is slow). */
class Recorder {
  kinds = new Map();

  constructor(traffic) {
    this.traffic = traffic;
  }

  /** Runs `work`, timing it under `kind`; a failure is counted, never thrown: { ok, value }. */
  async measure(kind, work) {
    const sentAmong = this.traffic.mix();
    const start = performance.now();
    try {
      const value = await work();
      this.record(kind, start);
      return { ok: true, value };
    } catch (e) {
      this.record(kind, start, e, sentAmong);
      return { ok: false };
    }
  }

  /**
   * One latency from `start` (performance.now()) until now; when it failed, its `error` and the
   * requests in flight when it was sent (`sentAmong`) and when it failed.
   */
  record(kind, start, error, sentAmong) {
    const entry = this.entry(kind);
    entry.seconds.push((performance.now() - start) / 1000);
    if (!error) return;
    entry.errors += 1;
    if (entry.firstErrors.length < 3) entry.firstErrors.push({ message: error.message, sentAmong, failedAmong: this.traffic.mix() });
  }

  entry(kind) {
    if (!this.kinds.has(kind)) this.kinds.set(kind, { seconds: [], errors: 0, firstErrors: [] });
    return this.kinds.get(kind);
  }
}

/** The p-quantile (0..1) by nearest rank. */
function percentile(sorted, p) {
  return sorted.length ? sorted[Math.max(0, Math.ceil(p * sorted.length) - 1)] : NaN;
}

function summary(entry) {
  const sorted = [...entry.seconds].sort((a, b) => a - b);
  return { count: sorted.length, errors: entry.errors, p50: percentile(sorted, 0.5), p95: percentile(sorted, 0.95),
    p99: percentile(sorted, 0.99), max: sorted.at(-1) ?? NaN };
}

// ---- Readers and writers ----

/** What a reader asks, one request each, about a planned demo part (the part library, Annotator and Planner's reads). */
const READS = {
  list: (gui) => gui.partList(),
  faces: (gui, part) => gui.faces(part.iri),
  triangles: (gui, part) => gui.triangles(part.iri),
  edges: (gui, part) => gui.edges(part.iri),
  conditions: (gui, part) => gui.conditions(part.iri),
  gripper: (gui) => gui.gripper(SCHUNK),
  matches: (gui, part) => gui.matches(part.iri, SCHUNK),
  modes: (gui, part) => gui.modes(part.iri, SCHUNK),
  poses: (gui, part, random) => gui.poses(pick(random, part.modes)),
  grasps: (gui, part) => gui.grasps(part.iri, SCHUNK),
};
const WRITES = ['upload', 'annotate', 'noGrasp', 'plan', 'delete'];

/** One reader: random reads of random demo parts, back to back, until `running()` says stop. */
async function reader(gui, recorder, parts, random, running) {
  while (running()) {
    const kind = pick(random, Object.keys(READS));
    const part = pick(random, parts);
    await recorder.measure(kind, () => READS[kind](gui, part, random));
  }
}

/**
 * One writer's round with a part of its own (6 to 20 faces): upload, annotate, flag a side face
 * noGrasp, match and plan with the Schunk gripper, read the modes, delete. An uploaded part is
 * always deleted, whatever failed in between, so that the store keeps its size.
 */
async function writerRound(gui, recorder, name, random, { transactional }) {
  const part = prismPart(name, 4 + Math.floor(random() * 15));
  const uploaded = await recorder.measure('upload', () => gui.upload(part.turtle, { transactional }));
  if (!uploaded.ok) return;
  await recorder.measure('annotate', () => gui.annotate(part.iri));
  await recorder.measure('noGrasp', () => gui.setNoGrasp([row(iri(part.face(3)), 'true')]));
  await recorder.measure('matches', () => gui.matches(part.iri, SCHUNK));
  await recorder.measure('plan', () => gui.plan(part.iri, SCHUNK));
  await recorder.measure('modes', () => gui.modes(part.iri, SCHUNK));
  await recorder.measure('delete', () => gui.deletePart(part.iri));
}

/**
 * The demo parts as an operator leaves them: annotated and planned with the Schunk gripper; with
 * their planned modes (what poses.rq is asked about). Not timed.
 */
async function prepareDemoParts(gui) {
  const parts = rowsOf(await gui.partList()).map((r) => ({ iri: r.object, label: r.label, faces: Number(r.faceCount) }));
  for (const part of parts) {
    await gui.annotate(part.iri);
    await gui.plan(part.iri, SCHUNK);
    part.modes = [...new Set(rowsOf(await gui.modes(part.iri, SCHUNK)).map((r) => r.mode))];
  }
  return parts;
}

/** Each request kind alone, one client: `rounds` times every read of every part, and a writer's round. */
async function measureAlone(gui, recorder, parts, { rounds, random, transactional, name }) {
  for (let round = 1; round <= rounds; round++) {
    for (const kind of Object.keys(READS)) {
      for (const part of parts) await recorder.measure(kind, () => READS[kind](gui, part, random));
    }
    await writerRound(gui, recorder, `${name}${round}`, random, { transactional });
  }
}

/** Readers and writers together for `seconds`; readers go on until the last writer's round is done. */
async function underLoad(makeGui, recorder, parts, settings) {
  const until = Date.now() + settings.seconds * 1000;
  let writersDone = false;
  const writers = Array.from({ length: settings.writers }, async (_x, w) => {
    const gui = makeGui();
    const random = seededRandom(settings.seed + 1000 + w);
    for (let round = 1; Date.now() < until; round++) {
      await writerRound(gui, recorder, `LoadW${w + 1}R${round}`, random, { transactional: settings.transactionUploads });
    }
  });
  const readers = Array.from({ length: settings.readers }, (_x, r) =>
    reader(makeGui(), recorder, parts, seededRandom(settings.seed + 1 + r), () => Date.now() < until || !writersDone));
  await Promise.all(writers);
  writersDone = true;
  await Promise.all(readers);
}

// ---- The server and its log ----

/**
 * The server's stdout and stderr, line by line; a line that tells of trouble (TROUBLE, outside a
 * stack trace's frames) is kept with the benchmark's phase and the mix of requests in flight when
 * it arrived.
 */
class ServerLog {
  lines = [];
  trouble = [];
  phase = 'start-up';
  partial = '';

  constructor(traffic) {
    this.traffic = traffic;
  }

  get text() {
    return this.lines.join('\n') + this.partial;
  }

  take(chunk) {
    const parts = (this.partial + chunk).split(/\r?\n/);
    this.partial = parts.pop();
    for (const line of parts) {
      this.lines.push(line);
      if (TROUBLE.test(line) && !STACK_FRAME.test(line)) {
        this.trouble.push({ index: this.lines.length - 1, phase: this.phase, mix: this.traffic.mix() });
      }
    }
  }
}

/** kb-server.jar as `npm start` runs it, on a free loopback port; resolves once its warm-up is done. */
async function startServer(root, work, log) {
  // as npm start: the STEP importer's environment first (a ready one is only checked)
  ensureStepImportEnv();
  const port = await freePort();
  const child = spawn('java', [...serverJvmOptions, '-jar', join(root, 'kb-plugin', 'target', 'kb-server.jar')], {
    cwd: root,
    env: { ...process.env, PORT: String(port), HOST: '127.0.0.1', DATA_DIR: join(work, 'data'), WARM_UP: 'on', STEP_IMPORT: 'on' },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  child.stdout.on('data', (d) => log.take(String(d)));
  child.stderr.on('data', (d) => log.take(String(d)));
  const server = { child, url: `http://127.0.0.1:${port}/repositories/kb` };
  // the operators come after the warm-up, which otherwise shares the CPU with the baseline
  const deadline = Date.now() + 300_000;
  while (!(/Knowledge base ready/.test(log.text) && /query engine warmed up|warm-up skipped/.test(log.text))) {
    if (child.exitCode !== null) throw new Error(`the server exited (${child.exitCode}):\n${log.text}`);
    if (Date.now() > deadline) {
      await stopServer(server);
      throw new Error(`the server was not ready and warmed up after 300 s:\n${log.text}`);
    }
    await new Promise((r) => setTimeout(r, 200));
  }
  return server;
}

/**
 * CPU seconds the process has used (Linux's /proc/<pid>/stat, user + system), or null elsewhere:
 * how much of the machine the server took under load.
 */
function cpuSeconds(pid) {
  try {
    const fields = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
    // utime and stime are fields 14 and 15 of the line, in clock ticks (100 a second on Linux)
    return (Number(fields[11]) + Number(fields[12])) / 100;
  } catch {
    return null;
  }
}

async function stopServer(server) {
  if (server.child.exitCode === null) server.child.kill('SIGTERM');
  await new Promise((r) => (server.child.exitCode !== null ? r() : server.child.on('exit', r)));
}

// ---- The report ----

const ms = (s) => (Number.isFinite(s) ? `${(s * 1000).toFixed(0)} ms` : '-');

/** One row per kind (in the order given) that either recorder has. */
function printTable(loaded, alone, order) {
  const kinds = order.filter((k) => loaded.kinds.has(k) || alone.kinds.has(k));
  const header = ['kind', 'count', 'errors', 'p50', 'p95', 'p99', 'max', 'alone p50', 'loaded/alone'];
  const rows = kinds.map((kind) => {
    const l = summary(loaded.entry(kind));
    const a = summary(alone.entry(kind));
    return [kind, String(l.count), String(l.errors), ms(l.p50), ms(l.p95), ms(l.p99), ms(l.max), ms(a.p50),
      Number.isFinite(l.p50 / a.p50) ? `${(l.p50 / a.p50).toFixed(1)}x` : '-'];
  });
  const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const line = (cells) => '  ' + cells.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ');
  console.log(line(header));
  for (const r of rows) console.log(line(r));
}

function printErrors(recorder, title) {
  const failing = [...recorder.kinds].filter(([, e]) => e.errors > 0);
  if (!failing.length) return;
  console.log(`\n  ${title}:`);
  for (const [kind, e] of failing) {
    console.log(`  ${kind}: ${e.errors} failed; the first:`);
    for (const f of e.firstErrors) {
      console.log(`    - ${f.message}\n      in flight when it was sent: ${f.sentAmong}\n      in flight when it failed: ${f.failedAmong}`);
    }
  }
}

/** The targets, each with PASS or FAIL: printed, never asserted. */
function printTargets(loaded, writerFaces) {
  const reads = Object.keys(READS).filter((k) => loaded.kinds.has(k)).map((k) => [k, summary(loaded.entry(k))]);
  const worstRead = reads.reduce((w, r) => (!w || r[1].p99 > w[1].p99 ? r : w), null);
  const plan = summary(loaded.entry('plan'));
  const del = summary(loaded.entry('delete'));
  const errors = [...loaded.kinds.values()].reduce((n, e) => n + e.errors, 0);
  // n/a: nothing of the kind ran (no readers, or no writers)
  const verdict = (seconds, limit) => (!Number.isFinite(seconds) ? 'n/a ' : seconds <= limit ? 'PASS' : 'FAIL');
  console.log('\n  targets:');
  console.log(`  ${verdict(worstRead?.[1].p99, 1)}  reads p99 <= 1 s: worst ${worstRead?.[0]} ${ms(worstRead?.[1].p99)}`);
  console.log(`  ${verdict(plan.p95, 3)}  plan p95 <= 3 s (parts of ${writerFaces} faces): ${ms(plan.p95)}`);
  console.log(`  ${verdict(del.p95, 2)}  delete p95 <= 2 s: ${ms(del.p95)}`);
  console.log(`  ${verdict(errors, 0)}  0 errors: ${errors}`);
}

/** What a log line says, without its time stamp and thread name: lines that differ only in those are one message. */
function messageOf(line) {
  return line.replace(/^(\[[^\]]*\]\s*)+/, '').trim();
}

/**
 * The log lines that tell of trouble, counted by message, and the first line of each message
 * with its context and the requests in flight when it arrived.
 */
function printLogScan(log) {
  console.log(`\n  server log: ${log.lines.length} lines, ${log.trouble.length} telling of trouble (${TROUBLE.source})`);
  const byMessage = new Map();
  for (const t of log.trouble) {
    const message = messageOf(log.lines[t.index]);
    if (!byMessage.has(message)) byMessage.set(message, { first: t, count: 0 });
    byMessage.get(message).count += 1;
  }
  for (const [message, { count }] of byMessage) console.log(`    ${String(count).padStart(4)}x ${message.slice(0, 200)}`);
  for (const { first } of [...byMessage.values()].slice(0, 8)) {
    console.log(`\n  --- log line ${first.index + 1} (${first.phase}; in flight: ${first.mix})`);
    const last = Math.min(log.lines.length - 1, first.index + 10);
    for (let i = Math.max(0, first.index - 2); i <= last; i++) console.log(`  | ${log.lines[i]}`);
  }
}

// ---- The benchmark ----

/** @param {{ root: string }} options */
export async function benchLoad({ root }) {
  const settings = readSettings();
  const work = mkdtempSync(join(tmpdir(), 'kb-bench-load-'));
  const traffic = new Traffic();
  const log = new ServerLog(traffic);
  const files = queryFiles(root);
  const startLoad = loadavg()[0];
  console.log(`\n== many clients at once: ${settings.readers} readers, ${settings.writers} writers `
    + `(uploads ${settings.transactionUploads ? 'in a REST transaction' : 'through a temporary graph'}), ${settings.seconds} s, seed ${settings.seed}`);
  console.log(`  machine: ${availableParallelism()} cores, ${(totalmem() / 2 ** 30).toFixed(1)} GiB RAM, load average ${startLoad.toFixed(1)} at the start`);
  let server;
  try {
    server = await startServer(root, work, log);
  } catch (e) {
    rmSync(work, { recursive: true, force: true });
    throw e;
  }
  try {
    const makeGui = () => guiOperations(new StoreClient(server.url, traffic), files);
    const gui = makeGui();
    log.phase = 'setup';
    const parts = (await prepareDemoParts(gui)).filter((p) => p.modes.length);
    console.log(`  demo parts, annotated and planned: ${parts.map((p) => `${p.label} (${p.faces} faces, ${p.modes.length} modes)`).join(', ')}`);

    log.phase = 'baseline';
    const random = seededRandom(settings.seed);
    const transactional = settings.transactionUploads;
    // one uncounted round first: the JIT compiles the paths the warm-up did not take
    await measureAlone(gui, new Recorder(traffic), parts, { rounds: 1, random, transactional, name: 'LoadFirst' });
    traffic.steps = new Recorder(traffic);
    const alone = new Recorder(traffic);
    await measureAlone(gui, alone, parts, { rounds: settings.baselineRuns, random, transactional, name: 'LoadAlone' });

    log.phase = 'load';
    const aloneSteps = traffic.steps;
    traffic.steps = new Recorder(traffic);
    const loaded = new Recorder(traffic);
    const started = performance.now();
    const serverCpuBefore = cpuSeconds(server.child.pid);
    const clientCpuBefore = process.cpuUsage();
    await underLoad(makeGui, loaded, parts, settings);
    const seconds = (performance.now() - started) / 1000;
    const serverCpu = cpuSeconds(server.child.pid) - serverCpuBefore;
    const clientCpu = process.cpuUsage(clientCpuBefore);
    const loadedSteps = traffic.steps;
    log.phase = 'after the load';
    // what the server logs shortly after (a failure's stack trace) still counts
    await new Promise((r) => setTimeout(r, 1000));

    const requests = [...loaded.kinds.values()].reduce((n, e) => n + e.seconds.length, 0);
    console.log(`\n  under load: ${seconds.toFixed(0)} s, ${requests} operations (${(requests / seconds).toFixed(1)}/s), `
      + `${loaded.entry('delete').seconds.length} writer rounds; load average ${loadavg()[0].toFixed(1)} at the end; `
      + `alone: ${settings.baselineRuns} rounds over ${parts.length} parts`);
    const cores = (cpu) => `${(cpu / seconds).toFixed(2)} cores`;
    console.log(`  CPU under load: the server ${serverCpuBefore === null ? 'unknown' : cores(serverCpu)}, `
      + `these clients ${cores((clientCpu.user + clientCpu.system) / 1e6)}, of ${availableParallelism()}`);
    console.log('  (upload and annotate are the GUI\'s steps of several requests: upload = shaped-objects.rq, staging, check, keep;'
      + ' annotate = the NN-*.ru sequence)\n');
    printTable(loaded, alone, [...Object.keys(READS), ...WRITES]);
    console.log('\n  the single requests inside upload, annotate (and the rollback or discard of a failed upload):');
    printTable(loadedSteps, aloneSteps, [...loadedSteps.kinds.keys(), ...aloneSteps.kinds.keys()]
      .filter((k, i, all) => k.includes(': ') && all.indexOf(k) === i));
    printErrors(alone, 'failures alone');
    printErrors(loaded, 'failures under load');
    printTargets(loaded, '6-20');
    printLogScan(log);
  } finally {
    await stopServer(server);
    if (settings.logFile) writeFileSync(settings.logFile, log.text);
    rmSync(work, { recursive: true, force: true });
  }
}

// `node scripts/bench-load.mjs` runs it without the build bench.mjs does first
if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  await benchLoad({ root: join(fileURLToPath(new URL('.', import.meta.url)), '..') });
}
