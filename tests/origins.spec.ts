// A docs page on another origin, as docs are really hosted: the built site (the library, the
// embed page) on one port, host pages on another, served here by a server of the test's own.
import { expect, test, type Frame, type Page } from './guarded';
import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { distinctColors, keepScreenshot, watchErrors } from './helpers';
import { HOST_PORT, SITE_PORT } from './ports';

/** Where the site is, and the other origin the host pages come from (another host name and
 * port: nothing of the site's is same-origin to them). */
const SITE = `http://localhost:${SITE_PORT}`;
const HOST = `http://127.0.0.1:${HOST_PORT}`;
/** The test's server under another name: a third origin, for a library hosted apart from both. */
const ELSEWHERE = `http://localhost:${HOST_PORT}`;

/** The host pages, by path, that the server answers with. */
const pages = new Map<string, string>();
let server: Server;

/** The library's own files as a careless host might publish them: `copied/` has only the
 * script (its worker and WASM module left behind), `no-cors-wasm/` all of them with CORS but
 * the WASM module without (which matters when it is fetched from another origin). */
function libraryFile(path: string): { body: Buffer; cors: boolean } | null {
  const copied = /^\/copied\/(octofield-scene\.js)$/.exec(path);
  const partial = /^\/no-cors-wasm\/((?:assets\/)?[\w.-]+)$/.exec(path);
  const file = copied?.[1] ?? partial?.[1];
  if (!file) return null;
  try {
    return { body: readFileSync(`dist/lib/${file}`), cors: !file.endsWith('.wasm') };
  } catch {
    return null;
  }
}

const TYPES: Record<string, string> = { js: 'text/javascript', wasm: 'application/wasm', html: 'text/html; charset=utf-8' };

test.beforeAll(async () => {
  server = createServer((request, response) => {
    const path = new URL(request.url ?? '/', HOST).pathname;
    const page = pages.get(path);
    const file = page === undefined ? libraryFile(path) : { body: Buffer.from(page), cors: false };
    if (!file) {
      response.writeHead(404).end('not here');
      return;
    }
    const headers: Record<string, string> = { 'content-type': TYPES[path.split('.').pop() ?? ''] ?? TYPES.html };
    if (file.cors) headers['access-control-allow-origin'] = '*';
    response.writeHead(200, headers).end(file.body);
  });
  await new Promise<void>((resolve) => server.listen(HOST_PORT, resolve));
});

test.afterAll(async () => {
  await new Promise((resolve) => server.close(resolve));
});

/** A host page with `body`, whose script notes the element's `ready` and `error` events. */
function hostPage(path: string, library: string, body: string): string {
  pages.set(
    path,
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A docs page</title><link rel="icon" href="data:,">
    <script type="module" src="${library}"></script></head><body><h1>A docs page</h1>${body}
    <script type="module">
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
  ];
  for (const [path, library, attributes, why] of cases) {
    await page.goto(hostPage(path, library, `<octofield-scene ${attributes}></octofield-scene>`));
    const message = page.locator('octofield-scene').locator('.message');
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
  const embed = page.frames().find((f) => f.url().startsWith(`${SITE}/embed.html`))!;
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
