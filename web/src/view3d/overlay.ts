// The octree overlay: every leaf's box (and optional force arrow) drawn as instances of one
// small line geometry, read straight from the leaves the engine sent (LEAF_STRIDE floats each,
// no copy): boxes coloured by depth (leaves that hold surface in full colour, empty ones faint),
// arrows in length in proportion to magnitude (as in the teaching view), and a depth filter and
// a slice plane applied in the vertex shader, so changing them costs nothing however many leaves
// there are. The leaves are asked of the engine only when the overlay is shown, and never for a
// tree over the overlay's cap (the engine refuses to make them).
import * as THREE from 'three';
import { LEAF_STRIDE, Leaf } from '../engine/views';
import { arrowScale, type ArrowScale } from './arrows';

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

/** The twelve edges of a unit cube, as pairs of corners (bit 0 = x, 1 = y, 2 = z). */
const EDGES = [0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7];

/** An arrow in its own plane, in units of its length: a shaft from the leaf's centre along its
 * direction, and two barbs back from the tip (x along the shaft, y across it). */
const ARROW = [0, 0, 1, 0, 1, 0, 0.7, 0.18, 1, 0, 0.7, -0.18];

const vertexShader = /* glsl */ `
  attribute vec4 aBox;
  attribute float aDepth;
  attribute float aCount;
  attribute vec3 aDir;
  attribute float aMagnitude;
  uniform float uMinDepth;
  uniform float uMaxDepth;
  uniform float uDeepest;
  uniform int uSliceAxis;
  uniform float uSlice;
  uniform float uArrows;
  uniform float uPerUnit;
  uniform float uFloor;
  uniform vec3 uShallow;
  uniform vec3 uDeep;
  uniform vec3 uSurfaceArrow;
  uniform vec3 uEmptyArrow;
  uniform float uEmptyFade;
  varying vec3 vColor;
  void main() {
    vec3 center = aBox.xyz + 0.5 * aBox.w;
    bool hidden = aDepth < uMinDepth || aDepth > uMaxDepth;
    if (uSliceAxis >= 0) hidden = hidden || center[uSliceAxis] > uSlice;
    if (hidden) {
      gl_Position = vec4(0.0, 0.0, -2.0, 1.0);
      return;
    }
    float surface = aCount > 0.0 ? 1.0 : 0.0;
    vec3 world;
    if (uArrows > 0.5) {
      // Barbs in a plane through the shaft: across it, away from whichever axis it is not near.
      // The length is arrowLength (arrows.ts) in the shader's words.
      vec3 side = normalize(cross(abs(aDir.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0), aDir));
      float length = max(aMagnitude * uPerUnit, uFloor);
      world = center + (aDir * position.x + side * position.y) * length;
      vColor = mix(uEmptyArrow, uSurfaceArrow, surface);
    } else {
      world = aBox.xyz + position * aBox.w;
      float t = uDeepest > 1.0 ? (aDepth - 1.0) / (uDeepest - 1.0) : 1.0;
      vec3 box = mix(uShallow, uDeep, t);
      vColor = mix(mix(box, vec3(1.0), uEmptyFade), box, surface);
    }
    gl_Position = projectionMatrix * modelViewMatrix * vec4(world, 1.0);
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
      uPerUnit: { value: 1 },
      uFloor: { value: 0 },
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

/** The line geometry every leaf is an instance of: `vertices` (x y z each) for one leaf. */
function template(vertices: number[]): THREE.InstancedBufferGeometry {
  const geometry = new THREE.InstancedBufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(vertices, 3));
  geometry.instanceCount = 0;
  return geometry;
}

const BOX = EDGES.flatMap((corner) => [corner & 1, (corner >> 1) & 1, (corner >> 2) & 1]);
const ARROW_3D = Array.from({ length: ARROW.length / 2 }, (_, i) => [ARROW[2 * i], ARROW[2 * i + 1], 0]).flat();

export class OverlayView {
  readonly boxes = new THREE.LineSegments(template(BOX), material(false));
  readonly arrows = new THREE.LineSegments(template(ARROW_3D), material(true));
  private leafCount = 0;
  /** Whether the leaves drawn are of an older field: new ones are asked for when next shown. */
  private outdated = true;
  private overCap = false;
  /** The request for leaves under way, which a second `fill` waits for. */
  private filling: Promise<boolean> | null = null;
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

  /** Whether the last field's tree had more leaves than the overlay's cap. */
  get tooLarge(): boolean {
    return this.overCap;
  }

  /** Whether the leaves drawn (if any) are of an older field. */
  get stale(): boolean {
    return this.outdated;
  }

  /** The field was built again: its leaves are asked for when the overlay is next shown. */
  invalidate(): void {
    this.outdated = true;
  }

  /** Draws the leaves `get` brings (null: too many to draw); true if it drew any. */
  fill(get: () => Promise<Float32Array | null>): Promise<boolean> {
    this.filling ??= (async () => {
      try {
        this.outdated = false;
        const leaves = await get();
        this.update(leaves);
        return leaves !== null;
      } catch (error) {
        this.outdated = true;
        throw error;
      } finally {
        this.filling = null;
      }
    })();
    return this.filling;
  }

  private update(leaves: Float32Array | null): void {
    this.overCap = leaves === null;
    const data = leaves ?? new Float32Array(LEAF_STRIDE);
    this.leafCount = leaves ? leaves.length / LEAF_STRIDE : 0;
    const buffer = new THREE.InstancedInterleavedBuffer(data, LEAF_STRIDE);
    let deepest = 1;
    let strongest = 0;
    let smallest = Infinity;
    for (let i = 0; i < this.leafCount; i++) {
      const o = i * LEAF_STRIDE;
      deepest = Math.max(deepest, data[o + Leaf.DEPTH]);
      strongest = Math.max(strongest, data[o + Leaf.MAGNITUDE]);
      smallest = Math.min(smallest, data[o + Leaf.SIZE]);
    }
    const scale = arrowScale(strongest, smallest);
    for (const lines of [this.boxes, this.arrows]) {
      const geometry = lines.geometry as THREE.InstancedBufferGeometry;
      // Lets the renderer free the buffers of the leaves drawn before.
      geometry.dispose();
      geometry.setAttribute('aBox', new THREE.InterleavedBufferAttribute(buffer, 4, Leaf.MIN_X));
      geometry.setAttribute('aDepth', new THREE.InterleavedBufferAttribute(buffer, 1, Leaf.DEPTH));
      geometry.setAttribute('aCount', new THREE.InterleavedBufferAttribute(buffer, 1, Leaf.COUNT));
      geometry.setAttribute('aDir', new THREE.InterleavedBufferAttribute(buffer, 3, Leaf.DIR_X));
      geometry.setAttribute('aMagnitude', new THREE.InterleavedBufferAttribute(buffer, 1, Leaf.MAGNITUDE));
      geometry.instanceCount = this.leafCount;
      const u = lines.material.uniforms;
      u.uDeepest.value = deepest;
      u.uPerUnit.value = scale.perUnit;
      u.uFloor.value = scale.floor;
    }
    this.drawn = this.leafCount > 0 ? { deepest, scale } : null;
  }

  show(boxes: boolean, arrows: boolean): void {
    this.boxes.visible = boxes;
    this.arrows.visible = arrows;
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
