// Drawing a figure: model and view state in, SVG out. The drawing holds no state of its own;
// it is redrawn whole on every change (the figures have tens of cells), and exports as it is.
import type { FigureModel, LeafModel, NodeModel, SegmentModel } from './figure';
import type { FigureState } from './state';
import { arrowLength, arrowScale } from '../view3d/arrows';

export interface ViewState {
  /** The leaf under the pointer or keyboard focus, by index in `model.leaves`. */
  focus: number | null;
  /** The construction step-through's level, or null for the finished tree. */
  level: number | null;
  probe: { x: number; y: number } | null;
}

export const STYLE = `
  .leaf { stroke: #5b6b7c; stroke-width: 0.6; vector-effect: non-scaling-stroke; fill: none; pointer-events: all; }
  .leaf:focus { outline: none; stroke: #1747a6; stroke-width: 4; }
  .segment { stroke: #15202b; stroke-width: 2.2; vector-effect: non-scaling-stroke; stroke-linecap: round; }
  .segment.source { stroke: #d2361f; stroke-width: 4; }
  .vertex { fill: #fff; stroke: #15202b; stroke-width: 1.2; vector-effect: non-scaling-stroke; cursor: grab; }
  .vertex:focus { fill: #ffd35a; stroke: #1747a6; stroke-width: 5; outline: none; }
  .arrow { stroke: #2b4d7a; fill: #2b4d7a; vector-effect: non-scaling-stroke; }
  .arrow.surface { stroke: #d26a00; fill: #d26a00; }
  .surface-mark { fill: #d26a00; }
  .parent-outline { fill: none; stroke: #15202b; stroke-width: 3.5; vector-effect: non-scaling-stroke; }
  .focus-outline { fill: rgba(255, 211, 90, 0.35); stroke: #15202b; stroke-width: 2; stroke-dasharray: 6 4; vector-effect: non-scaling-stroke; }
  .node { fill: none; stroke: #5b6b7c; stroke-width: 0.8; vector-effect: non-scaling-stroke; }
  .node.split { stroke: #2f6fdb; stroke-width: 2; }
  .note { font-family: system-ui, sans-serif; font-weight: 600; fill: #15202b; text-anchor: middle; dominant-baseline: middle; paint-order: stroke; stroke: #fff; stroke-width: 0.12px; }
  .probe { fill: #2f6fdb; stroke: #fff; stroke-width: 1.5; vector-effect: non-scaling-stroke; cursor: grab; }
  .probe:focus { outline: none; stroke: #15202b; stroke-width: 4; }
  .highlight, .arrows, .note, .path, .surface-mark { pointer-events: none; }
  .path { fill: none; stroke: #2f6fdb; stroke-width: 1.5; stroke-dasharray: 3 2; vector-effect: non-scaling-stroke; }
  @media (forced-colors: active) {
    .segment, .vertex, .parent-outline, .focus-outline, .node, .leaf { stroke: CanvasText; }
    .segment.source, .node.split, .path { stroke: LinkText; }
    .leaf:focus, .vertex:focus, .probe:focus { stroke: Highlight; }
    .vertex { fill: Canvas; }
    .note { fill: CanvasText; stroke: Canvas; }
    /* The arrows were dark blue on the black the page became; a surface leaf's are marked. */
    .arrow { stroke: CanvasText; fill: CanvasText; }
    .arrow.surface { stroke: Highlight; fill: Highlight; }
    .surface-mark { fill: Highlight; }
    /* Figure 1's pale tints, dimmed, so that the leaves' outlines over them still show. */
    .cells .leaf[style] { fill-opacity: 0.35; }
  }
`;

/** A light tint per depth (Figure 1's depth), one for each of the 12 the page allows
 * (`LIMITS.maxDepth`), so that no two depths share one. */
const DEPTH_TINTS = [
  '#dbe9f6',
  '#cfe8c4',
  '#fbe6a8',
  '#f7c4ae',
  '#dccaf0',
  '#bfe6e4',
  '#f3c9dd',
  '#e3e3c4',
  '#f6d5b0',
  '#c6cff0',
  '#e0ecb8',
  '#e9cfc7',
];

export function depthColor(depth: number): string {
  return DEPTH_TINTS[(depth - 1) % DEPTH_TINTS.length];
}

const f = (x: number) => (Math.round(x * 1000) / 1000).toString();
/** The figure's y axis points up, SVG's down. */
const Y = (y: number) => f(-y);

function rect(cls: string, c: { x: number; y: number; size: number }, extra = ''): string {
  return `<rect class="${cls}" x="${f(c.x)}" y="${Y(c.y + c.size)}" width="${f(c.size)}" height="${f(c.size)}" ${extra}/>`;
}

