// The app on a phone and on a desktop: every action in reach of a finger or a pointer, nothing
// covering anything, each working when tapped or clicked.
import { expect, test, type Locator, type Page } from './guarded';
import { centreIsItself, keepScreenshot, open, setNumber, skyPixels, typePoint } from './helpers';

const VIEWPORTS = [
  { name: 'phone', width: 390, height: 844, touch: true },
  { name: 'desktop', width: 1280, height: 800, touch: false },
];

/** The folders of the panel in the cloud demo, in order. */
const FOLDERS = [
  'Terrain',
  'Octree field (section 3)',
  'Uniform fields',
  'Collision guard (beyond the paper)',
  'Cloud',
  'View',
  'Edit the scene',
  'Your model (.glb, .gltf)',
];

const clock = (page: Page) => page.locator('.timeline .clock');
const steps = async (page: Page) => (await page.evaluate(() => window.octofield.stats()))!.steps;

for (const viewport of VIEWPORTS) {
  test.describe(`at ${viewport.width}x${viewport.height}`, () => {
    test.use({ viewport: { width: viewport.width, height: viewport.height }, hasTouch: viewport.touch, isMobile: viewport.touch });

    /** A tap on a phone, a click on a desktop, after checking that it is there to be hit. */
    const press = async (target: Locator) => {
      await expect(target).toBeVisible();
      expect(await centreIsItself(target), `${await target.textContent()} is covered or off the page`).toBe(true);
      await (viewport.touch ? target.tap() : target.click());
    };

    test("the Selected menu shows the chosen field's whole label, on as many lines as it takes", async ({ page }) => {
      await open(page);
      if (viewport.touch) await press(page.getByRole('banner').getByRole('button', { name: 'Controls', exact: true }));
      const folder = page.locator('.panel button.lil-title', { hasText: 'Edit the scene' });
      if ((await folder.getAttribute('aria-expanded')) === 'false') await press(folder);
      const label = 'Wind field 2: 12.0 units/s² towards −x, everywhere';
      const menu = page.getByLabel('Selected', { exact: true });
      await menu.selectOption({ label });
      const shown = page.locator('.panel .lil-controller', { has: menu }).locator('.lil-display');
      await expect(shown).toHaveText(label);
      // None of it is cut off: the box holds all of its text.
      const cut = await shown.evaluate((e) => e.scrollWidth > e.clientWidth + 1 || e.scrollHeight > e.clientHeight + 1);
      expect(cut, 'the chosen label is cut off').toBe(false);
      // The menu opens from anywhere on the text: the select covers it all, within the panel.
      const [text, select, panel] = [await shown.boundingBox(), await menu.boundingBox(), await page.locator('.panel').boundingBox()];
      expect(select!.height).toBeGreaterThanOrEqual(text!.height - 1);
      expect(select!.x + select!.width).toBeLessThanOrEqual(panel!.x + panel!.width + 1);
      keepScreenshot(`selected-menu-${viewport.name}`, await page.locator('.panel .lil-controller', { has: menu }).screenshot());
    });

    test('every toolbar action is in view, uncovered, and works', async ({ page, context }) => {
      await context.grantPermissions(['clipboard-read', 'clipboard-write']);
      await open(page);
      const button = (name: string) => page.getByRole('banner').getByRole('button', { name, exact: true });
      // The toolbar never runs off the side of the page.
      const toolbar = await page.getByRole('banner').boundingBox();
      expect(toolbar!.x + toolbar!.width).toBeLessThanOrEqual(viewport.width);

      await expect(clock(page)).toHaveText(/^Step 0 · 0\.0 s$/);
      await press(button('Play'));
      await expect(button('Pause')).toBeVisible();
      await expect.poll(() => steps(page)).toBeGreaterThan(0);
      await press(button('Pause'));
      await expect(button('Play')).toBeVisible();
      // No step left in flight: the count is settled.
      await page.evaluate(() => window.octofield.step(0));

      const before = await steps(page);
      await press(page.getByRole('button', { name: /^Step/ }));
      await expect.poll(() => steps(page)).toBe(before + 30);
      // The scene's own step (1/60 s as the core keeps it), so that a count like 123 rounds as
      // the timeline rounds it.
      const dt = (await page.evaluate(() => window.octofield.scene()))!.step.dt;
      await expect(clock(page)).toHaveText(`Step ${before + 30} · ${((before + 30) * dt).toFixed(1)} s`);

      await press(button('Reset'));
      await expect(clock(page)).toHaveText('Step 0 · 0.0 s');

      // An edit, for Undo and Redo to work on: the wind, typed in the panel.
      if (viewport.touch) await press(button('Controls'));
      const forces = page.locator('.panel button.lil-title', { hasText: 'Uniform fields' });
      if ((await forces.getAttribute('aria-expanded')) === 'false') await press(forces);
      await setNumber(page, 'Wind x', '-5');
      await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.fields[1].acceleration[0]).toBe(-5);
      if (viewport.touch) await press(button('Controls'));
      // On a phone the toolbar is two rows, the less used actions behind More.
      if (viewport.touch) {
        const rows = (await page.getByRole('banner').boundingBox())!.height;
        expect(rows, 'the toolbar is more than two rows high').toBeLessThan(2 * 48);
        await expect(button('Undo')).toBeHidden();
        await press(button('More'));
        await expect(button('More')).toHaveAttribute('aria-expanded', 'true');
      }
      await press(button('Undo'));
      await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.fields[1].acceleration[0]).toBe(-12);
      await press(button('Redo'));
      await expect.poll(async () => (await page.evaluate(() => window.octofield.scene()))!.fields[1].acceleration[0]).toBe(-5);

      await press(button('Copy link'));
      await expect(page.getByRole('alert')).toHaveText('Link copied.');
      expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(await page.evaluate(() => window.octofield.link()));
      await press(button('Copy embed code'));
      await expect(page.getByRole('alert')).toHaveText('Embed code copied.');
      expect(await page.evaluate(() => navigator.clipboard.readText())).toMatch(/^<iframe src="[^"]*embed\.html#s=/);
      if (viewport.touch) {
        // Escape puts what More showed away again.
        await page.keyboard.press('Escape');
        await expect(button('More')).toHaveAttribute('aria-expanded', 'false');
        await expect(button('Undo')).toBeHidden();
        await press(button('More'));
      }

      await press(page.getByRole('banner').getByRole('link', { name: 'The 2D figures' }));
      await expect(page).toHaveURL(/quadtree\.html/);
    });

    test('every panel folder is in view, uncovered, and opens and closes', async ({ page }) => {
      await open(page);
      const panel = page.getByRole('complementary', { name: 'Controls' });
      if (viewport.touch) {
        // The drawer is shut, and covers nothing, until Controls opens it.
        await expect(panel).not.toBeInViewport();
        await press(page.getByRole('button', { name: 'Controls' }));
        await expect(page.getByRole('button', { name: 'Controls' })).toHaveAttribute('aria-expanded', 'true');
      }
      await expect(panel).toBeInViewport();
      const titles = panel.locator('button.lil-title:visible');
      await expect(titles).toHaveText(FOLDERS);
      for (const name of FOLDERS) {
        const title = panel.locator('button.lil-title', { hasText: name });
        const open = await title.getAttribute('aria-expanded');
        await press(title);
        await expect(title).toHaveAttribute('aria-expanded', open === 'true' ? 'false' : 'true');
        await press(title);
        await expect(title).toHaveAttribute('aria-expanded', String(open));
      }
      if (viewport.touch) {
        await press(page.getByRole('button', { name: 'Controls' }));
        await expect(panel).not.toBeInViewport();
      }
    });

    test('the HUD cards leave the view room: one at a time on a phone, and none over the inspector', async ({ page }) => {
      await open(page);
      const card = (name: RegExp) => page.locator('.hud details', { has: page.locator('summary', { hasText: name }) });
      const [legend, stats] = [card(/^Legend/), card(/^Statistics/)];
      if (!(await legend.evaluate((d) => (d as HTMLDetailsElement).open))) await press(legend.locator('summary'));
      await expect(legend).toHaveAttribute('open');
      await press(stats.locator('summary'));
      await expect(stats).toHaveAttribute('open');
      if (viewport.touch) {
        await expect(legend, 'opening Statistics closes the Legend').not.toHaveAttribute('open');
        await press(page.getByRole('banner').getByRole('button', { name: 'Inspect', exact: true }));
        await expect(page.getByRole('region', { name: 'Inspector' })).toBeInViewport();
        await expect(stats, "the inspector's card closes the cards over the view").not.toHaveAttribute('open');
      } else {
        await expect(legend, 'on a desktop both stay open').toHaveAttribute('open');
      }
    });

    test("the inspector's labels stay in the view, clear of one another and of the cards over it, and its card clear of the point", async ({
      page,
    }) => {
      await open(page);
      await press(page.getByRole('banner').getByRole('button', { name: 'Inspect', exact: true }));
      // A finger taps, a mouse clicks.
      const hint = page.getByRole('region', { name: 'Inspector' }).locator('.hint');
      await expect(hint).toHaveText(
        viewport.touch ? /^Tap the terrain, .*; tap a moving object/ : /^Click the terrain, .*; click a moving object/,
      );
      // The point the camera looks at, where the view's middle meets the terrain: on a phone
      // the sum's label went past the view's left edge, the leaf's past its right, and
      // gravity's under the card; on a desktop the leaf's went under the card.
      const target = await page.evaluate(() => window.octofield.view().camera.target);
      const at = (await page.evaluate((p) => window.octofield.project(p), target))!;
      await (viewport.touch ? page.touchscreen.tap(at[0], at[1]) : page.mouse.click(at[0], at[1]));
      await expect.poll(async () => (await page.evaluate(() => window.octofield.inspector()))?.labels.length ?? 0).toBeGreaterThan(3);
      /** Every label in the view and clear of the others and of the cards over the view. */
      const check = async (when: string) => {
        await page.waitForTimeout(300);
        const labels = (await page.evaluate(() => window.octofield.inspector()))!.labels;
        // Each label's box on the page, from where its point projects and where the sprite sits
        // against it (its centre's place, across its size).
        const rects = [];
        for (const l of labels) {
          const [x, y] = (await page.evaluate((p) => window.octofield.project(p), l.at))!;
          const [cx, cy] = l.center;
          rects.push({
            text: l.text,
            left: x - cx * l.width,
            right: x + (1 - cx) * l.width,
            top: y - (1 - cy) * l.height,
            bottom: y + cy * l.height,
          });
        }
        const view = (await page.locator('.viewport canvas').boundingBox())!;
        const over = await page.locator('.inspect-card, .hud > :visible').evaluateAll((elements) =>
          elements.map((e) => {
            const r = e.getBoundingClientRect();
            return { text: e.className, left: r.left, right: r.right, top: r.top, bottom: r.bottom };
          }),
        );
        type Box = { text: string; left: number; right: number; top: number; bottom: number };
        const apart = (a: Box, b: Box) =>
          a.right <= b.left + 0.5 || b.right <= a.left + 0.5 || a.bottom <= b.top + 0.5 || b.bottom <= a.top + 0.5;
        for (const [i, r] of rects.entries()) {
          expect(r.left, `${r.text} within the view, ${when}`).toBeGreaterThanOrEqual(view.x - 0.5);
          expect(r.right, `${r.text} within the view, ${when}`).toBeLessThanOrEqual(view.x + view.width + 0.5);
          expect(r.top, `${r.text} within the view, ${when}`).toBeGreaterThanOrEqual(view.y - 0.5);
          expect(r.bottom, `${r.text} within the view, ${when}`).toBeLessThanOrEqual(view.y + view.height + 0.5);
          for (const o of over) expect(apart(r, o), `${r.text} under ${o.text}, ${when}`).toBe(true);
          for (const other of rects.slice(i + 1)) expect(apart(r, other), `${r.text} over ${other.text}, ${when}`).toBe(true);
        }
      };
      await check('inspected');
      const shown = (await page.evaluate(() => window.octofield.inspector()))!.labels.map((l) => l.text);
      expect(
        shown.some((text) => text.startsWith('resultant')),
        `the sum's label among ${shown.join(', ')}`,
      ).toBe(true);
      // A HUD card opened over the view: the labels make way for it.
      await press(page.locator('.hud summary', { hasText: /^Statistics/ }));
      await check('with Statistics open');
      keepScreenshot(`inspector-labels-${viewport.name}`, await page.screenshot());

      // A point low in the view, which the card just opened leaves in sight: the card keeps
      // clear of it as it fills (on a phone its sheet at the bottom grew over it), and of a
      // point higher up after it.
      await press(page.locator('.hud summary', { hasText: /^Statistics/ }));
      const view = (await page.locator('.viewport canvas').boundingBox())!;
      const card = page.getByRole('region', { name: 'Inspector' });
      for (const down of [0.7, 0.45]) {
        await press(card.getByRole('button', { name: 'Close the inspector' }));
        await press(page.getByRole('banner').getByRole('button', { name: 'Inspect', exact: true }));
        const [x, y] = [view.x + view.width / 2, view.y + view.height * down];
        expect(await page.evaluate(([x, y]) => document.elementFromPoint(x, y)?.tagName, [x, y]), 'the point is in sight').toBe('CANVAS');
        await (viewport.touch ? page.touchscreen.tap(x, y) : page.mouse.click(x, y));
        await expect.poll(async () => (await page.evaluate(() => window.octofield.inspector()))?.kind).toBe('point');
        await page.waitForTimeout(300);
        const r = (await card.boundingBox())!;
        const covered = x >= r.x && x <= r.x + r.width && y >= r.y && y <= r.y + r.height;
        expect(covered, `the card covers the point ${down} of the way down`).toBe(false);
        // The terrain tapped is drawn there, the view drawn again (a step) with the card where
        // it is now: with the card opaque at the top, Chromium drew nothing of the view below a
        // line across it, the point tapped included.
        await page.evaluate(() => window.octofield.step(1));
        await page.waitForTimeout(300);
        const undrawn = await skyPixels(page, { x: x - 2, y: y - 2, width: 5, height: 5 });
        // (A line of the overlay across it may be the sky's colours: a few, not all.)
        expect(undrawn, `pixels of the 25 around the point tapped ${down} of the way down left undrawn`).toBeLessThanOrEqual(5);
      }
    });

    test('the inspector opens from the toolbar, covers none of the controls, and closes', async ({ page }) => {
      await open(page);
      const inspect = page.getByRole('banner').getByRole('button', { name: 'Inspect', exact: true });
      await press(inspect);
      const card = page.getByRole('region', { name: 'Inspector' });
      await expect(card).toBeInViewport();
      // Its point to type starts as the one the camera looks at, to a thousandth (the fields
      // were empty, with nothing to say what a point of this scene is).
      const target = (await page.evaluate(() => window.octofield.view())).camera.target;
      for (const [a, axis] of ['x', 'y', 'z'].entries()) {
        await expect(card.getByLabel(axis, { exact: true })).toHaveValue(String(Math.round(target[a] * 1000) / 1000));
      }
      // An empty field says what it wants, not the browser's "Please fill out this field".
      await typePoint(card, ['', '10', '0']);
      await press(card.getByRole('button', { name: 'Inspect', exact: true }));
      const x = card.getByLabel('x', { exact: true });
      expect(await x.evaluate((i) => (i as HTMLInputElement).validationMessage)).toBe(
        "Type a number for x: the point's x in the scene's units.",
      );
      // A number too large for the scene says how large one may be (1e308 was refused as "not
      // three finite numbers").
      await typePoint(card, ['1e308', '10', '0']);
      await press(card.getByRole('button', { name: 'Inspect', exact: true }));
      expect(await x.evaluate((i) => (i as HTMLInputElement).validationMessage)).toBe(
        "Type a number for x from -1,000,000 to 1,000,000: the point's x in the scene's units.",
      );
      // One far out, in no object's volume: its scale is a number, not 0.00.
      await typePoint(card, ['-99999', '10', '0']);
      await press(card.getByRole('button', { name: 'Inspect', exact: true }));
      await expect(card.getByText(/^Arrows to one scale/)).toHaveText(/1 unit of length is (?!0\.00 )[\d.e+-]+ units\/s²/);
      await typePoint(card, ['0', '10', '0']);
      await press(card.getByRole('button', { name: 'Inspect', exact: true }));
      await expect(card.getByRole('status')).toContainText('Inspected');
      keepScreenshot(`inspector-${viewport.name}`, await page.screenshot());
      const boxes = await page.locator('.toolbar, .hud > :visible, .panel:visible, .inspect-card').evaluateAll((elements) =>
        elements.map((e) => {
          const r = e.getBoundingClientRect();
          return { name: e.className, left: r.left, right: r.right, top: r.top, bottom: r.bottom };
        }),
      );
      const mine = boxes.find((b) => b.name === 'inspect-card')!;
      expect(mine.right).toBeLessThanOrEqual(viewport.width);
      expect(mine.bottom).toBeLessThanOrEqual(viewport.height);
      for (const b of boxes.filter((b) => b !== mine)) {
        const apart = mine.right <= b.left || b.right <= mine.left || mine.bottom <= b.top || b.bottom <= mine.top;
        expect(apart, `the inspector and ${b.name} overlap`).toBe(true);
      }
      for (const name of ['Go closer', 'Close the inspector']) {
        expect(await centreIsItself(card.getByRole('button', { name })), `${name} is covered or off the page`).toBe(true);
      }
      await press(card.getByRole('button', { name: 'Close the inspector' }));
      await expect(card).toBeHidden();
      await expect(inspect).toHaveAttribute('aria-pressed', 'false');
      // The keyboard is back on what opened it (it was on the page's body).
      if (!viewport.touch) await expect(inspect).toBeFocused();
    });

    test('with every card of the HUD open (on a phone each in turn) and scrolled to its end, the timeline stays in sight', async ({
      page,
    }) => {
      await open(page);
      const hud = page.locator('.hud');
      const inSight = async () => {
        await hud.evaluate((e) => e.scrollTo(0, e.scrollHeight));
        await expect(page.locator('.timeline .clock')).toBeInViewport();
        expect(await centreIsItself(page.locator('.timeline .clock')), 'the clock is covered').toBe(true);
      };
      if (viewport.touch) {
        // On a phone the cards open one at a time: each in turn.
        const cards = page.locator('.hud details');
        for (let i = 0; i < (await cards.count()); i++) {
          if (!(await cards.nth(i).evaluate((d) => (d as HTMLDetailsElement).open))) await press(cards.nth(i).locator('summary'));
          await expect(page.locator('.hud details[open]')).toHaveCount(1);
          await inSight();
        }
        return;
      }
      const closed = page.locator('.hud details:not([open]) > summary');
      while ((await closed.count()) > 0) await press(closed.first());
      await inSight();
      expect(await hud.evaluate((e) => e.scrollTop), 'the cards overflow the HUD, which scrolls').toBeGreaterThan(0);
    });

    test('the timeline, legend and statistics cover none of the controls', async ({ page }) => {
      await open(page);
      if (viewport.touch) {
        await page.evaluate(() => window.octofield.step(300));
        keepScreenshot('phone', await page.screenshot(), true);
      }
      const boxes = await page.locator('.toolbar, .hud > :visible, .panel:visible').evaluateAll((elements) =>
        elements.map((e) => {
          const r = e.getBoundingClientRect();
          return { name: e.className, left: r.left, right: r.right, top: r.top, bottom: r.bottom };
        }),
      );
      expect(boxes.length).toBeGreaterThanOrEqual(3);
      for (const [i, a] of boxes.entries()) {
        expect(a.right, a.name).toBeLessThanOrEqual(viewport.width);
        expect(a.bottom, a.name).toBeLessThanOrEqual(viewport.height);
        for (const b of boxes.slice(i + 1)) {
          const apart = a.right <= b.left || b.right <= a.left || a.bottom <= b.top || b.bottom <= a.top;
          expect(apart, `${a.name} and ${b.name} overlap`).toBe(true);
        }
      }
    });
  });
}

