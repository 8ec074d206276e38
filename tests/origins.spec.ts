// A docs page on another origin, as docs are really hosted: the built site (the library, the
// embed page) on one port, host pages on another, served here by a server of the test's own.
import { expect, test, type Frame, type Page } from './guarded';
import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { distinctColors, fragment, keepScreenshot, stillObject, watchErrors } from './helpers';
import type { Scene } from '../web/src/engine/schema';
import { HOST_PORT, SITE_PORT } from './ports';

/** Where the site is, and the other origin the host pages come from (another host name and
 * port: nothing of the site's is same-origin to them). */
const SITE = `http://localhost:${SITE_PORT}`;
const HOST = `http://127.0.0.1:${HOST_PORT}`;
/** The test's server under another name: a third origin, for a library hosted apart from both. */
const ELSEWHERE = `http://localhost:${HOST_PORT}`;

/** The host pages, by path, that the server answers with, and the Content Security Policy it
 * sends with each that has one. */
const pages = new Map<string, string>();
const policies = new Map<string, string>();
let server: Server;

/** The library's own files as a careless host might publish them: `copied/` has only the
 * script (its worker and WASM module left behind), `no-cors-wasm/` all of them with CORS but
 * the WASM module without (which matters when it is fetched from another origin); and as a
 * slow network brings them, `slow/`: all of them, the WASM module `SLOW_WASM_MS` late. */
function libraryFile(path: string): { body: Buffer; cors: boolean; delay: number } | null {
  const copied = /^\/copied\/(octofield-scene\.js)$/.exec(path);
  const partial = /^\/no-cors-wasm\/((?:assets\/)?[\w.-]+)$/.exec(path);
  const slow = /^\/slow\/((?:assets\/)?[\w.-]+)$/.exec(path);
  const file = copied?.[1] ?? partial?.[1] ?? slow?.[1];
  if (!file) return null;
  const wasm = file.endsWith('.wasm');
  try {
    return { body: readFileSync(`dist/lib/${file}`), cors: slow !== null || !wasm, delay: slow && wasm ? SLOW_WASM_MS : 0 };
  } catch {
    return null;
  }
}

const SLOW_WASM_MS = 3000;

const TYPES: Record<string, string> = { js: 'text/javascript', wasm: 'application/wasm', html: 'text/html; charset=utf-8' };

test.beforeAll(async () => {
  server = createServer((request, response) => {
    const path = new URL(request.url ?? '/', HOST).pathname;
    const page = pages.get(path);
    const file = page === undefined ? libraryFile(path) : { body: Buffer.from(page), cors: false, delay: 0 };
    if (!file) {
      response.writeHead(404).end('not here');
      return;
    }
    const headers: Record<string, string> = { 'content-type': TYPES[path.split('.').pop() ?? ''] ?? TYPES.html };
    if (file.cors) headers['access-control-allow-origin'] = '*';
    const policy = policies.get(path);
    if (policy) headers['content-security-policy'] = policy;
    setTimeout(() => response.writeHead(200, headers).end(file.body), file.delay);
  });
  await new Promise<void>((resolve) => server.listen(HOST_PORT, resolve));
});

test.afterAll(async () => {
  await new Promise((resolve) => server.close(resolve));
});

/** A host page with `body`, whose script (allowed by a nonce where the page has a `policy`)
 * notes the element's `ready` and `error` events. */
