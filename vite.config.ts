import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

const page = (name: string) => fileURLToPath(new URL(`./web/${name}.html`, import.meta.url));

// A static site: relative base, so `dist/` works from any path with no server code.
export default defineConfig({
  root: 'web',
  base: './',
  publicDir: '../public',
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
  server: { port: 5173 },
  preview: { port: 4173, strictPort: true },
});
