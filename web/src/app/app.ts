// The main page: the engine worker, the three.js views, the panel and the loop that ties them.
// State flows one way: a changed Scene goes to the engine; what the engine sends back is drawn.
import * as THREE from 'three';
import { EngineClient, type Loaded, type Stepped } from '../engine/client';
import type { Scene, Stats } from '../engine/schema';
import { FieldView } from '../view3d/fields';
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
  readonly messages: Messages;
  private readonly progress: Progress;
  private readonly statsPanel: StatsPanel;
  private readonly panel: Panel;
  private readonly engine: EngineClient;
  private readonly view: ViewSettings = {
    boxes: false, arrows: false, minDepth: 1, maxDepth: 20, slice: 'none', slicePosition: 1, fields: true,
  };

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
    this.messages = new Messages(root);
    this.progress = new Progress(root);
    this.statsPanel = new StatsPanel(root.querySelector<HTMLElement>('.stats-box')!);
    this.panel = new Panel(
      root.querySelector<HTMLElement>('.panel')!,
      this.view,
      (scene) => void this.load(scene).catch(() => undefined),
      () => this.applyView(),
    );
    this.engine = new EngineClient((loaded, reason) => {
      this.messages.error(`The engine stopped (${reason}) and was restarted with the last good scene.`);
      this.accept(loaded);
    });
    this.wireButtons(root);
    requestAnimationFrame((t) => this.frame(t));
  }

  /** Loads a scene; on refusal shows why and keeps the running one. */
  async load(scene: Scene, fresh = false): Promise<void> {
    const started = performance.now();
    try {
      const loaded = await this.engine.load(JSON.stringify(scene), fresh, (f) => {
        if (performance.now() - started > 100) this.progress.update('Building the octree field', f);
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

  /** Loads the core's default scene: the paper's cloud demo. */
  async loadDefault(): Promise<void> {
    await this.load(JSON.parse(await this.engine.defaultScene()) as Scene);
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
