// The cloud as lit point sprites: one draw call, positions straight from the engine's
// transferred buffer. Each sprite is shaded as a small sphere under the stage's sun, its size
// falls off with distance, and the far side of the cloud is a little darker than the near
// side, so that its depth reads without sorting or blending anything.
import * as THREE from 'three';

/** A particle's drawn diameter, in world units: what the frame budget allows, the sprites'
 * pixels being most of a frame's cost under software rendering. */
const SIZE = 0.5;

const vertexShader = /* glsl */ `
  uniform float uSize;
  uniform float uPixelsPerUnit;
  uniform float uFocus;
  uniform vec3 uSun;
  varying vec3 vSun;
  varying float vDepthShade;
  #include <fog_pars_vertex>
  void main() {
    vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
    gl_Position = projectionMatrix * mvPosition;
    gl_PointSize = max(2.0, uSize * uPixelsPerUnit / -mvPosition.z);
    vSun = normalize((viewMatrix * vec4(uSun, 0.0)).xyz);
    // 1 at the point the camera looks at, darker behind it, lighter in front.
    vDepthShade = clamp(1.0 - 0.45 * (-mvPosition.z / uFocus - 1.0), 0.72, 1.08);
    #include <fog_vertex>
  }
`;

const fragmentShader = /* glsl */ `
  uniform vec3 uColor;
  uniform vec3 uShadow;
  varying vec3 vSun;
  varying float vDepthShade;
  #include <fog_pars_fragment>
  void main() {
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    float r2 = dot(p, p);
    if (r2 > 1.0) discard;
    vec3 n = vec3(p.x, -p.y, sqrt(1.0 - r2));
    float lit = max(dot(n, vSun), 0.0);
    vec3 color = mix(uShadow, uColor, 0.3 + 0.7 * lit) * vDepthShade;
    gl_FragColor = vec4(color, 1.0);
    #include <colorspace_fragment>
    #include <fog_fragment>
  }
`;

export class ParticleView {
  readonly points: THREE.Points<THREE.BufferGeometry, THREE.ShaderMaterial>;

  /** `sun`: the direction towards the light, in world space. */
  constructor(parent: THREE.Object3D, sun: THREE.Vector3) {
    const material = new THREE.ShaderMaterial({
      uniforms: THREE.UniformsUtils.merge([
        THREE.UniformsLib.fog,
        {
          uSize: { value: SIZE },
          uPixelsPerUnit: { value: 800 },
          uFocus: { value: 100 },
          uSun: { value: sun.clone().normalize() },
          uColor: { value: new THREE.Color(0xfbfdff) },
          uShadow: { value: new THREE.Color(0x56647a) },
        },
      ]),
      vertexShader,
      fragmentShader,
      fog: true,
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

  /** The camera's scale (pixels per unit at distance 1) and how far it is from what it looks
   * at, for the sprites' size and depth shading. */
  setView(pixelsPerUnit: number, focus: number): void {
    const u = this.points.material.uniforms;
    u.uPixelsPerUnit.value = pixelsPerUnit;
    u.uFocus.value = Math.max(focus, 1);
  }
}
