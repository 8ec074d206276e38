// Objects with fields of their own (airplanes, obstacles, imported models): one mesh each,
// placed every frame from the poses the engine sends.
import * as THREE from 'three';
import type { ObjectData } from '../engine/protocol';
import { POSE_STRIDE } from '../engine/views';

const COLORS = [0xd64933, 0xf2c14e, 0x4f8fba, 0x7d5ba6, 0x5b8e7d];

export class ObjectsView {
  readonly group = new THREE.Group();
  private meshes: THREE.Mesh<THREE.BufferGeometry, THREE.MeshStandardMaterial>[] = [];

  constructor(parent: THREE.Object3D) {
    parent.add(this.group);
  }

  get count(): number {
    return this.meshes.length;
  }

  /** The objects of a new build, in the engine's order. One whose mesh is not sent again is
   * the same build as before (another object was edited): its geometry stays. */
  update(objects: ObjectData[]): void {
    const before = new Map(this.meshes.map((m) => [m.userData.id as number, m]));
    this.meshes = objects.map((o, i) => {
      const kept = o.positions === null ? before.get(o.id) : undefined;
      if (kept) before.delete(o.id);
      const mesh = kept ?? this.build(o);
      mesh.name = o.name;
      // The scene's index for this object, which picking selects by.
      mesh.userData.object = o.index;
      mesh.material.color.setHex(COLORS[i % COLORS.length]);
      return mesh;
    });
    for (const m of before.values()) {
      m.geometry.dispose();
      m.material.dispose();
    }
    this.group.clear();
    if (this.meshes.length > 0) this.group.add(...this.meshes);
  }

  private build(o: ObjectData): THREE.Mesh<THREE.BufferGeometry, THREE.MeshStandardMaterial> {
    const geometry = new THREE.BufferGeometry();
    if (o.positions && o.indices) {
      geometry.setAttribute('position', new THREE.BufferAttribute(o.positions, 3));
      geometry.setIndex(new THREE.BufferAttribute(o.indices, 1));
    }
    // Flat shading takes its normals from the screen-space derivatives: no per-vertex pass
    // over a large model on the page's thread.
    const material = new THREE.MeshStandardMaterial({ flatShading: true, roughness: 0.55, metalness: 0.1 });
    const mesh = new THREE.Mesh(geometry, material);
    mesh.castShadow = true;
    mesh.userData.id = o.id;
    return mesh;
  }

  setPoses(poses: Float32Array): void {
    this.meshes.forEach((m, i) => {
      const o = i * POSE_STRIDE;
      m.position.set(poses[o], poses[o + 1], poses[o + 2]);
      m.quaternion.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]);
    });
  }

  /** The box around every object as placed now (empty with none). */
  bounds(): THREE.Box3 {
    return new THREE.Box3().setFromObject(this.group);
  }

  /** The box around each object as placed now. */
  boxes(): { min: [number, number, number]; max: [number, number, number] }[] {
    return this.meshes.map((m) => {
      const box = new THREE.Box3().setFromObject(m);
      return { min: box.min.toArray(), max: box.max.toArray() };
    });
  }

  /** The engine's body number of the scene's object `index` (its place among the objects
   * built, in the engine's order), or -1 for an object left out. */
  bodyOf(index: number): number {
    return this.meshes.findIndex((mesh) => mesh.userData.object === index);
  }

  /** The mesh of the scene's object `index`, placed at its pose; null for an object that was
   * left out. */
  mesh(index: number): THREE.Object3D | null {
    return this.meshes.find((mesh) => mesh.userData.object === index) ?? null;
  }
}
