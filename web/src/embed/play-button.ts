// The one button an embedded scene has (embed.html, <octofield-scene controls>): Play and
// Pause, and Replay once everything that moves has left the terrain (`Runtime.ended`), which
// starts the scene again from its first step with the camera where it started, as the app's
// Replay does; and the words of the loading line beside it, while the first scene is built.
import type { Runtime } from '../runtime/runtime';
import { reasonOf } from '../engine/reason';

/** What an embed's loading line says while the engine's module downloads (`Runtime.fetching`),
 * and once it has come, while it compiles and starts (it said 100 % for seconds). */
export function fetchingLine(loaded: number, total: number | null): string {
  if (loaded === total) return 'Starting the engine…';
  return total === null
    ? `Downloading the engine… ${Math.round(loaded / 1024)} KB`
    : `Downloading the engine… ${Math.round((100 * loaded) / total)} %`;
}

/** What an embed's loading line says while its first scene is built, `fraction` of the way. */
export function buildingLine(fraction: number): string {
  return `Building the scene… ${Math.round(fraction * 100)} %`;
}

export class PlayButton {
  constructor(
    private readonly button: HTMLButtonElement,
    private readonly runtime: Runtime,
    /** Says why a replay could not load (the engine stopped, say). */
    private readonly report: (message: string) => void,
  ) {
    button.type = 'button';
    button.addEventListener('click', () => void this.press());
    this.show();
  }

  /** What a click does: Replay when the scene is over, else Play or Pause. */
  async press(): Promise<void> {
    if (this.runtime.ended) await this.replay();
    else this.setPlaying(!this.runtime.isPlaying);
  }

  setPlaying(playing: boolean): void {
    this.runtime.setPlaying(playing);
    this.show();
  }

  /** The running scene again from its first step, playing. */
  async replay(): Promise<void> {
    const scene = this.runtime.scene();
    if (!scene) return;
    try {
      await this.runtime.load(scene, true);
      this.runtime.resetCamera();
      this.setPlaying(true);
    } catch (error) {
      this.report(`The scene could not start again: ${reasonOf(error)}.`);
    }
  }

  /** Everything has left the terrain: the clock stops, as the app's does (nothing is left to
   * watch, and a page should not spend its reader's battery on it), and Play becomes Replay. */
  ended(): void {
    this.setPlaying(false);
  }

  /** The label for what a click would do now. */
  show(): void {
    const label = this.runtime.ended ? 'Replay' : this.runtime.isPlaying ? 'Pause' : 'Play';
    this.button.textContent = label;
    this.button.title = this.runtime.ended ? 'Everything has left the terrain: see it again from the start' : '';
  }
}
