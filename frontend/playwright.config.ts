import { defineConfig } from '@playwright/test';

/**
 * End-to-end tests in Debian's chromium (never a downloaded browser) against the real
 * server: e2e/global-setup.ts starts `java -jar kb-plugin/target/kb-server.jar` on a free
 * port with a fresh DATA_DIR and STATIC_DIR = the built GUI (run `npm run build` first).
 */
export default defineConfig({
  testDir: 'e2e',
  outputDir: 'test-results/playwright',
  timeout: 180_000,
  expect: { timeout: 30_000 },
  workers: 1,
  fullyParallel: false,
  globalSetup: './e2e/global-setup.ts',
  reporter: [['list'], ['json', { outputFile: 'test-results/playwright.json' }]],
  use: {
    viewport: { width: 1280, height: 800 },
    // a control that never appears fails the test in 30 s, not at the test's timeout
    actionTimeout: 30_000,
    screenshot: 'only-on-failure',
    launchOptions: {
      executablePath: process.env['CHROMIUM_PATH'] ?? '/usr/bin/chromium',
      args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--disable-background-networking',
        '--disable-component-update', '--no-first-run'],
    },
  },
});
