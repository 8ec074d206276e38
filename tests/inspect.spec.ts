// The forces explained, through the page: window.octofield.inspect returns, as plain data, what
// acts at a point (the inspector draws from it).
import { expect, test } from './guarded';
import { open } from './helpers';

test('inspect() explains a point over the terrain: its leaf holds it, and the forces add up', async ({ page }) => {
  await open(page);
  const point: [number, number, number] = [0, 10, 0];
  const i = await page.evaluate((p) => window.octofield.inspect(p), point);
  expect(i.point).toEqual(point);
  expect(i.trees.map((t) => t.name)).toEqual(['Terrain']);
  const t = i.trees[0];
  // The terrain is not moved: its leaf's box, in the world, holds the point.
  for (let a = 0; a < 3; a++) {
    expect(point[a]).toBeGreaterThanOrEqual(t.leaf.min[a]);
    expect(point[a]).toBeLessThanOrEqual(t.leaf.min[a] + t.leaf.size);
  }
  expect(t.max_per_leaf).toBe((await page.evaluate(() => window.octofield.scene()!)).tree.max_per_leaf);
  // A leaf with surface lists its own pieces (at most N unless at max depth); an empty one
  // lists its parent's, more than N.
  if (t.leaf.surface) expect(t.averaged_from.length).toBe(t.leaf.count);
  else expect(t.averaged_from.length).toBe(t.parent!.count);
  expect(t.triangles.length).toBe(9 * Math.min(t.averaged_from.length, 2048));
  // Gravity and wind act everywhere in the demo; with the terrain's force they make the sum.
  expect(i.fields.map((f) => f.kind)).toEqual(['gravity', 'wind']);
  const sum = [0, 1, 2].map((a) => i.fields.reduce((s, f) => s + f.acceleration[a], 0) + t.force[a]);
  for (let a = 0; a < 3; a++) expect(i.resultant[a]).toBeCloseTo(sum[a], 4);
  // The released particle's path starts at the point and is followed for four seconds.
  expect(i.path[0]).toEqual(point);
  expect(i.path.length).toBe(241);
  const memory = await page.evaluate(() => window.octofield.memory());
  expect(memory[0].name).toBe('Terrain');
  expect(memory[0].dense_finest_bytes).toBeGreaterThan(memory[0].tree_bytes);
});
