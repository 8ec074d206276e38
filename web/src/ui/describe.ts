// What a field box, an emitter's ball or an object is, in a sentence: the label shown when the
// pointer rests on it in the 3D view.
import type { Scene } from '../engine/schema';
import { label, type Selection } from '../edit/operations';
import { FIELD_NAMES } from '../view3d/fields';

const AXES: [number, string][] = [
  [0, 'x'],
  [1, 'up'],
  [2, 'z'],
];

/** A direction in words: along an axis when it is one ("towards −x", "down"), else its
 * components. */
function towards(a: [number, number, number]): string {
  const length = Math.hypot(...a);
  for (const [i, name] of AXES) {
    if (Math.abs(Math.abs(a[i]) - length) < 1e-6 * Math.max(length, 1)) {
      if (i === 1) return a[i] > 0 ? 'up' : 'down';
      return `towards ${a[i] > 0 ? '+' : '−'}${name}`;
    }
  }
  const unit = a.map((c) => (c / length).toFixed(2)).join(', ');
  return `along (${unit})`;
}

export function describe(scene: Scene, s: Selection): string {
  if (s.kind === 'field') {
    const f = scene.fields[s.index];
    const strength = Math.hypot(...f.acceleration);
    return `${FIELD_NAMES[f.kind]} (field ${s.index + 1}): ${strength.toFixed(1)} units/s² ${towards(f.acceleration)}, ${f.region ? 'inside this box' : 'everywhere'}.`;
  }
  if (s.kind === 'emitter') {
    const e = scene.emitters[s.index];
    const where =
      e.shape.kind === 'ball' ? `in this ball of radius ${e.shape.radius}` : `in a layer ${e.shape.thickness} deep over the terrain`;
    return `Emitter ${s.index + 1}: ${e.count.toLocaleString('en')} particles, placed ${where} at the start.`;
  }
  const o = scene.objects[s.index];
  return `${label(scene, s)}: ${o.moving ? 'moving' : 'an obstacle'}, with an octree field of its own.`;
}
