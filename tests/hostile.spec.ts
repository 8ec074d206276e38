// Hostile links, opened as a reader opens them (pasted into the address bar of the open app),
// with their models served by a server of the test's own on another origin: each is refused
// or loses only its model, says why in words, and the last good scene keeps running; a refused
// scene makes no request for anything it names.
import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { expect, test, type Page } from './guarded';
import { fragment, open, setNumber, stillObject } from './helpers';
import { MODEL_PORT } from './ports';

const MODELS = `http://localhost:${MODEL_PORT}`;
const BOX = readFileSync('tests/fixtures/box.glb');
const MIB = 2 ** 20;

/** Paths the models server was asked for, in order. */
const asked: string[] = [];
let server: Server;

/** A GLB of the box that requires an extension no importer knows. */
function boxRequiring(extension: string): Buffer {
  const jsonLength = BOX.readUInt32LE(12);
  const json = JSON.parse(BOX.subarray(20, 20 + jsonLength).toString('utf8'));
  json.extensionsRequired = [extension];
  json.extensionsUsed = [extension];
  let text = JSON.stringify(json);
  text += ' '.repeat((4 - (text.length % 4)) % 4);
  const bin = BOX.subarray(20 + jsonLength);
  const header = Buffer.alloc(20);
  header.write('glTF', 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(20 + text.length + bin.length, 8);
  header.writeUInt32LE(text.length, 12);
  header.write('JSON', 16);
  return Buffer.concat([header, Buffer.from(text), bin]);
}

test.beforeAll(async () => {
  server = createServer((request, response) => {
    const path = new URL(request.url ?? '/', MODELS).pathname;
    asked.push(path);
    const cors = { 'access-control-allow-origin': '*' };
    const glb = { ...cors, 'content-type': 'model/gltf-binary' };
    request.on('close', () => response.destroy());
    switch (path) {
      case '/box.glb':
        response.writeHead(200, glb).end(BOX);
        return;
      case '/slow-box.glb':
        setTimeout(() => response.writeHead(200, glb).end(BOX), 3000);
        return;
      case '/page.glb':
        response
          .writeHead(200, { ...cors, 'content-type': 'text/html' })
          .end('<!doctype html><title>Sign in</title><h1>Please sign in</h1>');
        return;
      case '/junk.glb':
        response.writeHead(200, glb).end(Buffer.from(Array.from({ length: 4096 }, (_, i) => (i * 7919 + 13) % 251)));
        return;
      case '/warp.glb':
        response.writeHead(200, glb).end(boxRequiring('ACME_space_warp'));
        return;
      case '/no-cors.glb':
        response.writeHead(200, { 'content-type': 'model/gltf-binary' }).end(BOX);
        return;
      case '/huge.glb':
        // Says 300 MiB, sends a little and then waits: the page must not wait to find out.
        response.writeHead(200, { ...glb, 'content-length': String(300 * MIB) });
        response.write(BOX);
        return;
      case '/endless.glb': {
        // No length: 1 MiB after 1 MiB, until the page stops reading.
        response.writeHead(200, glb);
        const chunk = Buffer.alloc(MIB);
        const more = () => {
          while (!response.destroyed && response.write(chunk));
          if (!response.destroyed) response.once('drain', more);
        };
        more();
        return;
      }
      case '/trickle.glb': {
        response.writeHead(200, { ...glb, 'content-length': String(BOX.length * 100) });
        const timer = setInterval(() => (response.destroyed ? clearInterval(timer) : response.write(BOX.subarray(0, 8))), 250);
        return;
      }
      case '/stall.glb':
        response.writeHead(200, { ...glb, 'content-length': String(BOX.length) });
        response.write(BOX.subarray(0, 10));
        return;
      default:
        response.writeHead(404, { ...cors, 'content-type': 'text/plain' }).end('not here');
    }
  });
  await new Promise<void>((resolve) => server.listen(MODEL_PORT, resolve));
});

test.afterAll(async () => {
  server.closeAllConnections();
  await new Promise((resolve) => server.close(resolve));
});

const sceneOf = (page: Page) => page.evaluate(() => window.octofield.scene());

/** Pastes a link into the open app's address bar: the same page, a new fragment. */
async function paste(page: Page, hash: string): Promise<void> {
  await page.goto(`/?paused${hash}`);
}

/** The app's message box shows `text`; then it is dismissed with the mouse, as a reader does,
 * so that the next case's message is its own. */
async function said(page: Page, text: RegExp, timeout = 15_000): Promise<void> {
  const alert = page.getByRole('alert');
  await expect(alert).toBeVisible({ timeout });
  await expect(alert).toHaveText(text);
  await alert.click();
  await expect(alert).toBeHidden();
}

/** The scene runs: a step advances it. */
async function expectRunning(page: Page): Promise<void> {
  const before = (await page.evaluate(() => window.octofield.stats()))!.steps;
  await page.evaluate(() => window.octofield.step(2));
  expect((await page.evaluate(() => window.octofield.stats()))!.steps).toBe(before + 2);
}

/** The cloud demo, edited (N = 5) with the keyboard: the last good scene of each case. */
async function goodScene(page: Page) {
  await open(page);
  await setNumber(page, 'N (max per leaf)', '5');
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf).toBe(5);
  return (await sceneOf(page))!;
}

