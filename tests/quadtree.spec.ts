// The teaching view: the paper's Figures 1-3 live, driven as a teacher would.
import { expect, test, type Page } from './guarded';
import { readFileSync } from 'node:fs';
import { focusRings, keepScreenshot, watchErrors } from './helpers';

async function openFigure(page: Page, hash = ''): Promise<void> {
  await page.goto(`quadtree.html${hash}`);
  await page.waitForFunction(() => window.octofieldFigure !== undefined);
  await page.evaluate(() => window.octofieldFigure.ready);
}

const leaves = (page: Page) => page.evaluate(() => window.octofieldFigure.leaves());
const cells = (page: Page) =>
  page
    .locator('rect.leaf')
    .evaluateAll((rects) => rects.map((r) => `${r.getAttribute('x')},${r.getAttribute('y')},${r.getAttribute('width')}`).sort());

test('Figure 1 is a 6-object quadtree of depth 4, drawn without errors', async ({ page }) => {
  const errors = watchErrors(page);
  await openFigure(page);
  expect(await page.evaluate(() => window.octofieldFigure.depth())).toBe(4);
  await expect(page.getByLabel('N (most segments per leaf)')).toHaveValue('6');
  await expect(page.locator('rect.leaf')).toHaveCount(await leaves(page));
  expect(errors).toEqual([]);
});

test('dragging a vertex changes the subdivision', async ({ page }) => {
  await openFigure(page);
  const before = await cells(page);
  const vertex = page.locator('[data-vertex="16"]');
  const box = (await vertex.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  // Up and out: the shape grows taller than it is wide, so its surrounding square, and every
  // cell in it, changes while the drag goes on.
  await page.mouse.move(box.x - 60, box.y - 90, { steps: 8 });
  await page.mouse.up();
  expect(await cells(page)).not.toEqual(before);
  // Vertex 16 sat at the top of the blob, y = 4.2; it is now where it was dropped.
  const vertices = await page.evaluate(() => window.octofieldFigure.state().vertices);
  expect(vertices.length).toBe(128);
  expect(vertices[33]).toBeGreaterThan(5);
});

test("on a phone the page's words say tap, not click, and a tap on an empty leaf outlines its parent", async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await openFigure(page);
  const hint = page.locator('.hint');
  await expect(hint).toHaveText('Drag a vertex to move it; tap a segment to add one; tap a vertex twice to remove it.');
  await page.getByLabel('Draw a shape freehand').tap();
  await expect(hint).toContainText('Drag a finger across the figure');
  await page.getByLabel('Move and add vertices').tap();
  await page.getByRole('button', { name: 'Figure 3', exact: true }).tap();
  await expect(page.locator('#explain')).toContainText('Tap an empty leaf to see where its direction comes from.');
  await expect(page.locator('#explain')).not.toContainText(/point at|tab to/i);
  const leaf = page.locator('rect.leaf.empty').nth(2);
  await leaf.scrollIntoViewIfNeeded();
  const box = (await leaf.boundingBox())!;
  await page.touchscreen.tap(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.locator('rect.parent-outline')).toHaveCount(1);
  await context.close();
});

test('on a phone a finger beside a vertex, not on its few pixels, drags it', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await openFigure(page);
  const vertex = (await page.locator('[data-vertex="16"]').boundingBox())!;
  expect(vertex.width, 'the vertex is drawn smaller than a fingertip').toBeLessThan(12);
  // Vertex 16 is the top of the blob: the finger lands 14 px above its centre, off the shape.
  const [x, y] = [vertex.x + vertex.width / 2, vertex.y + vertex.height / 2 - 14];
  const cdp = await context.newCDPSession(page);
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', dy: number) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y: y - dy, id: 0 }] });
  const before = await page.evaluate(() => window.octofieldFigure.state().vertices);
  await touch('touchStart', 0);
  for (let k = 1; k <= 8; k++) await touch('touchMove', 10 * k);
  await touch('touchEnd', 80);
  const after = await page.evaluate(() => window.octofieldFigure.state().vertices);
  expect(after.length, 'no vertex was added').toBe(before.length);
  expect(after[33], 'vertex 16 went up with the finger').toBeGreaterThan(before[33] + 0.5);
  await context.close();
});

test('double-clicking a vertex removes it, as the hint says, and so does a double tap on a phone', async ({ page, browser }) => {
  await openFigure(page);
  await expect(page.getByText(/double-click a vertex/)).toBeVisible();
  const count = async (p: Page) => (await p.evaluate(() => window.octofieldFigure.state().vertices)).length / 2;
  expect(await count(page)).toBe(64);
  const at = async (p: Page) => {
    const box = (await p.locator('[data-vertex="16"]').boundingBox())!;
    return [box.x + box.width / 2, box.y + box.height / 2] as const;
  };
  const [x, y] = await at(page);
  await page.mouse.dblclick(x, y);
  await expect.poll(() => count(page)).toBe(63);
  // Two presses far apart in time are two drags, not a double click.
  const [x2, y2] = await at(page);
  await page.mouse.click(x2, y2);
  await page.waitForTimeout(800);
  await page.mouse.click(x2, y2);
  await page.waitForTimeout(300);
  expect(await count(page)).toBe(63);

  const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const tapping = await phone.newPage();
  await openFigure(tapping);
  const [tx, ty] = await at(tapping);
  await tapping.touchscreen.tap(tx, ty);
  await tapping.touchscreen.tap(tx, ty);
  await expect.poll(() => count(tapping)).toBe(63);
  await phone.close();
});

test("on a phone every one of the page's controls is a target of 24 px or more, and every button 36 px tall", async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await openFigure(page);
  const small = await page.locator('aside input:visible, aside button:visible, aside select:visible').evaluateAll((controls) =>
    controls
      .map((c) => ({
        name: c.getAttribute('aria-label') ?? c.closest('label')?.textContent?.trim() ?? c.textContent?.trim(),
        box: c.getBoundingClientRect(),
      }))
      .filter(({ box }) => Math.min(box.width, box.height) < 24)
      .map(({ name, box }) => `${name}: ${box.width.toFixed(0)} x ${box.height.toFixed(0)}`),
  );
  expect(small).toEqual([]);
  // As tall as the app's toolbar buttons on a phone.
  const heights = await page.locator('aside button:visible').evaluateAll((buttons) => buttons.map((b) => b.getBoundingClientRect().height));
  expect(heights.length).toBeGreaterThan(5);
  expect(Math.min(...heights)).toBeGreaterThanOrEqual(36);
  await context.close();
});

test("Figure 2's arrows lie wholly in the figure, and its text says which are drawn at their least length", async ({ page }) => {
  await openFigure(page);
  await page.getByRole('button', { name: 'Figure 2' }).click();
  await expect(page.locator('g.arrow')).toHaveCount(await leaves(page));
  const svg = (await page.locator('#figure svg').boundingBox())!;
  const outside = await page
    .locator('g.arrow')
    .evaluateAll(
      (arrows, s) =>
        arrows
          .map((a) => a.getBoundingClientRect())
          .filter((r) => r.left < s.x - 0.5 || r.top < s.y - 0.5 || r.right > s.x + s.width + 0.5 || r.bottom > s.y + s.height + 0.5)
          .length,
      svg,
    );
  expect(outside, 'arrows cut off at the edge of the figure').toBe(0);
  await expect(page.getByText(/Arrow length shows the strength, except that the weak pushes of empty leaves/)).toBeVisible();
});

test('until its script has come the figure says it is loading, then the figure takes its place', async ({ page }) => {
  let script: () => void = () => undefined;
  const held = new Promise<void>((resolve) => (script = resolve));
  await page.route(/\/assets\/quadtree-[\w-]+\.js$/, async (route) => {
    await held;
    await route.continue();
  });
  await page.goto('quadtree.html', { waitUntil: 'commit' });
  // It was an empty white square, seconds long on a slow connection.
  await expect(page.locator('#figure').getByRole('status')).toHaveText('Loading the figure…');
  script();
  await page.waitForFunction(() => window.octofieldFigure !== undefined);
  await page.evaluate(() => window.octofieldFigure.ready);
  await expect(page.locator('#figure svg')).toHaveCount(1);
  await expect(page.locator('#figure').getByRole('status')).toHaveCount(0);
});

