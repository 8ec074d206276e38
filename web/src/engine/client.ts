// The page's handle on the engine worker: requests become promises, and a worker whose module
// trapped is replaced and given back the last scene that loaded.
import type { ImportSummary, Request, Response, SceneLimits } from './protocol';
import type { Scene, Stats } from './schema';

type Loaded = Extract<Response, { kind: 'loaded' }>;
type Stepped = Extract<Response, { kind: 'stepped' }>;
type Reply = Loaded | Stepped | Extract<Response, { kind: 'stats' | 'presets' | 'limits' | 'imported' }>;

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
  /** Every model imported, with the address it came from (null: a file), so that a replaced
   * worker can be given them again and a link's model is not fetched twice. */
  private imported = new Map<string, { file: Blob; url: string | null }>();

  /** `onRestart` receives the fresh load after a crash, so the views can be rebuilt. */
  constructor(private readonly onRestart: (loaded: Loaded, reason: string) => void) {
    this.spawn();
  }

  private spawn(): void {
    this.worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
    this.worker.onmessage = (event: MessageEvent<Response>) => this.receive(event.data);
    this.worker.onerror = (event) => this.restart(event.message || 'the engine worker failed');
  }

  private receive(message: Response): void {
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
}

export type { Loaded, Stepped };
