// Runs web/bench.html (the built site in dist/) in headless Chromium, then asks it and the native
// side (crate/benches/side_by_side.rs) for the same blocks of work in turns, and prints every
// figure with its target beside the native ones timed in turns (crate/benches/turns.rs) and
// criterion's (crate/target/criterion), for reference.
import { chromium } from '@playwright/test';
import { executablePath } from './chromium.mjs';
import { spawn } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { availableParallelism } from 'node:os';
import { createInterface } from 'node:readline';
import { ELEMENT_PAGE_BUDGET, pageWeight } from './page-weight.mjs';

/** The preview server's port (OCTOFIELD_BENCH_PORT, for two checkouts at once). It sends COOP
 * and COEP (vite.config.ts), so the page can time the threaded module too. */
const PORT = Number(process.env.OCTOFIELD_BENCH_PORT || 4174);
/** Rounds of the side-by-side of native and WebAssembly, about two seconds each. */
const SIDE_BY_SIDE_ROUNDS = 12;
/** Cargo's output folder, where criterion writes: CARGO_TARGET_DIR's when set, as cargo does. */
const TARGET = process.env.CARGO_TARGET_DIR || 'crate/target';

/** A native benchmark's median in milliseconds (medians on both sides: this machine is shared,
 * and a mean takes every hiccup of another process in). */
function native(group, name) {
  const file = `${TARGET}/criterion/${group}/${name}/new/estimates.json`;
  if (!existsSync(file)) return null;
  return JSON.parse(readFileSync(file, 'utf8')).median.point_estimate / 1e6;
}

/** The native step's figures timed in turns (crate/benches/turns.rs writes them), or null. */
function turns() {
  const file = `${TARGET}/turns.json`;
  return existsSync(file) ? JSON.parse(readFileSync(file, 'utf8')) : null;
}

/** The native side of the side-by-side (crate/benches/side_by_side.rs, built by cargo if need
 * be): `block(work)` resolves to the milliseconds of one block of `work`, on one thread. */
function nativeSide() {
  const args = ['bench', '--manifest-path', 'crate/Cargo.toml', '-p', 'octofield', '--features', 'threads'];
  const child = spawn('cargo', [...args, '--bench', 'side_by_side', '--', '--serve'], { stdio: ['pipe', 'pipe', 'inherit'] });
  const answers = [];
  createInterface({ input: child.stdout }).on('line', (line) => answers.shift()?.(line));
  const exited = new Promise((_, reject) =>
    child.on('exit', (code) => reject(new Error(`the native side (cargo bench --bench side_by_side) stopped with code ${code}`))),
  );
  exited.catch(() => {});
  return {
    block: (work) =>
      Promise.race([
        exited,
        new Promise((resolve, reject) => {
          answers.push((line) => {
            const answer = JSON.parse(line);
            if (Array.isArray(answer)) resolve(answer);
            else reject(new Error(`the native side: ${answer.error}`));
          });
          child.stdin.write(`${work}\n`);
        }),
      ]),
    stop: () => child.stdin.end(),
  };
}

const median = (times) => [...times].sort((a, b) => a - b)[Math.floor(times.length / 2)];

/** Blocks of each work natively and in the page, in turns, `rounds` times (which side goes first
 * alternating): per work, the medians of each side's times, and the median over rounds of the
 * ratio of the two sides' block medians (a pair of blocks a few hundred milliseconds apart, so
 * that the machine's drift weighs on both alike); also, per side, the median over rounds of
 * `step` over `step_guard_off` (the guard's price). */
