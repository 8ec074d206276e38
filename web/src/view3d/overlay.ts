// The octree overlay: every leaf's box as one line-segment geometry coloured by depth (leaves
// that hold surface in full colour, empty ones faint), optional force arrows (length in
// proportion to magnitude, as in the teaching view), and a depth filter and a slice plane
// applied in the vertex shader, so changing them costs nothing however many leaves there are.
import * as THREE from 'three';
import { LEAF_STRIDE, Leaf } from '../engine/views';
import { arrowLength, arrowScale, type ArrowScale } from './arrows';

/** The overlay's colours, for the shader and the legend alike: boxes from the shallowest
 * depth to the deepest, and arrows of leaves with and without surface. */
export const OVERLAY_COLORS = {
  shallow: new THREE.Color(0.15, 0.35, 0.85),
  deep: new THREE.Color(0.85, 0.18, 0.12),
  surfaceArrow: new THREE.Color(0.95, 0.35, 0.0),
  emptyArrow: new THREE.Color(0.1, 0.1, 0.1),
  /** How much an empty leaf's box is faded towards white. */
  emptyFade: 0.65,
};

/** The twelve edges of a unit cube, as pairs of corner numbers (bit 0 = x, 1 = y, 2 = z). */
const EDGES = [0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7];

const UP = new THREE.Vector3(0, 1, 0);
const ACROSS = new THREE.Vector3(1, 0, 0);

const vertexShader = /* glsl */ `
  attribute float aDepth;
  attribute vec3 aCenter;
  attribute float aSurface;
  uniform float uMinDepth;
  uniform float uMaxDepth;
  uniform float uDeepest;
  uniform int uSliceAxis;
  uniform float uSlice;
  uniform float uArrows;
  uniform vec3 uShallow;
  uniform vec3 uDeep;
  uniform vec3 uSurfaceArrow;
  uniform vec3 uEmptyArrow;
  uniform float uEmptyFade;
  varying vec3 vColor;
  void main() {
    bool hidden = aDepth < uMinDepth || aDepth > uMaxDepth;
    if (uSliceAxis >= 0) hidden = hidden || aCenter[uSliceAxis] > uSlice;
    if (hidden) {
      gl_Position = vec4(0.0, 0.0, -2.0, 1.0);
      return;
    }
    float t = uDeepest > 1.0 ? (aDepth - 1.0) / (uDeepest - 1.0) : 1.0;
    vec3 box = mix(uShallow, uDeep, t);
    vColor = uArrows > 0.5 ? mix(uEmptyArrow, uSurfaceArrow, aSurface)
                           : mix(mix(box, vec3(1.0), uEmptyFade), box, aSurface);
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
  }
`;

const fragmentShader = /* glsl */ `
  varying vec3 vColor;
  void main() { gl_FragColor = vec4(vColor, 1.0); }
`;

export interface OverlayFilter {
  minDepth: number;
  maxDepth: number;
  /** -1: no slice; 0, 1, 2: hide leaves whose centre is beyond `slice` on that axis. */
  sliceAxis: number;
  slice: number;
}

function material(arrows: boolean): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    uniforms: {
      uMinDepth: { value: 1 },
      uMaxDepth: { value: 32 },
      uDeepest: { value: 1 },
      uSliceAxis: { value: -1 },
      uSlice: { value: 0 },
      uArrows: { value: arrows ? 1 : 0 },
      uShallow: { value: OVERLAY_COLORS.shallow },
      uDeep: { value: OVERLAY_COLORS.deep },
      uSurfaceArrow: { value: OVERLAY_COLORS.surfaceArrow },
      uEmptyArrow: { value: OVERLAY_COLORS.emptyArrow },
      uEmptyFade: { value: OVERLAY_COLORS.emptyFade },
    },
    vertexShader,
    fragmentShader,
    transparent: true,
    opacity: 0.8,
  });
}

export class OverlayView {
  readonly boxes = new THREE.LineSegments(new THREE.BufferGeometry(), material(false));
  readonly arrows = new THREE.LineSegments(new THREE.BufferGeometry(), material(true));
  private leafCount = 0;
  /** Leaves not yet turned into geometry: that waits until the overlay is first shown. */
  private pending: Float32Array | null = null;
  /** The deepest leaf and the arrows' scale of the geometry drawn, for the legend. */
  private drawn: { deepest: number; scale: ArrowScale } | null = null;

  constructor(parent: THREE.Object3D) {
    for (const lines of [this.boxes, this.arrows]) {
      lines.frustumCulled = false;
      lines.visible = false;
      parent.add(lines);
    }
  }

  /** How many leaf boxes the geometry draws (before the depth filter and slice). */
  get boxCount(): number {
    return this.leafCount;
  }

  /** What the drawn geometry shows: its deepest leaf, and how long its arrows are. */
  get legend(): { deepest: number; scale: ArrowScale } | null {
    return this.drawn;
  }

