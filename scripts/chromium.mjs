// How every browser of this repo's own is started: the tests (playwright.config.ts), the
// benchmark page (bench-browser.mjs) and the frame timer (frame-time.mjs). Playwright's own
// browser download may be unreachable, so $CHROMIUM_PATH, else Debian's Chromium when it is
// there, else Playwright's (for machines with internet); software WebGL2 under swiftshader, so
// that it runs headless on a machine with no GPU.
import { existsSync } from 'node:fs';

export const executablePath = process.env.CHROMIUM_PATH || (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);

export const chromiumArgs = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];
