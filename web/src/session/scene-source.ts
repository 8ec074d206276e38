// Where a shared scene comes from: a link's fragment (or a whole link), its models fetched
// from where they came from; else the cloud demo. The app, embed.html and <octofield-scene>
// all open links this way: the core checks the scene's text first, nothing it names is fetched
// unless it accepts it, the scene runs at once, and its models come in behind it, each with
// progress, a timeout and a cancel.
import type { Loaded } from '../engine/client';
import { NOT_FETCHED } from '../engine/protocol';
import type { ObjectSpec, Scene } from '../engine/schema';
import type { Runtime } from '../runtime/runtime';
import { decodeFragment } from '../share/link';
import { type FindBeside, nameLabel, uniqueMeshName, withFilesBeside } from './models';
import { reasonOf } from '../engine/reason';

/** A scene may fetch this many models; the others are left out, with a message. */
const MAX_FETCHED_MODELS = 16;

/** A fetch that gets nothing for this long is given up. */
export const STALL_MS = 15_000;

/** A model a running scene names by address, not here yet: `name` is what the engine will hold
 * it under (the scene names it so), `object` the object's name, for messages. */
export interface PendingModel {
  name: string;
  url: string;
  object: string;
}

/** A scene that opened, and what is still to come or was left out of it. */
export interface Opened {
  scene: Scene;
  /** Its models to fetch, in order. */
  models: PendingModel[];
  /** What to tell the reader now: what migrating it dropped, models over the limit. */
  notes: string[];
}

/** Why a fetch of a model failed, in words. */
class FetchError extends Error {}

/** The bytes of the model at `url`, without credentials, as they arrive: `progress` hears the
 * fraction (null when the server gives no length) and the bytes so far; refused past `maxBytes`
 * (so that a server which gives no length cannot fill the page), after `STALL_MS` with nothing
 * arriving, and when `signal` aborts. The address must have passed `EngineClient.checkUrl` or
 * the scene check. A relative address is one from `base`: the page's, or the link's that
 * named it (a scene of the app's, shown on another site). */
export async function fetchModel(
  url: string,
  maxBytes: number,
  signal?: AbortSignal,
  progress?: (fraction: number | null, bytes: number) => void,
  base: string = location.href,
): Promise<Blob> {
  const stop = new AbortController();
  const cancel = () => stop.abort('cancelled');
  signal?.addEventListener('abort', cancel);
  let stall = 0;
  const waiting = () => {
    clearTimeout(stall);
    stall = window.setTimeout(() => stop.abort('stalled'), STALL_MS);
  };
  const mib = (bytes: number) => `${Math.round(bytes / 2 ** 20)} MiB`;
  const limit = `the limit of ${mib(maxBytes)}`;
  const tooLarge = (detail: string) => new FetchError(`too large: ${detail}`);
  try {
    waiting();
    const response = await fetch(new URL(url, base), { credentials: 'omit', signal: stop.signal });
    if (!response.ok) {
      const status = `${response.status} ${response.statusText}`.trim();
      throw new FetchError(response.status === 404 ? `not found (${status})` : `the server refused it (${status})`);
    }
    const length = Number(response.headers.get('content-length') ?? NaN);
    if (length > maxBytes) throw tooLarge(`the server says ${mib(length)}, more than ${limit}`);
    if (response.body === null) return await response.blob();
    const reader = response.body.getReader();
    const parts: Uint8Array<ArrayBuffer>[] = [];
    let size = 0;
    for (;;) {
      waiting();
      const { done, value } = await reader.read();
      if (done) return new Blob(parts);
      size += value.byteLength;
      if (size > maxBytes) {
        void reader.cancel().catch(() => undefined);
        throw tooLarge(`more than ${limit} arrived`);
      }
      parts.push(value);
      progress?.(length > 0 ? Math.min(1, size / length) : null, size);
    }
  } catch (error) {
    if (error instanceof FetchError) throw error;
    if (stop.signal.aborted) {
      throw new FetchError(stop.signal.reason === 'stalled' ? `timed out: nothing arrived for ${STALL_MS / 1000} s` : 'cancelled');
    }
    throw new FetchError(error instanceof TypeError ? NOT_FETCHED : reasonOf(error));
  } finally {
    clearTimeout(stall);
    signal?.removeEventListener('abort', cancel);
    // Lets go of a body left unread (a refused length) or still coming.
    stop.abort('done');
  }
}

/** The models of an accepted scene that must be fetched, and the scene naming each under the
 * name it will have here: a model already imported from the same address is used again, under
 * whatever name it has; one whose name another model of this session has (a file dropped here,
 * another address) comes in under a name of its own. At most `MAX_FETCHED_MODELS`. */