test('N moves the leaf count the way the N-objects rule says', async ({ page }) => {
  await openFigure(page);
  const at6 = await leaves(page);
  const n = page.getByLabel('N (most segments per leaf)');
  await n.fill('3');
  await n.press('Enter');
  await expect.poll(() => leaves(page)).toBeGreaterThan(at6);
  await n.fill('12');
  await n.press('Enter');
  await expect.poll(() => leaves(page)).toBeLessThan(at6);
  await n.fill('0');
  await n.press('Enter');
  // In the page's words, not the core's parameter name, and clear of the link back to the app.
  const alert = page.getByRole('alert');
  await expect(alert).toHaveText('N (the most segments a leaf holds) must be a whole number from 1 to 1000, so it stays at 12.');
  await expect(n).toHaveValue('12');
  const [a, back] = [(await alert.boundingBox())!, (await page.locator('header a').boundingBox())!];
  expect(a.y > back.y + back.height || a.y + a.height < back.y, 'the message covers the back link').toBe(true);
  await n.fill('2.5');
  await n.press('Enter');
  await expect(alert).toContainText('must be a whole number');
  await expect(n).toHaveValue('12');
});

test('the button of the figure shown says so, and Figure 1 is a few Tabs from the top', async ({ page }) => {
  await openFigure(page);
  const pressed = () =>
    page.locator('[data-preset]').evaluateAll((buttons) => buttons.map((b) => `${b.textContent}: ${b.getAttribute('aria-pressed')}`));
  expect(await pressed()).toEqual(['Figure 1: true', 'Figure 2: false', 'Figure 3: false']);
  await page.getByRole('button', { name: 'Figure 2' }).click();
  expect(await pressed()).toEqual(['Figure 1: false', 'Figure 2: true', 'Figure 3: false']);
  await page.getByLabel('Parent rule for empty leaves (Figure 3)').check();
  expect(await pressed()).toEqual(['Figure 1: false', 'Figure 2: false', 'Figure 3: true']);
  // With every layer off no figure is shown, and no button says one is.
  await page.getByLabel('Parent rule for empty leaves (Figure 3)').uncheck();
  await page.getByLabel('Force of each leaf (Figure 2)').uncheck();
  expect(await pressed()).toEqual(['Figure 1: false', 'Figure 2: false', 'Figure 3: false']);
  await page.getByRole('button', { name: 'Figure 1' }).click();
  expect(await pressed()).toEqual(['Figure 1: true', 'Figure 2: false', 'Figure 3: false']);
  await page.getByLabel('Cells by depth (Figure 1)').uncheck();
  expect(await pressed()).toEqual(['Figure 1: false', 'Figure 2: false', 'Figure 3: false']);
  // Figure 1's empty leaves are not tab stops (focus shows an empty leaf's parent, a Figure 3
  // layer): from the top, the skip link, the back link, the shape's vertices, then Figure 1.
  await openFigure(page);
  const vertices = (await page.evaluate(() => window.octofieldFigure.state().vertices)).length / 2;
  let tabs = 0;
  while (tabs < 200 && !(await page.getByRole('button', { name: 'Figure 1' }).evaluate((b) => b === document.activeElement))) {
    await page.keyboard.press('Tab');
    tabs++;
  }
  expect(tabs).toBe(2 + vertices + 1);
});

test('the hint under the pointer modes says what the chosen one does, and the summary counts in words', async ({ page }) => {
  await openFigure(page);
  const hint = page.locator('.hint');
  await expect(hint).toContainText('Drag a vertex to move it');
  await page.getByLabel('Draw a shape freehand').check();
  await expect(hint).toHaveText(/^Press and drag across the figure to draw a new shape/);
  await page.getByLabel('Move and add vertices').check();
  await expect(hint).toContainText('Drag a vertex to move it');
  // One cell: "1 leaf", not "1 leaves".
  await page.getByLabel('Max depth').fill('1');
  await page.getByLabel('Max depth').press('Enter');
  await expect(page.locator('#summary')).toHaveText(/^1 leaf \(0 empty\), depth 1, [\d,]+ segments\./);
});

test('hovering an empty leaf outlines its parent and the segments its direction came from', async ({ page }) => {
  await openFigure(page);
  await page.getByLabel('Parent rule for empty leaves (Figure 3)').check();
  const leaf = page.locator('rect.leaf.empty[data-depth="4"]').first();
  const [x, y, size, averaged] = await leaf.evaluate((r) => ['x', 'y', 'width', 'data-averaged'].map((a) => Number(r.getAttribute(a))));
  await leaf.hover();
  const parent = page.locator('rect.parent-outline');
  await expect(parent).toHaveCount(1);
  const [px, py, psize] = await parent.evaluate((r) => ['x', 'y', 'width'].map((a) => Number(r.getAttribute(a))));
  // The parent is the cell twice the size that contains the leaf.
  expect(psize).toBeCloseTo(2 * size, 2);
  expect(x).toBeGreaterThanOrEqual(px - 1e-3);
  expect(y).toBeGreaterThanOrEqual(py - 1e-3);
  expect(x + size).toBeLessThanOrEqual(px + psize + 1e-3);
  expect(y + size).toBeLessThanOrEqual(py + psize + 1e-3);
  // Highlighted: exactly the segments its direction was averaged from, more than N of them.
  await expect(page.locator('line.segment.source')).toHaveCount(averaged);
  expect(averaged).toBeGreaterThan(6);
  // Keyboard focus does the same.
  await page.locator('rect.leaf.empty').nth(1).focus();
  await expect(page.locator('rect.parent-outline')).toHaveCount(1);
});

test("Figure 3 keeps an empty leaf as its subject under the pointer's wanderings, and takes the one the probe is in", async ({ page }) => {
  await openFigure(page);
  await page.getByRole('button', { name: 'Figure 3', exact: true }).click();
  const focusOutline = () =>
    page.locator('rect.focus-outline').evaluate((r) => ['x', 'y'].map((a) => Number(Number(r.getAttribute(a)).toFixed(4))).join(' '));
  const at = (leaf: ReturnType<typeof page.locator>) =>
    leaf.evaluate((r) => ['x', 'y'].map((a) => Number(Number(r.getAttribute(a)).toFixed(4))).join(' '));
  const empty = page.locator('rect.leaf.empty').nth(2);
  await empty.hover();
  await expect.poll(focusOutline).toBe(await at(empty));
  // Over a leaf that holds surface, then off the figure: the highlight stays on that empty leaf
  // (it went, and stayed gone).
  const surface = page.locator('rect.leaf:not(.empty)').first();
  const box = (await surface.boundingBox())!;
  // One move each, so that the pointer passes over no other empty leaf on its way.
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.locator('rect.parent-outline')).toHaveCount(1);
  await page.mouse.move(5, 5);
  await expect(page.locator('rect.parent-outline')).toHaveCount(1);
  expect(await focusOutline()).toBe(await at(empty));
  // The probe dragged into another empty leaf makes that one the subject.
  await page.getByLabel('Probe').check();
  const other = page.locator('rect.leaf.empty').nth(5);
  const to = (await other.boundingBox())!;
  const probe = (await page.locator('.probe').boundingBox())!;
  await page.mouse.move(probe.x + probe.width / 2, probe.y + probe.height / 2);
  await page.mouse.down();
  await page.mouse.move(to.x + to.width / 2, to.y + to.height / 2, { steps: 6 });
  await page.mouse.up();
  await expect(page.locator('#probe-readout')).toContainText(', empty:');
  await expect.poll(focusOutline).toBe(await at(page.locator('rect.leaf.empty').nth(5)));
});

