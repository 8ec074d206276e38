import '../ui/style.css';
import { App } from './app';
import { installHook } from '../session/hook';
import { reasonOf } from '../engine/reason';

const root = document.querySelector<HTMLElement>('#app')!;
const app = new App(root);
// A reader who asked their system for reduced motion starts with a still scene, and is told why.
if (matchMedia('(prefers-reduced-motion: reduce)').matches) {
  app.setPlaying(false, 'Paused, as your system asks for reduced motion: press Play to start.');
} else if (new URLSearchParams(location.search).has('paused')) {
  app.setPlaying(false);
}

const ready = app.start();
// The hook's `load` is a user's load: refused scenes reject, with the reason shown.
installHook(
  {
    runtime: app.runtime,
    load: async (scene) => {
      try {
        await app.runtime.load(scene, true, 'move');
      } catch (error) {
        app.messages.error(`Not applied: ${reasonOf(error)}`);
        throw error;
      }
    },
    setPlaying: (playing) => app.setPlaying(playing),
    get lastModel() {
      return app.intake.lastModel;
    },
    link: () => app.session.link(),
    inspector: () => app.inspecting.report(),
  },
  ready,
);
// An engine that cannot run has said so (EngineClient's `failed`); anything else is said here.
ready.catch((e: unknown) => {
  if (app.runtime.engine.usable) app.messages.error(`The demo could not start: ${reasonOf(e)}`);
});
