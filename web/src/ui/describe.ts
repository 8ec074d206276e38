// What a field box, an emitter's ball or an object is, in a sentence: the label shown when the
// pointer rests on it in the 3D view.
import type { Scene } from '../engine/schema';
import { label, push, type Selection } from '../edit/operations';
import { FIELD_NAMES } from '../view3d/fields';

export function describe(scene: Scene, s: Selection): string {
  if (s.kind === 'field') {
    const f = scene.fields[s.index];
    return `${FIELD_NAMES[f.kind]} (field ${s.index + 1}): ${push(f.acceleration)}, ${f.region ? 'inside this box' : 'everywhere'}.`;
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
