// npm run restore -- FILE.trig [--yes]: replaces everything in the store in DATA_DIR with a backup
// (npm run backup), in one transaction: a file that does not parse leaves the store as it was.
// The server must be stopped first (the store is opened by one process at a time).
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createInterface } from 'node:readline/promises';
import { root, ensureServerJar } from './server-jar.mjs';
import { kbUrl, serverRunning, operatorPath } from './kb-url.mjs';

const args = process.argv.slice(2);
const yes = args.includes('--yes');
const given = args.find((a) => !a.startsWith('--'));
if (!given) {
  console.error('Usage: npm run restore -- FILE.trig [--yes]   (a file written by npm run backup)');
  process.exit(2);
}
const file = operatorPath(given);
if (!existsSync(file)) {
  console.error(`No such file: ${file}`);
  process.exit(1);
}
if (await serverRunning()) {
  console.error(`The knowledge base at ${kbUrl} is running: stop it first (Ctrl-C where npm start runs), then run npm run restore again.`);
  process.exit(1);
}
const dataDir = process.env.DATA_DIR ?? './data';
if (!yes) {
  if (!process.stdin.isTTY) {
    console.error(`This replaces everything in ${dataDir} with ${file}; add --yes to confirm.`);
    process.exit(2);
  }
  const rl = createInterface({ input: process.stdin, output: process.stdout });
  const answer = await rl.question(`This replaces everything in the store in ${dataDir} with ${file}. Continue? [y/N] `);
  rl.close();
  if (!/^y(es)?$/i.test(answer.trim())) {
    console.log('Nothing changed.');
    process.exit(0);
  }
}
const jar = ensureServerJar();
const r = spawnSync('java', ['-cp', jar, 'local.kb.grasp.server.StoreBackup', 'restore', file], { cwd: root, stdio: 'inherit' });
process.exit(r.status ?? 1);
