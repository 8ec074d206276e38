// Inspect mode: a click in the 3D view (on a particle, the terrain, an object or the air) or a typed point
// asks the engine why things move there (`explain`), and the inspector draws the answer
// (view3d/inspector.ts) and its card lists its numbers (ui/inspect-card.ts). A moving object
// clicked is asked about again every few frames as it flies. Nothing here is drawn or computed
// from anything but the engine's answers.
import * as THREE from 'three';
import type { Question } from '../engine/protocol';
import type { BodyInspection, Camera, Inspection } from '../engine/schema';
import type { Runtime } from '../runtime/runtime';
import { InspectCard } from '../ui/inspect-card';
import { InspectorView, inspectScale, type InspectorReport } from '../view3d/inspector';
import { reasonOf } from '../engine/reason';

type V3 = [number, number, number];

/** How often a moving object is asked about again while the clock runs: its hit test costs
 * about a step, so not every frame. */
const REASK_MS = 150;

/** A click picks the particle drawn nearest to it within this many pixels (a particle is drawn
 * a few pixels wide). */
const PARTICLE_PICK_PX = 6;

/** The longest arrow, as a fraction of the camera's distance to what is inspected. */
const ARROW_REACH = 0.25;

/** How near "Go closer" brings the camera: this many of the leaf's widths, and no nearer than
 * `NEAREST` units. */
const LEAVES_AWAY = 12;
const NEAREST = 14;

type Asked = { of: 'point'; point: V3 } | { of: 'object'; index: number };

export class Inspecting {
  readonly view: InspectorView;
  readonly card: InspectCard;
  /** What is inspected: a point, or a scene's object by its index. */
  private asked: Asked | null = null;
  private answer: Inspection | BodyInspection | null = null;
  /** The step the answer is of. */
  private step = 0;
  /** Answers to questions older than the latest are dropped. */
  private sequence = 0;
  private inFlight = false;
  private lastAsked = 0;

  constructor(
    private readonly runtime: Runtime,
    stage: HTMLElement,
    private readonly button: HTMLButtonElement,
    /** The camera was changed here (the panel's menu shows it). */
    private readonly cameraChanged: (camera: Camera) => void,
    /** The card opens: what else is over the view may make room for it. */
    private readonly opened: () => void,
  ) {
    const s = runtime.stage;
    // A pixel's height in world units at distance 1: the labels' size on screen.
    this.view = new InspectorView(
      s.scene,
      () => (2 * Math.tan(THREE.MathUtils.degToRad(s.camera.fov) / 2)) / Math.max(1, s.renderer.domElement.clientHeight),
    );
    this.card = new InspectCard(stage, {
      close: () => this.setActive(false),
      point: (p) => this.ask({ of: 'point', point: p }),
      level: () => this.draw(),
      closer: () => this.goCloser(),
    });
    // The labels keep clear of one another, of the view's edges, and of what lies over the
    // view: this card and the HUD's.
    const canvas = s.renderer.domElement;
    s.beforeDraw.add(() => {
      if (!this.card.isOpen) return;
      // Where the camera is now, not at the last frame: the renderer updates it as it draws.
      s.updateMatrices();
      const view = canvas.getBoundingClientRect();
      const over = [this.card.element, ...stage.querySelectorAll('.hud > *')].map((e) => e.getBoundingClientRect());
      const covered = over
        .filter((r) => r.width > 0 && r.height > 0)
        .map((r) => ({ left: r.left - view.left, top: r.top - view.top, right: r.right - view.left, bottom: r.bottom - view.top }));
      this.view.layout(s.camera, view.width, view.height, covered);
    });
    // A HUD card opened or closed over the view moves what the labels keep clear of (`toggle`
    // does not bubble: caught on its way down).
    stage.addEventListener('toggle', () => s.invalidate(), true);
  }

  get active(): boolean {
    return this.card.isOpen;
  }

