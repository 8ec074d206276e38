// The full app: a Runtime with its chrome (panel, stats, messages, toolbar), editing with undo
// and redo, the scene kept in localStorage and shared by link, and models the user brings.
import * as THREE from 'three';
import type { Camera, Scene } from '../engine/schema';
import { Gizmo, type GizmoMode } from '../edit/gizmo';
import { History } from '../edit/history';
import { remove, type Edit, type Selection } from '../edit/operations';
import { fetchModel, fetchModels, leftOutFiles, openSceneText, type Opened, type PendingModel } from '../embed/scene-source';
import { Runtime, type CameraOnLoad, type ShownStats } from '../runtime/runtime';
import { decodeFragment, encodeScene, LinkError } from '../share/link';
import { setSceneAside, REFUSED_KEY, savedScene, saveScene } from '../share/storage';
import { Messages, Progress } from '../ui/messages';
import { Panel } from '../ui/panel';
import { StatsPanel } from '../ui/stats';
import { EmitterView } from '../view3d/emitters';
import { objectName, placeModel, uniqueMeshName, type ModelOptions } from './models';

/** A new scene (a link, a preset) cancels a build that has run this long rather than wait for
 * it: a field of millions of nodes can take many seconds before the budget refuses it. */
const SUPERSEDE_AFTER_MS = 1000;