function planModels(runtime: Runtime, scene: Scene, maxName: number): Opened {
  const engine = runtime.engine;
  /** The name each model of this scene (by its name in the scene) has in the engine. */
  const names = new Map<string, string>();
  const models: PendingModel[] = [];
  const notes: string[] = [];
  for (const o of scene.objects) {
    const mesh = o.mesh;
    if (mesh.kind !== 'imported' || mesh.url === null || names.has(mesh.name)) continue;
    const url = mesh.url;
    const here = engine.importedFrom(mesh.name);
    const known = here === url ? mesh.name : engine.importedAs(url);
    if (known !== undefined) {
      names.set(mesh.name, known);
      continue;
    }
    if (models.length >= MAX_FETCHED_MODELS) {
      notes.push(`The model of "${o.name}" is not fetched (at most ${MAX_FETCHED_MODELS} models a scene); it is left out.`);
      names.set(mesh.name, mesh.name);
      continue;
    }
    const imported = (n: string) => engine.importedFrom(n) !== undefined;
    const name = here === undefined ? mesh.name : uniqueMeshName(scene, mesh.name, imported, maxName);
    names.set(mesh.name, name);
    models.push({ name, url, object: o.name });
  }
  const renamed = (o: ObjectSpec): ObjectSpec => {
    const mesh = o.mesh;
    if (mesh.kind !== 'imported' || mesh.url === null) return o;
    const name = names.get(mesh.name) ?? mesh.name;
    return name === mesh.name ? o : { ...o, mesh: { ...mesh, name } };
  };
  return { scene: { ...scene, objects: scene.objects.map(renamed) }, models, notes };
}

/** Opens a scene's JSON text: checked by the core first (nothing it names is fetched if it is
 * refused), then built and shown from its camera at once; its models are left for the caller
 * to fetch (`fetchModels`). Rejects with the core's reason. */
export async function openSceneText(runtime: Runtime, text: string): Promise<Opened> {
  const checked = await runtime.engine.check(text);
  // Checked, so the engine has started and told its limits.
  const { maxName } = await runtime.engine.limits();
  const opened = planModels(runtime, JSON.parse(checked.scene) as Scene, maxName);
  await runtime.load(opened.scene, true, 'move');
  const dropped = checked.dropped.length > 0 ? [`This older scene was brought up to date without ${checked.dropped.join(' and ')}.`] : [];
  return { ...opened, scene: runtime.scene() ?? opened.scene, notes: [...dropped, ...opened.notes] };
}

/** How a fetch beside a model goes: its progress (null fraction: the size is unknown), and
 * `done` when it is over either way. */
export interface FetchEvents {
  progress(address: string, fraction: number | null, bytes: number): void;
  done(address: string): void;
}

/** Finds a buffer's file at its URI beside `modelUrl` (itself relative to `base`), checked by the
 * rule a scene's address is held to, fetched as the model was. */
export function besideAddress(
  runtime: Runtime,
  modelUrl: string,
  base: string,
  maxBytes: number,
  signal: AbortSignal,
  events?: FetchEvents,
): FindBeside {
  return async (uri) => {
    const address = new URL(uri, new URL(modelUrl, base)).href;
    try {
      await runtime.engine.checkUrl(address);
      return await fetchModel(address, maxBytes, signal, (fraction, bytes) => events?.progress(address, fraction, bytes));
    } catch (error) {
      throw new Error(`its file ${nameLabel(uri)} could not be fetched: ${reasonOf(error)}`);
    } finally {
      events?.done(address);
    }
  };
}

/** What `fetchModels` tells its caller as each model comes in or does not. */
export interface ModelEvents {
  /** A fetch's progress (null fraction: the size is unknown), with its cancel; `done` when it
   * is over either way. */
  progress?(model: PendingModel, fraction: number | null, bytes: number, cancel: () => void): void;
  done?(model: PendingModel): void;
  /** The model is in the engine: the caller rebuilds the scene, which then has its object. */
  arrived(model: PendingModel): Promise<void>;
  /** Why it could not be had, said in full. */
  failed(message: string): void;
}

/** Fetches and imports a scene's models one after another (relative addresses from `base`),
 * until `signal` aborts (a newer scene was opened); never rejects. */
