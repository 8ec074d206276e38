// The engine worker under stress: a worker that keeps stopping is restarted a few times, not
// forever, and never before a scene ran; a build of seconds gives way to the next scene; models
// picked during an import all come in; a model no scene names any more is let go.
import { expect, test, type Page } from './guarded';
import type { Scene } from '../web/src/engine/schema';
import { fragment, open, setNumber } from './helpers';

type Worker = ReturnType<Page['workers']>[number];

/** Makes the engine worker throw, uncaught, when the page asks it for `kind`: what a trapped
 * module looks like from the page. (Fault injection for the test: the worker's own listener
 * runs after this one, which stops the message.) */
async function crashOn(worker: Worker, kind: string): Promise<void> {
  await worker.evaluate((kind) => {
    const scope = self as unknown as { onmessage: ((event: MessageEvent) => unknown) | null };
    // The worker's module sets its handler as it starts: wrapped once it is there.
    const wrap = () => {
      const handler = scope.onmessage;
      if (!handler) return void setTimeout(wrap, 2);
      scope.onmessage = (event) => {
        if ((event.data as { kind?: string })?.kind === kind) throw new Error(`a test crash on ${kind}`);
        return handler.call(self, event);
      };
    };
    wrap();
  }, kind);
}

const message = (page: Page) => page.getByRole('alert');

/** Calls `each` with every engine worker the page starts: the client's `blob:` module
 * (engine/client.ts), not the workers of the threaded module's pool, which an isolated page
 * starts beside it (wasm-bindgen-rayon's workerHelpers). */
function onEngineWorker(page: Page, each: (worker: Worker) => void): void {
  page.on('worker', (w) => {
    if (w.url().startsWith('blob:')) each(w);
  });
}

/** The cloud demo with N = 1 and depth 20: millions of nodes and many seconds of building
 * before the node budget refuses it. */
function slowScene(good: Scene): Scene {
  return { ...good, tree: { ...good.tree, max_per_leaf: 1, max_depth: 20 } };
}

test('a worker that keeps stopping is restarted twice within a minute, then the page says it cannot run', async ({ page }) => {
  const workers: Worker[] = [];
  onEngineWorker(page, (w) => workers.push(w));
  await open(page);
  const stepOnce = () =>
    page.evaluate(() =>
      window.octofield.step(1).then(
        () => 'stepped',
        (e: Error) => e.message,
      ),
    );
  for (let crash = 1; crash <= 3; crash++) {
    const current = workers[workers.length - 1];
    await crashOn(current, 'step');
    expect(await stepOnce()).toMatch(/a test crash on step/);
    if (crash < 3) {
      await expect(message(page)).toHaveText(/The engine stopped \(.*a test crash on step\) and was restarted with the last good scene\./);
      await expect.poll(() => workers.length).toBe(crash + 1);
      await expect.poll(stepOnce).toBe('stepped');
    }
  }
  await expect(message(page)).toHaveText(/The engine cannot run any more: the engine stopped 3 times within a minute .*reload the page\./);
  expect(await stepOnce()).toMatch(/reload the page/);
  await page.waitForTimeout(1000);
  expect(workers.length).toBe(3);
});

test('a worker that stops before any scene ran is not restarted, and the page says so', async ({ page, context }) => {
  // The module arrives late, so that the crash is in place before the first scene is asked for.
  await context.route('**/*.wasm', async (route) => {
    await new Promise((resolve) => setTimeout(resolve, 1500));
    await route.continue();
  });
  const workers: Worker[] = [];
  onEngineWorker(page, (w) => {
    workers.push(w);
    void crashOn(w, 'load');
  });
  await page.goto('/?paused');
  await expect(message(page)).toHaveText(
    /The engine cannot run any more: the engine stopped before any scene ran \(.*a test crash on load\)\./,
  );
  await page.waitForTimeout(1000);
  expect(workers.length).toBe(1);
});

test('a scene that would build for seconds gives way to the next one', async ({ page }) => {
  await open(page);
  const good = (await page.evaluate(() => window.octofield.scene()))!;
  const slow = slowScene(good);
  const next = { ...good, tree: { ...good.tree, max_per_leaf: 6 } };
  await page.goto(`/?paused${fragment(JSON.stringify(slow))}`);
  // The HUD's row (the loading cover keeps one too, hidden once a scene ran).
  await expect(page.locator('.hud').getByText(/Building the octree fields/)).toBeVisible();
  await page.waitForTimeout(1200);
  const asked = Date.now();
  await page.goto(`/?paused${fragment(JSON.stringify(next))}`);
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.tree.max_per_leaf, { timeout: 10_000 }).toBe(6);
  expect(Date.now() - asked).toBeLessThan(5000);
  await expect(message(page)).toHaveText(/a new scene was opened before it was built/);
  await page.evaluate(() => window.octofield.step(2));
  expect((await page.evaluate(() => window.octofield.stats()))!.steps).toBe(2);
});