/** A file name from an address's last part, its percent-escapes decoded where they can be. */
function safeDecode(part: string): string {
  try {
    return decodeURIComponent(part);
  } catch {
    return part;
  }
}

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
  /** Models picked or dropped are brought in one after another, none dropped. */
  private intake: Promise<void> = Promise.resolve();
  /** Models on their way in (imported, not yet in a scene): kept when unused ones are let go. */
  private incoming = new Set<string>();
  /** The fetches of the last opened link's models, which a newer scene stops. */
  private linkModels = new AbortController();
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
        const files = loaded.leftOut.length > 0 ? leftOutFiles(this.runtime, scene) : [];
        if (files.length > 0) {
          // Said as loudly as an error: part of the scene is missing. (Models by address are
          // fetched behind the scene, and say why if they cannot be had.)
          this.messages.error(
            `Left out: ${files.join(', ')}. A model added from a file cannot travel in a link or survive a reload; add it again.`,
          );
        }
      },
      stats: (stats: ShownStats) => this.statsPanel.show(stats),
      progress: (f) =>
        f === null
          ? this.progress.done('build')
          : this.progress.update('build', 'Building the octree fields', f, () => this.runtime.cancelBuild('the build was cancelled')),
      restarted: (reason) => this.messages.error(`The engine stopped (${reason}) and was restarted with the last good scene.`),
      failed: (reason) => this.messages.error(`The engine cannot run any more: ${reason}.`),
    });
    this.emitters = new EmitterView(this.runtime.stage.scene);
    this.gizmo = new Gizmo(this.runtime.stage, (edit) => void this.commit(edit));
    this.panel = new Panel(root.querySelector<HTMLElement>('.panel')!, this.runtime.view, this.modelOptions, {
      view: () =>
        void this.runtime.applyView().then(async () => {
          const v = this.runtime.view;
          if ((v.boxes || v.arrows) && this.runtime.overlayTooLarge) {
            const { maxOverlayLeaves } = await this.runtime.engine.limits();
            this.messages.info(`This octree has too many leaves to draw (more than ${maxOverlayLeaves.toLocaleString('en')}): raise N or lower the depth to see it.`);
          }
        }),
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
    window.addEventListener('hashchange', () => void this.openLink().then((why) => why && this.linkRefused(why, 'the scene you had runs on')));
    this.presets = await this.runtime.presets();
    const why = await this.openLink();
    if (why === null) return;
    const kept = savedScene();
    let fallback = 'the demo runs';
    if (kept !== null) {
      try {
        await this.open(kept);
        fallback = 'your last scene runs';
      } catch (error) {
        setSceneAside();
        const reason = error instanceof Error ? error.message : String(error);
        this.messages.error(`Your last scene could not be opened (${reason}), so the demo runs; it is kept in this browser's storage as "${REFUSED_KEY}".`);
      }
    }
    if (fallback === 'the demo runs') await this.runtime.load(this.presets[0][1], false, 'move');
    if (why !== '') this.linkRefused(why, fallback);
  }

  private linkRefused(why: string, instead: string): void {
    this.messages.error(`This link could not be opened: ${why}. Instead, ${instead}.`);
  }

  /** Opens the scene in the URL's fragment, if there is one, as an undoable step. The fragment
   * is taken off the address first, so that a link that cannot be opened (or stalls the page)
   * is not opened again by a reload, and the same link pasted again is a new one. Resolves with
   * null when it opened, '' when there was no link, else why it could not be opened. */
  private async openLink(): Promise<string | null> {
    const hash = location.hash;
    if (hash.length <= 1) return '';
    history.replaceState(null, '', location.pathname + location.search);
    let text: string | null;
    try {
      text = decodeFragment(hash);
    } catch (error) {
      return error instanceof LinkError ? error.message : String(error);
    }
    if (text === null) return '';
    const linked = text;
    // A new scene does not wait for a field that has been building for seconds.
    this.runtime.cancelBuild('a new scene was opened before it was built', SUPERSEDE_AFTER_MS);
    return this.serialized(async () => {
      const before = this.runtime.scene();
      try {
        await this.open(linked);
        if (before) this.history.push(before);
        this.afterHistory();
        return null;
      } catch (error) {
        return error instanceof Error ? error.message : String(error);
      }
    });
  }

  /** Opens a scene's text (a link's, the kept one): checked, built, its notes said, and its
   * models fetched behind it, each arriving one rebuilding the scene. */
  private async open(text: string): Promise<void> {
    this.linkModels.abort();
    const opened: Opened = await openSceneText(this.runtime, text);
    for (const note of opened.notes) this.messages.info(note);
    const signal = (this.linkModels = new AbortController()).signal;
    void fetchModels(this.runtime, opened.models, {
      progress: (model, fraction, bytes, cancel) =>
        this.progress.update(model.url, `Fetching ${objectName(model.object)}${fraction === null ? ` (${(bytes / 2 ** 20).toFixed(1)} MiB)` : ''}`, fraction, cancel),
      done: (model) => this.progress.done(model.url),
      arrived: (model) => this.modelArrived(model),
      failed: (message) => this.messages.error(message),
    }, signal);
  }

  /** A link's model is in the engine: the scene as it is now is built again, which gives the
   * object that was waiting for it its body (the rest flies on). */
  private modelArrived(model: PendingModel): Promise<void> {
    this.incoming.add(model.name);
    return this.serialized(async () => {
      const scene = this.runtime.scene();
      try {
        if (scene) await this.runtime.load(scene);
      } catch (error) {
        this.refused(error);
      } finally {
        this.incoming.delete(model.name);
      }
    });
  }

  /** After the history changed: the undo buttons, and every imported model that neither the
   * scene nor the history (nor a model on its way in) names any more let go, in the worker and
   * here. */
  private afterHistory(): void {
    this.updateUndo();
    const keep = new Set(this.incoming);
    for (const scene of [this.runtime.scene(), ...this.history.scenes()]) {
      for (const o of scene?.objects ?? []) if (o.mesh.kind === 'imported') keep.add(o.mesh.name);
    }
    void this.runtime.engine.keepOnly(keep).catch(() => undefined);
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
        this.afterHistory();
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
      this.afterHistory();
    });
  }

  private updateUndo(): void {
    this.button('undo').disabled = !this.history.canUndo;
    this.button('redo').disabled = !this.history.canRedo;
  }

  async loadPreset(name: string): Promise<void> {
    const preset = this.presets.find(([n]) => n === name);
    if (!preset) return;
    this.runtime.cancelBuild('another scene was chosen before it was built', SUPERSEDE_AFTER_MS);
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

  /** Adds a .glb or .gltf file to the scene as an object, after any picked before it (none is
   * dropped); on any failure the scene is kept. Resolves when this one is in, or refused. */
  addModel(file: Blob, fileName: string, url: string | null = null): Promise<void> {
    const next = this.intake.then(() => this.bringIn(file, fileName, url));
    this.intake = next;
    return next;
  }

  private async bringIn(file: Blob, fileName: string, url: string | null): Promise<void> {
    const current = this.runtime.scene();
    const display = objectName(fileName);
    if (!current) {
      this.messages.error(`${display} could not be added: no scene is running yet.`);
      return;
    }
    const meshName = uniqueMeshName(current, display, (name) => this.runtime.engine.importedFrom(name) !== undefined);
    this.incoming.add(meshName);
    try {
      this.progress.update('model', `Reading ${display}`, 0);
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
      this.incoming.delete(meshName);
      this.progress.done('model');
    }
  }

  /** A model from an address (this site, or one that allows it): a link can fetch it again.
   * The address is checked by the rule a scene's is held to before anything is fetched. */
  async addModelFromUrl(url: string): Promise<void> {
    const display = objectName(url);
    let model: Blob;
    let name: string;
    const fetching = new AbortController();
    try {
      await this.runtime.engine.checkUrl(url);
      const address = new URL(url, location.href);
      name = safeDecode(address.pathname.split('/').pop() || '') || 'model';
      const { maxImportBytes } = await this.runtime.engine.limits();
      model = await fetchModel(url, maxImportBytes, fetching.signal, (fraction, bytes) =>
        this.progress.update(url, `Fetching ${display}${fraction === null ? ` (${(bytes / 2 ** 20).toFixed(1)} MiB)` : ''}`, fraction, () => fetching.abort()),
      );
    } catch (error) {
      this.messages.error(`${display} could not be fetched: ${error instanceof Error ? error.message : String(error)}`);
      return;
    } finally {
      this.progress.done(url);
    }
    await this.addModel(model, name, url);
  }

  private wireModels(): void {
    const picker = this.root.querySelector<HTMLInputElement>('input[type=file]')!;
    picker.addEventListener('change', () => {
      const files = [...(picker.files ?? [])];
      picker.value = '';
      for (const file of files) void this.addModel(file, file.name);
    });
    this.root.addEventListener('dragover', (e) => {
      e.preventDefault();
      this.root.classList.add('dropping');
    });
    this.root.addEventListener('dragleave', () => this.root.classList.remove('dropping'));
    this.root.addEventListener('drop', (e) => {
      e.preventDefault();
      this.root.classList.remove('dropping');
      for (const file of e.dataTransfer?.files ?? []) void this.addModel(file, file.name);
    });
  }
}
