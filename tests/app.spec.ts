// The cloud-over-terrain demo in a real Chromium, driven through window.octofield and the UI.
import { expect, test } from './guarded';
import { mkdirSync, writeFileSync } from 'node:fs';
import { distinctColors, expectMessage, open, setNumber, watchErrors } from './helpers';

test('the page loads with no console errors and draws the scene', async ({ page }) => {
  const errors = watchErrors(page);
  await open(page, './');
  await page.waitForTimeout(1500);
  const canvas = await page.locator('.viewport canvas').screenshot();
  // Sky, terrain bands, the cloud and the field boxes: a blank canvas would be one colour.
  expect(distinctColors(canvas)).toBeGreaterThan(50);
  expect(errors).toEqual([]);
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
  const leaves = async () => (await page.evaluate(() => window.octofield.stats()))!.leaves;
  const atN8 = await leaves();
  const boxes = async () => (await page.evaluate(() => window.octofield.view())).overlayBoxes;
  // The leaves are made only when the overlay is first shown, not with every load.
  expect(await boxes()).toBe(0);
  await page.getByLabel('Octree leaves').check();
  await expect.poll(boxes).toBe(atN8);
  expect((await page.evaluate(() => window.octofield.view())).overlayVisible).toBe(true);
  await page.getByLabel('Octree leaves').uncheck();
  expect((await page.evaluate(() => window.octofield.view())).overlayVisible).toBe(false);

  // Fewer pieces allowed per leaf: more splits, more leaves; more allowed: fewer. The new
  // field's leaves are made when the overlay is shown again.
  await setNumber(page, 'N (max per leaf)', '4');
  await expect.poll(leaves).toBeGreaterThan(atN8);
  const atN4 = await leaves();
  expect(await boxes()).toBe(atN8);
  await page.getByLabel('Octree leaves').check();
  await expect.poll(boxes).toBe(atN4);
  await setNumber(page, 'N (max per leaf)', '16');
  await expect.poll(leaves).toBeLessThan(atN8);
  expect((await page.evaluate(() => window.octofield.scene()))!.tree.max_per_leaf).toBe(16);
});

test('a broken parameter shows a message and the previous scene keeps running', async ({ page }) => {
  await open(page);
  const scene = (await page.evaluate(() => window.octofield.scene()))!;

  await setNumber(page, 'N (max per leaf)', '0');
  await expectMessage(page, /max_per_leaf/);
  await expect(page.getByRole('textbox', { name: 'N (max per leaf)' })).toHaveValue('8');

  await setNumber(page, 'Particles (first emitter)', '1000000');
  await expectMessage(page, /emitters\[0\]\.count.*200000/);

  // NaN cannot be typed into the panel; a script or a link can send it, and JSON makes it null.
  const refused = await page.evaluate(async (s) => {
    const bad = structuredClone(s);
    bad.fields[1].acceleration[0] = Number.NaN;
    return window.octofield.load(bad).then(() => 'loaded', (e: Error) => e.message);
  }, scene);
  expect(refused).toMatch(/fields\[1\]\.acceleration\[0\]/);
  await expectMessage(page, /fields\[1\]\.acceleration/);

  expect(await page.evaluate(() => window.octofield.scene())).toEqual(scene);
  const steps = (await page.evaluate(() => window.octofield.stats()))!.steps;
  await page.evaluate(() => window.octofield.play());
  await expect.poll(async () => (await page.evaluate(() => window.octofield.stats()))!.steps).toBeGreaterThan(steps);
});

test('a screenshot of the default view, for the README', async ({ page }) => {
  await open(page);
  await page.evaluate(() => window.octofield.step(240));
  await page.waitForTimeout(1000);
  const png = await page.screenshot();
  mkdirSync('test-results/screenshots', { recursive: true });
  writeFileSync('test-results/screenshots/default-view.png', png);
  if (process.env.UPDATE_SCREENSHOTS) writeFileSync('public/readme/default-view.png', png);
  expect(distinctColors(png)).toBeGreaterThan(50);
});