  /** Turns inspect mode on (the card, clicks inspect) or off (everything it drew cleared);
   * turned on from the keyboard, the keyboard goes to the card's point. */
  setActive(on: boolean, fromKeyboard = false): void {
    this.button.setAttribute('aria-pressed', String(on));
    this.runtime.stage.renderer.domElement.classList.toggle('inspecting', on);
    if (on) {
      if (!this.card.isOpen) {
        this.opened();
        // A point to inspect from the keyboard, in the scene's numbers: the one the camera
        // looks at (the fields were empty, with nothing to say what a point here is).
        this.card.offerPoint(this.runtime.pose().target);
      }
      this.card.open();
      if (fromKeyboard) this.card.focusPoint();
    } else {
      this.asked = null;
      this.answer = null;
      this.sequence++;
      // Closed from inside the card (its button, Escape), the keyboard goes back to what opened
      // it, not to the top of the page.
      const focused = this.card.element.contains(document.activeElement);
      this.card.close();
      if (focused) this.button.focus();
      this.view.clear();
      this.runtime.stage.invalidate();
    }
  }

  /** What the drawing shows, for tests. */
  report(): InspectorReport | null {
    return this.view.drawn;
  }

  /** A click at a point of the canvas (client coordinates): the particle drawn there (the
   * nearest on screen within `PARTICLE_PICK_PX`, unless a surface is in front of it), else the
   * object or terrain under it, or the air at the depth of the point the camera looks at. */
  pick(clientX: number, clientY: number): void {
    const stage = this.runtime.stage;
    const rect = stage.renderer.domElement.getBoundingClientRect();
    const pointer = new THREE.Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    this.card.keepClearOf(clientX, clientY, rect);
    stage.updateMatrices();
    const ray = new THREE.Raycaster();
    ray.setFromCamera(pointer, stage.camera);
    const hit = ray.intersectObjects([this.runtime.objects.group, this.runtime.terrain.mesh], true)[0];
    const particle = this.particleAt(clientX - rect.left, clientY - rect.top, rect, hit?.distance ?? Infinity);
    if (particle) {
      this.ask({ of: 'point', point: particle.toArray() });
      return;
    }
    const index = hit?.object.userData.object as number | undefined;
    if (hit && index !== undefined && this.runtime.scene()?.objects[index]?.moving) {
      this.inspectObject(index);
      return;
    }
    let point = hit?.point;
    if (!point) {
      // In the air: along the ray, as deep into the picture as the point the camera orbits.
      const forward = stage.camera.getWorldDirection(new THREE.Vector3());
      const depth = stage.controls.target.clone().sub(stage.camera.position).dot(forward);
      point = ray.ray.at(depth / Math.max(ray.ray.direction.dot(forward), 1e-3), new THREE.Vector3());
    }
    this.ask({ of: 'point', point: point.toArray() });
  }

  /** The particle drawn nearest to a point of the canvas (`x`, `y` from its top left), within
   * `PARTICLE_PICK_PX` and nearer to the camera than `before`, or null. */
  private particleAt(x: number, y: number, rect: DOMRect, before: number): THREE.Vector3 | null {
    const camera = this.runtime.stage.camera;
    const positions = this.runtime.positions();
    const p = new THREE.Vector3();
    let best: THREE.Vector3 | null = null;
    let bestSquared = PARTICLE_PICK_PX ** 2;
    for (let i = 0; i < positions.length; i += 3) {
      p.set(positions[i], positions[i + 1], positions[i + 2]);
      if (p.distanceTo(camera.position) >= before) continue;
      const s = p.clone().project(camera);
      if (s.z < -1 || s.z > 1) continue;
      const squared = (((s.x + 1) / 2) * rect.width - x) ** 2 + (((1 - s.y) / 2) * rect.height - y) ** 2;
      if (squared < bestSquared) [best, bestSquared] = [new THREE.Vector3(positions[i], positions[i + 1], positions[i + 2]), squared];
    }
    return best;
  }

  /** Inspects the scene's object `index` as it flies. */
  inspectObject(index: number): void {
    this.setActive(true);
    this.ask({ of: 'object', index });
  }

  /** A step went by: a flying object is asked about again, every `REASK_MS` at most. */
  stepped(): void {
    if (this.asked?.of === 'object' && !this.inFlight && performance.now() - this.lastAsked >= REASK_MS) void this.ask(this.asked);
  }

  /** A new scene runs: what was inspected is asked about again in it. */
  loaded(): void {
    if (this.asked) void this.ask(this.asked);
  }

