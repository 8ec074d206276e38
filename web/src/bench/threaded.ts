// The benchmark's step and build in the threaded module (web/pkg-threads/), in a worker as the app
// runs them (engine/worker.ts): one worker per pool size, so that the work on every core and on
// one thread of the same module is timed in turns (bench.ts). Each answers a `time` with a block
// of the core's benchmark work (`octofield::bench`: `Work::Step`, the steps of a running world
// back to back, or `Work::Build`, the terrain's tree), as the single-threaded page and the native
// side time them.
import type * as Wasm from '../../pkg-bench/octofield.js';
import { reasonOf } from '../engine/reason';

type ThreadedModule = typeof Wasm & { initThreadPool(threads: number): Promise<void> };

/** The work a block times in the threaded module. */
export type ThreadedWork = 'step' | 'build';
/** What the page asks: start on `threads` threads, then time one block of `work` at a time. */
export type BenchRequest = { kind: 'start'; threads: number } | { kind: 'time'; work: ThreadedWork };
/** What the worker answers: started, the times of a block's pieces, or why it could not. */
export type BenchAnswer = { kind: 'started' } | { kind: 'timed'; ms: number[] } | { kind: 'failed'; message: string };

const glue = import.meta.glob<ThreadedModule>('../../pkg-threads/octofield.js')['../../pkg-threads/octofield.js'];

interface Scope {
  postMessage(message: BenchAnswer): void;
  onmessage: ((event: MessageEvent<BenchRequest>) => void) | null;
}
const scope = self as unknown as Scope;

let bench: Wasm.BenchTerrain | null = null;

async function start(threads: number): Promise<void> {
  if (!glue) throw new Error('no threaded module in this build');
  const wasm = await glue();
  await wasm.default();
  await wasm.initThreadPool(threads);
  bench = new wasm.BenchTerrain();
}

scope.onmessage = (event) => {
  const request = event.data;
  if (request.kind === 'start') {
    start(request.threads).then(
      () => scope.postMessage({ kind: 'started' }),
      (error: unknown) => scope.postMessage({ kind: 'failed', message: reasonOf(error) }),
    );
    return;
  }
  if (!bench) {
    scope.postMessage({ kind: 'failed', message: 'not started' });
    return;
  }
  try {
    scope.postMessage({ kind: 'timed', ms: Array.from(bench.time(request.work, () => performance.now())) });
  } catch (error: unknown) {
    scope.postMessage({ kind: 'failed', message: reasonOf(error) });
  }
};