/** An obstacle whose model is at `url`. */
function withModel(scene: object, url: string, name = 'linked.glb') {
  return { ...scene, objects: [stillObject(name, { kind: 'imported', name, url }, [20, 4, 0])] };
}

test('malformed scenes of every JSON type are refused in words, ask for nothing, and the last good scene runs on', async ({ page }) => {
  const good = await goodScene(page);
  const json = JSON.stringify(good);
  // Nothing at all is asked for from here on: the page has all it needs.
  const requests: string[] = [];
  page.on('request', (r) => {
    if (!r.url().endsWith('/favicon.svg')) requests.push(r.url());
  });
  const box = withModel(good, `${MODELS}/box.glb`).objects[0];
  const cases: [string, string, RegExp][] = [
    ['null', 'null', /a scene is a JSON object \{\.\.\.\}, not null\. Instead, the scene you had runs on\./],
    ['true', 'true', /not true or false/],
    ['a number', '42', /not a number/],
    ['text', '"a scene"', /not text/],
    ['an empty list', '[]', /not a list \[\.\.\.\]/],
    ['an empty object', '{}', /the scene has no valid `version` number/],
    [
      'the tree as a list',
      json.replace(/"tree":\{[^}]*\}/, '"tree":[8,6,6,2,10]'),
      /scene field `tree`: must be an object \{\.\.\.\} of named fields, not a list/,
    ],
    ['a key given twice', json.replace('"max_depth":8', '"max_depth":8,"max_depth":20'), /`tree\.max_depth`: is given twice/],
    [
      'an unknown field in an emitter shape',
      json.replace('"radius":7', '"radius":7,"bogus":1'),
      /emitters\[0\]\.shape.*unknown field `bogus`/,
    ],
    [
      'a count as text',
      json.replace(/"count":\d+/, '"count":"many"'),
      /emitters\[0\]\.count.*must be a whole number, 0 or more, not the text "many"/,
    ],
    ['mesh as a number', JSON.stringify({ ...good, objects: [{ ...box, mesh: 12345 }] }), /objects\[0\]\.mesh/],
    [
      'mesh as an object without a kind',
      JSON.stringify({ ...good, objects: [{ ...box, mesh: { url: `${MODELS}/box.glb` } }] }),
      /objects\[0\]\.mesh.*kind/,
    ],
    ['a javascript: address', JSON.stringify(withModel(good, 'javascript:alert(1)')), /objects\[0\]\.mesh\.url.*not a `javascript:` one/],
    [
      'credentials in the address',
      JSON.stringify(withModel(good, `http://user:secret@localhost:${MODEL_PORT}/box.glb`)),
      /objects\[0\]\.mesh\.url.*user name or password/,
    ],
    [
      '65 objects with models',
      JSON.stringify({
        ...good,
        objects: Array.from({ length: 65 }, (_, i) => ({
          ...box,
          mesh: { kind: 'imported', name: `m${i}.glb`, url: `${MODELS}/m${i}.glb` },
        })),
      }),
      /at most 64 objects, not 65/,
    ],
  ];
  for (const [what, text, reason] of cases) {
    await paste(page, fragment(text));
    await said(page, reason);
    expect(await sceneOf(page), `a scene that is ${what} replaced the running one`).toEqual(good);
    await expectRunning(page);
  }
  expect(asked, 'the models server was asked for something a refused scene named').toEqual([]);
  expect(requests, 'the page asked for something a refused scene named').toEqual([]);
});

