// Sharing a scene by link, keeping it across reloads, and refusing hostile links.
import { readFileSync } from 'node:fs';
import { type BrowserContext, expect, test, type Page } from './guarded';
import { cubeBeside, expectMessage, fragment, open, setNumber, stillObject, typeNumber } from './helpers';

const sceneOf = (page: Page) => page.evaluate(() => window.octofield.scene());
const positionsAfter = (page: Page, steps: number) =>
  page.evaluate(async (n) => {
    await window.octofield.step(n);
    return Array.from(window.octofield.positions());
  }, steps);

test('an edited scene opens from its link as the same scene, with the same motion', async ({ page, browser, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await open(page);
  await setNumber(page, 'N (max per leaf)', '6');
  await page.getByRole('button', { name: 'Add a wind field' }).click();
  await expect.poll(async () => (await sceneOf(page))!.fields.length).toBe(3);
  await setNumber(page, 'Particles', '3000');
  await expect.poll(async () => (await sceneOf(page))!.emitters[0].count).toBe(3000);
  await page.getByRole('button', { name: 'Copy link' }).click();
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  expect(copied).toBe(await page.evaluate(() => window.octofield.link()));
  // Start the edited scene from its first step here too.
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(async () => (await page.evaluate(() => window.octofield.stats()))!.steps).toBe(0);

  const fresh = await (await browser.newContext()).newPage();
  await open(fresh, copied.replace(/^https?:\/\/[^/]+\/[^#]*/, './?paused'));
  expect(await sceneOf(fresh)).toEqual(await sceneOf(page));
  const [here, there] = [await positionsAfter(page, 200), await positionsAfter(fresh, 200)];
  expect(there.length).toBe(9000);
  expect(there).toEqual(here);
  // The scene put in the query by hand (?s=), not after #, opens as well, and leaves the address.
  const queried = await (await browser.newContext()).newPage();
  await open(queried, `./?paused&s=${copied.split('#s=')[1]}`);
  expect(await sceneOf(queried)).toEqual(await sceneOf(page));
  expect(new URL(queried.url()).search).toBe('?paused');
});

test("an address with a parameter the app does not read (embed.html's ?scene=) says so, and the demo opens", async ({ page }) => {
  await open(page, './?paused&scene=%7B%22broken&zoom');
  await expect(page.getByRole('alert')).toHaveText(
    'The app does not read ?scene, ?zoom in its address, so it opened as it would without: a scene comes in a link as #s=… (Copy link makes one), and ?paused starts it still.',
  );
  expect((await sceneOf(page))!.emitters.length).toBeGreaterThan(0);
  expect(await page.evaluate(() => window.octofield.stats()!.steps)).toBe(0);
});

test('edits made while another is being built each keep what the others did', async ({ page }) => {
  await open(page);
  const n = (await sceneOf(page))!.tree.max_per_leaf;
  await page.getByRole('button', { name: 'Add an emitter' }).click();
  await expect.poll(async () => (await sceneOf(page))!.emitters.length).toBe(2);
  await page.getByLabel('Selected', { exact: true }).selectOption({ label: 'Emitter 2 (2000 particles)' });
  // N rebuilds the field; Delete comes while that is still under way (in the same moment, as
  // a quick user's would on a slow machine), and must not undo it.
  await page.getByRole('textbox', { name: 'N (max per leaf)' }).evaluate((input: HTMLInputElement) => {
    input.focus();
    input.value = '5';
    input.dispatchEvent(new Event('input'));
    input.blur();
    document.body.dispatchEvent(new KeyboardEvent('keydown', { key: 'Delete', bubbles: true }));
  });
  await expect.poll(async () => (await sceneOf(page))!.emitters.length).toBe(1);
  expect((await sceneOf(page))!.tree.max_per_leaf).toBe(5);
  // Two steps of history, undone in turn.
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => (await sceneOf(page))!.emitters.length).toBe(2);
  expect((await sceneOf(page))!.tree.max_per_leaf).toBe(5);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf).toBe(n);
});

test('a kept scene that no longer opens is set aside, not lost, and the demo runs', async ({ page }) => {
  await open(page);
  const demo = (await sceneOf(page))!;
  const refused = JSON.stringify({ ...(await sceneOf(page))!, tree: { ...(await sceneOf(page))!.tree, max_per_leaf: 0 } });
  // Kept by an older version: put in place as the next page starts, after this one (leaving)
  // has kept its own scene.
  await page.context().addInitScript((text) => localStorage.setItem('octofield.scene', text), refused);
  await page.reload();
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
  await expectMessage(
    page,
    /Your last scene could not be opened \(.*max_per_leaf.*\), so the demo runs; it is kept .* "octofield\.scene\.refused"/,
  );
  expect(await page.evaluate(() => localStorage.getItem('octofield.scene.refused'))).toBe(refused);
  expect(await sceneOf(page)).toEqual(demo);
});

test('the default scene has a link of under 2,000 characters', async ({ page }) => {
  await open(page);
  const link = await page.evaluate(() => window.octofield.link());
  expect(link.length).toBeLessThan(2000);
});

test('a reload brings back the edited scene, and undo and redo walk the edits', async ({ page }) => {
  await open(page);
  const original = (await sceneOf(page))!;
  await setNumber(page, 'N (max per leaf)', '5');
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf).toBe(5);
  await setNumber(page, 'Wind x', '-3');
  await expect.poll(async () => (await sceneOf(page))!.fields[1].acceleration[0]).toBe(-3);
  await page.getByRole('button', { name: 'Add an emitter' }).click();
  await expect.poll(async () => (await sceneOf(page))!.emitters.length).toBe(2);
  const edited = await sceneOf(page);

  await page.reload();
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
  expect(await sceneOf(page)).toEqual(edited);

  // The history is the page's own: after the reload, it starts again from the kept scene.
  await setNumber(page, 'N (max per leaf)', '12');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf).toBe(5);
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf).toBe(12);
  await page.keyboard.press('Control+z');
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf).toBe(5);
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();
  expect((await sceneOf(page))!.emitters.length).toBe(2);
  expect(original.emitters.length).toBe(1);
});

