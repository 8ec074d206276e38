// The benchmark's step in the threaded module (web/pkg-threads/), in a worker as the app runs it
// (engine/worker.ts): one worker per pool size, so that the step on every core and the step on
// one thread of the same module are timed in turns (bench.ts). Each builds the benchmark world,
// steps it 16 times (the Morton re-sort, as natively), then answers every `step` with the time
// of one step.
import type * as Wasm from '../../pkg/octofield.js';
import { reasonOf } from '../engine/reason';

type ThreadedModule = typeof Wasm & { initThreadPool(threads: number): Promise<void> };

/** What the page asks: start on `threads` threads, then time one step at a time. */
export type BenchRequest = { kind: 'start'; threads: number } | { kind: 'step' };
/** What the worker answers: started, the time of one step, or why it could not. */
export type BenchAnswer = { kind: 'started' } | { kind: 'stepped'; ms: number } | { kind: 'failed'; message: string };

const glue = import.meta.glob<ThreadedModule>('../../pkg-threads/octofield.js')['../../pkg-threads/octofield.js'];

interface Scope {
  postMessage(message: BenchAnswer): void;
  onmessage: ((event: MessageEvent<BenchRequest>) => void) | null;
}
const scope = self as unknown as Scope;

let engine: Wasm.Engine | null = null;

async function start(threads: number): Promise<void> {
  if (!glue) throw new Error('no threaded module in this build');
  const wasm = await glue();
  await wasm.default();
  await wasm.initThreadPool(threads);
  engine = new wasm.Engine(wasm.benchmarkScene(), () => undefined, new wasm.Library());
  engine.step(16);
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
  if (!engine) {
    scope.postMessage({ kind: 'failed', message: 'not started' });
    return;
  }
  const t = performance.now();
  engine.step(1);
  scope.postMessage({ kind: 'stepped', ms: performance.now() - t });
};
