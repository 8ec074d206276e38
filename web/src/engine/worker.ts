// The one owner of the WASM module: it runs in this worker, so building a large field never
// blocks the page, and everything else talks to it through messages (protocol.ts). It runs one
// of two builds of the same binding (scripts/build-wasm.sh): the threaded module
// (web/pkg-threads/, rayon's pool on Web Workers over shared memory) where this page may share
// memory, that is where it is cross-origin isolated, else the single-threaded one (web/pkg/).
import * as single from '../../pkg/octofield.js';
import type { Engine, Library } from '../../pkg/octofield.js';
import {
  NOT_FETCHED,
  type Answers,
  type EngineInfo,
  type ImportSummary,
  type Limits,
  type ObjectData,
  type Question,
  type Request,
  type Response,
  type TerrainData,
} from './protocol';
import type { Rebuilt, Scene, Stats } from './schema';
import { LEAF_STRIDE, POSE_STRIDE, copyFloats, copyUints, readFloatsInto } from './views';
import { reasonOf } from './reason';

interface WorkerScope {
  postMessage(message: Response, transfer?: Transferable[]): void;
  onmessage: ((event: MessageEvent<Request>) => void) | null;
  /** Whether this worker may share memory with others (its page is cross-origin isolated). */
  crossOriginIsolated: boolean;
  navigator: { hardwareConcurrency: number };
}
const scope = self as unknown as WorkerScope;

/** What both modules export: the same binding, built twice. */
type Module = typeof single;
/** The threaded module adds rayon's start (wasm-bindgen-rayon's `initThreadPool`). */
type ThreadedModule = Module & { initThreadPool(threads: number): Promise<void> };

/** The threaded module's glue, when this build has one: scripts/build-wasm.sh skips it where the
 * pinned nightly cannot be had, and the <octofield-scene> library is built without it
 * (vite.lib.config.ts replaces this line). Only its loader is bundled here: an isolated page
 * fetches it, no other. */
const threadedGlue = import.meta.glob<ThreadedModule>('../../pkg-threads/octofield.js')['../../pkg-threads/octofield.js'];
/** Where the threaded module's WebAssembly is, to fetch it here as the single-threaded one is
 * (`fetchCounted`); left out with the glue (vite.lib.config.ts). */
const threadedWasm = import.meta.glob<string>('../../pkg-threads/octofield_bg.wasm', { query: '?url', import: 'default' })[
  '../../pkg-threads/octofield_bg.wasm'
];

let wasm: Module = single;
let memory: WebAssembly.Memory;
let engine: Engine | null = null;
/** Imported meshes, kept across engines: a link's models come in before its scene is built. */
let library: Library;
/** The bodies (by `Body::id`) whose meshes the page has: the last load's. */
let meshesSent = new Set<number>();
let limits: Limits;
let info: EngineInfo;

/** The WASM module, beside this script wherever it was loaded from (fetched with CORS when
 * that is another origin than the page's). The threaded one's glue finds its own, beside it. */
const WASM_URL = new URL('../../pkg/octofield_bg.wasm', import.meta.url);

/** How long the threaded module's pool may take to start before the single-threaded module
 * runs instead: its workers fetch a small script and instantiate the already compiled module. */
const POOL_TIMEOUT_MS = 15_000;

/** The engine modules' sizes, by the path each is imported by here (vite.config.ts). */
declare const __WASM_BYTES__: Record<string, number>;
const WASM_BYTES = __WASM_BYTES__;

/** The module at `url`, of `bytes` if known, saying as it comes how much of it has
 * (`fetching`): it is most of what the page waits for at first, about a megabyte, many seconds
 * on a slow link. Its size is the build's: a server's `Content-Length` is the compressed size
 * where it compresses, and whether it does is hidden from a cross-origin fetch. The body is
 * passed on as it comes, so the module still compiles while it downloads. */
