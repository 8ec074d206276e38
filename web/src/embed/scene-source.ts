// Where a shared scene comes from: a link's fragment (or a whole link), its models fetched
// from where they came from; else the cloud demo. The app, embed.html and <octofield-scene>
// all open links this way.
import type { Loaded } from '../engine/client';
import type { Scene } from '../engine/schema';
import type { Runtime } from '../runtime/runtime';
import { decodeFragment, LinkError } from '../share/link';
import { uniqueMeshName } from '../app/models';
import { MAX_IMPORT_BYTES, MAX_OVERLAY_LEAVES } from '../engine/views';

/** A scene may fetch this many models, each at most the importer's limit. */
const MAX_FETCHED_MODELS = 16;

/** The address a scene names for a model, if it may be fetched: http(s) only (relative
 * addresses resolve against this page), never `data:`, `javascript:` or `file:`. */
function modelAddress(url: unknown): URL | null {
  if (typeof url !== 'string' || url.length > 2048) return null;
  try {
    const address = new URL(url, location.href);
    return address.protocol === 'https:' || address.protocol === 'http:' ? address : null;
  } catch {
    return null;
  }
}

/** The bytes of the model at `url` (http(s) only), without credentials; refused past the
 * importer's limit as they arrive, so that a server which gives no length cannot fill the page. */
export async function fetchModel(url: string): Promise<Blob> {
  const address = modelAddress(url);
  if (address === null) throw new Error('its address is not http(s)');
  const response = await fetch(address, { credentials: 'omit' });
  if (!response.ok) throw new Error(`${response.status} ${response.statusText}`);
  const tooLarge = () => new Error(`larger than ${MAX_IMPORT_BYTES / 2 ** 20} MiB`);
  if (Number(response.headers.get('content-length') ?? 0) > MAX_IMPORT_BYTES) throw tooLarge();
  if (response.body === null) return response.blob();
  const reader = response.body.getReader();
  const parts: Uint8Array<ArrayBuffer>[] = [];
  let size = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) return new Blob(parts);
    size += value.byteLength;
    if (size > MAX_IMPORT_BYTES) {
      void reader.cancel();
      throw tooLarge();
    }
    parts.push(value);
  }
}

/** Imports the models a scene names by address, before the scene is built (objects whose
 * model cannot be had are left out by the engine, which says so). A model already imported
 * from the same address is used again, under whatever name it has; one whose name another
 * model of this session has (a file dropped here, another address) comes in under a name of
 * its own, which the scene returned names. The text is not trusted: only the fields read here
 * are looked at, and the engine validates the rest. */
export async function fetchModels(runtime: Runtime, scene: Scene, report: (message: string) => void): Promise<Scene> {
  const objects = Array.isArray(scene.objects) ? scene.objects : [];
  const engine = runtime.engine;
  /** The name each model of this scene (by its name in the scene) has in the engine. */
  const names = new Map<string, string>();
  let fetched = 0;
  for (const o of objects) {
    const mesh = o?.mesh;
    if (mesh?.kind !== 'imported' || typeof mesh.name !== 'string' || mesh.url === null || names.has(mesh.name)) continue;
    const url = String(mesh.url);
    const here = engine.importedFrom(mesh.name);
    const known = here === url ? mesh.name : engine.importedAs(url);
    if (known !== undefined) {
      names.set(mesh.name, known);
      continue;
    }
    if (fetched++ >= MAX_FETCHED_MODELS) {
      report(`The model of "${String(o.name).slice(0, 80)}" is not fetched (at most ${MAX_FETCHED_MODELS} models a scene); it is left out.`);
      continue;
    }
    const name = here === undefined ? mesh.name : uniqueMeshName({ ...scene, objects: objects.filter((x) => x?.mesh) }, mesh.name, (n) => engine.importedFrom(n) !== undefined);
    names.set(mesh.name, name);
    try {
      await runtime.import(name, await fetchModel(url), url);
    } catch (error) {
      report(`The model of "${String(o.name).slice(0, 80)}" could not be had from ${url.slice(0, 200)} (${error instanceof Error ? error.message : String(error)}); it is left out.`);
    }
  }
  const renamed = (o: Scene['objects'][number]) => {
    const mesh = o?.mesh;
    if (mesh?.kind !== 'imported' || mesh.url === null) return o;
    const name = names.get(mesh.name);
    return name === undefined || name === mesh.name ? o : { ...o, mesh: { ...mesh, name } };
  };
  return Array.isArray(scene.objects) ? { ...scene, objects: scene.objects.map(renamed) } : scene;
}

/** Loads a scene's JSON text, its models fetched first, seen from its camera; rejects if the
 * engine refuses it. */
export async function loadSceneText(runtime: Runtime, json: string, report: (message: string) => void): Promise<Scene> {
  let scene: Scene;
  try {
    scene = JSON.parse(json) as Scene;
  } catch {
    throw new LinkError('the link holds no valid scene');
  }
  await runtime.load(await fetchModels(runtime, scene, report), true, 'move');
  return runtime.scene()!;
}

/** What the reader of an embedded scene is told once it is built: objects left out, and an
 * overlay asked for that is too large to draw. */
export function noticesOf(runtime: Runtime, loaded: Loaded): string[] {
  const notices: string[] = [];
  if (loaded.leftOut.length > 0) notices.push(`Left out: ${loaded.leftOut.join(', ')} (its model could not be had).`);
  if ((runtime.view.boxes || runtime.view.arrows) && runtime.overlayTooLarge) {
    notices.push(`The octree has too many leaves to draw (more than ${MAX_OVERLAY_LEAVES.toLocaleString('en')}), so the overlay is off.`);
  }
  return notices;
}

/** The fragment of a scene link, `#s=...`, given a link, a fragment, or nothing. */
export function fragmentOf(link: string | null): string {
  if (!link) return '';
  const hash = link.indexOf('#');
  return hash >= 0 ? link.slice(hash) : link.startsWith('s=') ? `#${link}` : '';
}

const reason = (error: unknown) => String(error instanceof Error ? error.message : error);

/** Loads the scene a link names into `runtime`; on a bad link says why, and loads the demo.
 * Rejects, having said why, when no scene can run at all (the engine's files did not load). */
export async function loadLinked(runtime: Runtime, link: string | null, report: (message: string) => void): Promise<void> {
  const demo = async () => runtime.load((await runtime.presets())[0][1], true, 'frame');
  try {
    let json: string | null = null;
    try {
      json = decodeFragment(fragmentOf(link));
    } catch (error) {
      report(`The scene's link could not be read (${reason(error)}); showing the demo.`);
    }
    if (json === null) return await demo();
    try {
      await loadSceneText(runtime, json, report);
    } catch (error) {
      if (!runtime.engine.usable) throw error;
      report(`The scene's link could not be opened (${reason(error)}); showing the demo.`);
      await demo();
    }
  } catch (error) {
    report(`The scene could not start: ${reason(error)}.`);
    throw error;
  }
}
