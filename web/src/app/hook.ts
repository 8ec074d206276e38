// `window.octofield`: the supported way for tests and host pages to drive the page (see the
// README). Everything goes through the App, as a user's clicks do.
import type { Scene } from '../engine/schema';
import type { ShownStats } from '../ui/stats';
import type { App } from './app';

export interface OctofieldHook {
  /** Resolves when the first scene is running. */
  ready: Promise<void>;
  /** The numbers in the stats panel, as of the last measurement. */
  stats(): ShownStats | null;
  /** The running scene, as JSON-ready data. */
  scene(): Scene | null;
  /** A copy of the particle positions, x y z per particle. */
  positions(): Float32Array;
  /** Loads a scene; rejects with the reason if it is refused (the running scene stays). */
  load(scene: Scene): Promise<void>;
  /** Runs n steps; resolves with fresh positions and stats. */
  step(n: number): Promise<void>;
  play(): void;
  pause(): void;
  /** What the 3D view draws, for tests: the overlay's leaf boxes, the particles, the objects. */
  /** How long the last model added took: its import, then building its field (milliseconds),
   * and when it was done (`performance.now()`). */
  lastModel(): { importMs: number; fieldMs: number; doneAt: number } | null;
  view(): {
    overlayBoxes: number;
    overlayVisible: boolean;
    particles: number;
    objects: { name: string; position: [number, number, number] }[];
  };
}

declare global {
  interface Window {
    octofield: OctofieldHook;
  }
}

export function installHook(app: App, ready: Promise<void>): void {
  window.octofield = {
    ready,
    stats: () => app.stats(),
    scene: () => app.scene(),
    positions: () => app.positions(),
    load: (scene) => app.load(scene, true),
    step: (n) => app.step(Math.max(0, Math.floor(n))),
    play: () => app.setPlaying(true),
    pause: () => app.setPlaying(false),
    lastModel: () => app.lastModel,
    view: () => ({
      overlayBoxes: app.overlay.boxCount,
      overlayVisible: app.overlay.boxes.visible,
      particles: app.particles.count,
      objects: app.objects.group.children.map((o) => ({ name: o.name, position: o.position.toArray() })),
    }),
  };
}
