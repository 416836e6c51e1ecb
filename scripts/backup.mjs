// npm run backup [-- FILE.trig]: a TriG dump of the whole knowledge base (every graph, every term as
// stored), by default backups/kb-<date>-<time>.trig. A running server is backed up over HTTP;
// otherwise the store in DATA_DIR is read directly. Restore with npm run restore -- FILE.
import { spawnSync } from 'node:child_process';
import { createWriteStream, mkdirSync, renameSync, rmSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { Readable } from 'node:stream';
import { pipeline } from 'node:stream/promises';
import { root, ensureServerJar } from './server-jar.mjs';
import { kbUrl, serverRunning, operatorPath } from './kb-url.mjs';

const stamp = new Date().toISOString().replace(/[:]/g, '-').replace(/\..*$/, '');
const file = process.argv[2] ? operatorPath(process.argv[2]) : join(root, 'backups', `kb-${stamp}.trig`);
mkdirSync(dirname(file), { recursive: true });

if (await serverRunning()) {
  const size = (await (await fetch(`${kbUrl}/repositories/kb/size`)).text()).trim();
  console.log(`Backing up ${size} statements from the running knowledge base at ${kbUrl}…`);
  const r = await fetch(`${kbUrl}/repositories/kb/statements?infer=false`, { headers: { Accept: 'application/trig' } });
  if (!r.ok) {
    console.error(`The server refused the backup (HTTP ${r.status}): ${(await r.text()).trim()}`);
    process.exit(1);
  }
  const partial = `${file}.partial`; // only a complete file takes the name
  try {
    await pipeline(Readable.fromWeb(r.body), createWriteStream(partial));
  } catch (e) {
    rmSync(partial, { force: true });
    console.error(`The backup was cut off: ${e.message}`);
    process.exit(1);
  }
  renameSync(partial, file);
  console.log(`Backed up ${size} statements to ${file}`);
} else {
  console.log(`No server at ${kbUrl}: backing up the store in ${process.env.DATA_DIR ?? './data'} directly.`);
  const jar = ensureServerJar();
  const r = spawnSync('java', ['-cp', jar, 'local.kb.grasp.server.StoreBackup', 'export', file], { cwd: root, stdio: 'inherit' });
  process.exit(r.status ?? 1);
}
