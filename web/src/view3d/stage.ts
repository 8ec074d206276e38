// The three.js stage: renderer, camera, orbit controls (by pointer and by keyboard), sky and
// light. Views add their objects to `stage.scene` and hold no simulation state.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { Sky } from './sky';

/** How the camera moves: the user orbits it, or it rides behind or above the followed object. */
export type CameraMode = 'orbit' | 'follow' | 'overhead';

/** The keyboard's orbit and zoom: one press turns the view by this angle, or moves the camera
 * this fraction nearer or farther. */
const KEY_TURN = THREE.MathUtils.degToRad(6);
const KEY_ZOOM = 1.15;
/** And Shift with an arrow key pans the view by this many pixels. */
const KEY_PAN = 40;

/** How far below the middle of the picture `frame` puts a box's middle, as a fraction of the
 * picture's half-height. */
const FRAME_BELOW = 0.2;

/** Where the camera rides: behind and above a followed object (its nose along +x), looking
 * ahead of it; and above it for the overhead view of Figure 5, high enough to see the canyon
 * walls on both sides. */
const FOLLOW_BEHIND = 16;
const FOLLOW_ABOVE = 7;
const FOLLOW_AHEAD = 6;
const OVERHEAD_HEIGHT = 70;

/** The sun: from the right (+x, where the paper's wind comes from), high, and a little towards
 * the camera, so ridges cast shadows down their far side. */
export const SUN_DIRECTION = new THREE.Vector3(0.55, 0.75, 0.35).normalize();

/** How much of its motion the orbit controls' easing takes in each frame at 60 frames a second
 * (three.js's default). */
const DAMPING_AT_60 = 0.05;

/** What the canvas says of itself while its camera is the scene's (`setTurnable`). */
const HELD_LABEL = '3D view, seen as the scene sets it (riding with an object, or held where it was framed): it does not turn.';

/** How near, in world units, a riding camera eases to where it is going before it is there. */
const SETTLED = 1e-3;

export class Stage {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(45, 1, 0.5, 2000);
  readonly controls: OrbitControls;
  readonly sun: THREE.DirectionalLight;
  private readonly sky: Sky;
  private readonly resizes = new ResizeObserver(() => this.resize());
  private readonly scratch = [new THREE.Vector3(), new THREE.Vector3()];
  /** Whether the picture is out of date: a paused or held scene whose camera stays still is
   * not drawn again, so an idle page (or a docs page of embeds) costs next to nothing. */
  private changed = true;
  /** Called before a frame is drawn, the camera placed (its matrices are the last frame's
   * until `updateMatrices`): what is laid out on screen (the inspector's labels). */
  readonly beforeDraw = new Set<() => void>();
  /** Called when the browser takes the drawing context back (a page may hold only about 16:
   * the oldest goes), so that the page can say why the view stopped. Not on `dispose`. */
  readonly lost = new Set<() => void>();
  private disposed = false;
  /** What the canvas says of itself while the reader can turn the camera (the embeds, sharing
   * the page's scrolling, say their own: `page-gestures.ts`). */
  orbitLabel = '3D view. Drag, or use the arrow keys, to orbit; Shift and the arrow keys to pan; the wheel, pinch, or + and − to zoom.';

