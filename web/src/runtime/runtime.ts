// A running scene on a page: the engine worker, the three.js views and the loop that ties
// them, with no chrome. The full app, the embed page and the <octofield-scene> element each
// wrap one. State flows one way: a Scene goes to the engine; what comes back is drawn.
import * as THREE from 'three';
import { EngineClient, type Loaded, type Stepped } from '../engine/client';
import type { Answers, EngineInfo, ImportSummary, ModelFiles, Question } from '../engine/protocol';
import type { Camera, Scene, Stats } from '../engine/schema';
import { FieldView } from '../view3d/fields';
import { ObjectsView } from '../view3d/objects';
import { OverlayView } from '../view3d/overlay';
import { ParticleView } from '../view3d/particles';
import { Stage, SUN_DIRECTION } from '../view3d/stage';
import { TerrainView } from '../view3d/terrain';

/** How often the running scene's stats are measured. */
const STATS_EVERY_MS = 250;
/** About how long the frame rate is averaged over. */
const FPS_MS = 500;
/** How much room the camera leaves around objects it frames on their own. */
const FRAME_AROUND_OBJECTS = 8;

/** At most this many steps per frame when the page falls behind real time. */
const MAX_STEPS_PER_FRAME = 3;

export interface ViewSettings {
  boxes: boolean;
  arrows: boolean;
  minDepth: number;
  maxDepth: number;
  slice: 'none' | 'x' | 'y' | 'z';
  /** Where the slice cuts, from 0 (the volume's low side) to 1. */
  slicePosition: number;
  fields: boolean;
}

export const DEFAULT_VIEW: ViewSettings = {
  boxes: false,
  arrows: false,
  minDepth: 1,
  maxDepth: 20,
  slice: 'none',
  slicePosition: 1,
  fields: true,
};

type V3 = [number, number, number];

/** Where the camera is and what it looks at. */
export interface Pose {
  position: V3;
  target: V3;
}

/** How a load treats the scene's camera: `move` there (a link, a kept scene), `frame` there
 * (a preset, the first visit: an orbit or fixed camera is then drawn back from its direction
 * until the terrain and what is over it fit the page, whatever its shape), or only `adopt` what
 * it follows and whether the reader may turn it, from where the camera is (an edit, which must
 * not jerk the view; it carries the camera as it was). */
export type CameraOnLoad = 'move' | 'frame' | 'adopt';

/** A camera pose as a scene keeps it: to a thousandth of a unit, so that a camera at rest reads
 * the same however often the orbit controls have gone over it. */
const kept = (v: THREE.Vector3): V3 => v.toArray().map((x) => Math.round(x * 1000) / 1000) as V3;

/** Whether a camera rides along with an object (behind it, or above it). */
const rides = (c: Camera): c is Extract<Camera, { object: number }> => c.kind === 'follow' || c.kind === 'overhead';

/** The stats panel's numbers: the engine's measurements and the page's own timings. */
export interface ShownStats extends Stats {
  /** Milliseconds per simulation step, measured in the engine worker. */
  step_ms: number;
  /** Frames drawn per second. */
  fps: number;
  /** Which module runs the engine, on how many threads (null until it has started). */
  engine: EngineInfo | null;
}

export interface RuntimeEvents {
  /** A scene is running (first load, change, reset, or a restart after a crash). */
  loaded?(scene: Scene, loaded: Loaded): void;
  /** A scene is drawn: what the page draws of it must follow at once, before `loaded` (which
   * waits for the overlay and the stats), so that a click meets what `scene()` says is there. */
  shown?(scene: Scene): void;
  stats?(stats: ShownStats): void;
  /** A step went by (after its positions were drawn). */
  stepped?(steps: number): void;
  /** A long build is under way (`fraction`), or over (`null`). */
  progress?(fraction: number | null): void;
  /** The engine stopped and was restarted with the last scene that loaded. */
  restarted?(reason: string): void;
  /** The engine cannot run any more (its files did not load, or it kept stopping). */
  failed?(reason: string): void;
  /** The engine's module on its way, as it first starts (`EngineEvents.fetching`). */
  fetching?(loaded: number, total: number | null): void;
  /** Everything that moves has left the terrain (`isOver`). */
  ended?(): void;
}

