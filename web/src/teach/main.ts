// The teaching view: controls -> state -> quadtree (WASM) -> model -> drawing. Every change
// goes through `update`, which rebuilds the model, redraws, and writes the state into the URL.
import './teach.css';
import type { TreeParams } from '../engine/schema';
import { compute, loadModule, type Cell, type FigureModel, type Preset } from './figure';
import { defaultFocus, depthColor, render, renderHighlight, type ViewState } from './render';
import { decode, encode, LAYERS, LinkError, presetState, type FigureState, type Layer, type PresetName } from './state';

const EXPLAIN: Record<PresetName, string> = {
  figure1:
    'The square around the shape is its surrounding volume: the shape’s bounds plus some dead space. ' +
    'It is cut into four, and every quarter that holds more than N segments is cut again, until no cell ' +
    'holds more than N. That is an N-objects quadtree (section 3); the paper’s Figure 1 is a 6-object ' +
    'quadtree of depth 4. Colour shows depth.',
  figure2:
    'Every leaf pushes along the average of the outward normals of the segments in it, made unit length. ' +
    'The push grows with depth, and is ten times stronger in leaves that hold part of the shape (orange), ' +
    'so that approaching objects are kept off its surface (section 3). Arrow length shows the strength.',
  figure3:
    'A leaf with no segments has no normals to average. It takes the direction its parent would have had: ' +
    'the average normal of all the segments in the parent, outlined in bold, with those segments in red ' +
    '(section 3, Figure 3). Point at an empty leaf, or tab to one, to see where its direction comes from.',
};

const $ = <T extends Element>(selector: string) => document.querySelector<T>(selector)!;
const figureBox = $<HTMLElement>('#figure');
const messageBox = $<HTMLElement>('#message');

let preset: Preset;
let state: FigureState;
let model: FigureModel;
const view: ViewState = { focus: null, level: null, probe: null };
let mode: 'edit' | 'draw' = 'edit';

function message(text: string): void {
  messageBox.textContent = text;
  messageBox.hidden = false;
  window.clearTimeout(Number(messageBox.dataset.timer));
  messageBox.dataset.timer = String(window.setTimeout(() => (messageBox.hidden = true), 10_000));
}

/** Applies a new state if the core accepts it; otherwise says why and keeps the old one. The
 * tree is built in `square` when given (held still during a drag), else around the shape. */
function update(next: FigureState, keepView = false, square?: Cell): boolean {
  try {
    model = compute(next.vertices, next.closed, next.params, square);
  } catch (error) {
    message(`Not applied: ${error instanceof Error ? error.message : String(error)}`);
    showControls();
    return false;
  }
  state = next;
  if (!keepView) view.focus = null;
  if (view.level !== null) view.level = Math.min(view.level, model.depth);
  draw();
  showControls();
  history.replaceState(null, '', encode(state));
  return true;
}

function draw(): void {
  const active = document.activeElement as HTMLElement | null;
  const refocus = active?.dataset.vertex ?? active?.dataset.leaf ?? (active?.classList.contains('probe') ? 'probe' : undefined);
  figureBox.innerHTML = render(model, state, view);
  if (refocus !== undefined) {
    const selector = refocus === 'probe' ? '.probe' : active?.dataset.vertex !== undefined ? `[data-vertex="${refocus}"]` : `[data-leaf="${refocus}"]`;
    figureBox.querySelector<SVGElement>(selector)?.focus();
  }
  const empty = model.leaves.filter((l) => l.count === 0).length;
  const summary = $('#summary');
  summary.textContent =
    `${model.leaves.length} leaves (${empty} empty), depth ${model.depth}, ${model.segments.length} segments.`;
  if (state.layers.cells) {
    const depths = [...new Set(model.leaves.map((l) => l.depth))].sort((a, b) => a - b);
    const legend = document.createElement('span');
    legend.className = 'legend';
    for (const d of depths) {
      const key = document.createElement('span');
      key.innerHTML = `<i style="background:${depthColor(d)}"></i>depth ${d}`;
      legend.appendChild(key);
    }
    summary.appendChild(legend);
  }
  const level = view.level;
  $('#level-text').textContent = level === null
    ? 'Showing the finished tree.'
    : `Level ${level} of ${model.depth}: ${model.nodes.filter((n) => n.depth === level && !n.leaf).length} cells split, each held more than N = ${state.params.max_per_leaf} segments.`;
  showProbe();
}

