import { defineConfig, type Plugin } from 'vite';
import { fileURLToPath } from 'node:url';
import { wasmBytes } from './vite.config';

// The <octofield-scene> element as a library for other pages: dist/lib/octofield-scene.js, with
// its worker and WASM module as files beside it in dist/lib/assets/ (found from the script's own
// URL, so the folder works from any host and path). Run after the site's build, which empties
// dist/.
//
// NOTE: built as an app with a script entry, not in Vite's library mode: library mode inlines
// every asset, which put the 760 kB WASM module into the worker as base64 (1 MB), and leaves
// the code unminified.
/** The element's engine runs the module built for size (scripts/build-wasm.sh), not the app's,
 * on one thread: the threaded module is left out of the library, since a docs page is seldom
 * cross-origin isolated, and a cross-origin library could not start its threads' workers there. */
const THREADED_GLUE = "import.meta.glob<ThreadedModule>('../../pkg-threads/octofield.js')";
const THREADED_WASM = "import.meta.glob<string>('../../pkg-threads/octofield_bg.wasm', { query: '?url', import: 'default' })";
const compactEngine: Plugin = {
  name: 'octofield-compact-engine',
  enforce: 'pre',
  transform(code, id) {
    if (!id.endsWith('/engine/worker.ts')) return null;
    for (const line of [THREADED_GLUE, THREADED_WASM]) {
      if (!code.includes(line)) throw new Error(`vite.lib.config.ts: engine/worker.ts no longer has ${line}`);
    }
    return code
      .replaceAll('../../pkg/', '../../pkg-compact/')
      .replace(THREADED_GLUE, '({} as Record<string, () => Promise<ThreadedModule>>)')
      .replace(THREADED_WASM, '({} as Record<string, () => Promise<string>>)');
  },
};

export default defineConfig({
  root: 'web',
  base: './',
  publicDir: false,
  define: { __WASM_BYTES__: JSON.stringify(wasmBytes()) },
  build: {
    outDir: '../dist/lib',
    emptyOutDir: true,
    target: 'es2022',
    minify: true,
    // three.js alone is about 600 kB unminified.
    chunkSizeWarningLimit: 1000,
    rollupOptions: {
      input: { 'octofield-scene': fileURLToPath(new URL('./web/src/embed/element.ts', import.meta.url)) },
      output: { entryFileNames: '[name].js' },
    },
  },
  // The worker is bundled on its own, with its own plugins.
  worker: { format: 'es', plugins: () => [compactEngine] },
});
