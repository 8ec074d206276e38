// The terrain as a lit mesh, coloured by height, shadowing itself under the stage's sun.
import * as THREE from 'three';
import type { TerrainData } from '../engine/protocol';

const BANDS: [number, THREE.Color][] = [
  [0.0, new THREE.Color(0x3d6b3a)],
  [0.35, new THREE.Color(0x7a8f4c)],
  [0.65, new THREE.Color(0x8c7150)],
  [0.88, new THREE.Color(0xa39d95)],
  [1.0, new THREE.Color(0xf4f4f2)],
];

function heightColor(t: number, out: THREE.Color): THREE.Color {
  for (let i = 1; i < BANDS.length; i++) {
    const [t1, c1] = BANDS[i];
    if (t <= t1) {
      const [t0, c0] = BANDS[i - 1];
      return out.copy(c0).lerp(c1, (t - t0) / (t1 - t0));
    }
  }
  return out.copy(BANDS[BANDS.length - 1][1]);
}

export class TerrainView {
  readonly mesh: THREE.Mesh<THREE.BufferGeometry, THREE.MeshStandardMaterial>;

  constructor(parent: THREE.Object3D) {
    const material = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.92, metalness: 0 });
    this.mesh = new THREE.Mesh(new THREE.BufferGeometry(), material);
    this.mesh.castShadow = true;
    this.mesh.receiveShadow = true;
    parent.add(this.mesh);
  }

  update(data: TerrainData): void {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(data.positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(data.indices, 1));
    geometry.computeVertexNormals();
    geometry.computeBoundingBox();
    const box = geometry.boundingBox!;
    const span = Math.max(box.max.y - box.min.y, 1e-6);
    const colors = new Float32Array(data.positions.length);
    const c = new THREE.Color();
    for (let i = 0; i < data.positions.length; i += 3) {
      heightColor((data.positions[i + 1] - box.min.y) / span, c);
      colors.set([c.r, c.g, c.b], i);
    }
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    this.mesh.geometry.dispose();
    this.mesh.geometry = geometry;
  }

  bounds(): THREE.Box3 {
    return this.mesh.geometry.boundingBox?.clone() ?? new THREE.Box3();
  }
}
