// The teaching view's one piece of state and the one way it changes: controls, pointer and
// keyboard (controls.ts, pointer.ts, keyboard.ts) all call `update`, which rebuilds the model
// (quadtree, WASM), redraws, and writes the state into the URL.
import type { TreeParams } from '../engine/schema';
import { compute, type Cell, type FigureModel, type Preset } from './figure';
import { depthColor, render, renderHighlight, type ViewState } from './render';
import { encode, type FigureState, isPaperShape, LAYERS, type Layer, type PresetName } from './state';
import { counted, reasonOf } from '../engine/reason';
import { Messages } from '../ui/messages';

/** Whether the page is used by touch (a phone, a tablet), whose words say tap, not click. */
export const TOUCH = matchMedia('(pointer: coarse)').matches;

const EXPLAIN: Record<PresetName, string> = {
  figure1:
    'The square around the shape is its surrounding volume: the shape’s bounds plus some dead space. ' +
    'It is cut into four, and every quarter that holds more than N segments is cut again, until no cell ' +
    'holds more than N. That is an N-objects quadtree (section 3); the paper’s Figure 1 is a 6-object ' +
    'quadtree of depth 4. Colour shows depth.',
  figure2:
    'Every leaf pushes along the average of the outward normals of the segments in it, made unit length. ' +
    'The push grows with depth, and is ten times stronger in leaves that hold part of the shape (orange, with a dot), ' +
    'so that approaching objects are kept off its surface (section 3). Arrow length shows the strength, ' +
    'except that the weak pushes of empty leaves (a tenth of a surface leaf’s or less) are all drawn one ' +
    'short length, so that their direction can still be seen. The probe reads any leaf’s exact strength.',
  figure3:
    'A leaf with no segments has no normals to average. It takes the direction its parent would have had: ' +
    'the average normal of all the segments in the parent, outlined in bold, with those segments drawn thick (in red) ' +
    `(section 3, Figure 3). ${TOUCH ? 'Tap an empty leaf' : 'Point at an empty leaf, or tab to one,'} to see where its direction comes from.`,
};

/** Which layer each figure of the paper shows, for the explanation beside it. */
const LAYER_OF: Record<PresetName, Layer> = { figure1: 'cells', figure2: 'arrows', figure3: 'parent' };

export const $ = <T extends Element>(selector: string) => document.querySelector<T>(selector)!;

/** The page's messages (the app's box): each stays until it is out of date, replaced or
 * dismissed. */
const messages = new Messages(document.querySelector<HTMLElement>('.teach') ?? document.body);

/** Says `text` in the page's message box; `about`, a field's name, lets `settled` take it away
 * once that field has taken a value. */
export function message(text: string, about?: string): void {
  messages.error(text, about === undefined ? undefined : `field:${about}`);
}

/** A confirmation of what was asked, which goes by itself. */
/** Writes a live region's words only when they change: each write is read out again. */
function say(region: Element, words: string): void {
  if (region.textContent !== words) region.textContent = words;
}

export function confirmed(text: string): void {
  messages.done(text);
}

/** Dismisses the message shown, if one is: whether there was one. */
export function dismissMessage(): boolean {
  if (!messages.showing) return false;
  messages.clear();
  return true;
}

/** What a message about the figure as a whole (not one field) is about, for `settled`. */
export const FIGURE = 'figure';

/** The field `about` took a value: a message about it is out of date. */
export function settled(about: string): void {
  messages.settled(`field:${about}`);
}

/** The layers the step-through does not draw, since they are of leaves (a node under way is
 * not one yet), in the words its text names them by. */
const LATER_LAYERS: [Layer, string][] = [
  ['arrows', "each leaf's force (Figure 2)"],
  ['parent', 'the parent rule for empty leaves (Figure 3)'],
];

function capitalized(text: string): string {
  return text.charAt(0).toUpperCase() + text.slice(1);
}

/** How many changes Undo can take back. */
const UNDO_STEPS = 100;

/** The exported SVG's width and height in pixels, which its line widths are drawn for. */
const EXPORT_PX = 800;

