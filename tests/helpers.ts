// Shared by the browser tests: open a page through its automation hook and watch its console.
import { expect, type Page } from '@playwright/test';
import { deflateSync, strToU8 } from 'fflate';
import { PNG } from 'pngjs';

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
  const input = page.getByRole('textbox', { name: label });
  await input.fill(value);
  await input.press('Enter');
}

/** Types a value into a lil-gui number field with the keyboard, as a person does: click it,
 * select what is there, type, press Enter. */
export async function typeNumber(page: Page, label: string, value: string): Promise<void> {
  await page.getByRole('textbox', { name: label }).click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type(value);
  await page.keyboard.press('Enter');
}

/** The app's own encoding of a scene in a link (share/link.ts), for links made by hand. */
export function fragment(text: string): string {
  const bytes = deflateSync(strToU8(text), { level: 9 });
  return '#s=' + Buffer.from(bytes).toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}
