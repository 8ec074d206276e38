// The airplane through the canyon, its cameras, and models the user brings, in a real Chromium.
import { expect, test, type Page } from './guarded';
import { readFileSync } from 'node:fs';
import { cubeBeside, cubeGltf, expectMessage, keepScreenshot, open, setNumber, stillObject } from './helpers';

/** Drops a file onto the page as a user dragging it from their desktop does: a fixture's, or
 * the bytes given. */
async function drop(page: Page, file: string | Buffer, name: string): Promise<void> {
  const bytes = [...(typeof file === 'string' ? readFileSync(`tests/fixtures/${file}`) : file)];
  const transfer = await page.evaluateHandle(
    ({ bytes, name }) => {
      const t = new DataTransfer();
      t.items.add(new File([new Uint8Array(bytes)], name, { type: 'model/gltf-binary' }));
      return t;
    },
    { bytes, name },
  );
  await page.dispatchEvent('#app', 'drop', { dataTransfer: transfer });
}

test('the canyon preset loads and the airplane flies down the canyon', async ({ page }) => {
  await open(page);
  await page.getByLabel('Scene').selectOption({ label: 'Airplane through a canyon (Figure 5)' });
  await expect.poll(() => page.evaluate(() => window.octofield.scene()?.terrain.preset)).toBe('canyon');
  await expect(page.getByLabel('Camera').locator('option:checked')).toHaveText('Follow the airplane');
  expect((await page.evaluate(() => window.octofield.scene()))!.camera).toEqual({ kind: 'follow', object: 0 });
  const start = (await page.evaluate(() => window.octofield.view().objects))[0];
  expect(start.name).toBe('Airplane');
  await page.evaluate(() => window.octofield.step(600));
  const after = (await page.evaluate(() => window.octofield.view().objects))[0];
  // Ten seconds on, it is well down the canyon, and has touched nothing.
  expect(after.position[0] - start.position[0]).toBeGreaterThan(30);
  const stats = (await page.evaluate(() => window.octofield.stats()))!;
  expect(stats.objects).toBe(1);
  expect(stats.intersections).toBe(0);
  // The follow camera has caught up with it: a picture for the README.
  await page.waitForTimeout(2500);
  keepScreenshot('canyon', await page.screenshot(), true);
});

test('particles an object is put over are counted as inside it, and the stats say they were placed there, not gone in', async ({
  page,
}) => {
  await open(page);
  // A box 8 across over the middle of the cloud as it is emitted.
  const center = (await page.evaluate(() => window.octofield.stats()))!.center;
  const scene = (await page.evaluate(() => window.octofield.scene()))!;
  const box = stillObject('Box', { kind: 'builtin', model: 'box' }, center);
  await page.evaluate((s) => window.octofield.load(s), { ...scene, objects: [box] });
  await page.evaluate(() => window.octofield.step(1));
  const stats = (await page.evaluate(() => window.octofield.stats()))!;
  expect(stats.guard).toBe(true);
  expect(stats.inside_objects).toBeGreaterThan(0);
  await page.locator('.hud summary', { hasText: /^Statistics/ }).click();
  const row = page.getByRole('table', { name: 'Simulation statistics' }).getByRole('row', { name: /Penetrations/ });
  await expect(row).toContainText(`; ${stats.inside_objects} of them inside an object, placed there, not gone in`);
});

test('a dropped .glb becomes an obstacle the cloud flows around', async ({ page }) => {
  await open(page);
  await drop(page, 'box.glb', 'box.glb');
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects.length)).toBe(1);
  await expectMessage(page, /Added box\.glb: 12 triangles, as an obstacle/);
  const box = (await page.evaluate(() => window.octofield.view().objects))[0];
  expect(box.name).toBe('box.glb');
  // The cloud starts 30 units upwind of the box; step it past, watching that none goes inside.
  for (let i = 0; i < 10; i++) {
    await page.evaluate(() => window.octofield.step(100));
    const stats = (await page.evaluate(() => window.octofield.stats()))!;
    expect(stats.inside_objects).toBe(0);
    expect(stats.penetrations).toBe(0);
  }
  const past = await page.evaluate((x) => {
    const p = window.octofield.positions();
    let n = 0;
    for (let i = 0; i < p.length; i += 3) if (p[i] < x - 6) n++;
    return n / (p.length / 3);
  }, box.position[0]);
  expect(past).toBeGreaterThan(0.8);
});

