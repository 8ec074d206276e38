// The main page: the engine worker, the three.js views, the panel and the loop that ties them.
// State flows one way: a changed Scene goes to the engine; what the engine sends back is drawn.
import * as THREE from 'three';
import { EngineClient, type Loaded, type Stepped } from '../engine/client';
import type { Scene, Stats } from '../engine/schema';
import { MAX_FILE_BYTES, objectName, placeModel, uniqueMeshName, type ModelOptions } from './models';
import { FieldView } from '../view3d/fields';
import { ObjectsView } from '../view3d/objects';
import { OverlayView } from '../view3d/overlay';
import { ParticleView } from '../view3d/particles';
import { Stage } from '../view3d/stage';
import { TerrainView } from '../view3d/terrain';
import { Messages, Progress } from '../ui/messages';
import { Panel, type ViewSettings } from '../ui/panel';
import { StatsPanel, type ShownStats } from '../ui/stats';

/** How often the stats panel asks the engine to measure the particles. */
const STATS_EVERY_MS = 250;
/** At most this many steps per frame when the page falls behind real time. */
const MAX_STEPS_PER_FRAME = 3;

export class App {
  readonly stage: Stage;
  readonly terrain: TerrainView;
  readonly particles: ParticleView;
  readonly overlay: OverlayView;
  readonly fields: FieldView;
  readonly objects: ObjectsView;
  readonly messages: Messages;
  private readonly progress: Progress;
  private readonly statsPanel: StatsPanel;
  private readonly panel: Panel;
  private readonly engine: EngineClient;
  private readonly view: ViewSettings = {
    boxes: false, arrows: false, minDepth: 1, maxDepth: 20, slice: 'none', slicePosition: 1, fields: true, follow: false,
  };
  readonly modelOptions: ModelOptions = { moving: false, tessellate: true, edgeFraction: 0.1 };
  private presets: [string, Scene][] = [];
  /** How long the last model took to come in: read and import, then build its field. */
  lastModel: { importMs: number; fieldMs: number; doneAt: number } | null = null;

  private current: Scene | null = null;
  private volume = new THREE.Box3();
  private latest: ShownStats | null = null;
  private recycled: Float32Array | null = null;
  private playing = true;
  private inFlight: Promise<unknown> | null = null;
  private lastStats = 0;
  private lastFrame = performance.now();
  private owed = 0;
  private fps = 60;
  private stepMs = 0;

  constructor(root: HTMLElement) {
    const viewport = root.querySelector<HTMLElement>('.viewport')!;
    this.stage = new Stage(viewport);
    this.terrain = new TerrainView(this.stage.scene);
    this.particles = new ParticleView(this.stage.scene);
    this.overlay = new OverlayView(this.stage.scene);
    this.fields = new FieldView(this.stage.scene);
    this.objects = new ObjectsView(this.stage.scene);
    this.messages = new Messages(root);
    this.progress = new Progress(root);
    this.statsPanel = new StatsPanel(root.querySelector<HTMLElement>('.stats-box')!);
    this.panel = new Panel(
      root.querySelector<HTMLElement>('.panel')!,
      this.view,
      this.modelOptions,
      {
        scene: (scene) => void this.load(scene).catch(() => undefined),
        view: () => this.applyView(),
        preset: (name) => void this.loadPreset(name).catch(() => undefined),
        addModel: () => root.querySelector<HTMLInputElement>('input[type=file]')!.click(),
      },
    );
    this.engine = new EngineClient((loaded, reason) => {
      this.messages.error(`The engine stopped (${reason}) and was restarted with the last good scene.`);
      this.accept(loaded);
    });
    this.wireButtons(root);
    this.wireModels(root);
    requestAnimationFrame((t) => this.frame(t));
  }

  /** Loads a scene; on refusal shows why and keeps the running one. */
  async load(scene: Scene, fresh = false): Promise<void> {
    const started = performance.now();
    try {
      const loaded = await this.engine.load(JSON.stringify(scene), fresh, (f) => {
        if (performance.now() - started > 100) this.progress.update('Building the octree fields', f);
      });
      this.accept(loaded);
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      this.messages.error(`Not applied: ${message}`);
      if (this.current) this.panel.show(this.current);
      throw error;
    } finally {
      this.progress.done();
    }
  }

