// One place that tells the user what went wrong (or what happened), once.
import { readable } from '../engine/reason';

/** What a message is about, so that the next good outcome of the same kind takes it away: "this
 * link could not be opened" is wrong once the next link opens, and "“1e400” is not a number for
 * Wind x" once Wind x has taken a number. (The teaching page's are its fields' names.) `copy`
 * is what copying a link says: the answer to a click, which the next click's takes the place of. */
export type About = 'link' | 'edit' | 'copy' | 'overlay' | `field:${string}`;

/** Milliseconds a confirmation (`done`) is shown. Every other message stays until it is out of
 * date (`settled`), another takes its place, or the user dismisses it: one that went by itself
 * could go before it was read, and one with text to copy by hand before it was copied. */
const DONE_MS = 6_000;

/** The most messages the box shows at once, the latest last. Messages about nothing in
 * particular (a model's outcome, what a link left out) are shown together while none is
 * dismissed, as each is news of its own: of three files dropped at once, or a link that left one
 * model out and could not fetch another, only the last was left to read. A confirmation
 * (`done`) and a message about something (`About`: a field, the link, an edit) give way to the
 * next. */
const MOST_SHOWN = 3;

/** How the box lays out its words and its button, wherever it is (the app, the teaching page,
 * `embed.html`, the element's shadow root); each page places and colours the box itself. A
 * constructed sheet, which a docs page's Content Security Policy allows where it may not allow
 * a stylesheet of ours. */
const LAYOUT = `
  .message:not([hidden]) { display: flex; align-items: flex-start; gap: 10px; }
  .message p { margin: 0; flex: 1; white-space: pre-line; }
  .message p > span { display: block; }
  .message[data-mixed] p > span::before { content: '✓\\a0' / ''; }
  .message[data-mixed] p > span[data-kind='error']::before { content: '✕\\a0' / ''; }
  .message .dismiss { flex: none; min-width: 24px; min-height: 24px; margin: -3px -6px -3px 0; padding: 0 4px; border: none; border-radius: 4px; background: transparent; color: inherit; font: 18px/1 system-ui, sans-serif; cursor: pointer; }
  .message .dismiss:focus-visible { outline: 2px solid currentColor; outline-offset: 1px; }
`;
let layout: CSSStyleSheet | null = null;

/** `LAYOUT` adopted by the document or shadow root that holds `parent`, once. */
function laidOut(parent: HTMLElement | ShadowRoot): void {
  if (!layout) {
    layout = new CSSStyleSheet();
    layout.replaceSync(LAYOUT);
  }
  const root = parent instanceof ShadowRoot ? parent : (parent.getRootNode() as Document | ShadowRoot);
  if (!root.adoptedStyleSheets.includes(layout)) root.adoptedStyleSheets = [...root.adoptedStyleSheets, layout];
}

/** The page's one message box: the words in a `role=alert` paragraph, a line for each message,
 * and a button that dismisses them. The paragraph is not atomic: a line added is announced, and
 * the lines that stay are not read again when one goes (a confirmation after its seconds). */
export class Messages {
  private readonly box: HTMLElement;
  private readonly text: HTMLElement;
  /** What the box shows, the latest last; `id` numbers each as it is said (`count`). */
  private shown: { id: number; text: string; kind: 'error' | 'info'; goes: boolean; line: HTMLElement }[] = [];
  private about: About | null = null;
  /** Messages said so far, and which of them is shown: `mark` and `settled` go by it (a clock
   * may give two moments the same time). */
  private count = 0;
  private said = 0;

  constructor(parent: HTMLElement | ShadowRoot) {
    this.box = document.createElement('div');
    this.box.className = 'message';
    this.box.hidden = true;
    this.text = document.createElement('p');
    this.text.setAttribute('role', 'alert');
    this.text.setAttribute('aria-atomic', 'false');
    const dismiss = document.createElement('button');
    dismiss.type = 'button';
    dismiss.className = 'dismiss';
    dismiss.textContent = '×';
    dismiss.setAttribute('aria-label', 'Dismiss this message');
    this.box.append(this.text, dismiss);
    laidOut(parent);
    parent.appendChild(this.box);
    this.box.addEventListener('click', () => this.clear());
  }

  error(text: string, about?: About): void {
    this.show(text, 'error', about);
  }

  info(text: string, about?: About): void {
    this.show(text, 'info', about);
  }

  /** A confirmation of what was asked ("Link copied."), which goes by itself. */
  done(text: string): void {
    this.show(text, 'info', undefined, true);
    const id = this.count;
    window.setTimeout(() => {
      // Gone already, with what took its place, or dismissed.
      if (!this.shown.some((m) => m.id === id)) return;
      this.shown = this.shown.filter((m) => m.id !== id);
      if (this.shown.length === 0) this.clear();
      else this.render();
    }, DONE_MS);
  }

  /** Where the messages are now, for `settled`: taken when something is asked for. */
  mark(): number {
    return this.count;
  }

