// Uniform fields as boxes with arrows: a field with a region is drawn as that translucent box,
// one that acts everywhere as the edges of the scene's box (faces over the whole view would
// tint everything and cost a pass over every pixel).
import * as THREE from 'three';
import type { FieldKind, UniformField } from '../engine/schema';

export const FIELD_COLORS: Record<FieldKind, number> = {
  gravity: 0x3b6fd1,
  wind: 0x18a5a5,
  drive: 0xe07b16,
};

/** What each kind of field is called, for labels and the legend. */
export const FIELD_NAMES: Record<FieldKind, string> = {
  gravity: 'Gravity',
  wind: 'Wind',
  drive: 'Driving force',
};

export class FieldView {
  readonly group = new THREE.Group();

  constructor(parent: THREE.Object3D) {
    parent.add(this.group);
  }

  update(fields: UniformField[], sceneBox: THREE.Box3): void {
    for (const child of [...this.group.children]) {
      child.traverse((o) => {
        const m = o as THREE.Mesh;
        m.geometry?.dispose();
        (m.material as THREE.Material | undefined)?.dispose?.();
      });
      this.group.remove(child);
    }
    // Fields acting everywhere share the scene's box; nest each a little inside the last.
    let everywhere = 0;
    fields.forEach((field, i) => {
      const box = field.region
        ? new THREE.Box3(new THREE.Vector3(...field.region.min), new THREE.Vector3(...field.region.max))
        : sceneBox.clone().expandByScalar(-0.6 * everywhere++);
      const drawn = fieldBox(field, box);
      drawn.traverse((o) => (o.userData.field = i));
      this.group.add(drawn);
    });
  }
}

function fieldBox(field: UniformField, box: THREE.Box3): THREE.Group {
  const color = FIELD_COLORS[field.kind];
  const group = new THREE.Group();
  group.name = field.kind;
  const size = box.getSize(new THREE.Vector3());
  const center = box.getCenter(new THREE.Vector3());
  const geometry = new THREE.BoxGeometry(size.x, size.y, size.z);
  const edges = new THREE.LineSegments(
    new THREE.EdgesGeometry(geometry),
    new THREE.LineBasicMaterial({ color, transparent: true, opacity: 0.45 }),
  );
  edges.position.copy(center);
  group.add(edges);
  if (field.region) {
    const faces = new THREE.Mesh(
      geometry,
      new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.035, depthWrite: false, side: THREE.DoubleSide }),
    );
    faces.position.copy(center);
    group.add(faces);
  } else {
    geometry.dispose();
  }
  const a = new THREE.Vector3(...field.acceleration);
  const strength = a.length();
  if (strength > 0) {
    const dir = a.clone().normalize();
    const length = Math.max(size.x, size.y, size.z) * 0.07;
    // A few small arrows along the box's upper back edge, out of the way of the terrain.
    for (const u of [-0.35, 0, 0.35]) {
      const origin = new THREE.Vector3(center.x + u * size.x, box.max.y - 0.12 * size.y, box.min.z + 0.12 * size.z);
      group.add(new THREE.ArrowHelper(dir, origin.addScaledVector(dir, -length / 2), length, color, length * 0.3, length * 0.15));
    }
  }
  return group;
}
