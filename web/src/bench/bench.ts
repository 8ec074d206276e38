// The in-browser benchmark: the same scene and the same work as the native benches
// (crate/benches), timed with performance.now(). `npm run bench` runs this page in headless
// Chromium: it reads the page's own figures (the build beside three-mesh-bvh's, the threaded
// step), then asks for blocks of the core's benchmark work in turns with the native side
// (`benchBlock`), and prints all beside the native figures.
import { BufferAttribute, BufferGeometry } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import init, { BenchTerrain } from '../../pkg-bench/octofield.js';
import type { BenchAnswer, BenchRequest, ThreadedWork } from './threaded';
import { reasonOf } from '../engine/reason';

/** What the page measures: times, and the benchmark tree's figures that are not times. */
export interface BenchReport {
  results: BenchResult[];
  /** All the terrain's tree keeps, and of it its leaves' piece counts (`Tree::piece_index_bytes`). */
  treeBytes: number;
  pieceIndexBytes: number;
  directionErrorDegrees: number;
  /** The benchmark's step and the terrain's build in the threaded module, on every core and on
   * one thread of the same module; null when it could not run here, `threadedMissing` saying
   * why. */
  threaded: { threads: number; step: ThreadedTimes; build: ThreadedTimes } | null;
  threadedMissing: string | null;
}

/** One work's medians of block medians, timed in turns: in the threaded module on every core
 * and on one thread, in the single-threaded module, and (the build only) three-mesh-bvh's BVH
 * of the same triangles; and the median of the rounds' ratios of one thread to every core. */
export interface ThreadedTimes {
  allMs: number;
  oneThreadMs: number;
  unthreadedMs: number;
  bvhMs: number | null;
  speedup: number;
}

export interface BenchResult {
  name: string;
  /** Mean milliseconds per iteration. */
  meanMs: number;
  medianMs: number;
  iterations: number;
}

const median = (times: number[]): number => [...times].sort((a, b) => a - b)[Math.floor(times.length / 2)];

function summary(name: string, times: number[]): BenchResult {
  return {
    name,
    meanMs: times.reduce((a, b) => a + b, 0) / times.length,
    medianMs: median(times),
    iterations: times.length,
  };
}

/** Times `fs` in turns, `warmup` rounds and then `iterations`, so that a machine whose speed
 * drifts weighs on each alike. */
function inTurns(names: string[], warmup: number, iterations: number, fs: (() => void)[]): BenchResult[] {
  const times: number[][] = fs.map(() => []);
  for (let i = 0; i < warmup + iterations; i++) {
    fs.forEach((f, k) => {
      const t = performance.now();
      f();
      if (i >= warmup) times[k].push(performance.now() - t);
    });
  }
  return names.map((name, k) => summary(name, times[k]));
}

/** A worker of threaded.ts, started on `threads` threads. */
async function threadedWorker(threads: number): Promise<{ ask(request: BenchRequest): Promise<BenchAnswer>; stop(): void }> {
  const worker = new Worker(new URL('./threaded.ts', import.meta.url), { type: 'module' });
  const ask = (request: BenchRequest) =>
    new Promise<BenchAnswer>((resolve, reject) => {
      worker.onmessage = (event: MessageEvent<BenchAnswer>) => resolve(event.data);
      worker.onerror = (event) => reject(new Error(event.message || 'the benchmark worker failed'));
      worker.postMessage(request);
    });
  const started = await ask({ kind: 'start', threads });
  if (started.kind === 'failed') {
    worker.terminate();
    throw new Error(started.message);
  }
  return { ask, stop: () => worker.terminate() };
}

/** Rounds of the threaded module's blocks, each side's first in turn. */
const THREADED_ROUNDS = 12;

/** A side of a round: one block's pieces' milliseconds. */
type Side = () => Promise<number[]>;

type ThreadedWorker = Awaited<ReturnType<typeof threadedWorker>>;

/** `work` (`octofield::bench::Work`) in the threaded module on every core and on one thread, in
 * this page's single-threaded module, and `more` if given, in blocks, in turns (the side that
 * goes first alternating): the median over rounds of the ratio of a round's one-thread and
 * every-core block medians is what `threads_speedup` is made of. */
