// @ts-expect-error plain JavaScript module, shared with bench/bench.mjs
import { startServer } from './server.mjs';

/** Starts the real server once for all tests; the returned function stops it. */
export default async function globalSetup(): Promise<() => Promise<void>> {
  // E2E_STATIC_DIR: another build of the GUI (e.g. an older commit's, to see a new test fail before its fix)
  const server = await startServer(process.env['E2E_STATIC_DIR'] || undefined);
  process.env['E2E_BASE_URL'] = server.url;
  console.log(`knowledge base server for the tests: ${server.url}`);
  return () => server.stop();
}
