// How long the app takes to draw a frame of the default scene, for several builds in one run:
//   node scripts/frame-time.mjs http://localhost:4383/ http://localhost:4384/
//   node scripts/frame-time.mjs http://localhost:4383/embed.html http://localhost:4384/embed.html
// Each URL is a page of a served build (`npx vite preview --port N` in its checkout): the app,
// or embed.html, whose canvas fills the window whatever the app's layout. In the same
// Chromium, with the tests' flags (software rendering under swiftshader), at 1280 x 800, the
// cloud demo plays while the page records the time between animation frames: the app draws one
// picture a frame while the cloud moves, so that is the cost of drawing it. The builds take
// turns, several rounds, so that a machine that slows down or speeds up is fair to each.
import { chromium } from 'playwright';
import { chromiumArgs, executablePath } from './chromium.mjs';

const urls = process.argv.slice(2);
if (urls.length === 0) {
  console.error('usage: node scripts/frame-time.mjs URL [URL ...]');
  process.exit(1);
}
const ROUNDS = Number(process.env.ROUNDS || 3);
const WARM_UP_MS = 1500;
const MEASURE_MS = 6000;

const browser = await chromium.launch({
  executablePath,
  args: chromiumArgs,
});

/** Milliseconds between animation frames while the default scene plays, from fresh storage. */
async function measure(url) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  await page.goto(`${url}?paused`);
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
  const frames = await page.evaluate(
    ({ warmUp, span }) =>
      new Promise((resolve) => {
        window.octofield.play();
        const gaps = [];
        const start = performance.now();
        let last = start;
        const tick = (now) => {
          if (now - start > warmUp) gaps.push(now - last);
          last = now;
          if (now - start < warmUp + span) requestAnimationFrame(tick);
          else resolve(gaps);
        };
        requestAnimationFrame(tick);
      }),
    { warmUp: WARM_UP_MS, span: MEASURE_MS },
  );
  await context.close();
  return frames;
}

const results = new Map(urls.map((u) => [u, []]));
for (let round = 0; round < ROUNDS; round++) {
  for (const url of urls) results.get(url).push(...(await measure(url)));
}
await browser.close();
for (const [url, gaps] of results) {
  gaps.sort((a, b) => a - b);
  const mean = gaps.reduce((a, b) => a + b, 0) / gaps.length;
  const at = (f) => gaps[Math.floor((gaps.length - 1) * f)];
  console.log(
    `${url}  ${gaps.length} frames  median ${at(0.5).toFixed(1)} ms  mean ${mean.toFixed(1)} ms  90th percentile ${at(0.9).toFixed(1)} ms`,
  );
}