test('the Cancel of a long build brings back the scene that ran', async ({ page }) => {
  await open(page);
  const good = (await page.evaluate(() => window.octofield.scene()))!;
  await page.goto(`/?paused${fragment(JSON.stringify(slowScene(good)))}`);
  const cancel = page.getByRole('button', { name: 'Cancel: Building the octree fields' });
  await expect(cancel).toBeVisible();
  await cancel.click();
  await expect(message(page)).toHaveText(/the build was cancelled\. Instead, the scene you had runs on\./);
  await expect(cancel).toBeHidden();
  expect(await page.evaluate(() => window.octofield.scene())).toEqual(good);
  await page.evaluate(() => window.octofield.step(1));
  expect((await page.evaluate(() => window.octofield.stats()))!.steps).toBe(1);
});

/** 32 boxes of 24 units, tessellated, around one cloud of 200,000 particles: every particle is
 * inside every box. Measured in full, its stats take seconds (crate/tests/budgets.rs). */
function crowded(good: Scene): Scene {
  const box = (i: number): Scene['objects'][number] => ({
    name: `box ${i}`,
    mesh: { kind: 'builtin', model: 'box' },
    moving: i % 2 === 0,
    position: [0, 14, 0],
    rotation: [0, Math.sin(i * 0.05), 0, Math.cos(i * 0.05)],
    scale: 24,
    velocity: [0, 0, 0],
    thrust: 0,
    tessellate: 1,
    tree: { max_per_leaf: 4, max_depth: 6, dead_space: 1, strength: 2, surface_multiplier: 10 },
  });
  return {
    ...good,
    objects: Array.from({ length: 32 }, (_, i) => box(i)),
    emitters: [{ count: 200_000, seed: 3, shape: { kind: 'ball', center: [0, 14, 0], radius: 8 } }],
  };
}

test('a link of many large objects in a dense cloud opens without waiting for all its checks', async ({ page }) => {
  await open(page);
  const good = (await page.evaluate(() => window.octofield.scene()))!;
  const asked = Date.now();
  await page.goto(`/?paused${fragment(JSON.stringify(crowded(good)))}`);
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects.length, { timeout: 20_000 }).toBe(32);
  await expect.poll(async () => (await page.evaluate(() => window.octofield.stats()))!.objects).toBe(32);
  const took = Date.now() - asked;
  expect(took).toBeLessThan(8000);
  const stats = (await page.evaluate(() => window.octofield.stats()))!;
  expect(stats.checks_complete).toBe(false);
  // Particles emitted inside the boxes are said to have been placed there, not to have gone in.
  await expect(page.locator('[data-stat=penetrations]')).toHaveText(
    /^at least \d+ \(not all checked\)(; \d+ of them inside an object, placed there, not gone in)?$/,
  );
});

test('models picked while another is importing all come in, in turn', async ({ page }) => {
  await open(page);
  const picker = page.locator('input[type=file]');
  // Two at once from the picker, then one more while they are coming in.
  await picker.setInputFiles(['tests/fixtures/box.glb', 'tests/fixtures/box.glb']);
  await picker.setInputFiles('tests/fixtures/box.glb');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects.length, { timeout: 30_000 }).toBe(3);
  const meshes = (await page.evaluate(() => window.octofield.scene()))!.objects.map((o) => o.mesh);
  expect(meshes).toEqual([
    { kind: 'imported', name: 'box.glb', url: null },
    { kind: 'imported', name: 'box.glb (2)', url: null },
    { kind: 'imported', name: 'box.glb (3)', url: null },
  ]);
});

test('a removed model is let go once no scene the history can return to names it', async ({ page }) => {
  await open(page);
  const models = () => page.evaluate(() => window.octofield.view().models);
  await page.locator('input[type=file]').setInputFiles('tests/fixtures/box.glb');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects.length).toBe(1);
  expect(await models()).toEqual(['box.glb']);
  await page.getByLabel('Selected', { exact: true }).selectOption({ label: 'box.glb (object 1)' });
  // Off the menu (onto the sky, where nothing is picked), then the key.
  await page.mouse.click(200, 90);
  await page.keyboard.press('Delete');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects.length).toBe(0);
  // Undo can bring it back: kept.
  expect(await models()).toEqual(['box.glb']);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects.length).toBe(1);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects.length).toBe(0);
  // A new edit leaves no way back to a scene with the model.
  await setNumber(page, 'N (max per leaf)', '6');
  await expect.poll(models).toEqual([]);
});