test('Enter keeps the keyboard in a panel field, and Ctrl+Z there then undoes the edit in the scene and the field', async ({ page }) => {
  await open(page);
  const wind = page.getByRole('textbox', { name: 'Wind x', exact: true });
  const windOf = async () => (await sceneOf(page))!.fields.find((f) => f.kind === 'wind')!.acceleration[0];
  const before = await windOf();
  await typeNumber(page, 'Wind x', '-15');
  await expect.poll(windOf).toBe(-15);
  await expect(wind).toBeFocused();
  await page.keyboard.press('Control+z');
  await expect.poll(windOf).toBe(before);
  await expect(wind).toHaveValue(String(before));
  await expect(wind).toBeFocused();
  await page.keyboard.press('Control+Shift+Z');
  await expect.poll(windOf).toBe(-15);
  await expect(wind).toHaveValue('-15');
  // Typing not yet taken is the field's own: Ctrl+Z takes back the 0, and the scene's wind and
  // history are as they were.
  await page.keyboard.type('0');
  await expect(wind).toHaveValue('-150');
  await page.keyboard.press('Control+z');
  await expect(wind).toHaveValue('-15');
  expect(await windOf()).toBe(-15);
  await expect(page.getByRole('button', { name: 'Redo' })).toBeDisabled();
});

