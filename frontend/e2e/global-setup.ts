import { rmSync } from 'node:fs';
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
    await server.stop();
    rmSync(samples, { recursive: true, force: true });
  };
}
