// Embedding a scene in another page: an iframe of embed.html, and the <octofield-scene> element.
import { expect, test, type Frame, type Page } from './guarded';
import { ELEMENT_PAGE_BUDGET, pageWeight } from '../scripts/page-weight.mjs';
import type { Scene } from '../web/src/engine/schema';
import { distinctColors, focusRings, fragment, linesUntilHidden, slowNetwork, stillObject } from './helpers';

async function frameOf(page: Page): Promise<Frame> {
  const handle = await page.locator('iframe#scene').elementHandle();
  const frame = (await handle!.contentFrame())!;
  await frame.waitForFunction(() => window.octofield !== undefined);
  await frame.evaluate(() => window.octofield.ready);
  return frame;
}

const frameSteps = (frame: Frame) => frame.evaluate(() => window.octofield.stats()?.steps ?? 0);
const elementSteps = (page: Page) =>
  page.evaluate(() => (document.querySelector('octofield-scene') as unknown as { stats: { steps: number } | null }).stats?.steps ?? 0);

test('a page with an iframe shows a running scene, which holds still out of view', async ({ page }) => {
  await page.goto('examples/iframe.html');
  const frame = await frameOf(page);
  await expect.poll(() => frameSteps(frame)).toBeGreaterThan(20);
  expect(distinctColors(await page.locator('iframe#scene').screenshot())).toBeGreaterThan(40);
  // Minimal chrome: a play button and a way out to the app, nothing else.
  await expect(frame.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect(frame.locator('.lil-gui')).toHaveCount(0);

  await page.locator('#end').scrollIntoViewIfNeeded();
  await page.waitForTimeout(500);
  const held = await frameSteps(frame);
  await page.waitForTimeout(1500);
  expect(await frameSteps(frame)).toBe(held);
  await page.locator('iframe#scene').scrollIntoViewIfNeeded();
  await expect.poll(() => frameSteps(frame)).toBeGreaterThan(held);
});

test('on a phone the iframe fits the page, its play button in reach, and the embed code fits too', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const page = await context.newPage();
  await page.goto('examples/iframe.html');
  const frame = await frameOf(page);
  const box = (await page.locator('iframe#scene').boundingBox())!;
  expect(box.x).toBeGreaterThanOrEqual(8);
  expect(box.x + box.width).toBeLessThanOrEqual(390 - 8);
  // Its shape kept: 640 x 360.
  expect(box.width / box.height).toBeCloseTo(640 / 360, 1);
  const pause = frame.getByRole('button', { name: 'Pause' });
  await expect(pause).toBeInViewport();
  // As tall as the app's buttons on a phone (they were 22 px, under WCAG 2.5.8's 24), and the
  // link to the app beside it.
  expect((await pause.boundingBox())!.height).toBeGreaterThanOrEqual(36);
  expect((await frame.getByRole('link').boundingBox())!.height).toBeGreaterThanOrEqual(36);
  await pause.tap();
  await expect(frame.getByRole('button', { name: 'Play' })).toBeVisible();
  // The app's embed code, copied on the phone and pasted into a page as narrow, fits it the same way.
  await page.goto('./?paused');
  await page.evaluate(() => window.octofield.ready);
  await page.getByRole('button', { name: 'More' }).tap();
  await page.getByRole('button', { name: 'Copy embed code' }).tap();
  await expect(page.getByRole('alert')).toHaveText('Embed code copied.');
  const code = await page.evaluate(() => navigator.clipboard.readText());
  await page.setContent(`<!doctype html><meta name="viewport" content="width=device-width"><body style="margin:0">${code}</body>`);
  const pasted = (await page.locator('iframe').boundingBox())!;
  expect(pasted.width).toBeLessThanOrEqual(390);
  expect(pasted.width / pasted.height).toBeCloseTo(640 / 400, 1);
  await context.close();
});

test('the embed does not start by itself for a reader who prefers reduced motion', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto('examples/iframe.html');
  const frame = await frameOf(page);
  await page.waitForTimeout(1500);
  expect(await frameSteps(frame)).toBe(0);
  await frame.getByRole('button', { name: 'Play' }).click();
  await expect.poll(() => frameSteps(frame)).toBeGreaterThan(0);
});

