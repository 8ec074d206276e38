// The full app: a Runtime with its chrome (panel, stats, messages, toolbar), editing with undo
// and redo, the scene kept in localStorage and shared by link, and models the user brings.
import * as THREE from 'three';
import type { Camera, Scene } from '../engine/schema';
import { MAX_OVERLAY_LEAVES } from '../engine/views';
import { Gizmo, type GizmoMode } from '../edit/gizmo';
import { History } from '../edit/history';
import { remove, type Edit, type Selection } from '../edit/operations';
import { fetchModel, loadSceneText } from '../embed/scene-source';
import { Runtime, type CameraOnLoad, type ShownStats } from '../runtime/runtime';
import { decodeFragment, encodeScene, LinkError } from '../share/link';
import { setSceneAside, REFUSED_KEY, savedScene, saveScene } from '../share/storage';
import { Messages, Progress } from '../ui/messages';
import { Panel } from '../ui/panel';
import { StatsPanel } from '../ui/stats';
import { EmitterView } from '../view3d/emitters';
import { objectName, placeModel, uniqueMeshName, type ModelOptions } from './models';

export class App {
  readonly runtime: Runtime;
  readonly messages: Messages;
  readonly emitters: EmitterView;
  private readonly progress: Progress;
  private readonly statsPanel: StatsPanel;
  private readonly panel: Panel;
  private readonly gizmo: Gizmo;
  private readonly history = new History();
  private gizmoMode: GizmoMode = 'translate';
  private presets: [string, Scene][] = [];
  private busy = false;
  /** Edits are applied one after another, each to the scene the one before it made. */
  private queue: Promise<unknown> = Promise.resolve();
  readonly modelOptions: ModelOptions = { moving: false, tessellate: true, edgeFraction: 0.1 };
  /** How long the last model took to come in: read and import, then build its field. */
  lastModel: { importMs: number; fieldMs: number; doneAt: number } | null = null;

  constructor(private readonly root: HTMLElement) {
    this.messages = new Messages(root);
    this.progress = new Progress(root);
    this.statsPanel = new StatsPanel(root.querySelector<HTMLElement>('.stats-box')!);
    this.runtime = new Runtime(root.querySelector<HTMLElement>('.viewport')!, {
      loaded: (scene, loaded) => {
        this.panel.show(scene);
        this.panel.showCamera(this.runtime.camera().kind);
        this.emitters.update(scene.emitters);
        this.keep();
        if (loaded.leftOut.length > 0) {
          // Said as loudly as an error: part of the scene is missing.
          this.messages.error(
            `Left out: ${loaded.leftOut.join(', ')}. A model added from a file cannot travel in a link or survive a reload; add it again.`,
          );
        }
      },
      stats: (stats: ShownStats) => this.statsPanel.show(stats),
      progress: (f) => (f === null ? this.progress.done() : this.progress.update('Building the octree fields', f)),
      restarted: (reason) => this.messages.error(`The engine stopped (${reason}) and was restarted with the last good scene.`),
    });
    this.emitters = new EmitterView(this.runtime.stage.scene);
    this.gizmo = new Gizmo(this.runtime.stage, (edit) => void this.commit(edit));
    this.panel = new Panel(root.querySelector<HTMLElement>('.panel')!, this.runtime.view, this.modelOptions, {
      view: () => {
        this.runtime.applyView();
        const v = this.runtime.view;
        if ((v.boxes || v.arrows) && this.runtime.overlayTooLarge) {
          this.messages.info(`This octree has too many leaves to draw (more than ${MAX_OVERLAY_LEAVES.toLocaleString('en')}): raise N or lower the depth to see it.`);
        }
      },
      preset: (name) => void this.loadPreset(name),
      addModel: () => root.querySelector<HTMLInputElement>('input[type=file]')!.click(),
      addModelUrl: () => {
        const url = window.prompt('The address of a .glb (same site, or one that allows it):');
        if (url) void this.addModelFromUrl(url.trim());
      },
      commit: (edit) => void this.commit(edit),
      select: (selection) => this.showGizmo(selection),
      mode: (mode) => {
        this.gizmoMode = mode;
        this.showGizmo(this.panel.edit.selected);
      },
      target: () => this.runtime.groundUnderTarget(),
      pose: () => this.runtime.pose(),
      camera: (kind) => this.chooseCamera(kind),
      sceneBox: () => {
        const box = this.runtime.terrain.bounds().expandByVector(new THREE.Vector3(0, 20, 0));
        return { min: box.min.toArray(), max: box.max.toArray() };
      },
    });
    // The camera as the user left it is kept with the scene, for the next visit.
    window.addEventListener('pagehide', () => this.keep());
    this.wireToolbar();
    this.wireKeys();
    this.wirePicking();
    this.wireModels();
  }

