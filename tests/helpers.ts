// Shared by the browser tests: open a page through its automation hook and watch its console.
import { mkdirSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { expect, type Frame, type Locator, type Page } from '@playwright/test';
import { deflateSync, strToU8 } from 'fflate';
import { PNG } from 'pngjs';
import type { MeshSource, ObjectSpec } from '../web/src/engine/schema';

/** Console errors and uncaught exceptions of the page, collected from before it loads. */
export function watchErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  return errors;
}

/** Opens `path` and waits for its first scene; `?paused` keeps the clock still for the test. */
export async function open(page: Page, path = '?paused'): Promise<void> {
  await page.goto(path);
  await page.waitForFunction(() => window.octofield !== undefined);
  await page.evaluate(() => window.octofield.ready);
}

/** How many pixels of `region` of the page show the sky behind the 3D view's canvas (which is
 * clear where nothing is drawn): blue over green over red, as the sky's gradient is and no
 * terrain or overlay is. From a screenshot of the whole page as it is: a change to the page
 * would have it drawn anew, where what is asked is how it was drawn. */
export async function skyPixels(page: Page, region: { x: number; y: number; width: number; height: number }): Promise<number> {
  const image = PNG.sync.read(await page.screenshot());
  const scale = image.width / (page.viewportSize()?.width ?? image.width);
  let sky = 0;
  for (let y = Math.round(region.y * scale); y < Math.round((region.y + region.height) * scale); y++) {
    for (let x = Math.round(region.x * scale); x < Math.round((region.x + region.width) * scale); x++) {
      const i = 4 * (y * image.width + x);
      const [r, g, b] = [image.data[i], image.data[i + 1], image.data[i + 2]];
      if (b > g && g > r && b > 180) sky++;
    }
  }
  return sky;
}

/** How many distinct colours (quantised to 4 bits a channel) a PNG holds: a blank canvas has 1. */
export function distinctColors(png: Buffer): number {
  const image = PNG.sync.read(png);
  const seen = new Set<number>();
  for (let i = 0; i < image.data.length; i += 4 * 7) {
    const [r, g, b] = [image.data[i] >> 4, image.data[i + 1] >> 4, image.data[i + 2] >> 4];
    seen.add((r << 8) | (g << 4) | b);
  }
  return seen.size;
}

export async function expectMessage(page: Page, text: RegExp): Promise<void> {
  const message = page.getByRole('alert');
  await expect(message).toBeVisible();
  await expect(message).toHaveText(text);
}

/** Types a value into a lil-gui number field and commits it, as a user does. */
export async function setNumber(page: Page, label: string, value: string): Promise<void> {
  // On a touch screen lil-gui's number fields are spin buttons, to bring up the number pad.
  const input = page.getByRole('textbox', { name: label }).or(page.getByRole('spinbutton', { name: label }));
  await input.fill(value);
  await input.press('Enter');
}

/** Types a value into a lil-gui number field with the keyboard, as a person does: click it,
 * select what is there, type, press Enter. */
export async function typeNumber(page: Page, label: string, value: string): Promise<void> {
  await page.getByRole('textbox', { name: label, exact: true }).click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type(value);
  await page.keyboard.press('Enter');
}

/** The app's own encoding of a scene in a link (share/link.ts), for links made by hand. */
export function fragment(text: string): string {
  const bytes = deflateSync(strToU8(text), { level: 9 });
  return `#s=${Buffer.from(bytes).toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '')}`;
}

/** A still object of scale 4 with a small field of its own (N = 4, depth 6), as a scene
 * spells it. */
export function stillObject(name: string, mesh: MeshSource, position: [number, number, number]): ObjectSpec {
  return {
    name,
    mesh,
    moving: false,
    position,
    rotation: [0, 0, 0, 1],
    scale: 4,
    velocity: [0, 0, 0],
    thrust: 0,
    tessellate: null,
    tree: { max_per_leaf: 4, max_depth: 6, dead_space: 3, strength: 4, surface_multiplier: 10 },
  };
}

/** Types a point into the inspector card's x, y and z fields. */
export async function typePoint(card: Locator, [x, y, z]: [string, string, string]): Promise<void> {
  for (const [axis, value] of [
    ['x', x],
    ['y', y],
    ['z', z],
  ])
    await card.getByLabel(axis, { exact: true }).fill(value);
}

