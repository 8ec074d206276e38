// The full app: a Runtime with its chrome (toolbar, panel, timeline, legend, stats, messages),
// wired to the session (which scene runs, undo and redo, storage and links, session.ts), the
// intake of models the user brings (intake.ts) and picking in the view (picking.ts). From a
// phone to a desktop: below 760 px the panel is a drawer (style.css).
import * as THREE from 'three';
import type { Camera, Scene } from '../engine/schema';
import { Gizmo, type GizmoMode } from '../edit/gizmo';
import { sameItem, type Selection } from '../edit/operations';
import { leftOutFiles } from '../session/scene-source';
import { Runtime, type ShownStats } from '../runtime/runtime';
import { Legend } from '../ui/legend';
import { MemoryPanel } from '../ui/memory';
import { Messages, Progress } from '../ui/messages';
import { Panel } from '../ui/panel';
import { Plots } from '../ui/plots';
import { StatsPanel } from '../ui/stats';
import { Timeline } from '../ui/timeline';
import { Tooltip } from '../ui/tooltip';
import { fromField, typedInto, watchTyping } from '../ui/typing';
import { EmitterView } from '../view3d/emitters';
import { Clock } from './clock';
import { Inspecting } from './inspecting';
import { Intake } from './intake';
import { Picking } from './picking';
import { Session } from './session';
import { ViewHint } from './view-hint';

/** The toolbar's actions on the running scene: none can be pressed until the first scene runs
 * (Copy link copied a link with no scene in it while a link's scene was still loading, and said
 * "Link copied."). */
const SCENE_ACTIONS = ['play', 'step', 'reset', 'inspect', 'link', 'embed'];

/** Below this width the panel is a drawer and the statistics start folded (style.css). */
const NARROW = '(max-width: 759px)';

/** Said when the gizmo is set to Rotate on what it cannot turn. */
const UNTURNED =
  "A field's box and a cloud's ball are not turned, so Rotate has no gizmo for them: Move and Resize do, and Rotate turns objects.";

export class App {
  readonly runtime: Runtime;
  readonly messages: Messages;
  readonly emitters: EmitterView;
  readonly session: Session;
  readonly intake: Intake;
  private readonly progress: Progress;
  private readonly loading: Progress;
  private readonly clock: Clock;
  private readonly legend: Legend;
  private readonly statsPanel: StatsPanel;
  private readonly plots: Plots;
  private readonly memory: MemoryPanel;
  readonly inspecting: Inspecting;
  private readonly tooltip: Tooltip;
  private readonly viewHint: ViewHint;
  private panel: Panel | null = null;
  private readonly gizmo: Gizmo;
  private gizmoMode: GizmoMode = 'translate';
  private presets: [string, Scene][] = [];