function hostPage(path: string, library: string, body: string, policy?: string): string {
  if (policy) policies.set(path, policy);
  pages.set(
    path,
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A docs page</title><link rel="icon" href="data:,">
    <script type="module" src="${library}"></script></head><body><h1>A docs page</h1>${body}
    <script type="module" nonce="docs">
      window.events = [];
      for (const element of document.querySelectorAll('octofield-scene')) {
        element.addEventListener('ready', () => window.events.push('ready'));
        element.addEventListener('error', (e) => window.events.push('error: ' + e.detail.message));
      }
    </script></body></html>`,
  );
  return `${HOST}${path}`;
}

const events = (page: Page) => page.evaluate(() => (window as unknown as { events: string[] }).events);
type Element = HTMLElement & { step(n: number): Promise<void>; stats: { steps: number } | null };

test('a docs page on another origin runs the element and the iframe', async ({ page }) => {
  const errors = watchErrors(page);
  await page.goto(
    hostPage(
      '/docs.html',
      `${SITE}/lib/octofield-scene.js`,
      `<octofield-scene height="300px"></octofield-scene>
     <iframe src="${SITE}/embed.html?autoplay=0" width="640" height="300" style="border:0" title="octofield scene"></iframe>`,
    ),
  );

  await expect.poll(() => events(page)).toEqual(['ready']);
  const element = page.locator('octofield-scene');
  expect(
    await element.evaluate(async (e: Element) => {
      await e.step(30);
      return e.stats?.steps;
    }),
  ).toBe(30);
  expect(distinctColors(await element.screenshot())).toBeGreaterThan(40);

  const frame = page.frameLocator('iframe');
  const embed = page.frames().find((f) => f.url().startsWith(`${SITE}/embed.html`))!;
  await embed.waitForFunction(() => window.octofield !== undefined);
  await embed.evaluate(() => window.octofield.ready);
  expect(
    await embed.evaluate(async () => {
      await window.octofield.step(30);
      return window.octofield.stats()?.steps;
    }),
  ).toBe(30);
  await expect(frame.getByRole('button', { name: 'Play' })).toBeVisible();
  await expect(element.locator('.message')).toBeHidden();

  keepScreenshot('two-origins', await page.screenshot({ fullPage: true }));
  expect(errors).toEqual([]);
});

test('a docs page whose element cannot start, or has a bad link, says why in the box and fires error', async ({ page }) => {
  const cases: [string, string, string, RegExp][] = [
    [
      '/only-the-script.html',
      `${HOST}/copied/octofield-scene.js`,
      '',
      /could not start: the engine's script could not be loaded from .*\/copied\/assets\/worker-.*\.js \(404 Not Found\)/,
    ],
    [
      '/wasm-without-cors.html',
      `${ELSEWHERE}/no-cors-wasm/octofield-scene.js`,
      '',
      /could not start: the engine's WebAssembly module could not be loaded from .*\.wasm \(its server did not answer, or does not allow this page to fetch it \(CORS\)\)/,
    ],
    [
      '/bad-link.html',
      `${SITE}/lib/octofield-scene.js`,
      'scene="#s=garbage!!"',
      /link could not be read \(the link is garbled.*\); showing the demo/,
    ],
    [
      // The address of a page, pasted where the scene's link should be.
      '/no-scene-link.html',
      `${SITE}/lib/octofield-scene.js`,
      `scene="${SITE}/docs/guide.html"`,
      /link \(http:.*\/docs\/guide\.html\) has no scene in it: a scene's link ends in #s= .*; showing the demo/,
    ],
  ];
  for (const [path, library, attributes, why] of cases) {
    await page.goto(hostPage(path, library, `<octofield-scene ${attributes}></octofield-scene>`));
    const message = page.locator('octofield-scene').getByRole('alert');
    await expect(message, path).toBeVisible();
    await expect(message, path).toHaveText(why);
    await expect
      .poll(async () => (await events(page)).filter((e) => e.startsWith('error')), path)
      .toEqual([`error: ${await message.textContent()}`]);
  }
  // The bad link's element still shows the demo.
  await expect.poll(() => events(page)).toContain('ready');
});

/** The airplane's box in the picture of `frame`'s page, from the corners of its drawn bounds. */
async function airplaneInPicture(frame: Frame): Promise<{ left: number; top: number; right: number; bottom: number }> {
  return frame.evaluate(() => {
    const { min, max } = window.octofield.view().objects[0].bounds;
    const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((i) =>
      window.octofield.project([i & 1 ? max[0] : min[0], i & 2 ? max[1] : min[1], i & 4 ? max[2] : min[2]]),
    );
    const xs = corners.map((c) => c?.[0] ?? NaN);
    const ys = corners.map((c) => c?.[1] ?? NaN);
    return { left: Math.min(...xs), top: Math.min(...ys), right: Math.max(...xs), bottom: Math.max(...ys) };
  });
}

test("the canyon's embed code, pasted into a docs page, follows the airplane, and opens the app as it was", async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: SITE });
  await page.goto(`${SITE}/?paused`);
  await page.evaluate(() => window.octofield.ready);
  await page.getByLabel('Scene').selectOption({ label: 'Airplane through a canyon (Figure 5)' });
  await expect.poll(() => page.evaluate(() => window.octofield.scene()?.terrain.preset)).toBe('canyon');
  await page.getByRole('button', { name: 'Copy embed code' }).click();
  const code = await page.evaluate(() => navigator.clipboard.readText());
  expect(code).toMatch(/^<iframe src="[^"]+\/embed\.html#s=[\w-]+" width="640" height="400"/);

  await page.goto(hostPage('/canyon.html', `${SITE}/lib/octofield-scene.js`, `<p>The paper's Figure 5:</p>${code}`));
  // The iframe's frame may not be attached yet when the page has loaded.
  const isEmbed = (f: { url(): string }) => f.url().startsWith(`${SITE}/embed.html`);
  await expect.poll(() => page.frames().some(isEmbed)).toBe(true);
  const embed = page.frames().find(isEmbed)!;
  await embed.waitForFunction(() => window.octofield !== undefined);
  await embed.evaluate(() => window.octofield.ready);
  await embed.evaluate(async () => {
    window.octofield.pause();
    await window.octofield.step(200);
  });
  // Once the camera has caught up: the airplane is in the picture, and more than a speck.
  await expect
    .poll(
      async () => {
        const box = await airplaneInPicture(embed);
        const inside = box.left >= 0 && box.top >= 0 && box.right <= 640 && box.bottom <= 400;
        return inside ? Math.round(Math.max(box.right - box.left, box.bottom - box.top)) : `outside: ${JSON.stringify(box)}`;
      },
      { timeout: 10_000 },
    )
    .toBeGreaterThanOrEqual(40);
  keepScreenshot('canyon-embed', await page.locator('iframe').screenshot());

  // Its link out opens the app behind the airplane too.
  const open = await embed.getByRole('link', { name: /octofield/ }).getAttribute('href');
  const app = await context.newPage();
  await app.goto(open!.replace('/#', '/?paused#'));
  await app.evaluate(() => window.octofield.ready);
  expect((await app.evaluate(() => window.octofield.scene()))!.camera).toEqual({ kind: 'follow', object: 0 });
  await expect(app.getByLabel('Camera').locator('option:checked')).toHaveText('Follow the airplane');
});

