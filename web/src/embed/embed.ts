// embed.html: a scene in an iframe with minimal chrome: Play, Pause, and Replay once the scene
// is over. What its address asks for is in params.ts; a reader who prefers reduced motion gets
// it paused too. The clock holds while the frame is scrolled out of view or its tab is hidden.
import './embed.css';
import { installHook } from '../session/hook';
import { Runtime } from '../runtime/runtime';
import { fragmentOf, loadLinked, noticesOf } from '../session/scene-source';
import { embedParams } from './params';
import { buildingLine, fetchingLine, PlayButton } from './play-button';
import { Messages } from '../ui/messages';
import { sharePageScrolling } from '../view3d/page-gestures';

const params = embedParams(location.search, location.hash);
const reducedMotion = matchMedia('(prefers-reduced-motion: reduce)').matches;
const root = document.querySelector<HTMLElement>('#embed')!;
/** What it cannot show, and notices: each stays until the reader dismisses it (the app's box). */
const messages = new Messages(root);
const status = root.querySelector<HTMLElement>('.embed-status')!;
const playButton = root.querySelector<HTMLButtonElement>('[data-action=play]')!;

function say(text: string): void {
  messages.error(text);
}

const runtime = new Runtime(root.querySelector<HTMLElement>('.viewport')!, {
  loaded: (scene, loaded) => {
    status.hidden = true;
    playButton.hidden = false;
    play.show();
    void noticesOf(runtime, scene, loaded).then((notices) => {
      if (notices.length > 0) say(notices.join(' '));
    });
  },
  // Before a scene ran, the load that fails says why itself.
  failed: (why) => runtime.scene() !== null && say(`The scene stopped: ${why}.`),
  progress: (fraction) => {
    if (runtime.scene() === null && fraction !== null) status.textContent = buildingLine(fraction);
  },
  fetching: (loaded, total) => (status.textContent = fetchingLine(loaded, total)),
  ended: () => play.ended(),
});
runtime.view.boxes = params.overlay;
runtime.view.fields = false;
sharePageScrolling(runtime.stage);
runtime.holdWhenUnseen(root);

const play = new PlayButton(playButton, runtime, say);
play.setPlaying(params.autoplay && !reducedMotion);

const open = root.querySelector<HTMLAnchorElement>('[data-action=open]')!;
open.href = new URL(`./${fragmentOf(params.link)}`, location.href).href;

// One message box: what the link's load says comes after what the address asked in vain, on a
// line of its own (the box shows them together).
const asked = params.problems.join(' ');
if (asked !== '') say(asked);
const ready = loadLinked(runtime, params.link, say, new AbortController().signal);
// A scene that cannot start has said why in the frame; the hook's `ready` rejects with it.
ready.catch(() => (status.hidden = true));
installHook({ runtime, load: (scene) => runtime.load(scene, true, 'move'), setPlaying: (p) => play.setPlaying(p) }, ready);
