// <octofield-scene>: a running scene for any page, built as a library (vite.lib.config.ts).
//
//   <script type="module" src=".../lib/octofield-scene.js"></script>
//   <octofield-scene scene="https://.../#s=..." autoplay controls overlay height="360px"></octofield-scene>
//
// Attributes: `scene` (a scene link or its `#s=...` fragment; the cloud demo without one),
// `autoplay` (present: runs, unless the reader prefers reduced motion), `controls` (present: a
// Play/Pause button in the corner, Replay once the scene is over, as embed.html has), `overlay`
// (present: the octree is drawn), each off when absent or "false", "no", "0" or "off"; `height`
// (a CSS length, or a number of pixels as an iframe's; 360px by default). Events: `ready`
// once the scene runs (detail: the scene), `step` after each batch of steps (detail: steps,
// stats), `ended` when everything that moves has left the terrain, `error` when it cannot start
// or cannot show the scene asked for (detail: { message }, which its box shows too). Methods:
// `play()`, `pause()`, `replay()` (from the first step again), `step(n)`, and the `scene` and
// `stats` properties.
// The clock holds while the element is out of view or its tab is hidden. A new `scene` waits for
// the load under way; of several set meanwhile, only the last is loaded.
import type { Scene } from '../engine/schema';
import { Runtime, type ShownStats } from '../runtime/runtime';
import { loadLinked, noticesOf } from '../session/scene-source';
import { buildingLine, fetchingLine, PlayButton } from './play-button';
import { reasonOf } from '../engine/reason';
import { Messages } from '../ui/messages';
import { sharePageScrolling } from '../view3d/page-gestures';
import { saysNo } from './params';

const STYLE = `
  :host { display: block; }
  .box { display: block; position: relative; height: var(--octofield-height, 360px); background: #dfe9f2; overflow: hidden; direction: ltr; text-align: left; }
  .viewport { position: absolute; inset: 0; }
  .viewport canvas { display: block; width: 100%; height: 100%; }
  .viewport canvas:focus-visible { outline: 3px solid #2f6fdb; outline-offset: -3px; }
  .message { position: absolute; inset: 8px 8px auto 8px; padding: 6px 10px; border-radius: 6px; background: #fdecea; color: #7d1a12; font: 13px system-ui, sans-serif; overflow-wrap: anywhere; cursor: pointer; }
  .play { position: absolute; right: 8px; bottom: 8px; box-sizing: border-box; min-height: 24px; font: 12px system-ui, sans-serif; padding: 3px 8px; border-radius: 5px; border: 1px solid #9fb0c2; background: rgba(255, 255, 255, 0.9); color: #1d2733; cursor: pointer; }
  .play:focus-visible { outline: 2px solid #2f6fdb; }
  @media (pointer: coarse) { .play { min-height: 36px; padding: 3px 12px; } }
  .status { position: absolute; left: 50%; top: 50%; transform: translate(-50%, -50%); margin: 0; color: #2c3a48; font: 14px system-ui, sans-serif; }
  [hidden] { display: none !important; }
`;

/** Said when the browser took the scene's drawing away: most often the seventeenth scene drawn on
 * one page, which costs the oldest its context (Chrome's limit is 16). */
const LOST =
  'This scene can no longer be drawn: the browser took back its drawing context, as it does from the oldest when a page draws more than about 16 scenes at once. Reload the page, or put fewer scenes on it.';

/** The element's stylesheet, made once and adopted by each element's shadow root: a docs page's
 * Content Security Policy that allows no inline styles blocks a <style> element, not this. */
let sheet: CSSStyleSheet | null = null;
function styleSheet(): CSSStyleSheet {
  if (!sheet) {
    sheet = new CSSStyleSheet();
    sheet.replaceSync(STYLE);
  }
  return sheet;
}

/** The box's height when the page gives none (or none that is a height). */
const DEFAULT_HEIGHT = '360px';
/** The tallest box, in CSS pixels, that the element draws its scene in: WebGL's drawing buffers
 * are at most 8192 or 16384 px on a side on most GPUs, and one 33 million px tall (a height
 * given as 99999999) is no docs page's. */
const TALLEST = 8192;

