import { defineConfig } from '@playwright/test';
import { chromiumArgs, executablePath } from './scripts/chromium.mjs';
import { SITE_PORT as port } from './tests/ports';

export default defineConfig({
  testDir: 'tests',
  outputDir: 'test-results',
  timeout: 120_000,
  expect: { timeout: 15_000 },
  fullyParallel: false,
  workers: 1,
  // One retry, reported as flaky (the list says so by name), so that one slow moment of a busy
  // machine does not fail the suite: on a 2-core machine under load a test's timing bound can be
  // missed once. A test that fails twice still fails the suite. Races found this way are fixed
  // (a typed value lost to an arriving model, a click before the ball was drawn anew).
  retries: 1,
  reporter: [['list']],
  use: {
    baseURL: `http://localhost:${port}/`,
    viewport: { width: 1280, height: 800 },
    launchOptions: {
      executablePath,
      args: chromiumArgs,
    },
  },
  // The production build, served as the static files it is. Vite 8 refuses a second preview of
  // one project (say, `npm run bench` at the same time) unless told its own port is enough.
  webServer: {
    command: `npx vite preview --bypass-lock --port ${port} --strictPort`,
    url: `http://localhost:${port}/`,
    reuseExistingServer: false,
    timeout: 120_000,
  },
});