test('the figure keeps its size and place at depth limits of 3 and 2, so that depths can be compared', async ({ page }) => {
  await openFigure(page);
  // The square the leaves tile, on the screen: its left, top and side.
  const square = () =>
    page.locator('rect.leaf').evaluateAll((rects) => {
      const boxes = rects.map((r) => r.getBoundingClientRect());
      const [left, top] = [Math.min(...boxes.map((b) => b.left)), Math.min(...boxes.map((b) => b.top))];
      return [left, top, Math.max(...boxes.map((b) => b.right)) - left];
    });
  const atFour = await square();
  for (const depth of ['3', '2']) {
    await page.getByLabel('Max depth').fill(depth);
    await page.getByLabel('Max depth').press('Enter');
    await expect(page.locator('#summary')).toContainText(`depth ${depth},`);
    // It was 563 px across at depth 3 and 476 at depth 2, against 620.
    const now = await square();
    for (let i = 0; i < 3; i++) expect(Math.abs(now[i] - atFour[i])).toBeLessThan(1);
  }
});

test('Figure 1 gives each depth the page allows, up to twelve, a tint of its own', async ({ page }) => {
  await openFigure(page);
  for (const [label, value] of [
    ['N (most segments per leaf)', '1'],
    ['Max depth', '12'],
  ]) {
    await page.getByLabel(label).fill(value);
    await page.getByLabel(label).press('Enter');
  }
  await expect.poll(() => page.evaluate(() => window.octofieldFigure.depth())).toBe(12);
  const key = await page.locator('#summary .legend i').evaluateAll((keys) => keys.map((k) => getComputedStyle(k).backgroundColor));
  // The key lists the depths that have leaves: past the eighth, which shared the first's tints.
  expect(key.length).toBeGreaterThanOrEqual(10);
  expect(new Set(key).size).toBe(key.length);
});

test('the step-through goes level by level to the finished tree', async ({ page }) => {
  await openFigure(page);
  const next = page.getByRole('button', { name: 'Level ▶' });
  await next.click();
  await expect(page.locator('#level-text')).toHaveText('Level 1 of 4: 1 cell split, as it held more than N = 6 segments.');
  await expect(page.locator('text.note')).toHaveText(['64 > 6: split']);
  // Nothing comes before the first level.
  await expect(page.getByRole('button', { name: '◀ Level' })).toHaveAttribute('aria-disabled', 'true');
  for (let level = 2; level <= 4; level++) {
    await next.click();
    await expect(page.locator('#level-text')).toContainText(`Level ${level} of 4`);
    await expect(page.getByRole('button', { name: '◀ Level' })).toHaveAttribute('aria-disabled', 'false');
  }
  // At the last level every cell drawn at that depth is a leaf: nothing more to split.
  await expect(page.locator('text.note', { hasText: 'split' })).toHaveCount(0);
  await next.click();
  await expect(page.locator('#level-text')).toHaveText('Showing the finished tree.');
  await expect(page.locator('rect.leaf')).toHaveCount(await leaves(page));
  // The layers of leaves, ticked while stepping: the text says where they are, and the finished
  // tree draws them.
  await next.click();
  await page.getByLabel('Force of each leaf (Figure 2)').check();
  await expect(page.locator('#level-text')).toHaveText(
    "Level 1 of 4: 1 cell split, as it held more than N = 6 segments. Each leaf's force (Figure 2) is drawn on the finished tree, once its leaves are known.",
  );
  await page.getByLabel('Parent rule for empty leaves (Figure 3)').check();
  await expect(page.locator('#level-text')).toContainText(
    "Each leaf's force (Figure 2) and the parent rule for empty leaves (Figure 3) are drawn on the finished tree",
  );
  await expect(page.locator('.arrows')).toHaveCount(0);
  await page.getByRole('button', { name: 'Finished tree' }).click();
  await expect(page.locator('#level-text')).toHaveText('Showing the finished tree.');
  await expect(page.locator('.arrows .arrow')).toHaveCount(await leaves(page));
});

test('the link carries the whole state, and a bad link gives a message and Figure 1', async ({ page, context }) => {
  await openFigure(page);
  await page.getByLabel('N (most segments per leaf)').fill('4');
  await page.getByLabel('N (most segments per leaf)').press('Enter');
  await page.getByLabel('Force of each leaf (Figure 2)').check();
  await page.locator('[data-vertex="3"]').focus();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Delete');
  const state = await page.evaluate(() => window.octofieldFigure.state());
  expect(state.vertices.length).toBe(126);
  const link = page.url();

  const other = await context.newPage();
  await openFigure(other, new URL(link).hash);
  const reopened = await other.evaluate(() => window.octofieldFigure.state());
  expect(reopened.params.max_per_leaf).toBe(4);
  expect(reopened.layers).toEqual(state.layers);
  expect(reopened.vertices.length).toBe(state.vertices.length);
  for (const [i, v] of reopened.vertices.entries()) expect(v).toBeCloseTo(state.vertices[i], 2);
  expect(await other.evaluate(() => window.octofieldFigure.leaves())).toBe(await leaves(page));

  for (const bad of [
    '#n=6&d=8&s=1&c=1&l=cells&v=1,2,oops',
    '#n=-3&d=8&s=1&c=1&l=&v=0,0,1,1',
    '#garbage%%%',
    '#n=6&d=8&s=1&c=1&l=x&v=0,0,1,1',
    '#n=6&d=8&s=1&l=cells&v=0,0,1,1',
    '#n=6&d=8&s=1&c=1&l=cells&v=1e30,0,0,1e30,-1e30,-1e30',
  ]) {
    const p = await context.newPage();
    await openFigure(p, bad);
    await expect(p.getByRole('alert')).toContainText('could not be read');
    if (bad === '#garbage%%%') await expect(p.getByRole('alert')).toContainText("not a figure's link");
    // A part left out is named by what it holds, not by its letter alone.
    if (bad.includes('&s=1&l=')) await expect(p.getByRole('alert')).toContainText('the link has no c=, whether the shape is closed');
    // Numbers too large are said to be, not that the shape is not a list of points.
    if (bad.includes('1e30'))
      await expect(p.getByRole('alert')).toContainText('has a coordinate of 1e30, beyond the ±10,000 a shape may reach');
    expect(await p.evaluate(() => window.octofieldFigure.depth())).toBe(4);
    await p.close();
  }
});

test('a link whose shape is one point says why and shows Figure 1, and what was said of the figure goes when it changes', async ({
  page,
}) => {
  await openFigure(page, '#n=6&d=8&s=1&c=1&l=cells&v=1,1,1,1,1,1');
  const alert = page.getByRole('alert');
  await expect(alert).toHaveText(
    "This link's figure cannot be drawn (none of the shape's 3 segments has any length), so here is the paper's Figure 1.",
  );
  expect(await page.evaluate(() => window.octofieldFigure.depth())).toBe(4);
  await expect(page.getByLabel('N (most segments per leaf)')).toHaveValue('6');
  await expect(page.getByRole('button', { name: 'Figure 1' })).toHaveAttribute('aria-pressed', 'true');
  // A click in freehand drawing is too short a stroke; one long enough to be a shape takes what
  // was said of the figure away, the link's message with it.
  await page.getByLabel('Draw a shape freehand').check();
  const box = (await page.locator('#figure svg').boundingBox())!;
  const [cx, cy, r] = [box.x + box.width / 2, box.y + box.height / 2, box.width / 4];
  await page.mouse.click(cx, cy);
  await expect(alert).toContainText('Draw a longer stroke: a shape needs a few points.');
  await page.mouse.move(cx + r, cy);
  await page.mouse.down();
  for (let k = 1; k <= 30; k++) await page.mouse.move(cx + r * Math.cos(k * 0.2), cy + r * Math.sin(k * 0.2));
  await page.mouse.up();
  await expect.poll(() => page.evaluate(() => window.octofieldFigure.state().vertices.length)).toBeGreaterThan(20);
  await expect(alert).toBeHidden();
});