test("on a phone every control of the panel is a target of 24 px or more, an item's and a model's too", async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await open(page);
  await page.getByRole('banner').getByRole('button', { name: 'Controls', exact: true }).tap();
  const closed = page.locator('.panel button.lil-title[aria-expanded=false]');
  const openAll = async () => {
    while ((await closed.count()) > 0) await closed.first().tap();
  };
  await openAll();
  // An item selected shows its own controls (a field's: three numbers and a checkbox).
  await page.getByLabel('Selected', { exact: true }).selectOption({ index: 1 });
  await openAll();
  const small = await page.locator('.panel :is(input, button, select):visible').evaluateAll((controls) =>
    controls
      .map((c) => ({
        name: `${c.tagName.toLowerCase()} ${c.closest('.lil-controller')?.querySelector('.lil-name')?.textContent ?? c.textContent?.trim()}`,
        box: c.getBoundingClientRect(),
      }))
      .filter(({ box }) => Math.min(box.width, box.height) < 24)
      .map(({ name, box }) => `${name}: ${box.width.toFixed(0)} x ${box.height.toFixed(0)}`),
  );
  expect(small).toEqual([]);
  await context.close();
});

test('on a phone the drawer takes the focus when opened from the keyboard, and a message about what was typed in it shows over it', async ({
  browser,
}) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await open(page);
  const controls = page.getByRole('banner').getByRole('button', { name: 'Controls', exact: true });
  await controls.focus();
  await page.keyboard.press('Enter');
  await expect(page.getByRole('complementary', { name: 'Controls' })).toBeInViewport();
  // The next Tab is the drawer's first control, not the view and the cards under the drawer.
  await page.keyboard.press('Tab');
  expect(await page.evaluate(() => document.activeElement?.closest('.panel') !== null)).toBe(true);
  // A number out of range typed into the drawer: its message is over the drawer, to be read.
  const folder = page.locator('.panel button.lil-title', { hasText: 'Uniform fields' });
  if ((await folder.getAttribute('aria-expanded')) === 'false') await folder.tap();
  const wind = page.getByRole('spinbutton', { name: 'Wind x' }).or(page.getByRole('textbox', { name: 'Wind x' }));
  await wind.fill('9999');
  await wind.press('Enter');
  const alert = page.getByRole('alert');
  await expect(alert).toHaveText(/^Wind x takes a number from -30 to 30: 9999 became 30\.$/);
  expect(await centreIsItself(alert), 'the message is under the drawer').toBe(true);
  // Escape closes the drawer, and the focus goes back to its button: from a folder's title,
  // and from a number box (whose keys lil-gui keeps from the page), which keeps its number.
  await folder.focus();
  await page.keyboard.press('Escape');
  await expect(controls).toBeFocused();
  await page.keyboard.press('Enter');
  await wind.focus();
  await page.keyboard.press('Escape');
  await expect(controls).toBeFocused();
  await expect(controls).toHaveAttribute('aria-expanded', 'false');
  await page.keyboard.press('Enter');
  await expect(wind).toHaveValue('30');
  // What the phone's number box cannot read as a number it keeps back, its value left empty:
  // that is not "nothing typed".
  await wind.focus();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('1e');
  await page.keyboard.press('Enter');
  await expect(
    alert.getByText(/^What was typed is not a number for Wind x, which takes a number from -30 to 30: it stays at 30\.$/),
  ).toBeVisible();
  await expect(wind).toHaveValue('30');
  await context.close();
});
