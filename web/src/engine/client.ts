// The page's handle on the engine worker: requests become promises, and a worker whose module
// trapped is replaced and given back the last scene that loaded (a few times, not forever).
import {
  NOT_FETCHED,
  type Answers,
  type EngineInfo,
  type ImportSummary,
  type Limits,
  type ModelFiles,
  type Question,
  type Request,
  type Response,
} from './protocol';
import type { Scene, Stats } from './schema';
import workerScript from './worker.ts?worker&url';
import { reasonOf } from './reason';

/** Where the worker's script is: beside this module, wherever it was loaded from. */
const WORKER_URL = new URL(workerScript, import.meta.url).href;

type Loaded = Extract<Response, { kind: 'loaded' }>;
type Stepped = Extract<Response, { kind: 'stepped' }>;
type Checked = Extract<Response, { kind: 'checked' }>;
type Reply = Exclude<Response, { kind: 'started' | 'progress' | 'fetching' | 'failed' }>;

/** A worker that stops is started again at most this many times within `RESTART_WINDOW_MS`:
 * one that stops every time (a scene that traps as it loads, a broken module) would otherwise
 * be restarted forever. */
const MAX_RESTARTS = 2;
const RESTART_WINDOW_MS = 60_000;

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
    // Fetched, yet it did not run in the worker: a page's Content Security Policy, most likely.
    return response.ok
      ? 'it is there, but did not run: a Content Security Policy of this page may block it, and must allow it in worker-src, with blob:'
      : `${response.status} ${response.statusText}`.trim();
  } catch {
    return NOT_FETCHED;
  }
}

interface Pending {
  kind: Request['kind'];
  started: number;
  resolve: (reply: Reply) => void;
  reject: (error: Error) => void;
  progress?: (fraction: number) => void;
}

/** An error the engine reported for a request: the scene or a parameter is at fault. */
export class EngineError extends Error {}

/** What the page hears of the worker besides its answers. */
export interface EngineEvents {
  /** A fresh worker is running `loaded`, the last good scene: the old one stopped (`crashed`,
   * for `reason`), or its build was cancelled. */
  restarted(loaded: Loaded, reason: string, crashed: boolean): void;
  /** The engine cannot run any more (its files did not load, or it kept stopping): said once. */
  failed(reason: string): void;
  /** The first worker's module on its way: bytes so far, of how many if known (`fetching`). */
  fetching?(loaded: number, total: number | null): void;
}

type RequestBody = Request extends infer R ? (R extends Request ? Omit<R, 'id'> : never) : never;

export class EngineClient {
  private worker!: Worker;
  private nextId = 1;
  private pending = new Map<number, Pending>();
  private lastGood: string | null = null;
  private stopped = false;
  /** Whether the running worker has said it started (its script loaded, its module too). */
  private started = false;
  /** When the worker was last restarted after it stopped, within the last minute. */
  private restarts: number[] = [];
  /** Why the engine cannot run here (its files could not be loaded, or it kept stopping), once
   * that is known: every request then fails with it, and no worker is started again. */
  private broken: string | null = null;
  /** Which module the running worker runs, once it has started. */
  private engineInfo: EngineInfo | null = null;
  private limitsKnown: Promise<Limits>;
  private gotLimits!: (limits: Limits) => void;
  /** Every model imported, with the address it came from (null: a file), so that a replaced
   * worker can be given them again and a link's model is not fetched twice. */
  private imported = new Map<string, { model: ModelFiles; url: string | null }>();

  constructor(private readonly events: EngineEvents) {
    this.limitsKnown = new Promise((resolve) => (this.gotLimits = resolve));
    this.spawn();
  }

  private spawn(): void {
    this.started = false;
    this.worker = startWorker();
    this.worker.onmessage = (event: MessageEvent<Response>) => this.receive(event.data);
    this.worker.onerror = (event) => {
      // Handled here: the page says what happened, the console need not.
      event.preventDefault();
      if (this.started) this.restart(event.message || 'the engine worker failed');
      else void whyNotLoaded(WORKER_URL).then((why) => this.fail(`the engine's script could not be loaded from ${WORKER_URL} (${why})`));
    };
  }

  /** Whether the engine can run here at all: false once its files are known not to load. */
  get usable(): boolean {
    return this.broken === null && !this.stopped;
  }

  /** Which module runs the engine and on how many threads, once it has started (null before). */
  info(): EngineInfo | null {
    return this.engineInfo;
  }

  /** The core's limits, once its module has started. */
  limits(): Promise<Limits> {
    return this.limitsKnown;
  }

  /** The engine cannot run: pending and later requests fail with `reason`, and the page is
   * told. */
  private fail(reason: string): void {
    if (this.broken !== null) return;
    this.broken = reason;
    this.worker.terminate();
    this.rejectAll(reason);
    this.events.failed(reason);
  }

  private rejectAll(reason: string): void {
    for (const p of this.pending.values()) p.reject(new EngineError(reason));
    this.pending.clear();
  }

