// The control panel (lil-gui). Scene controls make an edit of whatever scene is current and
// hand it to `commit`; the core validates the result, and on refusal the app calls `show` with
// the scene that is still running, so the panel never disagrees with what runs. View controls
// change only how things are drawn. A control shows only in scenes it applies to, and the
// Scene menu names the running scene, or says it is one of the user's own.
import GUI, { type Controller, NumberController } from 'lil-gui';
import type { Limits } from '../engine/protocol';
import type { Camera, Scene, TerrainPreset, UniformField } from '../engine/schema';
import type { ModelOptions } from '../session/models';
import type { ViewSettings } from '../runtime/runtime';
import { resize } from '../edit/operations';
import { EditPanel, type EditHandlers, showParticles } from './editpanel';
import { LogSlider } from './logslider';
import { REFUSED, type Refusal, sayIfRefused, typedIn, typedNumber } from './refused';
import { display, typedInto } from './typing';

export interface PanelHandlers extends EditHandlers {
  view: (view: ViewSettings) => void;
  /** A scene from the preset menu, by name. */
  preset: (name: string) => void;
  addModel: () => void;
  addModelUrl: () => void;
  /** The camera menu: ride behind or above a moving object, or stay where the camera is,
   * turnable or fixed. */
  camera: (kind: Camera['kind']) => void;
  /** A field was left after typing: why it did not take the number as typed, and what it holds
   * now, or (text null) that it did (`refused.ts`). */
  say: (refusal: Refusal) => void;
}

/** The Scene menu: the engine's presets by name, and what an edited scene is called. */
const PRESETS: Record<string, string> = {
  'Cloud over terrain (Figure 4)': 'cloud',
  'Airplane through a canyon (Figure 5)': 'canyon',
  'Three airplanes in the canyon': 'squadron',
  'Two airplanes head-on': 'head_on',
};
const CUSTOM = 'custom';

/** The camera menu: every kind a scene's camera can be, and those without riding along. */
const STILL_CAMERAS: Record<string, Camera['kind']> = { 'Orbit (drag to turn)': 'orbit', 'Fixed (as it is now)': 'fixed' };
const CAMERAS: Record<string, Camera['kind']> = {
  ...STILL_CAMERAS,
  'Follow the airplane': 'follow',
  'Overhead (Figure 5)': 'overhead',
};

/** The fewest particles the slider offers. */
const FEWEST_PARTICLES = 100;

interface SceneControls {
  preset: TerrainPreset;
  seed: number;
  size: number;
  n: number;
  maxDepth: number;
  deadSpace: number;
  strength: number;
  surfaceMultiplier: number;
  windX: number;
  windZ: number;
  gravity: number;
  guard: boolean;
}

function fieldOf(scene: Scene, kind: UniformField['kind']): UniformField | undefined {
  return scene.fields.find((f) => f.kind === kind);
}

function controlsOf(scene: Scene): SceneControls {
  const wind = fieldOf(scene, 'wind')?.acceleration ?? [0, 0, 0];
  const gravity = fieldOf(scene, 'gravity')?.acceleration ?? [0, 0, 0];
  return {
    preset: scene.terrain.preset,
    seed: scene.terrain.seed,
    size: scene.terrain.size,
    n: scene.tree.max_per_leaf,
    maxDepth: scene.tree.max_depth,
    deadSpace: scene.tree.dead_space,
    strength: scene.tree.strength,
    surfaceMultiplier: scene.tree.surface_multiplier,
    windX: wind[0],
    windZ: wind[2],
    gravity: -gravity[1],
    guard: scene.step.guard,
  };
}

/** `scene` with the first field of `kind` given a new acceleration. */
function withAcceleration(
  scene: Scene,
  kind: UniformField['kind'],
  change: (a: [number, number, number]) => [number, number, number],
): Scene {
  const i = scene.fields.findIndex((f) => f.kind === kind);
  return { ...scene, fields: scene.fields.map((f, j) => (j === i ? { ...f, acceleration: change(f.acceleration) } : f)) };
}

/** Each control writes its own value into a scene and nothing else, so that an edit still
 * waiting to be applied before it keeps what it did. */
