import { test } from './guarded';
import { open } from './helpers';
test('sky', async ({ page }) => {
  await open(page);
  await page.getByRole('button', { name: 'Inspect' }).click();
  await page.waitForTimeout(500);
  await page.screenshot({ path: '/tmp/sky0.png' });
  const box = (await page.locator('canvas').first().boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.6, box.y + 60);
  await page.waitForTimeout(1500);
  await page.screenshot({ path: '/tmp/sky1.png' });
  console.log(JSON.stringify(await page.evaluate(() => window.octofield.inspector())).slice(0, 400));
  console.log(await page.locator('.inspect-card, [class*=inspect]').first().innerText());
});