export class FigurePage {
  readonly figureBox = $<HTMLElement>('#figure');
  readonly view: ViewState = { focus: null, level: null, probe: null };
  mode: 'edit' | 'draw' = 'edit';
  state!: FigureState;
  /** The reader's own shape that a figure's button last replaced, to go back to. */
  kept: FigureState | null = null;
  /** The figures Undo and Redo go back and forth through: each as it was after a change, a
   * drag or a run of arrow presses counting as one (the states on the way, held in a square,
   * are not kept). */
  private past: FigureState[] = [];
  private future: FigureState[] = [];
  private settledState: FigureState | undefined;
  private travelling = false;
  model!: FigureModel;

  constructor(readonly preset: Preset) {}

  /** Applies a new state if the core accepts it; otherwise says why (in `refused`'s words, given
   * the core's reason) and keeps the old one. The tree is built in `square` when given (held still
   * during a drag), else around the shape. A change to a figure shown takes away what was said of
   * the figure before it (a link that could not be read, a stroke too short to be a shape), and a
   * change to a field's value what was said of that field. */
  update(next: FigureState, keepView = false, square?: Cell, refused = (why: string) => `Not applied: ${why}`): boolean {
    const first = this.state === undefined;
    if (!first) settled(FIGURE);
    try {
      this.model = compute(next.vertices, next.closed, next.params, square);
    } catch (error) {
      message(refused(reasonOf(error)), FIGURE);
      // The first figure has no state to show in the controls: the page shows Figure 1 instead.
      if (!first) this.showControls();
      return false;
    }
    // A field's message ("so it stays at 12") is out of date once the field shows another value,
    // a figure's preset's say.
    if (!first) {
      for (const key of Object.keys(next.params) as (keyof TreeParams)[]) {
        if (next.params[key] !== this.state.params[key]) settled(key);
      }
    }
    this.state = next;
    if (!keepView) this.view.focus = null;
    if (this.view.level !== null) this.view.level = Math.min(this.view.level, this.model.depth);
    if (square === undefined) this.remember(next);
    this.draw();
    this.showControls();
    this.keepInAddress();
    return true;
  }

  /** `next`, settled (not on the way through a drag), as the latest change: what came before it
   * goes where Undo finds it. */
  private remember(next: FigureState): void {
    if (this.travelling) return;
    const before = this.settledState;
    if (before && JSON.stringify(before) !== JSON.stringify(next)) {
      this.past = [...this.past, before].slice(-UNDO_STEPS);
      this.future = [];
    }
    this.settledState = next;
  }

  undo(): void {
    this.travel(this.past, this.future);
  }

  redo(): void {
    this.travel(this.future, this.past);
  }

  /** The figure of `from`'s last, the one shown going onto `to`. */
  private travel(from: FigureState[], to: FigureState[]): void {
    const next = from.pop();
    if (!next || !this.settledState) return;
    to.push(this.settledState);
    this.travelling = true;
    this.view.level = null;
    this.update(next);
    this.travelling = false;
    this.settledState = next;
    this.showControls();
  }

  /** The state into the URL's fragment, where Copy link and a reload find it. */
  keepInAddress(): void {
    history.replaceState(null, '', encode(this.state));
  }