  constructor(private readonly root: HTMLElement) {
    const stage = root.querySelector<HTMLElement>('.stage')!;
    const hud = root.querySelector<HTMLElement>('.hud')!;
    const narrow = matchMedia(NARROW).matches;
    this.messages = new Messages(stage);
    stage.querySelector('[data-before-script]')?.remove();
    this.loading = new Progress(stage, 'Starting the engine…');
    this.tooltip = new Tooltip(stage);
    const timeline = new Timeline(hud);
    this.progress = new Progress(hud);
    this.legend = new Legend(hud, !narrow);
    this.statsPanel = new StatsPanel(hud, false);
    this.plots = new Plots(hud);
    this.memory = new MemoryPanel(hud, () => this.runtime.explain({ of: 'memory' }));
    // On a narrow screen the cards open one at a time (`name`: an exclusive group of details),
    // and all close as the inspector's card opens, so that the view keeps room between them.
    const narrowing = matchMedia(NARROW);
    const cards = () => hud.querySelectorAll('details');
    const oneAtATime = () => {
      for (const card of cards()) {
        if (narrowing.matches) card.setAttribute('name', 'hud');
        else card.removeAttribute('name');
      }
    };
    oneAtATime();
    narrowing.addEventListener('change', oneAtATime);
    const makeRoom = () => {
      if (narrowing.matches) for (const card of cards()) card.open = false;
    };
    root.querySelector<HTMLElement>('.panel')!.hidden = true;
    this.runtime = new Runtime(root.querySelector<HTMLElement>('.viewport')!, {
      loaded: (scene, loaded) => {
        this.loading.close();
        for (const action of SCENE_ACTIONS) this.button(action).disabled = false;
        root.querySelector<HTMLElement>('.panel')!.hidden = false;
        this.showScene(scene);
        this.showLegend();
        this.clock.show();
        this.viewHint.show();
        this.panel?.showCamera(this.runtime.camera().kind);
        this.session.keep();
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
        this.clock.show();
      },
      stepped: () => {
        this.clock.stepped();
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
      fetching: (loaded, total) => {
        if (loaded === total) this.loading.done('engine');
        else if (total !== null) this.loading.update('engine', 'Downloading the engine', loaded / total);
        else this.loading.update('engine', `Downloading the engine, ${Math.round(loaded / 1024)} KB`, null);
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
    // Another tab's or the GPU's doing: the scene runs on, unseen, and nothing of it is lost.
    this.runtime.stage.lost.add(() =>
      this.messages.error(
        'The browser took back the 3D view’s drawing context, so it stopped drawing: reload the page (your scene is kept).',
      ),
    );
    const buttons = { play: this.button('play'), step: this.button('step'), reset: this.button('reset') };
    this.clock = new Clock(this.runtime, timeline, buttons, () => this.session.restart());
    this.viewHint = new ViewHint(timeline, this.runtime.stage.controls);
    this.intake = new Intake(
      this.runtime,
      this.messages,
      this.progress,
      { moving: false, tessellate: true, edgeFraction: 0.1 },
      { commit: (edit) => this.session.commit(edit), rebuild: () => this.session.rebuild() },
    );
    this.session = new Session({
      runtime: this.runtime,
      messages: this.messages,
      models: this.intake,
      historyChanged: () => this.showUndo(),
      travelling: (from, to) => {
        const selected = this.panel?.edit.selected;
        if (selected && !sameItem(from, to, selected)) this.panel?.edit.setSelection(null);
      },
      reshow: () => this.showScene(this.runtime.scene()),
    });
    this.inspecting = new Inspecting(
      this.runtime,
      stage,
      this.button('inspect'),
      (camera) => {
        this.showFieldsFor(camera.kind);
        this.panel?.showCamera(camera.kind);
      },
      makeRoom,
    );
    this.gizmo = new Gizmo(
      this.runtime.stage,
      (edit) => void this.session.commit(edit),
      (index) => (this.runtime.scene()?.objects[index]?.moving ? this.runtime.objects.mesh(index) : null),
    );
    this.wireToolbar();
    this.wireDrawer();
    this.wireKeys();
    new Picking({
      runtime: this.runtime,
      stage,
      tooltip: this.tooltip,
      emitters: this.emitters,
      gizmo: this.gizmo,
      inspecting: this.inspecting,
      selected: () => this.panel?.edit.selected ?? null,
      select: (selection) => this.panel?.edit.setSelection(selection),
      commit: (edit) => this.session.commit(edit),
    });
    this.intake.wire(root, root.querySelector<HTMLInputElement>('input[type=file]')!);
  }

  /** The panel's camera menu: ride behind or above the selected object, else the first moving
   * one; or stay where the camera is, turnable by the user or fixed. */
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
    this.showFieldsFor(kind);
    this.viewHint.show();
    this.panel?.refresh();
  }

  /** Starts with the scene of the link, else the one kept from last time, else the cloud demo. */
  async start(): Promise<void> {
    const [presets, limits] = await Promise.all([this.runtime.presets(), this.runtime.engine.limits()]);
    this.presets = presets;
    this.panel = this.makePanel(limits);
    this.showScene(this.runtime.scene());
    await this.session.start(this.presets[0][1]);
  }

  private makePanel(limits: Awaited<ReturnType<Runtime['engine']['limits']>>): Panel {
    const panel = new Panel(
      this.root.querySelector<HTMLElement>('.panel')!,
      this.runtime.view,
      this.intake.options,
      {
        view: () =>
          void this.runtime.applyView().then(() => {
            this.showLegend();
            const v = this.runtime.view;
            if ((v.boxes || v.arrows) && this.runtime.overlayTooLarge) {
              this.messages.info(
                `This octree has too many leaves to draw (more than ${limits.maxOverlayLeaves.toLocaleString('en')}): raise N or lower the depth limit to see it.`,
                'overlay',
              );
            } else this.messages.settled('overlay');
          }),
        preset: (name) => void this.loadPreset(name),
        addModel: () => this.root.querySelector<HTMLInputElement>('input[type=file]')!.click(),
        addModelUrl: () => this.intake.askUrl(),
        say: ({ name, text }) => (text === null ? this.messages.settled(`field:${name}`) : this.messages.info(text, `field:${name}`)),
        commit: (edit) => void this.session.commit(edit),
        select: (selection) => this.showGizmo(selection),
        inspect: (object) => this.inspecting.inspectObject(object),
        mode: (mode) => {
          this.gizmoMode = mode;
          this.showGizmo(this.panel?.edit.selected ?? null);
        },
        target: () => this.runtime.groundUnderTarget(),
        obstacles: () => this.runtime.objects.boxes(),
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
    return panel;
  }

  /** Loads a preset from its first step, as on a first visit: the camera on the whole terrain,
   * or behind the airplane of a flight. */
  async loadPreset(name: string): Promise<void> {
    const preset = this.presets.find(([n]) => n === name);
    if (!preset) return;
    // The clock stays as the user left it, but a scene that had ended gives way to one that runs.
    const over = this.runtime.ended;
    await this.session.choose(preset[1]);
    // What a copy of the scene before left out is not this one's.
    this.messages.settled('copy');
    this.showFieldsFor(this.runtime.camera().kind);
    this.panel?.refresh();
    if (over) this.setPlaying(true);
  }

  private button(action: string): HTMLButtonElement {
    return this.root.querySelector<HTMLButtonElement>(`[data-action=${action}]`)!;
  }

  /** `because`: why the app, not the user, pauses it (shown until Play is pressed). */
  setPlaying(playing: boolean, because = ''): void {
    this.clock.setPlaying(playing, because);
  }

  /** Riding along, the camera is inside the field boxes: they are hidden then. */
  private showFieldsFor(kind: Camera['kind']): void {
    this.runtime.view.fields = kind === 'orbit' || kind === 'fixed';
    void this.runtime.applyView();
    this.showLegend();
  }

  /** The panel shows `scene`'s values, its depth filter reaching as deep as the tree is. */
  private showScene(scene: Scene | null): void {
    if (scene) this.panel?.show(scene, this.runtime.stats()?.terrain_depth ?? 1);
  }

  private showLegend(): void {
    const scene = this.runtime.scene();
    if (scene)
      this.legend.show({ scene, view: this.runtime.view, overlay: this.runtime.overlay.legend, objects: this.runtime.objects.count });
  }

  /** The scene's actions are disabled in the page's HTML until the first scene runs (`loaded`):
   * on a slow link the toolbar shows before this script has come. */
  private wireToolbar(): void {
    const on = (action: string, f: () => void) => this.button(action).addEventListener('click', f);
    // A click by the keyboard (Enter, Space) has no pointer's count of presses.
    this.button('inspect').addEventListener('click', (e) => this.inspecting.setActive(!this.inspecting.active, e.detail === 0));
    on('undo', () => void this.session.undo());
    on('redo', () => void this.session.redo());
    // A model added from a file is not in the link: its author hears so now, not only whoever
    // opens it.
    const fromFiles = () => {
      const objects = this.runtime.scene()?.objects ?? [];
      const names = objects.filter((o) => o.mesh.kind === 'imported' && o.mesh.url === null).map((o) => o.name);
      return names.length === 0
        ? ''
        : ` It leaves out ${names.join(', ')}: a model added from a file cannot travel in a link (add it from an address to share it).`;
    };
    const copy = (text: string, what: string) =>
      navigator.clipboard.writeText(text).then(
        () => {
          const left = fromFiles();
          if (left === '') this.messages.done(`${what} copied.`);
          else this.messages.info(`${what} copied.${left}`, 'copy');
        },
        () => this.messages.info(`Copy this ${what.toLowerCase()}: ${text}${fromFiles()}`, 'copy'),
      );
    on('link', () => void copy(this.session.link(), 'Link'));
    on('embed', () => void copy(this.session.embedCode(), 'Embed code'));
    this.showUndo();
  }

  /** The panel as a drawer on narrow screens: the Controls button opens and closes it, under
   * the toolbar whatever height its wrapping gives it; More shows the toolbar's other actions
   * there (style.css hides them behind it). */
  private wireDrawer(): void {
    const toggle = this.button('controls');
    const toolbar = this.root.querySelector<HTMLElement>('.toolbar')!;
    const panel = this.root.querySelector<HTMLElement>('.panel')!;
    // Opened, the drawer takes the focus, so that the next Tab is its first control, not the
    // five things under it; closed with the focus in it, the focus goes back to its button.
    panel.tabIndex = -1;
    const set = (open: boolean) => {
      const within = panel.contains(document.activeElement);
      this.root.classList.toggle('drawer-open', open);
      toggle.setAttribute('aria-expanded', String(open));
      if (open) panel.focus({ preventScroll: true });
      else if (within) toggle.focus();
    };
    toggle.addEventListener('click', () => set(!this.root.classList.contains('drawer-open')));
    const more = this.button('more');
    const setMore = (open: boolean) => more.setAttribute('aria-expanded', String(toolbar.classList.toggle('more-open', open)));
    more.addEventListener('click', () => setMore(!toolbar.classList.contains('more-open')));
    new ResizeObserver(() => this.root.style.setProperty('--toolbar-height', `${toolbar.offsetHeight}px`)).observe(toolbar);
    // In the capture phase: every lil-gui control stops its keys' propagation, so an Escape
    // typed in the drawer's number boxes and menus would not reach the window.
    window.addEventListener(
      'keydown',
      (e) => {
        if (e.key !== 'Escape') return;
        if (this.root.classList.contains('drawer-open')) set(false);
        else if (toolbar.classList.contains('more-open')) {
          // What More showed goes, and a focus that was on it goes back to More.
          const within = toolbar.querySelector('.more')?.contains(document.activeElement) ?? false;
          setMore(false);
          if (within) more.focus();
        } else if (this.inspecting.active) this.inspecting.setActive(false);
        else if (this.messages.showing) this.messages.clear();
      },
      { capture: true },
    );
  }

  /** Undo and redo by the keys every editor uses, wherever the keyboard is but in a field with
   * typing not yet taken, whose own they are (`typedInto`). In the capture phase: lil-gui's
   * controls stop their keys. */
  private wireKeys(): void {
    watchTyping(document);
    window.addEventListener(
      'keydown',
      (e) => {
        if (!(e.ctrlKey || e.metaKey) || e.altKey || typedInto(e.target)) return;
        const key = e.key.toLowerCase();
        const way = key === 'z' ? (e.shiftKey ? 'redo' : 'undo') : key === 'y' ? 'redo' : null;
        if (way === null) return;
        e.preventDefault();
        void fromField(e.target, () => (way === 'undo' ? this.session.undo() : this.session.redo()));
      },
      { capture: true },
    );
  }

  private showGizmo(selection: Selection | null): void {
    const scene = this.runtime.scene();
    if (scene) this.gizmo.show(scene, selection, this.gizmoMode);
    // The gizmo shows nothing to turn on a box or a ball: said, not gone without a word.
    const unturned = this.gizmoMode === 'rotate' && (selection?.kind === 'field' || selection?.kind === 'emitter');
    if (unturned) this.messages.info(UNTURNED, 'field:gizmo');
    else this.messages.settled('field:gizmo');
  }

  private showUndo(): void {
    this.button('undo').disabled = !this.session.canUndo;
    this.button('redo').disabled = !this.session.canRedo;
  }
}
