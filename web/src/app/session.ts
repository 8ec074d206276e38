// Which scene runs, and how it got there: every change of scene (an edit, undo and redo, a
// preset, a restart, a link opened) waits for the one before it, only a scene the engine accepts
// enters the history, and the scene is kept in the browser's storage and shared by link.
import type { Scene } from '../engine/schema';
import { History } from '../edit/history';
import type { Edit } from '../edit/operations';
import type { CameraOnLoad, Runtime } from '../runtime/runtime';
import { openSceneText, type PendingModel } from '../session/scene-source';
import { decodeFragment, encodeScene, LinkError } from '../share/link';
import { REFUSED_KEY, savedScene, saveScene, setSceneAside } from '../share/storage';
import type { Messages } from '../ui/messages';
import { reasonOf, safeDecode } from '../engine/reason';

/** A new scene (a link, a preset) cancels a build that has run this long rather than wait for
 * it: a field of millions of nodes can take many seconds before the budget refuses it. */
const SUPERSEDE_AFTER_MS = 1000;

/** Where an opened scene's models are fetched (the intake), and what it still needs. */
export interface LinkedModels {
  /** Stops fetching the models of the scene opened before: a newer one is opening. */
  stop(): void;
  /** Fetches the models the scene just opened names, behind it. */
  fetch(models: PendingModel[]): void;
  /** Models on their way in, which no scene names yet but which must not be let go. */
  readonly incoming: ReadonlySet<string>;
}

/** What the session asks of the page around it. */
export interface SessionHost {
  runtime: Runtime;
  messages: Messages;
  models: LinkedModels;
  /** The history changed: the undo and redo buttons follow `canUndo` and `canRedo`. */
  historyChanged(): void;
  /** Undo or redo goes from `from` to `to`: the selection is dropped unless it names the same
   * item in both (items are picked by index, which another scene may give to something else). */
  travelling(from: Scene, to: Scene): void;
  /** A change was refused: the panel shows the running scene again, not what was typed. */
  reshow(): void;
}

/** The query parameters the app reads: `?paused`, and a scene put there by hand (`?s=…`). */
const APP_PARAMETERS = ['paused', 's'];

export class Session {
  private readonly history = new History();
  /** Changes of scene are applied one after another, each to the scene the one before made. */
  private queue: Promise<unknown> = Promise.resolve();
  private readonly runtime: Runtime;

  constructor(private readonly host: SessionHost) {
    this.runtime = host.runtime;
    // A link pasted into the address bar of the open page is opened too.
    window.addEventListener(
      'hashchange',
      () => void this.openLink().then((why) => why && this.linkRefused(why, 'the scene you had runs on')),
    );
    // The camera as the user left it is kept with the scene, for the next visit.
    window.addEventListener('pagehide', () => this.keep());
  }

  get canUndo(): boolean {
    return this.history.canUndo;
  }

  get canRedo(): boolean {
    return this.history.canRedo;
  }

  /** Starts with the scene of the link, else the one kept from last time, else `demo`. */
  async start(demo: Scene): Promise<void> {
    const why = await this.openLink();
    if (why === null) return;
    const kept = savedScene();
    let fallback = 'the demo runs';
    if (kept !== null) {
      try {
        await this.open(kept);
        fallback = 'your last scene runs';
      } catch (error) {
        setSceneAside();
        const reason = reasonOf(error);
        this.host.messages.error(
          `Your last scene could not be opened (${reason}), so the demo runs; it is kept in this browser's storage as "${REFUSED_KEY}".`,
        );
      }
    }
    if (fallback === 'the demo runs') await this.runtime.load(demo, false, 'frame');
    if (why !== '') this.linkRefused(why, fallback);
  }

  /** Keeps the scene, and the camera as it is now, in the browser's storage. */
  keep(): void {
    const scene = this.runtime.scene();
    if (scene) saveScene(JSON.stringify(scene));
  }

  /** The link that opens this scene as it is now. */
  link(): string {
    const scene = this.runtime.scene();
    return `${location.origin}${location.pathname}${scene ? encodeScene(scene) : ''}`;
  }

  /** HTML that embeds this scene in another page. */
  embedCode(): string {
    const scene = this.runtime.scene();
    const page = new URL('embed.html', location.href);
    return `<iframe src="${page.href}${scene ? encodeScene(scene) : ''}" width="640" height="400" style="border:0;max-width:100%;height:auto;aspect-ratio:640/400" loading="lazy" title="octofield scene"></iframe>`;
  }

  /** Says which of the address's query parameters (`parts`, as written) the app does not read,
   * if any: `?scene=…` (which embed.html reads) opened the demo as if it were not there. */
  private sayUnread(parts: string[]): void {
    const names = parts.map((part) => part.split('=')[0]).filter((name) => name !== '' && !APP_PARAMETERS.includes(name));
    if (names.length === 0) return;
    const shown = [...new Set(names)].map((name) => `?${safeDecode(name).slice(0, 40)}`).join(', ');
    this.host.messages.info(
      `The app does not read ${shown} in its address, so it opened as it would without: a scene comes in a link as #s=… (Copy link makes one), and ?paused starts it still.`,
    );
  }

  private linkRefused(why: string, instead: string): void {
    this.host.messages.error(`This link could not be opened: ${why}. Instead, ${instead}.`, 'link');
  }

