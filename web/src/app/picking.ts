// Pointing at the scene: a click or tap on a field box, an emitter ball or an object selects it
// (in inspect mode it asks why things move there instead), the mouse resting on one says what it
// is, and Delete removes what is selected.
import * as THREE from 'three';
import type { Gizmo } from '../edit/gizmo';
import { remove, type Edit, type Selection } from '../edit/operations';
import type { Runtime } from '../runtime/runtime';
import { describe } from '../ui/describe';
import type { Tooltip } from '../ui/tooltip';
import type { EmitterView } from '../view3d/emitters';
import type { Inspecting } from './inspecting';

/** A press that moves further than this (pixels) is a drag of the camera, not a click. */
const CLICK_SLOP_PX = 4;

/** Field boxes are picked by their edges and arrows: a line within this many pixels. */
const LINE_PICK_PX = 6;

/** What picking needs of the page: what can be picked, and the selection it changes. */
export interface PickingHost {
  runtime: Runtime;
  /** The element the canvas and the label sit in. */
  stage: HTMLElement;
  tooltip: Tooltip;
  emitters: EmitterView;
  /** A press that ends a drag of the gizmo selects nothing; a handle under the mouse has no
   * label over it. */
  gizmo: Pick<Gizmo, 'dragging' | 'hovered'>;
  inspecting: Pick<Inspecting, 'active' | 'pick'>;
  selected(): Selection | null;
  select(selection: Selection | null): void;
  commit(edit: Edit): Promise<void>;
}

export class Picking {
  private readonly runtime: Runtime;

  constructor(private readonly host: PickingHost) {
    this.runtime = host.runtime;
    this.wirePointer();
    this.wireDelete();
  }

  /** The field box, emitter ball or object under a point of the canvas (client coordinates). */
  pick(clientX: number, clientY: number): Selection | null {
    const stage = this.runtime.stage;
    const rect = stage.renderer.domElement.getBoundingClientRect();
    const pointer = new THREE.Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    stage.updateMatrices();
    ray.setFromCamera(pointer, stage.camera);
    ray.params.Line.threshold = (LINE_PICK_PX / rect.height) * stage.camera.position.distanceTo(stage.controls.target);
    const { objects, fields, view } = this.runtime;
    const pickable = [objects.group, this.host.emitters.group, ...(view.fields ? [fields.group] : [])];
    for (const hit of ray.intersectObjects(pickable, true)) {
      const d = hit.object.userData;
      if (d.object !== undefined) return { kind: 'object', index: d.object };
      if (d.emitter !== undefined) return { kind: 'emitter', index: d.emitter };
      if (d.field !== undefined) return { kind: 'field', index: d.field };
    }
    return null;
  }

  private wirePointer(): void {
    const { tooltip, inspecting } = this.host;
    const canvas = this.runtime.stage.renderer.domElement;
    let down: { x: number; y: number } | null = null;
    // A press puts the label away until the mouse moves on: it covered the gizmo's handles and
    // the inspector's card that the press brought.
    let quiet = false;
    canvas.addEventListener('pointerdown', (e) => {
      down = { x: e.clientX, y: e.clientY };
      quiet = true;
      tooltip.hide();
    });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || this.host.gizmo.dragging || Math.hypot(e.clientX - down.x, e.clientY - down.y) > CLICK_SLOP_PX) return;
      // In inspect mode a click asks why things move there, and selects nothing.
      if (inspecting.active) {
        inspecting.pick(e.clientX, e.clientY);
        return;
      }
      const picked = this.pick(e.clientX, e.clientY);
      const scene = this.runtime.scene();
      // A field acting everywhere has no box of its own to move: it is named, not selected.
      if (picked && scene && (picked.kind !== 'field' || scene.fields[picked.index]?.region)) this.host.select(picked);
      // A touch has no hover: the label comes with the tap.
      if (picked && scene && e.pointerType !== 'mouse') this.showLabel(picked, e.clientX, e.clientY);
    });
    // The mouse is picked under at most once a frame, at where it last was.
    let pending: PointerEvent | null = null;
    canvas.addEventListener('pointermove', (e) => {
      if (e.pointerType !== 'mouse' || e.buttons !== 0) {
        tooltip.hide();
        return;
      }
      if (pending === null) {
        requestAnimationFrame(() => {
          const last = pending!;
          pending = null;
          if (quiet && down && Math.hypot(last.clientX - down.x, last.clientY - down.y) <= CLICK_SLOP_PX) return;
          quiet = false;
          const picked = this.host.gizmo.hovered ? null : this.pick(last.clientX, last.clientY);
          if (picked) this.showLabel(picked, last.clientX, last.clientY);
          else tooltip.hide();
        });
      }
      pending = e;
    });
    canvas.addEventListener('pointerleave', () => tooltip.hide());
  }

  /** Says what `picked` is, next to the point (client coordinates) it was found at. */
  private showLabel(picked: Selection, clientX: number, clientY: number): void {
    const scene = this.runtime.scene();
    const rect = this.host.stage.getBoundingClientRect();
    if (scene) this.host.tooltip.show(describe(scene, picked), clientX - rect.left, clientY - rect.top);
  }

  /** Delete removes the selected item, unless the key is typed into a field. */
  private wireDelete(): void {
    window.addEventListener('keydown', (e) => {
      if ((e.target as HTMLElement).closest('input, textarea, select')) return;
      const selected = this.host.selected();
      if (e.key.toLowerCase() === 'delete' && selected) {
        e.preventDefault();
        this.host.select(null);
        void this.host.commit((latest) => remove(latest, selected, this.runtime.pose()));
      }
    });
  }
}