async function fetchCounted(url: string | URL, bytes: number | undefined): Promise<globalThis.Response> {
  const response = await fetch(url);
  if (!response.ok || !response.body) return response;
  let total = bytes ?? null;
  let loaded = 0;
  const tell = () => scope.postMessage({ kind: 'fetching', id: 0, loaded, total });
  const counting = new TransformStream<Uint8Array, Uint8Array>({
    transform(chunk, out) {
      loaded += chunk.byteLength;
      // Not the module the build made: how much of it there is, not how far.
      if (total !== null && loaded > total) total = null;
      tell();
      out.enqueue(chunk);
    },
    flush() {
      total = loaded;
      tell();
    },
  });
  return new globalThis.Response(response.body.pipeThrough(counting), {
    status: response.status,
    statusText: response.statusText,
    headers: response.headers,
  });
}

/** The threaded module started on every core, or why not (then the single-threaded one runs). */
async function startThreaded(): Promise<{ module: ThreadedModule; exports: { memory: WebAssembly.Memory }; threads: number } | string> {
  if (!scope.crossOriginIsolated) return 'page not cross-origin isolated';
  if (!threadedGlue || !threadedWasm) return 'no threaded module in this build';
  try {
    const module = await threadedGlue();
    const exports = await module.default({
      module_or_path: fetchCounted(await threadedWasm(), WASM_BYTES['../../pkg-threads/octofield_bg.wasm']),
    });
    const threads = Math.max(1, scope.navigator.hardwareConcurrency || 1);
    // A pool's worker whose script never loads never answers (wasm-bindgen-rayon waits for each
    // one): after a while the engine starts on one thread instead of never.
    let timer: ReturnType<typeof setTimeout> | undefined;
    const late = new Promise<never>((_, reject) => {
      timer = setTimeout(
        () => reject(new Error(`its ${threads} workers did not answer within ${POOL_TIMEOUT_MS / 1000} s`)),
        POOL_TIMEOUT_MS,
      );
    });
    await Promise.race([module.initThreadPool(threads), late]).finally(() => clearTimeout(timer));
    return { module, exports, threads };
  } catch (error: unknown) {
    return `threads did not start: ${reasonOf(error)}`;
  }
}

async function start(): Promise<void> {
  const threaded = await startThreaded();
  if (typeof threaded === 'string') {
    const exports = await single
      .default({ module_or_path: fetchCounted(WASM_URL, WASM_BYTES['../../pkg/octofield_bg.wasm']) })
      .catch((error: unknown) => {
        const csp = /unsafe-eval|Content Security Policy/i.test(reasonOf(error));
        const why =
          error instanceof TypeError
            ? NOT_FETCHED
            : csp
              ? `this page's Content Security Policy refused to compile it: its script-src must allow 'wasm-unsafe-eval'`
              : reasonOf(error);
        throw new Error(`the engine's WebAssembly module could not be loaded from ${WASM_URL.href} (${why})`);
      });
    memory = exports.memory;
    info = { threads: 1, reason: threaded };
  } else {
    wasm = threaded.module;
    memory = threaded.exports.memory;
    info = { threads: threaded.threads, reason: null };
  }
  library = new wasm.Library();
  limits = JSON.parse(wasm.limits()) as Limits;
  if (wasm.leafStride() !== LEAF_STRIDE || wasm.poseStride() !== POSE_STRIDE) {
    throw new Error(`layout mismatch: WASM says ${wasm.leafStride()}/${wasm.poseStride()}, views.ts says ${LEAF_STRIDE}/${POSE_STRIDE}`);
  }
}

const ready = start();
// The page learns that this script ran, and whether the module could start: if not, it says
// why rather than waiting for answers that never come.
ready.then(
  () => scope.postMessage({ kind: 'started', id: 0, error: null, limits, engine: info }),
  (error: unknown) =>
    scope.postMessage({
      kind: 'started',
      id: 0,
      error: reasonOf(error),
      limits: null,
      engine: null,
    }),
);