  private receive(message: Response): void {
    if (message.kind === 'started') {
      this.started = true;
      this.engineInfo = message.engine;
      if (message.error !== null) this.fail(message.error);
      else if (message.limits) this.gotLimits(message.limits);
      return;
    }
    if (message.kind === 'fetching') {
      if (this.engineInfo === null) this.events.fetching?.(message.loaded, message.total);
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

  /** The worker stopped: a fresh one gets the last good scene back, unless there was none yet
   * (a scene that stops the engine as it first loads would only stop it again) or it has
   * stopped too often of late. */
  private restart(reason: string): void {
    const now = performance.now();
    this.restarts = this.restarts.filter((t) => now - t < RESTART_WINDOW_MS);
    if (this.lastGood === null) {
      this.fail(`the engine stopped before any scene ran (${reason})`);
      return;
    }
    if (this.restarts.length >= MAX_RESTARTS) {
      this.fail(`the engine stopped ${MAX_RESTARTS + 1} times within a minute (${reason}), so it is not started again: reload the page`);
      return;
    }
    this.restarts.push(now);
    this.replace(`the engine stopped: ${reason}`, reason, true);
  }

  /** A fresh worker in place of this one, given the models and the last good scene again;
   * whatever was asked of the old one fails with `why`. */
  private replace(why: string, reason: string, crashed: boolean): void {
    this.worker.terminate();
    this.rejectAll(why);
    this.spawn();
    const scene = this.lastGood;
    // A model the fresh worker refuses now is left out of the scene, which still comes back.
    const models = [...this.imported].map(([name, { model }]) => this.send({ kind: 'import', name, model }));
    if (scene === null) return;
    Promise.allSettled(models)
      .then(() => this.load(scene, true))
      .then(
        (loaded) => this.events.restarted(loaded, reason, crashed),
        (error: unknown) => {
          if (this.usable) this.fail(`the engine could not be started again (${reasonOf(error)}): reload the page`);
        },
      );
  }

  /** Stops a build that has been running for `after` milliseconds or more, for a new scene that
   * should not wait for it (a field of millions of nodes can take seconds before the budget
   * refuses it): the worker is replaced, the build fails with `why`, and the scene that ran
   * before comes back. False if no such build is under way. */
  cancelBuild(why: string, after = 0): boolean {
    const now = performance.now();
    const slow = [...this.pending.values()].some((p) => p.kind === 'load' && now - p.started >= after);
    if (!slow || !this.usable) return false;
    this.replace(why, why, false);
    return true;
  }

  private send(body: RequestBody, transfer: Transferable[] = [], progress?: (f: number) => void): Promise<Reply> {
    if (this.stopped) return Promise.reject(new EngineError('the engine was stopped'));
    if (this.broken !== null) return Promise.reject(new EngineError(this.broken));
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { kind: body.kind, started: performance.now(), resolve, reject, progress });
      this.worker.postMessage({ ...body, id } as Request, transfer);
    });
  }

  /** Parses and validates a scene's text in the core, building nothing: the scene as this
   * version writes it, and what migrating it dropped; rejects with the field at fault. */
  check(text: string): Promise<Checked> {
    return this.send({ kind: 'check', scene: text }) as Promise<Checked>;
  }

  /** Rejects with the reason when a model's address may not be fetched. */
  async checkUrl(url: string): Promise<void> {
    await this.send({ kind: 'checkUrl', url });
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

  /** The terrain tree's leaves for the overlay, or null when it has too many to draw. */
  async leaves(): Promise<Float32Array | null> {
    const reply = await this.send({ kind: 'leaves' });
    return (reply as Extract<Response, { kind: 'leaves' }>).leaves;
  }

  /** The named scenes of the preset menu, the default first. */
  async presets(): Promise<[string, Scene][]> {
    const reply = await this.send({ kind: 'presets' });
    return (reply as Extract<Response, { kind: 'presets' }>).presets;
  }

  /** Imports a glTF file under `name`; rejects with the importer's message. */
  async import(name: string, model: ModelFiles, url: string | null): Promise<ImportSummary> {
    const reply = await this.send({ kind: 'import', name, model });
    this.imported.set(name, { model, url });
    return (reply as Extract<Response, { kind: 'imported' }>).summary;
  }

  /** The URIs of the files a glTF's buffers are in; rejects with the importer's message. */
  async filesBeside(file: Blob): Promise<string[]> {
    const reply = await this.send({ kind: 'filesBeside', file });
    return (reply as Extract<Response, { kind: 'filesBeside' }>).uris;
  }

  /** Lets go of every imported model except those named in `keep` (the scenes the page can
   * still return to): the worker's meshes and the files kept here for a restart. Resolves with
   * how many models the worker still holds. */
  async keepOnly(keep: Set<string>): Promise<number> {
    const names = [...this.imported.keys()].filter((name) => !keep.has(name));
    for (const name of names) this.imported.delete(name);
    const reply = await this.send({ kind: 'forget', names });
    return (reply as Extract<Response, { kind: 'forgotten' }>).models;
  }

  /** The models imported in this session and still held (the worker holds the same). */
  models(): string[] {
    return [...this.imported.keys()];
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

export type { Checked, Loaded, Stepped };