/** Redraws Figure 3's highlight alone, for the leaf now under the pointer or focused. */
function showHighlight(focus: number | null): void {
  view.focus = focus;
  const layer = figureBox.querySelector('g.highlight');
  if (layer) layer.innerHTML = renderHighlight(model, state, view);
}

function showControls(): void {
  $<HTMLInputElement>('#n').value = String(state.params.max_per_leaf);
  $<HTMLInputElement>('#depth').value = String(state.params.max_depth);
  $<HTMLInputElement>('#dead').value = String(state.params.dead_space);
  $<HTMLInputElement>('#closed').checked = state.closed;
  for (const layer of LAYERS) $<HTMLInputElement>(`[data-layer=${layer}]`).checked = state.layers[layer];
  $<HTMLInputElement>('#probe').checked = view.probe !== null;
  const shown = (['figure3', 'figure2', 'figure1'] as const).find((p) => state.layers[LAYER_OF[p]]) ?? 'figure1';
  $('#explain').textContent = EXPLAIN[shown];
}

const LAYER_OF: Record<PresetName, Layer> = { figure1: 'cells', figure2: 'arrows', figure3: 'parent' };

function showProbe(): void {
  const out = $('#probe-readout');
  if (!view.probe) {
    out.textContent = '';
    return;
  }
  const leaf = model.probe(view.probe.x, view.probe.y);
  out.textContent = leaf === null
    ? 'The probe is outside the surrounding volume: no force.'
    : `Leaf at depth ${leaf.depth}${leaf.surface ? ', holding surface' : ', empty'}: direction (${leaf.dx.toFixed(2)}, ${leaf.dy.toFixed(2)}), magnitude ${leaf.magnitude.toFixed(1)}. The dashed line is the path of a particle released there.`;
}

function withParams(change: Partial<TreeParams>): FigureState {
  return { ...state, params: { ...state.params, ...change } };
}

function numberInput(id: string, key: keyof TreeParams): void {
  $<HTMLInputElement>(id).addEventListener('change', (e) => {
    const value = Number((e.target as HTMLInputElement).value);
    update(withParams({ [key]: value }));
  });
}

/** Figure coordinates (y up) of a pointer event. */
function toFigure(event: { clientX: number; clientY: number }): { x: number; y: number } {
  const svg = figureBox.querySelector('svg')!;
  const point = new DOMPoint(event.clientX, event.clientY).matrixTransform(svg.getScreenCTM()!.inverse());
  return { x: point.x, y: -point.y };
}

function moveVertex(i: number, x: number, y: number, square?: Cell): void {
  const vertices = [...state.vertices];
  vertices[2 * i] = x;
  vertices[2 * i + 1] = y;
  update({ ...state, vertices }, true, square);
}

function removeVertex(i: number): void {
  const minimum = state.closed ? 3 : 2;
  if (state.vertices.length / 2 <= minimum) {
    message(`A ${state.closed ? 'closed' : 'open'} shape needs at least ${minimum} vertices.`);
    return;
  }
  const vertices = [...state.vertices];
  vertices.splice(2 * i, 2);
  update({ ...state, vertices });
}

/** The edge (from vertex i to the next) nearest to a point, if within `tolerance`. */
function nearestEdge(p: { x: number; y: number }, tolerance: number): number | null {
  const v = state.vertices;
  const n = v.length / 2;
  let best: number | null = null;
  let bestDistance = tolerance;
  for (let i = 0; i < (state.closed ? n : n - 1); i++) {
    const j = (i + 1) % n;
    const [ax, ay, bx, by] = [v[2 * i], v[2 * i + 1], v[2 * j], v[2 * j + 1]];
    const [dx, dy] = [bx - ax, by - ay];
    const t = Math.max(0, Math.min(1, ((p.x - ax) * dx + (p.y - ay) * dy) / (dx * dx + dy * dy || 1)));
    const d = Math.hypot(ax + t * dx - p.x, ay + t * dy - p.y);
    if (d < bestDistance) [best, bestDistance] = [i, d];
  }
  return best;
}

