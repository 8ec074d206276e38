// The engine's two modules (engine/worker.ts): the threaded one where the page is cross-origin
// isolated (vite preview sends COOP and COEP, vite.config.ts), the single-threaded one where it
// is not (the built site from a static host without those headers, under a folder; an iframe on
// a docs page of another origin), and the same bits from both. The Engine row of the stats
// panel says which runs.
import { expect, test, type Frame, type Page } from './guarded';
import { execFile } from 'node:child_process';
import { readFile } from 'node:fs/promises';
import { promisify } from 'node:util';
import { createServer, type Server } from 'node:http';
import { extname, normalize } from 'node:path';
import { violations } from './helpers';
import { PLAIN_PORT, SITE_PORT } from './ports';

const SITE = `http://localhost:${SITE_PORT}`;
/** The built site (dist/) as a static host without isolation headers serves it, from a folder. */
const PLAIN = `http://127.0.0.1:${PLAIN_PORT}`;
const FOLDER = '/docs/octofield/';
/** The same, from a host that sends COOP and COEP but lost one file: the threaded module's
 * worker script (wasm-bindgen-rayon's workerHelpers), which every thread of its pool runs. */
const BROKEN_POOL = '/isolated/octofield/';
/** Steps of the cloud demo compared between the modules: as many as the core's own test of
 * threads (crate/tests/threads.rs). */
const STEPS = 600;

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.glb': 'model/gltf-binary',
};

/** Host pages of the plain origin, by path. */
const pages = new Map<string, string>();
let server: Server;

test.beforeAll(async () => {
  // Plain static files, no headers but the type: what most hosts send.
  server = createServer(async (request, response) => {
    const path = new URL(request.url ?? '/', PLAIN).pathname;
    const page = pages.get(path);
    if (page !== undefined) {
      response.writeHead(200, { 'content-type': TYPES['.html'] }).end(page);
      return;
    }
    const folder = [FOLDER, BROKEN_POOL].find((f) => path.startsWith(f));
    const inside = folder ? normalize(path.slice(folder.length) || 'index.html') : null;
    // The broken host: isolated, but without the pool's worker script.
    const broken = folder === BROKEN_POOL;
    if (inside === null || inside.startsWith('..') || (broken && inside.includes('workerHelpers'))) {
      response.writeHead(404).end('not here');
      return;
    }
    try {
      const body = await readFile(`dist/${inside.endsWith('/') ? `${inside}index.html` : inside}`);
      const headers: Record<string, string> = { 'content-type': TYPES[extname(inside)] ?? 'application/octet-stream' };
      if (broken) Object.assign(headers, { 'cross-origin-opener-policy': 'same-origin', 'cross-origin-embedder-policy': 'require-corp' });
      response.writeHead(200, headers).end(body);
    } catch {
      response.writeHead(404).end('not here');
    }
  });
  await new Promise<void>((resolve) => server.listen(PLAIN_PORT, resolve));
});

test.afterAll(async () => {
  await new Promise((resolve) => server.close(resolve));
});

/** The app at `url`, paused, once its first scene runs. */
async function openApp(page: Page, url: string): Promise<void> {
  await page.goto(url);
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
}

/** The Engine row of the stats panel, opened as a reader opens it. */
async function engineRow(page: Page): Promise<string> {
  const stats = page.locator('.stats-box');
  await expect(stats).toBeVisible();
  const summary = stats.locator('summary');
  const box = await summary.boundingBox();
  await page.mouse.click(box!.x + 20, box!.y + box!.height / 2);
  const row = page.getByRole('table', { name: 'Simulation statistics' }).getByRole('row', { name: /^Engine/ });
  await expect(row).toBeVisible();
  return (await row.getByRole('cell').textContent()) ?? '';
}

/** The same, natively: the core's example `cloud_bits` (crate/examples/cloud_bits.rs), built
 * by cargo if need be (`cargo test` builds it first in `npm test`). */
async function nativeCloudBits(): Promise<number[]> {
  const args = ['run', '--quiet', '--manifest-path', 'crate/Cargo.toml', '-p', 'octofield', '--example', 'cloud_bits', '--', `${STEPS}`];
  const { stdout } = await promisify(execFile)(process.env.CARGO ?? 'cargo', args, { maxBuffer: 1 << 24 });
  return JSON.parse(stdout);
}

/** The index of the first float that differs between two lists of bits, or -1; and what the
 * two floats are there, to say so. */
function firstDifference(a: number[], b: number[]): { at: number; says: string } {
  const at = a.length === b.length ? a.findIndex((bits, i) => bits !== b[i]) : Math.min(a.length, b.length);
  const float = (bits: number | undefined) => (bits === undefined ? 'nothing' : new Float32Array(new Uint32Array([bits]).buffer)[0]);
  return { at, says: `float #${at} (particle ${Math.floor(at / 3)}): ${float(a[at])} against ${float(b[at])}` };
}

