// The suite's `test`: Playwright's, with every page of every test watched for uncaught
// exceptions and unhandled promise rejections (the test's own page, pages of contexts it opens,
// and their frames). A test with any fails, so that no page of the app quietly breaks.
import { test as base, expect, type Browser, type BrowserContext } from '@playwright/test';

declare global {
  interface Window {
    __octofieldUnhandled?: (reason: string) => void;
  }
}

async function watch(context: BrowserContext, errors: string[]): Promise<void> {
  const onPage = (page: import('@playwright/test').Page) =>
    page.on('pageerror', (error) => errors.push(`${page.url()}: uncaught ${error.name}: ${error.message}`));
  context.on('page', onPage);
  for (const page of context.pages()) onPage(page);
  await context.exposeBinding('__octofieldUnhandled', ({ frame }, reason: string) =>
    errors.push(`${frame.url()}: unhandled rejection: ${reason}`),
  );
  await context.addInitScript(() => {
    window.addEventListener('unhandledrejection', (event) => {
      const reason = event.reason instanceof Error ? `${event.reason.name}: ${event.reason.message}` : String(event.reason);
      window.__octofieldUnhandled?.(reason);
    });
  });
}

export const test = base.extend<{ pageErrors: string[] }>({
  pageErrors: [
    async ({ context, browser }, use) => {
      const errors: string[] = [];
      await watch(context, errors);
      const b = browser as Browser & { newContext: Browser['newContext'] };
      const newContext = b.newContext.bind(b);
      b.newContext = async (options) => {
        const made = await newContext(options);
        await watch(made, errors);
        return made;
      };
      try {
        await use(errors);
      } finally {
        b.newContext = newContext;
      }
      expect(errors, 'uncaught exceptions and unhandled rejections on the pages').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };
export type { BrowserContext, Frame, Locator, Page } from '@playwright/test';