  /** Keeps the scene, and the camera as it is now, in the browser's storage. */
  private keep(): void {
    const scene = this.runtime.scene();
    if (scene) saveScene(JSON.stringify(scene));
  }

  /** The panel's camera menu: follow the selected object, else the first moving one; or stay
   * where the camera is, turnable by the user or fixed. */
  private chooseCamera(kind: Camera['kind']): void {
    const scene = this.runtime.scene();
    if (!scene) return;
    if (kind !== 'follow') {
      this.runtime.setCamera({ kind, ...this.runtime.pose() }, false);
      return;
    }
    const selected = this.panel.edit.selected;
    const object = selected?.kind === 'object' ? selected.index : scene.objects.findIndex((o) => o.moving);
    if (object < 0 || !this.runtime.objects.mesh(object)) {
      this.messages.info('There is no moving object to follow: select an object to follow it.');
      this.panel.showCamera(this.runtime.camera().kind);
      return;
    }
    this.runtime.setCamera({ kind: 'follow', object });
  }

  /** Starts with the scene of the link, else the one kept from last time, else the cloud demo;
   * a link pasted into the address bar of the open page later is opened too. */
  async start(): Promise<void> {
    window.addEventListener('hashchange', () => void this.openLink());
    this.presets = await this.runtime.presets();
    if (await this.openLink()) return;
    const kept = savedScene();
    if (kept !== null) {
      try {
        await loadSceneText(this.runtime, kept, (m) => this.messages.error(m));
        return;
      } catch (error) {
        setSceneAside();
        const why = error instanceof Error ? error.message : String(error);
        this.messages.error(`Your last scene could not be opened (${why}), so the demo runs; it is kept in this browser's storage as "${REFUSED_KEY}".`);
      }
    }
    await this.runtime.load(this.presets[0][1], false, 'move');
  }

  /** Opens the scene in the URL's fragment, if there is one, as an undoable step; false if
   * none could be opened (the scene that ran before stays). */
  private async openLink(): Promise<boolean> {
    const kept = 'Here is your last scene instead.';
    const report = (m: string) => this.messages.error(m);
    let linked: string | null = null;
    try {
      linked = decodeFragment(location.hash);
    } catch (error) {
      this.messages.error(`This link could not be opened: ${error instanceof LinkError ? error.message : String(error)}. ${kept}`);
      return false;
    }
    if (linked === null) return false;
    const text = linked;
    return this.serialized(async () => {
      const before = this.runtime.scene();
      try {
        await loadSceneText(this.runtime, text, report);
        if (before) this.history.push(before);
        this.updateUndo();
        // From here on the scene is the user's, kept in storage: later reloads show their edits.
        history.replaceState(null, '', location.pathname + location.search);
        return true;
      } catch (error) {
        this.messages.error(`This link could not be opened: ${error instanceof Error ? error.message : String(error)}. ${kept}`);
        return false;
      }
    });
  }

  /** Runs `task` after every change of scene asked for before it has finished: edits, undo and
   * redo, reset and opened links each start from the scene the one before them left. */
  private serialized<T>(task: () => Promise<T>): Promise<T> {
    const next = this.queue.then(task);
    this.queue = next.catch(() => undefined);
    return next;
  }

  /** An edit (a scene, or a change to make to the current one): applied if the engine accepts
   * it, and then undoable. The camera stays where it is unless `camera` says to `move` it
   * where the new scene's is. */
  commit(edit: Scene | Edit, camera: CameraOnLoad = 'adopt'): Promise<void> {
    return this.serialized(async () => {
      const before = this.runtime.scene();
      if (!before) return;
      try {
        await this.runtime.load(typeof edit === 'function' ? edit(before) : edit, false, camera);
        this.history.push(before);
        this.updateUndo();
      } catch (error) {
        this.refused(error);
      }
    });
  }