test('a page with <octofield-scene> shows a running scene and hears its events', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  await expect.poll(() => elementSteps(page)).toBeGreaterThan(20);
  await expect.poll(() => page.locator('#log').getAttribute('data-steps').then(Number)).toBeGreaterThan(0);
  expect(distinctColors(await page.locator('octofield-scene').screenshot())).toBeGreaterThan(40);
  const height = await page.locator('octofield-scene').evaluate((e) => e.getBoundingClientRect().height);
  expect(height).toBe(360);

  // A hidden tab holds the clock.
  await page.evaluate(() => {
    Object.defineProperty(document, 'visibilityState', { value: 'hidden', configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  await page.waitForTimeout(500);
  const held = await elementSteps(page);
  await page.waitForTimeout(1500);
  expect(await elementSteps(page)).toBe(held);
  await page.evaluate(() => {
    Object.defineProperty(document, 'visibilityState', { value: 'visible', configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  await expect.poll(() => elementSteps(page)).toBeGreaterThan(held);

  // Moved elsewhere in the page, it stops and starts again, a fresh scene in the same place.
  await page.evaluate(() => {
    const element = document.querySelector('octofield-scene')!;
    document.body.append(element);
  });
  await expect.poll(() => elementSteps(page)).toBeGreaterThan(0);
  await expect(page.locator('octofield-scene').locator('canvas')).toHaveCount(1);
  expect(errors).toEqual([]);
});

test('an element moved in the page while it loads says nothing of it and is ready in its new place; one taken out says nothing', async ({
  page,
}) => {
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  // A new element, given 50 ms (less than its scene takes to build) before it is moved or taken out.
  const tried = (move: boolean) =>
    page.evaluate(async (move) => {
      const heard: string[] = [];
      const element = document.createElement('octofield-scene') as HTMLElement & { whenReady(): Promise<void> };
      element.addEventListener('ready', () => heard.push('ready'));
      element.addEventListener('error', (e) => heard.push(`error: ${(e as unknown as CustomEvent<{ message: string }>).detail.message}`));
      document.body.append(element);
      const asked = element.whenReady();
      await new Promise((r) => setTimeout(r, 50));
      element.remove();
      if (move) document.body.append(element);
      const outcome = await asked.then(
        () => 'ready',
        (e: Error) => `rejected: ${e.message}`,
      );
      // Time for a late event to come.
      await new Promise((r) => setTimeout(r, 500));
      element.remove();
      return { heard, outcome };
    }, move);
  // It said "The scene could not start: the engine was stopped." in an `error` event, then ran.
  expect(await tried(true)).toEqual({ heard: ['ready'], outcome: 'ready' });
  expect(await tried(false)).toEqual({ heard: [], outcome: 'rejected: the element was taken out of the page before its scene ran' });
});

test('on a slow connection the element says how much of the engine has come', async ({ page }) => {
  await slowNetwork(page);
  await page.goto('examples/element.html');
  const seen = await linesUntilHidden(page, '.status', '.status', 'octofield-scene');
  const percents = seen.flatMap((line) => /^Downloading the engine… (\d+) %$/.exec(line)?.[1] ?? []).map(Number);
  expect(percents.filter((p) => p > 0 && p < 100).length, seen.join(' | ')).toBeGreaterThanOrEqual(5);
  expect(percents).toEqual([...percents].sort((a, b) => a - b));
  expect(Math.max(...percents)).toBeLessThanOrEqual(100);
  // Once it has all come, it says so while the module compiles and starts (it said 100 % for
  // seconds), before the scene is built.
  const last = seen.length - 1 - [...seen].reverse().findIndex((line) => line.startsWith('Downloading'));
  expect(seen[last + 1], seen.join(' | ')).toBe('Starting the engine…');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
});

test('the element takes a scene link, and a bad one a message, the scene before it going on', async ({ page }) => {
  // A scene of the app's, edited so it differs from the demo: N = 5.
  await page.goto('?paused');
  await page.evaluate(() => window.octofield.ready);
  const demo = (await page.evaluate(() => window.octofield.scene()))!;
  const edited = await page.evaluate(async () => {
    const s = window.octofield.scene()!;
    await window.octofield.load({ ...s, tree: { ...s.tree, max_per_leaf: 5 } });
    return window.octofield.scene();
  });
  const link = await page.evaluate(() => window.octofield.link());
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  const sceneOf = () => page.evaluate(() => (document.querySelector('octofield-scene') as unknown as { scene: unknown }).scene);
  await page.evaluate((l) => document.querySelector('octofield-scene')!.setAttribute('scene', l), link);
  await expect.poll(sceneOf).toEqual(edited);
  await page.evaluate(() => document.querySelector('octofield-scene')!.setAttribute('scene', '#s=garbage!!'));
  await expect(page.locator('octofield-scene').locator('.message')).toContainText(
    /could not be read \(the link is garbled.*\); the scene before it goes on\./,
  );
  // Once the element has done with the link, what runs is the edited scene, not the demo.
  const after = await page.evaluate(() =>
    (document.querySelector('octofield-scene') as unknown as { whenReady(): Promise<unknown> }).whenReady(),
  );
  expect(after).toEqual(edited);
  expect(edited).not.toEqual(demo);
});

test('a flight in an embed offers no turning of its camera, which rides with the airplane', async ({ page }) => {
  await page.goto('?paused');
  await page.evaluate(() => window.octofield.ready);
  await page.getByLabel('Scene', { exact: true }).selectOption({ label: 'Airplane through a canyon (Figure 5)' });
  await expect.poll(() => page.evaluate(() => window.octofield.view().objects.length)).toBe(1);
  const link = await page.evaluate(() => window.octofield.link());
  await page.goto(`embed.html?autoplay=0${link.slice(link.indexOf('#'))}`);
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
  const canvas = page.locator('canvas');
  // It said "Drag, or use the arrow keys, to orbit", and the wheel "Ctrl and scroll to zoom":
  // neither did anything to a camera that follows the airplane.
  await expect(canvas).toHaveAttribute('aria-label', /seen as the scene sets it.*it does not turn/);
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, 200);
  await page.waitForTimeout(300);
  await expect(page.getByText('Ctrl and scroll to zoom the scene')).toHaveCount(0);
  // The cloud's camera is the reader's: offered as before.
  await page.goto('embed.html?autoplay=0');
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
  await expect(page.locator('canvas')).toHaveAttribute('aria-label', /Drag, or use the arrow keys, to orbit/);
});

test('step(n) asked of an element before its scene runs waits for it, then takes the n steps', async ({ page }) => {
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  const steps = await page.evaluate(async () => {
    type El = HTMLElement & { step(n: number): Promise<void>; stats: { steps: number } | null };
    const element = document.createElement('octofield-scene') as El;
    document.body.append(element);
    // At once, as a page's script does after adding it (it was refused: "no scene is loaded").
    await element.step(5);
    return element.stats?.steps ?? null;
  });
  expect(steps).toBe(5);
});

test('an element whose drawing the browser takes back says so in its box and by its error event', async ({ page }) => {
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  const element = page.locator('octofield-scene');
  const heard = element.evaluate(
    (e) => new Promise<string>((done) => e.addEventListener('error', (ev) => done((ev as CustomEvent).detail.message))),
  );
  // What the browser does to the oldest of more than 16 contexts on a page.
  await element.evaluate((e) =>
    e.shadowRoot!.querySelector('canvas')!.getContext('webgl2')!.getExtension('WEBGL_lose_context')!.loseContext(),
  );
  const said = /This scene can no longer be drawn: the browser took back its drawing context.*Reload the page, or put fewer scenes on it\./;
  await expect(element.locator('.message')).toContainText(said);
  expect(await heard).toMatch(said);
});

test("the element's scene property takes a link, whenReady gives the scene, and an attribute it does not read is said", async ({
  page,
}) => {
  const warnings: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'warning') warnings.push(m.text());
  });
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  const element = page.locator('octofield-scene');
  type El = { scene: Scene | string | null; whenReady(): Promise<Scene | null> };
  const demo = await element.evaluate((e) => (e as unknown as El).whenReady());
  expect(demo).toEqual(await element.evaluate((e) => (e as unknown as El).scene));
  // Set to a link, as a framework sets a property: the attribute and the scene follow.
  const edited = { ...demo!, tree: { ...demo!.tree, max_per_leaf: 5 } };
  const link = fragment(JSON.stringify(edited));
  await element.evaluate((e, link) => {
    (e as unknown as El).scene = link;
  }, link);
  expect(await element.getAttribute('scene')).toBe(link);
  await expect.poll(() => element.evaluate((e) => (e as unknown as El).whenReady())).toEqual(edited);
  // A Scene object is refused by name, the scene kept.
  const refused = await element.evaluate((e, s) => {
    try {
      (e as unknown as El).scene = s;
      return 'taken';
    } catch (error) {
      return (error as Error).message;
    }
  }, demo);
  expect(refused).toBe("<octofield-scene>'s scene takes a link (from the app's Copy link, or its #s=… part), not a Scene");
  expect(await element.evaluate((e) => (e as unknown as El).scene)).toEqual(edited);
  // A typo: its name, what it reads, in the box and in the console.
  await page.evaluate(() => {
    const typo = document.createElement('octofield-scene');
    typo.setAttribute('contols', '');
    typo.setAttribute('data-note', 'mine');
    typo.className = 'wide';
    document.body.append(typo);
  });
  const said = 'The attribute "contols" is not read: it reads scene, autoplay, controls, overlay and height.';
  await expect(page.locator('octofield-scene').nth(1).locator('.message')).toContainText(said);
  expect(warnings).toContain(`<octofield-scene> ${said}`);
  // A typo and a height that is none: both are in the box (only the last one was).
  await page.evaluate(() => {
    const both = document.createElement('octofield-scene');
    both.setAttribute('contols', '');
    both.setAttribute('height', 'tall');
    document.body.append(both);
  });
  const box = page.locator('octofield-scene').nth(2).locator('.message');
  await expect(box).toContainText(said);
  await expect(box).toContainText('height="tall"');
});

test('the element\'s height is a length or a number of pixels, a height that is none is said, and autoplay="false" is off', async ({
  page,
}) => {
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  const element = page.locator('octofield-scene');
  const set = (name: string, value: string) => element.evaluate((e, [n, v]) => e.setAttribute(n, v), [name, value]);
  const height = () => element.evaluate((e) => e.getBoundingClientRect().height);
  // A number of pixels, as an iframe's height is written (the embed code's are).
  await set('height', '480');
  await expect.poll(height).toBe(480);
  await expect(element.locator('.message')).toBeHidden();
  await set('height', '20em');
  await expect.poll(height).toBe(20 * 16);
  // Not a height: said, and the box keeps the height it had, not 0 px (nor the default, 360).
  await set('height', 'tall');
  await expect(element.locator('.message')).toContainText(
    'height="tall" is not a height: give it a CSS length, such as 360px or 20em. The scene stays 20em tall.',
  );
  await expect.poll(height).toBe(20 * 16);
  // A share of a parent with no height of its own.
  await set('height', '50%');
  await expect(element.locator('.message')).toContainText('height="50%" makes a box 0 px tall here');
  // Said in the place of what was said of the height before, not beside it.
  await expect(element.locator('.message')).not.toContainText('height="tall"');
  await expect.poll(height).toBe(20 * 16);
  // Too tall to draw, in pixels or in another unit (it made a box 33,554,426 px tall).
  await set('height', '99999999');
  await expect(element.locator('.message')).toContainText('height="99999999" is taller than the 8192 px a scene is drawn in');
  await expect.poll(height).toBe(20 * 16);
  await set('height', '2000vh');
  await expect(element.locator('.message')).toContainText('height="2000vh" makes a box 16000 px tall here, more than the 8192 px');
  await expect.poll(height).toBe(20 * 16);
  // A height that is one takes away what was said of the last.
  await set('height', '20em');
  await expect(element.locator('.message')).toBeHidden();
  await expect.poll(height).toBe(20 * 16);
  await set('autoplay', 'false');
  const steps = await elementSteps(page);
  await page.waitForTimeout(1500);
  expect(await elementSteps(page)).toBeLessThanOrEqual(steps + 4);
});

test("the element keeps to its own box and reads left to right whatever the page's styles, and a move in the page runs on", async ({
  page,
}) => {
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  // A page that resets everything (the host became an inline box of nothing, and its canvas
  // covered the whole page), written right to left (its English read with the full stop first).
  await page.addStyleTag({ content: '* { all: unset }' });
  await page.evaluate(() => (document.documentElement.dir = 'rtl'));
  const element = page.locator('octofield-scene');
  const rect = (selector: string) => element.locator(selector).evaluate((e) => e.getBoundingClientRect().toJSON() as DOMRect);
  await expect.poll(async () => (await rect('canvas')).height).toBe(360);
  const [box, canvas] = [await rect('.box'), await rect('canvas')];
  expect(canvas.width).toBeLessThanOrEqual(box.width);
  expect(canvas.top).toBeGreaterThanOrEqual(box.top);
  expect(canvas.bottom).toBeLessThanOrEqual(box.bottom);
  const log = (await page.locator('#log').boundingBox())!;
  expect(log.y, "the page's text below the scene is not covered").toBeGreaterThanOrEqual(box.bottom - 1);
  await element.evaluate((e) => e.setAttribute('height', 'tall'));
  const message = element.locator('.message');
  await expect(message).toContainText('The scene stays 360px tall.');
  expect(await message.evaluate((e) => getComputedStyle(e).direction)).toBe('ltr');

  // Moved to another place of the page (taken out and put back at once): it runs on from the
  // step it was at (it started again from step 0).
  await element.evaluate((e) => (e as unknown as { pause(): void }).pause());
  await element.evaluate((e) => (e as unknown as { step(n: number): Promise<void> }).step(40));
  const before = await elementSteps(page);
  expect(before).toBeGreaterThanOrEqual(40);
  await page.evaluate(() => document.querySelector('main')!.prepend(document.querySelector('octofield-scene')!));
  await page.waitForTimeout(500);
  expect(await elementSteps(page)).toBe(before);
  // Taken out and put back later, it starts again.
  await page.evaluate(async () => {
    const e = document.querySelector('octofield-scene')!;
    e.remove();
    await new Promise((r) => setTimeout(r, 300));
    document.querySelector('main')!.append(e);
    await (e as unknown as { whenReady(): Promise<void> }).whenReady();
  });
  expect(await elementSteps(page)).toBeLessThan(before);
});

test('the element with controls: its button pauses and plays, and replays the scene once the cloud has left', async ({ page }) => {
  // The demo in a gale that lifts the cloud off the terrain within a few seconds.
  await page.goto('?paused');
  await page.evaluate(() => window.octofield.ready);
  const demo = (await page.evaluate(() => window.octofield.scene()))!;
  const gale: Scene = { ...demo, fields: [...demo.fields, { kind: 'wind', acceleration: [-600, 600, 0], region: null }] };
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  const element = page.locator('octofield-scene');
  await element.evaluate((e) => {
    const w = window as unknown as { ended: number };
    w.ended = 0;
    e.addEventListener('ended', () => w.ended++);
  });
  const ended = () => page.evaluate(() => (window as unknown as { ended: number }).ended);
  const stats = () => element.evaluate((e) => (e as unknown as { stats: { over_terrain: number; steps: number } }).stats);
  await element.evaluate((e, link) => e.setAttribute('scene', link), fragment(JSON.stringify(gale)));
  await expect.poll(() => element.evaluate((e) => (e as unknown as { scene: Scene }).scene.fields.length)).toBe(gale.fields.length);
  const button = element.getByRole('button');
  await expect(button).toHaveText('Pause');
  // Pressed as a reader would: the clock holds, then runs again.
  const box = (await button.boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await expect(button).toHaveText('Play');
  const held = await elementSteps(page);
  await page.waitForTimeout(1000);
  expect(await elementSteps(page)).toBe(held);
  await button.focus();
  await page.keyboard.press('Enter');
  await expect(button).toHaveText(/Pause|Replay/);
  await expect.poll(ended, { timeout: 60_000 }).toBe(1);
  await expect(button).toHaveText('Replay');
  await expect(page.locator('#log')).toHaveText('Everything has left the terrain: Replay shows it again.');
  expect((await stats()).over_terrain).toBe(0);
  // The clock stopped: nothing is left to watch.
  await page.waitForTimeout(500);
  const over = await elementSteps(page);
  await page.waitForTimeout(1000);
  expect(await elementSteps(page)).toBe(over);
  await page.keyboard.press('Enter');
  // From the first step again, the cloud back over the terrain, and running.
  await expect.poll(async () => (await stats()).over_terrain).toBeGreaterThan(0);
  const again = await elementSteps(page);
  expect(again).toBeLessThan(over);
  await expect.poll(() => elementSteps(page)).toBeGreaterThan(again);
  // It ends again, and says so again.
  await expect.poll(ended, { timeout: 60_000 }).toBe(2);
  await expect(button).toHaveText('Replay');
});

test('an embed asked for an overlay too large to draw says so', async ({ page }) => {
  await page.goto('./?paused');
  await page.evaluate(() => window.octofield.ready);
  const scene = (await page.evaluate(() => window.octofield.scene()))!;
  // N = 1 over a 513 x 513 terrain: every one of its half a million triangles gets leaves of its own.
  const dense = { ...scene, terrain: { ...scene.terrain, resolution: 513 }, tree: { ...scene.tree, max_per_leaf: 1, max_depth: 10 } };
  await page.goto(`embed.html?overlay=1&autoplay=0${fragment(JSON.stringify(dense))}`);
  await page.evaluate(() => window.octofield.ready);
  expect((await page.evaluate(() => window.octofield.stats()))!.terrain_leaves).toBeGreaterThan(300_000);
  await expect(page.getByRole('alert')).toContainText('too many leaves to draw');
  expect(await page.evaluate(() => window.octofield.view().overlayBoxes)).toBe(0);
});

test('embed.html takes its scene from ?scene= and ?s= too, and says what in its address it does not take', async ({ page }) => {
  await page.goto('./?paused');
  await page.evaluate(() => window.octofield.ready);
  const scene = (await page.evaluate(() => window.octofield.scene()))!;
  const canyon = { ...scene, terrain: { ...scene.terrain, preset: 'canyon' as const } };
  const open = async (address: string) => {
    await page.goto(address);
    await page.evaluate(() => window.octofield.ready);
  };
  // The scene as ?scene= (a fragment, as the element's attribute takes), the overlay as "yes".
  await open(`embed.html?overlay=yes&autoplay=0&scene=${encodeURIComponent(fragment(JSON.stringify(canyon)))}`);
  expect((await page.evaluate(() => window.octofield.scene()))!.terrain.preset).toBe('canyon');
  await expect.poll(() => page.evaluate(() => window.octofield.view().overlayBoxes)).toBeGreaterThan(0);
  await expect(page.getByRole('alert')).toBeHidden();
  // Its link to the app opens that scene.
  const href = (await page.getByRole('link').first().getAttribute('href'))!;
  expect(new URL(href).hash).toBe(fragment(JSON.stringify(canyon)));
  // A scene that is not a link, a parameter it does not know, a value it does not read: each said.
  await open('embed.html?scene=garbage&autplay=0&overlay=maybe');
  const alert = page.getByRole('alert');
  const said = async () => (await alert.textContent())!;
  await expect(alert).toContainText("The scene's link (garbage) has no scene in it");
  expect(await said()).toContain(
    '?autplay is not known: embed.html takes ?autoplay=0, ?overlay=1 and ?scene= (a scene link), or ?s= as the app does',
  );
  expect(await said()).toContain('?overlay=maybe is not read: overlay is 1 or 0.');
  // Each once: the link's message does not say the address's again.
  expect((await said()).split('?overlay=maybe is not read').length - 1).toBe(1);
  expect((await page.evaluate(() => window.octofield.scene()))!.terrain.preset).toBe(scene.terrain.preset);

  // A parameter given twice, or a scene that is empty, is said too (autoplay played unsaid).
  await open('embed.html?autoplay&autoplay=0&scene=');
  await expect(alert).toBeVisible();
  expect(await said()).toContain('?autoplay is given 2 times: the first, ?autoplay, is read.');
  expect(await said()).toContain('?scene= is empty: this is the cloud demo.');
  // And the app's own way of a scene in the query, ?s=, opens it here too.
  await open(`embed.html?autoplay=0&${fragment(JSON.stringify(canyon)).slice(1)}`);
  expect((await page.evaluate(() => window.octofield.scene()))!.terrain.preset).toBe('canyon');
  await expect(alert).toBeHidden();
});

test('scene links set one after another on the element load in turn, and the last one stays', async ({ page, baseURL }) => {
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  const element = page.locator('octofield-scene');
  const sceneOf = () => element.evaluate((e) => (e as unknown as { scene: Scene }).scene);
  const demo = await sceneOf();
  // The first link's model is slow to come; the second link has none and would be built first.
  const withModel: Scene = {
    ...demo,
    objects: [stillObject('Box', { kind: 'imported', name: 'box.glb', url: `${baseURL}models/box.glb` }, [20, 6, 0])],
  };
  const edited: Scene = { ...demo, tree: { ...demo.tree, max_per_leaf: 5 } };
  await page.route('**/models/box.glb', async (route) => {
    await new Promise((resolve) => setTimeout(resolve, 1500));
    // The element may have given up on it meanwhile.
    await route.continue().catch(() => undefined);
  });
  const asked = page.waitForRequest('**/models/box.glb');
  await element.evaluate((e, link) => e.setAttribute('scene', link), fragment(JSON.stringify(withModel)));
  // The first runs while its model comes; the second is set while the model is under way,
  // and stops that fetch.
  await asked;
  await expect.poll(async () => (await sceneOf()).objects.length).toBe(1);
  await element.evaluate((e, link) => e.setAttribute('scene', link), fragment(JSON.stringify(edited)));
  await expect.poll(sceneOf).toEqual(edited);
  // Still the last one asked for, once the first one's model would have come.
  await page.waitForTimeout(2500);
  await element.evaluate((e) => (e as unknown as { step(n: number): Promise<void> }).step(1));
  expect(await sceneOf()).toEqual(edited);
});

test(`a page with one element costs at most ${ELEMENT_PAGE_BUDGET / 1024} KiB gzipped`, async ({ browser, baseURL }) => {
  const { total, files } = await pageWeight(browser, `${baseURL}examples/element.html`, () =>
    customElements
      .whenDefined('octofield-scene')
      .then(() => (document.querySelector('octofield-scene') as unknown as { whenReady(): Promise<void> }).whenReady()),
  );
  // The library, its worker and the WASM module are separate files, all of them fetched.
  expect(files.map(([url]) => url.replace(/-[\w-]{8}\./, '.'))).toEqual(
    expect.arrayContaining([
      expect.stringMatching(/lib\/octofield-scene\.js$/),
      expect.stringMatching(/lib\/assets\/worker\.js$/),
      expect.stringMatching(/lib\/assets\/octofield_bg\.wasm$/),
    ]),
  );
  expect(total).toBeLessThanOrEqual(ELEMENT_PAGE_BUDGET);
});

test('every stop of the keyboard in the embed page and the element shows its focus, by 3:1 or more', async ({ page }) => {
  await page.goto('embed.html?autoplay=0');
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
  const embed = await focusRings(page);
  expect(embed.stops).toBeGreaterThanOrEqual(3);
  expect(embed.weak).toEqual([]);
  await page.goto('examples/element.html');
  await expect(page.locator('#log')).toHaveText('The scene is running.');
  const element = await focusRings(page);
  expect(element.stops).toBeGreaterThanOrEqual(1);
  expect(element.weak).toEqual([]);
});