test('an emitter added where a model stands starts above the model, not inside it', async ({ page }) => {
  await open(page);
  await drop(page, 'box.glb', 'box.glb');
  await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length)).toBe(1);
  // New items go where the camera looks, which is where the model went.
  await page.getByRole('button', { name: 'Add an emitter' }).click();
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.emitters.length)).toBe(2);
  const ball = (await page.evaluate(() => window.octofield.scene()!.emitters[1].shape))!;
  const { min, max } = (await page.evaluate(() => window.octofield.view().objects[0].bounds))!;
  if (ball.kind !== 'ball') throw new Error(`a new emitter is a ball, not ${ball.kind}`);
  const [x, y, z] = ball.center;
  // Over the model, as the user looked, and its whole ball above the model's top.
  expect(x).toBeGreaterThan(min[0]);
  expect(x).toBeLessThan(max[0]);
  expect(z).toBeGreaterThan(min[2]);
  expect(z).toBeLessThan(max[2]);
  expect(y - ball.radius).toBeGreaterThan(max[1]);
  await page.evaluate(() => window.octofield.step(1));
  const stats = (await page.evaluate(() => window.octofield.stats()))!;
  expect(stats.inside_objects).toBe(0);
  expect(stats.penetrations).toBe(0);
});

/** A .gltf of the cube [-1, 1]³ (12 triangles), its node scaled by `scale`, its buffer in a
 * data: address. */
test('a .gltf picked with its .bin comes in whole; picked alone it names the file it needs, and the .bin alone says what it is', async ({
  page,
}) => {
  await open(page);
  // The name as a modelling tool writes it beside the .gltf: in a folder, escaped.
  const { gltf, bin } = cubeBeside('data%20files/cube%20one.bin');
  const model = { name: 'cube.gltf', mimeType: 'model/gltf+json', buffer: gltf };
  const data = { name: 'cube one.bin', mimeType: 'application/octet-stream', buffer: bin };
  const picker = page.locator('input[type=file]');
  await picker.setInputFiles(data);
  await expectMessage(
    page,
    /^cube one\.bin: the data or textures of a \.gltf model, not models: pick or drop it together with the \.gltf\./,
  );
  await page.getByRole('alert').click();
  await picker.setInputFiles(model);
  await expectMessage(
    page,
    /^cube\.gltf could not be added: buffer 0 is in a separate file, 'data%20files\/cube%20one\.bin', that did not come with the model: pick or drop both files at once \(or export a \.glb\)/,
  );
  expect((await page.evaluate(() => window.octofield.scene()))!.objects).toHaveLength(0);
  await picker.setInputFiles([data, model]);
  // The cube's 12 triangles, and one object: the .bin is the model's part, not a model. The
  // refusal said before is taken back, not left above the news that it came in.
  await expectMessage(page, /^Added cube\.gltf: 12 triangles/);
  const objects = (await page.evaluate(() => window.octofield.scene()))!.objects;
  expect(objects.map((o) => o.name)).toEqual(['cube.gltf']);
});

test('a second model is set beside the first, not inside it', async ({ page }) => {
  await open(page);
  const box = { name: 'box.glb', mimeType: 'model/gltf-binary', buffer: readFileSync('tests/fixtures/box.glb') };
  await page.locator('input[type=file]').setInputFiles(box);
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects.length)).toBe(1);
  await page.locator('input[type=file]').setInputFiles({ ...box, name: 'box-2.glb' });
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects.length)).toBe(2);
  const [a, b] = (await page.evaluate(() => window.octofield.scene()))!.objects;
  // box.glb is a cube, scaled to 12 across about its middle: in plan the two squares of side 12
  // are apart, by the margin of 1 at least, along x.
  expect(b.position[0] - a.position[0]).toBeGreaterThanOrEqual(12 + 1 - 1e-3);
  expect(b.position[2]).toBeCloseTo(a.position[2], 3);
});

