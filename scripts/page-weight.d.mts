// Types of page-weight.mjs, for the browser tests.
import type { Browser } from '@playwright/test';

export const ELEMENT_PAGE_BUDGET: number;
export function pageWeight(browser: Browser, url: string, ready: () => Promise<unknown>): Promise<{ files: [string, number][]; total: number }>;