/** A docs page where the element sits between long passages of text, as in a tutorial. */
function longPage(path: string, attributes = ''): string {
  const text = (words: string) => `<div style="height: 1500px">${words}</div>`;
  return hostPage(
    path,
    `${SITE}/lib/octofield-scene.js`,
    `${text('Before.')}<octofield-scene ${attributes}></octofield-scene>${text('After.')}`,
  );
}

type Pose = { position: number[]; target: number[] };
const cameraOf = (page: Page) =>
  page.locator('octofield-scene').evaluate((e) => (e as unknown as { scene: { camera: Pose } }).scene.camera);
const distance = ({ position, target }: Pose) => Math.hypot(...position.map((p, i) => p - target[i]));
const scrolled = (page: Page) => page.evaluate(() => window.scrollY);

/** The element in the middle of the window, and the middle of it. */
async function centred(page: Page): Promise<{ x: number; y: number }> {
  const element = page.locator('octofield-scene');
  await element.evaluate((e) => e.scrollIntoView({ block: 'center' }));
  const box = (await element.boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

test('the wheel over the element scrolls the docs page on, and zooms the scene only with Ctrl', async ({ page }) => {
  await page.goto(longPage('/long.html'));
  await expect.poll(() => events(page)).toEqual(['ready']);
  const middle = await centred(page);
  await page.mouse.move(middle.x, middle.y);
  const [top, before] = [await scrolled(page), await cameraOf(page)];
  // The docs page's own listeners hear the wheel over the element too.
  await page.evaluate(() => {
    const counted = window as unknown as { wheels: number };
    counted.wheels = 0;
    document.addEventListener('wheel', () => counted.wheels++, { passive: true });
  });
  // One notch: the page moves on and the element is still under the pointer.
  await page.mouse.wheel(0, 100);
  await expect.poll(() => scrolled(page)).toBeGreaterThanOrEqual(top + 90);
  expect(await page.evaluate(() => (window as unknown as { wheels: number }).wheels)).toBe(1);
  await expect(page.locator('octofield-scene').getByText('Ctrl and scroll to zoom the scene')).toHaveCSS('opacity', '1');
  // Time for the orbit controls' easing, had they taken the wheel.
  await page.waitForTimeout(600);
  expect(await cameraOf(page)).toEqual(before);

  const at = await scrolled(page);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, -100);
  await page.keyboard.up('Control');
  // A notch's zoom: about 5 % nearer.
  await expect.poll(async () => distance(await cameraOf(page))).toBeLessThan(distance(before) * 0.98);
  expect(await scrolled(page)).toBe(at);
});

test('the wheel over the embed in its iframe scrolls the docs page on too', async ({ page }) => {
  const text = (words: string) => `<div style="height: 1500px">${words}</div>`;
  const frameTag = `<iframe src="${SITE}/embed.html?autoplay=0" width="640" height="360" style="border:0" title="octofield scene"></iframe>`;
  await page.goto(hostPage('/long-iframe.html', `${SITE}/lib/octofield-scene.js`, `${text('Before.')}${frameTag}${text('After.')}`));
  const embed = page.frames().find((f) => f.url().startsWith(`${SITE}/embed.html`))!;
  await embed.waitForFunction(() => window.octofield !== undefined);
  await embed.evaluate(() => window.octofield.ready);
  const iframe = page.locator('iframe');
  await iframe.evaluate((e) => e.scrollIntoView({ block: 'center' }));
  const box = (await iframe.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const [top, before] = [await scrolled(page), await embed.evaluate(() => window.octofield.scene()!.camera)];
  await page.mouse.wheel(0, 100);
  await expect.poll(() => scrolled(page)).toBeGreaterThanOrEqual(top + 90);
  await page.waitForTimeout(600);
  expect(await embed.evaluate(() => window.octofield.scene()!.camera)).toEqual(before);
  // Ctrl and a notch, the docs page holding the keyboard's focus (the frame never hears the
  // key): a notch's zoom, about 5 % nearer, not the ten notches three.js takes a pinch for.
  const at = await scrolled(page);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, -100);
  await page.keyboard.up('Control');
  const distanceNow = async () => distance((await embed.evaluate(() => window.octofield.scene()!.camera)) as Pose);
  const start = distance(before as Pose);
  await expect.poll(distanceNow).toBeLessThan(start * 0.98);
  await page.waitForTimeout(600);
  expect(await distanceNow()).toBeGreaterThan(start * 0.9);
  expect(await scrolled(page)).toBe(at);
});

test('on a phone, one finger over the element scrolls the docs page, and two fingers move the scene', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await page.goto(longPage('/long-phone.html', 'controls'));
  await expect.poll(() => events(page)).toEqual(['ready']);
  // Its button as tall as the app's on a phone (22 px before, under WCAG 2.5.8's 24).
  expect(
    (await page
      .locator('octofield-scene')
      .getByRole('button', { name: /^(Play|Pause)$/ })
      .boundingBox())!.height,
  ).toBeGreaterThanOrEqual(36);
  const cdp = await context.newCDPSession(page);
  /** A gesture of the fingers starting at `from`, each moved by `by` in ten steps. */
  const gesture = async (from: [number, number][], by: [number, number][]) => {
    const at = (k: number) => from.map(([x, y], id) => ({ x: x + (by[id][0] * k) / 10, y: y + (by[id][1] * k) / 10, id }));
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
    for (let k = 1; k <= 10; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(k) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  };
  let middle = await centred(page);
  const [top, before] = [await scrolled(page), await cameraOf(page)];
  await gesture([[middle.x, middle.y + 100]], [[0, -200]]);
  await expect.poll(() => scrolled(page)).toBeGreaterThan(top + 100);
  await expect(page.locator('octofield-scene').getByText('Use two fingers to move the scene')).toHaveCSS('opacity', '1');
  await page.waitForTimeout(600);
  expect(await cameraOf(page)).toEqual(before);

  // Two fingers apart: the scene comes nearer, and the page stays.
  middle = await centred(page);
  const at = await scrolled(page);
  await gesture(
    [
      [middle.x - 30, middle.y],
      [middle.x + 30, middle.y],
    ],
    [
      [-80, 0],
      [80, 0],
    ],
  );
  await expect.poll(async () => distance(await cameraOf(page))).toBeLessThan(distance(before) * 0.9);
  expect(await scrolled(page)).toBe(at);
  await context.close();
});

test("a docs page with a strict Content Security Policy, the README's, runs the element", async ({ page }) => {
  const violations: string[] = [];
  page.on('console', (m) => {
    if (/Content Security Policy/i.test(m.text())) violations.push(m.text());
  });
  // No inline style or script but the page's own (by its nonce); the library's host for its
  // scripts, its worker and its WASM module, which it may compile.
  const policy = `default-src 'none'; script-src ${SITE} 'nonce-docs' 'wasm-unsafe-eval'; worker-src blob: ${SITE}; connect-src ${SITE}; img-src data:`;
  await page.goto(
    hostPage('/strict.html', `${SITE}/lib/octofield-scene.js`, '<octofield-scene height="300px" controls></octofield-scene>', policy),
  );
  await expect.poll(() => events(page)).toEqual(['ready']);
  const element = page.locator('octofield-scene');
  // Its stylesheet applies: its height, its button in the corner, the loading line gone.
  expect((await element.boundingBox())!.height).toBe(300);
  await expect(element.getByRole('button', { name: 'Play' })).toHaveCSS('position', 'absolute');
  await expect(element.getByText('Loading the scene…')).toBeHidden();
  expect(distinctColors(await element.screenshot())).toBeGreaterThan(40);
  expect(violations).toEqual([]);
});

test('on a slow network the element says it is loading, and offers Play only once the scene runs', async ({ page }) => {
  await page.goto(hostPage('/slow.html', `${HOST}/slow/octofield-scene.js`, '<octofield-scene controls></octofield-scene>'));
  const element = page.locator('octofield-scene');
  // The WASM module is on its way.
  await expect(element.getByRole('status')).toHaveText('Loading the scene…');
  await expect(element.getByRole('button')).toBeHidden();
  await expect.poll(() => events(page), { timeout: 30_000 }).toEqual(['ready']);
  await expect(element.getByRole('status')).toBeHidden();
  await expect(element.getByRole('button', { name: 'Play' })).toBeVisible();
});

test("a whole link's relative model address is the app's, on a docs page elsewhere; a file's model is said to be left out", async ({
  page,
}) => {
  await page.goto(hostPage('/models.html', `${SITE}/lib/octofield-scene.js`, '<octofield-scene></octofield-scene>'));
  await expect.poll(() => events(page)).toEqual(['ready']);
  const element = page.locator('octofield-scene');
  const demo = await element.evaluate((e) => (e as unknown as { scene: Scene }).scene);
  // As the app keeps a model added by a relative address: as typed.
  const box: Scene = { ...demo, objects: [stillObject('Box', { kind: 'imported', name: 'box.glb', url: 'models/box.glb' }, [20, 6, 0])] };
  const asked = page.waitForResponse(`${SITE}/models/box.glb`);
  await element.evaluate((e, link) => e.setAttribute('scene', link), `${SITE}/${fragment(JSON.stringify(box))}`);
  expect((await asked).status()).toBe(200);
  const objects = () => element.evaluate((e) => (e as unknown as { stats: { objects: number } | null }).stats?.objects);
  await expect.poll(objects).toBe(1);
  expect(await events(page)).toEqual(['ready']);

  const file: Scene = { ...demo, objects: [stillObject('Mine', { kind: 'imported', name: 'mine.glb', url: null }, [20, 6, 0])] };
  await element.evaluate((e, link) => e.setAttribute('scene', link), `${SITE}/${fragment(JSON.stringify(file))}`);
  await expect.poll(() => events(page)).toEqual(['ready', 'error: Left out: Mine (a model from a file cannot travel in a link).']);
  await expect(element.getByRole('alert')).toHaveText('Left out: Mine (a model from a file cannot travel in a link).');
  // A notice over the scene is the reader's to dismiss.
  const dismiss = (await element.getByRole('button', { name: 'Dismiss this message' }).boundingBox())!;
  await page.mouse.click(dismiss.x + dismiss.width / 2, dismiss.y + dismiss.height / 2);
  await expect(element.getByRole('alert')).toBeHidden();
});
