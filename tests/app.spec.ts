// The cloud-over-terrain demo in a real Chromium, driven through window.octofield and the UI.
import { expect, test } from './guarded';
import {
  distinctColors,
  expectMessage,
  gridOf,
  heightsAboveGround,
  keepScreenshot,
  linesUntilHidden,
  open,
  setNumber,
  slowNetwork,
  focusRings,
  typeNumber,
  watchErrors,
  widthAcross,
} from './helpers';

test('the page loads with no console errors and draws the scene', async ({ page }) => {
  const errors = watchErrors(page);
  await open(page, './');
  await page.waitForTimeout(1500);
  const canvas = await page.locator('.viewport canvas').screenshot();
  // Sky, terrain bands, the cloud and the field boxes: a blank canvas would be one colour.
  expect(distinctColors(canvas)).toBeGreaterThan(50);
  expect(errors).toEqual([]);
});

test('the first screen says how to turn the view until the reader has, then not again', async ({ page }) => {
  await open(page);
  const hint = page.locator('.timeline .hint');
  await expect(hint).toHaveText('Drag to turn the view, scroll to zoom');
  await expect(hint).toBeInViewport();
  const camera = () => page.evaluate(() => window.octofield.view().camera.position);
  const before = await camera();
  // A drag across the view, with the mouse, as a reader would.
  const box = (await page.locator('.viewport canvas').boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.6);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.35, box.y + box.height * 0.6, { steps: 8 });
  await page.mouse.up();
  await expect.poll(camera).not.toEqual(before);
  await expect(hint).toBeHidden();
  await open(page);
  await expect(page.locator('.timeline .clock')).toBeVisible();
  await expect(hint).toBeHidden();
});

test('a number typed into the panel out of its range, or not a number, is said with the range, not changed silently', async ({ page }) => {
  await open(page);
  const wind = async () => (await page.evaluate(() => window.octofield.scene()))!.fields[1].acceleration[0];
  await typeNumber(page, 'Wind x', '9999');
  await expectMessage(page, /^Wind x takes a number from -30 to 30: 9999 became 30\.$/);
  await expect.poll(wind).toBe(30);
  await typeNumber(page, 'Wind x', 'abc');
  await expectMessage(page, /^“abc” is not a number for Wind x, which takes a number from -30 to 30: it stays at 30\.$/);
  // All of what was typed must be a number: lil-gui's own reading took the 12 of "12abc".
  await typeNumber(page, 'Wind x', '12abc');
  await expectMessage(page, /^“12abc” is not a number for Wind x, which takes a number from -30 to 30: it stays at 30\.$/);
  expect(await wind()).toBe(30);
  await typeNumber(page, 'Wind x', '1,5');
  await expectMessage(
    page,
    /^“1,5” is not a number for Wind x, which takes a number from -30 to 30 \(with a point for its decimals: 1\.5\): it stays at 30\.$/,
  );
  expect(await wind()).toBe(30);
  // The seed's range is the core's (32 bits): the field takes only what the scene can hold.
  await typeNumber(page, 'Seed', '1e20');
  await expectMessage(page, /^Seed takes a number from 0 to 4294967295: 1e20 became 4294967295\.$/);
  expect(await wind()).toBe(30);
  // A log slider's text says so too.
  const particles = page.getByRole('textbox', { name: 'Particles', exact: true });
  await particles.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('1e9');
  await page.keyboard.press('Enter');
  await expectMessage(page, /^Particles takes a number from 100 to [\d,]+: 1e9 became \d+\.$/);
  // A number in range says nothing, and takes away what was said of that field, at once (the
  // message would otherwise stay for 6 s): it is out of date.
  await typeNumber(page, 'Wind x', 'abc');
  await expectMessage(page, /^“abc” is not a number for Wind x/);
  await particles.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('2000');
  await page.keyboard.press('Enter');
  await expect(page.getByRole('alert'), "another field's number leaves it").toBeVisible();
  await typeNumber(page, 'Wind x', '-7');
  await expect.poll(wind).toBe(-7);
  await expect(page.getByRole('alert')).toBeHidden({ timeout: 2000 });
  // Infinity is no number for a field: it stays as it was (lil-gui took it as the range's end).
  await typeNumber(page, 'Wind x', 'Infinity');
  await expectMessage(page, /^“Infinity” is not a number for Wind x, which takes a number from -30 to 30: it stays at -7\.$/);
  expect(await wind()).toBe(-7);
  // A whole number's field rounds what it was given, and says so.
  await typeNumber(page, 'Seed', '1.5');
  await expectMessage(page, /^Seed takes a whole number: 1\.5 became 2\.$/);
});