function arrow(cls: string, x: number, y: number, dx: number, dy: number, length: number, width: number): string {
  const [tx, ty] = [x + dx * length, y + dy * length];
  const head = Math.min(length * 0.45, width * 6);
  const [bx, by] = [tx - dx * head, ty - dy * head];
  const [px, py] = [-dy * head * 0.5, dx * head * 0.5];
  return (
    `<g class="${cls}"><line x1="${f(x)}" y1="${Y(y)}" x2="${f(bx)}" y2="${Y(by)}" stroke-width="${f(width)}"/>` +
    `<path d="M${f(tx)} ${Y(ty)}L${f(bx + px)} ${Y(by + py)}L${f(bx - px)} ${Y(by - py)}Z" stroke="none"/></g>`
  );
}

/** The parent cell of a leaf (the paper's Figure 3 "quadrant highlighted by bold lines"). */
export function parentOf(leaf: LeafModel): { x: number; y: number; size: number; depth: number; cx: number; cy: number } | null {
  if (leaf.depth <= 1) return null;
  const size = leaf.size * 2;
  const [cx, cy] = [leaf.cx >> 1, leaf.cy >> 1];
  return { size, depth: leaf.depth - 1, cx, cy, x: leaf.x - (leaf.cx & 1) * leaf.size, y: leaf.y - (leaf.cy & 1) * leaf.size };
}

/** Figure 3's default subject: the deepest empty leaf. */
export function defaultFocus(model: FigureModel): number | null {
  let best: number | null = null;
  model.leaves.forEach((l, i) => {
    if (l.count === 0 && (best === null || l.depth > model.leaves[best].depth)) best = i;
  });
  return best;
}

export function render(model: FigureModel, state: FigureState, view: ViewState): string {
  const v = model.volume;
  // Room around the square for the arrows of its edge leaves (Figure 2): an arrow reaches 0.85
  // of the smallest leaf from its leaf's centre (arrows.ts), past a smallest leaf's edge by 0.35
  // of it, and its head's half width further.
  // The arrows' and marks' unit: the smallest leaf, but no larger than one of depth 4. Sized by
  // the big leaves of a depth limit of 2 or 3, they needed a room that shrank the square and the
  // shape in it (476 px at depth 2 against 620), where a teacher compares depths.
  const smallest = Math.min(...model.leaves.map((l) => l.size), v.size / 8);
  const margin = Math.max(v.size * 0.04, smallest * 0.45);
  const viewBox = [v.x - margin, -(v.y + v.size) - margin, v.size + 2 * margin, v.size + 2 * margin].map(f).join(' ');
  // A group, not an image: its leaves, vertices and probe can be focused, and an image's parts
  // are not there for assistive technology.
  const out: string[] = [`<svg xmlns="http://www.w3.org/2000/svg" viewBox="${viewBox}" role="group" aria-labelledby="figure-title">`];
  out.push(
    `<title id="figure-title">A ${state.params.max_per_leaf}-object quadtree of depth ${model.depth} around a shape of ${model.segments.length} segments</title>`,
  );
  out.push(`<style>${STYLE}</style>`);
  const building = view.level !== null;

  // Cells: the finished leaves, or the step-through's nodes up to its level.
  out.push('<g class="cells">');
  if (!building) {
    model.leaves.forEach((l, i) => {
      const fill = state.layers.cells ? `style="fill:${depthColor(l.depth)}"` : '';
      // Where it is and what it pushes, as the probe says it: Figure 2's arrows in words.
      const where = `its middle at (${(l.x + l.size / 2).toFixed(2)}, ${(l.y + l.size / 2).toFixed(2)}), pushing with magnitude ${l.magnitude.toFixed(1)} along (${l.dx.toFixed(2)}, ${l.dy.toFixed(2)})`;
      const label =
        l.count === 0
          ? `Empty leaf at depth ${l.depth}, ${where}: its direction is the average normal of its parent's ${l.averagedFrom} segments`
          : `Leaf at depth ${l.depth} holding ${l.count} segments, ${where}`;
      // Focus shows an empty leaf's parent, which only Figure 3's layer draws: without it the
      // leaves are not tab stops, and the keyboard reaches the controls in a few Tabs.
      const focusable = l.count === 0 && state.layers.parent ? 'tabindex="0"' : '';
      out.push(
        rect(
          `leaf ${l.count === 0 ? 'empty' : 'surface'}`,
          l,
          `${fill} data-leaf="${i}" data-depth="${l.depth}" data-count="${l.count}" data-averaged="${l.averagedFrom}" ${focusable} role="img" aria-label="${label}"`,
        ),
      );
    });
  }
  const step = building ? steps(model, state, view.level!) : { cells: [], notes: [] };
  out.push(...step.cells);
  out.push('</g>');

  out.push('<g class="segments">');
  for (const s of model.segments) out.push(segment('segment', s));
  out.push('</g>');
  out.push(`<g class="highlight">${renderHighlight(model, state, view)}</g>`);

  if (state.layers.arrows && !building) {
    // Figure 2: each leaf's force, length in proportion to magnitude (arrows.ts).
    const scale = arrowScale(Math.max(...model.leaves.map((l) => l.magnitude)), smallest);
    out.push('<g class="arrows">');
    for (const l of model.leaves) {
      const [cx, cy] = [l.x + l.size / 2, l.y + l.size / 2];
      const length = arrowLength(scale, l.magnitude);
      out.push(arrow(`arrow${l.count > 0 ? ' surface' : ''}`, cx, cy, l.dx, l.dy, length, smallest * 0.025));
      if (l.count > 0) out.push(`<circle class="surface-mark" cx="${f(cx)}" cy="${Y(cy)}" r="${f(smallest * 0.06)}"/>`);
    }
    out.push('</g>');
  }

  out.push('<g class="vertices">');
  const n = state.vertices.length / 2;
  for (let i = 0; i < n; i++) {
    const [x, y] = [state.vertices[2 * i], state.vertices[2 * i + 1]];
    out.push(
      `<circle class="vertex" data-vertex="${i}" cx="${f(x)}" cy="${Y(y)}" r="${f(v.size * 0.0055)}" tabindex="0" role="button" aria-label="Vertex ${i + 1} at ${x.toFixed(2)}, ${y.toFixed(2)}: drag or use the arrow keys to move it, Delete removes it"/>`,
    );
  }
  out.push('</g>');
  // Over the shape and its vertices, which ran through them.
  if (building) out.push(`<g class="notes">${step.notes.join('')}</g>`);

  if (view.probe) {
    const path = model.trace(view.probe.x, view.probe.y);
    out.push(`<polyline class="path" points="${path.map(([x, y]) => `${f(x)},${Y(y)}`).join(' ')}"/>`);
    out.push(
      `<circle class="probe" cx="${f(view.probe.x)}" cy="${Y(view.probe.y)}" r="${f(v.size * 0.014)}" tabindex="0" role="button" aria-label="Probe: drag it, or use the arrow keys, to see the leaf under it and the path a particle released there takes"/>`,
    );
  }
  out.push('</svg>');
  return out.join('');
}

