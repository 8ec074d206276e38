// The teaching view's state, all of it: the shape, the tree parameters and the layers. It lives
// in the URL fragment, so a teacher can hand out a link to exactly this figure.
import type { TreeParams } from '../engine/schema';
import { LinkError } from '../share/link-error';
import type { Preset } from './figure';

export const LAYERS = ['cells', 'arrows', 'parent'] as const;
export type Layer = (typeof LAYERS)[number];

export interface FigureState {
  vertices: number[];
  closed: boolean;
  params: TreeParams;
  layers: Record<Layer, boolean>;
}

export type PresetName = 'figure1' | 'figure2' | 'figure3';

/** The three figures share the paper's object and tree; each shows one more idea. */
export function presetState(preset: Preset, name: PresetName): FigureState {
  return {
    vertices: [...preset.vertices],
    closed: preset.closed,
    params: { ...preset.params },
    layers: { cells: name === 'figure1', arrows: name === 'figure2', parent: name === 'figure3' },
  };
}

/** Whether `state` holds the paper's shape and tree (`preset`'s), whatever its layers: what
 * the figures' buttons show, so that anything else is the reader's own. */
export function isPaperShape(state: FigureState, preset: Preset): boolean {
  const same = (a: number[], b: number[]) => a.length === b.length && a.every((x, i) => x === b[i]);
  const params = Object.keys(preset.params) as (keyof TreeParams)[];
  return (
    same(state.vertices, preset.vertices) && state.closed === preset.closed && params.every((k) => state.params[k] === preset.params[k])
  );
}

/** Limits on what a link may ask for, so a hostile one cannot stall the page. */
export const LIMITS = { vertices: 2000, maxPerLeaf: 1000, maxDepth: 12, deadSpace: 1000, coordinate: 1e4 };

export function encode(state: FigureState): string {
  const v = state.vertices.map((x) => Number(x.toFixed(3))).join(',');
  const layers = LAYERS.filter((l) => state.layers[l]).join(',');
  const p = state.params;
  return `#n=${p.max_per_leaf}&d=${p.max_depth}&s=${p.dead_space}&c=${state.closed ? 1 : 0}&l=${layers}&v=${v}`;
}

export { LinkError };

/** What each part of a figure's link holds (`encode`), as its message names it. */
const PARTS: Record<string, string> = {
  n: 'the most segments per leaf (N)',
  d: 'the max depth',
  s: 'the dead space',
  c: 'whether the shape is closed',
};

function number(params: URLSearchParams, key: string, lo: number, hi: number, integer: boolean): number {
  const text = params.get(key);
  if (text === null)
    throw new LinkError(`the link has no ${key}=, ${PARTS[key] ?? 'a part of the figure'}: it may have been cut short, so copy it again`);
  const value = Number(text);
  if (!Number.isFinite(value) || value < lo || value > hi || (integer && !Number.isInteger(value))) {
    throw new LinkError(
      `"${key}" in the link must be ${integer ? 'a whole number' : 'a number'} from ${lo} to ${hi}, not "${text.slice(0, 20)}"`,
    );
  }
  return value;
}

/** Reads a state from a URL fragment made by `encode`; throws a LinkError saying what is wrong. */
export function decode(fragment: string, defaults: FigureState): FigureState {
  const params = new URLSearchParams(fragment.replace(/^#/, ''));
  // Not one of this page's links at all (its figure's links carry the shape as `v=`).
  if (!params.has('v')) throw new LinkError("it is not a figure's link: a figure's link, as Copy link gives it, has its shape after v=");
  const raw = (params.get('v') ?? '').split(',');
  if (raw.length > 2 * LIMITS.vertices) throw new LinkError(`the link has more than ${LIMITS.vertices} vertices`);
  const vertices = raw.map(Number);
  if (raw.length < 4 || raw.length % 2 !== 0 || vertices.some((x) => !Number.isFinite(x))) {
    throw new LinkError('the shape in the link is not a list of at least two x, y points');
  }
  const far = raw.find((_, i) => Math.abs(vertices[i]) > LIMITS.coordinate);
  if (far !== undefined) {
    throw new LinkError(
      `the shape in the link has a coordinate of ${far.slice(0, 24)}, beyond the ±${LIMITS.coordinate.toLocaleString('en')} a shape may reach`,
    );
  }
  const layerNames = (params.get('l') ?? '').split(',').filter((l) => l !== '');
  const unknown = layerNames.find((l) => !(LAYERS as readonly string[]).includes(l));
  if (unknown !== undefined) throw new LinkError(`the link names an unknown layer "${unknown.slice(0, 20)}"`);
  return {
    vertices,
    closed: number(params, 'c', 0, 1, true) === 1,
    params: {
      ...defaults.params,
      max_per_leaf: number(params, 'n', 1, LIMITS.maxPerLeaf, true),
      max_depth: number(params, 'd', 1, LIMITS.maxDepth, true),
      dead_space: number(params, 's', 0, LIMITS.deadSpace, false),
    },
    layers: { cells: layerNames.includes('cells'), arrows: layerNames.includes('arrows'), parent: layerNames.includes('parent') },
  };
}