export class Runtime {
  readonly stage: Stage;
  readonly terrain: TerrainView;
  readonly particles: ParticleView;
  readonly overlay: OverlayView;
  readonly fields: FieldView;
  readonly objects: ObjectsView;
  readonly engine: EngineClient;
  readonly view: ViewSettings = { ...DEFAULT_VIEW };

  private current: Scene | null = null;
  private builtInMs = 0;
  private volume = new THREE.Box3();
  private latest: ShownStats | null = null;
  private recycled: Float32Array | null = null;
  private recycledPoses: Float32Array | null = null;
  private stopped = false;
  /** What the camera does now: the scene's camera as the reader has moved it since. */
  private viewpoint: Camera = { kind: 'orbit', position: [0, 0, 0], target: [0, 0, 0] };
  /** The object the camera rides with, when it is built (an object left out is not). */
  private followed: THREE.Object3D | null = null;
  /** The camera the scene started with, and how it was put there: what Reset goes back to. */
  private start: { camera: Camera; how: CameraOnLoad } | null = null;
  /** Whether the scene is over (`isOver`), as of the last stats. */
  private over = false;
  /** Whether something that moves has been over the terrain since the scene was loaded. */
  private been = false;
  /** What `dispose` undoes besides the engine and the stage: listeners and observers. */
  private readonly disposers: (() => void)[] = [];
  private playing = true;
  /** Reasons the clock is held (hidden tab, out of view) apart from the user's pause. */
  private holds = new Set<string>();
  private inFlight: Promise<unknown> | null = null;
  private lastStats = 0;
  private lastFrame = performance.now();
  private owed = 0;
  private fps = 60;
  private stepMs = 0;

  constructor(
    viewport: HTMLElement,
    private readonly events: RuntimeEvents = {},
  ) {
    this.stage = new Stage(viewport);
    this.terrain = new TerrainView(this.stage.scene, SUN_DIRECTION);
    this.particles = new ParticleView(this.stage.scene, SUN_DIRECTION);
    this.overlay = new OverlayView(this.stage.scene);
    this.fields = new FieldView(this.stage.scene);
    this.objects = new ObjectsView(this.stage.scene);
    this.engine = new EngineClient({
      restarted: (loaded, reason, crashed) => {
        void this.accept(loaded).then(() => {
          if (crashed) this.events.restarted?.(reason);
        });
      },
      failed: (reason) => this.events.failed?.(reason),
      fetching: (loaded, total) => this.events.fetching?.(loaded, total),
    });
    requestAnimationFrame((t) => this.frame(t));
  }

  /** Builds a scene (`fresh`: from its first step; otherwise only what changed), and puts the
   * camera where the scene says or keeps it (`camera`); rejects with the engine's reason and
   * keeps the running one. */
  async load(scene: Scene, fresh = false, camera: CameraOnLoad = 'adopt'): Promise<void> {
    const started = performance.now();
    try {
      const loaded = await this.engine.load(JSON.stringify(scene), fresh, (f) => {
        if (performance.now() - started > 100) this.events.progress?.(f);
      });
      this.builtInMs = loaded.buildMs;
      await this.accept(loaded, camera);
    } finally {
      this.events.progress?.(null);
    }
  }

  /** Stops a build that has run for `after` milliseconds, for a new scene that should not wait
   * for it; the scene that ran before comes back (`EngineClient.cancelBuild`). */
  cancelBuild(why: string, after = 0): boolean {
    return this.engine.cancelBuild(why, after);
  }

  /** Shows a scene the engine built, then (as a request of their own, so that no build waits
   * for them) its overlay's leaves if the overlay is on and its stats, and only then says it is
   * loaded. A stopped engine leaves the overlay empty and the stats as they were. */
  private async accept(loaded: Loaded, camera: CameraOnLoad = 'adopt'): Promise<void> {
    const scene = JSON.parse(loaded.scene) as Scene;
    const first = this.current === null;
    if (loaded.terrain) {
      this.terrain.update(loaded.terrain);
      this.stage.light(this.terrain.bounds());
    }
    if (loaded.rebuilt.field) this.overlay.invalidate();
    if (loaded.objects) this.objects.update(loaded.objects);
    this.objects.setPoses(loaded.poses);
    this.stage.setShadows(this.objects.count > 0);
    this.stage.shadowsChanged();
    if (loaded.terrain) this.stage.fitDepth(this.terrain.bounds());
    this.current = scene;
    this.volume = this.fieldVolume(scene);
    this.fields.update(scene.fields, this.volume);
    this.recycled = this.particles.setPositions(loaded.positions);
    this.over = false;
    this.been = false;
    this.setCamera(scene.camera, first && camera === 'adopt' ? 'move' : camera);
    this.events.shown?.(scene);
    this.stage.invalidate();
    try {
      await this.applyView();
      this.setStats(await this.engine.stats());
    } catch {
      // The engine stopped meanwhile: it says so itself, and a restart loads the scene again.
    }
    this.events.loaded?.(scene, loaded);
  }