function segment(cls: string, s: SegmentModel): string {
  return `<line class="${cls}" x1="${f(s.x0)}" y1="${Y(s.y0)}" x2="${f(s.x1)}" y2="${Y(s.y1)}"/>`;
}

/** Figure 3 over the drawing: the empty leaf pointed at, focused or probed last (else, or once
 * a new tree has no such leaf, the deepest), its parent in bold, and the segments its direction
 * came from in red. Redrawn alone as the pointer or the focus moves, so the element under
 * either stays where it is. */
export function renderHighlight(model: FigureModel, state: FigureState, view: ViewState): string {
  if (!state.layers.parent || view.level !== null) return '';
  const chosen = view.focus === null ? undefined : model.leaves[view.focus];
  const fallback = defaultFocus(model);
  const focused = chosen?.count === 0 ? chosen : fallback === null ? undefined : model.leaves[fallback];
  if (!focused) return '';
  const out: string[] = [];
  const parent = parentOf(focused);
  if (parent) {
    out.push(rect('parent-outline', parent, `data-depth="${parent.depth}"`));
    for (const i of model.piecesIn(parent.depth, parent.cx, parent.cy)) out.push(segment('segment source', model.segments[i]));
  }
  out.push(rect('focus-outline', focused));
  return out.join('');
}

/** The step-through at `level`: the nodes down to that depth, and the notes of how many
 * segments each at that depth held against N, split (or not), drawn over the shape. */
function steps(model: FigureModel, state: FigureState, level: number): { cells: string[]; notes: string[] } {
  const out: string[] = [];
  const notes: string[] = [];
  const n = state.params.max_per_leaf;
  for (const node of model.nodes as NodeModel[]) {
    if (node.depth > level) continue;
    const splits = !node.leaf;
    const current = node.depth === level;
    const cls = `node${current && splits ? ' split' : ''}`;
    out.push(rect(cls, node, `data-node-depth="${node.depth}" data-count="${node.count}"`));
    if (current) {
      const verdict =
        node.count === 0
          ? 'empty'
          : splits
            ? `${node.count} > ${n}: split`
            : node.count > n
              ? `${node.count} > ${n}, depth limit: leaf`
              : `${node.count} ≤ ${n}: leaf`;
      // The count above the verdict ("64 > 6:", "split"), as large as its cell takes: about 0.6
      // em a character across, 1.2 em a line down.
      const cut = verdict.lastIndexOf(': ');
      const lines = cut < 0 ? [verdict] : [verdict.slice(0, cut + 1), verdict.slice(cut + 1)];
      const longest = Math.max(...lines.map((l) => l.trim().length));
      const size = Math.min(node.size * 0.2, (node.size * 0.9) / (longest * 0.6), (node.size * 0.8) / (lines.length * 1.2));
      const x = f(node.x + node.size / 2);
      const spans = lines.map((l, k) => `<tspan x="${x}" dy="${k === 0 ? -(lines.length - 1) * 0.6 : 1.2}em">${l}</tspan>`);
      notes.push(
        `<text class="note" x="${x}" y="${Y(node.y + node.size / 2)}" style="font-size:${f(size)}px;stroke-width:${f(size * 0.3)}px">${spans.join('')}</text>`,
      );
    }
  }
  return { cells: out, notes };
}