function positions(e: Engine, target?: Float32Array): Float32Array {
  const length = 3 * e.particleCount();
  const out = target && target.length === length ? target : new Float32Array(length);
  readFloatsInto(memory, e.positionsPtr(), length, out);
  return out;
}

function poses(e: Engine, target?: Float32Array): Float32Array {
  const length = POSE_STRIDE * e.objectCount();
  const out = target && target.length === length ? target : new Float32Array(length);
  readFloatsInto(memory, e.posesPtr(), length, out);
  return out;
}

function stats(e: Engine): Stats {
  return JSON.parse(e.statsJson()) as Stats;
}

function load(id: number, scene: string, fresh: boolean): void {
  const progress = (fraction: number) => scope.postMessage({ kind: 'progress', id, fraction });
  const start = performance.now();
  let rebuilt: Rebuilt;
  if (engine === null) {
    engine = new wasm.Engine(scene, progress, library);
    rebuilt = { terrain: true, field: true, particles: true, objects: true };
  } else if (fresh) {
    engine.reset(scene, progress, library);
    rebuilt = { terrain: true, field: true, particles: true, objects: true };
  } else {
    rebuilt = JSON.parse(engine.update(scene, progress, library)) as Rebuilt;
  }
  const buildMs = performance.now() - start;
  const e = engine;
  const terrain: TerrainData | null = rebuilt.terrain
    ? {
        positions: copyFloats(memory, e.terrainPositionsPtr(), 3 * e.terrainVertexCount()),
        indices: copyUints(memory, e.terrainIndicesPtr(), e.terrainIndexCount()),
      }
    : null;
  const names = JSON.parse(e.objectNames()) as [string, number, number][];
  // Only bodies built since the last load bring their meshes: the page keeps the others.
  const objects: ObjectData[] | null = rebuilt.objects
    ? names.map(([name, index, id], i) =>
        meshesSent.has(id)
          ? { name, index, id, positions: null, indices: null }
          : { name, index, id, positions: e.objectPositions(i), indices: e.objectIndices(i) },
      )
    : null;
  if (objects) meshesSent = new Set(objects.map((o) => o.id));
  const pos = positions(e);
  const transfer: Transferable[] = [pos.buffer];
  if (terrain) transfer.push(terrain.positions.buffer, terrain.indices.buffer);
  for (const o of objects ?? []) if (o.positions && o.indices) transfer.push(o.positions.buffer, o.indices.buffer);
  scope.postMessage(
    {
      kind: 'loaded',
      id,
      scene: e.sceneJson(),
      rebuilt,
      terrain,
      objects,
      leftOut: JSON.parse(e.leftOut()) as string[],
      positions: pos,
      poses: poses(e),
      buildMs,
    },
    transfer,
  );
}