test('a closed shape drawn by hand pushes outward whichever way round it is drawn', async ({ page }) => {
  await openFigure(page);
  await page.getByLabel('Force of each leaf (Figure 2)').check();
  for (const way of [1, -1]) {
    await page.getByLabel('Draw a shape freehand').check();
    const box = (await page.locator('#figure svg').boundingBox())!;
    const [cx, cy, r] = [box.x + box.width / 2, box.y + box.height / 2, box.width / 4];
    // An ellipse, clockwise on the screen (way 1) or anticlockwise (-1), as a hand draws it.
    const at = (k: number) => [cx + 1.3 * r * Math.cos(way * k * 0.15), cy + r * Math.sin(way * k * 0.15)] as const;
    await page.mouse.move(...at(0));
    await page.mouse.down();
    for (let k = 1; k <= 42; k++) await page.mouse.move(...at(k));
    await page.mouse.up();
    await expect.poll(() => page.evaluate(() => window.octofieldFigure.state().vertices.length)).toBeGreaterThan(20);
    // Every surface leaf's arrow points away from the shape's middle (the mean of its vertices,
    // in the drawing's own coordinates, as the arrows are).
    const dots = await page.evaluate(() => {
      const vertices = [...document.querySelectorAll('circle.vertex')].map((c) => [
        Number(c.getAttribute('cx')),
        Number(c.getAttribute('cy')),
      ]);
      const [mx, my] = [0, 1].map((a) => vertices.reduce((sum, v) => sum + v[a], 0) / vertices.length);
      return [...document.querySelectorAll('g.arrow.surface line')].map((l) => {
        const [x1, y1, x2, y2] = ['x1', 'y1', 'x2', 'y2'].map((a) => Number(l.getAttribute(a)));
        return (x2 - x1) * (x1 - mx) + (y2 - y1) * (y1 - my);
      });
    });
    expect(dots.length, `drawn ${way === 1 ? 'clockwise' : 'anticlockwise'}`).toBeGreaterThan(10);
    expect(
      dots.filter((d) => d <= 0),
      `arrows pointing in, drawn ${way === 1 ? 'clockwise' : 'anticlockwise'}`,
    ).toEqual([]);
  }
});

test("a figure's button keeps the reader's own shape, to see again with that figure's layer, by a button or the browser's Back", async ({
  page,
}) => {
  await openFigure(page);
  const own = page.getByRole('button', { name: 'Back to your shape' });
  await expect(own).toBeHidden();
  // A shape of one's own: a vertex taken out, and N changed.
  await page.locator('[data-vertex="5"]').focus();
  await page.keyboard.press('Delete');
  const n = page.getByLabel('N (most segments per leaf)');
  await n.fill('4');
  await n.press('Enter');
  const mine = await page.evaluate(() => window.octofieldFigure.state());
  expect(mine.params.max_per_leaf).toBe(4);
  const paperVertices = (await page.evaluate(() => window.octofieldFigure.state().vertices)).length + 2;
  // Figure 2 shows the paper's shape and N, and says where the reader's went.
  await page.getByRole('button', { name: 'Figure 2', exact: true }).click();
  await expect(page.getByRole('alert')).toContainText(
    "This is the paper's shape and tree: Back to your shape shows yours again, with Figure 2's layer.",
  );
  let shown = await page.evaluate(() => window.octofieldFigure.state());
  expect(shown.vertices.length).toBe(paperVertices);
  expect(shown.params.max_per_leaf).toBe(6);
  // Back to it, with Figure 2's arrows on; the keyboard on Figure 2's button.
  await own.click();
  shown = await page.evaluate(() => window.octofieldFigure.state());
  expect(shown.vertices).toEqual(mine.vertices);
  expect(shown.params).toEqual(mine.params);
  expect(shown.layers).toEqual({ cells: false, arrows: true, parent: false });
  await expect(page.locator('g.arrow').first()).toBeVisible();
  await expect(own).toBeHidden();
  await expect(page.getByRole('button', { name: 'Figure 2', exact: true })).toBeFocused();
  // The browser's Back does the same: Figure 3, then Back.
  await page.getByRole('button', { name: 'Figure 3', exact: true }).click();
  await expect.poll(() => page.evaluate(() => window.octofieldFigure.state().vertices.length)).toBe(paperVertices);
  await page.goBack();
  await expect.poll(() => page.evaluate(() => window.octofieldFigure.state().vertices.length)).toBe(mine.vertices.length);
  // As its link holds it: to a thousandth.
  const back = await page.evaluate(() => window.octofieldFigure.state());
  for (const [i, v] of back.vertices.entries()) expect(v).toBeCloseTo(mine.vertices[i], 3);
  expect(back.params.max_per_leaf).toBe(4);
});

test('Undo and Redo take back each change (a drag, a Delete, a number, a figure) by Ctrl+Z, Ctrl+Shift+Z or their buttons', async ({
  page,
}) => {
  await openFigure(page);
  const state = () => page.evaluate(() => window.octofieldFigure.state());
  const [undo, redo] = [page.getByRole('button', { name: 'Undo' }), page.getByRole('button', { name: 'Redo' })];
  await expect(undo).toHaveAttribute('aria-disabled', 'true');
  const states = [await state()];
  // A drag of vertex 16 (the blob's top) upward, in many moves: one change.
  const v = (await page.locator('[data-vertex="16"]').boundingBox())!;
  await page.mouse.move(v.x + v.width / 2, v.y + v.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(v.x + v.width / 2, v.y + v.height / 2 - 6 * k);
  await page.mouse.up();
  await expect.poll(async () => (await state()).vertices[33]).toBeGreaterThan(states[0].vertices[33] + 0.5);
  states.push(await state());
  await page.locator('[data-vertex="40"]').focus();
  await page.keyboard.press('Delete');
  await expect.poll(async () => (await state()).vertices.length).toBe(states[0].vertices.length - 2);
  states.push(await state());
  const n = page.getByLabel('N (most segments per leaf)');
  await n.fill('3');
  await n.press('Enter');
  await expect.poll(async () => (await state()).params.max_per_leaf).toBe(3);
  states.push(await state());
  await page.getByRole('button', { name: 'Figure 3', exact: true }).click();
  states.push(await state());
  expect(states[4].vertices).toEqual(states[0].vertices);
  // Back through each, by the keys, with the focus on the figure's controls.
  await page.getByRole('button', { name: 'Figure 3', exact: true }).focus();
  for (let k = 3; k >= 0; k--) {
    await page.keyboard.press('Control+z');
    expect(await state(), `undone to change ${k}`).toEqual(states[k]);
  }
  await expect(undo).toHaveAttribute('aria-disabled', 'true');
  // Forward again by the button and the keys; a new change then leaves nothing to redo.
  await redo.click();
  expect(await state()).toEqual(states[1]);
  await page.keyboard.press('Control+Shift+Z');
  expect(await state()).toEqual(states[2]);
  await page.getByLabel('Dead space').fill('2');
  await page.getByLabel('Dead space').press('Enter');
  await expect(redo).toHaveAttribute('aria-disabled', 'true');
  await undo.click();
  expect(await state()).toEqual(states[2]);
  // From a checkbox too (not a field one types in): a layer ticked, and Ctrl+Z from it.
  const arrows = page.getByLabel('Force of each leaf (Figure 2)');
  await arrows.check();
  await page.keyboard.press('Control+z');
  expect(await state()).toEqual(states[2]);
});

test('on a phone a finger that drags the shape by mistake is undone by a tap', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await openFigure(page);
  const before = await page.evaluate(() => window.octofieldFigure.state());
  const vertex = (await page.locator('[data-vertex="16"]').boundingBox())!;
  const [x, y] = [vertex.x + vertex.width / 2, vertex.y + vertex.height / 2];
  const cdp = await context.newCDPSession(page);
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', dy: number) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y: y + dy, id: 0 }] });
  // A swipe down the figure, as to scroll, that took the vertex under it (within the window).
  await touch('touchStart', 0);
  for (let k = 1; k <= 10; k++) await touch('touchMove', 15 * k);
  await touch('touchEnd', 150);
  await expect.poll(() => page.evaluate(() => window.octofieldFigure.state().vertices[33])).toBeLessThan(before.vertices[33] - 1);
  // Scrolled to, as a finger would, and tapped once it holds still there.
  const undo = page.getByRole('button', { name: 'Undo' });
  await undo.scrollIntoViewIfNeeded();
  let at = (await undo.boundingBox())!;
  for (let still = false; !still; ) {
    await page.waitForTimeout(150);
    const now = (await undo.boundingBox())!;
    still = now.y === at.y;
    at = now;
  }
  await page.touchscreen.tap(at.x + at.width / 2, at.y + at.height / 2);
  await expect.poll(() => page.evaluate(() => window.octofieldFigure.state())).toEqual(before);
  await context.close();
});