const SETTERS: { [K in keyof SceneControls]: (s: Scene, value: SceneControls[K]) => Scene } = {
  preset: (s, preset) => ({ ...s, terrain: { ...s.terrain, preset } }),
  seed: (s, seed) => ({ ...s, terrain: { ...s.terrain, seed } }),
  size: resize,
  n: (s, max_per_leaf) => ({ ...s, tree: { ...s.tree, max_per_leaf } }),
  maxDepth: (s, max_depth) => ({ ...s, tree: { ...s.tree, max_depth } }),
  deadSpace: (s, dead_space) => ({ ...s, tree: { ...s.tree, dead_space } }),
  strength: (s, strength) => ({ ...s, tree: { ...s.tree, strength } }),
  surfaceMultiplier: (s, surface_multiplier) => ({ ...s, tree: { ...s.tree, surface_multiplier } }),
  windX: (s, x) => withAcceleration(s, 'wind', (a) => [x, a[1], a[2]]),
  windZ: (s, z) => withAcceleration(s, 'wind', (a) => [a[0], a[1], z]),
  gravity: (s, g) => withAcceleration(s, 'gravity', (a) => [a[0], -g, a[2]]),
  guard: (s, guard) => ({ ...s, step: { ...s.step, guard } }),
};

/** The name of the preset `scene` is, unchanged, or `CUSTOM`. Where an orbiting or fixed camera
 * stands is the reader's view, not an edit: a preset is framed to fit the page when it opens,
 * and turning the view leaves it the preset it was. */
function presetOf(scene: Scene, presets: [string, Scene][]): string {
  const content = (s: Scene) => {
    const c = s.camera;
    return JSON.stringify({ ...s, camera: c.kind === 'orbit' || c.kind === 'fixed' ? { kind: c.kind } : c });
  };
  const text = content(scene);
  return presets.find(([, preset]) => content(preset) === text)?.[0] ?? CUSTOM;
}

/** Whether the user is typing into a control: a scene that comes in meanwhile (a link's model
 * arriving, say) must not wipe what they typed before they press Enter. lil-gui writes each
 * keystroke into its object and commits the object's value on Enter, so neither the box nor the
 * object may take the incoming value. */
function typing(c: Controller): boolean {
  return c.domElement.contains(document.activeElement) && typedInto(document.activeElement);
}

function shown(c: Controller): void {
  if (!typing(c)) display(c);
}

export class Panel {
  readonly gui: GUI;
  readonly edit: EditPanel;
  private readonly menu = { scene: CUSTOM };
  private readonly sceneMenu: Controller;
  private readonly controls: SceneControls;
  private readonly controllers = new Map<keyof SceneControls, Controller>();
  private readonly folders: Record<'terrain' | 'field' | 'forces' | 'cloud' | 'look' | 'edit' | 'mine', GUI>;
  private readonly particles: LogSlider;
  private readonly maxParticles: number;
  private readonly resolution: LogSlider;
  /** The depth of the tree last shown, so that a filter showing all depths keeps doing so. */
  private depth = 0;
  /** The camera menu's choice, and whether it offers riding along. */
  private readonly cameraChoice = { kind: 'orbit' as Camera['kind'] };
  private readonly camera: Controller;
  private riding = true;
  private readonly depths: [Controller, Controller];
  private readonly sliceAt: Controller;

