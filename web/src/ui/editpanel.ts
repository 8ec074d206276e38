// The panel's Edit folder: pick an item (field, emitter, object), add or delete items, choose
// the gizmo's mode, and edit the picked item's numbers. Every change is a new scene handed to
// `commit`; the folder shows whatever scene runs.
import type GUI from 'lil-gui';
import type { FieldKind, Scene } from '../engine/schema';
import type { GizmoMode } from '../edit/gizmo';
import * as edit from '../edit/operations';
import type { Edit, Selection } from '../edit/operations';
import type { Pose } from '../runtime/runtime';
import { LogSlider } from './logslider';
import { display } from './typing';

/** Shows emitter `index`'s count of `scene` on `slider`, which then takes no more than the other
 * emitters leave of the `most` particles the core takes in all. */
export function showParticles(slider: LogSlider, scene: Scene, index: number, most: number): void {
  const others = scene.emitters.reduce((sum, e, i) => (i === index ? sum : sum + e.count), 0);
  const clouds = scene.emitters.length === 2 ? 'the other cloud has' : 'the other clouds have';
  slider.cap(most - others, `${clouds} ${others.toLocaleString('en')} of the ${most.toLocaleString('en')} a scene may have`);
  slider.set(scene.emitters[index].count);
}

export interface EditHandlers {
  commit: (edit: Edit) => void;
  select: (selection: Selection | null) => void;
  mode: (mode: GizmoMode) => void;
  /** Where a new item goes: the point the camera looks at, on the ground. */
  target: () => [number, number, number];
  /** The box around each object as placed now: a new emitter is raised clear of them. */
  obstacles: () => edit.Box[];
  /** The box of a field that stops acting everywhere: the scene's box. */
  sceneBox: () => { min: [number, number, number]; max: [number, number, number] };
  /** Where the camera is now, for a camera whose object is deleted. */
  pose: () => Pose;
  /** Show what moves the scene's object `index` (the inspector). */
  inspect: (index: number) => void;
}

const NONE = '(nothing selected)';

/** Shows a newer scene's numbers in the controls made for an item. */
type Refresh = (scene: Scene) => void;

/** Which controls an item's details have: the same key, the same controls, to be refreshed. */
function detailsKey(scene: Scene, s: Selection): string {
  const variant =
    s.kind === 'field' ? String(scene.fields[s.index].region === null) : s.kind === 'emitter' ? scene.emitters[s.index].shape.kind : '';
  return `${s.kind} ${s.index} ${variant}`;
}

/** A control's name as the panel shows it (a lil-gui row's, or a folder's title). */
function nameOf(element: HTMLElement): string | null {
  const row = element.closest('.lil-controller');
  return (row?.querySelector('.lil-name') ?? element).textContent;
}

export class EditPanel {
  private scene: Scene | null = null;
  private selection: Selection | null = null;
  private readonly state = { picked: NONE, mode: 'translate' as GizmoMode };
  private picker: ReturnType<GUI['add']>;
  /** Disabled while nothing is selected: it would delete nothing. */
  private readonly remover: ReturnType<GUI['add']>;
  private details: GUI;
  /** The item the details show, and how to show a newer scene's numbers in them. */
  private shown: { key: string; refresh: Refresh } | null = null;

  /** `fewest` and `most`: the range of an emitter's particle count. */
  constructor(
    private readonly folder: GUI,
    private readonly on: EditHandlers,
    private readonly fewest: number,
    private readonly most: number,
  ) {
    this.picker = folder.add(this.state, 'picked', [NONE]).name('Selected');
    // Its labels are long: the chosen one wraps rather than being cut (style.css).
    this.picker.domElement.classList.add('wrapping-menu');
    folder
      .add(this.state, 'mode', { Move: 'translate', Rotate: 'rotate', Resize: 'scale' })
      .name('Gizmo')
      .onChange((m: GizmoMode) => on.mode(m));
    const adds: Record<string, () => void> = {};
    for (const kind of ['gravity', 'wind', 'drive'] as FieldKind[]) {
      adds[kind] = () => {
        const at = this.lifted(8);
        this.addAndSelect((latest) => edit.addField(latest, kind, at, 16), 'field');
      };
    }
    adds.emitter = () => {
      const at = edit.clearAbove(this.lifted(8), edit.EMITTER_RADIUS, on.obstacles());
      this.addAndSelect((latest) => edit.addEmitter(latest, at), 'emitter');
    };
    adds.remove = () => {
      const selected = this.selection;
      if (!selected) return;
      this.setSelection(null);
      on.commit((latest) => edit.remove(latest, selected, this.on.pose()));
    };
    folder.add(adds, 'gravity').name('Add a gravity field');
    folder.add(adds, 'wind').name('Add a wind field');
    folder.add(adds, 'drive').name('Add a driving field');
    folder.add(adds, 'emitter').name('Add an emitter');
    this.remover = folder.add(adds, 'remove').name('Delete the selected item').disable();
    this.details = folder.addFolder('Selected item');
  }

