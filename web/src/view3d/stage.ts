// The three.js stage: renderer, camera, orbit controls and light. Views add their objects to
// `stage.scene` and hold no simulation state.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/** How much of its motion the orbit controls' easing takes in each frame at 60 frames a second
 * (three.js's default). */
const DAMPING_AT_60 = 0.05;

export class Stage {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(45, 1, 0.5, 2000);
  readonly controls: OrbitControls;
  private readonly resizes = new ResizeObserver(() => this.resize());
  private readonly scratch = [new THREE.Vector3(), new THREE.Vector3()];
  /** Whether the picture is out of date: a paused or held scene whose camera stays still is
   * not drawn again, so an idle page (or a docs page of embeds) costs next to nothing. */
  private changed = true;

  constructor(readonly container: HTMLElement) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    container.appendChild(this.renderer.domElement);
    this.scene.background = new THREE.Color(0xdfe9f2);
    this.scene.fog = new THREE.Fog(0xdfe9f2, 250, 600);
    // Looking along -z, so the paper's wind (towards -x) blows from right to left.
    this.camera.position.set(35, 62, 100);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0);
    this.controls.enableDamping = true;
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.scene.add(new THREE.HemisphereLight(0xf4f8ff, 0x4a3f33, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(60, 120, 40);
    this.scene.add(sun);
    this.resizes.observe(container);
    this.resize();
  }

  /** Lets go of the GPU context (browsers allow a page only a few) and the observers. */
  dispose(): void {
    this.resizes.disconnect();
    this.controls.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss();
  }

  /** Puts the camera at `position`, looking at `target` (turned there now, not at the next
   * frame's update of the controls, so that a point projected meanwhile lands where it is drawn). */
  look(position: [number, number, number], target: [number, number, number]): void {
    this.camera.position.set(...position);
    this.controls.target.set(...target);
    this.camera.lookAt(this.controls.target);
    this.changed = true;
  }

  /** Sees as far as a scene of these bounds needs: across it several times over. */
  fitDepth(box: THREE.Box3): void {
    this.camera.far = Math.max(2000, box.getSize(new THREE.Vector3()).length() * 6);
    this.camera.updateProjectionMatrix();
  }

  /** Eases the camera behind and above a moving object (its nose along +x), looking where it
   * goes; `dt` Infinity puts it there at once. Called every frame, so it works in scratch
   * vectors. */
  follow(object: THREE.Object3D, dt: number): void {
    const [flat, wanted] = this.scratch;
    flat.set(1, 0, 0).applyQuaternion(object.quaternion).setY(0).normalize();
    wanted.copy(object.position).addScaledVector(flat, -16).setY(wanted.y + 7);
    const k = 1 - Math.exp(-dt / 0.4);
    this.camera.position.lerp(wanted, k);
    wanted.copy(object.position).addScaledVector(flat, 6);
    this.controls.target.lerp(wanted, k);
    this.camera.lookAt(this.controls.target);
  }

  private resize(): void {
    const { clientWidth: w, clientHeight: h } = this.container;
    if (w === 0 || h === 0) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.changed = true;
  }

  /** Pixels per world unit at distance 1, for sizing point sprites. */
  pixelsPerUnit(): number {
    const h = this.renderer.domElement.height;
    return h / (2 * Math.tan(THREE.MathUtils.degToRad(this.camera.fov) / 2));
  }

  /** Brings the world matrices up to what was last set, as drawing a frame would: for
   * projecting and picking between frames (a scene just loaded is drawn on the next one). */
  updateMatrices(): void {
    this.scene.updateMatrixWorld();
    this.camera.updateMatrixWorld();
  }

  /** Something drawn has changed: draw it on the next frame. */
  invalidate(): void {
    this.changed = true;
  }

  /** Draws the frame if anything changed since the last one (the orbit controls notice the
   * camera moving, by the user, `look` or `follow`, and easing to a stop). `dt` is the time
   * since the last frame (ms): the controls ease by the same amount a second however many
   * frames it has, as they would at 60 frames a second. */
  render(dt: number): void {
    this.controls.dampingFactor = 1 - Math.pow(1 - DAMPING_AT_60, (dt * 60) / 1000);
    if (this.controls.update()) this.changed = true;
    if (!this.changed) return;
    this.changed = false;
    this.renderer.render(this.scene, this.camera);
  }
}