test('models added one after another stand on the terrain, apart and clear of the cloud, the first where the camera looks', async ({
  page,
}) => {
  await open(page);
  const box = readFileSync('tests/fixtures/box.glb');
  const models = 9;
  for (let k = 1; k <= models; k++) {
    const chooser = page.waitForEvent('filechooser');
    await page.getByText('Add a model… (or drop a file)').click();
    await (await chooser).setFiles({ name: `box-${k}.glb`, mimeType: 'model/gltf-binary', buffer: box });
    await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects.length)).toBe(k);
  }
  const scene = (await page.evaluate(() => window.octofield.scene()))!;
  const view = await page.evaluate(() => window.octofield.view());
  const squares = view.objects.map((o) => o.bounds!);
  const eps = 1e-3;
  // Within the terrain's square in plan (x and z), centred on the origin.
  const half = scene.terrain.size / 2;
  for (const b of squares) {
    for (const k of [0, 2]) {
      expect(b.min[k]).toBeGreaterThanOrEqual(-half - eps);
      expect(b.max[k]).toBeLessThanOrEqual(half + eps);
    }
  }
  // Apart in plan by the margin of 1, from one another and from the cloud's ball.
  const ball = scene.emitters[0].shape;
  if (ball.kind !== 'ball') throw new Error('the default cloud is a ball');
  const obstacles = [...squares, { min: ball.center.map((c) => c - ball.radius), max: ball.center.map((c) => c + ball.radius) }];
  const gap = (a: { min: number[]; max: number[] }, b: { min: number[]; max: number[] }) =>
    Math.max(...[0, 2].map((k) => Math.max(a.min[k] - b.max[k], b.min[k] - a.max[k])));
  squares.forEach((a, i) => {
    for (const b of obstacles.slice(i + 1)) expect(gap(a, b)).toBeGreaterThanOrEqual(1 - eps);
  });
  // The first on the ground under the point the camera orbits, in its middle.
  const [x, , z] = view.camera.target;
  expect((squares[0].min[0] + squares[0].max[0]) / 2).toBeCloseTo(x, 3);
  expect((squares[0].min[2] + squares[0].max[2]) / 2).toBeCloseTo(z, 3);
});

test("the gizmo's Resize makes a model smaller as well as larger", async ({ page }) => {
  await open(page);
  const chooser = page.waitForEvent('filechooser');
  await page.getByText('Add a model… (or drop a file)').click();
  await (await chooser).setFiles('tests/fixtures/box.glb');
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects.length)).toBe(1);
  const before = (await page.evaluate(() => window.octofield.scene()))!.objects[0].scale;
  const { bounds } = (await page.evaluate(() => window.octofield.view().objects[0]))!;
  const center = bounds!.min.map((m, k) => (m + bounds!.max[k]) / 2) as [number, number, number];
  // Picked by a click on it, then the gizmo set to Resize.
  const at = (await page.evaluate((c) => window.octofield.project(c), center))!;
  await page.mouse.click(at[0], at[1]);
  await expect(page.getByLabel('Selected', { exact: true }).locator('option:checked')).toHaveText('box.glb (object 1)');
  await page.getByLabel('Gizmo', { exact: true }).selectOption({ label: 'Resize' });
  // three.js's TransformControls draws its handles at a size that follows the camera's distance
  // (`factor`, for the view's 45° field): the upward one's grip spans 0 to 0.6 of it.
  const camera = (await page.evaluate(() => window.octofield.view().camera)).position;
  const factor = Math.hypot(...center.map((c, k) => c - camera[k])) * 1.9 * Math.tan((Math.PI * 45) / 360);
  const grip = [center[0], center[1] + (0.45 * factor) / 4, center[2]] as [number, number, number];
  const from = (await page.evaluate((g) => window.octofield.project(g), grip))!;
  // Half way down to the middle: half the height, so half the scale.
  const to = [(from[0] + at[0]) / 2, (from[1] + at[1]) / 2];
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(from[0] + ((to[0] - from[0]) * i) / 10, from[1] + ((to[1] - from[1]) * i) / 10);
  await page.mouse.up();
  // It stayed as it was: the largest of the three scales was kept, the two not dragged.
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects[0].scale).toBeLessThan(before * 0.75);
  const after = (await page.evaluate(() => window.octofield.scene()))!.objects[0].scale;
  expect(after).toBeGreaterThan(before * 0.25);
  // To three figures, as the panel shows it (it showed 26.296537).
  expect(Number(after.toPrecision(3))).toBe(after);
  // Rotate on a cloud's ball, which is not turned: said, where the gizmo went without a word.
  const count = (await page.evaluate(() => window.octofield.scene()))!.emitters[0].count;
  await page.getByLabel('Selected', { exact: true }).selectOption({ label: `Emitter 1 (${count} particles)` });
  await page.getByLabel('Gizmo', { exact: true }).selectOption({ label: 'Rotate' });
  await expect(page.getByRole('alert')).toContainText("A field's box and a cloud's ball are not turned");
  await page.getByLabel('Gizmo', { exact: true }).selectOption({ label: 'Move' });
  await expect(page.getByRole('alert')).toBeHidden();
});