async function inTurnsThreaded(workers: ThreadedWorker[], bench: BenchTerrain, work: ThreadedWork, more?: Side): Promise<ThreadedTimes> {
  const sides: Side[] = [
    ...workers.map((w) => async () => {
      const answer = await w.ask({ kind: 'time', work });
      if (answer.kind !== 'timed') throw new Error(answer.kind === 'failed' ? answer.message : 'no answer');
      return answer.ms;
    }),
    async () => Array.from(bench.time(work, () => performance.now())),
    ...(more ? [more] : []),
  ];
  const blocks: number[][] = sides.map(() => []);
  const ratios: number[] = [];
  for (let round = 0; round < THREADED_ROUNDS; round++) {
    const order = sides.map((_, k) => (round % 2 ? sides.length - 1 - k : k));
    const medians: number[] = [];
    for (const k of order) {
      medians[k] = median(await sides[k]());
      blocks[k].push(medians[k]);
    }
    ratios.push(medians[1] / medians[0]);
  }
  const [allMs, oneThreadMs, unthreadedMs, bvhMs] = blocks.map(median);
  return { allMs, oneThreadMs, unthreadedMs, bvhMs: bvhMs ?? null, speedup: median(ratios) };
}

/** The step and the build in the threaded module, with the build's BVH beside them
 * (`bvhBlock`). */
async function threaded(bench: BenchTerrain, bvhBlock: Side): Promise<Pick<BenchReport, 'threaded' | 'threadedMissing'>> {
  if (!crossOriginIsolated) return { threaded: null, threadedMissing: 'page not cross-origin isolated' };
  const threads = navigator.hardwareConcurrency || 1;
  try {
    const workers = [await threadedWorker(threads), await threadedWorker(1)];
    const step = await inTurnsThreaded(workers, bench, 'step');
    const build = await inTurnsThreaded(workers, bench, 'build', bvhBlock);
    for (const w of workers) w.stop();
    return { threaded: { threads, step, build }, threadedMissing: null };
  } catch (error: unknown) {
    return {
      threaded: null,
      threadedMissing: `the threaded module did not run: ${reasonOf(error)}`,
    };
  }
}

/** The module and the benchmark's work (`octofield::bench`), made once for the page. */
const terrain: Promise<BenchTerrain> = init().then(() => new BenchTerrain());

async function run(): Promise<BenchReport> {
  const bench = await terrain;
  // three-mesh-bvh's BVH (its defaults) of the same triangles beside the octree's build.
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(bench.positions(), 3));
  geometry.setIndex(new BufferAttribute(bench.indices(), 1));
  const index = geometry.index!.array.slice();
  const buildBvh = () => {
    // The BVH reorders the index in place: each build starts from the mesh's own order.
    geometry.index!.array.set(index);
    new MeshBVH(geometry);
  };
  const [build, bvh] = inTurns(['octree/build 130k triangles', 'three-mesh-bvh/build 130k triangles'], 2, 12, [
    () => bench.buildTree(),
    buildBvh,
  ]);
  // A block of the BVH's is one build.
  const bvhBlock = async () => {
    const start = performance.now();
    buildBvh();
    return [performance.now() - start];
  };
  const figures = JSON.parse(bench.figures());
  return { results: [build, bvh], ...figures, ...(await threaded(bench, bvhBlock)) };
}

/** One block of the work named `work` (`octofield::bench::Work`): its pieces' milliseconds.
 * scripts/bench-browser.mjs asks for these in turns with the same blocks natively. */
async function block(work: string): Promise<number[]> {
  return Array.from((await terrain).time(work, () => performance.now()));
}

declare global {
  interface Window {
    benchResults: Promise<BenchReport>;
    benchBlock: typeof block;
  }
}

window.benchResults = run();
window.benchBlock = block;
window.benchResults.then(
  ({ results }) => {
    const table = document.querySelector('#results')!;
    table.innerHTML = '<tr><th>benchmark</th><th>mean</th><th>median</th><th>iterations</th></tr>';
    for (const r of results) {
      const row = document.createElement('tr');
      row.innerHTML = `<td>${r.name}</td><td>${r.meanMs.toFixed(2)} ms</td><td>${r.medianMs.toFixed(2)} ms</td><td>${r.iterations}</td>`;
      table.appendChild(row);
    }
    document.querySelector('#status')!.textContent = 'Done.';
  },
  (error: unknown) => {
    document.querySelector('#status')!.textContent = `Failed: ${String(error)}`;
  },
);