test("a refused number's message goes once the field takes one", async ({ page }) => {
  await openFigure(page);
  const depth = page.getByLabel('Max depth');
  await depth.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('20');
  await page.keyboard.press('Enter');
  await expect(page.getByRole('alert')).toContainText('Max depth must be a whole number from 1 to');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('5');
  await page.keyboard.press('Enter');
  await expect.poll(() => page.evaluate(() => window.octofieldFigure.state().params.max_depth)).toBe(5);
  // At once: it would otherwise stay ten seconds, saying the depth stays at what it was.
  await expect(page.getByRole('alert')).toBeHidden({ timeout: 2000 });
  // A figure's button that gives the field its own value takes the message away too: it said
  // "so it stays at 5" beside a field that read 8.
  await page.keyboard.press('Control+A');
  await page.keyboard.type('20');
  await page.keyboard.press('Enter');
  await expect(page.getByRole('alert')).toContainText('so it stays at 5');
  await page.getByRole('button', { name: 'Figure 2' }).click();
  await expect(depth).not.toHaveValue('5');
  // What is said now is where the depth of 5 went (a tree of one's own, kept).
  await expect(page.getByRole('alert')).not.toContainText('so it stays at 5', { timeout: 2000 });
  await expect(page.getByRole('alert')).toContainText("This is the paper's shape");
});

test('a message stays until it is dismissed, by the keyboard or the mouse; a confirmation goes by itself', async ({ page }) => {
  // The page's timers on a clock the test can move, running at the real pace meanwhile.
  await page.clock.install();
  await openFigure(page);
  const depth = page.getByLabel('Max depth');
  const refuse = async () => {
    await depth.click();
    await page.keyboard.press('Control+A');
    await page.keyboard.type('20');
    await page.keyboard.press('Enter');
    await expect(page.getByRole('alert')).toContainText('Max depth must be a whole number from 1 to');
  };
  await refuse();
  // A minute later it is still there to be read.
  await page.clock.fastForward('01:00');
  await expect(page.getByRole('alert')).toBeVisible();
  // A keyboard user tabs on to its button (the box is last on the page) and presses it.
  const dismiss = page.getByRole('button', { name: 'Dismiss this message' });
  for (let stops = 0; stops < 60 && !(await dismiss.evaluate((b) => b === document.activeElement)); stops++) {
    await page.keyboard.press('Tab');
  }
  await expect(dismiss).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(page.getByRole('alert')).toBeHidden();
  await refuse();
  const box = (await dismiss.boundingBox())!;
  expect(Math.min(box.width, box.height), 'a 24 px target').toBeGreaterThanOrEqual(24);
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.getByRole('alert')).toBeHidden();
  // "Link copied" confirms what was asked, and goes.
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  const copy = (await page.getByRole('button', { name: 'Copy link' }).boundingBox())!;
  await page.mouse.click(copy.x + copy.width / 2, copy.y + copy.height / 2);
  await expect(page.getByRole('alert')).toContainText('Link copied');
  await page.clock.fastForward('00:07');
  await expect(page.getByRole('alert')).toBeHidden();
});

test("in Windows' high contrast the shape and the parent's outline keep to the system's colours, the figure shown is outlined, and the key keeps its tints", async ({
  page,
}) => {
  await page.emulateMedia({ forcedColors: 'active', colorScheme: 'dark' });
  await openFigure(page);
  const canvasText = await page.evaluate(() => {
    const probe = document.createElement('span');
    probe.style.color = 'CanvasText';
    document.body.append(probe);
    const color = getComputedStyle(probe).color;
    probe.remove();
    return color;
  });
  // The segments were #15202b on the black the page became: only the vertices' dots showed.
  const painted = (selector: string, paint: 'stroke' | 'fill') =>
    page
      .locator(selector)
      .first()
      .evaluate((e, paint) => getComputedStyle(e)[paint], paint);
  const stroke = (selector: string) => painted(selector, 'stroke');
  expect(await stroke('.segment')).toBe(canvasText);
  await page.getByRole('button', { name: 'Figure 3', exact: true }).click();
  await page.locator('[data-leaf][tabindex="0"]').first().focus();
  expect(await stroke('.parent-outline')).toBe(canvasText);
  // Its words do not name a colour the system's may not be: the segments are drawn thick.
  await expect(page.locator('#explain')).toContainText('drawn thick');
  // Figure 2's arrows in the system's colours (they were dark blue on black), a surface leaf's
  // in another.
  await page.getByRole('button', { name: 'Figure 2', exact: true }).click();
  const fill = (selector: string) => painted(selector, 'fill');
  expect(await fill('.arrow:not(.surface)')).toBe(canvasText);
  expect(await fill('.arrow.surface')).not.toBe(canvasText);
  // Figure 1's tints dimmed under the leaves' outlines.
  await page.getByRole('button', { name: 'Figure 1', exact: true }).click();
  expect(
    Number(
      await page
        .locator('.cells .leaf[style]')
        .first()
        .evaluate((e) => getComputedStyle(e).fillOpacity),
    ),
  ).toBeLessThan(0.5);
  await page.getByRole('button', { name: 'Figure 3', exact: true }).click();
  // The figure shown is marked by an outline of its own, not by a background alone.
  const pressed = page.getByRole('button', { name: 'Figure 3', exact: true });
  await expect(pressed).toHaveAttribute('aria-pressed', 'true');
  expect(await pressed.evaluate((e) => getComputedStyle(e).outlineStyle)).toBe('solid');
  // The depth key keeps the cells' tints (its boxes went empty).
  await page.getByRole('button', { name: 'Figure 1', exact: true }).click();
  expect(
    await page
      .locator('#summary .legend i')
      .first()
      .evaluate((e) => getComputedStyle(e).forcedColorAdjust),
  ).toBe('none');
});

test('Export SVG gives a valid SVG with one element per leaf', async ({ page }) => {
  await openFigure(page);
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Export SVG' }).click();
  const file = await (await download).path();
  const text = readFileSync(file, 'utf8');
  const result = await page.evaluate((svg) => {
    const doc = new DOMParser().parseFromString(svg, 'image/svg+xml');
    return {
      error: doc.querySelector('parsererror') !== null,
      root: doc.documentElement.nodeName,
      leaves: doc.querySelectorAll('rect.leaf').length,
    };
  }, text);
  expect(result).toEqual({ error: false, root: 'svg', leaves: await leaves(page) });
  // A picture of a size, whose lines are as wide in it as on the page at that size, for a
  // renderer that does not size them in pixels: the outline's 2.2 px of its 800.
  const root = /<svg [^>]*>/.exec(text)![0];
  expect(root).toContain('width="800" height="800"');
  expect(text).not.toContain('vector-effect');
  const across = Number(/viewBox="[^ ]+ [^ ]+ ([^ ]+)/.exec(root)![1]);
  const outline = Number(/\.segment \{[^}]*stroke-width: ([\d.e-]+);/.exec(text)![1]);
  expect(outline).toBeCloseTo((2.2 * across) / 800, 4);
  // A picture, not the page's controls: no Tab stops nor "drag or use the arrow keys" in it.
  expect(text).not.toMatch(/tabindex|role="button"|arrow keys/);
  const png = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Export PNG' }).click();
  expect((await png).suggestedFilename()).toBe('quadtree.png');
});

test('screenshots of the three figures, for the README and for comparing with the paper', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 860 });
  await openFigure(page);
  for (const name of ['figure1', 'figure2', 'figure3']) {
    await page.locator(`[data-preset=${name}]`).click();
    keepScreenshot(`quadtree-${name}`, await page.screenshot(), name === 'figure3');
  }
  await expect(page.locator('rect.parent-outline')).toHaveCount(1);
});