test('a link to a terrain a thousandth of a unit across and a thousand high runs, and the page answers throughout', async ({ page }) => {
  const good = await goodScene(page);
  const tiny = { ...good, terrain: { ...good.terrain, size: 0.001, amplitude: 1000 } };
  await paste(page, fragment(JSON.stringify(tiny)));
  // Each question answered at once, while the scene is built and after: a frozen page answers none.
  const answers = async () => {
    const asked = Date.now();
    const size = await page.evaluate(() => window.octofield?.scene()?.terrain.size ?? null);
    expect(Date.now() - asked, 'the page took this long to answer').toBeLessThan(2000);
    return size;
  };
  await expect.poll(answers, { timeout: 30_000 }).toBeCloseTo(0.001, 6);
  await page.evaluate(() => window.octofield.step(10));
  expect(await answers()).toBeCloseTo(0.001, 6);
});

test("a link's value cannot turn its message around or run it out of its box", async ({ page }) => {
  const good = await goodScene(page);
  // A right-to-left override (which would show the rest of the message backwards) and a NUL.
  await paste(page, fragment(JSON.stringify({ ...good, terrain: { ...good.terrain, preset: '💥\u0000\u202e' } })));
  const alert = page.getByRole('alert');
  await expect(alert).toHaveText(/`💥\\u\{0\}\\u\{202e\}` is not one of/);
  expect(await alert.textContent()).not.toContain('\u202e');
  await alert.click();
  // A value of 50,000 characters: 60 of them, and the message in its box, on the page.
  await paste(page, fragment(JSON.stringify({ ...good, terrain: { ...good.terrain, preset: 'x'.repeat(50_000) } })));
  await expect(alert).toHaveText(new RegExp(`\`${'x'.repeat(60)}…\` is not one of`));
  const box = (await alert.boundingBox())!;
  expect(box.x).toBeGreaterThanOrEqual(0);
  expect(box.x + box.width).toBeLessThanOrEqual(page.viewportSize()!.width);
  expect(await sceneOf(page)).toEqual(good);
});

test('the same bad link pasted twice is refused twice, and a percent-encoded link opens', async ({ page }) => {
  const good = await goodScene(page);
  const bad = fragment(JSON.stringify({ ...good, step: [1, 2, 3] }));
  for (let i = 0; i < 2; i++) {
    await paste(page, bad);
    await said(page, /scene field `step`: must be an object/);
  }
  expect(await sceneOf(page)).toEqual(good);
  // The next link that opens takes the refusal away at once (it would stay 12 s): it is out of date.
  await paste(page, bad);
  await expect(page.getByRole('alert')).toBeVisible();
  await paste(page, fragment(JSON.stringify({ ...good, tree: { ...good.tree, max_per_leaf: 6 } })));
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf).toBe(6);
  await expect(page.getByRole('alert')).toBeHidden({ timeout: 2000 });
  // A chat or mail client that percent-encoded the fragment: `#s%3D...`.
  const other = { ...good, tree: { ...good.tree, max_per_leaf: 7 } };
  await paste(page, fragment(JSON.stringify(other)).replace('#s=', '#s%3D'));
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf).toBe(7);
  await paste(page, '#s%3D%ZZ');
  await said(page, /percent-encoding is broken/);
});

test('a fresh reader of a bad link is told the demo runs, not a last scene they never had', async ({ page }) => {
  await page.goto(`/?paused${fragment('null')}`);
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
  await said(page, /not null\. Instead, the demo runs\./);
  // The link is off the address, so a reload does not open it again.
  expect(new URL(page.url()).hash).toBe('');
});