  /** The camera as it is now, as a scene keeps it. */
  camera(): Camera {
    const c = this.viewpoint;
    return rides(c) ? c : { kind: c.kind, ...this.pose() };
  }

  /** Where the camera is and what it looks at now. */
  pose(): Pose {
    return { position: kept(this.stage.camera.position), target: kept(this.stage.controls.target) };
  }

  /** Makes `camera` the camera: riding with an object of the running scene (at once behind or
   * above it, unless only adopted), or at its pose and turnable by the reader or fixed there.
   * A camera put somewhere (not adopted) is what Reset goes back to. */
  setCamera(camera: Camera, how: CameraOnLoad = 'move'): void {
    this.viewpoint = camera;
    this.followed = rides(camera) ? this.objects.mesh(camera.object) : null;
    if (how !== 'adopt') {
      this.start = { camera, how };
      this.stage.updateMatrices();
      if (rides(camera)) {
        if (this.followed) this.stage.ride(camera.kind, this.followed, null);
      } else {
        this.stage.look(camera.position, camera.target);
        if (how === 'frame') this.frameScene();
      }
    }
    this.stage.setTurnable(camera.kind === 'orbit');
    this.stage.invalidate();
  }

  /** From the camera's direction, as near as the terrain and the objects on or over it fit the
   * page; objects flying far above it (the head-on airplanes) on their own, or they would be
   * specks over a distant terrain. */
  private frameScene(): void {
    const terrain = this.terrain.bounds();
    const things = this.objects.bounds();
    const high = !things.isEmpty() && things.min.y > terrain.max.y + terrain.getSize(new THREE.Vector3()).x / 4;
    this.stage.frame(high ? things.expandByScalar(FRAME_AROUND_OBJECTS) : terrain.union(things));
  }

  /** Puts the camera back where the scene started (Reset). */
  resetCamera(): void {
    if (this.start) this.setCamera(this.start.camera, this.start.how);
  }

  /** The first moving object of the running scene that is built, by its index, or -1: what a
   * camera asked to ride along rides with. */
  firstMoving(): number {
    return this.current?.objects.findIndex((o, index) => o.moving && this.objects.mesh(index) !== null) ?? -1;
  }

  /** How far down the canyon the followed object has come (else the first moving one: a
   * camera turned by hand mid-flight lost the bar), 0 to 1: from where the scene starts it to
   * the terrain's far (high x) side. From its start, not the terrain's near side: the
   * squadron's leader starts 44 units in, and its bar stood at 28 % before it had flown. Null
   * with nothing moving, no canyon to follow, or a start past the far side. */
  courseProgress(): number | null {
    const flying = this.followed ?? this.objects.mesh(this.firstMoving());
    if (!flying || this.current?.terrain.preset !== 'canyon') return null;
    const start = this.current.objects[flying.userData.object as number]?.position[0];
    if (start === undefined) return null;
    const end = this.terrain.bounds().max.x;
    if (start >= end) return null;
    return THREE.MathUtils.clamp((flying.position.x - start) / (end - start), 0, 1);
  }

  /** Whether nothing that moves is over the terrain any more, and something was since the scene
   * was loaded: every particle has left it and every moving object is past its edges (the cloud
   * of Figure 4j has gone, the airplanes are out of the canyon). A scene with nothing that moves
   * is never over, nor one whose cloud starts beside the terrain (it was over at step 0, and
   * Replay ran it while saying so). */
  private isOver(stats: Stats): boolean {
    const gone = this.nothingOverTerrain(stats);
    this.been ||= !gone;
    return this.been && gone;
  }