test('a message in the app stays until it is dismissed or out of date', async ({ page }) => {
  await page.clock.install();
  await open(page);
  await typeNumber(page, 'Wind x', 'abc');
  await expectMessage(page, /^“abc” is not a number for Wind x/);
  // A minute later it is still there to be read.
  await page.clock.fastForward('01:00');
  await expect(page.getByRole('alert')).toBeVisible();
  const dismiss = page.getByRole('button', { name: 'Dismiss this message' });
  const box = (await dismiss.boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.getByRole('alert')).toBeHidden();
});

test('every stop of the keyboard in the app shows its focus, changing a ring of pixels by 3:1 or more', async ({ page }) => {
  await open(page);
  // Every folder of the panel open, so that its controls are stops too.
  for (const title of await page.locator('.lil-gui .lil-closed > .lil-title').all()) await title.click();
  const { stops, weak } = await focusRings(page);
  expect(stops).toBeGreaterThan(30);
  expect(weak).toEqual([]);
});

test('the preset opened and reset, or turned by the reader, is still the preset in the Scene menu', async ({ page }) => {
  await open(page);
  const menu = page.getByLabel('Scene').locator('option:checked');
  await expect(menu).toHaveText('Cloud over terrain (Figure 4)');
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => page.evaluate(() => window.octofield.stats()?.steps)).toBe(0);
  await expect(menu).toHaveText('Cloud over terrain (Figure 4)');
  // Dragged round with the mouse: the view turns, the scene is the same.
  const box = (await page.locator('canvas').first().boundingBox())!;
  const before = (await page.evaluate(() => window.octofield.scene()))!.camera;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2, { steps: 8 });
  await page.mouse.up();
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.camera).not.toEqual(before);
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(menu).toHaveText('Cloud over terrain (Figure 4)');
  // An edit makes it the reader's own. That is a name for the scene, not a choice: a reader
  // cannot pick it and find that nothing happens.
  await typeNumber(page, 'Wind x', '-5');
  await expect(menu).toHaveText('Custom (your edits)');
  await expect(page.getByLabel('Scene').getByRole('option', { name: 'Custom (your edits)' })).toBeDisabled();
  const presets = page.getByLabel('Scene').locator('option:not([disabled])');
  expect(await presets.count()).toBeGreaterThan(2);
});

test('the cloud moves downwind without entering the ground', async ({ page }) => {
  await open(page);
  const before = (await page.evaluate(() => window.octofield.stats()))!;
  await page.evaluate(() => window.octofield.step(300));
  const after = (await page.evaluate(() => window.octofield.stats()))!;
  expect(after.steps).toBe(before.steps + 300);
  // The wind blows towards -x.
  expect(before.center[0] - after.center[0]).toBeGreaterThan(10);
  expect(after.penetrations).toBe(0);
  expect(after.min_clearance).toBeGreaterThan(0);
  // positions() is the cloud itself: its mean is the centre the stats report.
  const meanX = await page.evaluate(() => {
    const p = window.octofield.positions();
    let sum = 0;
    for (let i = 0; i < p.length; i += 3) sum += p[i];
    return sum / (p.length / 3);
  });
  expect(meanX).toBeCloseTo(after.center[0], 1);
});