test('a model with faces wound against the rest is made to face out, and says how many it turned', async ({ page }) => {
  await open(page);
  // Two of the cube's twelve triangles, on two of its sides, wound the other way.
  await page
    .locator('input[type=file]')
    .setInputFiles({ name: 'two-faces.gltf', mimeType: 'model/gltf+json', buffer: cubeGltf(1, [3, 8]) });
  await expectMessage(
    page,
    /^Added two-faces\.gltf: 12 triangles, as an obstacle\. 2 of its 12 faces pointed inward .*: they were turned to face out\./,
  );
  // A cube wound outward is added with nothing said of its faces.
  await page.locator('input[type=file]').setInputFiles({ name: 'outward.gltf', mimeType: 'model/gltf+json', buffer: cubeGltf(1) });
  await expect(page.getByRole('alert').getByText(/^Added outward\.gltf: 12 triangles, as an obstacle\.$/)).toBeVisible();
  // Three triangles of no area after its twelve: the file has 15, the field 12, and it says why.
  await page.locator('input[type=file]').setInputFiles({ name: 'flat.gltf', mimeType: 'model/gltf+json', buffer: cubeGltf(1, false, 3) });
  await expect(
    page
      .getByRole('alert')
      .getByText(
        /^Added flat\.gltf: 12 triangles, as an obstacle\. 3 triangles of no area \(corners in one line\) left out: they have no normal to push along\.$/,
      ),
  ).toBeVisible();
});

test('a model wound inside out is turned to face out, so that it keeps the cloud out instead of taking it in', async ({ page }) => {
  await open(page);
  await page.locator('input[type=file]').setInputFiles({ name: 'inside-out.gltf', mimeType: 'model/gltf+json', buffer: cubeGltf(1, true) });
  await expectMessage(
    page,
    /^Added inside-out\.gltf: 12 triangles, as an obstacle\. Its faces pointed inward .*: they were turned to face out\./,
  );
  // Where the page put it, in the cloud's way: particles come into its field, within its dead
  // space of its faces.
  const cube = (await page.evaluate(() => window.octofield.scene()))!.objects[0];
  const half = cube.scale;
  let nearest = Number.POSITIVE_INFINITY;
  for (let step = 0; step < 700; step += 50) {
    await page.evaluate(() => window.octofield.step(50));
    const p = await page.evaluate(() => [...window.octofield.positions()]);
    for (let i = 0; i < p.length; i += 3) {
      const outside = [0, 1, 2].map((a) => Math.max(Math.abs(p[i + a] - cube.position[a]) - half, 0));
      nearest = Math.min(nearest, Math.hypot(...outside));
    }
  }
  expect(nearest).toBeLessThan(cube.tree.dead_space);
  const stats = (await page.evaluate(() => window.octofield.stats()))!;
  expect(stats.inside_objects).toBe(0);
});

test('a model too small to scale to the scene is added at the largest scale, and the message says so', async ({ page }) => {
  await open(page);
  // Two millionths of a unit across: twelve units would take a scale of six million.
  await drop(page, cubeGltf(1e-6), 'cube-tiny.gltf');
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects.length)).toBe(1);
  await expectMessage(
    page,
    /^Added cube-tiny\.gltf: 12 triangles, as an obstacle\. It is 2\.0e-6 units across, too small to scale up to 12: it is shown at the largest scale, ×100,000, 0\.2 across\./,
  );
  expect(await page.evaluate(() => window.octofield.scene()!.objects[0].scale)).toBe(100_000);
  const { min, max } = (await page.evaluate(() => window.octofield.view().objects[0].bounds))!;
  expect(max[0] - min[0]).toBeCloseTo(0.2, 4);
  // Two thousandths of a millionth: at the same scale two ten-thousandths across, which the
  // message gives as it is (it said 1.0e-6 and 0.1 of any model under a millionth) and calls
  // too small to see.
  await drop(page, cubeGltf(1e-9), 'cube-tinier.gltf');
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects.length)).toBe(2);
  // The line of its own, below the first model's.
  await expect(
    page
      .getByRole('alert')
      .getByText(
        /^Added cube-tinier\.gltf: 12 triangles, as an obstacle\. It is 2\.0e-9 units across, too small to scale up to 12: it is shown at the largest scale, ×100,000, 2\.0e-4 across\. That is too small to see: export it in larger units to see it\./,
      ),
  ).toBeVisible();
  const tinier = (await page.evaluate(() => window.octofield.view().objects[1].bounds))!;
  expect((tinier.max[0] - tinier.min[0]) / 2e-4).toBeCloseTo(1, 2);
});