async function sideBySide(page, works, rounds) {
  const native = nativeSide();
  const sides = { native: native.block, wasm: (work) => page.evaluate((w) => window.benchBlock(w), work) };
  const times = Object.fromEntries(works.map((w) => [w, { native: [], wasm: [] }]));
  const blocks = Object.fromEntries(works.map((w) => [w, { native: [], wasm: [] }]));
  try {
    for (let round = 0; round < rounds; round++) {
      for (const work of works) {
        const order = round % 2 ? ['wasm', 'native'] : ['native', 'wasm'];
        for (const side of order) {
          const ms = await sides[side](work);
          times[work][side].push(...ms);
          blocks[work][side].push(median(ms));
        }
      }
    }
  } finally {
    native.stop();
  }
  const paired = (a, b) => median(a.map((x, i) => x / b[i]));
  const result = {};
  for (const work of works) {
    const { native: n, wasm: w } = blocks[work];
    result[work] = { native: median(times[work].native), wasm: median(times[work].wasm), ratio: paired(w, n) };
  }
  const price = (side) => paired(blocks.step[side], blocks.step_guard_off[side]);
  result.guard_price = { native: price('native'), wasm: price('wasm') };
  return result;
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
  const report = await page.evaluate(() => window.benchResults);
  const side = await sideBySide(page, ['build', 'leaf_at', 'step', 'step_guard_off'], SIDE_BY_SIDE_ROUNDS);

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
  const wasm = (name) => report.results.find((r) => r.name === name)?.medianMs ?? null;
  const ratio = (a, b) => (a != null && b != null ? a / b : null);
  const mib = (bytes) => bytes / (1 << 20);
  const inTurns = turns();
  const running = inTurns?.running;
  const ms = {
    // Native and WASM side by side (the blocks of octofield::bench), one thread each.
    build_native: side.build.native,
    build_wasm: side.build.wasm,
    leaf_at_native: side.leaf_at.native,
    leaf_at_wasm: side.leaf_at.wasm,
    step_native: side.step.native,
    step_native_guard_off: side.step_guard_off.native,
    step_wasm: side.step.wasm,
    step_wasm_guard_off: side.step_guard_off.wasm,
    // Natively in turns (crate/benches/turns.rs): a running world, and the build.
    step_native_in_turns: running?.on ?? null,
    step_native_all_threads: running?.on_all_threads ?? null,
    floor_native: running?.floor ?? null,
    build_native_in_turns: inTurns?.build?.one ?? null,
    build_native_all_threads: inTurns?.build?.all_threads ?? null,
    // In the page, in turns: the octree's build beside three-mesh-bvh's, and the threaded module.
    build_wasm_beside_bvh: wasm('octree/build 130k triangles'),
    build_bvh_wasm: wasm('three-mesh-bvh/build 130k triangles'),
    step_wasm_threads: report.threaded?.step.allMs ?? null,
    step_wasm_one_thread_of_threaded: report.threaded?.step.oneThreadMs ?? null,
    step_wasm_unthreaded_beside_threads: report.threaded?.step.unthreadedMs ?? null,
    build_wasm_threads: report.threaded?.build.allMs ?? null,
    build_wasm_one_thread_of_threaded: report.threaded?.build.oneThreadMs ?? null,
    build_bvh_beside_threads: report.threaded?.build.bvhMs ?? null,
    // Criterion's, for reference: its cases minutes apart, and its step a copy's first.
    criterion: {
      build: native('octree', 'build 130k triangles'),
      leaf_at: native('octree', 'leaf_at 100k random points'),
      step: native('world', 'step 100k particles'),
      step_guard_off: native('world', 'step 100k particles, guard off'),
      step_all_threads: native('world', 'step 100k particles, all threads'),
      floor: native('world', 'integrator alone 100k particles'),
    },
  };
  const figures = {
    wasm_native_ratio: {
      build: side.build.ratio,
      leaf_at: side.leaf_at.ratio,
      step: side.step.ratio,
    },
    threads_speedup: {
      step_native: running?.threads_speedup ?? null,
      step_browser: report.threaded?.step.speedup ?? null,
      build_native: inTurns?.build?.threads_speedup ?? null,
      build_browser: report.threaded?.build.speedup ?? null,
    },
    threads: availableParallelism(),
    step_over_floor: running?.step_over_floor ?? null,
    // The step's figures natively in turns: a running world, and the first step of a copy.
    turns: inTurns,
    build_over_bvh: ratio(ms.build_wasm_beside_bvh, ms.build_bvh_wasm),
    // The threaded module's build on every core, as a cross-origin isolated page builds a tree.
    build_threads_over_bvh: ratio(ms.build_wasm_threads, ms.build_bvh_beside_threads),
    tree_mib: mib(report.treeBytes),
    guard_price: {
      native_in_turns: running?.guard_price ?? null,
      native_side_by_side: side.guard_price.native,
      wasm: side.guard_price.wasm,
    },
    direction_error_deg: report.directionErrorDegrees,
    wasm_gzip_kib: gzipSync(readFileSync('web/pkg/octofield_bg.wasm'), { level: 9 }).length / 1024,
    wasm_raw_kib: readFileSync('web/pkg/octofield_bg.wasm').length / 1024,
    ms,
  };
  writeFileSync('bench.json', `${JSON.stringify(figures, null, 2)}\n`);
  const f = (x, digits = 2) => (x == null ? '(not measured)' : x.toFixed(digits));
  const w = figures.wasm_native_ratio,
    t = figures.threads_speedup;
  console.log(
    `\nfigures of one run (bench.json), each a ratio of times measured in this run, medians; native and WASM ` +
      `side by side (${SIDE_BY_SIDE_ROUNDS} rounds of blocks in turns, the median of their ratios), the steps of a running world:`,
  );
  for (const [key, value, target, detail] of [
    ['wasm_native_ratio.build', w.build, 'at most 1.3', `WASM ${f(ms.build_wasm)} ms, native ${f(ms.build_native)} ms`],
    ['wasm_native_ratio.leaf_at', w.leaf_at, 'at most 1.3', `WASM ${f(ms.leaf_at_wasm)} ms, native ${f(ms.leaf_at_native)} ms per 100k`],
    ['wasm_native_ratio.step', w.step, 'at most 1.3', `WASM ${f(ms.step_wasm)} ms, native ${f(ms.step_native)} ms`],
    [
      'threads_speedup.step_native',
      t.step_native,
      'at least 1.7',
      `1 thread ${f(ms.step_native_in_turns)} ms, ${figures.threads} threads ${f(ms.step_native_all_threads)} ms, in turns`,
    ],
    [
      'threads_speedup.step_browser',
      t.step_browser,
      'at least 1.7',
      report.threaded
        ? `1 thread ${f(ms.step_wasm_one_thread_of_threaded)} ms, ${report.threaded.threads} threads ${f(ms.step_wasm_threads)} ms ` +
          `(the single-threaded module ${f(ms.step_wasm_unthreaded_beside_threads)} ms), in turns`
        : (report.threadedMissing ?? 'no threaded module'),
    ],
    [
      'threads_speedup.build_native',
      t.build_native,
      'at least 1.7',
      `1 thread ${f(ms.build_native_in_turns)} ms, ${figures.threads} threads ${f(ms.build_native_all_threads)} ms, in turns`,
    ],
    [
      'threads_speedup.build_browser',
      t.build_browser,
      '-',
      report.threaded
        ? `1 thread ${f(ms.build_wasm_one_thread_of_threaded)} ms, ${report.threaded.threads} threads ${f(ms.build_wasm_threads)} ms, in turns`
        : (report.threadedMissing ?? 'no threaded module'),
    ],
    [
      'step_over_floor',
      figures.step_over_floor,
      'at most 3',
      `step ${f(ms.step_native_in_turns)} ms, the integrator alone ${f(ms.floor_native)} ms, native, 1 thread, in turns`,
    ],
    [
      'build_over_bvh',
      figures.build_over_bvh,
      'at most 0.5',
      `octree ${f(ms.build_wasm_beside_bvh)} ms, three-mesh-bvh ${f(ms.build_bvh_wasm)} ms, both in the page, in turns`,
    ],
    [
      'build_threads_over_bvh',
      figures.build_threads_over_bvh,
      '-',
      report.threaded
        ? `the threaded module's octree on ${report.threaded.threads} threads ${f(ms.build_wasm_threads)} ms, three-mesh-bvh ${f(ms.build_bvh_beside_threads)} ms, in turns`
        : (report.threadedMissing ?? 'no threaded module'),
    ],
    [
      'tree_mib',
      figures.tree_mib,
      'at most 2',
      `slots, jump table and, ${f(mib(report.pieceIndexBytes))} MiB of it, the leaves' piece counts (the guard asks the heightfield, so the terrain keeps no lists)`,
    ],
    ['direction_error_deg', figures.direction_error_deg, 'at most 0.01', 'worst over 100,000 random directions'],
    ['wasm_gzip_kib', figures.wasm_gzip_kib, 'under 300', `the app's module, ${f(figures.wasm_raw_kib, 0)} KiB raw`],
  ]) {
    console.log(
      `  ${key.padEnd(30)} ${f(value, typeof value === 'number' && value < 0.1 ? 4 : 2).padStart(16)}   target ${target || '-'}; ${detail}`,
    );
  }
  const g = figures.guard_price;
  console.log(
    `\nthe guard's price, the step with it on over the step with it off (target at most 1.15): ` +
      `native ${f(g.native_in_turns)} in turns (${f(g.native_side_by_side)} in the side-by-side's blocks), WASM ${f(g.wasm)} ` +
      `(${f(ms.step_wasm)} / ${f(ms.step_wasm_guard_off)} ms, side by side)`,
  );
  for (const [label, t] of Object.entries({
    'a running world': figures.turns?.running,
    'the first step of a copy': figures.turns?.first,
  })) {
    if (!t) continue;
    console.log(
      `natively in turns, ${label}: the guard's price ${f(t.guard_price)} (${f(t.on)} / ${f(t.off)} ms), ` +
        `over the integrator alone ${f(t.step_over_floor)} (${f(t.floor)} ms), 1 / ${figures.turns.threads} threads ` +
        `${f(t.threads_speedup)} (${f(t.on_all_threads)} ms)`,
    );
  }
  console.log(
    `\nthe app, dropping a 1,000,000-triangle .glb: ${((drop.importMs + drop.fieldMs) / 1000).toFixed(2)} s from the drop to its field ` +
      `built and the object in the scene (reading and importing ${(drop.importMs / 1000).toFixed(2)} s, the field ` +
      `${(drop.fieldMs / 1000).toFixed(2)} s, of which the worker's build of the scene with it ${(drop.buildMs / 1000).toFixed(2)} s; ` +
      `target under 2 s); meanwhile the page's thread was never busy for more ` +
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
