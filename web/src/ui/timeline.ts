// Time on screen: how many steps have run and how many simulated seconds that is, whether the
// clock runs (and why not), and for a flight how far down the course the airplane is.

export class Timeline {
  readonly element: HTMLElement;
  private readonly clock: HTMLElement;
  private readonly state: HTMLElement;
  private readonly course: HTMLElement;
  private readonly bar: HTMLProgressElement;
  private readonly percent: HTMLElement;
  private readonly tip: HTMLElement;

  constructor(parent: HTMLElement) {
    this.element = document.createElement('div');
    this.element.className = 'timeline';
    this.element.hidden = true;
    this.clock = document.createElement('span');
    this.clock.className = 'clock';
    this.clock.setAttribute('aria-live', 'off');
    this.state = document.createElement('span');
    this.state.className = 'state';
    this.state.setAttribute('role', 'status');
    this.course = document.createElement('label');
    this.course.className = 'course';
    this.course.hidden = true;
    this.bar = document.createElement('progress');
    this.bar.max = 1;
    this.percent = document.createElement('span');
    this.course.append('Course', this.bar, this.percent);
    this.tip = document.createElement('span');
    this.tip.className = 'hint';
    this.tip.hidden = true;
    this.element.append(this.clock, this.state, this.course, this.tip);
    parent.appendChild(this.element);
  }

  /** `steps` of `dt` seconds each. */
  time(steps: number, dt: number): void {
    this.element.hidden = false;
    this.clock.textContent = `Step ${steps.toLocaleString('en')} · ${(steps * dt).toFixed(1)} s`;
    this.clock.title = `${steps} steps of ${(dt * 1000).toFixed(1)} ms of simulated time`;
  }

  /** What the clock is doing, in words ('' while it simply runs). */
  say(text: string): void {
    this.state.textContent = text;
  }

  /** A line of how to use the view (`ViewHint`); null hides it. */
  hint(text: string | null): void {
    this.tip.hidden = text === null;
    this.tip.textContent = text ?? '';
  }

  /** The followed object's progress along the course, 0 to 1; null hides the bar. */
  progress(fraction: number | null): void {
    this.course.hidden = fraction === null;
    if (fraction === null) return;
    this.bar.value = fraction;
    this.percent.textContent = `${Math.round(fraction * 100)} %`;
  }
}
