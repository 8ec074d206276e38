// The inspector, driven as a person does (the toolbar's Inspect, a click in the 3D view, the
// card's controls, the plots' Download CSV), its drawing checked against the engine's answer
// for the point clicked, asked for separately through window.octofield.inspect.
import { expect, test, type Page } from './guarded';
import { readFileSync } from 'node:fs';
import { keepScreenshot, open, setNumber } from './helpers';

type V3 = [number, number, number];

const inspectButton = (page: Page) => page.getByRole('banner').getByRole('button', { name: 'Inspect', exact: true });
const card = (page: Page) => page.getByRole('region', { name: 'Inspector' });
const report = (page: Page) => page.evaluate(() => window.octofield.inspector());

/** The card's way of writing a number (inspect-card.ts). */
const num = (x: number) => (Math.abs(x) >= 100 ? x.toFixed(0) : Math.abs(x) >= 10 ? x.toFixed(1) : x.toFixed(2));

async function shoot(page: Page, name: string, readme = false): Promise<void> {
  await page.waitForTimeout(400);
  keepScreenshot(name, await page.screenshot(), readme);
}

/** Clicks the 3D view where a world point appears, as a mouse does. */
async function clickAt(page: Page, point: V3): Promise<void> {
  const at = await page.evaluate((p) => window.octofield.project(p), point);
  expect(at, 'the point is in front of the camera').not.toBeNull();
  await page.mouse.click(at![0], at![1]);
}

test('clicking the terrain shows the leaf that holds the point clicked, with its numbers', async ({ page }) => {
  await open(page);
  // The terrain's vertex nearest the point the camera looks at: in the middle of the picture.
  const vertex = await page.evaluate(() => {
    const t = window.octofield.terrain().positions;
    const [tx, , tz] = window.octofield.view().camera.target;
    let best = 0;
    for (let i = 0; i < t.length; i += 3) {
      if (Math.hypot(t[i] - tx, t[i + 2] - tz) < Math.hypot(t[best] - tx, t[best + 2] - tz)) best = i;
    }
    return [t[best], t[best + 1], t[best + 2]] as [number, number, number];
  });
  await inspectButton(page).click();
  await expect(inspectButton(page)).toHaveAttribute('aria-pressed', 'true');
  await clickAt(page, vertex);
  await expect.poll(async () => (await report(page))?.kind).toBe('point');
  const drawn = (await report(page))!;
  // The point inspected is where the click met the terrain: at the vertex, to a pixel's width.
  expect(Math.hypot(...drawn.at.map((x, a) => x - vertex[a]))).toBeLessThan(0.6);
  const expected = await page.evaluate((p) => window.octofield.inspect(p), drawn.at);
  expect(expected.trees.map((t) => t.name)).toEqual(['Terrain']);
  const t = expected.trees[0];
  // The box drawn is the leaf's (the terrain is not moved), and it holds the point.
  expect(drawn.leaves).toHaveLength(1);
  for (let a = 0; a < 3; a++) {
    expect(drawn.leaves[0].min[a]).toBeCloseTo(t.leaf.min[a], 4);
    expect(drawn.leaves[0].max[a]).toBeCloseTo(t.leaf.min[a] + t.leaf.size, 4);
    expect(drawn.at[a]).toBeGreaterThanOrEqual(drawn.leaves[0].min[a] - 1e-4);
    expect(drawn.at[a]).toBeLessThanOrEqual(drawn.leaves[0].max[a] + 1e-4);
  }
  expect(drawn.leaves[0].depth).toBe(t.leaf.depth);
  // Its numbers, on the card: depth, pieces against N, surface or empty, magnitude, the sum.
  const text = (await card(page).textContent())!.replace(/\s+/g, ' ');
  expect(text).toContain(`Leaf at depth ${t.leaf.depth}`);
  expect(text).toContain(
    `${t.leaf.count} ${t.leaf.count === 1 ? 'piece' : 'pieces'} against N = ${t.max_per_leaf}, ${t.leaf.surface ? 'surface' : 'empty'}`,
  );
  expect(text).toContain(`magnitude ${num(t.magnitude)}`);
  const resultant = card(page).getByRole('row', { name: /Resultant/ });
  await expect(resultant).toContainText(num(Math.hypot(...expected.resultant)));
  // Every force as an arrow to one scale: the terrain's leaf, gravity, wind and their sum.
  expect(drawn.arrows.map((a) => a.what)).toEqual(["Terrain's leaf", 'gravity', 'wind', 'resultant']);
  const perUnit = drawn.arrows[3].length / Math.hypot(...expected.resultant);
  for (const arrow of drawn.arrows) expect(arrow.length).toBeCloseTo(Math.hypot(...arrow.acceleration) * perUnit, 3);
  expect(drawn.path).toBe(expected.path.length);

  // The build level by level around it: the scrubber's depth 1 is the root, its count all.
  const scrubber = card(page).getByRole('slider', { name: /level by level/ });
  await scrubber.focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await report(page))?.level?.depth).toBe(1);
  // A screen reader hears the words beside it, not the bare number.
  await expect(scrubber).toHaveAttribute('aria-valuetext', /^depth 1 of \d+: the cells around the point, with their pieces against N$/);
  expect((await report(page))!.level!.labels).toEqual([`${t.levels[0][0].count}/${t.max_per_leaf} split`]);
  for (let d = 1; d < t.leaf.depth; d++) await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await report(page))?.level?.depth).toBe(t.leaf.depth);
  expect((await report(page))!.level!.cells).toBe(t.levels[t.leaf.depth - 1].length);
  await page.keyboard.press('Home');
  await expect.poll(async () => (await report(page))?.level).toBeNull();

  await card(page).getByRole('button', { name: 'Go closer' }).click();
  await shoot(page, 'inspector', true);
  // Escape clears it all.
  await page.keyboard.press('Escape');
  await expect(card(page)).toBeHidden();
  expect(await report(page)).toBeNull();
  await expect(inspectButton(page)).toHaveAttribute('aria-pressed', 'false');
});

