// The teaching view's controls: the paper's figures as presets, the tree's parameters, the
// layers, the probe, edit or draw, the step-through of the build, and the link and exports.
import type { TreeParams } from '../engine/schema';
import { $, confirmed, dismissMessage, message, settled, TOUCH, type FigurePage } from './figure-page';
import { defaultFocus } from './render';
import { isPaperShape, LAYERS, LIMITS, presetState, type PresetName } from './state';

function download(name: string, blob: Blob): void {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

function exportPng(page: FigurePage): void {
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
  image.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(page.exportSvg())}`;
}

export function wireControls(page: FigurePage): void {
  const { view } = page;
  // The skip link moves the focus without touching the address, which holds the figure.
  $<HTMLAnchorElement>('.skip').addEventListener('click', (e) => {
    e.preventDefault();
    const controls = $<HTMLElement>('#controls');
    controls.focus();
    controls.scrollIntoView({ block: 'start' });
  });
  // A figure's button shows the paper's shape: a shape of the reader's own that it replaces is
  // kept (`FigurePage.kept`), one button (and the browser's Back) away, to see with the layers
  // now on.
  for (const button of document.querySelectorAll<HTMLButtonElement>('[data-preset]')) {
    button.addEventListener('click', () => {
      const name = button.dataset.preset as PresetName;
      view.level = null;
      const replaced = !isPaperShape(page.state, page.preset);
      if (replaced) {
        page.kept = page.state;
        history.pushState(null, '', location.href);
      }
      page.update(presetState(page.preset, name));
      if (name === 'figure3') {
        view.focus = defaultFocus(page.model);
        page.draw();
      }
      if (replaced)
        confirmed(`This is the paper's shape and tree: Back to your shape shows yours again, with ${button.textContent}'s layer.`);
    });
  }
  $('#own-shape').addEventListener('click', () => {
    if (!page.kept) return;
    view.level = null;
    if (page.update({ ...page.kept, layers: page.state.layers })) {
      confirmed('Your shape is back.');
      // The button has gone: the keyboard goes to the figure's button pressed now.
      document.querySelector<HTMLButtonElement>('[data-preset][aria-pressed="true"]')?.focus();
    }
  });
  // Each field's range, said in the page's own words (the link's limits, `LIMITS`), before the
  // core would refuse it by its parameter's name.
  const numberInput = (id: string, key: keyof TreeParams, name: string, lo: number, hi: number, whole: boolean) =>
    $<HTMLInputElement>(id).addEventListener('change', (e) => {
      const input = e.target as HTMLInputElement;
      const value = input.value.trim() === '' ? Number.NaN : Number(input.value);
      if (!(value >= lo && value <= hi) || (whole && !Number.isInteger(value))) {
        const kind = whole ? 'a whole number' : 'a number';
        message(`${name} must be ${kind} from ${lo} to ${hi}, so it stays at ${page.state.params[key]}.`, key);
        page.showControls();
        return;
      }
      settled(key);
      page.update(page.withParams({ [key]: value }));
    });
  numberInput('#n', 'max_per_leaf', 'N (the most segments a leaf holds)', 1, LIMITS.maxPerLeaf, true);
  numberInput('#depth', 'max_depth', 'Max depth', 1, LIMITS.maxDepth, true);
  numberInput('#dead', 'dead_space', 'Dead space', 0, LIMITS.deadSpace, false);
  $<HTMLInputElement>('#closed').addEventListener('change', (e) => {
    page.update({ ...page.state, closed: (e.target as HTMLInputElement).checked });
  });
  for (const layer of LAYERS) {
    $<HTMLInputElement>(`[data-layer=${layer}]`).addEventListener('change', (e) => {
      page.update({ ...page.state, layers: { ...page.state.layers, [layer]: (e.target as HTMLInputElement).checked } }, true);
    });
  }
  $<HTMLInputElement>('#probe').addEventListener('change', (e) => {
    const v = page.model.volume;
    view.probe = (e.target as HTMLInputElement).checked ? { x: v.x + v.size * 0.12, y: v.y + v.size * 0.88 } : null;
    page.draw();
    // The keyboard goes to it, to move it by the arrow keys at once: it is drawn, and so
    // reached by Tab, after every leaf and vertex (77 stops on from the box in Figure 3).
    if (view.probe) page.figureBox.querySelector<SVGElement>('.probe')?.focus({ preventScroll: true });
  });
  $('.hint').textContent = HINTS[page.mode];
  for (const radio of document.querySelectorAll<HTMLInputElement>('[name=mode]')) {
    radio.addEventListener('change', () => {
      page.mode = radio.value as 'edit' | 'draw';
      $('.hint').textContent = HINTS[page.mode];
    });
  }
  $('#undo').addEventListener('click', () => page.undo());
  $('#redo').addEventListener('click', () => page.redo());
  // Ctrl+Z (Cmd+Z) and Ctrl+Shift+Z or Ctrl+Y, but in a field one types in, which has its own.
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && dismissMessage()) return;
    const typing = e.target instanceof HTMLInputElement && ['number', 'text'].includes(e.target.type);
    if (!(e.ctrlKey || e.metaKey) || e.altKey || typing) return;
    const key = e.key.toLowerCase();
    if (key === 'z' && !e.shiftKey) page.undo();
    else if ((key === 'z' && e.shiftKey) || key === 'y') page.redo();
    else return;
    e.preventDefault();
  });
  $('#level-prev').addEventListener('click', () => {
    view.level = Math.max(1, (view.level ?? page.model.depth + 1) - 1);
    page.draw();
  });
  $('#level-next').addEventListener('click', () => {
    const next = (view.level ?? 0) + 1;
    view.level = next > page.model.depth ? null : next;
    page.draw();
  });
  $('#level-done').addEventListener('click', () => {
    view.level = null;
    page.draw();
  });
  $('#copy-link').addEventListener('click', () => {
    navigator.clipboard.writeText(location.href).then(
      () => confirmed('Link copied: it opens this figure as it is now.'),
      () => message(`Copy this link: ${location.href}`),
    );
  });
  $('#export-svg').addEventListener('click', () => download('quadtree.svg', new Blob([page.exportSvg()], { type: 'image/svg+xml' })));
  $('#export-png').addEventListener('click', () => exportPng(page));
}

/** What the pointer does in each mode, under the modes' choice. */
const HINTS = TOUCH
  ? {
      edit: 'Drag a vertex to move it; tap a segment to add one; tap a vertex twice to remove it.',
      draw: 'Drag a finger across the figure to draw a new shape; lift it to finish, and the tree is built around it, closed or open as Closed shape says.',
    }
  : {
      edit: 'Drag a vertex to move it; click on a segment to add one; double-click a vertex, or focus it and press Delete, to remove it. Arrow keys move a focused vertex.',
      draw: 'Press and drag across the figure to draw a new shape; let go to finish it, and the tree is built around it, closed or open as Closed shape says.',
    };
