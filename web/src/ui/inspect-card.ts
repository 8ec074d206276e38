// The inspector's card: the numbers behind what the 3D view draws for an inspected point or a
// moving object (the engine's `Inspection` or `BodyInspection`, nothing else), the point typed
// in by hand, and the depth scrubber that shows the tree's build level by level around the
// point. It holds no state of its own beyond its inputs.
import type { BodyInspection, Inspection, TreeHere } from '../engine/schema';
import { FIELD_COLORS, FIELD_NAMES } from '../view3d/fields';
import { escapeHtml } from './html';
import { INSPECTOR_COLORS, type InspectScale } from '../view3d/inspector';

type V3 = [number, number, number];

export interface InspectCardHandlers {
  /** Close the inspector. */
  close(): void;
  /** Inspect a point typed in. */
  point(p: V3): void;
  /** Show the build at this depth around the point (0: not at all). */
  level(depth: number): void;
  /** Bring the camera close to what is inspected. */
  closer(): void;
}

/** How far from the origin a typed point may be, in the scene's units: far past any scene (its
 * terrain is at most a few hundred across), and within what the core's 32-bit floats hold (1e308
 * became infinite there, and the core refused it as not a number). */
const REACH = 1_000_000;

/** A number as the card writes it: to two decimals, fewer for large ones, and to two significant
 * digits below 0.01 (a scale for a far point is small, and "0.00" would say it is none). */
const num = (x: number) => {
  const a = Math.abs(x);
  if (a !== 0 && a < 0.01) return x.toPrecision(2);
  return a >= 100 ? x.toFixed(0) : a >= 10 ? x.toFixed(1) : x.toFixed(2);
};
const vec = (v: V3) => `(${v.map(num).join(', ')})`;
const size = (v: V3) => Math.hypot(v[0], v[1], v[2]);
const hex = (n: number) => `#${n.toString(16).padStart(6, '0')}`;
const swatch = (color: number) => `<span class="swatch" style="background:${hex(color)}"></span>`;

/** One acceleration as a row: what, the vector, its size. */
function row(color: number, what: string, a: V3): string {
  return `<tr><th scope="row">${swatch(color)}${escapeHtml(what)}</th><td>${vec(a)}</td><td>${num(size(a))}</td></tr>`;
}

function forces(rows: string[]): string {
  return `<table class="inspect-forces"><thead><tr><th scope="col">Acceleration</th><th scope="col">x, y, z</th><th scope="col">size</th></tr></thead><tbody>${rows.join('')}</tbody></table>`;
}

/** What one tree says at the point: its leaf, and why it points where it does (section 3). */
function treeText(t: TreeHere): string {
  const leaf = t.leaf;
  const why = leaf.surface
    ? `It holds surface: its direction is the mean of its ${t.averaged_from.length} triangles' normals (highlighted), and its magnitude is multiplied for the surface.`
    : t.parent
      ? `It is empty: its direction is its parent's (depth ${t.parent.depth}, outlined), the mean of the normals of the ${t.averaged_from.length} triangles in it (highlighted; Figure 3).`
      : 'It is empty, and the root: it has no direction.';
  const left = t.triangles_left_out > 0 ? ` ${t.triangles_left_out} of them are not drawn.` : '';
  return `<h3>${swatch(INSPECTOR_COLORS.leaf)}${escapeHtml(t.name)}</h3>
    <p>Leaf at depth ${leaf.depth}, ${num(leaf.size)} wide: <strong>${leaf.count} ${leaf.count === 1 ? 'piece' : 'pieces'}</strong> against N = ${t.max_per_leaf}, <strong>${leaf.surface ? 'surface' : 'empty'}</strong>.
    ${why}${left} Direction ${vec(t.direction)}, magnitude <strong>${num(t.magnitude)}</strong>.</p>`;
}

/** The card's distance from the view's side on a desktop (style.css, `.inspect-card`). */
const CARD_MARGIN_PX = 10;

export class InspectCard {
  readonly element: HTMLElement;
  private readonly body: HTMLElement;
  private readonly status: HTMLElement;
  private readonly inputs: HTMLInputElement[];
  private readonly scrubber: HTMLInputElement;
  private readonly scrubberText: HTMLElement;
  private readonly scrubberRow: HTMLElement;
  private readonly closer: HTMLButtonElement;
  private readonly hint: HTMLElement;