  draw(): void {
    const { model, state, view } = this;
    // The probe stays on the square, where it finds a leaf and can be taken again: dragged or
    // pushed past its side, or left outside a square that moved with the shape.
    if (view.probe) {
      const { x, y, size } = model.volume;
      const on = (c: number, lo: number) => Math.min(lo + size * 0.999, Math.max(lo + size * 0.001, c));
      view.probe = { x: on(view.probe.x, x), y: on(view.probe.y, y) };
      // The probe in an empty leaf makes it Figure 3's subject, as pointing at it does.
      const { x: px, y: py } = view.probe;
      const under = model.leaves.findIndex((l) => l.count === 0 && px >= l.x && px < l.x + l.size && py >= l.y && py < l.y + l.size);
      if (under >= 0) view.focus = under;
    }
    const active = document.activeElement as HTMLElement | null;
    const refocus = active?.dataset.vertex ?? active?.dataset.leaf ?? (active?.classList.contains('probe') ? 'probe' : undefined);
    this.figureBox.innerHTML = render(model, state, view);
    if (refocus !== undefined) {
      const selector =
        refocus === 'probe' ? '.probe' : active?.dataset.vertex !== undefined ? `[data-vertex="${refocus}"]` : `[data-leaf="${refocus}"]`;
      this.figureBox.querySelector<SVGElement>(selector)?.focus();
    }
    const empty = model.leaves.filter((l) => l.count === 0).length;
    const summary = $<HTMLElement>('#summary');
    const words = `${counted(model.leaves.length, 'leaf', 'leaves')} (${empty} empty), depth ${model.depth}, ${counted(model.segments.length, 'segment')}.`;
    const depths = state.layers.cells ? [...new Set(model.leaves.map((l) => l.depth))].sort((a, b) => a - b) : [];
    // A live region: written only when it says something new (every move of a vertex or the
    // probe wrote it again, to be read out again). The colour key is for the eye: the words
    // ran on into it ("64 segments.depth 3depth 4").
    const shown = `${words}|${depths.join(',')}`;
    if (summary.dataset.shown !== shown) {
      summary.dataset.shown = shown;
      summary.textContent = words;
      if (depths.length > 0) {
        const legend = document.createElement('span');
        legend.className = 'legend';
        legend.setAttribute('aria-hidden', 'true');
        for (const d of depths) {
          const key = document.createElement('span');
          key.innerHTML = `<i style="background:${depthColor(d)}"></i>depth ${d}`;
          legend.appendChild(key);
        }
        summary.appendChild(legend);
      }
    }
    const level = view.level;
    // At the first level there is none before it.
    $('#level-prev').setAttribute('aria-disabled', String(level === 1));
    const here = level === null ? [] : model.nodes.filter((n) => n.depth === level);
    const split = here.filter((n) => !n.leaf).length;
    // Cells left whole though they held more than N: the depth limit stopped them.
    const overfull = here.filter((n) => n.leaf && n.count > state.params.max_per_leaf).length;
    const n = `N = ${counted(state.params.max_per_leaf, 'segment')}`;
    const later = level === null ? [] : LATER_LAYERS.filter(([layer]) => state.layers[layer]).map(([, words]) => words);
    const drawnLater =
      later.length === 0
        ? ''
        : ` ${capitalized(later.join(' and '))} ${later.length === 1 ? 'is' : 'are'} drawn on the finished tree, once its leaves are known.`;
    say(
      $('#level-text'),
      (level === null
        ? 'Showing the finished tree.'
        : split > 0
          ? `Level ${level} of ${model.depth}: ${counted(split, 'cell')} split, as ${split === 1 ? 'it' : 'each'} held more than ${n}.`
          : overfull > 0
            ? `Level ${level} of ${model.depth}: no cell split, as this is the depth limit (Max depth ${state.params.max_depth}): ${counted(overfull, 'cell')} held more than ${n} and ${overfull === 1 ? 'stays a leaf' : 'stay leaves'}.`
            : `Level ${level} of ${model.depth}: no cell split, as none held more than ${n}.`) + drawnLater,
    );
    this.showProbe();
  }

  /** The empty leaf `target` draws, by its index, or null (Figure 3's subjects). */
  emptyLeafOf(target: EventTarget | null): number | null {
    const leaf = (target as SVGElement | null)?.dataset?.leaf;
    return leaf !== undefined && this.model.leaves[Number(leaf)]?.count === 0 ? Number(leaf) : null;
  }

  /** Redraws Figure 3's highlight alone, for the leaf now under the pointer or focused. */
  showHighlight(focus: number | null): void {
    this.view.focus = focus;
    const layer = this.figureBox.querySelector('g.highlight');
    if (layer) layer.innerHTML = renderHighlight(this.model, this.state, this.view);
  }