test("clicking the air in an empty leaf highlights exactly its parent's triangles", async ({ page }) => {
  await open(page);
  const { target } = await page.evaluate(() => window.octofield.view().camera);
  await inspectButton(page).click();
  // High over the point the camera looks at: air, far from the surface.
  await clickAt(page, [target[0], target[1] + 25, target[2]]);
  await expect.poll(async () => (await report(page))?.kind).toBe('point');
  const drawn = (await report(page))!;
  expect(drawn.leaves[0].surface).toBe(false);
  const expected = await page.evaluate((p) => window.octofield.inspect(p), drawn.at);
  const t = expected.trees[0];
  expect(t.leaf.surface).toBe(false);
  // The parent is outlined where the answer says.
  expect(drawn.parents).toHaveLength(1);
  for (let a = 0; a < 3; a++) expect(drawn.parents[0].min[a]).toBeCloseTo(t.parent!.min[a], 4);
  // The triangles drawn, found among the terrain's own by their corners: exactly the parent's
  // pieces, as many as its count (those the tree split it for, N being exceeded).
  const terrain = await page.evaluate(() => {
    const t = window.octofield.terrain();
    return { positions: Array.from(t.positions), indices: Array.from(t.indices) };
  });
  const key = (c: number[]) => c.map((x) => x.toFixed(3)).join(',');
  const byCorners = new Map<string, number>();
  for (let i = 0; i < terrain.indices.length / 3; i++) {
    const corners = [0, 1, 2].flatMap((k) => terrain.positions.slice(3 * terrain.indices[3 * i + k], 3 * terrain.indices[3 * i + k] + 3));
    byCorners.set(key(corners), i);
  }
  const corners = drawn.highlighted[0].corners;
  const highlighted = new Set<number>();
  for (let i = 0; i < corners.length; i += 9) {
    const found = byCorners.get(key(corners.slice(i, i + 9)));
    expect(found, `highlighted triangle ${i / 9} is one of the terrain's`).toBeDefined();
    highlighted.add(found!);
  }
  expect([...highlighted].sort((a, b) => a - b)).toEqual(t.averaged_from);
  expect(highlighted.size).toBe(t.parent!.count);
  expect(highlighted.size).toBeGreaterThan(t.max_per_leaf);
  // Each lies in the parent's box (its corners' box meets it).
  const [lo, hi] = [drawn.parents[0].min, drawn.parents[0].max];
  for (let i = 0; i < corners.length; i += 9) {
    for (let a = 0; a < 3; a++) {
      const c = [corners[i + a], corners[i + 3 + a], corners[i + 6 + a]];
      expect(Math.max(...c)).toBeGreaterThanOrEqual(lo[a] - 1e-3);
      expect(Math.min(...c)).toBeLessThanOrEqual(hi[a] + 1e-3);
    }
  }
  await expect(card(page)).toContainText(`It is empty: its direction is its parent's (depth ${t.parent!.depth}`);
  await shoot(page, 'inspector-empty-leaf');
});