/** Keeps a screenshot in test-results/screenshots/ for a person to look at; with `readme`, and
 * UPDATE_SCREENSHOTS set, also as the README's picture of that name (public/readme/). */
export function keepScreenshot(name: string, png: Buffer, readme = false): void {
  mkdirSync('test-results/screenshots', { recursive: true });
  writeFileSync(`test-results/screenshots/${name}.png`, png);
  if (readme && process.env.UPDATE_SCREENSHOTS) writeFileSync(`public/readme/${name}.png`, png);
}

/** Whether the element `locator` finds is what a pointer at its centre would hit: shown, and
 * not covered by anything else. */
export async function centreIsItself(locator: Locator): Promise<boolean> {
  await locator.scrollIntoViewIfNeeded();
  return locator.evaluate((element) => {
    const r = element.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) return false;
    const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
    return hit !== null && (hit === element || element.contains(hit));
  });
}

/** The terrain's surface height under each particle, from the terrain as drawn (the page's
 * triangles, binned on a grid here): the tests' own measure, independent of the engine's. */
export async function heightsAboveGround(page: Page): Promise<{ above: number[]; positions: number[] }> {
  const { positions, terrain, indices } = await page.evaluate(() => {
    const t = window.octofield.terrain();
    return { positions: Array.from(window.octofield.positions()), terrain: Array.from(t.positions), indices: Array.from(t.indices) };
  });
  let [minX, maxX, minZ, maxZ] = [Infinity, -Infinity, Infinity, -Infinity];
  for (let i = 0; i < terrain.length; i += 3) {
    [minX, maxX] = [Math.min(minX, terrain[i]), Math.max(maxX, terrain[i])];
    [minZ, maxZ] = [Math.min(minZ, terrain[i + 2]), Math.max(maxZ, terrain[i + 2])];
  }
  const cells = 64;
  const bin = (x: number, z: number) => {
    const i = Math.min(cells - 1, Math.max(0, Math.floor(((x - minX) / (maxX - minX)) * cells)));
    const k = Math.min(cells - 1, Math.max(0, Math.floor(((z - minZ) / (maxZ - minZ)) * cells)));
    return i * cells + k;
  };
  const bins: number[][] = Array.from({ length: cells * cells }, () => []);
  for (let t = 0; t < indices.length; t += 3) {
    const v = [indices[t], indices[t + 1], indices[t + 2]].map((j) => [terrain[3 * j], terrain[3 * j + 2]]);
    const [x0, x1] = [Math.min(...v.map((p) => p[0])), Math.max(...v.map((p) => p[0]))];
    const [z0, z1] = [Math.min(...v.map((p) => p[1])), Math.max(...v.map((p) => p[1]))];
    const [a, b] = [bin(x0, z0), bin(x1, z1)];
    for (let i = Math.floor(a / cells); i <= Math.floor(b / cells); i++) {
      for (let k = a % cells; k <= b % cells; k++) bins[i * cells + k].push(t);
    }
  }
  /** The height of the triangle under (x, z), by barycentric interpolation; null off the terrain. */
  const ground = (x: number, z: number): number | null => {
    if (x < minX || x > maxX || z < minZ || z > maxZ) return null;
    for (const t of bins[bin(x, z)]) {
      const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]].map((j) => [terrain[3 * j], terrain[3 * j + 1], terrain[3 * j + 2]]);
      const d = (b[2] - c[2]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[2] - c[2]);
      const u = ((b[2] - c[2]) * (x - c[0]) + (c[0] - b[0]) * (z - c[2])) / d;
      const v = ((c[2] - a[2]) * (x - c[0]) + (a[0] - c[0]) * (z - c[2])) / d;
      if (u >= -1e-6 && v >= -1e-6 && u + v <= 1 + 1e-6) return u * a[1] + v * b[1] + (1 - u - v) * c[1];
    }
    return null;
  };
  const above: number[] = [];
  for (let i = 0; i < positions.length; i += 3) {
    const h = ground(positions[i], positions[i + 2]);
    if (h !== null) above.push(positions[i + 1] - h);
  }
  return { above, positions };
}

/** The width of the cloud across the wind (z): the range of its middle 90 %. */
export function widthAcross(positions: number[]): number {
  const z: number[] = [];
  for (let i = 2; i < positions.length; i += 3) z.push(positions[i]);
  z.sort((a, b) => a - b);
  const at = (f: number) => z[Math.round((z.length - 1) * f)];
  return at(0.95) - at(0.05);
}

