// Types of chromium.mjs, for playwright.config.ts.
export const executablePath: string | undefined;
export const chromiumArgs: string[];