test('every kind of bad link says why and keeps the last good scene', async ({ page }) => {
  await open(page);
  await setNumber(page, 'N (max per leaf)', '5');
  await expect.poll(async () => (await sceneOf(page))!.tree.max_per_leaf).toBe(5);
  const good = (await sceneOf(page))!;
  const json = JSON.stringify(good);
  const link = fragment(json);
  const version = `"version":${good.version}`;
  const nested = `{${version},"terrain":${'['.repeat(5000)}${']'.repeat(5000)}}`;
  const bad: [string, string, RegExp][] = [
    ['truncated', link.slice(0, link.length - 20), /cut short or garbled/],
    // Cut one character past a multiple of 4, which no base64 text is.
    [
      'cut where no base64 ends',
      link.slice(0, 3 + 4 * Math.floor((link.length - 3 - 8) / 4) + 1),
      /cut short or garbled: no scene link ends where it does, so copy it again/,
    ],
    // A word after #s= is no scene either, not one cut short (as it was said to be).
    ['of a word', '#s=hello', /cut short or garbled: no scene link ends where it does/],
    ['garbled', '#s=!!not*base64$$', /garbled/],
    ['from a future version', fragment(json.replace(version, '"version":99')), /version 99, newer than this build/],
    ['with a million particles', fragment(json.replace(/"count":\d+/, '"count":1000000')), /emitters\[0\]\.count/],
    ['with NaN (null in JSON)', fragment(json.replace(/"strength":[\d.]+/, '"strength":null')), /tree\.strength/],
    ['nested ten thousand deep', fragment(nested), /not valid JSON|recursion/],
    ['with a __proto__ key', fragment(json.replace(version, `"__proto__":{"polluted":1},${version}`)), /unknown field `__proto__`/],
    ['that unpacks to a gigabyte', fragment(' '.repeat(5_000_000)), /more than a scene can be/],
    ['that is not a scene', fragment('[1, 2, 3]'), /a scene is a JSON object \{\.\.\.\}, not a list/],
    // Not a scene link at all: said, not dropped without a word.
    ['with another fragment', '#x=1', /its part after # \("x=1"\) is not a scene: a scene's link has #s=/],
    ['with a fragment made up', `#scene=${'garbage'.repeat(10)}`, /\("scene=garbagegarbage[a-z]*…"\) is not a scene/],
  ];
  for (const [what, hash, reason] of bad) {
    await page.goto(`./${hash}`);
    await page.waitForFunction(() => window.octofield !== undefined);
    await page.evaluate(() => window.octofield.ready);
    await expectMessage(page, reason);
    expect(await sceneOf(page), `a link ${what} replaced the scene`).toEqual(good);
    expect(await page.evaluate(() => (Object.prototype as Record<string, unknown>).polluted)).toBeUndefined();
  }
});

test('markup in a name stays text', async ({ page }) => {
  await open(page);
  const scene = (await sceneOf(page))!;
  const name = '<img src=x onerror="window.hacked=1">';
  const hostile = { ...scene, objects: [stillObject(name, { kind: 'builtin', model: 'box' }, [20, 6, 0])] };
  await page.goto(`./${fragment(JSON.stringify(hostile))}`);
  await page.evaluate(() => window.octofield.ready);
  expect((await sceneOf(page))!.objects[0].name).toBe(name);
  await page.getByLabel('Selected').selectOption({ label: `${name} (object 1)` });
  expect(await page.evaluate(() => (window as unknown as { hacked?: number }).hacked)).toBeUndefined();
  expect(await page.locator('img').count()).toBe(0);
});

test('an older scene in a link is brought up to date', async ({ page }) => {
  await open(page);
  const scene = (await sceneOf(page))!;
  const v2: Record<string, unknown> = { ...scene, version: 2, emitter: scene.emitters[0] };
  delete v2.emitters;
  await page.goto(`./${fragment(JSON.stringify(v2))}`);
  await page.evaluate(() => window.octofield.ready);
  expect(await sceneOf(page)).toEqual(scene);
});

test('a model added from a link rides along in the scene link', async ({ page, browser }) => {
  await open(page);
  await page.evaluate(() => {
    window.prompt = () => 'models/box.glb';
  });
  await page.getByRole('button', { name: 'Add a model from a link…' }).click();
  await expect.poll(async () => (await sceneOf(page))!.objects.length).toBe(1);
  const link = await page.evaluate(() => window.octofield.link());
  const fresh = await (await browser.newContext()).newPage();
  await open(fresh, link.replace(/^https?:\/\/[^/]+\/[^#]*/, './?paused'));
  await expect.poll(() => fresh.evaluate(() => window.octofield.view().objects.length)).toBe(1);
  expect((await sceneOf(fresh))!.objects[0].mesh).toEqual({ kind: 'imported', name: 'box.glb', url: 'models/box.glb' });
  // A model from a file has no address: a link to it says plainly that it is left out.
  const linked = (await sceneOf(page))!.objects[0];
  const dropped = { ...(await sceneOf(page))!, objects: [{ ...linked, mesh: { kind: 'imported', name: 'mine.glb', url: null } }, linked] };
  await fresh.goto(`./${fragment(JSON.stringify(dropped))}`);
  await fresh.evaluate(() => window.octofield.ready);
  await expectMessage(fresh, /Left out: box\.glb/);
  // The one still there keeps its place in the scene, which picking and editing go by.
  await expect.poll(() => fresh.evaluate(() => window.octofield.view().objects.map((o) => o.index))).toEqual([1]);
});

test('a link whose one object is a model from a file, left out, keys no objects in the legend', async ({ page }) => {
  await open(page);
  const scene = (await sceneOf(page))!;
  const fromFile = { ...scene, objects: [stillObject('mine.glb', { kind: 'imported', name: 'mine.glb', url: null }, [0, 10, 0])] };
  await open(page, `./?paused${fragment(JSON.stringify(fromFile))}`);
  await expectMessage(page, /Left out: mine\.glb/);
  const legend = page.locator('.legend');
  await expect(legend).toContainText('Particles of the cloud');
  await expect(legend).not.toContainText('Objects');
});

test('a .gltf at an address brings its .bin from beside it, again when its link is opened, and names the one it cannot have', async ({
  page,
  browser,
}) => {
  const { gltf, bin } = cubeBeside('parts/cube.bin');
  const serve = async (context: BrowserContext, withBin: boolean) => {
    await context.route('**/shop/cube.gltf', (route) => route.fulfill({ body: gltf, contentType: 'model/gltf+json' }));
    await context.route('**/shop/parts/cube.bin', (route) =>
      withBin ? route.fulfill({ body: bin, contentType: 'application/octet-stream' }) : route.fulfill({ status: 404 }),
    );
  };
  await serve(page.context(), true);
  await open(page);
  page.once('dialog', (dialog) => void dialog.accept('shop/cube.gltf'));
  await page.getByRole('button', { name: 'Add a model from a link…' }).click();
  await expectMessage(page, /^Added cube\.gltf: 12 triangles/);
  const link = await page.evaluate(() => window.octofield.link());
  const reader = await browser.newContext();
  await serve(reader, true);
  const fresh = await reader.newPage();
  await open(fresh, link.replace(/^https?:\/\/[^/]+\/[^#]*/, './?paused'));
  await expect.poll(() => fresh.evaluate(() => window.octofield.view().objects.length)).toBe(1);
  // Where the .bin is missing, the message names it and why.
  const other = await browser.newContext();
  await serve(other, false);
  const missing = await other.newPage();
  await open(missing, link.replace(/^https?:\/\/[^/]+\/[^#]*/, './?paused'));
  await expectMessage(
    missing,
    /could not be had from shop\/cube\.gltf \(http:\/\/localhost:\d+\/shop\/cube\.gltf\): its file parts\/cube\.bin could not be fetched: not found \(404 Not Found\); it is left out\./,
  );
});

test('copying the link of a scene with a model from a file tells its author the model stays behind', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await open(page);
  await page.locator('input[type=file]').setInputFiles('tests/fixtures/box.glb');
  await expectMessage(page, /Added box\.glb/);
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expectMessage(page, /^Link copied\. It leaves out box\.glb: a model added from a file cannot travel in a link/);
  await page.getByRole('button', { name: 'Copy embed code' }).click();
  await expectMessage(page, /^Embed code copied\. It leaves out box\.glb/);
  // A preset chosen after: that is about a scene no longer shown (it stayed over the new one).
  await page.getByLabel('Scene', { exact: true }).selectOption({ label: 'Airplane through a canyon (Figure 5)' });
  await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length)).toBe(1);
  await expect(page.getByRole('alert')).toBeHidden();
});

test("a link's model never takes the place of another model of the same name", async ({ page }) => {
  await open(page);
  await page.locator('input[type=file]').setInputFiles('tests/fixtures/box.glb');
  await expectMessage(page, /Added box\.glb/);
  const mine = (await sceneOf(page))!;
  expect(mine.objects[0].mesh).toEqual({ kind: 'imported', name: 'box.glb', url: null });
  // Someone else's link names its model box.glb too, but from an address: it is fetched and
  // comes in under a name of its own, and opening the link again fetches nothing more.
  const linked = { ...mine, objects: [{ ...mine.objects[0], mesh: { kind: 'imported', name: 'box.glb', url: 'models/box.glb' } }] };
  const fetched: string[] = [];
  page.on('request', (r) => {
    if (r.url().endsWith('.glb')) fetched.push(r.url());
  });
  for (const round of [1, 2]) {
    await page.evaluate((hash) => (location.hash = hash), fragment(JSON.stringify(linked)));
    await expect
      .poll(async () => (await sceneOf(page))!.objects[0].mesh)
      .toEqual({ kind: 'imported', name: 'box.glb (2)', url: 'models/box.glb' });
    // The model comes in behind the scene, and its object with it.
    await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length)).toBe(1);
    expect(fetched.length).toBe(1);
    if (round === 1) {
      await page.getByRole('button', { name: 'Undo' }).click();
      await expect.poll(async () => (await sceneOf(page))!.objects[0].mesh).toEqual(mine.objects[0].mesh);
    }
  }
});

test("a link's model of a name as long as names may be, taken by another model, comes in under one as long", async ({ page }) => {
  await open(page);
  // A file whose name is 80 characters, the core's most for a name: the object and its model
  // are named by it whole.
  const long = `${'b'.repeat(76)}.glb`;
  const box = readFileSync('tests/fixtures/box.glb');
  await page.locator('input[type=file]').setInputFiles({ name: long, mimeType: 'model/gltf-binary', buffer: box });
  await expectMessage(page, /Added b+\.glb/);
  const mine = (await sceneOf(page))!;
  expect(mine.objects[0].mesh).toEqual({ kind: 'imported', name: long, url: null });
  expect(mine.objects[0].name).toBe(long);
  // A link names its model the same, from an address: its own name is the 76 first characters
  // and " (2)", 80 in all, and the scene opens with it.
  const linked = { ...mine, objects: [{ ...mine.objects[0], mesh: { kind: 'imported', name: long, url: 'models/box.glb' } }] };
  await page.evaluate((hash) => (location.hash = hash), fragment(JSON.stringify(linked)));
  await expect
    .poll(async () => (await sceneOf(page))!.objects[0].mesh)
    .toEqual({ kind: 'imported', name: `${'b'.repeat(76)} (2)`, url: 'models/box.glb' });
  await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length)).toBe(1);
});

test('an emitter is picked in the view and moved with the gizmo, and stays selected through Undo and Redo', async ({ page }) => {
  await open(page);
  const before = (await sceneOf(page))!.emitters[0].shape as { center: [number, number, number] };
  const at = (await page.evaluate((c) => window.octofield.project(c), before.center))!;
  await page.mouse.click(at[0], at[1]);
  await expect(page.getByLabel('Selected')).toHaveValue(/Emitter 1/);
  // The gizmo's middle handle moves the ball in the plane of the screen.
  await page.mouse.move(at[0], at[1]);
  await page.mouse.down();
  await page.mouse.move(at[0] - 120, at[1] + 40, { steps: 10 });
  await page.mouse.up();
  await expect.poll(async () => ((await sceneOf(page))!.emitters[0].shape as { center: number[] }).center[0]).not.toBe(before.center[0]);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => ((await sceneOf(page))!.emitters[0].shape as { center: number[] }).center).toEqual(before.center);
  // It stays selected, the gizmo on it where the undone scene has it (the selection was
  // dropped): dragged again from there, it moves; Redo keeps it selected too.
  await expect(page.getByLabel('Selected')).toHaveValue(/Emitter 1/);
  await page.mouse.move(at[0], at[1]);
  await page.mouse.down();
  await page.mouse.move(at[0] + 80, at[1], { steps: 8 });
  await page.mouse.up();
  await expect.poll(async () => ((await sceneOf(page))!.emitters[0].shape as { center: number[] }).center[0]).not.toBe(before.center[0]);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => ((await sceneOf(page))!.emitters[0].shape as { center: number[] }).center).toEqual(before.center);
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect.poll(async () => ((await sceneOf(page))!.emitters[0].shape as { center: number[] }).center).not.toEqual(before.center);
  await expect(page.getByLabel('Selected')).toHaveValue(/Emitter 1/);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => ((await sceneOf(page))!.emitters[0].shape as { center: number[] }).center).toEqual(before.center);
  // Delete it, with the key: the ball is drawn back where it was as soon as the undone scene
  // runs, so the click there picks it.
  await page.mouse.click(at[0], at[1]);
  await expect(page.getByLabel('Selected')).toHaveValue(/Emitter 1/);
  await page.keyboard.press('Delete');
  await expect.poll(async () => (await sceneOf(page))!.emitters.length).toBe(0);
});

