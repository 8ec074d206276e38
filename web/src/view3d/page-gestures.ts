// A scene that is part of a longer page (embed.html in a docs page's iframe, <octofield-scene>):
// the page's reader scrolls past it, so the wheel and one finger scroll the page, as over any
// picture; the wheel with Ctrl (⌘ on a Mac, and a trackpad's pinch, which comes as Ctrl and the
// wheel) zooms the scene, and two fingers turn and zoom it. A hint over the scene says so when
// a reader seems to try, as embedded maps do. The app, which is the whole page, keeps every
// gesture for its scene.
import { TOUCH } from 'three';
import type { Stage } from './stage';

/** How long the hint stays after the gesture that showed it. */
const HINT_MS = 1500;

const MAC = /Mac|iPhone|iPad/.test(navigator.userAgent);
const WHEEL_HINT = `${MAC ? '⌘' : 'Ctrl'} and scroll to zoom the scene`;
const TOUCH_HINT = 'Use two fingers to move the scene';

export function sharePageScrolling(stage: Stage): void {
  const { container, controls } = stage;
  const canvas = stage.renderer.domElement;
  controls.touches = { ONE: null, TWO: TOUCH.DOLLY_ROTATE };
  // The browser pans the page for one finger; two fingers are the scene's (`touchmove`).
  canvas.style.touchAction = 'pan-x pan-y';
  stage.orbitLabel = `3D view. Drag, or use the arrow keys, to orbit; Shift and the arrow keys to pan; ${MAC ? '⌘' : 'Ctrl'} and the wheel, two fingers, or + and − to zoom.`;
  stage.setTurnable(controls.enabled);
  const hint = hintIn(container);
  let hide = 0;
  const show = (text: string) => {
    hint.textContent = text;
    hint.style.opacity = '1';
    clearTimeout(hide);
    hide = window.setTimeout(() => (hint.style.opacity = '0'), HINT_MS);
  };
  // The orbit controls zoom (and keep the page from scrolling) only for a wheel with Ctrl or ⌘:
  // told before their listener on the canvas, and zooming again after it, for two fingers. The
  // event goes on to the page's own listeners either way.
  //
  // three.js takes a wheel with Ctrl for a trackpad's pinch, whose steps are small, and zooms
  // ten times as far, unless it saw the Control key go down (`_controlActive`, its own field):
  // in an iframe whose docs page holds the keyboard's focus it never does, and one notch of a
  // mouse zoomed as ten. A notch (in lines, or a whole 50 pixels or more; a pinch's steps are a
  // few pixels, and fractional) counts as the key seen, for that one event.
  const keys = controls as unknown as { _controlActive: boolean };
  let seen = false;
  container.addEventListener(
    'wheel',
    (e) => {
      controls.enableZoom = e.ctrlKey || e.metaKey;
      // A camera the scene holds (a flight's) is not the reader's to zoom: nothing to offer.
      if (!controls.enableZoom && controls.enabled) show(WHEEL_HINT);
      seen = keys._controlActive;
      const notch = e.deltaMode !== WheelEvent.DOM_DELTA_PIXEL || (Math.abs(e.deltaY) >= 50 && Number.isInteger(e.deltaY));
      if (e.ctrlKey && notch) keys._controlActive = true;
    },
    { capture: true, passive: true },
  );
  container.addEventListener(
    'wheel',
    () => {
      controls.enableZoom = true;
      keys._controlActive = seen;
    },
    { passive: true },
  );
  container.addEventListener(
    'touchmove',
    (e) => {
      if (e.touches.length >= 2) {
        // Not the page's to pan: the orbit controls turn and zoom the scene.
        if (e.cancelable) e.preventDefault();
      } else if (controls.enabled) {
        show(TOUCH_HINT);
      }
    },
    { passive: false },
  );
}

/** The hint's box, over the middle of the scene, styled here (through the style object, which a
 * docs page's Content Security Policy allows, as it may not allow a stylesheet of ours). */
function hintIn(container: HTMLElement): HTMLElement {
  const hint = document.createElement('div');
  hint.setAttribute('aria-hidden', 'true');
  Object.assign(hint.style, {
    position: 'absolute',
    left: '50%',
    top: '50%',
    transform: 'translate(-50%, -50%)',
    maxWidth: '80%',
    padding: '8px 14px',
    borderRadius: '6px',
    background: 'rgba(20, 28, 38, 0.82)',
    color: '#fff',
    font: '14px system-ui, sans-serif',
    textAlign: 'center',
    pointerEvents: 'none',
    opacity: '0',
    transition: 'opacity 0.2s',
  });
  container.appendChild(hint);
  return hint;
}
