// The clock: Play, Step and Reset, and the timeline that says the time, the course's progress,
// and why the clock stands still when the user did not stop it.
import type { Runtime } from '../runtime/runtime';
import type { Timeline } from '../ui/timeline';

/** How much simulated time one press of Step runs: enough to see the cloud move. */
const STEP_SECONDS = 0.5;

export interface ClockButtons {
  play: HTMLButtonElement;
  step: HTMLButtonElement;
  reset: HTMLButtonElement;
}

export class Clock {
  /** Why the clock is paused when the user did not pause it (reduced motion), or ''. */
  private pausedBecause = '';

  constructor(
    private readonly runtime: Runtime,
    private readonly timeline: Timeline,
    private readonly buttons: ClockButtons,
    /** Starts the running scene again from its first step (in its turn among the changes). */
    restart: () => Promise<void>,
  ) {
    buttons.play.addEventListener('click', () => {
      if (this.runtime.ended) void restart().then(() => this.setPlaying(true));
      else this.setPlaying(!this.runtime.isPlaying);
    });
    buttons.step.addEventListener('click', () => {
      this.setPlaying(false);
      const scene = this.runtime.scene();
      if (scene) void this.runtime.step(Math.max(1, Math.round(STEP_SECONDS / scene.step.dt)));
    });
    buttons.reset.addEventListener('click', () => void restart());
    buttons.step.title = `Run ${STEP_SECONDS} s of simulated time, then pause`;
  }

  /** `because`: why the app, not the user, pauses it (shown until Play is pressed). */
  setPlaying(playing: boolean, because = ''): void {
    this.pausedBecause = playing ? '' : because;
    this.runtime.setPlaying(playing);
    this.show();
  }

  /** The timeline and the Play button: the time, and what the clock does and why. */
  show(): void {
    const scene = this.runtime.scene();
    const stats = this.runtime.stats();
    if (scene && stats) this.timeline.time(stats.steps, scene.step.dt);
    const play = this.buttons.play;
    const ended = this.runtime.ended;
    // Before a scene runs nothing plays, whatever the clock will do once one does.
    play.textContent = ended ? 'Replay' : this.runtime.isPlaying && scene ? 'Pause' : 'Play';
    play.classList.toggle('attention', ended || this.pausedBecause !== '');
    const what = scene && scene.emitters.length > 0 ? 'The cloud has left the terrain.' : 'Everything has flown off the terrain.';
    this.timeline.say(ended ? `${what} Press Replay to see it again.` : this.pausedBecause || (this.runtime.isPlaying ? '' : 'Paused'));
    this.stepped();
  }

  /** How far down its course the followed object is. */
  stepped(): void {
    this.timeline.progress(this.runtime.courseProgress());
  }
}