  private async ask(asked: Asked): Promise<void> {
    this.setActive(true);
    this.asked = asked;
    const sequence = ++this.sequence;
    let question: Question = asked;
    if (asked.of === 'object') {
      const body = this.runtime.objects.bodyOf(asked.index);
      if (body < 0) {
        this.card.say('That object is not in the scene any more. Click another one, or a point.');
        this.view.clear();
        this.runtime.stage.invalidate();
        return;
      }
      question = { of: 'object', index: body };
    }
    this.inFlight = true;
    this.lastAsked = performance.now();
    try {
      const answer = await this.runtime.explain(question);
      if (sequence !== this.sequence) return;
      this.answer = answer;
      this.step = this.runtime.stats()?.steps ?? 0;
      if (answer === null) {
        this.card.say('That object is not in the scene any more. Click another one, or a point.');
        this.view.clear();
        this.runtime.stage.invalidate();
      }
      this.draw();
    } catch (error) {
      if (sequence === this.sequence) this.card.say(`Could not inspect it: ${reasonOf(error)}.`);
    } finally {
      this.inFlight = false;
    }
  }

  /** Draws the answer held, to a scale fitted to the camera's distance now. */
  private draw(): void {
    const a = this.answer;
    if (!a) return;
    const at = 'point' in a ? a.point : a.position;
    const reach = ARROW_REACH * this.runtime.stage.camera.position.distanceTo(new THREE.Vector3(...at));
    const accelerations: V3[] =
      'point' in a
        ? [a.resultant, ...a.fields.map((f) => f.acceleration), ...a.trees.map((t) => t.force)]
        : [a.resultant, a.thrust, ...a.fields.map((f) => f.acceleration), ...a.hits.map((h) => h.force)];
    const scale = inspectScale(Math.max(...accelerations.map((v) => Math.hypot(...v))), reach);
    if ('point' in a) {
      this.view.showPoint(a, scale, this.card.level);
      this.card.showPoint(a, scale, this.step);
    } else {
      this.view.showBody(a, scale);
      this.card.showBody(a, scale, this.step);
    }
    this.runtime.stage.invalidate();
  }

  /** The middle of the part of the canvas the card does not cover, from -1 to 1 across and up
   * (the card is beside the view on a desktop, below or above it on a phone). */
  private freeCentre(): THREE.Vector2 {
    const canvas = this.runtime.stage.renderer.domElement.getBoundingClientRect();
    const card = this.card.element.getBoundingClientRect();
    const beside = card.height > canvas.height / 2;
    const above = card.top > (canvas.top + canvas.bottom) / 2;
    const [left, top, right, bottom] = beside
      ? [canvas.left, canvas.top, card.left, canvas.bottom]
      : above
        ? [canvas.left, canvas.top, canvas.right, card.top]
        : [canvas.left, card.bottom, canvas.right, canvas.bottom];
    const x = ((left + right) / 2 - canvas.left) / canvas.width;
    const y = ((top + bottom) / 2 - canvas.top) / canvas.height;
    return new THREE.Vector2(2 * x - 1, 1 - 2 * y);
  }

  /** The camera near what is inspected: a few leaves' widths from a point (turnable there), or
   * riding behind a flying object. */
  private goCloser(): void {
    const a = this.answer;
    if (!a) return;
    let camera: Camera;
    if ('point' in a) {
      const leaf = Math.min(...a.trees.map((t) => t.leaf.size), Infinity);
      const distance = Math.max(NEAREST, Number.isFinite(leaf) ? LEAVES_AWAY * leaf : NEAREST);
      const stage = this.runtime.stage;
      const point = new THREE.Vector3(...a.point);
      const back = stage.camera.position.clone().sub(point).normalize();
      // Looking past the point so that it shows in the middle of what the card leaves free.
      const free = this.freeCentre();
      const halfHeight = distance * Math.tan(THREE.MathUtils.degToRad(stage.camera.fov) / 2);
      const right = new THREE.Vector3(0, 1, 0).cross(back).normalize();
      const up = back.clone().cross(right);
      const target = point
        .clone()
        .addScaledVector(right, -free.x * halfHeight * stage.camera.aspect)
        .addScaledVector(up, -free.y * halfHeight);
      camera = { kind: 'orbit', position: target.clone().addScaledVector(back, distance).toArray(), target: target.toArray() };
      this.runtime.setCamera(camera, 'adopt');
      stage.look(camera.position, camera.target);
    } else {
      camera = { kind: 'follow', object: a.object };
      this.runtime.setCamera(camera, 'adopt');
    }
    this.cameraChanged(camera);
    this.draw();
  }
}