  private refused(error: unknown): void {
    this.messages.error(`Not applied: ${error instanceof Error ? error.message : String(error)}`);
    const current = this.runtime.scene();
    if (current) this.panel.show(current);
  }

  undo(): Promise<void> {
    return this.travel('undo');
  }

  redo(): Promise<void> {
    return this.travel('redo');
  }

  /** One step back or forward in the history, put back if the engine refuses it. */
  private travel(way: 'undo' | 'redo'): Promise<void> {
    return this.serialized(async () => {
      const current = this.runtime.scene();
      const target = current && (way === 'undo' ? this.history.undo(current) : this.history.redo(current));
      if (!current || !target) return;
      // Items are picked by index, which another scene may give to something else.
      this.panel.edit.setSelection(null);
      try {
        await this.runtime.load(target);
      } catch (error) {
        if (way === 'undo') this.history.revertUndo(target);
        else this.history.revertRedo(target);
        this.refused(error);
      }
      this.updateUndo();
    });
  }

  private updateUndo(): void {
    this.button('undo').disabled = !this.history.canUndo;
    this.button('redo').disabled = !this.history.canRedo;
  }

  async loadPreset(name: string): Promise<void> {
    const preset = this.presets.find(([n]) => n === name);
    if (!preset) return;
    await this.commit(preset[1], 'move');
  }

  /** The link that opens this scene as it is now. */
  link(): string {
    const scene = this.runtime.scene();
    return `${location.origin}${location.pathname}${scene ? encodeScene(scene) : ''}`;
  }

  /** HTML that embeds this scene in another page. */
  embedCode(): string {
    const scene = this.runtime.scene();
    const page = new URL('embed.html', location.href);
    return `<iframe src="${page.href}${scene ? encodeScene(scene) : ''}" width="640" height="400" style="border:0" loading="lazy" title="octofield scene"></iframe>`;
  }

  private button(action: string): HTMLButtonElement {
    return this.root.querySelector<HTMLButtonElement>(`[data-action=${action}]`)!;
  }

  setPlaying(playing: boolean): void {
    this.runtime.setPlaying(playing);
    this.button('play').textContent = playing ? 'Pause' : 'Play';
  }

  private wireToolbar(): void {
    const on = (action: string, f: () => void) => this.button(action).addEventListener('click', f);
    on('play', () => this.setPlaying(!this.runtime.isPlaying));
    on('step', () => {
      this.setPlaying(false);
      void this.runtime.step(1);
    });
    on('reset', () =>
      void this.serialized(async () => {
        const scene = this.runtime.scene();
        if (scene) await this.runtime.load(scene, true).catch((e: unknown) => this.refused(e));
      }),
    );
    on('undo', () => void this.undo());
    on('redo', () => void this.redo());
    const copy = (text: string, what: string) =>
      navigator.clipboard.writeText(text).then(
        () => this.messages.info(`${what} copied.`),
        () => this.messages.info(`Copy this ${what.toLowerCase()}: ${text}`),
      );
    on('link', () => void copy(this.link(), 'Link'));
    on('embed', () => void copy(this.embedCode(), 'Embed code'));
    this.updateUndo();
  }

  private wireKeys(): void {
    window.addEventListener('keydown', (e) => {
      const target = e.target as HTMLElement;
      if (target.closest('input, textarea, select')) return;
      const key = e.key.toLowerCase();
      if ((e.ctrlKey || e.metaKey) && key === 'z') {
        e.preventDefault();
        void (e.shiftKey ? this.redo() : this.undo());
      } else if ((e.ctrlKey || e.metaKey) && key === 'y') {
        e.preventDefault();
        void this.redo();
      } else if (key === 'delete' && this.panel.edit.selected) {
        e.preventDefault();
        const selected = this.panel.edit.selected;
        this.panel.edit.setSelection(null);
        void this.commit((latest) => remove(latest, selected, this.runtime.pose()));
      }
    });
  }