test('a confirmation that goes by itself leaves the messages beside it as they were, not to be read out again', async ({ page }) => {
  await open(page);
  // Picked one after the other: the second's confirmation beside the first's refusal.
  await page
    .locator('input[type=file]')
    .setInputFiles({ name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: readFileSync('tests/fixtures/broken.glb') });
  const alert = page.getByRole('alert');
  const failure = alert.locator('span', { hasText: 'broken.glb could not be added' });
  await expect(failure).toHaveCount(1);
  await page
    .locator('input[type=file]')
    .setInputFiles({ name: 'box.glb', mimeType: 'model/gltf-binary', buffer: readFileSync('tests/fixtures/box.glb') });
  await expect(alert.locator('span', { hasText: 'Added box.glb' })).toHaveCount(1);
  // The failure's line, marked, to be known again after the confirmation has gone.
  await failure.evaluate((line) => line.setAttribute('data-seen', ''));
  await expect(alert).not.toContainText('Added box.glb', { timeout: 12_000 });
  await expect(failure).toHaveAttribute('data-seen', '');
  // A live region that is not atomic reads out what is added to it, not all of it again.
  await expect(alert).toHaveAttribute('aria-atomic', 'false');
});

test('files picked together each say how they went, in one box, not each in place of the last', async ({ page }) => {
  await open(page);
  await page.locator('input[type=file]').setInputFiles([
    { name: 'box.glb', mimeType: 'model/gltf-binary', buffer: readFileSync('tests/fixtures/box.glb') },
    { name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: readFileSync('tests/fixtures/broken.glb') },
    { name: 'cube-tiny.gltf', mimeType: 'model/gltf+json', buffer: cubeGltf(1e-6) },
  ]);
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects.length)).toBe(2);
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('broken.glb could not be added');
  await expect(alert).toContainText('Added cube-tiny.gltf: 12 triangles');
  // The first's news stays beside the others' (a confirmation of one file goes, and the next
  // took its place): each of the three says how it went, after a confirmation's 6 s too.
  await expect(alert).toContainText('Added box.glb: 12 triangles');
  await page.waitForTimeout(7000);
  await expect(alert.locator('span')).toHaveCount(3);
  // In the box of an error, the model that came in reads as news, not as another error: marked
  // and coloured as the app's news is, the failure as an error.
  const look = (text: string) =>
    alert.locator('span', { hasText: text }).evaluate((line) => ({
      mark: getComputedStyle(line, '::before').content,
      color: getComputedStyle(line).color,
    }));
  const [added, refused] = [await look('Added cube-tiny.gltf'), await look('broken.glb could not be added')];
  expect(added.mark).toMatch(/^"✓/);
  expect(refused.mark).toMatch(/^"✕/);
  // style.css: news #123f7d, errors #7d1a12.
  expect(added.color).toBe('rgb(18, 63, 125)');
  expect(refused.color).toBe('rgb(125, 26, 18)');
  // Dismissed, all of it goes.
  await alert.click();
  await expect(alert).toBeHidden();
});

test('a broken file shows the message and keeps the scene', async ({ page }) => {
  await open(page);
  const scene = await page.evaluate(() => window.octofield.scene());
  await drop(page, 'broken.glb', 'broken.glb');
  await expectMessage(page, /broken\.glb could not be added: .*cut short/);
  await page.locator('input[type=file]').setInputFiles({ name: 'notes.txt', mimeType: 'text/plain', buffer: Buffer.from('hello') });
  await expectMessage(page, /notes\.txt could not be added: this is not a glTF 2\.0 file/);
  expect(await page.evaluate(() => window.octofield.scene())).toEqual(scene);
  const steps = (await page.evaluate(() => window.octofield.stats()))!.steps;
  await page.evaluate(() => window.octofield.step(5));
  expect((await page.evaluate(() => window.octofield.stats()))!.steps).toBe(steps + 5);
});

test("the course bar says how far the followed airplane has come, from its start (0 %) to the canyon's far end, and stays with a camera turned by hand", async ({
  page,
}) => {
  await open(page);
  await page.getByLabel('Scene').selectOption({ label: 'Three airplanes in the canyon' });
  await expect.poll(() => page.evaluate(() => window.octofield.scene()?.objects.length)).toBe(3);
  const course = page.getByRole('progressbar');
  await expect(page.locator('.timeline .course')).toContainText('0 %');
  const far = await page.evaluate(() => {
    const p = window.octofield.terrain().positions;
    let most = -Infinity;
    for (let i = 0; i < p.length; i += 3) most = Math.max(most, p[i]);
    return most;
  });
  const startX = (await page.evaluate(() => window.octofield.scene()!.objects[0].position))[0];
  await page.evaluate(() => window.octofield.step(300));
  const x = (await page.evaluate(() => window.octofield.view().objects))[0].position[0];
  const expected = (x - startX) / (far - startX);
  expect(expected).toBeGreaterThan(0.05);
  await expect.poll(async () => Number(await course.getAttribute('value'))).toBeCloseTo(expected, 2);
  // The camera turned by hand mid-flight keeps the bar, of the first airplane (it went).
  await page.getByLabel('Camera').selectOption({ label: 'Orbit (drag to turn)' });
  await page.evaluate(() => window.octofield.step(1));
  await expect(course).toBeVisible();
  const y = (await page.evaluate(() => window.octofield.view().objects))[0].position[0];
  await expect.poll(async () => Number(await course.getAttribute('value'))).toBeCloseTo((y - startX) / (far - startX), 2);
});

