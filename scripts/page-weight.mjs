// What a reader downloads for a page of the built site: every response the page and its
// workers receive until it is ready, each gzipped (zlib's default level, as static hosts
// compress). `npm run bench` prints it for a page with one <octofield-scene>, and
// tests/embed.spec.ts holds it to the budget below.
import { gzipSync } from 'node:zlib';

/** The most a docs page with one <octofield-scene> may cost, gzipped. */
export const ELEMENT_PAGE_BUDGET = 400 * 1024;

/**
 * Opens `url` in a fresh context of `browser`, waits for `ready` (a function evaluated in the
 * page that resolves when the page is running) and returns the gzipped bytes of every response
 * by URL, and their total.
 */
export async function pageWeight(browser, url, ready) {
  const context = await browser.newContext();
  const bodies = [];
  context.on('response', (response) =>
    bodies.push(
      response.body().then(
        (b) => [response.url(), gzipSync(b).length],
        () => [response.url(), 0],
      ),
    ),
  );
  try {
    const page = await context.newPage();
    await page.goto(url);
    await page.evaluate(ready);
    const files = await Promise.all(bodies);
    return { files, total: files.reduce((sum, [, bytes]) => sum + bytes, 0) };
  } finally {
    await context.close();
  }
}
