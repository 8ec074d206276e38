// The control panel (lil-gui). Scene controls make an edit of whatever scene is current and
// hand it to `commit`; the core validates the result, and on refusal the app calls `show` with
// the scene that is still running, so the panel never disagrees with what runs. View controls
// change only how things are drawn.
import GUI, { type Controller } from 'lil-gui';
import type { Camera, Scene, TerrainPreset, UniformField } from '../engine/schema';
import type { ModelOptions } from '../app/models';

import type { ViewSettings } from '../runtime/runtime';
import { EditPanel, type EditHandlers } from './editpanel';

export interface PanelHandlers extends EditHandlers {
  view: (view: ViewSettings) => void;
  /** A scene from the preset menu, by name. */
  preset: (name: string) => void;
  addModel: () => void;
  addModelUrl: () => void;
  /** The camera menu: follow an object, or stay where the camera is, turnable or fixed. */
  camera: (kind: Camera['kind']) => void;
}

const PRESETS: Record<string, string> = {
  'Cloud over terrain (Figure 4)': 'cloud',
  'Airplane through a canyon (Figure 5)': 'canyon',
  'Three airplanes in the canyon': 'squadron',
  'Two airplanes head-on': 'head_on',
};

interface SceneControls {
  preset: TerrainPreset;
  seed: number;
  size: number;
  resolution: number;
  n: number;
  maxDepth: number;
  deadSpace: number;
  strength: number;
  surfaceMultiplier: number;
  windX: number;
  windZ: number;
  gravity: number;
  particles: number;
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
    resolution: scene.terrain.resolution,
    n: scene.tree.max_per_leaf,
    maxDepth: scene.tree.max_depth,
    deadSpace: scene.tree.dead_space,
    strength: scene.tree.strength,
    surfaceMultiplier: scene.tree.surface_multiplier,
    windX: wind[0],
    windZ: wind[2],
    gravity: -gravity[1],
    particles: scene.emitters[0]?.count ?? 0,
    guard: scene.step.guard,
  };
}

/** `scene` with the first field of `kind` given a new acceleration (added, acting everywhere,
 * if there is none). */
function withAcceleration(
  scene: Scene,
  kind: UniformField['kind'],
  change: (a: [number, number, number]) => [number, number, number],
): Scene {
  const i = scene.fields.findIndex((f) => f.kind === kind);
  const fields =
    i < 0
      ? [...scene.fields, { kind, acceleration: change([0, 0, 0]), region: null }]
      : scene.fields.map((f, j) => (j === i ? { ...f, acceleration: change(f.acceleration) } : f));
  return { ...scene, fields };
}

/** Each control writes its own value into a scene and nothing else, so that an edit still
 * waiting to be applied before it keeps what it did. */
const SETTERS: { [K in keyof SceneControls]: (s: Scene, value: SceneControls[K]) => Scene } = {
  preset: (s, preset) => ({ ...s, terrain: { ...s.terrain, preset } }),
  seed: (s, seed) => ({ ...s, terrain: { ...s.terrain, seed } }),
  size: (s, size) => ({ ...s, terrain: { ...s.terrain, size } }),
  resolution: (s, resolution) => ({ ...s, terrain: { ...s.terrain, resolution } }),
  n: (s, max_per_leaf) => ({ ...s, tree: { ...s.tree, max_per_leaf } }),
  maxDepth: (s, max_depth) => ({ ...s, tree: { ...s.tree, max_depth } }),
  deadSpace: (s, dead_space) => ({ ...s, tree: { ...s.tree, dead_space } }),
  strength: (s, strength) => ({ ...s, tree: { ...s.tree, strength } }),
  surfaceMultiplier: (s, surface_multiplier) => ({ ...s, tree: { ...s.tree, surface_multiplier } }),
  windX: (s, x) => withAcceleration(s, 'wind', (a) => [x, a[1], a[2]]),
  windZ: (s, z) => withAcceleration(s, 'wind', (a) => [a[0], a[1], z]),
  gravity: (s, g) => withAcceleration(s, 'gravity', (a) => [a[0], -g, a[2]]),
  particles: (s, count) => ({ ...s, emitters: s.emitters.map((e, i) => (i === 0 ? { ...e, count } : e)) }),
  guard: (s, guard) => ({ ...s, step: { ...s.step, guard } }),
};

export class Panel {
  readonly gui: GUI;
  readonly edit: EditPanel;
  private readonly controls: SceneControls;
  private readonly controllers: Controller[] = [];
  private readonly camera = { kind: 'orbit' as Camera['kind'] };
  private readonly cameraControl: Controller;

