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

/** The font sizes of the elements `selectors` pick (the first of each), in px. */
function fontSizes(page: Page, selectors: string[]): Promise<number[]> {
  return page.evaluate((all) => all.map((s) => Number.parseFloat(getComputedStyle(document.querySelector(s)!).fontSize)), selectors);
}

test("a reader's own text size (their browser's default) sizes every page's words, and no page grows wider than its window", async ({
  page,
}) => {
  // What a reader sets in the browser's settings: the default font size, which px sizes ignore.
  const cdp = await page.context().newCDPSession(page);
  const pages = [
    {
      url: './?paused',
      ready: () => window.octofield.ready,
      text: ['.toolbar button', '.timeline .clock', '.panel .lil-controller .lil-name', '.legend summary'],
    },
    {
      url: 'quadtree.html',
      ready: () => window.octofieldFigure.ready,
      text: ['.teach header h1', '.explain', 'aside label', 'aside button'],
    },
    { url: 'embed.html?autoplay=0', ready: () => window.octofield.ready, text: ['.corner'] },
  ];
  for (const { url, ready, text } of pages) {
    const sizes: number[][] = [];
    for (const standard of [16, 24]) {
      await cdp.send('Page.setFontSizes', { fontSizes: { standard, fixed: 13 } });
      await page.goto(url);
      await page.evaluate(ready);
      sizes.push(await fontSizes(page, text));
      // Larger words wrap: the page grows no wider than the window.
      const wide = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      expect(wide, `${url} at ${standard} px`).toBeLessThanOrEqual(0);
    }
    // Each by half again, as the reader's setting is (to rounding).
    for (const [k, size] of sizes[1].entries()) expect(size / sizes[0][k], `${url}: ${text[k]}`).toBeCloseTo(1.5, 1);
  }
  expect(await violations(page)).toEqual([]);
});

test('Escape dismisses a message, on the app and on the teaching page, and leaves the focus where it was', async ({ page }) => {
  // The app, opened with a parameter it does not read: a message says so.
  await page.goto('./?paused&zoom=2');
  await page.evaluate(() => window.octofield.ready);
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('zoom');
  const play = page.getByRole('button', { name: 'Play', exact: true });
  await play.focus();
  await page.keyboard.press('Escape');
  await expect(alert).toBeHidden();
  await expect(play).toBeFocused();
  // The teaching page, opened with a link it cannot read.
  await page.goto('quadtree.html#garbage%%%');
  await page.waitForFunction(() => window.octofieldFigure !== undefined);
  await page.evaluate(() => window.octofieldFigure.ready);
  await expect(alert).toContainText('could not be read');
  await page.keyboard.press('Tab');
  const focused = await page.evaluate(() => document.activeElement?.outerHTML);
  await page.keyboard.press('Escape');
  await expect(alert).toBeHidden();
  expect(await page.evaluate(() => document.activeElement?.outerHTML)).toBe(focused);
});
