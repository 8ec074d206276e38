// The page's handle on the engine worker: requests become promises, and a worker whose module
// trapped is replaced and given back the last scene that loaded.
import { NOT_FETCHED, type Answers, type ImportSummary, type Question, type Request, type Response, type SceneLimits } from './protocol';
import type { Scene, Stats } from './schema';
import workerScript from './worker.ts?worker&url';

/** Where the worker's script is: beside this module, wherever it was loaded from. */
const WORKER_URL = new URL(workerScript, import.meta.url).href;

type Loaded = Extract<Response, { kind: 'loaded' }>;
type Stepped = Extract<Response, { kind: 'stepped' }>;
type Reply = Loaded | Stepped | Extract<Response, { kind: 'stats' | 'presets' | 'limits' | 'imported' | 'explained' }>;

/** A worker running the engine's script from `WORKER_URL`, even when that is on another origin
 * (the <octofield-scene> library on a CDN): a page may only start a worker from a script of its
 * own origin, so the worker is a one-line `blob:` module of this page's that imports the real
 * script. That import, and the WASM module the script fetches beside itself, are requests to
 * the library's origin, which must allow them (CORS). */
function startWorker(): Worker {
  const source = `import ${JSON.stringify(WORKER_URL)};`;
  const blob = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
  const worker = new Worker(blob, { type: 'module' });
  URL.revokeObjectURL(blob);
  return worker;
}

/** Why the worker's script did not load, as far as a page can tell: a worker's failed import
 * says nothing, so the script is fetched again to see what answers. */
async function whyNotLoaded(url: string): Promise<string> {
  try {
    const response = await fetch(url, { credentials: 'omit' });
    return response.ok ? 'it did not run' : `${response.status} ${response.statusText}`.trim();
  } catch {
    return NOT_FETCHED;
  }
}


interface Pending {
  resolve: (reply: Reply) => void;
  reject: (error: Error) => void;
  progress?: (fraction: number) => void;
}

/** An error the engine reported for a request: the scene or a parameter is at fault. */
export class EngineError extends Error {}

type RequestBody = Request extends infer R ? (R extends Request ? Omit<R, 'id'> : never) : never;

export class EngineClient {
  private worker!: Worker;
  private nextId = 1;
  private pending = new Map<number, Pending>();
  private lastGood: string | null = null;
  private stopped = false;
  /** Whether the running worker has said it started (its script loaded, its module too). */
  private started = false;
  /** Why the engine cannot run here (its files could not be loaded), once that is known: every
   * request then fails with it, and no worker is started again. */
  private broken: string | null = null;
  /** Every model imported, with the address it came from (null: a file), so that a replaced
   * worker can be given them again and a link's model is not fetched twice. */
  private imported = new Map<string, { file: Blob; url: string | null }>();

  /** `onRestart` receives the fresh load after a crash, so the views can be rebuilt. */
  constructor(private readonly onRestart: (loaded: Loaded, reason: string) => void) {
    this.spawn();
  }

  private spawn(): void {
    this.started = false;
    this.worker = startWorker();
    this.worker.onmessage = (event: MessageEvent<Response>) => this.receive(event.data);
    this.worker.onerror = (event) => {
      if (this.started) this.restart(event.message || 'the engine worker failed');
      else
        void whyNotLoaded(WORKER_URL).then((why) => this.fail(`the engine's script could not be loaded from ${WORKER_URL} (${why})`));
    };
  }

  /** Whether the engine can run here at all: false once its files are known not to load. */
  get usable(): boolean {
    return this.broken === null && !this.stopped;
  }

  /** The engine cannot run: pending and later requests fail with `reason`. */
  private fail(reason: string): void {
    this.broken = reason;
    this.worker.terminate();
    for (const p of this.pending.values()) p.reject(new EngineError(reason));
    this.pending.clear();
  }

  private receive(message: Response): void {
    if (message.kind === 'started') {
      this.started = true;
      if (message.error !== null) this.fail(message.error);
      return;
    }
    const pending = this.pending.get(message.id);
    if (!pending) return;
    if (message.kind === 'progress') {
      pending.progress?.(message.fraction);
      return;
    }
    this.pending.delete(message.id);
    if (message.kind === 'failed') {
      pending.reject(new EngineError(message.message));
      if (message.fatal) this.restart(message.message);
      return;
    }
    if (message.kind === 'loaded') this.lastGood = message.scene;
    pending.resolve(message);
  }

