// The cloud as shaded point sprites: one draw call, positions straight from the engine's
// transferred buffer.
import * as THREE from 'three';

const vertexShader = /* glsl */ `
  uniform float uSize;
  uniform float uPixelsPerUnit;
  varying float vFog;
  void main() {
    vec4 mv = modelViewMatrix * vec4(position, 1.0);
    gl_Position = projectionMatrix * mv;
    gl_PointSize = max(2.0, uSize * uPixelsPerUnit / -mv.z);
    vFog = smoothstep(250.0, 600.0, -mv.z);
  }
`;

const fragmentShader = /* glsl */ `
  uniform vec3 uColor;
  varying float vFog;
  void main() {
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    float r2 = dot(p, p);
    if (r2 > 1.0) discard;
    vec3 n = vec3(p.x, -p.y, sqrt(1.0 - r2));
    float light = 0.45 + 0.55 * max(dot(n, normalize(vec3(0.4, 0.7, 0.6))), 0.0);
    vec3 color = mix(uColor * light, vec3(0.875, 0.914, 0.949), vFog);
    gl_FragColor = vec4(color, 1.0);
  }
`;

export class ParticleView {
  readonly points: THREE.Points<THREE.BufferGeometry, THREE.ShaderMaterial>;

  constructor(parent: THREE.Object3D) {
    const material = new THREE.ShaderMaterial({
      uniforms: {
        uSize: { value: 0.45 },
        uPixelsPerUnit: { value: 800 },
        uColor: { value: new THREE.Color(0xf2f7ff) },
      },
      vertexShader,
      fragmentShader,
    });
    this.points = new THREE.Points(new THREE.BufferGeometry(), material);
    this.points.frustumCulled = false;
    parent.add(this.points);
  }

  get count(): number {
    return (this.points.geometry.getAttribute('position')?.count as number | undefined) ?? 0;
  }

  /** Shows `positions` and hands back the array it replaces, for the engine to refill. */
  setPositions(positions: Float32Array): Float32Array | null {
    const geometry = this.points.geometry;
    const current = geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
    if (current && current.array.length === positions.length) {
      const old = current.array as Float32Array;
      current.array = positions;
      current.needsUpdate = true;
      return old;
    }
    const fresh = new THREE.BufferGeometry();
    fresh.setAttribute('position', new THREE.BufferAttribute(positions, 3).setUsage(THREE.DynamicDrawUsage));
    geometry.dispose();
    this.points.geometry = fresh;
    return null;
  }

  setPixelsPerUnit(value: number): void {
    this.points.material.uniforms.uPixelsPerUnit.value = value;
  }
}
