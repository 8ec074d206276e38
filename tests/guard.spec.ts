// Collision-free for certain, as a user meets it: the panel's own values that make the paper's
// field let particles into the ground, with the exact guard on (the default) and turned off in
// the panel.
import { expect, test, type Page } from './guarded';
import { open, typeNumber } from './helpers';

interface Sampled {
  /** The most particles under the surface at any sample. */
  worst: number;
  /** The lowest particle at the end. */
  lowest: number;
}

/** Steps the running scene `steps` times, reading the stats every `every` steps. */
async function sample(page: Page, steps: number, every: number): Promise<Sampled> {
  return page.evaluate(
    async ([steps, every]) => {
      let worst = 0;
      for (let done = 0; done < steps; done += every) {
        await window.octofield.step(every);
        worst = Math.max(worst, window.octofield.stats()!.penetrations);
      }
      const p = window.octofield.positions();
      let lowest = Infinity;
      for (let i = 1; i < p.length; i += 3) lowest = Math.min(lowest, p[i]);
      return { worst, lowest };
    },
    [steps, every],
  );
}

const stats = (page: Page) => page.evaluate(() => window.octofield.stats()!);

/** Unticks the guard in the panel, with the mouse, and starts the scene over (Reset). */
async function guardOffAndReset(page: Page): Promise<void> {
  const guard = page.getByRole('checkbox', { name: 'Stop what the field misses' });
  await guard.click();
  await expect(guard).not.toBeChecked();
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()!)).step.guard).toBe(false);
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(async () => (await stats(page)).steps).toBe(0);
}

test('gravity at 29.4 from the panel: the guard keeps every particle over the ground, the field alone does not', async ({ page }) => {
  await open(page);
  await typeNumber(page, 'Gravity', '29.4');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()!)).fields[0].acceleration[1]).toBeCloseTo(-29.4);
  const guarded = await sample(page, 600, 10);
  expect(guarded.worst).toBe(0);
  expect((await stats(page)).crossings_prevented_total).toBeGreaterThan(0);
  await expect(page.locator('td[data-stat="guard"]')).toHaveText(/^stopped [1-9][\d,]*/);

  await guardOffAndReset(page);
  expect((await sample(page, 600, 10)).worst).toBeGreaterThan(0);
  await expect(page.locator('td[data-stat="guard"]')).toHaveText('off (field alone)');
});

test('gravity at 29.4 and strength 1 from the panel: none under the ground with the guard, and without it they fall far through', async ({
  page,
}) => {
  await open(page);
  await typeNumber(page, 'Gravity', '29.4');
  await typeNumber(page, 'Strength (per depth)', '1');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()!)).tree.strength).toBe(1);
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(async () => (await stats(page)).steps).toBe(0);
  const guarded = await sample(page, 900, 15);
  expect(guarded.worst).toBe(0);
  // The terrain's lowest point is near y = 0: nothing is below it.
  expect(guarded.lowest).toBeGreaterThan(-2);
  await guardOffAndReset(page);
  expect((await sample(page, 900, 15)).lowest).toBeLessThan(-150);
});

test('terrain seed 20 with the wind at -30, where the field alone lets the cloud into the ground: 0 penetrations at every sample with the guard', async ({
  page,
}) => {
  // Found by the Rust matrix and a probe of the demo (crate/tests/collision_free.rs): with the
  // wind at -30 the paper's field lets particles through on this seed.
  await open(page);
  await typeNumber(page, 'Seed', '20');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()!)).terrain.seed).toBe(20);
  await typeNumber(page, 'Wind x', '-30');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()!)).fields[1].acceleration[0]).toBe(-30);
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(async () => (await stats(page)).steps).toBe(0);
  expect((await sample(page, 900, 10)).worst).toBe(0);
  expect((await stats(page)).crossings_prevented_total).toBeGreaterThan(0);
  await guardOffAndReset(page);
  expect((await sample(page, 900, 10)).worst).toBeGreaterThan(0);
});