  private restart(reason: string): void {
    this.worker.terminate();
    for (const p of this.pending.values()) p.reject(new EngineError(`the engine stopped: ${reason}`));
    this.pending.clear();
    this.spawn();
    if (this.lastGood !== null) {
      const scene = this.lastGood;
      // A model the fresh worker refuses now is left out of the scene, which still comes back.
      Promise.allSettled([...this.imported].map(([name, { file }]) => this.send({ kind: 'import', name, file })))
        .then(() => this.load(scene, true))
        .then((loaded) => this.onRestart(loaded, reason))
        .catch(() => undefined);
    }
  }

  private send(body: RequestBody, transfer: Transferable[] = [], progress?: (f: number) => void): Promise<Reply> {
    if (this.stopped) return Promise.reject(new EngineError('the engine was stopped'));
    if (this.broken !== null) return Promise.reject(new EngineError(this.broken));
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, progress });
      this.worker.postMessage({ ...body, id } as Request, transfer);
    });
  }

  /** Builds a scene (JSON). `fresh` starts over; otherwise only what changed is rebuilt. */
  load(scene: string, fresh: boolean, progress?: (fraction: number) => void): Promise<Loaded> {
    return this.send({ kind: 'load', scene, fresh }, [], progress) as Promise<Loaded>;
  }

  /** Steps, returning the positions and poses in the recycled arrays when they fit. */
  step(steps: number, recycled: Float32Array | null, recycledPoses: Float32Array | null, stats: boolean): Promise<Stepped> {
    const buffer = recycled ? (recycled.buffer as ArrayBuffer) : null;
    const poseBuffer = recycledPoses ? (recycledPoses.buffer as ArrayBuffer) : null;
    const transfer = [buffer, poseBuffer].filter((b): b is ArrayBuffer => b !== null);
    return this.send({ kind: 'step', steps, buffer, poseBuffer, stats }, transfer) as Promise<Stepped>;
  }

  /** The named scenes of the preset menu, the default first. */
  async presets(): Promise<[string, Scene][]> {
    const reply = await this.send({ kind: 'presets' });
    return (reply as Extract<Response, { kind: 'presets' }>).presets;
  }

  /** The core's limits on a scene, for the ranges of the page's controls. */
  async limits(): Promise<SceneLimits> {
    const reply = await this.send({ kind: 'limits' });
    return (reply as Extract<Response, { kind: 'limits' }>).limits;
  }

  /** Imports a glTF file under `name`; rejects with the importer's message. */
  async import(name: string, file: Blob, url: string | null): Promise<ImportSummary> {
    const reply = await this.send({ kind: 'import', name, file });
    this.imported.set(name, { file, url });
    return (reply as Extract<Response, { kind: 'imported' }>).summary;
  }

  /** Where the model imported under `name` in this session came from: its address, null for a
   * file, undefined if there is none (names must stay unique). */
  importedFrom(name: string): string | null | undefined {
    return this.imported.get(name)?.url;
  }

  /** The name a model fetched from `url` was imported under in this session, if it was. */
  importedAs(url: string): string | undefined {
    for (const [name, model] of this.imported) if (model.url === url) return name;
    return undefined;
  }

  /** Stops the worker for good (the page or element is going away). */
  terminate(): void {
    this.stopped = true;
    this.imported.clear();
    this.worker.terminate();
    for (const p of this.pending.values()) p.reject(new EngineError('the engine was stopped'));
    this.pending.clear();
  }

  async stats(): Promise<Stats> {
    const reply = await this.send({ kind: 'stats' });
    return (reply as Extract<Response, { kind: 'stats' }>).stats;
  }

  /** The engine's explanation of the forces at a point, on a moving object, or of memory. */
  async explain<Q extends Question>(question: Q): Promise<Answers[Q['of']]> {
    const reply = await this.send({ kind: 'explain', question });
    return (reply as Extract<Response, { kind: 'explained' }>).answer as Answers[Q['of']];
  }
}

export type { Loaded, Stepped };