export async function fetchModels(
  runtime: Runtime,
  models: PendingModel[],
  events: ModelEvents,
  signal: AbortSignal,
  base: string = location.href,
): Promise<void> {
  const { maxImportBytes } = await runtime.engine.limits();
  for (const model of models) {
    if (signal.aborted) return;
    const one = new AbortController();
    const abort = () => one.abort();
    signal.addEventListener('abort', abort);
    try {
      const file = await fetchModel(
        model.url,
        maxImportBytes,
        one.signal,
        (fraction, bytes) => events.progress?.(model, fraction, bytes, () => one.abort()),
        base,
      );
      const files = await withFilesBeside(runtime, file, besideAddress(runtime, model.url, base, maxImportBytes, one.signal));
      events.done?.(model);
      if (signal.aborted) return;
      await runtime.import(model.name, files, model.url);
      await events.arrived(model);
    } catch (error) {
      events.done?.(model);
      if (signal.aborted) return;
      // A relative address, with where it was looked for: beside the page that opened the link.
      const address = URL.canParse(model.url, base) ? new URL(model.url, base).href : model.url;
      const from = address === model.url ? model.url.slice(0, 200) : `${model.url.slice(0, 200)} (${address.slice(0, 200)})`;
      events.failed(`The model of "${model.object}" could not be had from ${from}: ${reasonOf(error)}; it is left out.`);
    } finally {
      signal.removeEventListener('abort', abort);
    }
  }
}

/** The objects of a scene that name a model from a file this page does not have: a file cannot
 * travel in a link or survive a reload. (Models by address are fetched, and say why if not.) */
export function leftOutFiles(runtime: Runtime, scene: Scene): string[] {
  return scene.objects
    .filter((o) => o.mesh.kind === 'imported' && o.mesh.url === null && runtime.engine.importedFrom(o.mesh.name) === undefined)
    .map((o) => o.name);
}

/** What the reader of an embedded scene is told once it is built: objects left out, and an
 * overlay asked for that is too large to draw. */
export async function noticesOf(runtime: Runtime, scene: Scene, loaded: Loaded): Promise<string[]> {
  const notices: string[] = [];
  const files = loaded.leftOut.length > 0 ? leftOutFiles(runtime, scene) : [];
  if (files.length > 0) notices.push(`Left out: ${files.join(', ')} (a model from a file cannot travel in a link).`);
  if ((runtime.view.boxes || runtime.view.arrows) && runtime.overlayTooLarge) {
    const { maxOverlayLeaves } = await runtime.engine.limits();
    notices.push(`The octree has too many leaves to draw (more than ${maxOverlayLeaves.toLocaleString('en')}), so the overlay is off.`);
  }
  return notices;
}

/** The fragment of a scene link, `#s=...`, given a link, a fragment, or nothing. */
export function fragmentOf(link: string | null): string {
  if (!link) return '';
  const hash = link.indexOf('#');
  return hash >= 0 ? link.slice(hash) : link.startsWith('s=') ? `#${link}` : '';
}

/** Where a link was made: a whole link of the app's, whose scene's relative model addresses
 * are the app's; else (a fragment alone) this page. */
function linkBase(link: string): string {
  try {
    const url = new URL(link);
    if (url.protocol === 'http:' || url.protocol === 'https:') return url.href;
  } catch {
    // Not a whole link.
  }
  return location.href;
}

/** Loads the scene a link names into `runtime`, its models fetched behind it until `signal`
 * aborts; on a bad link, or a link with no scene in it, says why, and the scene that runs goes on
 * (an element given a new link), or with none the demo loads. Rejects, having said why, when no
 * scene can run at all (the engine's files did not load). */
export async function loadLinked(
  runtime: Runtime,
  link: string | null,
  report: (message: string) => void,
  signal: AbortSignal,
): Promise<void> {
  // A bad link takes nothing away: a writer's running flight stayed no longer than a typo.
  const running = runtime.scene() !== null;
  const instead = running ? 'the scene before it goes on' : 'showing the demo';
  const demo = async () => {
    if (!running) await runtime.load((await runtime.presets())[0][1], true, 'frame');
  };
  try {
    let json: string | null = null;
    const given = link?.trim() ?? '';
    try {
      json = decodeFragment(fragmentOf(given));
      if (json === null && given !== '' && given !== '#') {
        const shown = given.length > 80 ? `${given.slice(0, 80)}…` : given;
        report(
          `The scene's link (${shown}) has no scene in it: a scene's link ends in #s= and the scene, as Copy link gives it; ${instead}.`,
        );
      }
    } catch (error) {
      report(`The scene's link could not be read (${reasonOf(error)}); ${instead}.`);
    }
    if (json === null) return await demo();
    let opened: Opened;
    try {
      opened = await openSceneText(runtime, json);
    } catch (error) {
      if (!runtime.engine.usable) throw error;
      report(`The scene's link could not be opened (${reasonOf(error)}); ${instead}.`);
      return await demo();
    }
    for (const note of opened.notes) report(note);
    void fetchModels(
      runtime,
      opened.models,
      {
        arrived: async () => {
          const scene = runtime.scene();
          if (scene && !signal.aborted) await runtime.load(scene).catch((e: unknown) => report(reasonOf(e)));
        },
        failed: report,
      },
      signal,
      linkBase(given),
    );
  } catch (error) {
    report(`The scene could not start: ${reasonOf(error)}.`);
    throw error;
  }
}
