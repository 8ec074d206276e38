// Runs web/bench.html (the built site in dist/) in headless Chromium and prints its figures
// beside the native criterion figures of the same run (crate/target/criterion), with targets.
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { ELEMENT_PAGE_BUDGET, pageWeight } from './page-weight.mjs';

const PORT = 4174;
const executablePath = process.env.CHROMIUM_PATH || (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);

function native(group, name) {
  const file = `crate/target/criterion/${group}/${name}/new/estimates.json`;
  if (!existsSync(file)) return null;
  // Criterion reports the slope of its linear sampling where it has one, else the mean.
  const estimates = JSON.parse(readFileSync(file, 'utf8'));
  return (estimates.slope ?? estimates.mean).point_estimate / 1e6;
}

// Its own process group, so that stopping it stops Vite too and leaves no server behind.
/** A GLB of a UV sphere of `rows x columns x 2` triangles (radius 5), to time a large import. */
function sphereGlb(rows, columns) {
  const vertices = (rows + 1) * (columns + 1);
  const positions = new Float32Array(vertices * 3);
  for (let i = 0; i <= rows; i++) {
    const theta = (Math.PI * i) / rows;
    for (let j = 0; j <= columns; j++) {
      const phi = (2 * Math.PI * j) / columns;
      positions.set(
        [5 * Math.sin(theta) * Math.cos(phi), 5 * Math.cos(theta), 5 * Math.sin(theta) * Math.sin(phi)],
        3 * (i * (columns + 1) + j),
      );
    }
  }
  const indices = new Uint32Array(rows * columns * 6);
  let k = 0;
  for (let i = 0; i < rows; i++) {
    for (let j = 0; j < columns; j++) {
      const a = i * (columns + 1) + j,
        b = a + columns + 1;
      indices.set([a, a + 1, b, a + 1, b + 1, b], k);
      k += 6;
    }
  }
  const bin = Buffer.concat([Buffer.from(positions.buffer), Buffer.from(indices.buffer)]);
  const json = JSON.stringify({
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }],
    buffers: [{ byteLength: bin.length }],
    bufferViews: [
      { buffer: 0, byteLength: positions.byteLength },
      { buffer: 0, byteOffset: positions.byteLength, byteLength: indices.byteLength },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count: vertices, type: 'VEC3', min: [-5, -5, -5], max: [5, 5, 5] },
      { bufferView: 1, componentType: 5125, count: indices.length, type: 'SCALAR' },
    ],
  });
  const jsonChunk = Buffer.from(json.padEnd(Math.ceil(json.length / 4) * 4, ' '));
  const header = Buffer.alloc(12);
  header.writeUInt32LE(0x46546c67, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + jsonChunk.length + 8 + bin.length, 8);
  const chunk = (type, data) => {
    const h = Buffer.alloc(8);
    h.writeUInt32LE(data.length, 0);
    h.writeUInt32LE(type, 4);
    return Buffer.concat([h, data]);
  };
  return Buffer.concat([header, chunk(0x4e4f534a, jsonChunk), chunk(0x004e4942, bin)]);
}

// 500 x 1000 x 2 = 1,000,000 triangles, served beside the built site for the app to fetch.
writeFileSync('dist/bench-sphere.glb', sphereGlb(500, 1000));

