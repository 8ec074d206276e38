// `window.octofield`: the supported way for tests and host pages to drive the page (see the
// README). Everything goes through the App, as a user's clicks do.
import * as THREE from 'three';
import type { BodyInspection, Inspection, Scene, TreeMemory } from '../engine/schema';
import type { Runtime, ShownStats } from '../runtime/runtime';
import type { InspectorReport } from '../view3d/inspector';

/** How long a model added took: its import, then building its field (milliseconds), and when
 * it was done (`performance.now()`). */
export interface ModelTiming {
  importMs: number;
  /** From the model imported until its object is in the scene, on the page's clock. */
  fieldMs: number;
  /** Of `fieldMs`, the worker's build of the scene with the object (its field among it). */
  buildMs: number;
  doneAt: number;
}

export interface OctofieldHook {
  /** Resolves when the first scene is running. */
  ready: Promise<void>;
  /** The numbers in the stats panel, as of the last measurement. */
  stats(): ShownStats | null;
  /** The running scene, as JSON-ready data. */
  scene(): Scene | null;
  /** A copy of the particle positions, x y z per particle. */
  positions(): Float32Array;
  /** Loads a scene, seen from its camera; rejects with the reason if it is refused (the running
   * scene stays). */
  load(scene: Scene): Promise<void>;
  /** Runs n steps; resolves with fresh positions and stats. */
  step(n: number): Promise<void>;
  play(): void;
  pause(): void;
  /** How long the last model added took. */
  lastModel(): ModelTiming | null;
  /** The link that opens the running scene (the app only; the embed has none). */
  link(): string;
  /** Where a world point appears in the page, in CSS pixels from its top left, or null when
   * it is behind the camera: for tests, and for host pages that put labels over the scene. */
  project(point: [number, number, number]): [number, number] | null;
  /** Everything that acts at a world point, explained (the trees whose volumes hold it, each
   * one's leaf and the pieces it averaged, the uniform fields, the resultant, the path of a
   * particle released there), as plain data: what the inspector draws. */
  inspect(point: [number, number, number]): Promise<Inspection>;
  /** What moves the object at index `i` of `view().objects` now: its hit test's samples and
   * leaves in each other object, the fields, the resultant; null for an index with no moving
   * object. */
  inspectObject(i: number): Promise<BodyInspection | null>;
  /** Every tree's memory beside the dense grids it stands in for. */
  memory(): Promise<TreeMemory[]>;
  /** What the inspector draws now (the app only; null when it shows nothing): the point or
   * object inspected, each tree's leaf box and outlined parent in the world, the highlighted
   * triangles' corners, the arrows, the path, the hit-test samples and the build level shown. */
  inspector(): InspectorReport | null;
  /** The terrain as drawn: vertex positions (x y z) and triangles (three indices each), for
   * tests that measure against the surface themselves. */
  terrain(): { positions: Float32Array; indices: Uint32Array };
  /** What the 3D view draws, for tests: the overlay's leaf boxes, the particles, the objects,
   * and where the camera is and what it looks at. */
  view(): {
    overlayBoxes: number;
    overlayVisible: boolean;
    particles: number;
    /** The imported models the page and its engine hold (a model no scene of the history
     * names any more is let go). */
    models: string[];
    /** The objects drawn, with each one's index in the scene (objects left out leave gaps),
     * its geometry's id, which changes only when its mesh is sent again, and its box in the
     * world as drawn. */
    objects: {
      name: string;
      index: number;
      geometry: string;
      position: [number, number, number];
      bounds: { min: [number, number, number]; max: [number, number, number] };
    }[];
    /** Where the camera is, what it looks at, and what it does (the scene's camera kind). */
    camera: { mode: string; position: [number, number, number]; target: [number, number, number] };
  };
}

declare global {
  interface Window {
    octofield: OctofieldHook;
  }
}

/** What the hook drives: a Runtime, and what the page around it adds. */
export interface Hosted {
  runtime: Runtime;
  /** Loads a scene afresh, seen from its camera; a refusal rejects (the app also shows it). */
  load(scene: Scene): Promise<void>;
  setPlaying(playing: boolean): void;
  lastModel?: ModelTiming | null;
  link?(): string;
  inspector?(): InspectorReport | null;
}

export function installHook(page: Hosted, ready: Promise<void>): void {
  const r = page.runtime;
  window.octofield = {
    ready,
    stats: () => r.stats(),
    scene: () => r.scene(),
    positions: () => r.positions(),
    load: (scene) => page.load(scene),
    step: (n) => r.step(Math.max(0, Math.floor(n))),
    play: () => page.setPlaying(true),
    pause: () => page.setPlaying(false),
    lastModel: () => page.lastModel ?? null,
    link: () => page.link?.() ?? '',
    project: ([x, y, z]) => {
      const camera = r.stage.camera;
      r.stage.updateMatrices();
      const p = new THREE.Vector3(x, y, z).project(camera);
      if (p.z > 1) return null;
      const rect = r.stage.renderer.domElement.getBoundingClientRect();
      return [rect.left + ((p.x + 1) / 2) * rect.width, rect.top + ((1 - p.y) / 2) * rect.height];
    },
    inspect: (point) => r.explain({ of: 'point', point }),
    inspectObject: (index) => r.explain({ of: 'object', index }),
    memory: () => r.explain({ of: 'memory' }),
    inspector: () => page.inspector?.() ?? null,
    terrain: () => {
      const g = r.terrain.mesh.geometry;
      const positions = g.getAttribute('position')?.array as Float32Array | undefined;
      return { positions: new Float32Array(positions ?? []), indices: new Uint32Array(g.getIndex()?.array ?? []) };
    },
    view: () => ({
      overlayBoxes: r.overlay.boxCount,
      overlayVisible: r.overlay.boxes.visible,
      particles: r.particles.count,
      models: r.engine.models(),
      objects: (r.objects.group.children as THREE.Mesh[]).map((o) => {
        const box = new THREE.Box3().setFromObject(o);
        return {
          name: o.name,
          index: o.userData.object as number,
          geometry: o.geometry.uuid,
          position: o.position.toArray(),
          bounds: { min: box.min.toArray(), max: box.max.toArray() },
        };
      }),
      camera: { mode: r.camera().kind, position: r.stage.camera.position.toArray(), target: r.stage.controls.target.toArray() },
    }),
  };
}
