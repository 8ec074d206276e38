// The figure from the keyboard: arrow keys move the focused vertex or the probe (Shift: five
// times as far) in a drawing that holds still until they stop, Delete removes a vertex, and a
// focused empty leaf shows its parent (Figure 3).
import type { Cell } from './figure';
import type { FigurePage } from './figure-page';

/** Arrow presses this many milliseconds apart or closer move one vertex in one square: the
 * drawing holds still under them, as under a drag, and is fitted to the shape again after. */
const PRESSES_APART_MS = 700;

export function wireKeyboard(page: FigurePage): void {
  const box = page.figureBox;
  // The vertex being moved by the keys, and the square it started in.
  let held: { vertex: number; square: Cell; timer: number } | null = null;
  const refit = () => {
    if (!held) return;
    clearTimeout(held.timer);
    held = null;
    page.update(page.state, true);
  };
  box.addEventListener('keydown', (e) => {
    const target = e.target as SVGElement;
    const step = (e.shiftKey ? 0.05 : 0.01) * page.model.volume.size;
    const delta = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] }[e.key];
    const probe = page.view.probe;
    if (target.dataset.vertex !== undefined) {
      const i = Number(target.dataset.vertex);
      const v = page.state.vertices;
      if (delta) {
        if (held?.vertex !== i) {
          refit();
          held = { vertex: i, square: page.model.volume, timer: 0 };
        }
        clearTimeout(held.timer);
        page.moveVertex(i, v[2 * i] + delta[0], v[2 * i + 1] + delta[1], held.square);
        held.timer = window.setTimeout(refit, PRESSES_APART_MS);
        e.preventDefault();
      } else if (e.key === 'Delete' || e.key === 'Backspace') {
        refit();
        page.removeVertex(i);
        e.preventDefault();
      }
    } else if (target.classList.contains('probe') && delta && probe) {
      page.view.probe = { x: probe.x + delta[0], y: probe.y + delta[1] };
      page.draw();
      e.preventDefault();
    }
  });
  // Focus only redraws the highlight: redrawing the figure would replace the focused leaf and
  // focus its copy, which would come back here.
  box.addEventListener('focusin', (e) => {
    const leaf = page.emptyLeafOf(e.target);
    if (leaf !== null && page.state.layers.parent) page.showHighlight(leaf);
  });
}
