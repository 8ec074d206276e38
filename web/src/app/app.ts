// The full app: a Runtime with its chrome (toolbar, panel, timeline, legend, stats, messages),
// editing with undo and redo, the scene kept in localStorage and shared by link, and models
// the user brings. From a phone to a desktop: below 760 px the panel is a drawer (style.css).
import * as THREE from 'three';
import type { Camera, Scene } from '../engine/schema';
import { Gizmo, type GizmoMode } from '../edit/gizmo';
import { History } from '../edit/history';
import { remove, type Edit, type Selection } from '../edit/operations';
import { fetchModel, fetchModels, leftOutFiles, openSceneText, type Opened, type PendingModel } from '../session/scene-source';
import { Runtime, type CameraOnLoad, type ShownStats } from '../runtime/runtime';
import { decodeFragment, encodeScene, LinkError } from '../share/link';
import { setSceneAside, REFUSED_KEY, savedScene, saveScene } from '../share/storage';
import { describe } from '../ui/describe';
import { Legend } from '../ui/legend';
import { MemoryPanel } from '../ui/memory';
import { Messages, Progress } from '../ui/messages';
import { Panel } from '../ui/panel';
import { Plots } from '../ui/plots';
import { StatsPanel } from '../ui/stats';
import { Timeline } from '../ui/timeline';
import { Tooltip } from '../ui/tooltip';
import { EmitterView } from '../view3d/emitters';
import { objectName, placeModel, uniqueMeshName, type ModelOptions } from '../session/models';
import { Inspecting } from './inspecting';

/** How much simulated time one press of Step runs: enough to see the cloud move. */
const STEP_SECONDS = 0.5;