  private lifted(height: number): [number, number, number] {
    const [x, y, z] = this.on.target();
    return [x, y + height, z];
  }

  /** Adds an item and selects it: the last of its kind in the scene the edit makes. */
  private addAndSelect(add: Edit, kind: Selection['kind']): void {
    this.on.commit((latest) => {
      const scene = add(latest);
      const count = kind === 'field' ? scene.fields.length : kind === 'emitter' ? scene.emitters.length : scene.objects.length;
      this.selection = { kind, index: count - 1 };
      return scene;
    });
  }

  get selected(): Selection | null {
    return this.selection;
  }

  setSelection(selection: Selection | null): void {
    this.selection = selection;
    this.render();
    this.on.select(selection);
  }

  /** Shows the scene that runs now, keeping the selection when it still exists. */
  show(scene: Scene): void {
    this.scene = scene;
    const s = this.selection;
    const exists = s && (s.kind === 'field' ? scene.fields : s.kind === 'emitter' ? scene.emitters : scene.objects)[s.index];
    if (!exists) this.selection = null;
    this.render();
    this.on.select(this.selection);
  }

  /** The item's place as numbers, for moving it without the gizmo (by keyboard, or exactly):
   * none for a field that acts everywhere. */
  private position(at: [number, number, number], s: Selection): Refresh {
    const p = { x: at[0], up: at[1], z: at[2] };
    // The numbers as typed now: the edit is made later, in its turn, when a newer scene may have
    // shown its own in `p`.
    const place = () => {
      const at: [number, number, number] = [p.x, p.up, p.z];
      this.on.commit((latest) => edit.moveTo(latest, s, at));
    };
    this.details.add(p, 'x').name('Position x').onFinishChange(place);
    this.details.add(p, 'up').name('Position up').onFinishChange(place);
    this.details.add(p, 'z').name('Position z').onFinishChange(place);
    return (scene) => {
      const now = edit.whereIs(scene, s);
      if (now) [p.x, p.up, p.z] = now;
    };
  }

  private render(): void {
    const scene = this.scene;
    if (!scene) return;
    // What has the keyboard in the folder, by its name: rebuilt, the control of that name
    // takes it back (it fell to the page, and the next key went nowhere).
    const focused = document.activeElement instanceof HTMLElement && this.folder.domElement.contains(document.activeElement);
    const name = focused ? nameOf(document.activeElement as HTMLElement) : null;
    const all = edit.items(scene);
    const labels = all.map((s) => edit.label(scene, s));
    const options = [NONE, ...labels];
    this.state.picked = this.selection ? edit.label(scene, this.selection) : NONE;
    this.remover.enable(this.selection !== null);
    this.picker.options(options).onChange((picked: string) => {
      const i = labels.indexOf(picked);
      this.setSelection(i >= 0 ? all[i] : null);
    });
    this.picker.name('Selected');
    const shown = this.shown;
    const s = this.selection;
    const key = s && detailsKey(scene, s);
    if (shown && key !== null && shown.key === key) {
      // The same item's numbers, shown in the same controls: a field being typed in keeps what
      // is typed (`display`).
      shown.refresh(scene);
      for (const c of this.details.controllersRecursive()) display(c);
    } else {
      this.details.destroy();
      this.details = this.folder.addFolder('Selected item');
      this.shown = s && key !== null ? { key, refresh: this.build(scene, s) } : null;
      if (!s) this.details.hide();
    }
    // A control greyed while it has the keyboard keeps it only until the browser's next look.
    const active = document.activeElement;
    if (name !== null && (!this.folder.domElement.contains(active) || active?.hasAttribute('disabled'))) {
      const controls = [...this.folder.domElement.querySelectorAll<HTMLElement>('input, select, button')];
      const again = controls.find((e) => nameOf(e) === name && !e.hasAttribute('disabled'));
      // One that is gone or greyed (Delete, once its item is): the menu of what to select.
      (again ?? this.picker.domElement.querySelector('select'))?.focus({ preventScroll: true });
    }
  }

