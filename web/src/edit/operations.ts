// Edits as pure functions: a scene and an edit in, a new scene out. The core validates the
// result when it is loaded; nothing here checks limits twice.
import type { Camera, Emitter, FieldKind, Scene, UniformField } from '../engine/schema';
import type { Pose } from '../runtime/runtime';

export type Selection = { kind: 'field' | 'emitter' | 'object'; index: number };

/** An edit: made from whatever scene is current when it is applied, so that edits made while
 * another is still being built do not undo each other. */
export type Edit = (latest: Scene) => Scene;

type V3 = [number, number, number];

const DEFAULT_ACCELERATION: Record<FieldKind, V3> = {
  gravity: [0, -9.8, 0],
  wind: [-6, 0, 0],
  drive: [6, 0, 0],
};

/** A new field of `kind`: a box of `size` centred at `at`. */
export function addField(scene: Scene, kind: FieldKind, at: V3, size: number): Scene {
  const h = size / 2;
  const field: UniformField = {
    kind,
    acceleration: DEFAULT_ACCELERATION[kind],
    region: { min: [at[0] - h, at[1] - h, at[2] - h], max: [at[0] + h, at[1] + h, at[2] + h] },
  };
  return { ...scene, fields: [...scene.fields, field] };
}

/** The radius of a new emitter's ball. */
export const EMITTER_RADIUS = 5;

/** A new cloud of particles in a ball at `at`. */
export function addEmitter(scene: Scene, at: V3): Scene {
  const emitter: Emitter = {
    count: 2000,
    seed: 1 + scene.emitters.length,
    shape: { kind: 'ball', center: at, radius: EMITTER_RADIUS },
  };
  return { ...scene, emitters: [...scene.emitters, emitter] };
}

/** An axis-aligned box, as `{ min, max }`. */
export type Box = { min: V3; max: V3 };

/** `at`, raised until a ball of `radius` there keeps `margin` clear of every box: a cloud
 * added where a model stands would start inside it, every particle a penetration at once.
 * Raised over the box, not pushed aside, so that it still falls where the user looked. */
export function clearAbove(at: V3, radius: number, boxes: Box[], margin = 1): V3 {
  const reach = radius + margin;
  const distance = (b: Box, p: V3) => Math.hypot(...p.map((c, k) => Math.max(b.min[k] - c, 0, c - b.max[k])));
  const p: V3 = [...at];
  // Each raise clears one box; one higher up may now be in the way (a stack), so look again.
  // Every raise is upwards, to one of finitely many heights, so this ends.
  for (let raised = true; raised; ) {
    raised = false;
    for (const b of boxes) {
      if (distance(b, p) < reach) {
        p[1] = b.max[1] + reach;
        raised = true;
      }
    }
  }
  return p;
}

/** The offset `[dx, dz]` nearest to none that sets `box` on `ground` (the terrain's square in
 * plan, x and z) with `margin` clear of every one of `boxes` in plan, or null when no such place
 * is left. A model added where another stands would stand inside it, the two passing through each
 * other; one added over a cloud's ball would start with the cloud inside it; one pushed along a
 * line past the others ends off the terrain, in the air.
 *
 * Only these offsets need be tried: along each axis none, the ones that set `box` just clear of a
 * side of one of `boxes`, and the ones that set it against an edge of `ground`. A place allowed by
 * the rest is a point of the plane outside finitely many rectangles and inside one, and the
 * nearest such point to the origin is the origin, or on an edge of one of them: there either at
 * the foot of the perpendicular from the origin (one coordinate 0, the other an edge's) or at a
 * corner (both an edge's). Ties go to +x, then -x, then z, as the first of them found. */
export function clearSpot(box: Box, boxes: Box[], ground: { min: number; max: number }, margin = 1): [number, number] | null {
  const offsets = (k: number) => [
    0,
    ...boxes.map((b) => b.max[k] + margin - box.min[k]),
    ...boxes.map((b) => b.min[k] - margin - box.max[k]),
    ground.min - box.min[k],
    ground.max - box.max[k],
  ];
  const onGround = (d: number, k: number) => box.min[k] + d >= ground.min && box.max[k] + d <= ground.max;
  const apart = (b: Box, d: number, k: number) => box.min[k] + d >= b.max[k] + margin || box.max[k] + d + margin <= b.min[k];
  let best: [number, number] | null = null;
  let nearest = Number.POSITIVE_INFINITY;
  for (const dz of offsets(2)) {
    if (!onGround(dz, 2)) continue;
    for (const dx of offsets(0)) {
      const distance = Math.hypot(dx, dz);
      if (distance < nearest && onGround(dx, 0) && boxes.every((b) => apart(b, dx, 0) || apart(b, dz, 2))) {
        [best, nearest] = [[dx, dz], distance];
      }
    }
  }
  return best;
}

