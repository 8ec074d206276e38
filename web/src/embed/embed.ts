// embed.html: a scene in an iframe with minimal chrome: Play, Pause, and Replay once the scene
// is over. `?autoplay=0` starts paused, and so does a reader who prefers reduced motion;
// `?overlay=1` shows the octree. The clock holds while the frame is scrolled out of view or its
// tab is hidden.
import './embed.css';
import { installHook } from '../session/hook';
import { Runtime } from '../runtime/runtime';
import { loadLinked, noticesOf } from '../session/scene-source';
import { PlayButton } from './play-button';

const params = new URLSearchParams(location.search);
const reducedMotion = matchMedia('(prefers-reduced-motion: reduce)').matches;
const root = document.querySelector<HTMLElement>('#embed')!;
const message = root.querySelector<HTMLElement>('.embed-message')!;

function say(text: string): void {
  message.textContent = text;
  message.hidden = false;
}

const runtime = new Runtime(root.querySelector<HTMLElement>('.viewport')!, {
  loaded: (scene, loaded) => {
    play.show();
    void noticesOf(runtime, scene, loaded).then((notices) => {
      if (notices.length > 0) say(notices.join(' '));
    });
  },
  // Before a scene ran, the load that fails says why itself.
  failed: (why) => runtime.scene() !== null && say(`The scene stopped: ${why}.`),
  ended: () => play.ended(),
});
runtime.view.boxes = params.get('overlay') === '1';
runtime.view.fields = false;
runtime.holdWhenUnseen(root);

const play = new PlayButton(root.querySelector<HTMLButtonElement>('[data-action=play]')!, runtime, say);
play.setPlaying(params.get('autoplay') !== '0' && !reducedMotion);

const open = root.querySelector<HTMLAnchorElement>('[data-action=open]')!;
open.href = new URL(`./${location.hash}`, location.href).href;

const ready = loadLinked(runtime, location.hash, say, new AbortController().signal);
// A scene that cannot start has said why in the frame; the hook's `ready` rejects with it.
ready.catch(() => undefined);
installHook({ runtime, load: (scene) => runtime.load(scene, true, 'move'), setPlaying: (p) => play.setPlaying(p) }, ready);