test('the overlay draws every leaf, and N moves the leaf count as the N-objects rule says', async ({ page }) => {
  await open(page);
  const leaves = async () => (await page.evaluate(() => window.octofield.stats()))!.terrain_leaves;
  const atDefault = await leaves();
  expect((await page.evaluate(() => window.octofield.scene()))!.tree.max_per_leaf).toBe(1);
  const boxes = async () => (await page.evaluate(() => window.octofield.view())).overlayBoxes;
  // The leaves are made only when the overlay is first shown, not with every load.
  expect(await boxes()).toBe(0);
  await page.getByLabel('Octree leaves').check();
  await expect.poll(boxes).toBe(atDefault);
  expect((await page.evaluate(() => window.octofield.view())).overlayVisible).toBe(true);
  await expect(page.locator('.legend')).toContainText('Leaf boxes by depth, 1 to 8');
  await page.getByLabel('Octree leaves').uncheck();
  expect((await page.evaluate(() => window.octofield.view())).overlayVisible).toBe(false);

  // More pieces allowed per leaf: fewer splits, fewer leaves. The new field's leaves are made
  // when the overlay is shown again.
  await setNumber(page, 'N (max per leaf)', '4');
  await expect.poll(leaves).toBeLessThan(atDefault);
  const atN4 = await leaves();
  expect(await boxes()).toBe(atDefault);
  await page.getByLabel('Octree leaves').check();
  await expect.poll(boxes).toBe(atN4);
  await setNumber(page, 'N (max per leaf)', '16');
  await expect.poll(leaves).toBeLessThan(atN4);
  expect((await page.evaluate(() => window.octofield.scene()))!.tree.max_per_leaf).toBe(16);
});

test('force arrows are as long as their leaf is strong, and the legend gives the scale', async ({ page }) => {
  await open(page);
  await page.getByLabel('Force arrows').check();
  const legend = page.locator('.legend');
  await expect(legend).toContainText('Force of a surface leaf');
  // The strongest leaf of the default tree: a surface leaf at depth 8, strength 1.8, surface x 10.
  const scene = (await page.evaluate(() => window.octofield.scene()))!;
  const strongest = scene.tree.strength * scene.tree.max_depth * scene.tree.surface_multiplier;
  const text = (await legend.textContent())!;
  const [, perUnit, shown, longest] = /1 unit of length is ([\d.]+) units\/s²; the strongest \(([\d.]+)\) is ([\d.]+) long/.exec(text)!;
  expect(Number(shown)).toBeCloseTo(strongest, 0);
  // In proportion: the strongest's length is its magnitude over the stated units per length.
  expect(Number(longest)).toBeCloseTo(strongest / Number(perUnit), 1);
  // And it fits in the smallest leaf (side 112 / 2^7 at depth 8), as in the teaching view.
  expect(Number(longest)).toBeLessThan(112 / 128);
});

test('a broken parameter shows a message and the previous scene keeps running', async ({ page }) => {
  await open(page);
  const scene = (await page.evaluate(() => window.octofield.scene()))!;

  // The panel's ranges keep N in bounds: a 0 typed becomes 1, the least there is.
  await setNumber(page, 'N (max per leaf)', '0');
  await expect(page.getByRole('textbox', { name: 'N (max per leaf)' })).toHaveValue('1');
  // A field's numbers have no range in the panel: the core refuses what is out of its own.
  await page.getByLabel('Selected', { exact: true }).selectOption({ label: 'Wind field 2: 12.0 units/s² towards −x, everywhere' });
  await setNumber(page, 'Acceleration x', '1000000');
  await expectMessage(page, /fields\[1\]\.acceleration.*10000/);
  await expect(page.getByRole('textbox', { name: 'Acceleration x' })).toHaveValue('-12');

  // NaN cannot be typed into the panel; a script or a link can send it, and JSON makes it null.
  const refused = await page.evaluate(async (s) => {
    const bad = structuredClone(s);
    bad.fields[1].acceleration[0] = Number.NaN;
    return window.octofield.load(bad).then(
      () => 'loaded',
      (e: Error) => e.message,
    );
  }, scene);
  expect(refused).toMatch(/fields\[1\]\.acceleration\[0\]/);
  await expectMessage(page, /fields\[1\]\.acceleration/);

  expect(await page.evaluate(() => window.octofield.scene())).toEqual(scene);
  const steps = (await page.evaluate(() => window.octofield.stats()))!.steps;
  await page.evaluate(() => window.octofield.play());
  await expect.poll(async () => (await page.evaluate(() => window.octofield.stats()))!.steps).toBeGreaterThan(steps);
});