  private nothingOverTerrain(stats: Stats): boolean {
    const scene = this.current;
    if (!scene) return false;
    const box = this.terrain.bounds();
    const moving = scene.objects
      .map((o, index) => (o.moving ? this.objects.mesh(index) : null))
      .filter((m): m is THREE.Object3D => m !== null);
    if (stats.particles === 0 && moving.length === 0) return false;
    const outside = (p: THREE.Vector3) => p.x < box.min.x || p.x > box.max.x || p.z < box.min.z || p.z > box.max.z;
    return stats.over_terrain === 0 && moving.every((m) => outside(m.position));
  }

  /** How long the worker took to build the last scene it loaded, in milliseconds (its own
   * clock: not the page's time to show it). */
  get lastBuildMs(): number {
    return this.builtInMs;
  }

  /** Whether the scene is over: see `isOver`. */
  get ended(): boolean {
    return this.over;
  }

  /** Whether the terrain's tree is too large for the overlay to draw (known once it was
   * asked to draw it). */
  get overlayTooLarge(): boolean {
    return this.overlay.tooLarge;
  }

  /** The terrain's surrounding volume, from its bounds and the dead space (paper section 3). */
  private fieldVolume(scene: Scene): THREE.Box3 {
    const box = this.terrain.bounds();
    const size = box.getSize(new THREE.Vector3());
    const side = Math.max(size.x, size.y, size.z) + 2 * scene.tree.dead_space;
    return new THREE.Box3().setFromCenterAndSize(box.getCenter(new THREE.Vector3()), new THREE.Vector3(side, side, side));
  }

  /** Applies `view` (changed by the caller) to the drawing; the overlay's leaves are asked of
   * the engine the first time it is shown after the field was built. Resolves when they are
   * drawn (or the engine, stopped, could not give them); never rejects. */
  async applyView(): Promise<void> {
    const v = this.view;
    this.overlay.show(v.boxes, v.arrows);
    this.applyFilter();
    if ((v.boxes || v.arrows) && this.overlay.stale) {
      try {
        if (await this.overlay.fill(() => this.engine.leaves())) this.stage.invalidate();
      } catch {
        // The engine stopped: it says so itself, and a restart builds the field again.
      }
    }
  }

  private applyFilter(): void {
    const v = this.view;
    const axis = { none: -1, x: 0, y: 1, z: 2 }[v.slice];
    const lo = axis >= 0 ? this.volume.min.getComponent(axis) : 0;
    const hi = axis >= 0 ? this.volume.max.getComponent(axis) : 0;
    this.overlay.filter({ minDepth: v.minDepth, maxDepth: v.maxDepth, sliceAxis: axis, slice: lo + (hi - lo) * v.slicePosition });
    this.fields.group.visible = v.fields;
    this.stage.invalidate();
  }

  private setStats(stats: Stats): void {
    this.latest = { ...stats, step_ms: this.stepMs, fps: this.fps, engine: this.engine.info() };
    const over = this.isOver(stats);
    if (over && !this.over) {
      this.over = true;
      this.events.ended?.();
    }
    this.events.stats?.(this.latest);
  }

  private accepted(stepped: Stepped, steps: number): void {
    this.stepMs = stepped.stepMs;
    this.recycled = this.particles.setPositions(stepped.positions);
    this.objects.setPoses(stepped.poses);
    if (this.objects.count > 0) this.stage.shadowsChanged();
    this.recycledPoses = stepped.poses;
    this.stage.invalidate();
    if (stepped.stats) this.setStats(stepped.stats);
    this.events.stepped?.(steps);
  }

  /** Runs `steps` steps now (after any under way); resolves once positions and stats are back. */
  async step(steps: number, stats = true): Promise<void> {
    while (this.inFlight) await this.inFlight;
    const request = this.engine.step(steps, this.recycled, this.recycledPoses, stats).then((s) => this.accepted(s, steps));
    this.recycled = null;
    this.recycledPoses = null;
    this.inFlight = request;
    try {
      await request;
    } finally {
      this.inFlight = null;
    }
  }

  get isPlaying(): boolean {
    return this.playing;
  }

  /** Whether the clock runs: playing, and not held. */
  get running(): boolean {
    return this.playing && this.holds.size === 0;
  }

  setPlaying(playing: boolean): void {
    const paused = this.playing && !playing;
    this.playing = playing;
    this.owed = 0;
    // The numbers shown came with the last step that asked for them (`STATS_EVERY_MS`): paused,
    // they are those of the step it stopped at.
    if (paused) void this.statsNow().catch(() => undefined);
  }