test("an airplane selected in the canyon shows its hit test, and a force from deeper leaves as it nears the canyon's surface", async ({
  page,
}) => {
  await open(page);
  await page.getByLabel('Scene').selectOption({ label: 'Airplane through a canyon (Figure 5)' });
  await expect.poll(() => page.evaluate(() => window.octofield.scene()?.terrain.preset)).toBe('canyon');
  await page.evaluate(() => window.octofield.step(60));
  await page.waitForTimeout(1500);
  const plane = (await page.evaluate(() => window.octofield.view().objects))[0];
  const middle = plane.bounds.min.map((x, a) => (x + plane.bounds.max[a]) / 2) as V3;
  await inspectButton(page).click();
  await clickAt(page, middle);
  await expect.poll(async () => (await report(page))?.kind).toBe('object');
  const first = (await report(page))!;
  expect(first.hits.map((h) => h.name)).toEqual(['Terrain']);
  expect(first.hits[0].samples).toBeGreaterThan(0);
  // It flies on, asked about again as it goes; nearing a wall its samples reach deeper, smaller
  // leaves, and the hit test pushes it.
  await page.getByRole('banner').getByRole('button', { name: 'Play' }).click();
  await expect
    .poll(
      async () => {
        const r = await report(page);
        const hit = r?.arrows.find((a) => a.what === "Terrain's hit test");
        return hit && r!.hits[0].depth > first.hits[0].depth ? Math.hypot(...hit.acceleration) : 0;
      },
      { timeout: 60_000 },
    )
    .toBeGreaterThan(0);
  expect((await report(page))!.at[0]).toBeGreaterThan(first.at[0]);
  await page.getByRole('banner').getByRole('button', { name: 'Pause' }).click();
  await expect(card(page).locator('.hit')).toContainText(
    /samples in its volume, in \d+ leaves?; the deepest hit at depth \d+ sets the magnitude \(outlined\): force [1-9]/,
  );
  await shoot(page, 'inspector-airplane');
  // Memory, for every object: the terrain and the airplane.
  await page.locator('.memory summary').click();
  await expect(page.locator('.memory-table tbody th')).toHaveText(['Terrain', 'Airplane']);
  const memory = await page.evaluate(() => window.octofield.memory());
  // At least a slot of four bytes per leaf; the canyon's terrain keeps some hundreds of KiB
  // (no piece lists: its heightfield answers the guard), shown in whole KiB.
  const leaves = await page.evaluate(() => window.octofield.stats()!.terrain_leaves);
  expect(memory[0].tree_bytes).toBeGreaterThan(Math.max(4 * leaves, 100 * 1024));
  expect(memory[0].tree_bytes).toBeLessThan(2 ** 20);
  const terrain = page.locator('.memory-table tbody tr').first();
  await expect(terrain).toContainText(`${Math.round(memory[0].tree_bytes / 1024)} KiB`);
  await expect(terrain).toContainText(`${Math.round(memory[0].dense_finest_bytes / memory[0].tree_bytes)}× the tree`);
});

test('the plots keep one row a step measured, and their CSV holds what stats() said', async ({ page }) => {
  // 300 steps, each drawn: a small window, so that a software renderer draws them quickly.
  await page.setViewportSize({ width: 800, height: 500 });
  await open(page);
  await page.getByText('Plots over time').click();
  await expect(page.locator('.plots canvas')).toHaveCount(4);
  // Before the first step, the card says what will fill its charts, and has no CSV to give.
  await expect(page.locator('.plots')).toContainText('Nothing measured yet: the charts fill as the scene runs (Play).');
  await expect(page.getByRole('button', { name: 'Download CSV' })).toBeDisabled();
  const said = await page.evaluate(async () => {
    const out: { steps: number; min: number | null }[] = [];
    for (let i = 0; i < 300; i++) {
      await window.octofield.step(1);
      const s = window.octofield.stats()!;
      out.push({ steps: s.steps, min: s.min_clearance });
    }
    return out;
  });
  await expect(page.locator('.plots')).toContainText('300 steps measured');
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Download CSV' }).click();
  const csv = readFileSync(await (await download).path(), 'utf8')
    .trim()
    .split('\n');
  expect(csv[0]).toBe('step,time_s,min_clearance,mean_clearance,penetrations,crossings_prevented,particles,step_ms');
  const rows = csv.slice(1).map((line) => line.split(','));
  expect(rows).toHaveLength(300);
  rows.forEach((row, i) => {
    expect(Number(row[0])).toBe(said[i].steps);
    expect(row[2] === '' ? null : Number(row[2])).toBe(said[i].min);
    // The time as a person writes it, to a microsecond: step 10 at 1/60 s (an f32's) is
    // 0.166667, not 0.16666667999999998.
    expect(row[1]).toMatch(/^\d+(\.\d{1,6})?$/);
    expect(Math.abs(Number(row[1]) - said[i].steps / 60)).toBeLessThan(2e-6);
  });
});

