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

  update(objects: ObjectData[]): void {
    for (const m of this.meshes) {
      m.geometry.dispose();
      m.material.dispose();
      this.group.remove(m);
    }
    this.meshes = objects.map((o, i) => {
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(o.positions, 3));
      geometry.setIndex(new THREE.BufferAttribute(o.indices, 1));
      // Flat shading takes its normals from the screen-space derivatives: no per-vertex pass
      // over a large model on the page's thread.
      const material = new THREE.MeshStandardMaterial({ color: COLORS[i % COLORS.length], flatShading: true, roughness: 0.55, metalness: 0.1 });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.name = o.name;
      // The scene's index for this object, which picking selects by.
      mesh.userData.object = o.index;
      this.group.add(mesh);
      return mesh;
    });
  }

  setPoses(poses: Float32Array): void {
    this.meshes.forEach((m, i) => {
      const o = i * POSE_STRIDE;
      m.position.set(poses[o], poses[o + 1], poses[o + 2]);
      m.quaternion.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]);
    });
  }

  /** The mesh of the scene's object `index`, placed at its pose; null for an object that was
   * left out. */
  mesh(index: number): THREE.Object3D | null {
    return this.meshes.find((mesh) => mesh.userData.object === index) ?? null;
  }
}
