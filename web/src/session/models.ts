// Bringing your own model: a .glb or .gltf file becomes an object of the scene, placed where the
// camera looks, scaled to a sensible size, with a field of its own. Its triangles stay in the
// engine (an imported mesh cannot ride in a scene's JSON); the scene names it, with the address
// it came from when it came from one, so that a link can fetch it again.
import type { ImportSummary, ModelFiles } from '../engine/protocol';
import { safeDecode } from '../engine/reason';
import type { ObjectSpec, Scene } from '../engine/schema';
import type { Runtime } from '../runtime/runtime';

export interface ModelOptions {
  /** A moving object is pushed by the fields and the other objects; an obstacle only pushes. */
  moving: boolean;
  /** The paper's optional tessellation, with the longest edge a fraction of the model's size. */
  tessellate: boolean;
  edgeFraction: number;
}

/** The longest side an imported model is scaled to, in scene units. */
const MODEL_SIZE = 12;

/** The least size, in scene units, of a model that the view shows as more than a speck: the
 * terrain is 100 across, a pixel of the view from afar about a tenth. */
const SEEN = 0.1;

/** `text` without control characters (the core's: C0, DEL and C1) or spaces at its ends, for
 * a message or a label. */
export function cleanName(text: string): string {
  // biome-ignore lint/suspicious/noControlCharactersInRegex: control characters are what it removes
  return text.replace(/[\u0000-\u001f\u007f-\u009f]/g, '').trim();
}

/** The most characters of a name shown in a message or a progress label. */
const LABEL_LENGTH = 60;

/** `text` as a message or a progress label names it: `cleanName`, cut short with an ellipsis. */
export function nameLabel(text: string): string {
  const clean = cleanName(text);
  const short = firstCharacters(clean, LABEL_LENGTH);
  return short === '' ? 'model' : short.length < clean.length ? `${short}…` : short;
}

/** The first `count` characters (code points, as the core counts them) of `text`. */
function firstCharacters(text: string, count: number): string {
  return Array.from(text).slice(0, count).join('');
}

/** A name for the scene from a file name: `cleanName`, at most `maxName` characters (the core's
 * `Limits`). */
export function objectName(fileName: string, maxName: number): string {
  const clean = firstCharacters(cleanName(fileName), maxName).trim();
  return clean === '' ? 'model' : clean;
}

/** A name no other imported mesh has, in the scene or imported before in this session (the
 * history may bring back an object that names an earlier one): `base`, or `base (2)` and on,
 * `base` cut short so that the name keeps within `maxName` characters. */
export function uniqueMeshName(scene: Scene, base: string, imported: (name: string) => boolean, maxName: number): string {
  const taken = new Set(scene.objects.map((o) => (o.mesh.kind === 'imported' ? o.mesh.name : '')));
  let name = firstCharacters(base, maxName);
  for (let i = 2; taken.has(name) || imported(name); i++) {
    const suffix = ` (${i})`;
    name = `${firstCharacters(base, maxName - suffix.length)}${suffix}`;
  }
  return name;
}

/** A size to two figures, as a person writes it: 0.2, 2.0e-6. */
function roughly(x: number): string {
  return x >= 0.01 ? String(Number(x.toPrecision(2))) : x.toExponential(1);
}

/** A model placed in the scene: its object, and what to tell the user of its size when it
 * could not be scaled to `MODEL_SIZE` (null when it was). */
export interface Placed {
  object: ObjectSpec;
  note: string | null;
}

/** The object for an imported mesh, its base on the ground at `ground` (x, y, z), scaled to
 * `MODEL_SIZE` within the scene's largest scale, `maxScale`: a model drawn in metres but
 * exported as if in kilometres (2e-6 across) needs six million, which the scene would refuse
 * ("`objects[0].scale` must be at most 100000"), naming a number the user never set. */
export function placeModel(
  summary: ImportSummary,
  ground: [number, number, number],
  options: ModelOptions,
  displayName: string,
  url: string | null,
  maxScale: number,
): Placed {
  const [min, max] = [summary.min, summary.max];
  // Never 0: the core refuses a model with no size.
  const extent = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
  const scale = Math.min(MODEL_SIZE / extent, maxScale);
  const shown = extent * scale;
  const after =
    shown >= SEEN ? 'Export it in larger units to see it bigger.' : 'That is too small to see: export it in larger units to see it.';
  const note =
    scale < MODEL_SIZE / extent
      ? `It is ${roughly(extent)} units across, too small to scale up to ${MODEL_SIZE}: it is shown at the largest scale, ×${maxScale.toLocaleString('en')}, ${roughly(shown)} across. ${after}`
      : null;
  const center = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
  const lift = options.moving ? 6 : 0;
  const object: ObjectSpec = {
    name: displayName,
    mesh: { kind: 'imported', name: summary.name, url },
    moving: options.moving,
    position: [ground[0] - scale * center[0], ground[1] - scale * min[1] + lift, ground[2] - scale * center[2]],
    rotation: [0, 0, 0, 1],
    scale,
    velocity: [0, 0, 0],
    thrust: 0,
    // Strong enough to stop a wind of 8 within the dead space, and a dead space wide enough
    // (most of the model's size) that the field lifts a cloud over the model before it piles
    // up against the upwind face: measured, a 12-unit box in the cloud demo's valley lets all
    // of the cloud past with this, 40% with half the dead space.
    tree: { max_per_leaf: 4, max_depth: 7, dead_space: MODEL_SIZE * 0.85, strength: 4, surface_multiplier: 10 },
    tessellate: options.tessellate ? MODEL_SIZE * options.edgeFraction : null,
  };
  return { object, note };
}

/** Where a placed model's triangles lie in the world, unturned: its mesh's bounds (`summary`)
 * scaled and moved as `object` says. */
export function boxOf(object: ObjectSpec, summary: ImportSummary): { min: [number, number, number]; max: [number, number, number] } {
  const at = (corner: [number, number, number]) => corner.map((c, k) => object.position[k] + object.scale * c) as [number, number, number];
  return { min: at(summary.min), max: at(summary.max) };
}

/** Finds the file a model's buffer is in by the URI the model gives it: null when it is not
 * there (the import then names it); rejects with why it could not be had. */
export type FindBeside = (uri: string) => Promise<Blob | null>;

/** A model's file with the files its buffers are in (a .gltf's .bin), each found by `find`. */
export async function withFilesBeside(runtime: Runtime, file: Blob, find: FindBeside): Promise<ModelFiles> {
  // A file the core cannot read names none; its import then says why.
  const uris = await runtime.engine.filesBeside(file).catch(() => [] as string[]);
  const beside: [string, Blob][] = [];
  for (const uri of uris) {
    const found = await find(uri);
    if (found !== null) beside.push([uri, found]);
  }
  return { file, beside };
}

/** The files a .gltf keeps beside it, its buffers and textures: picked or dropped with one, they
 * are its parts, not models of their own. */
export function isPartOfModel(fileName: string): boolean {
  return /\.(bin|png|jpe?g|webp|ktx2|basis|dds)$/i.test(fileName);
}

/** Finds a buffer's file among `files` picked or dropped with the model, by the last part of its
 * URI, decoded (`parts/wing%20one.bin` is `wing one.bin`); a name in another case will do. */
export function amongFiles(files: readonly File[]): FindBeside {
  return async (uri) => {
    const name = safeDecode(uri.split(/[?#]/)[0].split('/').pop() ?? '');
    const lower = name.toLowerCase();
    return files.find((f) => f.name === name) ?? files.find((f) => f.name.toLowerCase() === lower) ?? null;
  };
}
