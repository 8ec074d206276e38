// The benchmark's step in the threaded module (web/pkg-threads/), in a worker as the app runs it
// (engine/worker.ts): one worker per pool size, so that the step on every core and the step on
// one thread of the same module are timed in turns (bench.ts). Each answers a `step` with a
// block of the core's benchmark work (`octofield::bench`, `Work::Step`): the steps of a running
// world, back to back, as the single-threaded page and the native side time them.
import type * as Wasm from '../../pkg/octofield.js';
import { reasonOf } from '../engine/reason';

type ThreadedModule = typeof Wasm & { initThreadPool(threads: number): Promise<void> };

/** What the page asks: start on `threads` threads, then time one block of steps at a time. */
export type BenchRequest = { kind: 'start'; threads: number } | { kind: 'step' };
/** What the worker answers: started, the times of a block's steps, or why it could not. */
export type BenchAnswer = { kind: 'started' } | { kind: 'stepped'; ms: number[] } | { kind: 'failed'; message: string };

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
    scope.postMessage({ kind: 'stepped', ms: Array.from(bench.time('step', () => performance.now())) });
  } catch (error: unknown) {
    scope.postMessage({ kind: 'failed', message: reasonOf(error) });
  }
};