async function handle(request: Request): Promise<void> {
  if (request.kind === 'check') {
    const checked = JSON.parse(wasm.checkScene(request.scene)) as { scene: string; dropped: string[] };
    scope.postMessage({ kind: 'checked', id: request.id, ...checked });
    return;
  }
  if (request.kind === 'checkUrl') {
    wasm.checkModelUrl(request.url);
    scope.postMessage({ kind: 'urlChecked', id: request.id });
    return;
  }
  if (request.kind === 'forget') {
    for (const name of request.names) library.removeModel(name);
    engine?.useLibrary(library);
    scope.postMessage({ kind: 'forgotten', id: request.id, models: library.modelCount() });
    return;
  }
  if (request.kind === 'load') {
    load(request.id, request.scene, request.fresh);
    return;
  }
  if (request.kind === 'presets') {
    scope.postMessage({ kind: 'presets', id: request.id, presets: JSON.parse(wasm.scenePresets()) as [string, Scene][] });
    return;
  }
  if (request.kind === 'filesBeside') {
    const bytes = await modelBytes([request.file]);
    scope.postMessage({ kind: 'filesBeside', id: request.id, uris: JSON.parse(wasm.filesBeside(bytes)) as string[] });
    return;
  }
  if (request.kind === 'import') {
    const { file, beside } = request.model;
    const bytes = await modelBytes([file, ...beside.map(([, b]) => b)]);
    const own = bytes.subarray(0, file.size);
    const uris = beside.map(([uri]) => uri);
    const lengths = Uint32Array.from(beside, ([, b]) => b.size);
    const summary = JSON.parse(library.importModel(request.name, own, uris, bytes.subarray(file.size), lengths)) as ImportSummary;
    scope.postMessage({ kind: 'imported', id: request.id, summary });
    return;
  }
  if (engine === null) throw new Error('no scene is loaded');
  if (request.kind === 'step') {
    const start = performance.now();
    engine.step(request.steps);
    const stepMs = (performance.now() - start) / Math.max(1, request.steps);
    const target = request.buffer ? new Float32Array(request.buffer) : undefined;
    const pos = positions(engine, target);
    const s = request.stats ? stats(engine) : null;
    const p = poses(engine, request.poseBuffer ? new Float32Array(request.poseBuffer) : undefined);
    scope.postMessage({ kind: 'stepped', id: request.id, positions: pos, poses: p, stepMs, stats: s }, [pos.buffer, p.buffer]);
  } else if (request.kind === 'leaves') {
    const leaves = engine.prepareLeaves() ? copyFloats(memory, engine.leavesPtr(), LEAF_STRIDE * engine.leafCount()) : null;
    scope.postMessage({ kind: 'leaves', id: request.id, leaves }, leaves ? [leaves.buffer] : []);
  } else if (request.kind === 'explain') {
    scope.postMessage({ kind: 'explained', id: request.id, answer: explain(engine, request.question) });
  } else {
    scope.postMessage({ kind: 'stats', id: request.id, stats: stats(engine) });
  }
}

/** The bytes of a model's files, one after another. The importer refuses more than its limit,
 * but only after the bytes are in WASM memory: refuse first. */
async function modelBytes(files: Blob[]): Promise<Uint8Array> {
  const size = files.reduce((sum, f) => sum + f.size, 0);
  if (size > limits.maxImportBytes) {
    const mib = (bytes: number) => (bytes / 2 ** 20).toFixed(0);
    const what = files.length > 1 ? 'the model and its files' : 'the model';
    throw new Error(`${what} too large: ${mib(size)} MiB, more than the limit of ${mib(limits.maxImportBytes)} MiB`);
  }
  const bytes = new Uint8Array(size);
  let at = 0;
  for (const file of files) {
    bytes.set(new Uint8Array(await file.arrayBuffer()), at);
    at += file.size;
  }
  return bytes;
}

function explain(e: Engine, q: Question): Answers[keyof Answers] {
  // The element's module is built without them (the binding's `pages`).
  if (typeof e.inspect !== 'function')
    throw new Error("this engine does not explain its forces: the <octofield-scene> element's is built without them");
  switch (q.of) {
    case 'point':
      return JSON.parse(e.inspect(q.point[0], q.point[1], q.point[2])) as Answers['point'];
    case 'object':
      return JSON.parse(e.inspectBody(q.index)) as Answers['object'];
    case 'memory':
      return JSON.parse(e.memoryJson()) as Answers['memory'];
  }
}

// One request at a time, in the order they came: an import reads its file asynchronously, and
// nothing may run on the engine meanwhile.
let queue: Promise<unknown> = ready;

scope.onmessage = (event) => {
  const request = event.data;
  queue = queue
    .then(() => handle(request))
    .catch((error: unknown) => {
      // A trap (a Rust panic) leaves the module unusable: the page replaces this worker.
      const fatal = error instanceof WebAssembly.RuntimeError;
      const message = reasonOf(error);
      scope.postMessage({ kind: 'failed', id: request.id, message, fatal });
    });
};
