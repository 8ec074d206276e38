import '../ui/style.css';
import { App } from './app';
import { installHook } from './hook';

const root = document.querySelector<HTMLElement>('#app')!;
const app = new App(root);
if (new URLSearchParams(location.search).has('paused')) app.setPlaying(false);

const ready = app.loadDefault();
installHook(app, ready);
ready.catch((e: unknown) => app.messages.error(`The demo could not start: ${String(e)}`));