export class OctofieldScene extends HTMLElement {
  static observedAttributes = ['scene', 'autoplay', 'controls', 'overlay', 'height'];
  private runtime: Runtime | null = null;
  /** What it cannot show, and notices (a model from a file, an overlay too large): each stays
   * until the next scene, or the reader dismisses it (the app's box). */
  private messages: Messages | null = null;
  /** Shown with `controls`; it is what `play()`, `pause()` and `replay()` go through, too. */
  private button: HTMLButtonElement | null = null;
  private playButton: PlayButton | null = null;
  private ready: Promise<void> | null = null;
  /** The load under way (or the last one), which the next waits for. */
  private loading: Promise<unknown> = Promise.resolve();
  /** Counts the loads asked for: one that is no longer the latest when its turn comes is skipped. */
  private asked = 0;
  /** Stops fetching the models of the scene before, when another is loaded or the element goes. */
  private models = new AbortController();
  /** What the `height` attribute was that is no height (`applyHeight`), kept across loads. */
  private heightNote: string | null = null;
  /** Attributes it was given that it does not read (`contols`): said in its box and the console,
   * as embed.html says of its address's. */
  private unknownNote: string | null = null;
  /** The last height the attribute gave, which one that is none leaves the box at; and the
   * heights asked for, so that only the latest is judged once the box is laid out. */
  private goodHeight = DEFAULT_HEIGHT;
  private heightsAsked = 0;

  connectedCallback(): void {
    if (this.runtime) return;
    // Put back after it stopped, it starts again: its shadow root stays, emptied when it stopped.
    const shadow = this.shadowRoot ?? this.attachShadow({ mode: 'open' });
    shadow.adoptedStyleSheets = [styleSheet()];
    // In a box of its own, not the host's: a page's styles reach the host (a reset such as
    // `* { all: unset }` made it an inline box that held nothing, and the scene covered the
    // page), and its English reads left to right on a right-to-left page.
    shadow.innerHTML = `<div class="box"><div class="viewport"></div><p class="status" role="status">Loading the scene…</p><button class="play" hidden></button></div>`;
    const box = shadow.querySelector<HTMLElement>('.box')!;
    this.messages = new Messages(box);
    this.button = shadow.querySelector<HTMLButtonElement>('.play');
    const status = shadow.querySelector<HTMLElement>('.status')!;
    let announced = false;
    try {
      this.runtime = new Runtime(shadow.querySelector<HTMLElement>('.viewport')!, {
        loaded: (scene, loaded) => {
          const runtime = this.runtime!;
          status.hidden = true;
          this.button!.hidden = !this.hasAttribute('controls');
          this.playButton?.show();
          // Each is something it was given that it cannot show: a model from a file, an
          // overlay too large to draw.
          void noticesOf(runtime, scene, loaded).then((notices) => {
            if (notices.length > 0 && this.runtime === runtime) this.fail(notices.join(' '));
          });
          if (!announced) this.dispatchEvent(new CustomEvent<Scene>('ready', { detail: scene }));
          announced = true;
        },
        // Before a scene ran, the load that fails says why itself.
        failed: (why) => announced && this.fail(`The scene stopped: ${why}.`),
        progress: (fraction) => {
          if (!announced && fraction !== null) status.textContent = buildingLine(fraction);
        },
        fetching: (loaded, total) => (status.textContent = fetchingLine(loaded, total)),
        stepped: (steps) => this.dispatchEvent(new CustomEvent('step', { detail: { steps, stats: this.stats } })),
        ended: () => {
          this.playButton?.ended();
          this.dispatchEvent(new CustomEvent('ended'));
        },
      });
      this.playButton = new PlayButton(this.button!, this.runtime, (text) => this.fail(text));
    } catch (error) {
      // No WebGL, most likely: a box that says so, not a blank one.
      this.fail(`The scene could not start: ${reasonOf(error)}`);
      this.ready = Promise.reject(error);
      this.ready.catch(() => undefined);
      return;
    }
    this.runtime.view.fields = false;
    this.runtime.stage.lost.add(() => this.fail(LOST));
    sharePageScrolling(this.runtime.stage);
    this.runtime.holdWhenUnseen(box);
    for (const name of OctofieldScene.observedAttributes) this.apply(name);
    this.unknownNote = unknownAttributes(this);
    if (this.unknownNote) console.warn(`<octofield-scene> ${this.unknownNote}`);
    this.ready = this.loadScene();
  }

  /** Taken out of the page: its engine, drawing and clock stop for good, unless it is put back
   * at once. */
  disconnectedCallback(): void {
    // Moved in the page (taken out and put back in one task, as appendChild and frameworks
    // move it), it runs on where it was: only one still out after that stops (it started again
    // from its first step).
    setTimeout(() => {
      if (!this.isConnected) this.stop();
    });
  }