  /** Opens the scene in the URL's fragment, if there is one, as an undoable step. The fragment
   * is taken off the address first, so that a link that cannot be opened (or stalls the page)
   * is not opened again by a reload, and the same link pasted again is a new one. Resolves with
   * null when it opened, '' when there was no link, else why it could not be opened. */
  private async openLink(): Promise<string | null> {
    const asked = this.host.messages.mark();
    let hash = location.hash;
    // A scene put in the query by hand (?s=…), where a link keeps it after # (#s=…): the same,
    // and the rest of the query kept as it was written.
    let query = location.search.slice(1).split('&');
    const scene = query.find((part) => part.startsWith('s='));
    if (hash.length <= 1 && scene !== undefined) {
      hash = `#${scene}`;
      query = query.filter((part) => part !== scene);
    }
    this.sayUnread(query);
    if (hash.length <= 1) return '';
    const rest = query.filter((part) => part !== '').join('&');
    history.replaceState(null, '', location.pathname + (rest === '' ? '' : `?${rest}`));
    let text: string | null;
    try {
      text = decodeFragment(hash);
    } catch (error) {
      return error instanceof LinkError ? error.message : String(error);
    }
    if (text === null) return '';
    const linked = text;
    // A new scene does not wait for a field that has been building for seconds.
    this.runtime.cancelBuild('a new scene was opened before it was built', SUPERSEDE_AFTER_MS);
    return this.serialized(async () => {
      const before = this.runtime.scene();
      try {
        await this.open(linked);
        if (before) this.history.push(before);
        this.afterHistory();
        this.host.messages.settled('link', asked);
        return null;
      } catch (error) {
        return reasonOf(error);
      }
    });
  }

  /** Opens a scene's text (a link's, the kept one): checked, built, its notes said, and its
   * models fetched behind it. The models of the scene before stop first, even if this one is
   * refused. */
  private async open(text: string): Promise<void> {
    this.host.models.stop();
    const opened = await openSceneText(this.runtime, text);
    for (const note of opened.notes) this.host.messages.info(note);
    this.host.models.fetch(opened.models);
  }

  /** After the history changed: the undo buttons, and every imported model that neither the
   * scene nor the history (nor a model on its way in) names any more let go, in the worker and
   * here. */
  private afterHistory(): void {
    this.host.historyChanged();
    const keep = new Set(this.host.models.incoming);
    for (const scene of [this.runtime.scene(), ...this.history.scenes()]) {
      for (const o of scene?.objects ?? []) if (o.mesh.kind === 'imported') keep.add(o.mesh.name);
    }
    void this.runtime.engine.keepOnly(keep).catch(() => undefined);
  }

  /** Runs `task` after every change of scene asked for before it has finished: edits, undo and
   * redo, reset and opened links each start from the scene the one before them left. */
  private serialized<T>(task: () => Promise<T>): Promise<T> {
    const next = this.queue.then(task);
    this.queue = next.catch(() => undefined);
    return next;
  }

  /** An edit (a scene, or a change to make to the current one): applied if the engine accepts
   * it, and then undoable. `fresh` starts the scene over (a preset) instead of changing only
   * what differs; the camera stays where it is unless `camera` says to put it where the new
   * scene's is. */
  commit(edit: Scene | Edit, fresh = false, camera: CameraOnLoad = 'adopt'): Promise<void> {
    const asked = this.host.messages.mark();
    return this.serialized(async () => {
      const before = this.runtime.scene();
      if (!before) return;
      const after = typeof edit === 'function' ? edit(before) : edit;
      // A control set to the value it had is no edit (a number clamped to the end of its range).
      if (!fresh && JSON.stringify(after) === JSON.stringify(before)) return;
      // A terrain of another size is seen whole again from where the camera looks: the view
      // of the old one showed a corner of a larger one, or looked out from inside its hills.
      const how = camera === 'adopt' && after.terrain.size !== before.terrain.size ? 'frame' : camera;
      try {
        await this.runtime.load(after, fresh, how);
        this.history.push(before);
        this.afterHistory();
        this.host.messages.settled('edit', asked);
      } catch (error) {
        this.refused(error);
      }
    });
  }

  /** Runs `scene` (a preset) from its first step as an undoable change, seen as on a first
   * visit, without waiting long for a field still building for the scene before. */
  choose(scene: Scene): Promise<void> {
    this.runtime.cancelBuild('another scene was chosen before it was built', SUPERSEDE_AFTER_MS);
    return this.commit(scene, true, 'frame');
  }

  /** Builds the running scene again, in its turn: an object whose model has just come in gets
   * its body (the rest flies on). */
  rebuild(): Promise<void> {
    return this.serialized(async () => {
      const scene = this.runtime.scene();
      try {
        if (scene) await this.runtime.load(scene);
      } catch (error) {
        this.refused(error);
      }
    });
  }

  /** Starts the running scene again from its first step, with the camera where it starts. */
  restart(): Promise<void> {
    return this.serialized(async () => {
      const scene = this.runtime.scene();
      if (!scene) return;
      try {
        await this.runtime.load(scene, true);
        this.runtime.resetCamera();
      } catch (error) {
        this.refused(error);
      }
    });
  }

  private refused(error: unknown): void {
    this.host.messages.error(`Not applied: ${reasonOf(error)}`, 'edit');
    this.host.reshow();
  }

  undo(): Promise<void> {
    return this.travel('undo');
  }

  redo(): Promise<void> {
    return this.travel('redo');
  }

  /** One step back or forward in the history, put back if the engine refuses it. */
  private travel(way: 'undo' | 'redo'): Promise<void> {
    return this.serialized(async () => {
      const current = this.runtime.scene();
      const target = current && (way === 'undo' ? this.history.undo(current) : this.history.redo(current));
      if (!current || !target) return;
      this.host.travelling(current, target);
      try {
        await this.runtime.load(target);
      } catch (error) {
        if (way === 'undo') this.history.revertUndo(target);
        else this.history.revertRedo(target);
        this.refused(error);
      }
      this.afterHistory();
    });
  }
}
