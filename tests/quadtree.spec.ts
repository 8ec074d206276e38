// The teaching view: the paper's Figures 1-3 live, driven as a teacher would.
import { expect, test, type Page } from '@playwright/test';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { watchErrors } from './helpers';

async function openFigure(page: Page, hash = ''): Promise<void> {
  await page.goto(`quadtree.html${hash}`);
  await page.waitForFunction(() => window.octofieldFigure !== undefined);
  await page.evaluate(() => window.octofieldFigure.ready);
}

const leaves = (page: Page) => page.evaluate(() => window.octofieldFigure.leaves());
const cells = (page: Page) =>
  page.locator('rect.leaf').evaluateAll((rects) => rects.map((r) => `${r.getAttribute('x')},${r.getAttribute('y')},${r.getAttribute('width')}`).sort());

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
  await expect(page.getByRole('alert')).toContainText('max_per_leaf');
  await expect(n).toHaveValue('12');
});

test('hovering an empty leaf outlines its parent and the segments its direction came from', async ({ page }) => {
  await openFigure(page);
  await page.getByLabel('Parent rule for empty leaves (Figure 3)').check();
  const leaf = page.locator('rect.leaf.empty[data-depth="4"]').first();
  const [x, y, size, averaged] = await leaf.evaluate((r) =>
    ['x', 'y', 'width', 'data-averaged'].map((a) => Number(r.getAttribute(a))),
  );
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

test('the step-through goes level by level to the finished tree', async ({ page }) => {
  await openFigure(page);
  const next = page.getByRole('button', { name: 'Level ▶' });
  await next.click();
  await expect(page.locator('#level-text')).toContainText('Level 1 of 4');
  await expect(page.locator('text.note')).toHaveText(['64 > 6: split']);
  for (let level = 2; level <= 4; level++) {
    await next.click();
    await expect(page.locator('#level-text')).toContainText(`Level ${level} of 4`);
  }
  // At the last level every cell drawn at that depth is a leaf: nothing more to split.
  await expect(page.locator('text.note', { hasText: 'split' })).toHaveCount(0);
  await next.click();
  await expect(page.locator('#level-text')).toHaveText('Showing the finished tree.');
  await expect(page.locator('rect.leaf')).toHaveCount(await leaves(page));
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
  reopened.vertices.forEach((v, i) => expect(v).toBeCloseTo(state.vertices[i], 2));
  expect(await other.evaluate(() => window.octofieldFigure.leaves())).toBe(await leaves(page));

  for (const bad of ['#n=6&d=8&s=1&c=1&l=cells&v=1,2,oops', '#n=-3&d=8&s=1&c=1&l=&v=0,0,1,1', '#garbage%%%', '#n=6&d=8&s=1&c=1&l=x&v=0,0,1,1']) {
    const p = await context.newPage();
    await openFigure(p, bad);
    await expect(p.getByRole('alert')).toContainText('could not be read');
    expect(await p.evaluate(() => window.octofieldFigure.depth())).toBe(4);
    await p.close();
  }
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
  const png = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Export PNG' }).click();
  expect((await png).suggestedFilename()).toBe('quadtree.png');
});

test('screenshots of the three figures, for the README and for comparing with the paper', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 860 });
  await openFigure(page);
  mkdirSync('test-results/screenshots', { recursive: true });
  for (const name of ['figure1', 'figure2', 'figure3']) {
    await page.locator(`[data-preset=${name}]`).click();
    const png = await page.screenshot();
    writeFileSync(`test-results/screenshots/quadtree-${name}.png`, png);
    if (process.env.UPDATE_SCREENSHOTS && name === 'figure3') writeFileSync('public/readme/quadtree-figure3.png', png);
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
});