/** `scene` without an item. A camera that rode with a deleted object stays at `pose`, where the
 * camera is now; one that rode with a later object rides with it still, at its new index. */
export function remove(scene: Scene, s: Selection, pose: Pose): Scene {
  const without = <T>(list: T[]) => list.filter((_, i) => i !== s.index);
  if (s.kind === 'field') return { ...scene, fields: without(scene.fields) };
  if (s.kind === 'emitter') return { ...scene, emitters: without(scene.emitters) };
  const c = scene.camera;
  const camera: Camera =
    (c.kind !== 'follow' && c.kind !== 'overhead') || c.object < s.index
      ? c
      : c.object === s.index
        ? { kind: 'orbit', ...pose }
        : { ...c, object: c.object - 1 };
  return { ...scene, objects: without(scene.objects), camera };
}

/** The terrain at side `size`, with what is on it kept where it was on the map: x and z scaled
 * about the terrain's centre (the origin), heights not, as the terrain's own heights do not
 * scale with its side. A field's box is a region of the map, and covers the same part of it
 * (the canyon's drive boxes follow the canyon, which is scaled too); an emitter's ball and an
 * object are things, and keep their size. Before, the default cloud at x = 40 stayed there when
 * the terrain shrank to 20 across, off it, and the scene was over at step 0. */
export function resize(scene: Scene, size: number): Scene {
  const k = size / scene.terrain.size;
  const at = ([x, y, z]: V3): V3 => [x * k, y, z * k];
  return {
    ...scene,
    terrain: { ...scene.terrain, size },
    emitters: scene.emitters.map((e) => (e.shape.kind === 'ball' ? { ...e, shape: { ...e.shape, center: at(e.shape.center) } } : e)),
    objects: scene.objects.map((o) => ({ ...o, position: at(o.position) })),
    fields: scene.fields.map((f) => (f.region ? { ...f, region: { min: at(f.region.min), max: at(f.region.max) } } : f)),
  };
}

/** Puts a field's box at `min`..`max` (a field that acted everywhere now acts there). */
export function setRegion(scene: Scene, index: number, min: V3, max: V3): Scene {
  const fields = scene.fields.map((f, i) => (i === index ? { ...f, region: { min, max } } : f));
  return { ...scene, fields };
}

export function setAcceleration(scene: Scene, index: number, acceleration: V3): Scene {
  const fields = scene.fields.map((f, i) => (i === index ? { ...f, acceleration } : f));
  return { ...scene, fields };
}

/** Makes a field act everywhere (`region` null) or in `region`. */
export function setEverywhere(scene: Scene, index: number, everywhere: boolean, box: { min: V3; max: V3 }): Scene {
  const fields = scene.fields.map((f, i) => (i === index ? { ...f, region: everywhere ? null : box } : f));
  return { ...scene, fields };
}

export function setBall(scene: Scene, index: number, center: V3, radius: number): Scene {
  const emitters = scene.emitters.map((e, i) => (i === index ? { ...e, shape: { kind: 'ball' as const, center, radius } } : e));
  return { ...scene, emitters };
}

/** Only the ball's radius: its centre stays wherever the latest scene has it. */
export function setRadius(scene: Scene, index: number, radius: number): Scene {
  const emitters = scene.emitters.map((e, i) => (i === index && e.shape.kind === 'ball' ? { ...e, shape: { ...e.shape, radius } } : e));
  return { ...scene, emitters };
}

export function setCount(scene: Scene, index: number, count: number): Scene {
  const emitters = scene.emitters.map((e, i) => (i === index ? { ...e, count } : e));
  return { ...scene, emitters };
}

export function setPose(scene: Scene, index: number, position: V3, rotation: [number, number, number, number], scale: number): Scene {
  const objects = scene.objects.map((o, i) => (i === index ? { ...o, position, rotation, scale } : o));
  return { ...scene, objects };
}

/** Only the object's scale: its position and rotation stay wherever the latest scene has them. */
export function setScale(scene: Scene, index: number, scale: number): Scene {
  const objects = scene.objects.map((o, i) => (i === index ? { ...o, scale } : o));
  return { ...scene, objects };
}

/** Where an item is: a field's box's middle, a ball's centre, an object's position; null for a
 * field that acts everywhere (or an emitter of no ball), which is nowhere in particular. */
