// Every page a person opens, checked by axe-core (run from node_modules, nothing fetched): no
// serious or critical violations; and the example pages a docs writer copies ask the site for nothing it lacks.
import { expect, type Page, test } from './guarded';
import { typePoint, violations } from './helpers';

test('the app has no accessibility violations, of any impact (minor ones too)', async ({ page }) => {
  await page.goto('./?paused');
  await page.evaluate(() => window.octofield.ready);
  expect(await violations(page)).toEqual([]);
});

test('the app with the inspector open on a point, the plots and the memory shown, has none', async ({ page }) => {
  await page.goto('./?paused');
  await page.evaluate(() => window.octofield.ready);
  await page.getByRole('button', { name: 'Inspect', exact: true }).click();
  const card = page.getByRole('region', { name: 'Inspector' });
  await typePoint(card, ['0', '10', '0']);
  await card.getByRole('button', { name: 'Inspect', exact: true }).click();
  await expect(card.getByRole('status')).toContainText('Inspected (0.00, 10.0, 0.00)');
  await page.getByText('Plots over time').click();
  await expect(page.locator('.plots canvas')).toHaveCount(4);
  await page.getByText('Memory beside dense grids').click();
  await expect(page.locator('.memory-table tbody tr')).toHaveCount(1);
  expect(await violations(page)).toEqual([]);
});

test("the teaching view has none, in each of the paper's figures and with the probe out", async ({ page }) => {
  await page.goto('quadtree.html');
  await page.evaluate(() => window.octofieldFigure.ready);
  for (const figure of ['Figure 1', 'Figure 2', 'Figure 3']) {
    await page.getByRole('button', { name: figure, exact: true }).click();
    expect(await violations(page), figure).toEqual([]);
  }
  await page.getByLabel('Probe').check();
  await page.getByRole('button', { name: 'Level ▶' }).click();
  expect(await violations(page), 'with the probe, stepping through').toEqual([]);
});

test('the embed page has none', async ({ page }) => {
  await page.goto('embed.html?autoplay=0');
  await page.evaluate(() => window.octofield.ready);
  expect(await violations(page)).toEqual([]);
});

/** What the site answers when a browser asks for the page's icon: its `<link rel="icon">`, or
 * `/favicon.ico` for a page without one (headless Chromium asks for neither, so it is fetched here). */
async function iconStatus(page: Page): Promise<number> {
  const href = await page.evaluate(
    () => document.querySelector<HTMLLinkElement>('link[rel~="icon"]')?.href ?? new URL('/favicon.ico', location.href).href,
  );
  return (await page.request.get(href)).status();
}

test('the bench page has none as it starts', async ({ page }) => {
  await page.goto('bench.html');
  await expect(page.getByRole('status')).toHaveText(/Running the benchmark scene/);
  expect(await violations(page)).toEqual([]);
});

test('the example pages have none, with what they embed, and ask for nothing the site lacks', async ({ page }) => {
  const missing: string[] = [];
  page.on('response', (response) => {
    if (response.status() >= 400) missing.push(`${response.status()} ${response.url()}`);
  });
  // The folder's own page lists them (a host would otherwise answer with its 404, or, as
  // Vite's preview did, with the app's page, whose files are not there).
  await page.goto('examples/');
  expect(await violations(page), 'examples/').toEqual([]);
  // An address of nothing is not found, as on a static host, not answered with the app's page.
  expect((await page.request.get('models/missing.glb')).status()).toBe(404);
  await page.getByRole('link', { name: 'The <octofield-scene> element' }).click();
  await expect(page).toHaveURL(/examples\/element\.html$/);
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  expect(await violations(page), 'element.html').toEqual([]);
  expect(await iconStatus(page), "element.html's icon").toBe(200);
  await page.goto('examples/iframe.html');
  const frame = page.frames().find((f) => f.url().includes('embed.html'))!;
  await frame.waitForFunction(() => window.octofield !== undefined);
  await frame.evaluate(() => window.octofield.ready);
  expect(await violations(page), 'iframe.html').toEqual([]);
  expect(await violations(frame), 'its frame').toEqual([]);
  expect(await iconStatus(page), "iframe.html's icon").toBe(200);
  expect(missing).toEqual([]);
});