test("a link's models that cannot be had say the real reason, and the scene runs without them", async ({ page }) => {
  test.setTimeout(180_000);
  const good = await goodScene(page);
  const cases: [string, RegExp][] = [
    ['missing.glb', /not found \(404 Not Found\)/],
    ['page.glb', /this is not a glTF 2\.0 file: it is an HTML or XML page \(a server's error or sign-in page, perhaps\)/],
    ['junk.glb', /this is not a glTF 2\.0 file: expected a binary \.glb or a \.gltf \(JSON\) file/],
    ['warp.glb', /the model requires the extension 'ACME_space_warp', and this importer does not support it/],
    ['no-cors.glb', /its server did not answer, or does not allow this page to fetch it \(CORS\)/],
    ['huge.glb', /too large: the server says 300 MiB, more than the limit of 200 MiB/],
    ['endless.glb', /too large: more than the limit of 200 MiB arrived/],
    ['stall.glb', /timed out: nothing arrived for 15 s/],
  ];
  for (const [file, reason] of cases) {
    const url = `${MODELS}/${file}`;
    await paste(page, fragment(JSON.stringify(withModel(good, url))));
    await said(
      page,
      new RegExp(`The model of "linked\\.glb" could not be had from ${url.replace(/\./g, '\\.')}: ${reason.source}; it is left out\\.`),
      30_000,
    );
    // The scene of the link runs, without its model.
    expect((await sceneOf(page))!.objects[0].mesh).toEqual({ kind: 'imported', name: 'linked.glb', url });
    expect(await page.evaluate(() => window.octofield.view().objects.length)).toBe(0);
    await expectRunning(page);
  }
});

test("a link's model comes in behind its scene, and edits made while it trickles in apply at once", async ({ page }) => {
  const good = await goodScene(page);
  await paste(page, fragment(JSON.stringify(withModel(good, `${MODELS}/trickle.glb`))));
  // Progress, with a cancel.
  const cancel = page.getByRole('button', { name: 'Cancel: Fetching linked.glb' });
  await expect(cancel).toBeVisible();
  const edited = Date.now();
  await setNumber(page, 'N (max per leaf)', '6');
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf, { timeout: 5000 }).toBe(6);
  expect(Date.now() - edited).toBeLessThan(5000);
  await cancel.click();
  await said(page, /could not be had from .*trickle\.glb: cancelled; it is left out\./);
  await expectRunning(page);

  // A model that takes three seconds: the scene runs at once, and the object joins it.
  await paste(page, fragment(JSON.stringify(withModel(good, `${MODELS}/slow-box.glb`))));
  await expect.poll(async () => (await sceneOf(page))!.objects.length).toBe(1);
  expect(await page.evaluate(() => window.octofield.view().objects.length)).toBe(0);
  // The user types a new wind while the model is on its way, and presses Enter only after it
  // came in: what they typed is what the scene takes.
  await page.getByRole('textbox', { name: 'Wind x' }).click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('-3');
  await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length), { timeout: 10_000 }).toBe(1);
  await expect(page.getByRole('textbox', { name: 'Wind x' })).toHaveValue('-3');
  await page.keyboard.press('Enter');
  await expect.poll(async () => (await sceneOf(page))!.fields[1].acceleration[0]).toBe(-3);
  expect((await sceneOf(page))!.objects.length).toBe(1);
});

test('an older scene that loses data in migration says what it lost', async ({ page }) => {
  const good = await goodScene(page);
  const { camera: _, emitters, ...rest } = good;
  const v1 = { ...withModel(rest, `${MODELS}/box.glb`), version: 1, emitter: emitters[0] };
  delete (v1 as Record<string, unknown>).emitters;
  await paste(page, fragment(JSON.stringify(v1)));
  await said(page, /brought up to date without `objects`, which a version 1 scene does not have/);
  expect((await sceneOf(page))!.objects).toEqual([]);
  expect(asked.filter((p) => p === '/box.glb')).toEqual([]);
});