  constructor(parent: HTMLElement, on: InspectCardHandlers) {
    this.element = document.createElement('section');
    const e = this.element;
    e.className = 'inspect-card';
    e.setAttribute('aria-label', 'Inspector');
    e.hidden = true;
    // A finger taps, a mouse clicks (as the view's own hint says, view-hint.ts).
    const press = matchMedia('(pointer: coarse)').matches ? 'Tap' : 'Click';
    e.innerHTML = `
      <header><h2>Inspector</h2><button type="button" class="close" aria-label="Close the inspector">Close</button></header>
      <p class="hint">${press} the terrain, an object or the air in the 3D view to see every force there and why; ${press.toLowerCase()} a moving object to see its hit test as it flies. Or type a point:</p>
      <form class="typed">
        <label>x <input type="number" step="any" min="${-REACH}" max="${REACH}" required></label>
        <label>y <input type="number" step="any" min="${-REACH}" max="${REACH}" required></label>
        <label>z <input type="number" step="any" min="${-REACH}" max="${REACH}" required></label>
        <button type="submit">Inspect</button>
      </form>
      <p class="status" role="status"></p>
      <div class="inspect-body"></div>
      <div class="scrubber" hidden>
        <label>The build, level by level <input type="range" min="0" max="1" step="1" value="0"></label>
        <span class="level-note"></span>
      </div>
      <button type="button" class="go-closer" hidden>Go closer</button>`;
    const q = <T extends Element>(s: string) => e.querySelector<T>(s)!;
    this.body = q('.inspect-body');
    this.status = q('.status');
    this.inputs = [...e.querySelectorAll<HTMLInputElement>('.typed input')];
    // The browser's own word for an empty or unreadable field is "Please fill out this field":
    // each says what it wants instead.
    for (const [a, input] of this.inputs.entries()) {
      const axis = 'xyz'[a];
      input.addEventListener('invalid', () =>
        input.setCustomValidity(
          input.validity.rangeOverflow || input.validity.rangeUnderflow
            ? `Type a number for ${axis} from ${(-REACH).toLocaleString('en')} to ${REACH.toLocaleString('en')}: the point's ${axis} in the scene's units.`
            : `Type a number for ${axis}: the point's ${axis} in the scene's units.`,
        ),
      );
      input.addEventListener('input', () => input.setCustomValidity(''));
    }
    this.scrubber = q('.scrubber input');
    this.scrubberText = q('.scrubber .level-note');
    this.scrubberRow = q('.scrubber');
    this.closer = q('.go-closer');
    this.hint = q('.hint');
    q<HTMLButtonElement>('.close').addEventListener('click', () => on.close());
    q<HTMLFormElement>('.typed').addEventListener('submit', (ev) => {
      ev.preventDefault();
      on.point(this.inputs.map((i) => Number(i.value)) as V3);
    });
    this.scrubber.addEventListener('input', () => {
      this.sayLevel();
      on.level(Number(this.scrubber.value));
    });
    this.closer.addEventListener('click', () => on.closer());
    parent.appendChild(e);
  }

  get isOpen(): boolean {
    return !this.element.hidden;
  }

  open(): void {
    this.element.hidden = false;
  }

  close(): void {
    this.element.hidden = true;
    this.clear();
    // Opened again, it stands in its own place until a point is picked.
    this.element.classList.remove('at-top', 'half', 'at-bottom');
  }

  /** Keeps the card clear of a point picked at (`x`, `y`) in the view's `rect` (client
   * coordinates). On a phone, where the card is a sheet across the view, it goes to the top for
   * a point in the lower half (it covered what was tapped); on a desktop, where it stands at the
   * right, it takes the half of the right side away from a point under it, no taller than that. */
  keepClearOf(x: number, y: number, rect: DOMRect): void {
    const lower = y - rect.top > rect.height / 2;
    this.element.classList.toggle('at-top', lower);
    // Its width as the style sets it: the card may be hidden still, with no width laid out.
    const width = Number.parseFloat(getComputedStyle(this.element).width) || 0;
    const under = x > rect.right - width - CARD_MARGIN_PX;
    this.element.classList.toggle('half', under);
    this.element.classList.toggle('at-bottom', under && !lower);
  }

  /** Forgets what was shown. */
  clear(): void {
    this.body.innerHTML = '';
    this.status.textContent = '';
    this.scrubberRow.hidden = true;
    this.closer.hidden = true;
    this.hint.hidden = false;
    this.scrubber.value = '0';
  }

  say(text: string): void {
    this.status.textContent = text;
  }

  /** The depth the scrubber shows (0: none). */
  get level(): number {
    return Number(this.scrubber.value);
  }

