// Runs web/bench.html (the built site in dist/) in headless Chromium and prints its figures
// beside the native criterion figures of the same run (crate/target/criterion), with targets.
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';

const PORT = 4174;
const executablePath =
  process.env.CHROMIUM_PATH || (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);

function native(group, name) {
  const file = `crate/target/criterion/${group}/${name}/new/estimates.json`;
  if (!existsSync(file)) return null;
  // Criterion reports the slope of its linear sampling where it has one, else the mean.
  const estimates = JSON.parse(readFileSync(file, 'utf8'));
  return (estimates.slope ?? estimates.mean).point_estimate / 1e6;
}

// Its own process group, so that stopping it stops Vite too and leaves no server behind.
const server = spawn('node_modules/.bin/vite', ['preview', '--port', String(PORT), '--strictPort', '--bypass-lock'], {
  stdio: 'ignore',
  detached: true,
});
try {
  await new Promise((r) => setTimeout(r, 2500));
  const browser = await chromium.launch({
    executablePath,
    args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  const page = await browser.newPage();
  await page.goto(`http://localhost:${PORT}/bench.html`);
  const results = await page.evaluate(() => window.benchResults);
  await browser.close();
  const rows = [
    ['octree/build 130k triangles', native('octree', 'build 130k triangles'), 120, 'native target 120 ms'],
    ['world/step 100k particles', native('world', 'step 100k particles'), 3, 'native target 3 ms, browser 4 ms'],
  ];
  console.log('\nbenchmark                      native (ms)   WASM (ms)   WASM / native   target');
  for (const [name, nativeMs, , target] of rows) {
    const wasm = results.find((r) => r.name === name);
    const ratio = nativeMs && wasm ? (wasm.meanMs / nativeMs).toFixed(2) : '–';
    const n = nativeMs ? nativeMs.toFixed(2) : '(not run)';
    console.log(`${name.padEnd(30)} ${n.padStart(11)} ${wasm.meanMs.toFixed(2).padStart(11)} ${ratio.padStart(15)}   ${target}; WASM within 1.6x`);
  }
} finally {
  process.kill(-server.pid);
}