/** PNG frames of one size, each halved (2 x 2 pixels averaged), in a grid `columns` wide. */
export function gridOf(frames: Buffer[], columns: number): Buffer {
  const images = frames.map((f) => PNG.sync.read(f));
  const [w, h] = [Math.floor(images[0].width / 2), Math.floor(images[0].height / 2)];
  const rows = Math.ceil(images.length / columns);
  const out = new PNG({ width: w * columns, height: h * rows });
  images.forEach((image, n) => {
    const [ox, oy] = [(n % columns) * w, Math.floor(n / columns) * h];
    for (let y = 0; y < h; y++) {
      for (let x = 0; x < w; x++) {
        const o = ((oy + y) * out.width + ox + x) * 4;
        for (let c = 0; c < 4; c++) {
          let sum = 0;
          for (const [dx, dy] of [
            [0, 0],
            [1, 0],
            [0, 1],
            [1, 1],
          ])
            sum += image.data[((2 * y + dy) * image.width + 2 * x + dx) * 4 + c];
          out.data[o + c] = sum / 4;
        }
      }
    }
  });
  return PNG.sync.write(out);
}

const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

/** axe-core's violations in `frame`, of every impact (minor and moderate ones too: content
 * outside landmarks, a role its element may not have), axe run from node_modules, nothing
 * fetched; each as its rule and the elements. */
export async function violations(frame: Page | Frame): Promise<string[]> {
  await frame.addScriptTag({ path: AXE });
  const found = await frame.evaluate(async () => {
    const axe = (
      window as unknown as {
        axe: {
          run(
            context: Document,
            options: object,
          ): Promise<{ violations: { id: string; impact: string; help: string; nodes: { target: string[] }[] }[] }>;
        };
      }
    ).axe;
    // With WCAG 2.2's target size (24 by 24 px, or that far apart), which axe leaves off.
    const result = await axe.run(document, { resultTypes: ['violations'], rules: { 'target-size': { enabled: true } } });
    return result.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, targets: v.nodes.map((n) => n.target.join(' ')) }));
  });
  return found.map(
    (v) =>
      `${v.id} (${v.impact}: ${v.help}): ${v.targets.slice(0, 5).join(', ')}${v.targets.length > 5 ? ` and ${v.targets.length - 5} more` : ''}`,
  );
}

/** The relative luminance of an sRGB colour (WCAG 2). */
function luminance(r: number, g: number, b: number): number {
  const linear = (c: number) => (c / 255 <= 0.04045 ? c / 255 / 12.92 : ((c / 255 + 0.055) / 1.055) ** 2.4);
  return 0.2126 * linear(r) + 0.7152 * linear(g) + 0.0722 * linear(b);
}

/** How many pixels differ between two same-sized PNGs by a contrast ratio of at least 3:1. */
function changedAtThreeToOne(a: Buffer, b: Buffer): number {
  const [x, y] = [PNG.sync.read(a), PNG.sync.read(b)];
  let count = 0;
  for (let i = 0; i < x.data.length; i += 4) {
    const [l1, l2] = [luminance(x.data[i], x.data[i + 1], x.data[i + 2]), luminance(y.data[i], y.data[i + 1], y.data[i + 2])];
    if ((Math.max(l1, l2) + 0.05) / (Math.min(l1, l2) + 0.05) >= 3) count++;
  }
  return count;
}

/** Tabs through the page's every stop, once round, and says how many there were and which show
 * their focus weakly: fewer pixels change by 3:1 (WCAG's non-text contrast) in the element and
 * 4 px around it, focused against not, than a ring 1 px wide around it would have. */