test('the probe reads the leaf under it and draws the path of a released particle', async ({ page }) => {
  await openFigure(page);
  await page.getByLabel('Probe').check();
  const probe = page.locator('circle.probe');
  await expect(probe).toHaveCount(1);
  // Placed in the top-left corner cell, an empty leaf at depth 3.
  await expect(page.locator('#probe-readout')).toContainText('Leaf at depth 3, empty');
  const box = (await probe.boundingBox())!;
  const vertex = (await page.locator('[data-vertex="16"]').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(vertex.x + 2, vertex.y + 12, { steps: 6 });
  await page.mouse.up();
  // Just inside the blob's top edge: a surface leaf, and a particle pushed back out of it.
  await expect(page.locator('#probe-readout')).toContainText('holding surface');
  const points = await page.locator('polyline.path').evaluate((p) => p.getAttribute('points')!.split(' ').length);
  expect(points).toBeGreaterThan(10);
  // Moved by the keyboard within its leaf, the probe says nothing new, and neither does the
  // summary nor the level: the live regions are not written again (each arrow wrote all three,
  // to be read out again).
  const writes = await page.evaluate(() => {
    const w = window as unknown as { writes: string[] };
    w.writes = [];
    for (const id of ['summary', 'level-text', 'probe-readout'])
      new MutationObserver(() => w.writes.push(id)).observe(document.getElementById(id)!, {
        childList: true,
        characterData: true,
        subtree: true,
      });
  });
  void writes;
  const before = await page.locator('#probe-readout').textContent();
  await page.locator('circle.probe').focus();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('#probe-readout')).toHaveText(before!);
  expect(await page.evaluate(() => (window as unknown as { writes: string[] }).writes)).toEqual([]);
});

test('the Probe box ticked by the keyboard hands the keyboard to the probe, which the arrow keys then move', async ({ page }) => {
  await openFigure(page);
  await page.getByLabel('Probe').focus();
  await page.keyboard.press('Space');
  const probe = page.locator('circle.probe');
  await expect(probe).toBeFocused();
  const before = await probe.getAttribute('cx');
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  expect(Number(await probe.getAttribute('cx'))).toBeGreaterThan(Number(before));
  await expect(probe).toBeFocused();
});

test("each leaf's label says where it is and what it pushes, as the probe reads it there", async ({ page }) => {
  await openFigure(page);
  await page.getByLabel('Probe').check();
  const readout = (await page.locator('#probe-readout').textContent())!;
  const [, dx, dy, magnitude] = /direction \(([-\d.]+), ([-\d.]+)\), magnitude (\d+\.\d)/.exec(readout)!;
  // The probe starts in the top-left corner's leaf: the leaf whose box holds its centre.
  const probe = (await page.locator('circle.probe').boundingBox())!;
  const [px, py] = [probe.x + probe.width / 2, probe.y + probe.height / 2];
  const label = await page.locator('rect.leaf').evaluateAll(
    (rects, [px, py]) => {
      const under = rects.find((r) => {
        const b = r.getBoundingClientRect();
        return px >= b.left && px <= b.right && py >= b.top && py <= b.bottom;
      })!;
      const [x, y, w, h] = ['x', 'y', 'width', 'height'].map((a) => Number(under.getAttribute(a)));
      // The figure's y runs up, the SVG's down: the middle's figure y is -(y + h / 2).
      return { text: under.getAttribute('aria-label')!, middle: [x + w / 2, -(y + h / 2)] };
    },
    [px, py],
  );
  expect(label.text).toContain(`pushing with magnitude ${magnitude} along (${dx}, ${dy})`);
  // The rectangle's corners are written to a few digits: its middle within 0.01 of the label's.
  const [, mx, my] = /its middle at \(([-\d.]+), ([-\d.]+)\)/.exec(label.text)!;
  expect(Math.abs(Number(mx) - label.middle[0])).toBeLessThan(0.011);
  expect(Math.abs(Number(my) - label.middle[1])).toBeLessThan(0.011);
});

test('a probe dragged off the figure, or pushed past its side by the keys, stays at the edge of the square, to be taken again', async ({
  page,
}) => {
  await openFigure(page);
  await page.getByLabel('Probe').check();
  const probe = page.locator('circle.probe');
  const figure = (await page.locator('#figure svg').boundingBox())!;
  const grab = async () => {
    const b = (await probe.boundingBox())!;
    return [b.x + b.width / 2, b.y + b.height / 2];
  };
  const inFigure = async () => {
    const [x, y] = await grab();
    expect(x).toBeGreaterThanOrEqual(figure.x);
    expect(x).toBeLessThanOrEqual(figure.x + figure.width);
    expect(y).toBeGreaterThanOrEqual(figure.y);
    expect(y).toBeLessThanOrEqual(figure.y + figure.height);
    await expect(page.locator('#probe-readout')).toContainText('Leaf at depth');
  };
  // Far past the top-left corner, out of the figure and up to the page's edge.
  const [x, y] = await grab();
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(2, 2, { steps: 8 });
  await page.mouse.up();
  await inFigure();
  // Taken again there and brought back in.
  const [cx, cy] = await grab();
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(figure.x + figure.width / 2, figure.y + figure.height / 2, { steps: 6 });
  await page.mouse.up();
  const [mx, my] = await grab();
  expect(Math.hypot(mx - (figure.x + figure.width / 2), my - (figure.y + figure.height / 2))).toBeLessThan(4);
  // Pushed past the right side by the keys: 40 presses of 5 % of the square.
  await probe.focus();
  for (let i = 0; i < 40; i++) await page.keyboard.press('Shift+ArrowRight');
  await inFigure();
  await expect(probe).toBeFocused();
});

type Box = { x: number; y: number; size: number };

/** Whether the segment from (x1, y1) to (x2, y2) meets the closed square `b` (Liang-Barsky
 * clipping, written out here apart from the core's own test). */
function meets(b: Box, [x1, y1, x2, y2]: number[]): boolean {
  const [dx, dy] = [x2 - x1, y2 - y1];
  let [t0, t1] = [0, 1];
  for (const [p, q] of [
    [-dx, x1 - b.x],
    [dx, b.x + b.size - x1],
    [-dy, y1 - b.y],
    [dy, b.y + b.size - y1],
  ]) {
    if (p === 0) {
      if (q < -1e-9) return false;
    } else if (p < 0) t0 = Math.max(t0, q / p);
    else t1 = Math.min(t1, q / p);
  }
  return t0 <= t1 + 1e-9;
}

/** The drawn lines of `selector`, each as `[x1, y1, x2, y2]`. */
const linesOf = (page: Page, selector: string) =>
  page.locator(selector).evaluateAll((lines) => lines.map((l) => ['x1', 'y1', 'x2', 'y2'].map((a) => Number(l.getAttribute(a)))));