  private accept(loaded: Loaded): void {
    const scene = JSON.parse(loaded.scene) as Scene;
    const first = this.current === null;
    this.current = scene;
    if (loaded.terrain) this.terrain.update(loaded.terrain);
    if (loaded.leaves) this.overlay.update(loaded.leaves);
    if (loaded.objects) this.objects.update(loaded.objects);
    this.objects.setPoses(loaded.poses);
    if (loaded.leftOut.length > 0) {
      this.messages.info(
        `Left out: ${loaded.leftOut.join(', ')}. An imported model cannot travel in a scene's link; add the file again.`,
      );
    }
    this.volume = this.fieldVolume(scene);
    this.fields.update(scene.fields, this.volume);
    this.recycled = this.particles.setPositions(loaded.positions);
    this.setStats(loaded.stats);
    this.panel.show(scene);
    this.applyView();
    if (first) this.stage.frame(this.terrain.bounds());
  }

  /** The terrain's surrounding volume, from its bounds and the dead space (paper section 3). */
  private fieldVolume(scene: Scene): THREE.Box3 {
    const box = this.terrain.bounds();
    const size = box.getSize(new THREE.Vector3());
    const side = Math.max(size.x, size.y, size.z) + 2 * scene.tree.dead_space;
    return new THREE.Box3().setFromCenterAndSize(box.getCenter(new THREE.Vector3()), new THREE.Vector3(side, side, side));
  }

  private applyView(): void {
    const v = this.view;
    this.overlay.show(v.boxes, v.arrows);
    const axis = { none: -1, x: 0, y: 1, z: 2 }[v.slice];
    const lo = axis >= 0 ? this.volume.min.getComponent(axis) : 0;
    const hi = axis >= 0 ? this.volume.max.getComponent(axis) : 0;
    this.overlay.filter({ minDepth: v.minDepth, maxDepth: v.maxDepth, sliceAxis: axis, slice: lo + (hi - lo) * v.slicePosition });
    this.fields.group.visible = v.fields;
  }

  private setStats(stats: Stats): void {
    this.latest = { ...stats, step_ms: this.stepMs, fps: this.fps };
    this.statsPanel.show(this.latest);
  }

  private accepted(stepped: Stepped): void {
    this.stepMs = stepped.stepMs;
    this.recycled = this.particles.setPositions(stepped.positions);
    this.objects.setPoses(stepped.poses);
    if (stepped.stats) this.setStats(stepped.stats);
  }

  /** Runs `steps` steps now (after any under way); resolves once positions and stats are back. */
  async step(steps: number, stats = true): Promise<void> {
    while (this.inFlight) await this.inFlight;
    const request = this.engine.step(steps, this.recycled, stats).then((s) => this.accepted(s));
    this.recycled = null;
    this.inFlight = request;
    try {
      await request;
    } finally {
      this.inFlight = null;
    }
  }

  setPlaying(playing: boolean): void {
    this.playing = playing;
    document.querySelector<HTMLButtonElement>('[data-action=play]')!.textContent = playing ? 'Pause' : 'Play';
    this.owed = 0;
  }

  private frame(now: number): void {
    const dt = Math.min(now - this.lastFrame, 250);
    this.lastFrame = now;
    if (dt > 0) this.fps += (1000 / dt - this.fps) * 0.1;
    if (this.playing && this.current && !this.inFlight) {
      this.owed += dt / (1000 * this.current.step.dt);
      const steps = Math.min(MAX_STEPS_PER_FRAME, Math.floor(this.owed));
      if (steps > 0) {
        this.owed -= steps;
        const wantStats = now - this.lastStats > STATS_EVERY_MS;
        if (wantStats) this.lastStats = now;
        this.step(steps, wantStats).catch((e: unknown) => this.messages.error(String(e)));
      }
      this.owed = Math.min(this.owed, MAX_STEPS_PER_FRAME);
    }
    this.particles.setPixelsPerUnit(this.stage.pixelsPerUnit());
    const followed = this.view.follow ? this.followedObject() : null;
    if (followed !== null) {
      const pose = this.objects.pose(followed);
      if (pose) this.stage.follow(pose.position, pose.forward, dt / 1000);
    }
    this.stage.render();
    requestAnimationFrame((t) => this.frame(t));
  }

