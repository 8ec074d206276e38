// The one owner of the WASM module on the teaching page: it turns a figure's state into the
// quadtree model that the drawing shows. Trees here are tiny, so this runs on the page itself.
import init, { Figure, figurePreset, figureStrides } from '../../pkg/octofield.js';
import type { TreeParams } from '../engine/schema';

/** Floats per leaf from `Figure.leaves()`; keep in sync with crate/wasm/src/figure.rs. */
export const FIGURE_LEAF_STRIDE = 11;
/** Floats per node from `Figure.nodes()`. */
export const FIGURE_NODE_STRIDE = 6;

export interface Cell {
  x: number;
  y: number;
  size: number;
  depth: number;
}

export interface LeafModel extends Cell {
  /** Integer coordinates among the 2^(depth-1) cells per axis at this depth. */
  cx: number;
  cy: number;
  count: number;
  averagedFrom: number;
  dx: number;
  dy: number;
  magnitude: number;
}

export interface NodeModel extends Cell {
  count: number;
  leaf: boolean;
}

export interface SegmentModel {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  nx: number;
  ny: number;
}

export interface FigureModel {
  volume: Cell;
  depth: number;
  leaves: LeafModel[];
  nodes: NodeModel[];
  segments: SegmentModel[];
  /** The segments that overlap a cell: what an empty leaf's direction was averaged from. */
  piecesIn(depth: number, cx: number, cy: number): number[];
  probe(x: number, y: number): { depth: number; surface: boolean; dx: number; dy: number; magnitude: number } | null;
  trace(x: number, y: number): [number, number][];
}

export interface Preset {
  vertices: number[];
  closed: boolean;
  params: TreeParams;
}

let figure: Figure | null = null;

export async function loadModule(): Promise<Preset> {
  await init();
  const [leaf, node] = figureStrides();
  if (leaf !== FIGURE_LEAF_STRIDE || node !== FIGURE_NODE_STRIDE) {
    throw new Error(`figure layout mismatch: WASM says ${leaf}/${node}`);
  }
  return JSON.parse(figurePreset()) as Preset;
}

/** Builds the quadtree, in `square` if given, else in the surrounding square of the shape and
 * the dead space; throws the core's message for a shape or parameters it refuses. */
export function compute(vertices: number[], closed: boolean, params: TreeParams, square?: Cell): FigureModel {
  const [points, json] = [new Float32Array(vertices), JSON.stringify(params)];
  const next = square ? Figure.inSquare(points, closed, json, square.x, square.y, square.size) : new Figure(points, closed, json);
  figure?.free();
  figure = next;
  const f = next;
  const [vx, vy, size] = f.volume();
  const l = f.leaves();
  const leaves: LeafModel[] = [];
  for (let i = 0; i < l.length; i += FIGURE_LEAF_STRIDE) {
    leaves.push({
      x: l[i],
      y: l[i + 1],
      size: l[i + 2],
      depth: l[i + 3],
      cx: l[i + 4],
      cy: l[i + 5],
      count: l[i + 6],
      averagedFrom: l[i + 7],
      dx: l[i + 8],
      dy: l[i + 9],
      magnitude: l[i + 10],
    });
  }
  const n = f.nodes();
  const nodes: NodeModel[] = [];
  for (let i = 0; i < n.length; i += FIGURE_NODE_STRIDE) {
    nodes.push({ x: n[i], y: n[i + 1], size: n[i + 2], depth: n[i + 3], count: n[i + 4], leaf: n[i + 5] === 1 });
  }
  const s = f.segments();
  const segments: SegmentModel[] = [];
  for (let i = 0; i < s.length; i += 6) {
    segments.push({ x0: s[i], y0: s[i + 1], x1: s[i + 2], y1: s[i + 3], nx: s[i + 4], ny: s[i + 5] });
  }
  return {
    volume: { x: vx, y: vy, size, depth: 1 },
    depth: f.depth(),
    leaves,
    nodes,
    segments,
    piecesIn: (depth, cx, cy) => Array.from(f.piecesIn(depth, cx, cy)),
    probe: (x, y) => {
      const p = f.probe(x, y);
      return p.length === 0 ? null : { depth: p[0], surface: p[1] === 1, dx: p[2], dy: p[3], magnitude: p[4] };
    },
    trace: (x, y) => {
      const p = f.trace(x, y, 3000);
      const path: [number, number][] = [];
      for (let i = 0; i < p.length; i += 2) path.push([p[i], p[i + 1]]);
      return path;
    },
  };
}