test('in Figure 3, pointing at an empty leaf shows its own parent and exactly its segments, whatever layers are on', async ({ page }) => {
  const errors = watchErrors(page);
  await openFigure(page);
  await page.getByRole('button', { name: 'Figure 3' }).click();
  // The leaves tile the surrounding square, in SVG coordinates (y down).
  const leaves = await page.locator('rect.leaf').evaluateAll((rects) =>
    rects.map((r) => ({
      x: Number(r.getAttribute('x')),
      y: Number(r.getAttribute('y')),
      size: Number(r.getAttribute('width')),
      empty: r.classList.contains('empty'),
    })),
  );
  const root = { x: Math.min(...leaves.map((l) => l.x)), y: Math.min(...leaves.map((l) => l.y)) };
  const segments = await linesOf(page, 'g.segments line');
  // Three empty leaves, each with a parent of its own.
  const picked: typeof leaves = [];
  // A leaf's parent: the square twice its size on the grid of that size (the drawing rounds
  // to three decimals, so a leaf's place on its own grid is rounded to a whole number first).
  const parentOf = (l: Box): Box => {
    const side = 2 * l.size;
    const at = (v: number, from: number) => from + Math.floor(Math.round((v - from) / l.size) / 2) * side;
    return { x: at(l.x, root.x), y: at(l.y, root.y), size: side };
  };
  for (const l of leaves.filter((l) => l.empty)) {
    if (!picked.some((p) => JSON.stringify(parentOf(p)) === JSON.stringify(parentOf(l)))) picked.push(l);
  }
  expect(picked.length).toBeGreaterThanOrEqual(3);

  const layers = ['Cells by depth (Figure 1)', 'Force of each leaf (Figure 2)'];
  for (const on of [
    [false, false],
    [true, false],
    [false, true],
    [true, true],
  ]) {
    for (const [i, layer] of layers.entries()) await page.getByLabel(layer).setChecked(on[i]);
    for (const leaf of picked.slice(0, 3)) {
      const rect = page.locator(`rect.leaf[x="${leaf.x}"][y="${leaf.y}"]`);
      const box = (await rect.boundingBox())!;
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      const want = parentOf(leaf);
      const outline = () => page.locator('rect.parent-outline').evaluate((r) => ['x', 'y', 'width'].map((a) => Number(r.getAttribute(a))));
      // The drawing keeps three decimals.
      await expect
        .poll(async () => Math.max(...(await outline()).map((v, k) => Math.abs(v - [want.x, want.y, want.size][k]))), `layers ${on}`)
        .toBeLessThan(0.002);
      // Exactly the segments that meet the parent, up to the drawing's rounding at its edges.
      const grown = { x: want.x - 0.002, y: want.y - 0.002, size: want.size + 0.004 };
      const shrunk = { x: want.x + 0.002, y: want.y + 0.002, size: want.size - 0.004 };
      const shown = (await linesOf(page, 'g.highlight line.segment.source')).map(String);
      const surely = segments.filter((s) => meets(shrunk, s)).map(String);
      const maybe = new Set(segments.filter((s) => meets(grown, s)).map(String));
      expect(
        shown.filter((s) => !maybe.has(s)),
        `layers ${on}: shown but outside`,
      ).toEqual([]);
      expect(
        surely.filter((s) => !shown.includes(s)),
        `layers ${on}: inside but not shown`,
      ).toEqual([]);
      expect(await rect.getAttribute('data-averaged')).toBe(String(shown.length));
    }
  }
  expect(errors).toEqual([]);
});

test('tabbing through Figure 3 moves through every part of the figure once, each Tab answered within 100 ms', async ({ page }) => {
  const errors = watchErrors(page);
  await openFigure(page);
  await page.getByRole('button', { name: 'Figure 3' }).click();
  const stops = await page.locator('#figure [tabindex="0"]').count();
  // Into the figure: past the skip link and the link back to the app.
  await page.locator('header a').focus();
  // Timed in the page, from the key to the focus moved, handled and laid out: the page's own
  // work for a Tab (the old page's focus loop took 0.5 s here), not how soon a machine busy
  // with other things gets round to the next frame.
  await page.evaluate(() => {
    const times: number[] = [];
    (window as unknown as { tabs: number[] }).tabs = times;
    let start = 0;
    window.addEventListener(
      'keydown',
      (e) => {
        if (e.key === 'Tab') start = performance.now();
      },
      true,
    );
    window.addEventListener('focusin', () => {
      document.body.getBoundingClientRect();
      times.push(performance.now() - start);
    });
  });
  const seen: string[] = [];
  for (let i = 0; i < stops; i++) {
    await page.keyboard.press('Tab');
    const [where, outline, focused] = await page.evaluate(() => {
      const e = document.activeElement as SVGElement;
      const box = (r: Element | null) => r && ['x', 'y', 'width'].map((a) => r.getAttribute(a)).join(',');
      return [
        e.dataset.leaf !== undefined ? `leaf ${e.dataset.leaf}` : `vertex ${e.dataset.vertex}`,
        box(document.querySelector('rect.focus-outline')),
        box(e),
      ];
    });
    seen.push(where);
    // A focused empty leaf is the one the highlight is about.
    if (where.startsWith('leaf')) expect(outline).toBe(focused);
    if (where.startsWith('leaf') && seen.filter((w) => w.startsWith('leaf')).length === 5) {
      keepScreenshot('quadtree-figure3-focused-leaf', await page.locator('#figure').screenshot());
    }
  }
  expect(new Set(seen).size).toBe(stops);
  await page.keyboard.press('Tab');
  await expect(page.getByRole('button', { name: 'Figure 1' })).toBeFocused();
  const times = () => page.evaluate(() => (window as unknown as { tabs: number[] }).tabs);
  expect((await times()).length).toBe(stops + 1);
  expect(Math.max(...(await times()))).toBeLessThan(100);
  expect(errors).toEqual([]);
});

test('the skip link takes the keyboard past the figure to its controls', async ({ page }) => {
  await openFigure(page);
  await page.keyboard.press('Tab');
  const skip = page.getByRole('link', { name: 'Skip the figure, to its controls' });
  await expect(skip).toBeFocused();
  await expect(skip).toBeInViewport();
  const address = page.url();
  await page.keyboard.press('Enter');
  await page.keyboard.press('Tab');
  await expect(page.getByRole('button', { name: 'Figure 1' })).toBeFocused();
  // The address still holds the figure (for Copy link), and nothing was refused.
  expect(page.url()).toBe(address);
  await expect(page.getByRole('alert')).toBeHidden();
  // Followed as a plain anchor (without the page's handler), it is not read as a figure link
  // either: the figure goes back into the address.
  const errors = watchErrors(page);
  await page.evaluate(() => (location.hash = '#controls'));
  await expect.poll(() => page.url()).toBe(address);
  await expect(page.getByRole('alert')).toBeHidden();
  // A damaged link pasted into the open page says why, and breaks nothing.
  await page.evaluate(() => (location.hash = '#garbage%%%'));
  await expect(page.getByRole('alert')).toContainText('This link could not be read');
  expect(errors).toEqual([]);
});

test('a dragged vertex stays under the pointer, and the square is fitted to the shape when it is let go', async ({ page }) => {
  await openFigure(page);
  const viewBox = () => page.locator('#figure svg').getAttribute('viewBox');
  const before = await viewBox();
  const vertex = page.locator('[data-vertex="16"]');
  const box = (await vertex.boundingBox())!;
  const start = [box.x + box.width / 2, box.y + box.height / 2];
  const end = [start[0] - 60, start[1] - 80];
  await page.mouse.move(start[0], start[1]);
  await page.mouse.down();
  await page.mouse.move(end[0], end[1], { steps: 10 });
  const held = (await vertex.boundingBox())!;
  expect(Math.hypot(held.x + held.width / 2 - end[0], held.y + held.height / 2 - end[1])).toBeLessThan(2);
  expect(await viewBox()).toBe(before);
  await page.mouse.up();
  // Up out of the old square's top: the square grows to hold the shape again.
  await expect.poll(viewBox).not.toBe(before);
  const [, , width] = (await viewBox())!.split(' ').map(Number);
  expect(width).toBeGreaterThan(Number(before!.split(' ')[2]));
});

test('at the depth limit the step-through says why cells that hold more than N stay leaves, and each note fits its cell', async ({
  page,
}) => {
  await openFigure(page);
  const depth = page.getByLabel('Max depth');
  await depth.fill('2');
  await depth.press('Enter');
  await expect.poll(() => page.evaluate(() => window.octofieldFigure.depth())).toBe(2);
  const next = page.getByRole('button', { name: 'Level ▶' });
  await next.click();
  await next.click();
  // Figure 1's 64 segments in the root's four quadrants: each holds more than 6.
  const notes = page.locator('text.note');
  await expect(notes).toHaveCount(4);
  const counts = await page
    .locator('rect.node[data-node-depth="2"]')
    .evaluateAll((r) => r.map((e) => Number(e.getAttribute('data-count'))));
  const over = counts.filter((c) => c > 6).length;
  expect(over).toBeGreaterThan(0);
  await expect(page.locator('#level-text')).toHaveText(
    `Level 2 of 2: no cell split, as this is the depth limit (Max depth 2): ${over} cells held more than N = 6 segments and stay leaves.`,
  );
  // Every note inside its own cell, none running into the next.
  const cells = await page.locator('rect.node[data-node-depth="2"]').evaluateAll((r) => r.map((e) => e.getBoundingClientRect().toJSON()));
  for (const note of await notes.evaluateAll((t) => t.map((e) => e.getBoundingClientRect().toJSON()))) {
    const home = cells.find(
      (c) =>
        note.x + note.width / 2 >= c.x &&
        note.x + note.width / 2 <= c.x + c.width &&
        note.y + note.height / 2 >= c.y &&
        note.y + note.height / 2 <= c.y + c.height,
    );
    expect(home, 'the note lies in a cell').toBeDefined();
    expect(note.x).toBeGreaterThanOrEqual(home!.x);
    expect(note.x + note.width).toBeLessThanOrEqual(home!.x + home!.width);
  }
});

