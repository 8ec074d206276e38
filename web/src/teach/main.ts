// The teaching view: the paper's Figures 1-3 as a quadtree one can edit. The page's state and
// its one way of changing are in figure-page.ts; the controls, pointer and keyboard call it.
import './teach.css';
import { wireControls } from './controls';
import { loadModule } from './figure';
import { FIGURE, FigurePage, message } from './figure-page';
import { wireKeyboard } from './keyboard';
import { wirePointer } from './pointer';
import { decode, LinkError, presetState, type FigureState } from './state';
import { reasonOf } from '../engine/reason';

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

let page: FigurePage | null = null;

/** The figure a link's fragment holds, or null (having said why) when it cannot be read. */
function linked(defaults: FigureState, shown: boolean): FigureState | null {
  try {
    return decode(location.hash, defaults);
  } catch (error) {
    const why = error instanceof LinkError ? error.message : String(error);
    message(`This link could not be read (${why}), so here is ${shown ? 'the figure as it was' : "the paper's Figure 1"}.`, FIGURE);
    return null;
  }
}

async function start(): Promise<void> {
  const preset = await loadModule();
  const defaults = presetState(preset, 'figure1');
  const first = location.hash.length > 1 ? linked(defaults, false) : null;
  const started = new FigurePage(preset);
  page = started;
  wireControls(started);
  wirePointer(started);
  wireKeyboard(started);
  // A link whose figure the core refuses (a shape of one point) says why, and Figure 1 is shown.
  const refused = (instead: string) => (why: string) => `This link's figure cannot be drawn (${why}), so here is ${instead}.`;
  if (!first || !started.update(first, false, undefined, refused("the paper's Figure 1"))) started.update(defaults);
  // A link pasted into the address bar of the open page: the figure it holds. (The page's own
  // changes to the fragment replace it, which fires nothing.)
  window.addEventListener('hashchange', () => {
    // An anchor of the page's own (the skip link's, followed without its script): the figure's
    // state goes back into the address, for Copy link.
    if (location.hash.length > 1 && document.getElementById(location.hash.slice(1))) {
      started.keepInAddress();
      return;
    }
    const next = linked(defaults, true);
    if (next) {
      started.view.level = null;
      started.update(next, false, undefined, refused('the figure as it was'));
    }
  });
}

/** The page's start; a module that cannot load leaves a message, not a blank page, and no
 * rejection that nobody handles (`ready` hands it on to whoever asks). */
const ready = start();
ready.catch((error: unknown) => {
  message(`The figure could not start: ${reasonOf(error)}.`, FIGURE);
  const waiting = document.querySelector('.before-figure');
  if (waiting) waiting.textContent = 'The figure could not start.';
});

window.octofieldFigure = {
  ready,
  state: () => page!.state,
  leaves: () => page!.model.leaves.length,
  depth: () => page!.model.depth,
  exportSvg: () => page!.exportSvg(),
};