  /** The selected item's controls, in `details`; what shows a newer scene's numbers in them. */
  private build(scene: Scene, s: Selection): Refresh {
    const commit = this.on.commit;
    const at = edit.whereIs(scene, s);
    const refreshes: Refresh[] = at ? [this.position(at, s)] : [];
    if (s.kind === 'field') {
      const f = scene.fields[s.index];
      const a = { x: f.acceleration[0], y: f.acceleration[1], z: f.acceleration[2], everywhere: f.region === null };
      const set = () => {
        const acceleration: [number, number, number] = [a.x, a.y, a.z];
        commit((latest) => edit.setAcceleration(latest, s.index, acceleration));
      };
      this.details.add(a, 'x').name('Acceleration x').onFinishChange(set);
      this.details.add(a, 'y').name('Acceleration y').onFinishChange(set);
      this.details.add(a, 'z').name('Acceleration z').onFinishChange(set);
      this.details
        .add(a, 'everywhere')
        .name('Acts everywhere')
        .onChange((v: boolean) => {
          const box = this.on.sceneBox();
          commit((latest) => edit.setEverywhere(latest, s.index, v, box));
        });
      refreshes.push((scene) => {
        const f = scene.fields[s.index];
        [a.x, a.y, a.z] = f.acceleration;
        a.everywhere = f.region === null;
      });
    } else if (s.kind === 'emitter') {
      const e = scene.emitters[s.index];
      const count = new LogSlider(this.details, 'Particles of this emitter', this.fewest, this.most, (v) =>
        commit((latest) => edit.setCount(latest, s.index, v)),
      );
      showParticles(count, scene, s.index, this.most);
      refreshes.push((scene) => showParticles(count, scene, s.index, this.most));
      if (e.shape.kind === 'ball') {
        const n = { radius: e.shape.radius };
        this.details
          .add(n, 'radius', 0.5, 40, 0.1)
          .name('Radius')
          .onFinishChange((v: number) => commit((latest) => edit.setRadius(latest, s.index, v)));
        refreshes.push((scene) => {
          const shape = scene.emitters[s.index].shape;
          if (shape.kind === 'ball') n.radius = shape.radius;
        });
      }
    } else {
      const o = scene.objects[s.index];
      const n = { moving: o.moving };
      this.details
        .add(n, 'moving')
        .name('Moving')
        .onChange((v: boolean) => {
          commit((latest) => ({ ...latest, objects: latest.objects.map((x, i) => (i === s.index ? { ...x, moving: v } : x)) }));
        });
      const scale = new LogSlider(this.details, 'Scale', 0.01, 100, (v) => commit((latest) => edit.setScale(latest, s.index, v)), false);
      scale.set(o.scale);
      const turn = { heading: Number(edit.headingOf(o.rotation).toFixed(1)) };
      this.details
        .add(turn, 'heading', -180, 180, 1)
        .name('Heading (degrees)')
        .onFinishChange((v: number) => commit((latest) => edit.setHeading(latest, s.index, v)));
      this.details.add({ inspect: () => this.on.inspect(s.index) }, 'inspect').name('Inspect its forces');
      refreshes.push((scene) => {
        const o = scene.objects[s.index];
        n.moving = o.moving;
        scale.set(o.scale);
        turn.heading = Number(edit.headingOf(o.rotation).toFixed(1));
      });
    }
    return (scene) => {
      for (const r of refreshes) r(scene);
    };
  }
}