test("the step-through's notes are large enough to read, on a desktop and a phone, and drawn over the shape", async ({ page, browser }) => {
  const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  for (const [p, least] of [
    [page, 12],
    [await phone.newPage(), 8],
  ] as const) {
    await openFigure(p);
    const next = p.getByRole('button', { name: 'Level ▶' });
    for (let level = 1; level <= 4; level++) await next.click();
    await expect(p.locator('#level-text')).toContainText('Level 4 of 4');
    // The height of each note's first line on the screen, in px.
    const heights = await p.locator('text.note tspan:first-child').evaluateAll((t) => t.map((e) => e.getBoundingClientRect().height));
    expect(heights.length).toBeGreaterThan(10);
    expect(Math.min(...heights), `the smallest note, in a ${p === page ? 'desktop' : 'phone'}'s figure`).toBeGreaterThanOrEqual(least);
    // Over the outline and its vertices, which ran through the words.
    const order = await p.evaluate(() => [...document.querySelectorAll('#figure svg > g')].map((g) => g.getAttribute('class')));
    expect(order.indexOf('notes')).toBeGreaterThan(order.indexOf('vertices'));
  }
  await phone.close();
});

test('with N = 1 the step-through says "more than N = 1 segment", in the singular', async ({ page }) => {
  await openFigure(page);
  const n = page.getByLabel('N (most segments per leaf)');
  await n.fill('1');
  await n.press('Enter');
  await page.getByRole('button', { name: 'Level ▶' }).click();
  await expect(page.locator('#level-text')).toHaveText(/^Level 1 of \d+: 1 cell split, as it held more than N = 1 segment\.$/);
});

test('the figure stays in view while stepping through the build', async ({ page }) => {
  await openFigure(page);
  const next = page.getByRole('button', { name: 'Level ▶' });
  for (let level = 1; level <= 4; level++) {
    await next.click();
    await expect(page.locator('#level-text')).toContainText(`Level ${level} of 4`);
    const figure = (await page.locator('#figure').boundingBox())!;
    expect(figure.y, `at level ${level}`).toBeGreaterThanOrEqual(0);
    expect(figure.y + figure.height, `at level ${level}`).toBeLessThanOrEqual(800);
  }
});

test('on a phone held upright the figure stays in view while stepping through the build', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await openFigure(page);
  const next = page.getByRole('button', { name: 'Level ▶' });
  for (let level = 1; level <= 4; level++) {
    // The button is scrolled to, as a finger would, and tapped.
    await next.tap();
    await expect(page.locator('#level-text')).toContainText(`Level ${level} of 4`);
    await expect(page.locator('#level-text')).toBeInViewport();
    const figure = (await page.locator('#figure').boundingBox())!;
    expect(figure.y, `at level ${level}`).toBeGreaterThanOrEqual(-1);
    expect(figure.y + figure.height, `at level ${level}`).toBeLessThanOrEqual(844);
    // Nothing of it covers the button.
    const button = (await next.boundingBox())!;
    expect(button.y, `the button below the figure at level ${level}`).toBeGreaterThanOrEqual(figure.y + figure.height - 1);
  }
  await context.close();
});

test('at 200 % zoom on a laptop (640 x 400) the figure stays in view beside the controls while stepping by keyboard', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 400 });
  await openFigure(page);
  const next = page.getByRole('button', { name: 'Level ▶' });
  await next.focus();
  for (let level = 1; level <= 4; level++) {
    await page.keyboard.press('Enter');
    await expect(page.locator('#level-text')).toContainText(`Level ${level} of 4`);
    await expect(page.locator('#level-text')).toBeInViewport();
    const figure = (await page.locator('#figure').boundingBox())!;
    expect(figure.y, `at level ${level}`).toBeGreaterThanOrEqual(0);
    expect(figure.y + figure.height, `at level ${level}`).toBeLessThanOrEqual(400);
    // Big enough to read its cells' notes: most of the window's height.
    expect(figure.height, `at level ${level}`).toBeGreaterThan(300);
    const button = (await next.boundingBox())!;
    expect(button.x, 'the button beside the figure, not under it').toBeGreaterThanOrEqual(figure.x + figure.width);
  }
});

test('a vertex moved by the arrow keys moves in a drawing that holds still, as under a drag, and the square is fitted after', async ({
  page,
}) => {
  await openFigure(page);
  const centre = async (i: number) => {
    const b = (await page.locator(`[data-vertex="${i}"]`).boundingBox())!;
    return [b.x + b.width / 2, b.y + b.height / 2];
  };
  // The square's width on screen: the leaves' extent.
  const square = async () => {
    const xs = await page
      .locator('rect.leaf')
      .evaluateAll((r) => r.flatMap((e) => [e.getBoundingClientRect().left, e.getBoundingClientRect().right]));
    return Math.max(...xs) - Math.min(...xs);
  };
  const width = await square();
  const [x0] = await centre(0);
  const far = await centre(32);
  await page.locator('[data-vertex="0"]').focus();
  for (let k = 0; k < 5; k++) await page.keyboard.press('Shift+ArrowRight');
  // Five steps of 5 % of the square to the right, the rest of the drawing where it was.
  const [x1] = await centre(0);
  expect(x1 - x0).toBeCloseTo(0.25 * width, 0);
  expect(await centre(32)).toEqual(far);
  // Once the keys stop, the square is fitted to the shape again, as after a drag.
  await expect.poll(async () => Math.abs((await square()) - width)).toBeGreaterThan(1);
  await expect(page.locator('[data-vertex="0"]')).toBeFocused();
});

test('a link pasted into the open page opens its figure', async ({ page }) => {
  await openFigure(page);
  await page.evaluate(() => ((window as unknown as { samePage: boolean }).samePage = true));
  const fourLink = await page.evaluate(
    () =>
      location.href.replace(/#.*/, '') +
      '#' +
      location.hash
        .slice(1)
        .replace(/^n=\d+/, 'n=4')
        .replace(/&l=[^&]*/, '&l=arrows'),
  );
  const atSix = await leaves(page);
  await page.goto(fourLink);
  await expect.poll(() => page.evaluate(() => window.octofieldFigure.state().params.max_per_leaf)).toBe(4);
  expect(await leaves(page)).toBeGreaterThan(atSix);
  await expect(page.getByLabel('N (most segments per leaf)')).toHaveValue('4');
  await expect(page.getByLabel('Force of each leaf (Figure 2)')).toBeChecked();
  await expect(page.getByLabel('Cells by depth (Figure 1)')).not.toBeChecked();
  expect(await page.evaluate(() => (window as unknown as { samePage?: boolean }).samePage)).toBe(true);
  // One that cannot be read says so, and the figure stays.
  await page.goto(fourLink.replace(/#.*/, '#n=oops'));
  await expect(page.getByRole('alert')).toContainText('could not be read');
  await expect(page.getByRole('alert')).toContainText('the figure as it was');
  expect(await page.evaluate(() => window.octofieldFigure.state().params.max_per_leaf)).toBe(4);
});

test('every stop of the keyboard on the page shows its focus, changing a ring of pixels by 3:1 or more', async ({ page }) => {
  await openFigure(page);
  const { stops, weak } = await focusRings(page);
  expect(stops).toBeGreaterThan(80);
  expect(weak).toEqual([]);
});