  constructor(readonly container: HTMLElement) {
    // Transparent: the sky behind it is the page's (sky.ts).
    this.renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true });
    this.renderer.setClearColor(0x000000, 0);
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    // Objects shadow the terrain (which shadows itself in its colours, terrain.ts): a shadow
    // map only in scenes with objects (`setShadows`), drawn again only when they moved.
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.shadowMap.autoUpdate = false;
    const canvas = this.renderer.domElement;
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'application');
    canvas.setAttribute('aria-roledescription', '3D view');
    canvas.setAttribute('aria-label', this.orbitLabel);
    container.appendChild(canvas);
    this.sky = new Sky(this.scene, container);
    // Looking along -z from a little right of the middle and above, so the paper's wind
    // (towards -x) blows from right to left across the picture.
    this.camera.position.set(22, 52, 100);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.set(0, 0, 0);
    this.controls.enableDamping = true;
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.scene.add(new THREE.HemisphereLight(0xe8f1ff, 0x5a4a38, 1.25));
    this.sun = new THREE.DirectionalLight(0xfff4e0, 2.6);
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(2048, 2048);
    this.sun.shadow.bias = -0.0004;
    this.sun.shadow.normalBias = 0.4;
    this.scene.add(this.sun, this.sun.target);
    canvas.addEventListener('keydown', (e) => this.key(e));
    canvas.addEventListener('webglcontextlost', () => {
      if (!this.disposed) for (const said of this.lost) said();
    });
    this.resizes.observe(container);
    this.resize();
  }

  /** Whether the reader can turn the camera: not while it rides with an object or is held
   * where the scene's author framed it (a drag did nothing then, where the label and the hints
   * offered it). */
  setTurnable(on: boolean): void {
    this.controls.enabled = on;
    this.renderer.domElement.setAttribute('aria-label', on ? this.orbitLabel : HELD_LABEL);
  }

  /** Lets go of the GPU context (browsers allow a page only a few) and the observers. */
  dispose(): void {
    this.disposed = true;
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

  /** Puts the sun's shadow camera around `box` (the terrain), and fog and sky at its scale. */
  light(box: THREE.Box3): void {
    const center = box.getCenter(new THREE.Vector3());
    const radius = box.getSize(new THREE.Vector3()).length() * 0.5;
    this.sun.target.position.copy(center);
    this.sun.position.copy(center).addScaledVector(SUN_DIRECTION, radius * 2);
    const s = this.sun.shadow.camera;
    [s.left, s.right, s.top, s.bottom] = [-radius, radius, radius, -radius];
    [s.near, s.far] = [radius * 0.5, radius * 3.5];
    s.updateProjectionMatrix();
    this.sun.updateMatrixWorld();
    this.sun.target.updateMatrixWorld();
    this.shadowsChanged();
  }

  /** Draws objects' shadows or not: a scene without objects needs no shadow map. */
  setShadows(on: boolean): void {
    if (this.renderer.shadowMap.enabled === on) return;
    this.renderer.shadowMap.enabled = on;
    // Materials are compiled with shadows or without.
    this.scene.traverse((o) => {
      const material = (o as THREE.Mesh).material as THREE.Material | THREE.Material[] | undefined;
      for (const m of [material ?? []].flat()) m.needsUpdate = true;
    });
    this.shadowsChanged();
  }

  /** What casts shadows changed (a new terrain, an object moved): draw the shadow map again. */
  shadowsChanged(): void {
    this.renderer.shadowMap.needsUpdate = true;
    this.changed = true;
  }

  /** Looks at `box` from the current viewing direction, as close as it can while every corner
   * of the box stays in view at the canvas's present shape (a phone held upright needs to be
   * farther away than a wide window), a little below the middle of the picture: the top is
   * sky, where the timeline and legend sit. */
  frame(box: THREE.Box3): void {
    const center = box.getCenter(new THREE.Vector3());
    const direction = this.camera.position.clone().sub(this.controls.target).normalize();
    if (direction.lengthSq() === 0) direction.set(0, 0.5, 1).normalize();
    const up = new THREE.Vector3(0, 1, 0).projectOnPlane(direction).normalize();
    const corners = [0, 1, 2, 3, 4, 5, 6, 7].map(
      (i) => new THREE.Vector3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z),
    );
    const radius = box.getSize(new THREE.Vector3()).length() * 0.5;
    const halfHeight = Math.tan(THREE.MathUtils.degToRad(this.camera.fov) / 2);
    const target = new THREE.Vector3();
    const fits = (distance: number) => {
      // The box's middle a fifth of the half-height below the picture's.
      target.copy(center).addScaledVector(up, FRAME_BELOW * distance * halfHeight);
      this.camera.position.copy(target).addScaledVector(direction, distance);
      this.camera.lookAt(target);
      this.camera.updateMatrixWorld();
      return corners.every((c) => {
        const p = c.clone().project(this.camera);
        return p.z < 1 && Math.abs(p.x) <= 0.96 && p.y >= -0.96 && p.y <= 0.96 - 2 * FRAME_BELOW;
      });
    };
    // The least distance that fits, by bisection between one that does not and one that does.
    let [near, far] = [radius * 0.2, radius * 8];
    for (let i = 0; i < 30; i++) {
      const mid = (near + far) / 2;
      if (fits(mid)) far = mid;
      else near = mid;
    }
    fits(far);
    this.sky.fit(far, radius);
    this.controls.target.copy(target);
    this.camera.far = radius * 12 + far;
    this.camera.updateProjectionMatrix();
    this.changed = true;
  }

  /** Eases the camera to where `mode` puts it for `object` (its nose along +x); with `dt` 0 it
   * goes there at once. Called every frame, so it works in scratch vectors. */
  ride(mode: Exclude<CameraMode, 'orbit'>, object: THREE.Object3D, dt: number | null): void {
    const [flat, wanted] = this.scratch;
    const k = dt === null ? 1 : 1 - Math.exp(-dt / 0.4);
    // Within a thousandth of a unit (well under a pixel) it is there: eased on, it never quite
    // was, and a paused flight's camera moved by a few billionths a frame for good.
    const ease = (v: THREE.Vector3, to: THREE.Vector3) => (v.distanceToSquared(to) < SETTLED * SETTLED ? v.copy(to) : v.lerp(to, k));
    if (mode === 'follow') {
      flat.set(1, 0, 0).applyQuaternion(object.quaternion).setY(0).normalize();
      wanted
        .copy(object.position)
        .addScaledVector(flat, -FOLLOW_BEHIND)
        .setY(wanted.y + FOLLOW_ABOVE);
      ease(this.camera.position, wanted);
      wanted.copy(object.position).addScaledVector(flat, FOLLOW_AHEAD);
    } else {
      // Straight down, +x to the right of the picture as in Figure 5 (a hair towards +z, so
      // that the orbit controls know which way is up).
      wanted.copy(object.position).add(flat.set(0, OVERHEAD_HEIGHT, 0.01 * OVERHEAD_HEIGHT));
      ease(this.camera.position, wanted);
      wanted.copy(object.position);
    }
    ease(this.controls.target, wanted);
    this.camera.lookAt(this.controls.target);
    if (dt === null) this.changed = true;
  }

  /** The keyboard's orbit, pan and zoom on the focused canvas. */
  private key(e: KeyboardEvent): void {
    const c = this.controls;
    const turn: Record<string, [number, number]> = {
      ArrowLeft: [KEY_TURN, 0],
      ArrowRight: [-KEY_TURN, 0],
      ArrowUp: [0, KEY_TURN],
      ArrowDown: [0, -KEY_TURN],
    };
    if (e.key in turn && !e.shiftKey) {
      const [left, up] = turn[e.key];
      c.rotateLeft(left);
      c.rotateUp(up);
    } else if (e.key in turn) {
      const [left, up] = turn[e.key];
      c.pan(Math.sign(left) * KEY_PAN, Math.sign(up) * KEY_PAN);
    } else if (e.key === '+' || e.key === '=' || e.key === 'PageUp') {
      // OrbitControls' "dolly out" divides the distance (its wheel turned forwards does this).
      c.dollyOut(KEY_ZOOM);
    } else if (e.key === '-' || e.key === '_' || e.key === 'PageDown') {
      c.dollyIn(KEY_ZOOM);
    } else {
      return;
    }
    e.preventDefault();
    this.changed = true;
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
   * camera moving, by the user, `look`, `frame` or `ride`, and easing to a stop). `dt` is the
   * time since the last frame (ms): the controls ease by the same amount a second however many
   * frames it has, as they would at 60 frames a second. */
  render(dt: number): void {
    this.controls.dampingFactor = 1 - (1 - DAMPING_AT_60) ** ((dt * 60) / 1000);
    if (this.controls.update()) this.changed = true;
    if (!this.changed) return;
    this.changed = false;
    for (const lay of this.beforeDraw) lay();
    this.renderer.render(this.scene, this.camera);
  }
}