  private wireButtons(root: HTMLElement): void {
    const on = (action: string, f: () => void) =>
      root.querySelector<HTMLButtonElement>(`[data-action=${action}]`)!.addEventListener('click', f);
    on('play', () => this.setPlaying(!this.playing));
    on('step', () => {
      this.setPlaying(false);
      void this.step(1);
    });
    on('reset', () => {
      if (this.current) void this.load(this.current, true).catch(() => undefined);
    });
  }

  /** Loads the preset menu's first scene: the paper's cloud demo. */
  async loadDefault(): Promise<void> {
    this.presets = await this.engine.presets();
    await this.load(this.presets[0][1]);
  }

  async loadPreset(name: string): Promise<void> {
    const preset = this.presets.find(([n]) => n === name);
    if (!preset) throw new Error(`no scene preset "${name}"`);
    await this.load(preset[1], true);
    this.stage.frame(this.terrain.bounds());
    // A flight is best seen from behind the airplane.
    this.view.follow = preset[1].objects.some((o) => o.moving);
    this.panel.refresh();
  }

  /** The first moving object, which the follow camera follows. */
  private followedObject(): number | null {
    const i = this.current?.objects.findIndex((o) => o.moving) ?? -1;
    return i >= 0 && i < this.objects.count ? i : null;
  }

  /** Adds a .glb or .gltf file to the scene as an object; on any failure the scene is kept. */
  async addModel(file: File): Promise<void> {
    if (!this.current) return;
    if (file.size > MAX_FILE_BYTES) {
      this.messages.error(`${objectName(file.name)} is too large: ${(file.size / 2 ** 20).toFixed(0)} MiB, more than the limit of 200 MiB.`);
      return;
    }
    const display = objectName(file.name);
    const meshName = uniqueMeshName(this.current, display);
    try {
      this.progress.update(`Reading ${display}`, 0);
      const start = performance.now();
      const summary = await this.engine.import(meshName, file);
      const imported = performance.now();
      const spec = placeModel(summary, this.groundUnderTarget(), this.modelOptions, display);
      await this.load({ ...this.current, objects: [...this.current.objects, spec] });
      const doneAt = performance.now();
      this.lastModel = { importMs: imported - start, fieldMs: doneAt - imported, doneAt };
      const skipped = summary.skipped.length > 0 ? ` Skipped: ${summary.skipped.join('; ')}` : '';
      this.messages.info(`Added ${display}: ${summary.triangles.toLocaleString('en')} triangles, as ${this.modelOptions.moving ? 'a moving object' : 'an obstacle'}.${skipped}`);
    } catch (error) {
      this.messages.error(`${display} could not be added: ${error instanceof Error ? error.message : String(error)}`);
    } finally {
      this.progress.done();
    }
  }

  /** The terrain's surface under the point the camera orbits. */
  private groundUnderTarget(): [number, number, number] {
    const t = this.stage.controls.target;
    const ray = new THREE.Raycaster(new THREE.Vector3(t.x, 1e4, t.z), new THREE.Vector3(0, -1, 0));
    const hit = ray.intersectObject(this.terrain.mesh)[0];
    return [t.x, hit ? hit.point.y : t.y, t.z];
  }

  private wireModels(root: HTMLElement): void {
    const picker = root.querySelector<HTMLInputElement>('input[type=file]')!;
    picker.addEventListener('change', () => {
      const file = picker.files?.[0];
      picker.value = '';
      if (file) void this.addModel(file);
    });
    root.addEventListener('dragover', (e) => {
      e.preventDefault();
      root.classList.add('dropping');
    });
    root.addEventListener('dragleave', () => root.classList.remove('dropping'));
    root.addEventListener('drop', (e) => {
      e.preventDefault();
      root.classList.remove('dropping');
      const file = e.dataTransfer?.files[0];
      if (file) void this.addModel(file);
    });
  }

  stats(): ShownStats | null {
    return this.latest;
  }

  scene(): Scene | null {
    return this.current;
  }

  positions(): Float32Array {
    const attribute = this.particles.points.geometry.getAttribute('position');
    return attribute ? new Float32Array(attribute.array as Float32Array) : new Float32Array();
  }
}
