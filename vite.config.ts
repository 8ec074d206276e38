import { defineConfig, type Plugin } from 'vite';
import { fileURLToPath } from 'node:url';
import { existsSync, statSync } from 'node:fs';

const page = (name: string) => fileURLToPath(new URL(`./web/${name}.html`, import.meta.url));

/** Addresses Vite's dev server (`npm start`) answers as the built site does. There is no built
 * library, so the examples' script `lib/octofield-scene.js` is served from the element's source;
 * and a folder's address is its `index.html`, as on a static host and Vite's preview (the dev
 * server looks for none among public/'s files: `examples/`). */
function devAddresses(): Plugin {
  return {
    name: 'octofield-dev-addresses',
    apply: 'serve',
    configureServer(server) {
      server.middlewares.use((request, _response, next) => {
        const [path, query] = (request.url ?? '/').split('?');
        if (path === '/lib/octofield-scene.js') request.url = '/src/embed/element.ts';
        else if (path !== '/' && path.endsWith('/')) request.url = `${path}index.html${query === undefined ? '' : `?${query}`}`;
        next();
      });
    },
  };
}

/** Cross-origin isolation from both of Vite's servers (dev and preview): a page served with
 * COOP and COEP may share memory with its workers, so the engine runs the threaded module
 * (engine/worker.ts). Every file is same-origin or sent with CORS, which COEP allows; CORP
 * `cross-origin` lets a docs page of another origin, isolated itself, still load the library.
 * A static host without these headers gets the single-threaded module (README, Threads). */
const ISOLATION = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
  'Cross-Origin-Resource-Policy': 'cross-origin',
};

/** The engine modules' sizes in bytes, by the path engine/worker.ts imports each by, so that
 * the worker can say how much of one has come where the server does not say its size (it
 * compresses, or hides the header from another origin). Built before Vite runs
 * (scripts/build-wasm.sh); a module not built is left out, and its download shows kilobytes. */
export function wasmBytes(): Record<string, number> {
  const sizes: Record<string, number> = {};
  for (const folder of ['pkg', 'pkg-compact', 'pkg-threads']) {
    const file = fileURLToPath(new URL(`./web/${folder}/octofield_bg.wasm`, import.meta.url));
    if (existsSync(file)) sizes[`../../${folder}/octofield_bg.wasm`] = statSync(file).size;
  }
  return sizes;
}

// A static site: relative base, so `dist/` works from any path with no server code.
export default defineConfig({
  root: 'web',
  base: './',
  // Pages of their own, no single-page fallback: an address of nothing is a 404 from both
  // servers, as from a static host, not the app's page (a model's missing address was "an HTML
  // page").
  appType: 'mpa',
  publicDir: '../public',
  plugins: [devAddresses()],
  define: { __WASM_BYTES__: JSON.stringify(wasmBytes()) },
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    // three.js alone is about 600 kB minified.
    chunkSizeWarningLimit: 1000,
    rollupOptions: {
      input: { index: page('index'), quadtree: page('quadtree'), embed: page('embed'), bench: page('bench') },
    },
  },
  worker: { format: 'es' },
  server: { port: 5173, headers: ISOLATION },
  preview: { port: 4173, strictPort: true, headers: ISOLATION },
});
