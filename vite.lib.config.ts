import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// The <octofield-scene> element as a library for other pages: dist/lib/octofield-scene.js, with
// its worker and WASM module beside it. Run after the site's build (which empties dist/).
export default defineConfig({
  root: 'web',
  base: './',
  publicDir: false,
  build: {
    outDir: '../dist/lib',
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 1000,
    lib: {
      entry: fileURLToPath(new URL('./web/src/embed/element.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => 'octofield-scene.js',
    },
  },
  worker: { format: 'es' },
});