  /** What `about` is about, asked for at `since` (a `mark`), went well: a message about it said
   * before then is out of date. One said since is about something else that happened meanwhile
   * (the link before, given up for this one) and stays. */
  settled(about: About, since = this.count): void {
    if (this.about === about && this.said <= since) this.clear();
  }

  /** `goes`: a confirmation, which goes by itself (`done`), and which the next message takes
   * the place of, as news that has been had. */
  private show(text: string, kind: 'error' | 'info', about: About | undefined, goes = false): void {
    const words = readable(text);
    const together = !this.box.hidden && about === undefined && this.about === null;
    // The same words said again move to the end, not in twice.
    const before = together ? this.shown.filter((m) => !m.goes && m.text !== words) : [];
    this.about = about ?? null;
    this.said = ++this.count;
    const line = document.createElement('span');
    line.textContent = words;
    line.dataset.kind = kind;
    this.shown = [...before, { id: this.count, text: words, kind, goes, line }].slice(-MOST_SHOWN);
    this.render();
  }

  /** The lines of what is shown, those still shown kept as they are (not announced again), a new
   * one added last (announced: the same words said again are a new line). */
  private render(): void {
    const lines = new Set(this.shown.map((m) => m.line));
    for (const child of [...this.text.children]) if (!lines.has(child as HTMLElement)) child.remove();
    for (const { line } of this.shown) if (line.parentNode !== this.text) this.text.append(line);
    // A box of errors and news alike is an error's, each line marked with its own kind: a model
    // added after one refused read as refused too.
    const errors = this.shown.filter((m) => m.kind === 'error').length;
    this.box.dataset.kind = errors > 0 ? 'error' : 'info';
    this.box.toggleAttribute('data-mixed', errors > 0 && errors < this.shown.length);
    this.box.hidden = false;
  }

  /** Takes back the lines that begin with `words` (a refusal of what has since gone well); the
   * rest stay as they are. */
  withdraw(words: string): void {
    const kept = this.shown.filter((m) => !m.text.startsWith(words));
    if (kept.length === this.shown.length) return;
    this.shown = kept;
    if (kept.length === 0) this.clear();
    else this.render();
  }

  /** Whether a message is shown: Escape then dismisses it (the app's and the teaching page's
   * keys). */
  get showing(): boolean {
    return !this.box.hidden;
  }

  clear(): void {
    this.shown = [];
    this.text.replaceChildren();
    this.box.hidden = true;
    this.about = null;
  }
}

/** Progress bars for what takes a while (a build, a model on its way), one a row, each shown
 * only while it is under way and with a Cancel button when it can be cancelled; or (`waiting`,
 * the words until there is a fraction to show) what covers the view until the first scene runs,
 * taken away by `close`. */
export class Progress {
  private readonly box: HTMLElement;
  private readonly rows = new Map<string, { row: HTMLElement; label: HTMLElement; bar: HTMLProgressElement; cancel: HTMLButtonElement }>();
  private covering: boolean;
  private closed = false;

  constructor(parent: HTMLElement, waiting?: string) {
    this.covering = waiting !== undefined;
    this.box = document.createElement('div');
    this.box.className = this.covering ? 'loading' : 'progress';
    this.box.setAttribute('role', 'status');
    this.box.hidden = !this.covering;
    if (waiting !== undefined) {
      const heading = document.createElement('span');
      heading.textContent = waiting;
      this.box.appendChild(heading);
    }
    parent.appendChild(this.box);
  }

  /** Shows the task `key` at `fraction` (null: how far is not known), with `cancel` if given. */
  update(key: string, what: string, fraction: number | null, cancel?: () => void): void {
    let row = this.rows.get(key);
    if (!row) {
      const element = document.createElement('div');
      element.className = 'progress-row';
      const label = document.createElement('span');
      const bar = document.createElement('progress');
      bar.max = 1;
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = 'Cancel';
      element.append(label, bar, button);
      this.box.appendChild(element);
      row = { row: element, label, bar, cancel: button };
      this.rows.set(key, row);
    }
    row.label.textContent = fraction === null ? what : `${what} ${Math.round(fraction * 100)}%`;
    if (fraction === null) row.bar.removeAttribute('value');
    else row.bar.value = fraction;
    row.bar.setAttribute('aria-label', what);
    row.cancel.hidden = !cancel;
    row.cancel.onclick = cancel ? () => cancel() : null;
    row.cancel.setAttribute('aria-label', `Cancel: ${what}`);
    if (!this.closed) this.box.hidden = false;
  }

  done(key: string): void {
    this.rows.get(key)?.row.remove();
    this.rows.delete(key);
    this.box.hidden = this.closed || (this.rows.size === 0 && !this.covering);
  }

  /** Whether this is a cover still shown: what is under way is said there, not under it. */
  get covers(): boolean {
    return !this.closed && this.covering;
  }

  /** The cover's end: the first scene runs, and it is not shown again. */
  close(): void {
    this.covering = false;
    this.closed = true;
    this.box.hidden = true;
  }
}