function wirePointer(): void {
  // A dragged vertex keeps the square it started in, so the drawing does not rescale under the
  // pointer; the square is fitted to the shape again when it is let go.
  let dragging: { kind: 'vertex'; index: number; square: Cell } | { kind: 'probe' } | { kind: 'draw'; points: number[] } | null = null;
  figureBox.addEventListener('pointerdown', (e) => {
    const target = e.target as SVGElement;
    const p = toFigure(e);
    if (target.dataset.vertex !== undefined && mode === 'edit') {
      dragging = { kind: 'vertex', index: Number(target.dataset.vertex), square: model.volume };
    } else if (target.classList.contains('probe')) {
      dragging = { kind: 'probe' };
    } else if (mode === 'draw') {
      dragging = { kind: 'draw', points: [p.x, p.y] };
    } else if (mode === 'edit') {
      const edge = nearestEdge(p, model.volume.size * 0.015);
      if (edge !== null) {
        const square = model.volume;
        const vertices = [...state.vertices];
        vertices.splice(2 * (edge + 1), 0, p.x, p.y);
        update({ ...state, vertices }, false, square);
        dragging = { kind: 'vertex', index: edge + 1, square };
      }
    }
    if (dragging) {
      figureBox.setPointerCapture(e.pointerId);
      e.preventDefault();
    }
  });
  figureBox.addEventListener('pointermove', (e) => {
    const p = toFigure(e);
    if (dragging?.kind === 'vertex') moveVertex(dragging.index, p.x, p.y, dragging.square);
    else if (dragging?.kind === 'probe') {
      view.probe = p;
      draw();
    } else if (dragging?.kind === 'draw') {
      const pts = dragging.points;
      const spacing = model.volume.size * 0.01;
      if (Math.hypot(p.x - pts[pts.length - 2], p.y - pts[pts.length - 1]) > spacing) pts.push(p.x, p.y);
    } else {
      const leaf = (e.target as SVGElement).dataset?.leaf;
      const focus = leaf === undefined ? null : Number(leaf);
      if (focus !== view.focus && state.layers.parent) showHighlight(focus);
    }
  });
  const end = () => {
    if (dragging?.kind === 'draw') {
      if (dragging.points.length >= 6) update({ ...state, vertices: dragging.points });
      else message('Draw a longer stroke: a shape needs a few points.');
    }
    if (dragging?.kind === 'vertex') update(state, true);
    dragging = null;
  };
  figureBox.addEventListener('pointerup', end);
  figureBox.addEventListener('pointercancel', end);
  figureBox.addEventListener('dblclick', (e) => {
    const vertex = (e.target as SVGElement).dataset.vertex;
    if (vertex !== undefined) removeVertex(Number(vertex));
  });
}

function wireKeyboard(): void {
  figureBox.addEventListener('keydown', (e) => {
    const target = e.target as SVGElement;
    const step = (e.shiftKey ? 0.05 : 0.01) * model.volume.size;
    const delta = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] }[e.key];
    if (target.dataset.vertex !== undefined) {
      const i = Number(target.dataset.vertex);
      if (delta) {
        moveVertex(i, state.vertices[2 * i] + delta[0], state.vertices[2 * i + 1] + delta[1]);
        e.preventDefault();
      } else if (e.key === 'Delete' || e.key === 'Backspace') {
        removeVertex(i);
        e.preventDefault();
      }
    } else if (target.classList.contains('probe') && delta && view.probe) {
      view.probe = { x: view.probe.x + delta[0], y: view.probe.y + delta[1] };
      draw();
      e.preventDefault();
    }
  });
  // Focus only redraws the highlight: redrawing the figure would replace the focused leaf and
  // focus its copy, which would come back here.
  figureBox.addEventListener('focusin', (e) => {
    const leaf = (e.target as SVGElement).dataset?.leaf;
    if (leaf !== undefined && state.layers.parent) showHighlight(Number(leaf));
  });
}

