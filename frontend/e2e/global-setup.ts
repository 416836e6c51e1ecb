import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
// @ts-expect-error plain JavaScript module, shared with bench/bench.mjs
import { makeStepSamples, startServer } from './server.mjs';

/**
 * Starts the real server once for all tests (with its STEP converter warm), and makes the STEP
 * files the tests upload (step_import.samples, OpenCascade); the returned function stops it.
 * Fails at once, saying what to do, when the STEP importer's environment is missing.
 */
export default async function globalSetup(): Promise<() => Promise<void>> {
  const samples: string = makeStepSamples();
  process.env['E2E_STEP_DIR'] = samples;
  // E2E_STATIC_DIR: another build of the GUI (e.g. an older commit's, to see a new test fail before its fix)
  const server = await startServer(process.env['E2E_STATIC_DIR'] || undefined);
  process.env['E2E_BASE_URL'] = server.url;
  console.log(`knowledge base server for the tests: ${server.url}; STEP samples in ${samples}`);
  return async () => {
    // the store's own log is checked too: an LMDB read that failed is a failure of the run even where a test
    // passed (a plan the GUI sent again, say); scripts/test.mjs counts it as a failed test
    const trouble: string[] = server.storeTrouble();
    await server.stop();
    rmSync(samples, { recursive: true, force: true });
    mkdirSync('test-results', { recursive: true });
    writeFileSync(join('test-results', 'store-log-check.json'), JSON.stringify({ trouble }, null, 1));
    if (trouble.length) {
      throw new Error(`the store logged ${trouble.length} line(s) of LMDB trouble during the run (run again with `
        + `E2E_SERVER_LOG=<file> for the whole log; docs/upgrading-rdf4j.md, section 3):\n${trouble.join('\n')}`);
    }
  };
}
