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

test('gravity at 29.4 from the panel: the guard keeps every particle over the ground, and off they fall through', async ({ page }) => {
  await open(page);
  await typeNumber(page, 'Gravity', '29.4');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()!)).fields[0].acceleration[1]).toBeCloseTo(-29.4);
  const guarded = await sample(page, 600, 20);
  expect(guarded.worst).toBe(0);
  // The terrain's lowest point is about -1.7: nothing is below it.
  expect(guarded.lowest).toBeGreaterThan(-2);
  expect((await stats(page)).crossings_prevented_total).toBeGreaterThan(0);
  await expect(page.locator('td[data-stat="guard"]')).toHaveText(/^stopped [1-9][\d,]*/);

  await guardOffAndReset(page);
  const alone = await sample(page, 600, 20);
  expect(alone.worst).toBeGreaterThan(0);
  expect(alone.lowest).toBeLessThan(-150);
  await expect(page.locator('td[data-stat="guard"]')).toHaveText('off (field alone)');
});

test('wind at -24 from the panel: none under the ridge with the guard, hundreds without it', async ({ page }) => {
  await open(page);
  await typeNumber(page, 'Wind x', '-24');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()!)).fields[1].acceleration[0]).toBe(-24);
  expect((await sample(page, 900, 15)).worst).toBe(0);
  expect((await stats(page)).crossings_prevented_total).toBeGreaterThan(0);
  await guardOffAndReset(page);
  expect((await sample(page, 900, 15)).worst).toBeGreaterThan(100);
});

test('terrain seed 4, where the field alone lets the cloud graze the ground: 0 penetrations at every sample with the guard', async ({ page }) => {
  // Found by the Rust matrix (crate/tests/collision_free.rs): at wind -16 the paper's field
  // lets hundreds of particles through on this seed.
  await open(page);
  await typeNumber(page, 'Seed', '4');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()!)).terrain.seed).toBe(4);
  await typeNumber(page, 'Wind x', '-16');
  await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()!)).fields[1].acceleration[0]).toBe(-16);
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(async () => (await stats(page)).steps).toBe(0);
  expect((await sample(page, 800, 20)).worst).toBe(0);
  expect((await stats(page)).crossings_prevented_total).toBeGreaterThan(0);
  await guardOffAndReset(page);
  expect((await sample(page, 800, 20)).worst).toBeGreaterThan(0);
});