const server = spawn('node_modules/.bin/vite', ['preview', '--port', String(PORT), '--strictPort', '--bypass-lock'], {
  stdio: 'ignore',
  detached: true,
});
try {
  await new Promise((r) => setTimeout(r, 2500));
  const browser = await chromium.launch({
    executablePath,
    args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  const page = await browser.newPage();
  await page.goto(`http://localhost:${PORT}/bench.html`);
  const results = await page.evaluate(() => window.benchResults);

  // The app itself: drop the 1M-triangle model and time until its field is built and drawn,
  // while a frame-clock on the page notes the longest gap between animation frames.
  const app = await browser.newPage();
  await app.goto(`http://localhost:${PORT}/?paused`);
  await app.evaluate(() => window.octofield.ready);
  const drop = await app.evaluate(async () => {
    const bytes = await (await fetch('bench-sphere.glb')).arrayBuffer();
    const frames = [performance.now()];
    let sawProgress = false;
    let ticking = true;
    // The page's thread between tasks, apart from drawing: a message loop notes its longest wait.
    const tasks = [performance.now()];
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      tasks.push(performance.now());
      if (ticking) channel.port2.postMessage(0);
    };
    channel.port2.postMessage(0);
    const tick = (t) => {
      frames.push(t);
      if (document.querySelector('.progress:not([hidden])')) sawProgress = true;
      if (ticking) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    const transfer = new DataTransfer();
    transfer.items.add(new File([bytes], 'sphere.glb'));
    const start = performance.now();
    document.querySelector('#app').dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    // Until the model is in the scene: after that, drawing a million triangles in a software
    // renderer (as in headless Chromium here) makes every frame slow, which says nothing of the
    // page's thread.
    while (window.octofield.lastModel() === null) await new Promise((r) => setTimeout(r, 5));
    ticking = false;
    const done = window.octofield.lastModel();
    const gap = (times) => {
      const until = times.filter((t) => t <= done.doneAt);
      return Math.max(...until.slice(1).map((t, i) => t - until[i]), done.doneAt - until[until.length - 1]);
    };
    return { longest: gap(frames), longestTask: gap(tasks), sawProgress, ...done };
  });
  // What a reader of a docs page with one element downloads.
  const weight = await pageWeight(browser, `http://localhost:${PORT}/examples/element.html`, () =>
    customElements.whenDefined('octofield-scene').then(() => document.querySelector('octofield-scene').whenReady()),
  );
  await browser.close();
  const rows = [
    ['octree/build 130k triangles', native('octree', 'build 130k triangles'), 120, 'native target 120 ms'],
    ['world/step 100k particles', native('world', 'step 100k particles'), 3, 'native target 3 ms, browser 4 ms'],
    ['world/step 100k particles, guard off', native('world', 'step 100k particles, guard off'), 3, "the paper's field alone"],
  ];
  console.log('\nbenchmark                      native (ms)   WASM (ms)   WASM / native   target');
  for (const [name, nativeMs, , target] of rows) {
    const wasm = results.find((r) => r.name === name);
    const ratio = nativeMs && wasm ? (wasm.meanMs / nativeMs).toFixed(2) : '–';
    const n = nativeMs ? nativeMs.toFixed(2) : '(not run)';
    console.log(
      `${name.padEnd(30)} ${n.padStart(11)} ${wasm.meanMs.toFixed(2).padStart(11)} ${ratio.padStart(15)}   ${target}; WASM within 1.6x`,
    );
  }
  const guardRatio = (on, off) => (on && off ? (on / off).toFixed(2) : '–');
  const wasmStep = (name) => results.find((r) => r.name === name)?.medianMs;
  console.log(
    `\nthe guard's price, the step with it on over the step with it off (target at most 1.15): ` +
      `native ${guardRatio(native('world', 'step 100k particles'), native('world', 'step 100k particles, guard off'))}, ` +
      `WASM ${guardRatio(wasmStep('world/step 100k particles'), wasmStep('world/step 100k particles, guard off'))} (medians, measured in turns)`,
  );
  console.log(
    `\nthe app, dropping a 1,000,000-triangle .glb: ${((drop.importMs + drop.fieldMs) / 1000).toFixed(2)} s from the drop to its field ` +
      `built and the object in the scene (reading and importing ${(drop.importMs / 1000).toFixed(2)} s, the field ` +
      `${(drop.fieldMs / 1000).toFixed(2)} s; target under 2 s); meanwhile the page's thread was never busy for more ` +
      `than ${drop.longestTask.toFixed(0)} ms at a time, the longest gap between drawn frames (a software renderer ` +
      `sharing two cores with the build) was ${drop.longest.toFixed(0)} ms; progress shown: ${drop.sawProgress}`,
  );
  const kib = (bytes) => `${(bytes / 1024).toFixed(1)} KiB`;
  console.log(
    `\na page with one <octofield-scene> (examples/element.html): ${kib(weight.total)} gzipped (target at most ${kib(ELEMENT_PAGE_BUDGET)}), of which ` +
      weight.files
        .filter(([, bytes]) => bytes > 1024)
        .map(([url, bytes]) => `${url.split('/').pop()} ${kib(bytes)}`)
        .join(', '),
  );
} finally {
  process.kill(-server.pid);
}