  constructor(container: HTMLElement, view: ViewSettings, models: ModelOptions, on: PanelHandlers) {
    this.gui = new GUI({ container, title: 'octofield' });
    const menu = { scene: 'cloud' };
    this.gui.add(menu, 'scene', PRESETS).name('Scene').onChange((name: string) => on.preset(name));
    const onView = on.view;
    // Placeholders until `show` puts the running scene's values in.
    this.controls = {
      preset: 'valley_ridge', seed: 0, size: 1, resolution: 2, n: 0, maxDepth: 0, deadSpace: 0,
      strength: 0, surfaceMultiplier: 0, windX: 0, windZ: 0, gravity: 0, particles: 0, guard: true,
    };
    const add = <K extends keyof SceneControls>(folder: GUI, key: K, ...args: unknown[]) => {
      const c = (folder.add as (o: object, k: string, ...a: unknown[]) => Controller)(this.controls, key, ...args);
      c.onFinishChange((value: SceneControls[K]) => on.commit((latest) => SETTERS[key](latest, value)));
      this.controllers.push(c);
      return c;
    };
    const terrain = this.gui.addFolder('Terrain');
    add(terrain, 'preset', {
      'Valley and ridge': 'valley_ridge', Canyon: 'canyon', 'Rolling hills': 'rolling', 'Sines (benchmark)': 'sines',
    }).name('Preset');
    add(terrain, 'seed', 0, 9999, 1).name('Seed');
    add(terrain, 'size', 10, 1000, 1).name('Size');
    add(terrain, 'resolution', 2, 513, 1).name('Resolution');
    // The minimums let a bad value reach the core, whose message says what is wrong with it.
    const field = this.gui.addFolder('Octree field (section 3)');
    add(field, 'n', 0, 64, 1).name('N (max per leaf)');
    add(field, 'maxDepth', 0, 14, 1).name('Max depth');
    add(field, 'deadSpace', 0, 40, 0.5).name('Dead space');
    add(field, 'strength', 0, 10, 0.1).name('Strength');
    add(field, 'surfaceMultiplier', 0, 50, 0.5).name('Surface ×');
    const forces = this.gui.addFolder('Uniform fields');
    add(forces, 'windX', -30, 30, 0.5).name('Wind x');
    add(forces, 'windZ', -30, 30, 0.5).name('Wind z');
    add(forces, 'gravity', -5, 30, 0.1).name('Gravity');
    // Beyond the paper, which concedes its fields do not guarantee avoidance (section 3).
    const guard = this.gui.addFolder('Collision guard (beyond the paper)');
    add(guard, 'guard').name('Stop what the field misses');
    const cloud = this.gui.addFolder('Cloud');
    add(cloud, 'particles', 0, 1_000_000, 1).name('Particles (first emitter)');
    const look = this.gui.addFolder('Overlay');
    const viewChanged = () => onView(view);
    look.add(view, 'boxes').name('Octree leaves').onChange(viewChanged);
    look.add(view, 'arrows').name('Force arrows').onChange(viewChanged);
    look.add(view, 'minDepth', 1, 20, 1).name('Min depth').onChange(viewChanged);
    look.add(view, 'maxDepth', 1, 20, 1).name('Max depth').onChange(viewChanged);
    look.add(view, 'slice', ['none', 'x', 'y', 'z']).name('Slice axis').onChange(viewChanged);
    look.add(view, 'slicePosition', 0, 1, 0.01).name('Slice at').onChange(viewChanged);
    look.add(view, 'fields').name('Field boxes').onChange(viewChanged);
    this.cameraControl = look
      .add(this.camera, 'kind', { 'Orbit (drag to turn)': 'orbit', 'Fixed (as it is now)': 'fixed', 'Follow a moving object': 'follow' })
      .name('Camera')
      .onChange((kind: Camera['kind']) => on.camera(kind));
    this.edit = new EditPanel(this.gui.addFolder('Edit the scene'), on);
    const mine = this.gui.addFolder('Your model (.glb, .gltf)');
    mine.add({ add: on.addModel }, 'add').name('Add a model… (or drop a file)');
    mine.add({ add: on.addModelUrl }, 'add').name('Add a model from a link…');
    mine.add(models, 'moving', { 'As an obstacle': false, 'As a moving object': true }).name('Add it');
    mine.add(models, 'tessellate').name('Tessellate (section 3)');
    mine.add(models, 'edgeFraction', 0.02, 0.5, 0.01).name('Edge / model size');
  }

  /** Shows view settings changed elsewhere. */
  refresh(): void {
    for (const c of this.gui.controllersRecursive()) c.updateDisplay();
  }

  /** Shows what the camera does now. */
  showCamera(kind: Camera['kind']): void {
    this.camera.kind = kind;
    this.cameraControl.updateDisplay();
  }

  /** Shows the scene that runs now. */
  show(scene: Scene): void {
    Object.assign(this.controls, controlsOf(scene));
    for (const c of this.controllers) c.updateDisplay();
    this.edit.show(scene);
  }
}