  /** New leaves (null: too many to draw); drawn when the overlay is shown. */
  update(leaves: Float32Array | null): void {
    this.drawn = null;
    this.pending = leaves ?? new Float32Array();
    this.leafCount = leaves ? leaves.length / LEAF_STRIDE : 0;
    if (this.boxes.visible || this.arrows.visible) this.build();
  }

  private build(): void {
    const leaves = this.pending;
    this.pending = null;
    if (!leaves) return;
    const n = leaves.length / LEAF_STRIDE;
    const boxPositions = new Float32Array(n * 24 * 3);
    const boxDepth = new Float32Array(n * 24);
    const boxCenter = new Float32Array(n * 24 * 3);
    const boxSurface = new Float32Array(n * 24);
    // An arrow: a shaft and two barbs, from the leaf's centre along its direction.
    const arrowPositions = new Float32Array(n * 6 * 3);
    const arrowDepth = new Float32Array(n * 6);
    const arrowCenter = new Float32Array(n * 6 * 3);
    const arrowSurface = new Float32Array(n * 6);
    const dir = new THREE.Vector3();
    const side = new THREE.Vector3();
    const tip = new THREE.Vector3();
    let deepest = 1;
    let strongest = 0;
    let smallest = Infinity;
    for (let i = 0; i < n; i++) {
      const o = i * LEAF_STRIDE;
      strongest = Math.max(strongest, leaves[o + Leaf.MAGNITUDE]);
      smallest = Math.min(smallest, leaves[o + Leaf.SIZE]);
    }
    const scale = arrowScale(strongest, smallest);
    for (let i = 0; i < n; i++) {
      const o = i * LEAF_STRIDE;
      const [x, y, z, size] = [leaves[o + Leaf.MIN_X], leaves[o + 1], leaves[o + 2], leaves[o + Leaf.SIZE]];
      const depth = leaves[o + Leaf.DEPTH];
      const surface = leaves[o + Leaf.COUNT] > 0 ? 1 : 0;
      deepest = Math.max(deepest, depth);
      const [cx, cy, cz] = [x + size / 2, y + size / 2, z + size / 2];
      for (let e = 0; e < 24; e++) {
        const corner = EDGES[e];
        const v = i * 24 + e;
        boxPositions.set([x + (corner & 1) * size, y + ((corner >> 1) & 1) * size, z + ((corner >> 2) & 1) * size], v * 3);
        boxDepth[v] = depth;
        boxCenter.set([cx, cy, cz], v * 3);
        boxSurface[v] = surface;
      }
      dir.set(leaves[o + Leaf.DIR_X], leaves[o + Leaf.DIR_X + 1], leaves[o + Leaf.DIR_X + 2]);
      const length = arrowLength(scale, leaves[o + Leaf.MAGNITUDE]);
      tip.set(cx, cy, cz).addScaledVector(dir, length);
      // Barbs in a plane through the shaft: across it, away from whichever axis it is not near.
      side.copy(Math.abs(dir.y) < 0.9 ? UP : ACROSS).cross(dir).normalize();
      const barb = length * 0.3;
      const back = tip.clone().addScaledVector(dir, -barb);
      const a = back.clone().addScaledVector(side, barb * 0.6);
      const b = back.clone().addScaledVector(side, -barb * 0.6);
      arrowPositions.set([cx, cy, cz, tip.x, tip.y, tip.z, tip.x, tip.y, tip.z, a.x, a.y, a.z, tip.x, tip.y, tip.z, b.x, b.y, b.z], i * 18);
      for (let k = 0; k < 6; k++) {
        arrowDepth[i * 6 + k] = depth;
        arrowCenter.set([cx, cy, cz], (i * 6 + k) * 3);
        arrowSurface[i * 6 + k] = surface;
      }
    }
    this.replace(this.boxes, boxPositions, boxDepth, boxCenter, boxSurface);
    this.replace(this.arrows, arrowPositions, arrowDepth, arrowCenter, arrowSurface);
    for (const lines of [this.boxes, this.arrows]) lines.material.uniforms.uDeepest.value = deepest;
    this.drawn = n > 0 ? { deepest, scale } : null;
  }

  private replace(
    lines: THREE.LineSegments<THREE.BufferGeometry, THREE.ShaderMaterial>,
    positions: Float32Array,
    depth: Float32Array,
    center: Float32Array,
    surface: Float32Array,
  ): void {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute('aDepth', new THREE.BufferAttribute(depth, 1));
    geometry.setAttribute('aCenter', new THREE.BufferAttribute(center, 3));
    geometry.setAttribute('aSurface', new THREE.BufferAttribute(surface, 1));
    lines.geometry.dispose();
    lines.geometry = geometry;
  }

  show(boxes: boolean, arrows: boolean): void {
    this.boxes.visible = boxes;
    this.arrows.visible = arrows;
    if (boxes || arrows) this.build();
  }

  filter(f: OverlayFilter): void {
    for (const lines of [this.boxes, this.arrows]) {
      const u = lines.material.uniforms;
      u.uMinDepth.value = f.minDepth;
      u.uMaxDepth.value = f.maxDepth;
      u.uSliceAxis.value = f.sliceAxis;
      u.uSlice.value = f.slice;
    }
  }
}