/** Below this width the panel is a drawer and the statistics start folded (style.css). */
const NARROW = '(max-width: 759px)';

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
  private readonly loading: Progress;
  private readonly timeline: Timeline;
  private readonly legend: Legend;
  private readonly statsPanel: StatsPanel;
  private readonly plots: Plots;
  private readonly memory: MemoryPanel;
  readonly inspecting: Inspecting;
  private readonly tooltip: Tooltip;
  private panel: Panel | null = null;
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
  /** Why the clock is paused when the user did not pause it (reduced motion), or ''. */
  private pausedBecause = '';
  /** Edits are applied one after another, each to the scene the one before it made. */
  private queue: Promise<unknown> = Promise.resolve();
  readonly modelOptions: ModelOptions = { moving: false, tessellate: true, edgeFraction: 0.1 };
  /** How long the last model took to come in: read and import, then build its field. */
  lastModel: { importMs: number; fieldMs: number; doneAt: number } | null = null;

  constructor(private readonly root: HTMLElement) {
    const stage = root.querySelector<HTMLElement>('.stage')!;
    const hud = root.querySelector<HTMLElement>('.hud')!;
    const narrow = matchMedia(NARROW).matches;
    this.messages = new Messages(stage);
    this.loading = new Progress(stage, 'Starting the engine…');
    this.tooltip = new Tooltip(stage);
    this.timeline = new Timeline(hud);
    this.progress = new Progress(hud);
    this.legend = new Legend(hud, !narrow);
    this.statsPanel = new StatsPanel(hud, false);
    this.plots = new Plots(hud);
    this.memory = new MemoryPanel(hud, () => this.runtime.explain({ of: 'memory' }));
    root.querySelector<HTMLElement>('.panel')!.hidden = true;
    this.runtime = new Runtime(root.querySelector<HTMLElement>('.viewport')!, {
      loaded: (scene, loaded) => {
        this.loading.close();
        root.querySelector<HTMLElement>('.panel')!.hidden = false;
        this.panel?.show(scene, this.runtime.stats()?.tree_depth ?? 1);
        this.showLegend();
        this.showClock();
        this.panel?.showCamera(this.runtime.camera().kind);
        this.keep();
        this.memory.invalidate();
        this.inspecting.loaded();
        const files = loaded.leftOut.length > 0 ? leftOutFiles(this.runtime, scene) : [];
        if (files.length > 0) {
          // Said as loudly as an error: part of the scene is missing. (Models by address are
          // fetched behind the scene, and say why if they cannot be had.)
          this.messages.error(
            `Left out: ${files.join(', ')}. A model added from a file cannot travel in a link or survive a reload; add it again.`,
          );
        }
      },
      shown: (scene) => this.emitters.update(scene.emitters),
      stats: (stats: ShownStats) => {
        this.statsPanel.show(stats);
        const scene = this.runtime.scene();
        if (scene) this.plots.record(stats, scene.step.dt);
        this.showClock();
      },
      stepped: () => {
        this.timeline.progress(this.runtime.courseProgress());
        this.inspecting.stepped();
      },
      progress: (f) => {
        if (f === null) {
          this.progress.done('build');
          this.loading.done('build');
        } else if (this.loading.covers) {
          this.loading.update('build', 'Building the octree fields', f);
        } else {
          this.progress.update('build', 'Building the octree fields', f, () => this.runtime.cancelBuild('the build was cancelled'));
        }
      },
      restarted: (reason) => this.messages.error(`The engine stopped (${reason}) and was restarted with the last good scene.`),
      failed: (reason) => {
        this.loading.close();
        this.messages.error(`The engine cannot run any more: ${reason}.`);
      },
      // Nothing left to watch: the clock stops, and Play becomes Replay.
      ended: () => this.setPlaying(false),
    });
    this.emitters = new EmitterView(this.runtime.stage.scene);
    this.inspecting = new Inspecting(this.runtime, stage, this.button('inspect'), (camera) => {
      this.runtime.view.fields = camera.kind === 'orbit' || camera.kind === 'fixed';
      void this.runtime.applyView();
      this.showLegend();
      this.panel?.showCamera(camera.kind);
    });
    this.gizmo = new Gizmo(this.runtime.stage, (edit) => void this.commit(edit));
    // The camera as the user left it is kept with the scene, for the next visit.
    window.addEventListener('pagehide', () => this.keep());
    this.wireToolbar();
    this.wireDrawer();
    this.wireKeys();
    this.wirePicking();
    this.wireModels();
  }

  /** Keeps the scene, and the camera as it is now, in the browser's storage. */
  private keep(): void {
    const scene = this.runtime.scene();
    if (scene) saveScene(JSON.stringify(scene));
  }

  /** The panel's camera menu: ride behind or above the selected object, else the first moving
   * one; or stay where the camera is, turnable by the user or fixed. Riding along, the camera is
   * inside the field boxes: they are hidden then. */
  private chooseCamera(kind: Camera['kind']): void {
    if (kind === 'orbit' || kind === 'fixed') {
      this.runtime.setCamera({ kind, ...this.runtime.pose() }, 'adopt');
    } else {
      const selected = this.panel?.edit.selected;
      const object = selected?.kind === 'object' && this.runtime.objects.mesh(selected.index) ? selected.index : this.runtime.firstMoving();
      if (object < 0) {
        this.messages.info('There is no moving object to ride with: select an object, then choose the camera.');
        this.panel?.showCamera(this.runtime.camera().kind);
        return;
      }
      this.runtime.setCamera({ kind, object });
    }
    this.runtime.view.fields = kind === 'orbit' || kind === 'fixed';
    this.runtime.applyView();
    this.showLegend();
    this.panel?.refresh();
  }

  /** Starts with the scene of the link, else the one kept from last time, else the cloud demo;
   * a link pasted into the address bar of the open page later is opened too. */
  async start(): Promise<void> {
    window.addEventListener(
      'hashchange',
      () => void this.openLink().then((why) => why && this.linkRefused(why, 'the scene you had runs on')),
    );
    const [presets, limits] = await Promise.all([this.runtime.presets(), this.runtime.engine.limits()]);
    this.presets = presets;
    this.panel = this.makePanel(limits);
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
        this.messages.error(
          `Your last scene could not be opened (${reason}), so the demo runs; it is kept in this browser's storage as "${REFUSED_KEY}".`,
        );
      }
    }
    if (fallback === 'the demo runs') await this.runtime.load(this.presets[0][1], false, 'frame');
    if (why !== '') this.linkRefused(why, fallback);
  }

  private linkRefused(why: string, instead: string): void {
    this.messages.error(`This link could not be opened: ${why}. Instead, ${instead}.`);
  }

  private makePanel(limits: Awaited<ReturnType<Runtime['engine']['limits']>>): Panel {
    const panel = new Panel(
      this.root.querySelector<HTMLElement>('.panel')!,
      this.runtime.view,
      this.modelOptions,
      {
        view: () =>
          void this.runtime.applyView().then(() => {
            this.showLegend();
            const v = this.runtime.view;
            if ((v.boxes || v.arrows) && this.runtime.overlayTooLarge) {
              this.messages.info(
                `This octree has too many leaves to draw (more than ${limits.maxOverlayLeaves.toLocaleString('en')}): raise N or lower the depth limit to see it.`,
              );
            }
          }),
        preset: (name) => void this.loadPreset(name),
        addModel: () => this.root.querySelector<HTMLInputElement>('input[type=file]')!.click(),
        addModelUrl: () => {
          const url = window.prompt('The address of a .glb (same site, or one that allows it):');
          if (url) void this.addModelFromUrl(url.trim());
        },
        commit: (edit) => void this.commit(edit),
        select: (selection) => this.showGizmo(selection),
        inspect: (object) => this.inspecting.inspectObject(object),
        mode: (mode) => {
          this.gizmoMode = mode;
          this.showGizmo(this.panel?.edit.selected ?? null);
        },
        target: () => this.runtime.groundUnderTarget(),
        pose: () => this.runtime.pose(),
        camera: (kind) => this.chooseCamera(kind),
        sceneBox: () => {
          const box = this.runtime.terrain.bounds().expandByVector(new THREE.Vector3(0, 20, 0));
          return { min: box.min.toArray(), max: box.max.toArray() };
        },
      },
      this.presets,
      limits,
      matchMedia(NARROW).matches,
    );
    const scene = this.runtime.scene();
    if (scene) panel.show(scene, this.runtime.stats()?.tree_depth ?? 1);
    return panel;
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
    this.linkModels = new AbortController();
    const signal = this.linkModels.signal;
    void fetchModels(
      this.runtime,
      opened.models,
      {
        progress: (model, fraction, bytes, cancel) =>
          this.progress.update(
            model.url,
            `Fetching ${objectName(model.object)}${fraction === null ? ` (${(bytes / 2 ** 20).toFixed(1)} MiB)` : ''}`,
            fraction,
            cancel,
          ),
        done: (model) => this.progress.done(model.url),
        arrived: (model) => this.modelArrived(model),
        failed: (message) => this.messages.error(message),
      },
      signal,
    );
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
   * it, and then undoable. `fresh` starts the scene over (a preset) instead of changing only
   * what differs; the camera stays where it is unless `camera` says to put it where the new
   * scene's is. */
  commit(edit: Scene | Edit, fresh = false, camera: CameraOnLoad = 'adopt'): Promise<void> {
    return this.serialized(async () => {
      const before = this.runtime.scene();
      if (!before) return;
      const after = typeof edit === 'function' ? edit(before) : edit;
      // A control set to the value it had is no edit (a number clamped to the end of its range).
      if (!fresh && JSON.stringify(after) === JSON.stringify(before)) return;
      try {
        await this.runtime.load(after, fresh, camera);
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
    if (current) this.panel?.show(current, this.runtime.stats()?.tree_depth ?? 1);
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
      this.panel?.edit.setSelection(null);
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

  /** Loads a preset from its first step, as on a first visit: the camera on the whole terrain,
   * or behind the airplane of a flight. */
  async loadPreset(name: string): Promise<void> {
    const preset = this.presets.find(([n]) => n === name);
    if (!preset) return;
    // The clock stays as the user left it, but a scene that had ended gives way to one that runs.
    const over = this.runtime.ended;
    this.runtime.cancelBuild('another scene was chosen before it was built', SUPERSEDE_AFTER_MS);
    await this.commit(preset[1], true, 'frame');
    // Riding along, the camera is inside the field boxes: they start hidden then.
    const kind = this.runtime.camera().kind;
    this.runtime.view.fields = kind === 'orbit' || kind === 'fixed';
    this.runtime.applyView();
    this.showLegend();
    this.panel?.refresh();
    if (over) this.setPlaying(true);
  }

  /** Starts the running scene again from its first step, with the camera where it starts. */
  private restart(): Promise<void> {
    return this.serialized(async () => {
      const scene = this.runtime.scene();
      if (!scene) return;
      try {
        await this.runtime.load(scene, true);
        this.runtime.resetCamera();
      } catch (error) {
        this.refused(error);
      }
    });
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

  /** `because`: why the app, not the user, pauses it (shown until Play is pressed). */
  setPlaying(playing: boolean, because = ''): void {
    this.pausedBecause = playing ? '' : because;
    this.runtime.setPlaying(playing);
    this.showClock();
  }

  /** The timeline and the Play button: the time, and what the clock does and why. */
  private showClock(): void {
    const scene = this.runtime.scene();
    const stats = this.runtime.stats();
    if (scene && stats) this.timeline.time(stats.steps, scene.step.dt);
    const play = this.button('play');
    const ended = this.runtime.ended;
    play.textContent = ended ? 'Replay' : this.runtime.isPlaying ? 'Pause' : 'Play';
    play.classList.toggle('attention', ended || this.pausedBecause !== '');
    const what = scene && scene.emitters.length > 0 ? 'The cloud has left the terrain.' : 'Everything has flown off the terrain.';
    this.timeline.say(ended ? `${what} Press Replay to see it again.` : this.pausedBecause || (this.runtime.isPlaying ? '' : 'Paused'));
    this.timeline.progress(this.runtime.courseProgress());
  }

  private showLegend(): void {
    const scene = this.runtime.scene();
    if (scene) this.legend.show({ scene, view: this.runtime.view, overlay: this.runtime.overlay.legend });
  }

  private wireToolbar(): void {
    const on = (action: string, f: () => void) => this.button(action).addEventListener('click', f);
    on('play', () => {
      if (this.runtime.ended) void this.restart().then(() => this.setPlaying(true));
      else this.setPlaying(!this.runtime.isPlaying);
    });
    on('step', () => {
      this.setPlaying(false);
      const scene = this.runtime.scene();
      if (scene) void this.runtime.step(Math.max(1, Math.round(STEP_SECONDS / scene.step.dt)));
    });
    on('reset', () => void this.restart());
    on('inspect', () => this.inspecting.setActive(!this.inspecting.active));
    on('undo', () => void this.undo());
    on('redo', () => void this.redo());
    const copy = (text: string, what: string) =>
      navigator.clipboard.writeText(text).then(
        () => this.messages.info(`${what} copied.`),
        () => this.messages.info(`Copy this ${what.toLowerCase()}: ${text}`),
      );
    on('link', () => void copy(this.link(), 'Link'));
    on('embed', () => void copy(this.embedCode(), 'Embed code'));
    this.button('step').title = `Run ${STEP_SECONDS} s of simulated time, then pause`;
    this.updateUndo();
  }

  /** The panel as a drawer on narrow screens: the Controls button opens and closes it, under
   * the toolbar whatever height its wrapping gives it. */
  private wireDrawer(): void {
    const toggle = this.button('controls');
    const toolbar = this.root.querySelector<HTMLElement>('.toolbar')!;
    const set = (open: boolean) => {
      this.root.classList.toggle('drawer-open', open);
      toggle.setAttribute('aria-expanded', String(open));
    };
    toggle.addEventListener('click', () => set(!this.root.classList.contains('drawer-open')));
    new ResizeObserver(() => this.root.style.setProperty('--toolbar-height', `${toolbar.offsetHeight}px`)).observe(toolbar);
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.root.classList.contains('drawer-open')) set(false);
      else if (e.key === 'Escape' && this.inspecting.active) this.inspecting.setActive(false);
    });
  }

  private wireKeys(): void {
    window.addEventListener('keydown', (e) => {
      const target = e.target as HTMLElement;
      if (target.closest('input, textarea, select')) return;
      const key = e.key.toLowerCase();
      const selected = this.panel?.edit.selected ?? null;
      if ((e.ctrlKey || e.metaKey) && key === 'z') {
        e.preventDefault();
        void (e.shiftKey ? this.redo() : this.undo());
      } else if ((e.ctrlKey || e.metaKey) && key === 'y') {
        e.preventDefault();
        void this.redo();
      } else if (key === 'delete' && selected) {
        e.preventDefault();
        this.panel?.edit.setSelection(null);
        void this.commit((latest) => remove(latest, selected, this.runtime.pose()));
      }
    });
  }

  private showGizmo(selection: Selection | null): void {
    const scene = this.runtime.scene();
    if (scene) this.gizmo.show(scene, selection, this.gizmoMode);
  }

  /** The field box, emitter ball or object under a point of the canvas (client coordinates). */
  private pick(clientX: number, clientY: number): Selection | null {
    const canvas = this.runtime.stage.renderer.domElement;
    const rect = canvas.getBoundingClientRect();
    const pointer = new THREE.Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    this.runtime.stage.updateMatrices();
    ray.setFromCamera(pointer, this.runtime.stage.camera);
    // Field boxes are picked by their edges and arrows: a line within about 6 pixels.
    ray.params.Line.threshold = (6 / rect.height) * this.runtime.stage.camera.position.distanceTo(this.runtime.stage.controls.target);
    const pickable = [this.runtime.objects.group, this.emitters.group, ...(this.runtime.view.fields ? [this.runtime.fields.group] : [])];
    for (const hit of ray.intersectObjects(pickable, true)) {
      const d = hit.object.userData;
      if (d.object !== undefined) return { kind: 'object', index: d.object };
      if (d.emitter !== undefined) return { kind: 'emitter', index: d.emitter };
      if (d.field !== undefined) return { kind: 'field', index: d.field };
    }
    return null;
  }

  /** A click or tap on a field box, an emitter ball or an object selects it; the pointer
   * resting on one says what it is. */
  private wirePicking(): void {
    const canvas = this.runtime.stage.renderer.domElement;
    let down: { x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (e) => (down = { x: e.clientX, y: e.clientY }));
    canvas.addEventListener('pointerup', (e) => {
      if (!down || this.gizmo.dragging || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4) return;
      // In inspect mode a click asks why things move there, and selects nothing.
      if (this.inspecting.active) {
        this.inspecting.pick(e.clientX, e.clientY);
        return;
      }
      const picked = this.pick(e.clientX, e.clientY);
      const scene = this.runtime.scene();
      // A field acting everywhere has no box of its own to move: it is named, not selected.
      if (picked && scene && (picked.kind !== 'field' || scene.fields[picked.index]?.region)) this.panel?.edit.setSelection(picked);
      if (picked && scene && e.pointerType !== 'mouse') this.showLabel(picked, e.clientX, e.clientY);
    });
    let pending: PointerEvent | null = null;
    canvas.addEventListener('pointermove', (e) => {
      if (e.pointerType !== 'mouse' || e.buttons !== 0) {
        this.tooltip.hide();
        return;
      }
      if (pending === null) {
        requestAnimationFrame(() => {
          const last = pending!;
          pending = null;
          const picked = this.pick(last.clientX, last.clientY);
          if (picked) this.showLabel(picked, last.clientX, last.clientY);
          else this.tooltip.hide();
        });
      }
      pending = e;
    });
    canvas.addEventListener('pointerleave', () => this.tooltip.hide());
  }

  /** Says what `picked` is, next to the point (client coordinates) it was found at. */
  private showLabel(picked: Selection, clientX: number, clientY: number): void {
    const scene = this.runtime.scene();
    const rect = this.root.querySelector<HTMLElement>('.stage')!.getBoundingClientRect();
    if (scene) this.tooltip.show(describe(scene, picked), clientX - rect.left, clientY - rect.top);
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
      this.messages.info(
        `Added ${display}: ${summary.triangles.toLocaleString('en')} triangles, as ${this.modelOptions.moving ? 'a moving object' : 'an obstacle'}.${skipped}`,
      );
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
        this.progress.update(url, `Fetching ${display}${fraction === null ? ` (${(bytes / 2 ** 20).toFixed(1)} MiB)` : ''}`, fraction, () =>
          fetching.abort(),
        ),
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
