// The figure under the pointer: drag a vertex or the probe, click an edge to add a vertex and
// drag it, double-click (or double-tap) a vertex to remove it, draw a new shape, and point at an
// empty leaf to see its parent (Figure 3).
import type { Cell } from './figure';
import { FIGURE, message, type FigurePage } from './figure-page';

/** The edge (from vertex i to the next) of the page's shape nearest to a point, if within
 * `tolerance`. */
function nearestEdge(page: FigurePage, p: { x: number; y: number }, tolerance: number): number | null {
  const { vertices: v, closed } = page.state;
  const n = v.length / 2;
  let best: number | null = null;
  let bestDistance = tolerance;
  for (let i = 0; i < (closed ? n : n - 1); i++) {
    const j = (i + 1) % n;
    const [ax, ay, bx, by] = [v[2 * i], v[2 * i + 1], v[2 * j], v[2 * j + 1]];
    const [dx, dy] = [bx - ax, by - ay];
    const t = Math.max(0, Math.min(1, ((p.x - ax) * dx + (p.y - ay) * dy) / (dx * dx + dy * dy || 1)));
    const d = Math.hypot(ax + t * dx - p.x, ay + t * dy - p.y);
    if (d < bestDistance) [best, bestDistance] = [i, d];
  }
  return best;
}

/** The vertex of the page's shape nearest to a point, if within `tolerance`. */
function nearestVertex(page: FigurePage, p: { x: number; y: number }, tolerance: number): number | null {
  const v = page.state.vertices;
  let best: number | null = null;
  let bestDistance = tolerance;
  for (let i = 0; i < v.length / 2; i++) {
    const d = Math.hypot(v[2 * i] - p.x, v[2 * i + 1] - p.y);
    if (d < bestDistance) [best, bestDistance] = [i, d];
  }
  return best;
}

/** How far from a vertex or an edge, in screen pixels, a press still takes it: a fingertip
 * covers some 40 px, where a vertex is drawn a few pixels wide (4.7 px on a 390 px phone). */
const REACH_PX = { mouse: 6, touch: 20 };

/** Two presses on one vertex within this many milliseconds remove it: a double click, or a
 * double tap. Counted here, since the browser's `dblclick` never came: letting go of the first
 * press draws the figure again, and the vertex pressed is another element by the second. */
const DOUBLE_PRESS_MS = 500;

export function wirePointer(page: FigurePage): void {
  const box = page.figureBox;
  // A dragged vertex keeps the square it started in, so the drawing does not rescale under the
  // pointer; the square is fitted to the shape again when it is let go.
  let dragging: { kind: 'vertex'; index: number; square: Cell } | { kind: 'probe' } | { kind: 'draw'; points: number[] } | null = null;
  let lastPress: { vertex: number; at: number } | null = null;
  box.addEventListener('pointerdown', (e) => {
    const target = e.target as SVGElement;
    const p = page.toFigure(e);
    const reach = page.figureUnits(e.pointerType === 'mouse' ? REACH_PX.mouse : REACH_PX.touch);
    const vertex =
      target.dataset.vertex !== undefined
        ? Number(target.dataset.vertex)
        : target.classList.contains('probe')
          ? null
          : nearestVertex(page, p, reach);
    const again = vertex !== null && lastPress?.vertex === vertex && e.timeStamp - lastPress.at < DOUBLE_PRESS_MS;
    lastPress = vertex !== null && !again ? { vertex, at: e.timeStamp } : null;
    if (again && page.mode === 'edit') {
      page.removeVertex(vertex);
      e.preventDefault();
      return;
    }
    if (vertex !== null && page.mode === 'edit') {
      dragging = { kind: 'vertex', index: vertex, square: page.model.volume };
    } else if (target.classList.contains('probe')) {
      dragging = { kind: 'probe' };
    } else if (page.mode === 'draw') {
      dragging = { kind: 'draw', points: [p.x, p.y] };
    } else if (page.mode === 'edit') {
      const edge = nearestEdge(page, p, Math.max(page.model.volume.size * 0.015, reach));
      if (edge !== null) {
        const square = page.model.volume;
        const vertices = [...page.state.vertices];
        vertices.splice(2 * (edge + 1), 0, p.x, p.y);
        page.update({ ...page.state, vertices }, false, square);
        dragging = { kind: 'vertex', index: edge + 1, square };
      }
    }
    if (dragging) {
      box.setPointerCapture(e.pointerId);
      e.preventDefault();
    }
  });
  box.addEventListener('pointermove', (e) => {
    const p = page.toFigure(e);
    if (dragging?.kind === 'vertex') page.moveVertex(dragging.index, p.x, p.y, dragging.square);
    else if (dragging?.kind === 'probe') {
      page.view.probe = p;
      page.draw();
    } else if (dragging?.kind === 'draw') {
      const pts = dragging.points;
      const spacing = page.model.volume.size * 0.01;
      if (Math.hypot(p.x - pts[pts.length - 2], p.y - pts[pts.length - 1]) > spacing) pts.push(p.x, p.y);
    } else {
      // An empty leaf becomes the subject; pointing elsewhere (a surface leaf, off the figure)
      // keeps the last one, so that the figure always shows one.
      const focus = page.emptyLeafOf(e.target);
      if (focus !== null && focus !== page.view.focus && page.state.layers.parent) page.showHighlight(focus);
    }
  });
  const end = () => {
    if (dragging?.kind === 'draw') {
      if (dragging.points.length >= 6) page.update({ ...page.state, vertices: dragging.points });
      else message('Draw a longer stroke: a shape needs a few points.', FIGURE);
    }
    if (dragging?.kind === 'vertex') page.update(page.state, true);
    dragging = null;
  };
  box.addEventListener('pointerup', end);
  box.addEventListener('pointercancel', end);
}