  private sayLevel(): void {
    const d = this.level;
    const text = d === 0 ? 'off' : `depth ${d} of ${this.scrubber.max}: the cells around the point, with their pieces against N`;
    this.scrubberText.textContent = text;
    // What a screen reader says of the slider: the words, not the bare number.
    this.scrubber.setAttribute('aria-valuetext', text);
  }

  /** Fills the typed point's fields with `p` where they are empty. */
  /** Takes the keyboard to the point's first field (from the toolbar it was nine Tabs away). */
  focusPoint(): void {
    this.inputs[0]?.focus();
  }

  offerPoint(p: V3): void {
    for (const [a, input] of this.inputs.entries()) if (input.value === '') input.value = String(Math.round(p[a] * 1000) / 1000);
  }

  showPoint(i: Inspection, scale: InspectScale, step: number): void {
    for (const [a, input] of this.inputs.entries()) input.value = String(Math.round(i.point[a] * 1000) / 1000);
    const deepest = Math.max(0, ...i.trees.map((t) => t.levels.length));
    this.scrubber.max = String(deepest);
    if (this.level > deepest) this.scrubber.value = String(deepest);
    this.scrubberRow.hidden = deepest === 0;
    this.sayLevel();
    this.closer.hidden = false;
    // Once something is inspected, the card keeps to its numbers.
    this.hint.hidden = true;
    const trees =
      i.trees.length === 0
        ? '<p>No object’s volume holds this point: only the uniform fields act here.</p>'
        : i.trees.map(treeText).join('');
    const rows = [
      ...i.trees.map((t) => row(INSPECTOR_COLORS.tree, `${t.name}'s leaf`, t.force)),
      ...i.fields.map((f) => row(FIELD_COLORS[f.kind], FIELD_NAMES[f.kind], f.acceleration)),
      row(INSPECTOR_COLORS.resultant, 'Resultant', i.resultant),
    ];
    const end = i.path[i.path.length - 1];
    const moved = size([end[0] - i.point[0], end[1] - i.point[1], end[2] - i.point[2]]);
    this.body.innerHTML = `
      <p class="where">At ${vec(i.point)}, step ${step}.</p>
      ${trees}
      ${forces(rows)}
      <p class="scale">Arrows to one scale: 1 unit of length is ${num(1 / scale.perUnit)} units/s².</p>
      <p>${swatch(INSPECTOR_COLORS.path)}A particle released here at rest is at ${vec(end)} after 4 s, ${num(moved)} away (its path is drawn).</p>`;
    this.say(
      `Inspected ${vec(i.point)}: ${i.trees.length} ${i.trees.length === 1 ? 'tree' : 'trees'}, resultant ${num(size(i.resultant))}.`,
    );
  }

  showBody(b: BodyInspection, scale: InspectScale, step: number): void {
    this.scrubberRow.hidden = true;
    this.closer.hidden = false;
    this.hint.hidden = true;
    const hits =
      b.hits.length === 0
        ? '<p>None of its samples is in another object’s volume: no field pushes it.</p>'
        : b.hits
            .map(
              (h) => `<h3>${swatch(INSPECTOR_COLORS.samples)}${escapeHtml(h.name)}</h3>
        <p class="hit" data-object="${escapeHtml(h.name)}"><strong>${h.samples.length}</strong> samples in its volume, in ${h.leaves.length} ${h.leaves.length === 1 ? 'leaf' : 'leaves'}; the deepest hit at <strong>depth ${h.depth}</strong> sets the magnitude (outlined): force <strong>${num(size(h.force))}</strong>.</p>`,
            )
            .join('');
    const rows = [
      ...b.hits.map((h) => row(INSPECTOR_COLORS.tree, `${h.name}'s hit test`, h.force)),
      ...b.fields.map((f) => row(FIELD_COLORS[f.kind], FIELD_NAMES[f.kind], f.acceleration)),
      row(INSPECTOR_COLORS.thrust, 'Its engine', b.thrust),
      row(INSPECTOR_COLORS.resultant, 'Resultant', b.resultant),
    ];
    this.body.innerHTML = `
      <p class="where">${escapeHtml(b.name)} at ${vec(b.position)}, moving at ${num(size(b.velocity))} units/s; step ${step}, updated as it flies.</p>
      <p>Its hit test (section 3): its samples (triangle centroids) are looked up in every other object’s octree.</p>
      ${hits}
      ${forces(rows)}
      <p class="scale">Arrows to one scale: 1 unit of length is ${num(1 / scale.perUnit)} units/s².</p>`;
  }
}
