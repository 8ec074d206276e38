// The sky: a dome around the camera shaded from a pale horizon to a blue zenith, with the
// scene's fog in the horizon's colour so that distant terrain fades into it.
import * as THREE from 'three';

/** Keep in step with the particles' fog (particles.ts reads these too). */
export const HORIZON = new THREE.Color(0xdce8f2);
const ZENITH = new THREE.Color(0x6d9fd6);
const GROUND = new THREE.Color(0xc9d3da);

const vertexShader = /* glsl */ `
  varying vec3 vDirection;
  void main() {
    vDirection = normalize(position);
    vec4 p = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    // On the far plane, so that it is drawn only where nothing else is.
    gl_Position = p.xyww;
  }
`;

const fragmentShader = /* glsl */ `
  uniform vec3 uHorizon;
  uniform vec3 uZenith;
  uniform vec3 uGround;
  varying vec3 vDirection;
  void main() {
    float up = normalize(vDirection).y;
    vec3 sky = mix(uHorizon, uZenith, pow(clamp(up, 0.0, 1.0), 0.6));
    gl_FragColor = vec4(up >= 0.0 ? sky : mix(uHorizon, uGround, clamp(-up * 4.0, 0.0, 1.0)), 1.0);
    #include <colorspace_fragment>
  }
`;

export class Sky {
  private readonly dome: THREE.Mesh<THREE.SphereGeometry, THREE.ShaderMaterial>;

  constructor(private readonly scene: THREE.Scene) {
    const material = new THREE.ShaderMaterial({
      uniforms: { uHorizon: { value: HORIZON }, uZenith: { value: ZENITH }, uGround: { value: GROUND } },
      vertexShader,
      fragmentShader,
      side: THREE.BackSide,
      depthWrite: false,
    });
    this.dome = new THREE.Mesh(new THREE.SphereGeometry(1, 32, 16), material);
    // After everything opaque, so that the depth test leaves only the sky's own pixels to shade.
    this.dome.renderOrder = 1;
    this.dome.frustumCulled = false;
    scene.add(this.dome);
    scene.background = HORIZON;
    scene.fog = new THREE.Fog(HORIZON, 250, 600);
  }

  /** Fog for a camera `distance` from the middle of a scene of `radius`: none on the scene
   * itself, thick a few times its size beyond. */
  fit(distance: number, radius: number): void {
    const fog = this.scene.fog as THREE.Fog;
    fog.near = distance + radius;
    fog.far = distance + radius * 6;
  }

  /** Keeps the dome centred on the camera. */
  follow(camera: THREE.Camera): void {
    this.dome.position.copy(camera.position);
  }
}
