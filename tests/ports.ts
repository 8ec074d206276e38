// The ports the browser tests serve on, read once here for playwright.config.ts and the specs.
// OCTOFIELD_PORT lets two checkouts run their suites side by side; the second origin (a docs
// page of another site, tests/origins.spec.ts) is OCTOFIELD_HOST_PORT, by default the next port,
// the built site served without cross-origin isolation (tests/threads.spec.ts)
// OCTOFIELD_PLAIN_PORT, by default the one after that, and the models server of
// tests/hostile.spec.ts OCTOFIELD_MODEL_PORT, by default the seventh.

/** The production build, served by `vite preview`. */
export const SITE_PORT = Number(process.env.OCTOFIELD_PORT || 4173);
/** Host pages of another origin, served by the test itself. */
export const HOST_PORT = Number(process.env.OCTOFIELD_HOST_PORT || SITE_PORT + 1);
/** Models served by the test itself, good and hostile (tests/hostile.spec.ts), on a third origin. */
export const MODEL_PORT = Number(process.env.OCTOFIELD_MODEL_PORT || SITE_PORT + 7);
/** The built site again, served by the test itself without COOP and COEP, as a static host
 * without those headers serves it (tests/threads.spec.ts). */
export const PLAIN_PORT = Number(process.env.OCTOFIELD_PLAIN_PORT || SITE_PORT + 2);
