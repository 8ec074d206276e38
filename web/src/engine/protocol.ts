// The messages between the page and the engine worker. Bulk data travels as transferred
// typed arrays, never as JSON; scenes travel as the JSON the core parses.
import type { BodyInspection, Inspection, Rebuilt, Scene, Stats, TreeMemory } from './schema';

/** Why a file of the engine's (its script, its WASM module) did not load when the request itself
 * failed: a browser does not say whether the server is down or refused this page by its CORS
 * headers. */
export const NOT_FETCHED = 'its server did not answer, or does not allow this page to fetch it (CORS)';

/** The core's limits that the page needs (crate/wasm: `limits()`), read from the module so
 * that each is written once. */
export interface Limits {
  /** The most leaves the overlay is given; a larger tree is not drawn. */
  maxOverlayLeaves: number;
  /** The importer's limit on a file's size, checked by the page as a fetched model arrives. */
  maxImportBytes: number;
  /** Particles, all emitters together. */
  maxParticles: number;
  /** The deepest tree. */
  maxDepth: number;
  /** The longest name of an object or an imported model, in characters (code points). */
  maxName: number;
  /** The largest size, coordinate or scale a scene holds. */
  maxExtent: number;
}

/** Which of the two modules runs the engine (engine/worker.ts), and on how many threads. */
export interface EngineInfo {
  /** Threads a step spreads over: the threaded module's pool (one per core), else 1. */
  threads: number;
  /** Why the single-threaded module runs (null: the threaded one does): the page is not
   * cross-origin isolated, the build has no threaded module, or its threads did not start. */
  reason: string | null;
}

export type Request =
  /** Parse and validate a scene's text (`Scene::parse`) without building it. */
  | { kind: 'check'; id: number; scene: string }
  /** Whether a model's address may be fetched (http(s), no credentials). */
  | { kind: 'checkUrl'; id: number; url: string }
  /** Build `scene` (JSON), reusing what it can of the running world unless `fresh`. */
  | { kind: 'load'; id: number; scene: string; fresh: boolean }
  /** Advance `steps` steps; fill `buffer` and `poseBuffer` (returned from an earlier frame)
   * with the positions and the objects' poses. */
  | { kind: 'step'; id: number; steps: number; buffer: ArrayBuffer | null; poseBuffer: ArrayBuffer | null; stats: boolean }
  | { kind: 'stats'; id: number }
  /** The terrain tree's leaves for the overlay, made now (null: more than the overlay's cap). */
  | { kind: 'leaves'; id: number }
  /** The named scenes of the preset menu, the first being the default (the cloud demo). */
  | { kind: 'presets'; id: number }
  /** The URIs of the files a glTF's buffers are in (`filesBeside` in the core), for the page to
   * find before it imports the model. */
  | { kind: 'filesBeside'; id: number; file: Blob }
  /** Import a glTF file and hold the mesh under `name` for objects that name it. The files are
   * read here, off the page's thread. */
  | { kind: 'import'; id: number; name: string; model: ModelFiles }
  /** Let go of the meshes held under `names`: no scene the page can return to names them. */
  | { kind: 'forget'; id: number; names: string[] }
  /** Explain the forces at a world point, or on a moving object, or the trees' memory. */
  | { kind: 'explain'; id: number; question: Question };

/** What the inspector asks the engine. */
export type Question = { of: 'point'; point: [number, number, number] } | { of: 'object'; index: number } | { of: 'memory' };

/** The engine's answer to each question. */
export interface Answers {
  point: Inspection;
  object: BodyInspection | null;
  memory: TreeMemory[];
}

export interface TerrainData {
  positions: Float32Array;
  indices: Uint32Array;
}

/** An object's mesh in its own frame; `poses` place it. */
export interface ObjectData {
  name: string;
  /** Its index among the scene's objects (objects left out are not sent). */
  index: number;
  /** The body's build: kept through an edit of another object, new when it was built again. */
  id: number;
  /** The mesh, in the body's frame; null when this build's mesh was sent before. */
  positions: Float32Array | null;
  indices: Uint32Array | null;
}

/** A model's file, and the files its buffers are in, each under the URI the model gives it. */
export interface ModelFiles {
  file: Blob;
  beside: [string, Blob][];
}

/** What an import brought in. */
export interface ImportSummary {
  name: string;
  triangles: number;
  skipped: string[];
  /** Closed parts that were wound inside out, turned to face out (`Mesh::turn_outward`). */
  turned: number;
  /** Triangles of no area (corners in one line), left out (`Mesh::dropped_degenerate`). */
  degenerate: number;
  min: [number, number, number];
  max: [number, number, number];
}

export type Response =
  /** Once, when the worker's module has started (`error` null, with its limits and which module
   * it is) or could not (why). */
  | { kind: 'started'; id: 0; error: string | null; limits: Limits | null; engine: EngineInfo | null }
  | { kind: 'progress'; id: number; fraction: number }
  /** The engine's module on its way, before `started`: the bytes so far, and of how many (null
   * while the server has not said, or said a compressed size; `loaded` once all came). */
  | { kind: 'fetching'; id: 0; loaded: number; total: number | null }
  /** A scene the core accepts, as this version writes it, and what migrating it dropped. */
  | { kind: 'checked'; id: number; scene: string; dropped: string[] }
  | { kind: 'urlChecked'; id: number }
  | {
      kind: 'loaded';
      id: number;
      scene: string;
      rebuilt: Rebuilt;
      /** Present when the terrain was rebuilt. */
      terrain: TerrainData | null;
      /** Present when the objects were rebuilt. */
      objects: ObjectData[] | null;
      /** Objects of the scene left out because their imported mesh is not here. */
      leftOut: string[];
      positions: Float32Array;
      /** POSE_STRIDE floats per object: position.xyz, rotation.xyzw. */
      poses: Float32Array;
      buildMs: number;
    }
  | { kind: 'stepped'; id: number; positions: Float32Array; poses: Float32Array; stepMs: number; stats: Stats | null }
  | { kind: 'stats'; id: number; stats: Stats }
  /** LEAF_STRIDE floats per leaf, or null when the tree has more than `maxOverlayLeaves`. */
  | { kind: 'leaves'; id: number; leaves: Float32Array | null }
  | { kind: 'presets'; id: number; presets: [string, Scene][] }
  | { kind: 'imported'; id: number; summary: ImportSummary }
  | { kind: 'filesBeside'; id: number; uris: string[] }
  /** The meshes the worker still holds, after a `forget`. */
  | { kind: 'forgotten'; id: number; models: number }
  | { kind: 'explained'; id: number; answer: Answers[keyof Answers] }
  /** `fatal`: the module trapped and the worker must be replaced. */
  | { kind: 'failed'; id: number; message: string; fatal: boolean };