  private stop(): void {
    this.models.abort();
    this.runtime?.dispose();
    this.runtime = null;
    this.playButton = null;
    this.shadowRoot?.replaceChildren();
  }

  attributeChangedCallback(name: string): void {
    if (!this.runtime) return;
    if (name === 'scene') this.ready = this.loadScene();
    else this.apply(name);
  }

  /** Applies one attribute, leaving what the others set (a `play()` survives a new height). */
  private apply(name: string): void {
    const r = this.runtime!;
    if (name === 'height') this.applyHeight();
    if (name === 'autoplay') {
      const reduced = matchMedia('(prefers-reduced-motion: reduce)').matches;
      this.playButton!.setPlaying(this.flag('autoplay') && !reduced);
    }
    // Shown once a scene runs (before, there is nothing to play or pause).
    if (name === 'controls') this.button!.hidden = !this.flag('controls') || !r.scene();
    if (name === 'overlay') {
      r.view.boxes = this.flag('overlay');
      r.applyView();
    }
  }

  private flag(name: string): boolean {
    const value = this.getAttribute(name);
    return value !== null && !saysNo(value);
  }

  /** The `height` attribute as the box's height: a bare number is pixels, as an iframe's is;
   * what is no height (`tall`, `-5px`, `auto` or a share of a parent with none, as the box has
   * no content to take one from) or one taller than a scene is drawn (`TALLEST`) is said, and the
   * box keeps the last height it had from the attribute, else 360px. Before, each gave a box 0 px
   * tall, or 33 million, without a word, and then one went back to 360px from the height before. */
  private applyHeight(): void {
    const given = (this.getAttribute('height') ?? '').trim();
    const length = /^\d+(\.\d+)?$/.test(given) ? `${given}px` : given;
    const usable = length === '' || (length !== 'auto' && CSS.supports('height', length));
    const kept = this.goodHeight;
    const asked = ++this.heightsAsked;
    const refuse = (why: string) => {
      this.style.setProperty('--octofield-height', kept);
      this.heightNote = `height="${given.slice(0, 40)}" ${why}: give it a CSS length, such as 360px or 20em. The scene stays ${kept} tall.`;
      console.warn(`<octofield-scene> ${this.heightNote}`);
      this.messages!.error(this.heightNote, 'field:height');
    };
    // What was said of the height before is out of date: a new one is said in its place, a good
    // one takes it away.
    this.heightNote = null;
    this.messages!.settled('field:height');
    this.style.setProperty('--octofield-height', length || DEFAULT_HEIGHT);
    if (!usable) {
      refuse('is not a height');
      return;
    }
    // Pixels beyond it are refused at once, before the box is laid out that tall.
    const pixels = /^(\d+(\.\d+)?)(px)?$/.exec(given);
    if (pixels && Number(pixels[1]) > TALLEST) {
      refuse(`is taller than the ${TALLEST} px a scene is drawn in`);
      return;
    }
    requestAnimationFrame(() => {
      // A later height has been asked for meanwhile: it is judged by itself.
      if (asked !== this.heightsAsked) return;
      const box = this.shadowRoot?.querySelector('.box') ?? null;
      const height = this.isConnected && box && box.getClientRects().length > 0 ? box.getBoundingClientRect().height : null;
      if (height === 0) refuse('makes a box 0 px tall here');
      else if (height !== null && height > TALLEST)
        refuse(`makes a box ${Math.round(height)} px tall here, more than the ${TALLEST} px a scene is drawn in`);
      else this.goodHeight = length || DEFAULT_HEIGHT;
    });
  }

  private say(text: string): void {
    this.messages!.error(text);
  }

  /** Something the reader asked for cannot be shown: the box says why, and the page hears it,
   * from a task of its own: a bad link is known at once, before the page's own scripts after
   * the library's (which add the listeners) have run. */
  private fail(message: string): void {
    // Whatever it was loading has come to this.
    this.shadowRoot?.querySelector<HTMLElement>('.status')?.toggleAttribute('hidden', true);
    this.say(message);
    setTimeout(() => this.dispatchEvent(new CustomEvent('error', { detail: { message } })));
  }