test('a flying airplane selected has the gizmo where it has flown to, and dragged from there it flies on from where it is dropped', async ({
  page,
}) => {
  await open(page);
  await page.getByLabel('Scene', { exact: true }).selectOption({ label: 'Airplane through a canyon (Figure 5)' });
  await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length)).toBe(1);
  await page.evaluate(() => window.octofield.pause());
  await page.evaluate(() => window.octofield.step(240));
  const start = (await page.evaluate(() => window.octofield.scene()))!.objects[0].position;
  const flown = (await page.evaluate(() => window.octofield.view().objects))[0].position;
  expect(Math.hypot(...flown.map((x, a) => x - start[a])), 'it has flown').toBeGreaterThan(10);
  await page.getByLabel('Selected', { exact: true }).selectOption({ label: 'Airplane (object 1)' });
  // The follow camera has caught up with it and holds still.
  let last = '';
  await expect
    .poll(async () => {
      const now = JSON.stringify((await page.evaluate(() => window.octofield.view())).camera);
      const still = now === last;
      last = now;
      return still;
    })
    .toBe(true);
  // The gizmo's middle handle is on the airplane as drawn (it stayed at the start, out of the
  // follow camera's view, and this drag turned the camera instead).
  const [x, y] = (await page.evaluate((p) => window.octofield.project(p), flown))!;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x, y - 30, { steps: 8 });
  await page.mouse.up();
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects[0].position).not.toEqual(start);
  const dropped = (await page.evaluate(() => window.octofield.scene()))!.objects[0].position;
  // Dropped near where it had flown, by the 30 px of the drag: far nearer there than its start.
  const away = (p: number[], q: number[]) => Math.hypot(...p.map((x, a) => x - q[a]));
  expect(away(dropped, flown), 'it starts where it was dropped, near where it had flown').toBeLessThan(away(start, flown) / 2);
  expect(dropped[1], 'the drag lifted it').toBeGreaterThan(flown[1]);
  const at = async () => (await page.evaluate(() => window.octofield.view().objects))[0].position;
  await expect.poll(async () => Math.hypot(...(await at()).map((x, a) => x - dropped[a]))).toBeLessThan(1e-4);
  await page.evaluate(() => window.octofield.step(60));
  expect((await at())[0] - dropped[0], 'it flies on down the canyon').toBeGreaterThan(2);
});

test('editing one airplane of the squadron leaves the others flying and their meshes drawn as they were', async ({ page }) => {
  await open(page);
  await page.getByLabel('Scene').selectOption({ label: 'Three airplanes in the canyon' });
  await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length)).toBe(3);
  await page.evaluate(() => window.octofield.step(120));
  const flown = await page.evaluate(() => window.octofield.view().objects);
  await page.getByLabel('Selected', { exact: true }).selectOption({ label: 'Airplane 3 (object 3)' });
  await setNumber(page, 'Scale', '1.2');
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects[2].scale)).toBeCloseTo(1.2);
  const now = await page.evaluate(() => window.octofield.view().objects);
  expect(now.map((o) => o.index)).toEqual([0, 1, 2]);
  // The two not edited are where they had flown to, with the same geometry; the third is new.
  expect(now.slice(0, 2)).toEqual(flown.slice(0, 2));
  expect(now[2].geometry).not.toBe(flown[2].geometry);
});

