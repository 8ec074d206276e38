// How to move the view, said on the first screen (the Camera menu says it too, but a newcomer
// meets the view before the menu): a line in the timeline until the reader first turns the
// view, then not again in this browser; never for a fixed camera, which does not turn.
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { hasTurnedView, rememberTurnedView } from '../share/storage';
import type { Timeline } from '../ui/timeline';

export class ViewHint {
  private turned = hasTurnedView();
  private readonly text = matchMedia('(pointer: coarse)').matches
    ? 'Drag to turn the view, pinch to zoom'
    : 'Drag to turn the view, scroll to zoom';

  constructor(
    private readonly timeline: Timeline,
    private readonly controls: OrbitControls,
  ) {
    controls.addEventListener('start', () => {
      if (this.turned) return;
      this.turned = true;
      rememberTurnedView();
      this.show();
    });
  }

  /** After the camera changed: the hint, unless the view was turned or cannot be. */
  show(): void {
    this.timeline.hint(this.turned || !this.controls.enabled ? null : this.text);
  }
}