  private showGizmo(selection: Selection | null): void {
    const scene = this.runtime.scene();
    if (scene) this.gizmo.show(scene, selection, this.gizmoMode);
  }

  /** A click on a field box, an emitter ball or an object selects it. */
  private wirePicking(): void {
    const canvas = this.runtime.stage.renderer.domElement;
    let down: { x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (e) => (down = { x: e.clientX, y: e.clientY }));
    canvas.addEventListener('pointerup', (e) => {
      if (!down || this.gizmo.dragging || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4) return;
      const rect = canvas.getBoundingClientRect();
      const pointer = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
      const ray = new THREE.Raycaster();
      this.runtime.stage.updateMatrices();
      ray.setFromCamera(pointer, this.runtime.stage.camera);
      const pickable = [this.runtime.objects.group, this.emitters.group, ...(this.runtime.view.fields ? [this.runtime.fields.group] : [])];
      for (const hit of ray.intersectObjects(pickable, true)) {
        const d = hit.object.userData;
        const selection: Selection | null =
          d.object !== undefined ? { kind: 'object', index: d.object }
          : d.emitter !== undefined ? { kind: 'emitter', index: d.emitter }
          : d.field !== undefined && this.runtime.scene()?.fields[d.field]?.region ? { kind: 'field', index: d.field }
          : null;
        if (selection) {
          this.panel.edit.setSelection(selection);
          return;
        }
      }
    });
  }

  /** Adds a .glb or .gltf file to the scene as an object; on any failure the scene is kept. */
  async addModel(file: Blob, fileName: string, url: string | null = null): Promise<void> {
    const current = this.runtime.scene();
    if (!current || this.busy) return;
    const display = objectName(fileName);
    this.busy = true;
    const meshName = uniqueMeshName(current, display, (name) => this.runtime.engine.importedFrom(name) !== undefined);
    try {
      this.progress.update(`Reading ${display}`, 0);
      const start = performance.now();
      const summary = await this.runtime.import(meshName, file, url);
      const imported = performance.now();
      const spec = placeModel(summary, this.runtime.groundUnderTarget(), this.modelOptions, display, url);
      await this.commit((latest) => ({ ...latest, objects: [...latest.objects, spec] }));
      if (!this.runtime.scene()?.objects.some((o) => o.mesh.kind === 'imported' && o.mesh.name === meshName)) {
        return;
      }
      const doneAt = performance.now();
      this.lastModel = { importMs: imported - start, fieldMs: doneAt - imported, doneAt };
      const skipped = summary.skipped.length > 0 ? ` Skipped: ${summary.skipped.join('; ')}` : '';
      this.messages.info(`Added ${display}: ${summary.triangles.toLocaleString('en')} triangles, as ${this.modelOptions.moving ? 'a moving object' : 'an obstacle'}.${skipped}`);
    } catch (error) {
      this.messages.error(`${display} could not be added: ${error instanceof Error ? error.message : String(error)}`);
    } finally {
      this.busy = false;
      this.progress.done();
    }
  }

  /** A model from an address (this site, or one that allows it): a link can fetch it again. */
  async addModelFromUrl(url: string): Promise<void> {
    let model: Blob;
    try {
      model = await fetchModel(url);
    } catch (error) {
      this.messages.error(`${objectName(url)} could not be fetched: ${error instanceof Error ? error.message : String(error)}`);
      return;
    }
    const name = decodeURIComponent(new URL(url, location.href).pathname.split('/').pop() || 'model');
    await this.addModel(model, name, url);
  }

  private wireModels(): void {
    const picker = this.root.querySelector<HTMLInputElement>('input[type=file]')!;
    picker.addEventListener('change', () => {
      const file = picker.files?.[0];
      picker.value = '';
      if (file) void this.addModel(file, file.name);
    });
    this.root.addEventListener('dragover', (e) => {
      e.preventDefault();
      this.root.classList.add('dropping');
    });
    this.root.addEventListener('dragleave', () => this.root.classList.remove('dropping'));
    this.root.addEventListener('drop', (e) => {
      e.preventDefault();
      this.root.classList.remove('dropping');
      const file = e.dataTransfer?.files[0];
      if (file) void this.addModel(file, file.name);
    });
  }
}