test('the camera keeps following its airplane when another is deleted, and stays put when its own is', async ({ page }) => {
  await open(page);
  await page.getByLabel('Scene').selectOption({ label: 'Three airplanes in the canyon' });
  await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length)).toBe(3);
  const camera = async () => (await page.evaluate(() => window.octofield.scene()))!.camera;
  // Follow the third: the preset follows the first; the menu follows the one selected.
  expect(await camera()).toEqual({ kind: 'follow', object: 0 });
  await page.getByLabel('Selected', { exact: true }).selectOption({ label: 'Airplane 3 (object 3)' });
  await page.getByLabel('Camera').selectOption({ label: 'Orbit (drag to turn)' });
  await page.getByLabel('Camera').selectOption({ label: 'Follow the airplane' });
  expect(await camera()).toEqual({ kind: 'follow', object: 2 });
  // Delete the first: the third is now object 1, and still the one followed.
  await page.getByLabel('Selected', { exact: true }).selectOption({ label: 'Airplane 1 (object 1)' });
  await page.getByRole('button', { name: 'Delete the selected item' }).click();
  await expect.poll(() => page.evaluate(() => window.octofield.scene()!.objects.map((o) => o.name))).toEqual(['Airplane 2', 'Airplane 3']);
  expect(await camera()).toEqual({ kind: 'follow', object: 1 });
  // Delete the one followed: the camera stays where it was, to be turned from there.
  const at = await page.evaluate(() => window.octofield.project([0, 0, 0]));
  await page.getByLabel('Selected', { exact: true }).selectOption({ label: 'Airplane 3 (object 2)' });
  await page.getByRole('button', { name: 'Delete the selected item' }).click();
  await expect.poll(async () => (await camera()).kind).toBe('orbit');
  // Nothing is selected now: the button that would delete nothing cannot be pressed.
  await expect(page.getByLabel('Selected', { exact: true }).locator('option:checked')).toHaveText('(nothing selected)');
  await expect(page.getByRole('button', { name: 'Delete the selected item' })).toBeDisabled();
  await expect(page.getByLabel('Camera').locator('option:checked')).toHaveText('Orbit (drag to turn)');
  const still = await page.evaluate(() => window.octofield.project([0, 0, 0]));
  expect(Math.hypot(still![0] - at![0], still![1] - at![1])).toBeLessThan(1);
});

test('the flight cameras: follow, overhead as in Figure 5, and Reset puts the camera back', async ({ page }) => {
  await open(page);
  await page.getByLabel('Scene', { exact: true }).selectOption({ label: 'Airplane through a canyon (Figure 5)' });
  await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length)).toBe(1);
  await page.evaluate(() => window.octofield.pause());
  await page.evaluate(() => window.octofield.step(300));
  const canvas = (await page.locator('.viewport canvas').boundingBox())!;
  const airplane = async () => (await page.evaluate(() => window.octofield.view().objects))[0].position;
  const onScreen = async () => {
    const p = await page.evaluate((at) => window.octofield.project(at), await airplane());
    return p !== null && p[0] > canvas.x && p[0] < canvas.x + canvas.width && p[1] > canvas.y && p[1] < canvas.y + canvas.height;
  };
  // Following, the camera is behind the airplane, which is in the picture.
  await expect.poll(onScreen).toBe(true);

  // Overhead: straight above it, looking down.
  await page.getByLabel('Camera').selectOption({ label: 'Overhead (Figure 5)' });
  await expect
    .poll(async () => {
      const [{ camera }, at] = [await page.evaluate(() => window.octofield.view()), await airplane()];
      return Math.hypot(camera.position[0] - at[0], camera.position[2] - at[2]) < 2 && camera.position[1] - at[1] > 40;
    })
    .toBe(true);
  keepScreenshot('canyon-overhead', await page.screenshot(), true);

  // Orbiting by hand, the user turns and pans the airplane out of the picture...
  await page.getByLabel('Camera').selectOption({ label: 'Orbit (drag to turn)' });
  await page.mouse.move(canvas.x + canvas.width / 2, canvas.y + canvas.height / 2);
  await page.mouse.down();
  await page.mouse.move(canvas.x + canvas.width / 2 + 150, canvas.y + canvas.height / 2, { steps: 8 });
  await page.mouse.up();
  // Shift and the arrow keys pan, a step a press; the right button drags the view further (25
  // presses took 20 s of frames of a software renderer).
  await page.locator('.viewport canvas').focus();
  const target = async () => (await page.evaluate(() => window.octofield.view())).camera.target;
  const before = await target();
  for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowLeft');
  await expect.poll(async () => Math.hypot(...(await target()).map((x, a) => x - before[a]))).toBeGreaterThan(1);
  await page.mouse.move(canvas.x + 40, canvas.y + canvas.height / 2);
  await page.mouse.down({ button: 'right' });
  await page.mouse.move(canvas.x + canvas.width - 40, canvas.y + canvas.height / 2, { steps: 4 });
  await page.mouse.up({ button: 'right' });
  await expect.poll(onScreen).toBe(false);
  // ...and Reset starts the flight again, with the camera over the whole canyon.
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(async () => (await page.evaluate(() => window.octofield.stats()))!.steps).toBe(0);
  await expect.poll(onScreen).toBe(true);
});