  /** Loads the `scene` attribute after the load under way, unless another is asked for first. */
  private loadScene(): Promise<void> {
    const ticket = ++this.asked;
    let runtime: Runtime | null = null;
    // Taken out of the page while it loads, its engine stopped under the load: that is no
    // failure of the scene, and says nothing (it said "the engine was stopped" to a page that
    // had moved it). Put back after it stopped, it is ready when its load there is.
    const left = () => runtime !== null && this.runtime !== runtime;
    const loaded = this.loading.then(() => {
      if (ticket !== this.asked || !this.runtime) return;
      runtime = this.runtime;
      this.messages!.clear();
      // Both in one message: one shown after the other took its place (only the last was seen).
      const notes = [this.unknownNote, this.heightNote].filter((n) => n !== null).join(' ');
      if (notes) this.messages!.error(notes, this.heightNote ? 'field:height' : undefined);
      this.models.abort();
      this.models = new AbortController();
      return loadLinked(runtime, this.getAttribute('scene'), (text) => left() || this.fail(text), this.models.signal);
    });
    // The next load waits for this one alone, not for what this one waits for after a return.
    this.loading = loaded.catch(() => undefined);
    const load = loaded.catch((error: unknown) => {
      if (!left()) throw error;
      if (!this.runtime) throw new Error('the element was taken out of the page before its scene ran');
      return this.whenReady().then(() => undefined);
    });
    // Said in the box and by the `error` event; `whenReady` hands the rejection on to whoever asks.
    load.catch(() => undefined);
    return load;
  }

  /** Resolves with the scene once it runs (as the `ready` event's `detail`); rejects if it
   * cannot start (as the `error` event says). */
  whenReady(): Promise<Scene | null> {
    return (this.ready ?? Promise.resolve()).then(() => this.scene);
  }

  play(): void {
    this.playButton?.setPlaying(true);
  }

  pause(): void {
    this.playButton?.setPlaying(false);
  }

  /** The scene from its first step again, playing; resolves once it runs. */
  replay(): Promise<void> {
    return this.playButton?.replay() ?? Promise.resolve();
  }

  /** Steps once the scene runs: asked before (by a page's script as it loads), it waits. */
  async step(n: number): Promise<void> {
    await this.whenReady();
    await this.runtime?.step(Math.max(0, Math.floor(n)));
  }

  get scene(): Scene | null {
    return this.runtime?.scene() ?? null;
  }

  /** A link (or its `#s=…` part), as the `scene` attribute takes, which it sets; null takes the
   * attribute away, for the demo. Not a Scene: making its link would bring the deflater into
   * the element's page (its budget, `ELEMENT_PAGE_BUDGET`), which only reads links. */
  set scene(value: string | Scene | null) {
    if (value === null) this.removeAttribute('scene');
    else if (typeof value === 'string') this.setAttribute('scene', value);
    else throw new TypeError("<octofield-scene>'s scene takes a link (from the app's Copy link, or its #s=… part), not a Scene");
  }

  get stats(): ShownStats | null {
    return this.runtime?.stats() ?? null;
  }
}

/** Attributes every element may have, which the page uses for its own ends. */
const GLOBAL = new Set([
  'id',
  'class',
  'style',
  'title',
  'lang',
  'dir',
  'hidden',
  'tabindex',
  'slot',
  'part',
  'is',
  'nonce',
  'autofocus',
  'inert',
  'popover',
  'draggable',
  'translate',
  'spellcheck',
  'contenteditable',
  'enterkeyhint',
  'inputmode',
  'accesskey',
  'autocapitalize',
  'exportparts',
  'role',
  'itemscope',
  'itemtype',
  'itemprop',
  'itemid',
  'itemref',
]);

/** What the element's attributes hold that it does not read, in words; null when nothing. */
function unknownAttributes(element: Element): string | null {
  const unknown = element
    .getAttributeNames()
    .filter((n) => !OctofieldScene.observedAttributes.includes(n) && !GLOBAL.has(n) && !/^(data-|aria-|on)/.test(n));
  if (unknown.length === 0) return null;
  const names = unknown.map((n) => `"${n.slice(0, 40)}"`).join(', ');
  const reads = OctofieldScene.observedAttributes.join(', ').replace(/, (\w+)$/, ' and $1');
  return `${unknown.length === 1 ? 'The attribute' : 'The attributes'} ${names} ${unknown.length === 1 ? 'is' : 'are'} not read: it reads ${reads}.`;
}

if (!customElements.get('octofield-scene')) customElements.define('octofield-scene', OctofieldScene);