export function whereIs(scene: Scene, s: Selection): V3 | null {
  if (s.kind === 'field') {
    const region = scene.fields[s.index].region;
    return region && ([0, 1, 2].map((a) => (region.min[a] + region.max[a]) / 2) as V3);
  }
  if (s.kind === 'emitter') {
    const shape = scene.emitters[s.index].shape;
    return shape.kind === 'ball' ? shape.center : null;
  }
  return scene.objects[s.index].position;
}

/** Moves an item so that it is at `at` (`whereIs`), as the gizmo's Move does: a field's box
 * keeps its size. */
export function moveTo(scene: Scene, s: Selection, at: V3): Scene {
  const from = whereIs(scene, s);
  if (from === null) return scene;
  const by = (p: V3) => p.map((c, a) => c + at[a] - from[a]) as V3;
  if (s.kind === 'field') {
    const region = scene.fields[s.index].region!;
    return setRegion(scene, s.index, by(region.min), by(region.max));
  }
  if (s.kind === 'emitter') {
    const shape = scene.emitters[s.index].shape as { center: V3; radius: number };
    return setBall(scene, s.index, at, shape.radius);
  }
  const objects = scene.objects.map((o, i) => (i === s.index ? { ...o, position: at } : o));
  return { ...scene, objects };
}

/** An object's heading: the angle about the up axis, in degrees, from +x to where its own +x
 * (an airplane's nose) points in plan, counter-clockwise seen from above. */
export function headingOf(rotation: [number, number, number, number]): number {
  const [x, y, z, w] = rotation;
  // The rotated +x axis, in plan: (1 - 2(y² + z²), 2(xz - wy)) for its x and z.
  const ax = 1 - 2 * (y * y + z * z);
  const az = 2 * (x * z - w * y);
  return (Math.atan2(-az, ax) * 180) / Math.PI;
}

/** Turns an object about the up axis to face `degrees` (`headingOf`), its tilt kept. */
export function setHeading(scene: Scene, index: number, degrees: number): Scene {
  const objects = scene.objects.map((o, i) => {
    if (i !== index) return o;
    const half = ((degrees - headingOf(o.rotation)) * Math.PI) / 180 / 2;
    // (0, sin, 0, cos) about up, then the object's rotation: q = turn * rotation.
    const [s, c] = [Math.sin(half), Math.cos(half)];
    const [x, y, z, w] = o.rotation;
    const rotation: [number, number, number, number] = [c * x + s * z, c * y + s * w, c * z - s * x, c * w - s * y];
    return { ...o, rotation };
  });
  return { ...scene, objects };
}

/** A short, human label for an item, for the selection menu. */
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
  const unit = a.map((c) => (c / length).toFixed(2).replace('-', '−')).join(', ');
  return `along (${unit})`;
}

/** A field's push in words: its strength and direction ("9.8 units/s² down"). In the menu's
 * labels too, so that the fields of a scene can be told apart there: the canyon's forty drive
 * boxes differ only in where they push. */
export function push(acceleration: [number, number, number]): string {
  return `${Math.hypot(...acceleration).toFixed(1)} units/s² ${towards(acceleration)}`;
}

export function label(scene: Scene, s: Selection): string {
  if (s.kind === 'field') {
    const f = scene.fields[s.index];
    return `${f.kind[0].toUpperCase()}${f.kind.slice(1)} field ${s.index + 1}: ${push(f.acceleration)}${f.region ? '' : ', everywhere'}`;
  }
  if (s.kind === 'emitter') return `Emitter ${s.index + 1} (${scene.emitters[s.index].count} particles)`;
  return `${scene.objects[s.index].name} (object ${s.index + 1})`;
}

/** Whether `s` names the same item in `to` as in `from`, two scenes an undo or a redo apart: an
 * edit that added or removed an item of its kind shifted the indices behind it, and an object
 * is known by its name as well. */
export function sameItem(from: Scene, to: Scene, s: Selection): boolean {
  const list = (scene: Scene) => (s.kind === 'field' ? scene.fields : s.kind === 'emitter' ? scene.emitters : scene.objects);
  if (list(from).length !== list(to).length || s.index >= list(to).length) return false;
  return s.kind !== 'object' || from.objects[s.index].name === to.objects[s.index].name;
}

/** Every item of a scene, for the selection menu. */
export function items(scene: Scene): Selection[] {
  return [
    ...scene.fields.map((_, index) => ({ kind: 'field' as const, index })),
    ...scene.emitters.map((_, index) => ({ kind: 'emitter' as const, index })),
    ...scene.objects.map((_, index) => ({ kind: 'object' as const, index })),
  ];
}