test('the keyboard orbits and zooms the camera', async ({ page }) => {
  await open(page);
  const camera = () => page.evaluate(() => window.octofield.view().camera);
  const distance = (c: { position: number[]; target: number[] }) => Math.hypot(...c.position.map((p, i) => p - c.target[i]));
  const start = await camera();
  await page.locator('.viewport canvas').focus();
  await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => (await camera()).position[0]).not.toBeCloseTo(start.position[0], 0);
  expect(distance(await camera())).toBeCloseTo(distance(start), 0);
  const before = distance(await camera());
  await page.keyboard.press('+');
  await expect.poll(async () => distance(await camera())).toBeLessThan(before * 0.95);
  await page.keyboard.press('-');
  await page.keyboard.press('-');
  await expect.poll(async () => distance(await camera())).toBeGreaterThan(before * 1.05);
});

test('a model and an emitter are placed and turned by keyboard alone, exactly, undone by Ctrl+Z, and a place out of range is refused', async ({
  page,
}) => {
  await open(page);
  await page.locator('input[type=file]').setInputFiles('tests/fixtures/box.glb');
  await expectMessage(page, /Added box\.glb/);
  const menu = page.getByLabel('Selected', { exact: true });
  await menu.focus();
  // The menu's items: the scene's two fields, its emitter, then the model.
  for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowDown');
  await expect(menu).toHaveValue('box.glb (object 1)');
  const type = async (label: string, value: string) => {
    const field = page.getByRole('textbox', { name: label }).or(page.getByRole('spinbutton', { name: label }));
    await field.focus();
    await page.keyboard.press('ControlOrMeta+A');
    await page.keyboard.type(value);
    await page.keyboard.press('Enter');
  };
  const before = (await page.evaluate(() => window.octofield.scene()))!.objects[0];
  await type('Position x', '-20');
  await expect
    .poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects[0].position)
    .toEqual([-20, before.position[1], before.position[2]]);
  // From field to field by Tab, typing on at once, while each edit is still being built: each
  // keeps the keyboard and what is typed in it.
  await type('Position up', '31.5');
  await page.keyboard.press('Tab');
  await page.keyboard.press('ControlOrMeta+A');
  await page.keyboard.type('7');
  await page.keyboard.press('Tab');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects[0].position).toEqual([-20, 31.5, 7]);
  // Once built, the keyboard is still where Tab took it.
  await page.waitForTimeout(1500);
  await expect(page.getByRole('checkbox', { name: 'Moving' })).toBeFocused();
  // A quarter turn about up, counter-clockwise seen from above: (0, sin 45°, 0, cos 45°).
  await type('Heading (degrees)', '90');
  await expect
    .poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects[0].rotation.map((c) => Number(c.toFixed(4))))
    .toEqual([0, Math.SQRT1_2, 0, Math.SQRT1_2].map((c) => Number(c.toFixed(4))));
  // The view draws the model where the numbers put it.
  await expect
    .poll(async () => (await page.evaluate(() => window.octofield.view().objects[0].position)).map((c) => Math.round(c)))
    .toEqual([-20, 32, 7]);
  // Undone from the field, the heading goes back, then the place.
  await page.keyboard.press('Escape');
  await page.keyboard.press('ControlOrMeta+Z');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.objects[0].rotation).toEqual(before.rotation);
  // Out of the scene's range: refused, and the field shows the place it keeps.
  await type('Position x', '1e9');
  await expectMessage(page, /objects\[0\]\.position.*100000/);
  await expect(page.getByRole('textbox', { name: 'Position x' })).toHaveValue('-20');
  // The emitter: its ball's centre.
  await menu.focus();
  await page.keyboard.press('ArrowUp');
  await expect(menu).toHaveValue(/^Emitter 1/);
  await type('Position up', '40');
  await expect
    .poll(async () => {
      const shape = (await page.evaluate(() => window.octofield.scene()))!.emitters[0].shape;
      return shape.kind === 'ball' ? shape.center[1] : null;
    })
    .toBe(40);
  // Deleted by Enter, the item goes, and the keyboard goes to the menu of what to select.
  await page.getByRole('button', { name: 'Delete the selected item' }).focus();
  await page.keyboard.press('Enter');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.emitters.length).toBe(0);
  await page.waitForTimeout(1500);
  await expect(menu).toBeFocused();
});