/** Drags across the 3D view with the mouse, as a user turning the camera does, and waits for
 * the orbit controls' easing to come to rest. */
async function turnTheView(page: Page, from: [number, number], by: [number, number]): Promise<void> {
  await page.mouse.move(...from);
  await page.mouse.down();
  await page.mouse.move(from[0] + by[0], from[1] + by[1], { steps: 8 });
  await page.mouse.up();
  let last = '';
  await expect
    .poll(
      async () => {
        const now = JSON.stringify((await sceneOf(page))!.camera);
        const still = now === last;
        last = now;
        return still;
      },
      { intervals: [500] },
    )
    .toBe(true);
}

test('a link and an embed keep the view the author turned to, and a fixed view stays put', async ({ page, browser, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await open(page);
  const before = (await sceneOf(page))!.camera;
  await turnTheView(page, [300, 500], [60, -30]);
  const turned = (await sceneOf(page))!.camera;
  expect(turned.kind).toBe('orbit');
  expect(turned).not.toEqual(before);
  await page.getByRole('button', { name: 'Copy link' }).click();
  const link = await page.evaluate(() => navigator.clipboard.readText());

  // The reader sees what the author saw: the same camera, the terrain's points in the same places.
  const reader = await (await browser.newContext({ viewport: page.viewportSize() })).newPage();
  await open(reader, link.replace(/^https?:\/\/[^/]+\/[^#]*/, './?paused'));
  expect((await sceneOf(reader))!.camera).toEqual(turned);
  for (const point of [
    [0, 0, 0],
    [40, 10, -30],
    [-45, 5, 40],
  ] as [number, number, number][]) {
    const [here, there] = await Promise.all([page, reader].map((p) => p.evaluate((at) => window.octofield.project(at), point)));
    expect(Math.hypot(here![0] - there![0], here![1] - there![1]), `${point}`).toBeLessThan(1);
  }

  // A fixed view, embedded: the reader's drag does not move it.
  await page.getByLabel('Camera').selectOption({ label: 'Fixed (as it is now)' });
  await page.getByRole('button', { name: 'Copy embed code' }).click();
  const src = /src="([^"]+)"/.exec(await page.evaluate(() => navigator.clipboard.readText()))![1];
  await reader.goto(src.replace(/^https?:\/\/[^/]+\/[^#]*/, './embed.html?autoplay=0'));
  await reader.evaluate(() => window.octofield.ready);
  const fixed = (await sceneOf(reader))!.camera;
  expect(fixed).toEqual({ ...turned, kind: 'fixed' });
  await turnTheView(reader, [300, 400], [200, -80]);
  expect((await sceneOf(reader))!.camera).toEqual(fixed);
});
