// The transform gizmo (three.js TransformControls) on the selected field box, emitter ball or
// object. It moves a stand-in; when a drag ends, the stand-in's transform becomes a scene edit.
import * as THREE from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import type { Scene } from '../engine/schema';
import type { Stage } from '../view3d/stage';
import { setBall, setPose, setRegion, type Edit, type Selection } from './operations';

export type GizmoMode = 'translate' | 'rotate' | 'scale';

export class Gizmo {
  private readonly controls: TransformControls;
  private readonly proxy = new THREE.Object3D();
  private selection: Selection | null = null;
  private scene: Scene | null = null;
  /** The stand-in's scale when it was shown: what a drag's new one is weighed against. */
  private readonly before = new THREE.Vector3(1, 1, 1);

  /** The stand-in's transform when a handle was pressed: a press let go without a move is no
   * edit (on a flying object it would have made where it is its start). */
  private readonly pressed = new THREE.Matrix4();
  /** The drawn mesh of the selected object while it flies, which the gizmo stays on. */
  private flying: THREE.Object3D | null = null;

  constructor(
    private readonly stage: Stage,
    private readonly commit: (edit: Edit) => void,
    /** The drawn mesh of object `index` if it moves, else null. */
    private readonly flyingMesh: (index: number) => THREE.Object3D | null,
  ) {
    this.controls = new TransformControls(stage.camera, stage.renderer.domElement);
    stage.scene.add(this.proxy, this.controls.getHelper());
    // On a moving object where it has flown to, not where it started (it sat out of the follow
    // camera's view): a drag puts the object there, to fly on from where it is dropped.
    stage.beforeDraw.add(() => {
      if (!this.flying || this.controls.dragging) return;
      this.proxy.position.copy(this.flying.position);
      this.proxy.quaternion.copy(this.flying.quaternion);
    });
    // Its handles light up under the pointer and follow a drag: each is a change to draw.
    this.controls.addEventListener('change', () => stage.invalidate());
    // The orbit controls let go while a handle is dragged, and come back as they were (off
    // while the camera rides or is held).
    let turnable = true;
    this.controls.addEventListener('dragging-changed', (e) => {
      if (e.value) turnable = stage.controls.enabled;
      stage.controls.enabled = !e.value && turnable;
      const now = new THREE.Matrix4().compose(this.proxy.position, this.proxy.quaternion, this.proxy.scale);
      if (e.value) this.pressed.copy(now);
      else if (!this.pressed.equals(now)) this.finish();
    });
  }

  /** Whether the pointer is over one of the gizmo's handles (so no label covers them). */
  get hovered(): boolean {
    return this.controls.axis !== null;
  }

  /** Whether a gizmo handle is being dragged (so a click is not a pick). */
  get dragging(): boolean {
    return this.controls.dragging;
  }

  show(scene: Scene, selection: Selection | null, mode: GizmoMode): void {
    this.scene = scene;
    this.selection = selection;
    const p = this.proxy;
    p.position.set(0, 0, 0);
    p.quaternion.identity();
    p.scale.set(1, 1, 1);
    let movable = selection !== null;
    this.flying = null;
    if (selection?.kind === 'field') {
      const region = scene.fields[selection.index].region;
      if (region) {
        const [min, max] = [new THREE.Vector3(...region.min), new THREE.Vector3(...region.max)];
        p.position.copy(min).add(max).multiplyScalar(0.5);
        p.scale.copy(max).sub(min);
      } else {
        movable = false;
      }
    } else if (selection?.kind === 'emitter') {
      const shape = scene.emitters[selection.index].shape;
      if (shape.kind === 'ball') {
        p.position.set(...shape.center);
        p.scale.setScalar(shape.radius);
      } else {
        movable = false;
      }
    } else if (selection?.kind === 'object') {
      const o = scene.objects[selection.index];
      p.position.set(...o.position);
      p.quaternion.set(...o.rotation);
      p.scale.setScalar(o.scale);
      this.flying = this.flyingMesh(selection.index);
    }
    this.before.copy(p.scale);
    // A box is not turned, and a ball has one radius: rotating them means nothing.
    const fits = mode !== 'rotate' || selection?.kind === 'object';
    if (movable && fits) {
      this.controls.setMode(mode);
      this.controls.attach(p);
    } else {
      this.controls.detach();
    }
    this.stage.invalidate();
  }

  private finish(): void {
    const { selection } = this;
    if (!this.scene || !selection) return;
    const p = this.proxy;
    const v = (x: THREE.Vector3): [number, number, number] => [x.x, x.y, x.z];
    const before = this.before;
    if (selection.kind === 'field') {
      const side = (k: 'x' | 'y' | 'z') => Math.max(p.scale[k], before[k] / MOST_SHRUNK);
      const half = new THREE.Vector3(side('x'), side('y'), side('z')).multiplyScalar(0.5);
      const [min, max] = [v(p.position.clone().sub(half)), v(p.position.clone().add(half))];
      this.commit((latest) => setRegion(latest, selection.index, min, max));
    } else if (selection.kind === 'emitter') {
      const radius = oneScale(before.x, p.scale);
      const center = v(p.position);
      this.commit((latest) => setBall(latest, selection.index, center, radius));
    } else {
      const q = p.quaternion;
      const scale = oneScale(before.x, p.scale);
      const [position, rotation]: [[number, number, number], [number, number, number, number]] = [v(p.position), [q.x, q.y, q.z, q.w]];
      this.commit((latest) => setPose(latest, selection.index, position, rotation, scale));
    }
  }
}

/** The most a drag of the gizmo shrinks a side, a radius or a scale at once: a drag past the
 * middle turns the stand-in's scale negative, and a box of no thickness acts on nothing. */
const MOST_SHRUNK = 20;

/** The one scale of a ball or an object from the stand-in's three after a drag, which changed
 * one of them (an axis's handle) or all alike (the middle one): the one that changed most, up or
 * down (the largest, as it was, let a drag only ever enlarge), and no less than `before /
 * MOST_SHRUNK`, to three significant figures. */
function oneScale(before: number, after: THREE.Vector3): number {
  const changed = [after.x, after.y, after.z].reduce((a, b) => (Math.abs(b - before) > Math.abs(a - before) ? b : a));
  // To three figures, as a person would set it: the panel showed 26.296537.
  return Number(Math.max(changed, before / MOST_SHRUNK).toPrecision(3));
}