  /** The controls as the state is: what a refused edit typed goes back to what applies. */
  showControls(): void {
    const state = this.state;
    $<HTMLInputElement>('#n').value = String(state.params.max_per_leaf);
    $<HTMLInputElement>('#depth').value = String(state.params.max_depth);
    $<HTMLInputElement>('#dead').value = String(state.params.dead_space);
    $<HTMLInputElement>('#closed').checked = state.closed;
    for (const layer of LAYERS) $<HTMLInputElement>(`[data-layer=${layer}]`).checked = state.layers[layer];
    $<HTMLInputElement>('#probe').checked = this.view.probe !== null;
    $('#undo').setAttribute('aria-disabled', String(this.past.length === 0));
    $('#redo').setAttribute('aria-disabled', String(this.future.length === 0));
    // Only while the paper's shape is shown: the reader's own is already there otherwise.
    $<HTMLButtonElement>('#own-shape').hidden = !(this.kept && isPaperShape(state, this.preset));
    // The figure whose idea a layer shows, the latest of them; none with every layer off (the
    // tree's words are Figure 1's then, as every figure is that tree).
    const shown = (['figure3', 'figure2', 'figure1'] as const).find((p) => state.layers[LAYER_OF[p]]);
    $('#explain').textContent = EXPLAIN[shown ?? 'figure1'];
    for (const button of document.querySelectorAll<HTMLButtonElement>('[data-preset]')) {
      button.setAttribute('aria-pressed', String(button.dataset.preset === shown));
    }
  }

  private showProbe(): void {
    const out = $('#probe-readout');
    const probe = this.view.probe;
    if (!probe) {
      say(out, '');
      return;
    }
    const leaf = this.model.probe(probe.x, probe.y);
    say(
      out,
      leaf === null
        ? 'The probe is outside the surrounding volume: no force.'
        : `Leaf at depth ${leaf.depth}${leaf.surface ? ', holding surface' : ', empty'}: direction (${leaf.dx.toFixed(2)}, ${leaf.dy.toFixed(2)}), magnitude ${leaf.magnitude.toFixed(1)}. The dashed line is the path of a particle released there.`,
    );
  }

  withParams(change: Partial<TreeParams>): FigureState {
    return { ...this.state, params: { ...this.state.params, ...change } };
  }

  /** Figure coordinates (y up) of a pointer event. */
  toFigure(event: { clientX: number; clientY: number }): { x: number; y: number } {
    const svg = this.figureBox.querySelector('svg')!;
    const point = new DOMPoint(event.clientX, event.clientY).matrixTransform(svg.getScreenCTM()!.inverse());
    return { x: point.x, y: -point.y };
  }

  /** The length in the figure's units of `pixels` on the screen. */
  figureUnits(pixels: number): number {
    return pixels / Math.abs(this.figureBox.querySelector('svg')!.getScreenCTM()!.a);
  }

  moveVertex(i: number, x: number, y: number, square?: Cell): void {
    const vertices = [...this.state.vertices];
    vertices[2 * i] = x;
    vertices[2 * i + 1] = y;
    this.update({ ...this.state, vertices }, true, square);
  }

  removeVertex(i: number): void {
    const state = this.state;
    const minimum = state.closed ? 3 : 2;
    if (state.vertices.length / 2 <= minimum) {
      message(`A ${state.closed ? 'closed' : 'open'} shape needs at least ${minimum} vertices.`, FIGURE);
      return;
    }
    const vertices = [...state.vertices];
    vertices.splice(2 * i, 2);
    this.update({ ...state, vertices });
  }

  /** The figure as a standalone SVG document (its styles are inside it). */
  /** The figure as a picture, for a slide or a page: without what makes it a control here (each
   * vertex a Tab stop "to drag or move with the arrow keys", which nothing there does). */
  exportSvg(): string {
    const svg = render(this.model, this.state, { ...this.view, probe: null }).replace(
      / (tabindex|role|aria-label|aria-labelledby|data-[a-z]+)="[^"]*"/g,
      '',
    );
    // A size of its own, and line widths in the drawing's units: the page sizes lines in
    // pixels (`vector-effect: non-scaling-stroke`), which renderers outside a browser (rsvg,
    // slide software) may ignore, drawing a 2.2 px line 2.2 of the figure's units wide, and a
    // file with no size came out 12 px across.
    const width = Number(/viewBox="[^ ]+ [^ ]+ ([^ ]+)/.exec(svg)![1]);
    const perPixel = width / EXPORT_PX;
    const sized = svg
      .replace('<svg ', `<svg width="${EXPORT_PX}" height="${EXPORT_PX}" `)
      .replace(/vector-effect: non-scaling-stroke;\s*/g, '')
      .replace(/stroke-width: ([\d.]+);/g, (_, w: string) => `stroke-width: ${Number((Number(w) * perPixel).toPrecision(4))};`);
    return `<?xml version="1.0" encoding="UTF-8"?>\n${sized}`;
  }
}