test("'too many leaves to draw' goes once the overlay draws again", async ({ page }) => {
  await open(page);
  const scene = (await page.evaluate(() => window.octofield.scene()))!;
  // N = 1 over a 513 x 513 terrain: more leaves than the overlay draws.
  const dense = { ...scene, terrain: { ...scene.terrain, resolution: 513 }, tree: { ...scene.tree, max_per_leaf: 1, max_depth: 10 } };
  await page.evaluate((s) => window.octofield.load(s), dense);
  const leaves = page.getByLabel('Octree leaves');
  await leaves.check();
  await expectMessage(page, /too many leaves to draw/);
  // The tree made small again, and the leaves drawn: the message was still under them.
  await page.evaluate((s) => window.octofield.load(s), scene);
  await leaves.uncheck();
  await leaves.check();
  await expect.poll(() => page.evaluate(() => window.octofield.view().overlayBoxes)).toBeGreaterThan(0);
  await expect(page.getByRole('alert')).toBeHidden();
});

test("the cloud's Particles take no more than the other clouds leave of the scene's limit, and say so", async ({ page }) => {
  await open(page);
  const sceneOf = () => page.evaluate(() => window.octofield.scene());
  await page.getByRole('button', { name: 'Add an emitter' }).click();
  await expect.poll(async () => (await sceneOf())!.emitters.length).toBe(2);
  const other = (await sceneOf())!.emitters[1].count;
  // The core takes 200,000 particles in all (scene::limits::MAX_PARTICLES).
  const most = 200_000 - other;
  await typeNumber(page, 'Particles', '200000');
  await expectMessage(
    page,
    new RegExp(
      `^Particles takes a number from 100 to ${most}: 200000 became ${most} \\(the other cloud has ${other.toLocaleString('en')} of the 200,000 a scene may have\\)\\.$`,
    ),
  );
  await expect.poll(async () => (await sceneOf())!.emitters[0].count).toBe(most);
});

test("the Selected menu says what each field pushes, so that a scene's many fields can be told apart", async ({ page }) => {
  await open(page);
  const menu = page.getByLabel('Selected', { exact: true });
  // The default scene: gravity of 9.8 down and a wind of 12 towards -x, both everywhere.
  await expect(menu.locator('option')).toContainText([
    '(nothing selected)',
    'Gravity field 1: 9.8 units/s² down, everywhere',
    'Wind field 2: 12.0 units/s² towards −x, everywhere',
  ]);
  // A wind turned half towards +z: |(-12, 0, 12)| = 16.97, along (-0.71, 0, 0.71).
  await menu.selectOption({ label: 'Wind field 2: 12.0 units/s² towards −x, everywhere' });
  await typeNumber(page, 'Acceleration z', '12');
  await expect(menu).toHaveValue('Wind field 2: 17.0 units/s² along (−0.71, 0.00, 0.71), everywhere');
});

test('Step runs a visible half second, and the timeline says so', async ({ page }) => {
  await open(page);
  const clock = page.locator('.timeline .clock');
  await expect(clock).toHaveText('Step 0 · 0.0 s');
  await page.getByRole('button', { name: /^Step/ }).click();
  await expect(clock).toHaveText('Step 30 · 0.5 s');
  await page.getByRole('button', { name: /^Step/ }).click();
  await expect(clock).toHaveText('Step 60 · 1.0 s');
  expect((await page.evaluate(() => window.octofield.stats()))!.steps).toBe(60);
});

test('paused, the timeline shows the step the engine stopped at, not the last one whose numbers came back while it ran', async ({
  page,
}) => {
  await open(page);
  const clock = page.locator('.timeline .clock');
  for (let round = 0; round < 3; round++) {
    await page.getByRole('button', { name: 'Play', exact: true }).click();
    await page.waitForTimeout(700 + 150 * round);
    await page.getByRole('button', { name: 'Pause' }).click();
    // The timeline once it holds still (on a busy machine the numbers take a while to come).
    let shown: string | null = null;
    await expect
      .poll(
        async () => {
          const now = await clock.textContent();
          const still = now === shown;
          shown = now;
          return still;
        },
        { intervals: [400] },
      )
      .toBe(true);
    // Asked now, the engine says where it is (no step taken): the same step (it showed one
    // whose numbers came back before, 1-2 behind).
    const at = await page.evaluate(async () => {
      await window.octofield.step(0);
      return window.octofield.stats()!.steps;
    });
    expect(at).toBeGreaterThan(0);
    expect(shown).toBe(`Step ${at.toLocaleString('en')} · ${(at / 60).toFixed(1)} s`);
  }
});

