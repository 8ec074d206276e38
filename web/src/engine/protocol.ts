// The messages between the page and the engine worker. Bulk data travels as transferred
// typed arrays, never as JSON; scenes travel as the JSON the core parses.
import type { Rebuilt, Stats } from './schema';

export type Request =
  /** Build `scene` (JSON), reusing what it can of the running world unless `fresh`. */
  | { kind: 'load'; id: number; scene: string; fresh: boolean }
  /** Advance `steps` steps; fill `buffer` (returned from an earlier frame) with the positions. */
  | { kind: 'step'; id: number; steps: number; buffer: ArrayBuffer | null; stats: boolean }
  | { kind: 'stats'; id: number }
  /** The core's default scene (the paper's cloud demo), as JSON. */
  | { kind: 'default-scene'; id: number };

export interface TerrainData {
  positions: Float32Array;
  indices: Uint32Array;
}

export type Response =
  | { kind: 'progress'; id: number; fraction: number }
  | {
      kind: 'loaded';
      id: number;
      scene: string;
      rebuilt: Rebuilt;
      /** Present when the terrain was rebuilt. */
      terrain: TerrainData | null;
      /** Present when the field was rebuilt; LEAF_STRIDE floats per leaf. */
      leaves: Float32Array | null;
      positions: Float32Array;
      stats: Stats;
      buildMs: number;
    }
  | { kind: 'stepped'; id: number; positions: Float32Array; stepMs: number; stats: Stats | null }
  | { kind: 'stats'; id: number; stats: Stats }
  | { kind: 'default-scene'; id: number; scene: string }
  /** `fatal`: the module trapped and the worker must be replaced. */
  | { kind: 'failed'; id: number; message: string; fatal: boolean };
