// The terrain as a lit mesh, coloured by height, with the shadows the stage's sun casts across
// it worked out once per terrain and kept in its vertex colours: the terrain does not move, so
// a shadow map drawn and sampled every frame would only cost time (and under software
// rendering it costs a fifth of a frame). Moving objects' shadows use the stage's shadow map.
import * as THREE from 'three';
import type { TerrainData } from '../engine/protocol';

const BANDS: [number, THREE.Color][] = [
  [0.0, new THREE.Color(0x3d6b3a)],
  [0.35, new THREE.Color(0x7a8f4c)],
  [0.65, new THREE.Color(0x8c7150)],
  [0.88, new THREE.Color(0xa39d95)],
  [1.0, new THREE.Color(0xf4f4f2)],
];

/** How much light a point in the terrain's shadow keeps (the sky's, from all around). */
const IN_SHADOW = 0.5;

/** The shadow grid's most samples a side: a finer terrain's shadows are interpolated. */
const SHADOW_SAMPLES = 129;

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

/** The terrain's vertices as the grid they are (keep in sync with `Heightfield::mesh` in
 * crate/src/geometry/heightfield.rs: vertex `j * n + i` at x = x0 + i * spacing, z = z0 + j *
 * spacing), with the height anywhere on it by bilinear interpolation; null if they are not. */
function grid(positions: Float32Array) {
  const n = Math.round(Math.sqrt(positions.length / 3));
  if (n < 2 || n * n * 3 !== positions.length) return null;
  const [x0, z0] = [positions[0], positions[2]];
  const spacing = positions[3] - positions[0];
  const h = (i: number, j: number) => positions[3 * (j * n + i) + 1];
  return {
    n,
    x0,
    z0,
    spacing,
    /** The height at (x, z), or -Infinity off the grid. */
    at(x: number, z: number): number {
      const [u, v] = [(x - x0) / spacing, (z - z0) / spacing];
      if (u < 0 || v < 0 || u > n - 1 || v > n - 1) return -Infinity;
      const [i, j] = [Math.min(Math.floor(u), n - 2), Math.min(Math.floor(v), n - 2)];
      const [fu, fv] = [u - i, v - j];
      return (h(i, j) * (1 - fu) + h(i + 1, j) * fu) * (1 - fv) + (h(i, j + 1) * (1 - fu) + h(i + 1, j + 1) * fu) * fv;
    },
  };
}

/** How much sunlight reaches each vertex, 0 to 1: a ray from it towards the sun, soft at the
 * edges (the light falls off as the ray passes closer over the ground in its way). */
function sunlight(positions: Float32Array, sun: THREE.Vector3): Float32Array | null {
  const g = grid(positions);
  if (!g) return null;
  let top = -Infinity;
  for (let i = 1; i < positions.length; i += 3) top = Math.max(top, positions[i]);
  const every = Math.max(1, Math.ceil((g.n - 1) / (SHADOW_SAMPLES - 1)));
  const m = Math.floor((g.n - 1) / every) + 1;
  const coarse = new Float32Array(m * m);
  const step = g.spacing * every * 0.5;
  for (let b = 0; b < m; b++) {
    for (let a = 0; a < m; a++) {
      const [x, z] = [g.x0 + a * every * g.spacing, g.z0 + b * every * g.spacing];
      const y = g.at(x, z) + 0.05;
      let light = 1;
      // Until the ray is over the highest point or off the grid, which a straight ray does not
      // come back to: a terrain a thousandth of a unit across and 14 high took millions of
      // steps a vertex, over the highest point alone, and froze the page.
      for (let t = step; y + sun.y * t <= top; t += step) {
        const ground = g.at(x + sun.x * t, z + sun.z * t);
        if (ground === -Infinity) break;
        light = Math.min(light, Math.max(0, (y + sun.y * t - ground) / (0.04 * t + 0.2)));
        if (light === 0) break;
      }
      coarse[b * m + a] = light;
    }
  }
  const out = new Float32Array(g.n * g.n);
  for (let j = 0; j < g.n; j++) {
    for (let i = 0; i < g.n; i++) {
      const [u, v] = [Math.min(i / every, m - 1), Math.min(j / every, m - 1)];
      const [a, b] = [Math.min(Math.floor(u), m - 2), Math.min(Math.floor(v), m - 2)];
      const [fu, fv] = [u - a, v - b];
      const c = (p: number, q: number) => coarse[Math.max(0, q) * m + Math.max(0, p)];
      out[j * g.n + i] =
        m < 2 ? 1 : (c(a, b) * (1 - fu) + c(a + 1, b) * fu) * (1 - fv) + (c(a, b + 1) * (1 - fu) + c(a + 1, b + 1) * fu) * fv;
    }
  }
  return out;
}

export class TerrainView {
  readonly mesh: THREE.Mesh<THREE.BufferGeometry, THREE.MeshLambertMaterial>;

  /** `sun`: the direction towards the light, in world space. */
  constructor(
    parent: THREE.Object3D,
    private readonly sun: THREE.Vector3,
  ) {
    const material = new THREE.MeshLambertMaterial({ vertexColors: true });
    this.mesh = new THREE.Mesh(new THREE.BufferGeometry(), material);
    // It takes the shadows of moving objects (when the stage draws them); its own are baked in.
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
    const light = sunlight(data.positions, this.sun);
    const colors = new Float32Array(data.positions.length);
    const c = new THREE.Color();
    for (let i = 0; i < data.positions.length; i += 3) {
      heightColor((data.positions[i + 1] - box.min.y) / span, c);
      const lit = light ? IN_SHADOW + (1 - IN_SHADOW) * light[i / 3] : 1;
      colors.set([c.r * lit, c.g * lit, c.b * lit], i);
    }
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    this.mesh.geometry.dispose();
    this.mesh.geometry = geometry;
  }

  bounds(): THREE.Box3 {
    return this.mesh.geometry.boundingBox?.clone() ?? new THREE.Box3();
  }
}
