// npm run bench -- --protocol: the cost of one small request on a kept-alive connection (what RDF4J's
// client, Jena, rdflib and the GUI do all the time), with the server as shipped (TCP_NODELAY on) against
// the same jar with the JDK HTTP server's default (-Dsun.net.httpserver.nodelay=false) in the same run.
// Each server: an empty data folder, no ontologies, 100 statements uploaded, then N sequential requests
// of each kind after a warm-up. Prints ms per request and the ratio to the baseline.
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { serverJvmOptions } from './server-jar.mjs';

const N = 400;

async function startServer(jar, root, jvmArgs) {
  const work = mkdtempSync(join(tmpdir(), 'kb-bench-protocol-'));
  mkdirSync(join(work, 'ontologies'));
  mkdirSync(join(work, 'no-gui'));
  const child = spawn('java', [...jvmArgs, '-jar', jar], {
    cwd: root,
    env: { ...process.env, PORT: '0', DATA_DIR: join(work, 'data'), ONTOLOGIES_DIR: join(work, 'ontologies'),
      STATIC_DIR: join(work, 'no-gui'), WARM_UP: 'off', STEP_IMPORT: 'off' },
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  const url = await new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/Knowledge base ready at (http:\/\/\S+?)\/? /);
      if (m) resolve(m[1]);
    });
    child.on('exit', (code) => reject(new Error(`server exited (${code}): ${out}`)));
  });
  child.stdout.resume();
  return { url: `${url}/repositories/kb`, stop: () => { child.kill('SIGTERM'); rmSync(work, { recursive: true, force: true }); } };
}

async function perRequest(fn) {
  for (let i = 0; i < 50; i++) await fn();
  const t0 = process.hrtime.bigint();
  for (let i = 0; i < N; i++) await fn();
  return Number(process.hrtime.bigint() - t0) / 1e6 / N;
}

async function measure(repo) {
  const triples = Array.from({ length: 100 }, (_, i) => `<urn:b:s${i}> <urn:b:p> "${i}" .`).join('\n');
  const up = await fetch(`${repo}/statements`, { method: 'POST', headers: { 'Content-Type': 'application/n-triples' }, body: triples });
  if (up.status !== 204) throw new Error(`upload: ${up.status}`);
  const get = (url, accept) => async () => {
    const r = await fetch(url, { headers: accept ? { Accept: accept } : {} });
    await r.arrayBuffer();
    if (r.status !== 200) throw new Error(`${url}: ${r.status}`);
  };
  const query = encodeURIComponent('SELECT ?o WHERE { <urn:b:s7> <urn:b:p> ?o }');
  return {
    'GET /size': await perRequest(get(`${repo}/size`)),
    'SELECT (one row, JSON)': await perRequest(get(`${repo}?query=${query}`, 'application/sparql-results+json')),
    'GET /statements?subj= (binary RDF)': await perRequest(get(`${repo}/statements?subj=${encodeURIComponent('<urn:b:s7>')}`,
      'application/x-binary-rdf')),
  };
}

export async function benchProtocol({ root, jar }) {
  console.log(`\n=== Protocol: one small request on a kept-alive connection (${N} sequential requests each) ===`);
  const results = {};
  for (const [name, args] of [['as shipped (TCP_NODELAY)', serverJvmOptions], ['JDK default (no TCP_NODELAY)', [...serverJvmOptions, '-Dsun.net.httpserver.nodelay=false']]]) {
    const server = await startServer(jar, root, args);
    try {
      results[name] = await measure(server.url);
    } finally {
      server.stop();
    }
  }
  const [shipped, baseline] = Object.values(results);
  for (const kind of Object.keys(shipped)) {
    console.log(`${kind.padEnd(36)} ${shipped[kind].toFixed(2).padStart(7)} ms   baseline ${baseline[kind].toFixed(2).padStart(7)} ms`
      + `   ratio ${(shipped[kind] / baseline[kind]).toFixed(3)}`);
  }
}