  constructor(
    container: HTMLElement,
    private readonly view: ViewSettings,
    models: ModelOptions,
    on: PanelHandlers,
    private readonly presets: [string, Scene][],
    limits: Limits,
    /** On a small screen: the folders start closed, but for the tree's and the view's. */
    compact: boolean,
  ) {
    this.maxParticles = limits.maxParticles;
    this.gui = new GUI({ container, title: 'octofield' });
    this.sayRefusals(on.say);
    this.sceneMenu = this.gui
      .add(this.menu, 'scene', { ...PRESETS, 'Custom (your edits)': CUSTOM })
      .name('Scene')
      .onChange((name: string) => {
        if (name !== CUSTOM) on.preset(name);
      });
    // Its names are long: the menu takes the row's whole width beside its label (style.css).
    this.sceneMenu.domElement.classList.add('scene-menu');
    // "Custom" names the running scene when it is no preset; picking it would do nothing.
    const options = this.sceneMenu.domElement.querySelectorAll('option');
    options[options.length - 1].disabled = true;
    // The first preset's values until `show` puts the running scene's in; the page shows the
    // panel only once a scene runs, so no value that is not the running scene's is on screen.
    const values = controlsOf(presets[0][1]);
    this.controls = values;
    const add = <K extends keyof SceneControls>(folder: GUI, key: K, ...args: unknown[]) => {
      const c = (folder.add as (o: object, k: string, ...a: unknown[]) => Controller)(values, key, ...args);
      c.onFinishChange((value: SceneControls[K]) => on.commit((latest) => SETTERS[key](latest, value)));
      this.controllers.set(key, c);
      return c;
    };
    const terrain = this.gui.addFolder('Terrain');
    add(terrain, 'preset', {
      'Valley and ridge': 'valley_ridge',
      Canyon: 'canyon',
      'Rolling hills': 'rolling',
      'Sines (benchmark)': 'sines',
    }).name('Preset');
    // The core's seed is 32 bits: past that it refused what the field had taken.
    add(terrain, 'seed')
      .min(0)
      .max(2 ** 32 - 1)
      .step(1)
      .name('Seed');
    add(terrain, 'size', 20, 400, 1).name('Size');
    this.resolution = new LogSlider(terrain, 'Resolution', 9, 513, (resolution) =>
      on.commit((s) => ({ ...s, terrain: { ...s.terrain, resolution } })),
    );
    const field = this.gui.addFolder('Octree field (section 3)');
    add(field, 'n', 1, 16, 1).name('N (max per leaf)');
    add(field, 'maxDepth', 1, 12, 1).name('Depth limit of the tree');
    add(field, 'deadSpace', 0, 20, 0.5).name('Dead space');
    add(field, 'strength', 0, 5, 0.05).name('Strength (per depth)');
    add(field, 'surfaceMultiplier', 1, 30, 0.5).name('Surface ×');
    const forces = this.gui.addFolder('Uniform fields');
    add(forces, 'windX', -30, 30, 0.5).name('Wind x');
    add(forces, 'windZ', -30, 30, 0.5).name('Wind z');
    add(forces, 'gravity', 0, 30, 0.1).name('Gravity');
    // Beyond the paper, which concedes its fields do not guarantee avoidance (section 3).
    const guard = this.gui.addFolder('Collision guard (beyond the paper)');
    add(guard, 'guard').name('Stop what the field misses');
    const cloud = this.gui.addFolder('Cloud');
    this.particles = new LogSlider(cloud, 'Particles', FEWEST_PARTICLES, limits.maxParticles, (count) =>
      on.commit((s) => ({ ...s, emitters: s.emitters.map((e, i) => (i === 0 ? { ...e, count } : e)) })),
    );
    const look = this.gui.addFolder('View');
    const viewChanged = () => {
      this.sliceAt.show(view.slice !== 'none');
      on.view(view);
    };
    this.camera = look.add(this.cameraChoice, 'kind', CAMERAS).name('Camera').onChange(on.camera);
    look.add(view, 'boxes').name('Octree leaves').onChange(viewChanged);
    look.add(view, 'arrows').name('Force arrows').onChange(viewChanged);
    this.depths = [
      look.add(view, 'minDepth', 1, limits.maxDepth, 1).name('Show depths from').onChange(viewChanged),
      look.add(view, 'maxDepth', 1, limits.maxDepth, 1).name('Show depths to').onChange(viewChanged),
    ];
    look.add(view, 'slice', { None: 'none', x: 'x', y: 'y', z: 'z' }).name('Slice across').onChange(viewChanged);
    this.sliceAt = look.add(view, 'slicePosition', 0, 1, 0.01).name('Slice at').onChange(viewChanged);
    this.sliceAt.show(view.slice !== 'none');
    look.add(view, 'fields').name('Field boxes').onChange(viewChanged);
    const edit = this.gui.addFolder('Edit the scene');
    this.edit = new EditPanel(edit, on, FEWEST_PARTICLES, limits.maxParticles);
    const mine = this.gui.addFolder('Your model (.glb, .gltf)');
    mine.add({ add: on.addModel }, 'add').name('Add a model… (or drop a file)');
    mine.add({ add: on.addModelUrl }, 'add').name('Add a model from a link…');
    mine.add(models, 'moving', { 'As an obstacle': false, 'As a moving object': true }).name('Add it');
    mine.add(models, 'tessellate').name('Tessellate (section 3)');
    mine.add(models, 'edgeFraction', 0.02, 0.5, 0.01).name('Edge / model size');
    this.folders = { terrain, field, forces, cloud, look, edit, mine };
    if (compact) for (const folder of [terrain, forces, cloud, edit, mine]) folder.close();
  }