export async function focusRings(page: Page): Promise<{ stops: number; weak: string[] }> {
  const weak: string[] = [];
  let stops = 0;
  for (let first: string | null = null; stops < 300; stops++) {
    await page.keyboard.press('Tab');
    const focused = await page.evaluate(() => {
      const e = document.activeElement as HTMLElement;
      // A control drawn by another (lil-gui's menus: a transparent select over its shown value)
      // is seen where that is.
      const shown = getComputedStyle(e).opacity === '0' && e.nextElementSibling ? e.nextElementSibling : e;
      const r = shown.getBoundingClientRect();
      const name = e.getAttribute('aria-label') ?? e.textContent?.trim() ?? '';
      return {
        what: `${e.tagName.toLowerCase()} ${e.id || e.getAttribute('class') || ''} ${name.slice(0, 40)}`,
        x: r.x,
        y: r.y,
        width: r.width,
        height: r.height,
      };
    });
    // Past the last stop focus leaves the page (to the browser's own controls), then comes back.
    if (focused.what === first || focused.what.startsWith('body')) break;
    first ??= focused.what;
    const clip = { x: Math.max(0, focused.x - 4), y: Math.max(0, focused.y - 4), width: focused.width + 8, height: focused.height + 8 };
    const on = await page.screenshot({ clip });
    await page.evaluate(() => (document.activeElement as HTMLElement).blur());
    const off = await page.screenshot({ clip });
    const perimeter = 2 * (focused.width + focused.height);
    const changed = changedAtThreeToOne(on, off);
    if (changed < perimeter)
      weak.push(`${focused.what}: ${changed} pixels changed by 3:1, fewer than its perimeter of ${Math.round(perimeter)}`);
  }
  return { stops, weak };
}

/** The page's network as a slow link: 256 kB/s down, 200 ms a round trip. The engine worker's
 * fetches are the page's, and slowed with it. */
export async function slowNetwork(page: Page): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Network.enable');
  await cdp.send('Network.emulateNetworkConditions', {
    offline: false,
    latency: 200,
    downloadThroughput: 256 * 1024,
    uploadThroughput: 64 * 1024,
  });
}

/** Every text that `line` shows in turn, read each frame, until `until` is hidden: what a
 * loading line said on its way. `host`: the element whose shadow root holds both, if any. */
export function linesUntilHidden(page: Page, line: string, until: string, host?: string): Promise<string[]> {
  return page.evaluate(
    ({ line, until, host }) =>
      new Promise<string[]>((resolve) => {
        const lines: string[] = [];
        const look = () => {
          const root = host === undefined ? document : document.querySelector(host)?.shadowRoot;
          const text = root?.querySelector(line)?.textContent ?? '';
          if (text !== '' && text !== lines.at(-1)) lines.push(text);
          if (root?.querySelector(until)?.hasAttribute('hidden')) resolve(lines);
          else requestAnimationFrame(look);
        };
        look();
      }),
    { line, until, host },
  );
}

/** A cube of 12 triangles, wound outward but for the triangles `inward` (all of them if true),
 * and `degenerate` more of no area (two corners at one point) after them. */
export function cubeGltf(scale: number, inward: boolean | number[] = false, degenerate = 0): Buffer {
  const corners = [0, 1, 2, 3, 4, 5, 6, 7].flatMap((i) => [i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1]);
  const outward = [0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5];
  const turned = (t: number) => inward === true || (Array.isArray(inward) && inward.includes(t));
  // Inside out: a triangle's last two corners swapped.
  const faces = outward.map((_, i) => outward[i - (i % 3) + (turned(Math.floor(i / 3)) ? [0, 2, 1] : [0, 1, 2])[i % 3]]);
  for (let t = 0; t < degenerate; t++) faces.push(0, 0, 1 + (t % 7));
  const bin = Buffer.concat([Buffer.from(new Float32Array(corners).buffer), Buffer.from(new Uint16Array(faces).buffer)]);
  const gltf = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, scale: [scale, scale, scale] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }],
    buffers: [{ byteLength: bin.length, uri: `data:application/octet-stream;base64,${bin.toString('base64')}` }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: 96 },
      { buffer: 0, byteOffset: 96, byteLength: faces.length * 2 },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count: 8, type: 'VEC3', min: [-1, -1, -1], max: [1, 1, 1] },
      { bufferView: 1, componentType: 5123, count: faces.length, type: 'SCALAR' },
    ],
  };
  return Buffer.from(JSON.stringify(gltf));
}

/** `cubeGltf(1)` as a .gltf whose buffer is in the file `uri` names, and that file's bytes. */
export function cubeBeside(uri: string): { gltf: Buffer; bin: Buffer } {
  const gltf = JSON.parse(cubeGltf(1).toString());
  const bin = Buffer.from(gltf.buffers[0].uri.split(',')[1], 'base64');
  gltf.buffers[0].uri = uri;
  return { gltf: Buffer.from(JSON.stringify(gltf)), bin };
}