test('clicking a particle inspects the point where it is', async ({ page }) => {
  await open(page);
  // Fewer particles, so that they stand apart on screen.
  await setNumber(page, 'Particles', '100');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.stats()))!.particles).toBeLessThanOrEqual(100);
  await inspectButton(page).click();
  // Where each particle is drawn, from the positions and the camera the page has (not from the
  // inspector's picking); the click goes 2 pixels over the highest drawn one, in the open.
  const drawnAt = await page.evaluate(() => {
    const p = window.octofield.positions();
    const at: { point: [number, number, number]; screen: [number, number] }[] = [];
    for (let i = 0; i < p.length; i += 3) {
      const point: [number, number, number] = [p[i], p[i + 1], p[i + 2]];
      const screen = window.octofield.project(point);
      if (screen) at.push({ point, screen });
    }
    return at;
  });
  const top = drawnAt.reduce((a, b) => (b.screen[1] < a.screen[1] ? b : a));
  const click: [number, number] = [top.screen[0], top.screen[1] - 2];
  // The rule: the particle drawn nearest to the click.
  const away = (a: (typeof drawnAt)[number]) => Math.hypot(a.screen[0] - click[0], a.screen[1] - click[1]);
  const expected = drawnAt.reduce((a, b) => (away(b) < away(a) ? b : a));
  await page.mouse.click(click[0], click[1]);
  await expect.poll(async () => (await report(page))?.kind).toBe('point');
  const drawn = (await report(page))!;
  for (let a = 0; a < 3; a++) expect(drawn.at[a]).toBeCloseTo(expected.point[a], 4);
});

test('on a desktop the card keeps clear of a point clicked under it, above or below the middle', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await open(page);
  await inspectButton(page).click();
  const canvas = (await page.locator('canvas').first().boundingBox())!;
  const covers = async (x: number, y: number) => {
    const b = (await card(page).boundingBox())!;
    return x >= b.x && x <= b.x + b.width && y >= b.y && y <= b.y + b.height;
  };
  // Inspecting, the card stands at the top right, its words a few lines tall. Points below it,
  // in its column, which the card with its answer would cover (it grows to 560 px): high and
  // low, and just above the middle.
  const opened = (await card(page).boundingBox())!;
  expect(opened.y + opened.height).toBeLessThan(canvas.y + 290);
  for (const [x, y] of [
    [canvas.x + canvas.width - 60, canvas.y + 300],
    [canvas.x + canvas.width - 200, canvas.y + canvas.height - 80],
    [canvas.x + canvas.width - 120, canvas.y + canvas.height * 0.45],
  ]) {
    await page.mouse.click(x, y);
    await expect(card(page)).toBeVisible();
    await expect.poll(async () => (await report(page))?.kind).toBe('point');
    await expect.poll(() => covers(x, y), `the card covers the point clicked at ${x}, ${y}`).toBe(false);
    await card(page).getByRole('button', { name: 'Close the inspector' }).click();
    await expect(card(page)).toBeHidden();
    if ((await inspectButton(page).getAttribute('aria-pressed')) !== 'true') await inspectButton(page).click();
  }
  // Statistics, beside it at the left, can still be opened.
  await page.getByText(/^Statistics/).click();
  await expect(page.locator('details.stats-panel, details:has(> summary:text-matches("^Statistics"))').first()).toHaveAttribute('open', '');
});

test('Inspect pressed by keyboard takes the keyboard to the point to type, and Escape brings it back', async ({ page }) => {
  await open(page);
  await inspectButton(page).focus();
  await page.keyboard.press('Enter');
  const x = card(page).getByRole('spinbutton', { name: 'x', exact: true });
  await expect(x).toBeFocused();
  await page.keyboard.press('ControlOrMeta+A');
  await page.keyboard.type('0');
  await page.keyboard.press('Tab');
  await page.keyboard.press('ControlOrMeta+A');
  await page.keyboard.type('30');
  await page.keyboard.press('Enter');
  await expect.poll(async () => (await report(page))?.at[1]).toBeCloseTo(30, 3);
  await page.keyboard.press('Escape');
  await expect(card(page)).toBeHidden();
  await expect(inspectButton(page)).toBeFocused();
  // Clicked with the mouse, it keeps the focus: the next click goes to the view.
  await inspectButton(page).click();
  await expect(card(page)).toBeVisible();
  await expect(inspectButton(page)).toBeFocused();
});
