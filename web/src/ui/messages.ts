// One place that tells the user what went wrong (or what happened), once.
export class Messages {
  private readonly box: HTMLElement;
  private timer = 0;

  constructor(parent: HTMLElement) {
    this.box = document.createElement('div');
    this.box.className = 'message';
    this.box.setAttribute('role', 'alert');
    this.box.hidden = true;
    parent.appendChild(this.box);
    this.box.addEventListener('click', () => this.clear());
  }

  error(text: string): void {
    this.show(text, 'error');
  }

  info(text: string): void {
    this.show(text, 'info');
  }

  private show(text: string, kind: 'error' | 'info'): void {
    this.box.textContent = text;
    this.box.dataset.kind = kind;
    this.box.hidden = false;
    window.clearTimeout(this.timer);
    this.timer = window.setTimeout(() => this.clear(), kind === 'error' ? 12_000 : 6_000);
  }

  clear(): void {
    this.box.hidden = true;
  }
}

/** A progress bar for a long build: a small one in the HUD, shown only while one is under way,
 * or (`waiting`, the words until there is a fraction to show) what covers the view until the
 * first scene runs. */
export class Progress {
  private readonly box: HTMLElement;
  private readonly bar: HTMLProgressElement;
  private readonly label: HTMLElement;

  constructor(parent: HTMLElement, waiting?: string) {
    this.box = document.createElement('div');
    this.box.className = waiting === undefined ? 'progress' : 'loading';
    this.box.setAttribute('role', 'status');
    this.box.hidden = waiting === undefined;
    this.label = document.createElement('span');
    this.label.textContent = waiting ?? '';
    this.bar = document.createElement('progress');
    this.bar.max = 1;
    this.bar.setAttribute('aria-label', 'Progress');
    this.box.append(this.label, this.bar);
    parent.appendChild(this.box);
  }

  update(what: string, fraction: number): void {
    this.label.textContent = `${what}: ${Math.round(fraction * 100)} %`;
    this.bar.value = fraction;
    this.box.hidden = false;
  }

  done(): void {
    this.box.hidden = true;
  }
}