/** The cloud's positions after `STEPS` steps from its start, as the bits of each float. */
async function cloudBits(frame: Page | Frame): Promise<number[]> {
  return frame.evaluate(async (steps) => {
    await window.octofield.step(steps);
    if (window.octofield.stats()?.steps !== steps) throw new Error(`stepped to ${window.octofield.stats()?.steps}, not ${steps}`);
    return Array.from(new Uint32Array(window.octofield.positions().buffer));
  }, STEPS);
}

test('an isolated page runs the threaded module, with the bits of the single-threaded one and of native code', async ({
  page,
  browser,
}) => {
  await openApp(page, `${SITE}/?paused`);
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  expect(await page.evaluate(() => crossOriginIsolated)).toBe(true);
  expect(await page.evaluate(() => window.octofield.stats()?.engine)).toEqual({ threads: cores, reason: null });
  // One thread per core: on a machine of one core the threaded module runs one thread too.
  expect(await engineRow(page)).toBe(`WASM, ${cores} ${cores === 1 ? 'thread' : 'threads'}`);
  expect(cores, 'this test needs a machine of more than one core to see threads').toBeGreaterThan(1);
  expect(await violations(page)).toEqual([]);
  const threaded = await cloudBits(page);

  const plain = await browser.newPage();
  await openApp(plain, `${PLAIN}${FOLDER}?paused`);
  expect(await plain.evaluate(() => crossOriginIsolated)).toBe(false);
  expect(await plain.evaluate(() => window.octofield.stats()?.engine)).toEqual({ threads: 1, reason: 'page not cross-origin isolated' });
  expect(await engineRow(plain)).toBe('WASM, 1 thread (page not cross-origin isolated)');
  expect(await violations(plain)).toEqual([]);
  const single = await cloudBits(plain);

  expect(threaded.length).toBe(3 * 10_000);
  // Compared whole, but reported by the first particle that differs (a diff of 30,000 numbers
  // says nothing).
  const modules = firstDifference(threaded, single);
  expect(modules.at, `the threaded module against the single-threaded one: ${modules.says}`).toBe(-1);
  // And natively: the same code, the same IEEE 754 floats, so the same bits.
  const native = firstDifference(await nativeCloudBits(), single);
  expect(native.at, `native against WebAssembly: ${native.says}`).toBe(-1);
  await plain.close();
});

test('a docs page on another origin runs one thread in its iframe, and the library has no threaded module', async ({ page }) => {
  pages.set(
    '/docs.html',
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A docs page</title><link rel="icon" href="data:,"></head>
    <body><h1>A docs page</h1>
    <iframe src="${SITE}/embed.html?autoplay=0" width="640" height="300" style="border:0" title="octofield scene"></iframe></body></html>`,
  );
  await page.goto(`${PLAIN}/docs.html`);
  const isEmbed = (f: Frame) => f.url().startsWith(`${SITE}/embed.html`);
  await expect.poll(() => page.frames().some(isEmbed)).toBe(true);
  const embed = page.frames().find(isEmbed)!;
  await embed.waitForFunction(() => window.octofield !== undefined);
  await embed.evaluate(() => window.octofield.ready);
  // The embed page itself is served with COOP and COEP, but a page inside another origin's
  // page that is not isolated cannot be.
  expect(await embed.evaluate(() => crossOriginIsolated)).toBe(false);
  expect(await embed.evaluate(() => window.octofield.stats()?.engine)).toEqual({ threads: 1, reason: 'page not cross-origin isolated' });

  // The element's library is built without the threaded module (vite.lib.config.ts), so even
  // on an isolated page (the site's own example) it runs one thread, and says why.
  await page.goto(`${SITE}/examples/element.html`);
  expect(await page.evaluate(() => crossOriginIsolated)).toBe(true);
  const engine = await page.evaluate(async () => {
    await customElements.whenDefined('octofield-scene');
    const element = document.querySelector('octofield-scene') as HTMLElement & {
      whenReady(): Promise<void>;
      step(n: number): Promise<void>;
      stats: { engine: unknown } | null;
    };
    await element.whenReady();
    await element.step(1);
    return element.stats?.engine;
  });
  expect(engine).toEqual({ threads: 1, reason: 'no threaded module in this build' });
});

test("an isolated page whose pool's workers never start runs one thread, and says why", async ({ page }) => {
  // The pool waits for workers that never answer, and the engine gives up on it after 15 s.
  await openApp(page, `${PLAIN}${BROKEN_POOL}?paused`);
  expect(await page.evaluate(() => crossOriginIsolated)).toBe(true);
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  const why = `threads did not start: its ${cores} workers did not answer within 15 s`;
  expect(await page.evaluate(() => window.octofield.stats()?.engine)).toEqual({ threads: 1, reason: why });
  expect(await engineRow(page)).toBe(`WASM, 1 thread (${why})`);
  await page.evaluate(() => window.octofield.step(10));
  expect(await page.evaluate(() => window.octofield.stats()?.steps)).toBe(10);
});