function download(name: string, blob: Blob): void {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

/** The figure as a standalone SVG document (its styles are inside it). */
function exportSvg(): string {
  return `<?xml version="1.0" encoding="UTF-8"?>\n${render(model, state, { ...view, probe: null })}`;
}

function exportPng(): void {
  const svg = exportSvg();
  const image = new Image();
  image.onload = () => {
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = 1600;
    const context = canvas.getContext('2d')!;
    context.fillStyle = '#fff';
    context.fillRect(0, 0, canvas.width, canvas.height);
    context.drawImage(image, 0, 0, canvas.width, canvas.height);
    canvas.toBlob((blob) => blob && download('quadtree.png', blob), 'image/png');
  };
  image.onerror = () => message('The PNG could not be made in this browser; try Export SVG.');
  image.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(svg)}`;
}

function wireControls(): void {
  for (const button of document.querySelectorAll<HTMLButtonElement>('[data-preset]')) {
    button.addEventListener('click', () => {
      const name = button.dataset.preset as PresetName;
      view.level = null;
      update(presetState(preset, name));
      if (name === 'figure3') {
        view.focus = defaultFocus(model);
        draw();
      }
    });
  }
  numberInput('#n', 'max_per_leaf');
  numberInput('#depth', 'max_depth');
  numberInput('#dead', 'dead_space');
  $<HTMLInputElement>('#closed').addEventListener('change', (e) => {
    update({ ...state, closed: (e.target as HTMLInputElement).checked });
  });
  for (const layer of LAYERS) {
    $<HTMLInputElement>(`[data-layer=${layer}]`).addEventListener('change', (e) => {
      update({ ...state, layers: { ...state.layers, [layer]: (e.target as HTMLInputElement).checked } }, true);
    });
  }
  $<HTMLInputElement>('#probe').addEventListener('change', (e) => {
    const v = model.volume;
    view.probe = (e.target as HTMLInputElement).checked ? { x: v.x + v.size * 0.12, y: v.y + v.size * 0.88 } : null;
    draw();
  });
  for (const radio of document.querySelectorAll<HTMLInputElement>('[name=mode]')) {
    radio.addEventListener('change', () => (mode = radio.value as 'edit' | 'draw'));
  }
  $('#level-prev').addEventListener('click', () => {
    view.level = Math.max(1, (view.level ?? model.depth + 1) - 1);
    draw();
  });
  $('#level-next').addEventListener('click', () => {
    const next = (view.level ?? 0) + 1;
    view.level = next > model.depth ? null : next;
    draw();
  });
  $('#level-done').addEventListener('click', () => {
    view.level = null;
    draw();
  });
  $('#copy-link').addEventListener('click', () => {
    navigator.clipboard.writeText(location.href).then(
      () => message('Link copied: it opens this figure as it is now.'),
      () => message(`Copy this link: ${location.href}`),
    );
  });
  $('#export-svg').addEventListener('click', () => download('quadtree.svg', new Blob([exportSvg()], { type: 'image/svg+xml' })));
  $('#export-png').addEventListener('click', exportPng);
}

declare global {
  interface Window {
    /** For tests: the teaching view's state and what it draws. */
    octofieldFigure: {
      ready: Promise<void>;
      state(): FigureState;
      leaves(): number;
      depth(): number;
      exportSvg(): string;
    };
  }
}

/** The figure a link's fragment holds, or null (having said why) when it cannot be read. */
function linked(defaults: FigureState): FigureState | null {
  try {
    return decode(location.hash, defaults);
  } catch (error) {
    message(`This link could not be read (${error instanceof LinkError ? error.message : String(error)}), so here is ${state ? 'the figure as it was' : "the paper's Figure 1"}.`);
    return null;
  }
}

async function start(): Promise<void> {
  preset = await loadModule();
  const defaults = presetState(preset, 'figure1');
  const first = location.hash.length > 1 ? linked(defaults) : null;
  state = first ?? defaults;
  wireControls();
  wirePointer();
  wireKeyboard();
  if (!update(state) && state !== defaults) update(defaults);
  // A link pasted into the address bar of the open page: the figure it holds. (The page's own
  // changes to the fragment replace it, which fires nothing.)
  window.addEventListener('hashchange', () => {
    const next = linked(defaults);
    if (next) {
      view.level = null;
      update(next);
    }
  });
}

/** The page's start; a module that cannot load leaves a message, not a blank page, and no
 * rejection that nobody handles (`ready` hands it on to whoever asks). */
const ready = start();
ready.catch((error: unknown) => message(`The figure could not start: ${error instanceof Error ? error.message : String(error)}.`));

window.octofieldFigure = {
  ready,
  state: () => state,
  leaves: () => model.leaves.length,
  depth: () => model.depth,
  exportSvg,
};
