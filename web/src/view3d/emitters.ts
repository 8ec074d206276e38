// Emitters drawn as faint balls, so they can be seen, picked and moved.
import * as THREE from 'three';
import type { Emitter } from '../engine/schema';

export class EmitterView {
  readonly group = new THREE.Group();

  constructor(parent: THREE.Object3D) {
    parent.add(this.group);
  }

  update(emitters: Emitter[]): void {
    for (const child of [...this.group.children]) {
      const m = child as THREE.Mesh<THREE.BufferGeometry, THREE.Material>;
      m.geometry.dispose();
      m.material.dispose();
      this.group.remove(m);
    }
    emitters.forEach((e, i) => {
      if (e.shape.kind !== 'ball') return;
      const ball = new THREE.Mesh(
        new THREE.SphereGeometry(e.shape.radius, 24, 16),
        new THREE.MeshBasicMaterial({ color: 0x9fb8d6, transparent: true, opacity: 0.12, depthWrite: false, wireframe: true }),
      );
      ball.position.set(...e.shape.center);
      ball.userData.emitter = i;
      this.group.add(ball);
    });
  }
}