  /** Shows view settings changed elsewhere. */
  refresh(): void {
    for (const c of this.gui.controllersRecursive()) shown(c);
  }

  /** Shows what the camera does now. */
  showCamera(kind: Camera['kind']): void {
    this.cameraChoice.kind = kind;
    this.camera.updateDisplay();
  }

  /** Shows the scene that runs now (with `depth`, the depth its terrain's tree reached). */
  show(scene: Scene, depth: number): void {
    const values = controlsOf(scene);
    for (const [key, c] of this.controllers) {
      if (typing(c)) continue;
      Object.assign(this.controls, { [key]: values[key] });
      display(c);
    }
    this.menu.scene = presetOf(scene, this.presets);
    this.sceneMenu.updateDisplay();
    const has = (kind: UniformField['kind']) => fieldOf(scene, kind) !== undefined;
    this.controllers.get('windX')!.show(has('wind'));
    this.controllers.get('windZ')!.show(has('wind'));
    this.controllers.get('gravity')!.show(has('gravity'));
    this.folders.forces.show(has('wind') || has('gravity'));
    this.folders.cloud.show(scene.emitters.length > 0);
    if (scene.emitters.length > 0) showParticles(this.particles, scene, 0, this.maxParticles);
    const follows = scene.objects.some((o) => o.moving);
    // Riding along is offered only where something moves.
    if (follows !== this.riding) {
      this.riding = follows;
      const choices = follows ? CAMERAS : STILL_CAMERAS;
      this.camera.options(choices);
    }
    this.resolution.set(scene.terrain.resolution);
    // The depth filter runs over the depths this tree has; one that showed all still does.
    const deepest = Math.max(depth, 1);
    for (const c of this.depths) c.max(deepest);
    if (this.view.maxDepth >= this.depth || this.view.maxDepth > deepest) this.view.maxDepth = deepest;
    this.view.minDepth = Math.min(this.view.minDepth, this.view.maxDepth);
    this.depth = deepest;
    for (const c of this.depths) c.updateDisplay();
    this.edit.show(scene);
  }

  /** Says when a number field did not take what was typed: lil-gui's fields, as the typing
   * leaves them (a capturing blur comes before their own, which shows the value they keep), and
   * the log sliders, which send `REFUSED` themselves. */
  private sayRefusals(say: (refusal: Refusal) => void): void {
    const root = this.gui.domElement;
    root.addEventListener(REFUSED, (e) => say((e as CustomEvent<Refusal>).detail));
    const field = (target: EventTarget | null) => {
      const c = this.gui.controllersRecursive().find((c) => c instanceof NumberController && c.$input === target);
      return c instanceof NumberController ? c : null;
    };
    // Each field's number as it was when the typing began: lil-gui takes a number from the part
    // of the text it can read at every key ("12" of "12abc"), which goes back if all of it is no
    // number.
    const before = new Map<NumberController, { value: number; text: string }>();
    root.addEventListener(
      'focus',
      (e) => {
        const c = field(e.target);
        if (c) before.set(c, { value: c.getValue(), text: c.$input.value });
      },
      true,
    );
    root.addEventListener(
      'blur',
      (e) => {
        const c = field(e.target);
        // Left with nothing typed (after Enter gave the keyboard back, say): nothing to say, and
        // what was said of its last number stays.
        if (!c || c.$input.value === before.get(c)?.text) return;
        const text = typedIn(c.$input);
        const typed = typedNumber(text ?? '');
        const was = before.get(c)?.value;
        if (!Number.isFinite(typed) && was !== undefined && c.getValue() !== was) c.setValue(was);
        const step = c._stepExplicit ? Number(c._step) : undefined;
        sayIfRefused(c.$input, c.$name.textContent ?? '', text, typed, c._min, c._max, c.getValue(), step);
      },
      true,
    );
  }
}