test('for a reader who prefers reduced motion the app starts paused, and says so', async ({ browser }) => {
  const context = await browser.newContext({ reducedMotion: 'reduce' });
  const page = await context.newPage();
  await open(page, './');
  await expect(page.getByRole('status').filter({ hasText: 'reduced motion' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
  await page.waitForTimeout(1500);
  expect((await page.evaluate(() => window.octofield.stats()))!.steps).toBe(0);
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await expect.poll(async () => (await page.evaluate(() => window.octofield.stats()))!.steps).toBeGreaterThan(0);
  await expect(page.getByRole('status').filter({ hasText: 'reduced motion' })).toHaveCount(0);
  await context.close();
});

test('after an edit and a reload, choosing the demo in the Scene menu runs it as on a first visit', async ({ page, browser }) => {
  const first = await (await browser.newContext()).newPage();
  await open(first);
  const demo = await first.evaluate(() => ({ scene: window.octofield.scene(), camera: window.octofield.view().camera }));
  const menu = page.getByLabel('Scene', { exact: true });

  await open(page);
  await expect(menu).toHaveValue('Cloud over terrain (Figure 4)');
  await setNumber(page, 'Wind x', '-4');
  await expect(menu).toHaveValue('Custom (your edits)');
  await page.evaluate(() => window.octofield.step(50));
  await page.reload();
  await page.evaluate(() => window.octofield.ready);
  // The edit was kept; Reset would start it again, the menu says it is not the demo.
  expect((await page.evaluate(() => window.octofield.scene()))!.fields[1].acceleration[0]).toBe(-4);
  await expect(menu).toHaveValue('Custom (your edits)');

  await menu.selectOption({ label: 'Cloud over terrain (Figure 4)' });
  await expect.poll(() => page.evaluate(() => window.octofield.scene())).toEqual(demo.scene);
  await expect(menu).toHaveValue('Cloud over terrain (Figure 4)');
  expect((await page.evaluate(() => window.octofield.stats()))!.steps).toBe(0);
  const camera = await page.evaluate(() => window.octofield.view().camera);
  expect(camera.mode).toBe('orbit');
  for (let i = 0; i < 3; i++) {
    expect(camera.position[i]).toBeCloseTo(demo.camera.position[i], 1);
    expect(camera.target[i]).toBeCloseTo(demo.camera.target[i], 1);
  }
});

test('the default cloud stays near the ground, never enters it, and spreads again past the ridge (Figure 4)', async ({ page }) => {
  // 800 steps measured one by one: a small window, so that drawing each under software
  // rendering does not take the test's whole time.
  await page.setViewportSize({ width: 480, height: 360 });
  await open(page);
  /** Runs up to step `to`, one step at a time, and gives the penetrations after each. */
  const runTo = (to: number) =>
    page.evaluate(async (last) => {
      const penetrations: number[] = [];
      while (window.octofield.stats()!.steps < last) {
        await window.octofield.step(1);
        penetrations.push(window.octofield.stats()!.penetrations);
      }
      return penetrations;
    }, to);
  let at150 = 0;
  for (const step of [150, 300, 450, 800]) {
    expect(
      (await runTo(step)).every((p) => p === 0),
      `a particle below the surface before step ${step}`,
    ).toBe(true);
    expect((await page.evaluate(() => window.octofield.stats()))!.steps).toBe(step);
    const { above, positions } = await heightsAboveGround(page);
    if (step === 150) {
      at150 = widthAcross(positions);
      continue;
    }
    // Every particle is over the terrain, none below its surface, none more than 15 above it.
    expect(above.length, `step ${step}`).toBe(positions.length / 3);
    expect(Math.min(...above), `step ${step}`).toBeGreaterThanOrEqual(0);
    expect(Math.max(...above), `step ${step}`).toBeLessThanOrEqual(15);
    if (step === 800) expect(widthAcross(positions)).toBeGreaterThanOrEqual(0.6 * at150);
  }
});

test('until the first scene runs the view says what is loading, and the panel shows no values', async ({ page }) => {
  // Before the page's script has come, the toolbar it shows cannot be pressed either.
  let script: () => void = () => undefined;
  const scriptHeld = new Promise<void>((resolve) => (script = resolve));
  await page.route(/\/assets\/index-[\w-]+\.js$/, async (route) => {
    await scriptHeld;
    await route.continue();
  });
  await page.goto('./?paused', { waitUntil: 'commit' });
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeDisabled();
  await expect(page.getByRole('button', { name: 'Copy link', exact: true })).toBeDisabled();
  // Undo and Redo too (they looked ready), and the view says what is coming (it was blank).
  await expect(page.getByRole('button', { name: 'Undo', exact: true })).toBeDisabled();
  await expect(page.getByRole('button', { name: 'Redo', exact: true })).toBeDisabled();
  await expect(page.getByRole('status').filter({ hasText: 'Loading octofield…' })).toBeVisible();
  script();
  // The engine's module held back, as on a slow connection.
  let release: () => void = () => undefined;
  const held = new Promise<void>((resolve) => (release = resolve));
  await page.route('**/*.wasm', async (route) => {
    await held;
    await route.continue();
  });
  await page.goto('./?paused');
  await expect(page.getByRole('status').filter({ hasText: 'Starting the engine' })).toBeVisible();
  await expect(page.getByRole('status').filter({ hasText: 'Loading octofield' })).toHaveCount(0);
  await expect(page.getByRole('complementary', { name: 'Controls' })).toBeHidden();
  await expect(page.locator('.timeline')).toBeHidden();
  // Nothing that acts on a scene can be pressed: Copy link would copy a link with no scene.
  const actions = ['Play', 'Step ½ s', 'Reset', 'Inspect', 'Copy link', 'Copy embed code'];
  for (const name of actions) await expect(page.getByRole('button', { name, exact: true })).toBeDisabled();
  release();
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
  await expect(page.getByRole('status').filter({ hasText: 'Starting the engine' })).toHaveCount(0);
  await expect(page.getByRole('complementary', { name: 'Controls' })).toBeVisible();
  for (const name of actions) await expect(page.getByRole('button', { name, exact: true })).toBeEnabled();
  const scene = (await page.evaluate(() => window.octofield.scene()))!;
  await expect(page.getByRole('textbox', { name: 'N (max per leaf)' })).toHaveValue(String(scene.tree.max_per_leaf));
  await expect(page.getByRole('textbox', { name: 'Gravity' })).toHaveValue(String(-scene.fields[0].acceleration[1]));
});

test('on a slow connection the cover says how much of the engine has come', async ({ page }) => {
  await slowNetwork(page);
  await page.goto('./?paused');
  const seen = await linesUntilHidden(page, '.loading .progress-row span', '.loading');
  const percents = seen.flatMap((line) => /^Downloading the engine (\d+)%$/.exec(line)?.[1] ?? []).map(Number);
  // A megabyte at 256 kB/s: many steps, each further, none past the whole.
  expect(percents.filter((p) => p > 0 && p < 100).length, seen.join(' | ')).toBeGreaterThanOrEqual(5);
  expect(percents).toEqual([...percents].sort((a, b) => a - b));
  expect(Math.max(...percents)).toBeLessThanOrEqual(100);
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
});

test("resting the pointer on the emitter's ball says what it is, and no label covers the gizmo once it is selected", async ({ page }) => {
  await open(page);
  const scene = (await page.evaluate(() => window.octofield.scene()))!;
  const shape = scene.emitters[0].shape as { center: [number, number, number] };
  // At the ball's middle, inside the cloud: particles are never picked, only field boxes,
  // emitter balls and objects.
  const [x, y] = (await page.evaluate((c) => window.octofield.project(c), shape.center))!;
  await page.mouse.move(x, y);
  await expect(page.getByRole('tooltip')).toHaveText(
    `Emitter 1: ${scene.emitters[0].count.toLocaleString('en')} particles, placed in this ball of radius 7 at the start.`,
  );
  await page.mouse.move(5, 400);
  await expect(page.getByRole('tooltip')).toBeHidden();

  // A click selects the ball and puts the label away: the gizmo's handles are at the middle,
  // and the label covered them (it came back as the mouse rested there, over the handles).
  await page.mouse.move(x, y);
  await expect(page.getByRole('tooltip')).toBeVisible();
  await page.mouse.click(x, y);
  await expect(page.getByLabel('Selected', { exact: true })).toHaveValue(/Emitter 1/);
  await page.mouse.move(x + 2, y + 1);
  await page.mouse.move(x + 30, y + 30, { steps: 4 });
  await page.mouse.move(x, y, { steps: 4 });
  await page.waitForTimeout(300);
  await expect(page.getByRole('tooltip')).toBeHidden();
  // With nothing selected, the same place has its label again.
  await page.getByLabel('Selected', { exact: true }).selectOption('(nothing selected)');
  await page.mouse.move(x + 1, y);
  await expect(page.getByRole('tooltip')).toBeVisible();
});

test("in Windows' high contrast the legend keeps the view's colours and the panel's checkboxes an edge", async ({ page }) => {
  await page.emulateMedia({ forcedColors: 'active', colorScheme: 'dark' });
  await open(page);
  // The field swatches went blank (gravity's and wind's the same), the boxes in the view not.
  const swatches = page.locator('.legend .swatch');
  expect(await swatches.count()).toBeGreaterThan(1);
  for (const adjust of await swatches.evaluateAll((s) => s.map((e) => getComputedStyle(e).forcedColorAdjust))) expect(adjust).toBe('none');
  // An unticked box was its background alone, which forced colours take away.
  const box = page.getByRole('checkbox', { name: 'Octree leaves' });
  expect(await box.evaluate((e) => getComputedStyle(e).borderTopStyle)).toBe('solid');
});

test("a drag beside the HUD's folded cards turns the view: only the cards take the pointer", async ({ page }) => {
  await open(page);
  const hud = (await page.locator('.hud').boundingBox())!;
  const folded = (await page.locator('.hud details', { hasText: /^Statistics/ }).boundingBox())!;
  // Beside the folded card, inside the box that holds the HUD's cards (as wide as the widest).
  const [x, y] = [folded.x + folded.width + 30, folded.y + folded.height / 2];
  expect(x, 'the point is in the HUD box, beside the card').toBeLessThan(hud.x + hud.width);
  expect(await page.evaluate(([x, y]) => document.elementFromPoint(x, y)?.tagName, [x, y])).toBe('CANVAS');
  const before = (await page.evaluate(() => window.octofield.view())).camera.position;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 120, y + 10, { steps: 6 });
  await page.mouse.up();
  await expect.poll(async () => (await page.evaluate(() => window.octofield.view())).camera.position).not.toEqual(before);
  expect(await page.evaluate(() => window.getSelection()?.toString() ?? '')).toBe('');
});

test('when the cloud has left the terrain, Play becomes Replay, which starts it again', async ({ page }) => {
  await open(page);
  const stats = async () => (await page.evaluate(() => window.octofield.stats()))!;
  await page.evaluate(() => window.octofield.step(1300));
  expect((await stats()).over_terrain).toBe(0);
  await expect(page.getByRole('status').filter({ hasText: 'The cloud has left the terrain' })).toBeVisible();
  await page.getByRole('button', { name: 'Replay' }).click();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect.poll(async () => (await stats()).over_terrain).toBe((await stats()).particles);
  await expect.poll(async () => (await stats()).steps).toBeGreaterThan(0);
  expect((await stats()).steps).toBeLessThan(1300);
});

test('a cloud that starts beside the terrain is not over at its first step: it plays until it has come and gone', async ({ page }) => {
  await open(page);
  const scene = (await page.evaluate(() => window.octofield.scene()))!;
  // The default ball, moved from x = 40 to 58, past the terrain's edge at 50, upwind of it.
  const ball = { kind: 'ball' as const, center: [58, 8, 0] as [number, number, number], radius: 5 };
  await page.evaluate((s) => window.octofield.load(s), { ...scene, emitters: [{ ...scene.emitters[0], shape: ball }] });
  const stats = async () => (await page.evaluate(() => window.octofield.stats()))!;
  expect((await stats()).over_terrain).toBe(0);
  // It said "The cloud has left the terrain. Press Replay to see it again." at step 0.
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
  await expect(page.getByRole('status').filter({ hasText: 'has left the terrain' })).toHaveCount(0);
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await expect.poll(async () => (await stats()).over_terrain, { timeout: 60_000 }).toBeGreaterThan(0);
  await expect(page.getByRole('button', { name: 'Pause', exact: true })).toBeVisible();
});

test('a terrain made four times as wide is seen whole, from where the camera looked, not from inside its hills', async ({ page }) => {
  await open(page);
  await typeNumber(page, 'Size', '400');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.terrain.size).toBe(400);
  // Its four corners, on the ground, are in the view (the canvas) and in front of the camera.
  const canvas = (await page.locator('canvas').first().boundingBox())!;
  await expect
    .poll(async () => {
      const corners = await page.evaluate(() => [-200, 200].flatMap((x) => [-200, 200].map((z) => window.octofield.project([x, 0, z]))));
      return corners.every(
        (c) => c !== null && c[0] >= canvas.x && c[0] <= canvas.x + canvas.width && c[1] >= canvas.y && c[1] <= canvas.y + canvas.height,
      );
    })
    .toBe(true);
  // And the camera is above the hills under it.
  const { camera } = await page.evaluate(() => window.octofield.view());
  const [cx, , cz] = camera.position;
  const highest = await page.evaluate(
    ([cx, cz]) => {
      const p = window.octofield.terrain().positions;
      let top = Number.NEGATIVE_INFINITY;
      for (let i = 0; i < p.length; i += 3) if (Math.hypot(p[i] - cx, p[i + 2] - cz) < 20) top = Math.max(top, p[i + 1]);
      return top;
    },
    [cx, cz],
  );
  expect(camera.position[1]).toBeGreaterThan(highest);
});

test('a smaller or larger terrain keeps the cloud and the boxes where they were on it', async ({ page }) => {
  await open(page);
  const scene = async () => (await page.evaluate(() => window.octofield.scene()))!;
  await typeNumber(page, 'Size', '20');
  await expect.poll(async () => (await scene()).terrain.size).toBe(20);
  // The default cloud is a ball at x = 40 over a terrain 100 across: at a fifth of the size it
  // is at x = 8, at the same height, over the terrain (which spans -10 to 10), not off it.
  expect((await scene()).emitters[0].shape).toEqual({ kind: 'ball', center: [8, 8, 0], radius: 7 });
  await page.evaluate(() => window.octofield.step(1));
  expect((await page.evaluate(() => window.octofield.stats()))!.over_terrain).toBeGreaterThan(0);
  await expect(page.getByRole('status').filter({ hasText: 'has left the terrain' })).toHaveCount(0);
  // The canyon's drive boxes follow the canyon, which its size scales.
  await page.getByLabel('Scene').selectOption({ label: 'Airplane through a canyon (Figure 5)' });
  await expect.poll(async () => (await scene()).terrain.preset).toBe('canyon');
  const before = await scene();
  await typeNumber(page, 'Size', String(before.terrain.size * 2));
  await expect.poll(async () => (await scene()).terrain.size).toBe(before.terrain.size * 2);
  const after = await scene();
  // The core keeps 32-bit floats: equal to 1e-6 of the size.
  const near = (got: number[], [x, y, z]: number[]) => {
    for (const [i, want] of [x * 2, y, z * 2].entries()) expect(Math.abs(got[i] - want)).toBeLessThan(1e-6 * after.terrain.size);
  };
  expect(after.fields.length).toBe(before.fields.length);
  for (const [i, f] of after.fields.entries()) {
    const was = before.fields[i].region;
    if (!was || !f.region) {
      expect(f.region).toEqual(was);
      continue;
    }
    near(f.region.min, was.min);
    near(f.region.max, was.max);
  }
  near(after.objects[0].position, before.objects[0].position);
});

test('a screenshot of the default view, for the README', async ({ page }) => {
  await open(page);
  await page.evaluate(() => window.octofield.step(240));
  await page.waitForTimeout(1000);
  const png = await page.screenshot();
  keepScreenshot('default-view', png, true);
  expect(distinctColors(png)).toBeGreaterThan(50);
});

test('a strip of the cloud at steps 0 to 800, for the README beside Figures 4a-4j', async ({ page }) => {
  await page.setViewportSize({ width: 1000, height: 620 });
  await open(page);
  // The legend once is enough: folded, as a reader who has read it would.
  await page.locator('.legend summary').click();
  const frames: Buffer[] = [];
  for (const step of [0, 150, 300, 450, 600, 800]) {
    await page.evaluate((n) => window.octofield.step(n - window.octofield.stats()!.steps), step);
    await page.waitForTimeout(500);
    frames.push(await page.locator('.stage').screenshot());
  }
  const strip = gridOf(frames, 3);
  keepScreenshot('cloud-strip', strip, true);
  expect(distinctColors(strip)).toBeGreaterThan(50);
});