  /** The stats of the step the world is at, once the step under way is back. */
  private async statsNow(): Promise<void> {
    while (this.inFlight) await this.inFlight;
    this.setStats(await this.engine.stats());
  }

  /** Holds the clock for a reason (or lets it go), whatever the user's play/pause says. */
  hold(reason: string, held: boolean): void {
    if (held) this.holds.add(reason);
    else this.holds.delete(reason);
    this.owed = 0;
  }

  /** Holds the clock while the tab is hidden and while `element` is scrolled out of view. */
  holdWhenUnseen(element: Element): void {
    const tab = () => this.hold('hidden tab', document.visibilityState === 'hidden');
    document.addEventListener('visibilitychange', tab);
    tab();
    const seen = new IntersectionObserver((entries) => {
      for (const e of entries) this.hold('out of view', !e.isIntersecting);
    });
    seen.observe(element);
    this.disposers.push(
      () => document.removeEventListener('visibilitychange', tab),
      () => seen.disconnect(),
    );
  }

  /** Stops the clock, the drawing and the engine for good; requests after this reject. */
  dispose(): void {
    this.stopped = true;
    for (const undo of this.disposers.splice(0)) undo();
    this.engine.terminate();
    this.stage.dispose();
  }

  private frame(now: number): void {
    if (this.stopped) return;
    requestAnimationFrame((t) => this.frame(t));
    // The clock's step is capped (a tab come back after a minute does not run a minute at
    // once), the frame rate not; and it is averaged over about half a second of frames, not a
    // count of them: at a frame a second (the overlay over software WebGL) it still said 29.
    const interval = now - this.lastFrame;
    const dt = Math.min(interval, 250);
    this.lastFrame = now;
    if (interval > 0) this.fps += (1000 / interval - this.fps) * (1 - Math.exp(-interval / FPS_MS));
    if (this.running && this.current && !this.inFlight) {
      this.owed += dt / (1000 * this.current.step.dt);
      const steps = Math.min(MAX_STEPS_PER_FRAME, Math.floor(this.owed));
      if (steps > 0) {
        this.owed -= steps;
        const wantStats = now - this.lastStats > STATS_EVERY_MS;
        if (wantStats) this.lastStats = now;
        this.step(steps, wantStats).catch(() => undefined);
      }
      this.owed = Math.min(this.owed, MAX_STEPS_PER_FRAME);
    }
    const c = this.viewpoint;
    if (rides(c) && this.followed) this.stage.ride(c.kind, this.followed, dt / 1000);
    this.particles.setView(this.stage.pixelsPerUnit(), this.stage.camera.position.distanceTo(this.stage.controls.target));
    this.stage.render(dt);
  }

  /** The named scenes of the preset menu, the cloud demo first. */
  presets(): Promise<[string, Scene][]> {
    return this.engine.presets();
  }

  /** Imports a glTF file under `name`, for an object of a scene to name; `url` is where it
   * came from (null: a file). */
  import(name: string, model: ModelFiles, url: string | null): Promise<ImportSummary> {
    return this.engine.import(name, model, url);
  }

  /** The terrain's surface under the point the camera orbits. */
  groundUnderTarget(): [number, number, number] {
    const t = this.stage.controls.target;
    return this.groundUnder(t.x, t.z, t.y);
  }

  /** The terrain's surface at (`x`, `z`), or at height `otherwise` off the terrain. */
  groundUnder(x: number, z: number, otherwise = 0): [number, number, number] {
    const ray = new THREE.Raycaster(new THREE.Vector3(x, 1e4, z), new THREE.Vector3(0, -1, 0));
    const hit = ray.intersectObject(this.terrain.mesh)[0];
    return [x, hit ? hit.point.y : otherwise, z];
  }

  /** The engine's explanation of the forces at a point, on a moving object, or of memory. */
  explain<Q extends Question>(question: Q): Promise<Answers[Q['of']]> {
    return this.engine.explain(question);
  }

  stats(): ShownStats | null {
    return this.latest;
  }

  /** The running scene, with the camera as it is now (the reader may have moved it). */
  scene(): Scene | null {
    return this.current && { ...this.current, camera: this.camera() };
  }

  positions(): Float32Array {
    const attribute = this.particles.points.geometry.getAttribute('position');
    return attribute ? new Float32Array(attribute.array as Float32Array) : new Float32Array();
  }
}
