// Models the user brings: a file picked or dropped, an address typed, and the models an opened
// link names. Each is imported into the worker under a name no scene uses yet; a picked or
// dropped one then joins the scene as an object (an undoable edit), a link's rebuilds the scene
// that was waiting for it.
import { type Box, clearSpot, type Edit } from '../edit/operations';
import type { Runtime } from '../runtime/runtime';
import type { ModelTiming } from '../session/hook';
import {
  amongFiles,
  boxOf,
  type FindBeside,
  isPartOfModel,
  nameLabel,
  objectName,
  placeModel,
  uniqueMeshName,
  withFilesBeside,
  type ModelOptions,
} from '../session/models';
import { besideAddress, fetchModel, fetchModels, type PendingModel } from '../session/scene-source';
import type { Messages, Progress } from '../ui/messages';
import type { LinkedModels } from './session';
import { counted, reasonOf, safeDecode } from '../engine/reason';

/** The changes of scene a model makes, in their turn among the others (the session). */
export interface SceneChanges {
  commit(edit: Edit): Promise<void>;
  rebuild(): Promise<void>;
}

/** What a fetch's progress says: the size so far when the server gives no length. */
function fetchingLabel(display: string, fraction: number | null, bytes: number): string {
  return `Fetching ${display}${fraction === null ? ` (${(bytes / 2 ** 20).toFixed(1)} MiB)` : ''}`;
}

/** Said of a model for which `clearSpot` found no place on the terrain. */
const NO_CLEAR_GROUND =
  'No clear ground was left on the terrain for it, so it stands where the camera looks, among what is there: select it and drag the gizmo to move it.';

export class Intake implements LinkedModels {
  /** Models picked or dropped are brought in one after another, none dropped. */
  private queue: Promise<void> = Promise.resolve();
  private readonly onTheirWay = new Set<string>();
  /** The fetches of the last opened link's models, which a newer scene stops. */
  private linked = new AbortController();
  /** How long the last model took to come in, for the hook. */
  lastModel: ModelTiming | null = null;

  constructor(
    private readonly runtime: Runtime,
    private readonly messages: Messages,
    private readonly progress: Progress,
    /** The panel's choices for the next model: moving or an obstacle, and its tessellation. */
    readonly options: ModelOptions,
    private readonly changes: SceneChanges,
  ) {}

  /** Models imported and not yet in a scene: kept when unused ones are let go. */
  get incoming(): ReadonlySet<string> {
    return this.onTheirWay;
  }

  /** Models come from the file picker and from files dropped anywhere on `root`. */
  wire(root: HTMLElement, picker: HTMLInputElement): void {
    picker.addEventListener('change', () => {
      const files = [...(picker.files ?? [])];
      picker.value = '';
      this.addFiles(files);
    });
    root.addEventListener('dragover', (e) => {
      e.preventDefault();
      root.classList.add('dropping');
    });
    root.addEventListener('dragleave', () => root.classList.remove('dropping'));
    root.addEventListener('drop', (e) => {
      e.preventDefault();
      root.classList.remove('dropping');
      this.addFiles([...(e.dataTransfer?.files ?? [])]);
    });
  }

  /** Files picked or dropped together: each model among them is added, its buffers and textures
   * found among the others (a .gltf and its .bin); a model's part that came alone is named. */
  addFiles(files: File[]): void {
    const models = files.filter((f) => !isPartOfModel(f.name));
    if (models.length === 0) {
      const names = files.map((f) => nameLabel(f.name)).join(', ');
      const them = files.length === 1 ? 'it' : 'them';
      this.messages.error(`${names}: the data or textures of a .gltf model, not models: pick or drop ${them} together with the .gltf.`);
      return;
    }
    const find = amongFiles(files);
    // Each of several says how it went, and stays beside the others (a confirmation goes, and
    // the next took its place: of three, only the last was read).
    const several = models.length > 1;
    for (const file of models) void this.add(file, file.name, null, find, several);
  }

  /** Adds a .glb or .gltf file to the scene as an object, after any picked before it (none is
   * dropped); on any failure the scene is kept. Resolves when this one is in, or refused. */
  add(file: Blob, fileName: string, url: string | null = null, find: FindBeside = amongFiles([]), several = false): Promise<void> {
    const next = this.queue.then(() => this.bringIn(file, fileName, url, find, several));
    this.queue = next;
    return next;
  }

  private async bringIn(file: Blob, fileName: string, url: string | null, find: FindBeside, several: boolean): Promise<void> {
    const running = this.runtime.scene();
    if (!running) {
      this.messages.error(`${nameLabel(fileName)} could not be added: no scene is running yet.`);
      return;
    }
    // A scene runs, so the engine has started and told its limits.
    const { maxName } = await this.runtime.engine.limits();
    const current = this.runtime.scene() ?? running;
    const display = objectName(fileName, maxName);
    const imported = (name: string) => this.runtime.engine.importedFrom(name) !== undefined;
    const meshName = uniqueMeshName(current, display, imported, maxName);
    this.onTheirWay.add(meshName);
    try {
      this.progress.update('model', `Reading ${display}`, 0);
      const start = performance.now();
      const files = await withFilesBeside(this.runtime, file, find);
      const summary = await this.runtime.import(meshName, files, url);
      const imported = performance.now();
      const { maxExtent } = await this.runtime.engine.limits();
      const target = this.runtime.groundUnderTarget();
      const place = (ground: [number, number, number]) => placeModel(summary, ground, this.options, display, url, maxExtent);
      // On the terrain, clear of the models and the clouds' balls already there.
      const latest = this.runtime.scene() ?? current;
      const balls = latest.emitters.flatMap(({ shape: s }) =>
        s.kind === 'ball' ? [{ min: s.center.map((c) => c - s.radius), max: s.center.map((c) => c + s.radius) } as Box] : [],
      );
      const half = latest.terrain.size / 2;
      const spot = clearSpot(boxOf(place(target).object, summary), [...this.runtime.objects.boxes(), ...balls], { min: -half, max: half });
      const at = spot === null ? target : this.runtime.groundUnder(target[0] + spot[0], target[2] + spot[1], target[1]);
      const placed = place(at);
      const object = placed.object;
      const note = [placed.note, spot === null ? NO_CLEAR_GROUND : null].filter((t) => t !== null).join(' ') || null;
      await this.changes.commit((latest) => ({ ...latest, objects: [...latest.objects, object] }));
      if (!this.runtime.scene()?.objects.some((o) => o.mesh.kind === 'imported' && o.mesh.name === meshName)) {
        return;
      }
      const doneAt = performance.now();
      this.lastModel = { importMs: imported - start, fieldMs: doneAt - imported, buildMs: this.runtime.lastBuildMs, doneAt };
      const added = `Added ${display}: ${counted(summary.triangles, 'triangle')}, as ${this.options.moving ? 'a moving object' : 'an obstacle'}.`;
      const more = [
        note,
        turnedNote(summary.turned, summary.triangles),
        summary.degenerate > 0
          ? `${counted(summary.degenerate, 'triangle')} of no area (corners in one line) left out: ${summary.degenerate === 1 ? 'it has' : 'they have'} no normal to push along.`
          : null,
        summary.skipped.length > 0 ? `Skipped: ${summary.skipped.join('; ')}` : null,
      ].filter((t) => t !== null);
      // It came in: a refusal of it said before (without its .bin) is out of date.
      this.messages.withdraw(refusedWords(display));
      if (more.length === 0 && !several) this.messages.done(added);
      else this.messages.info([added, ...more].join(' '));
    } catch (error) {
      this.messages.error(`${refusedWords(display)} ${reasonOf(error)}`);
    } finally {
      this.onTheirWay.delete(meshName);
      this.progress.done('model');
    }
  }

  /** Asks for an address, and adds the model there. */
  askUrl(): void {
    // Nothing typed, or spaces only, is no address: as Cancel.
    const url = window.prompt('The address of a .glb (same site, or one that allows it):')?.trim();
    if (url) void this.addFromUrl(url);
  }

  /** A model from an address (this site, or one that allows it): a link can fetch it again.
   * The address is checked by the rule a scene's is held to before anything is fetched. */
  async addFromUrl(url: string): Promise<void> {
    const display = nameLabel(url);
    let model: Blob;
    let name: string;
    const fetching = new AbortController();
    try {
      await this.runtime.engine.checkUrl(url);
      const address = new URL(url, location.href);
      name = safeDecode(address.pathname.split('/').pop() || '') || 'model';
      const { maxImportBytes } = await this.runtime.engine.limits();
      model = await fetchModel(url, maxImportBytes, fetching.signal, (fraction, bytes) =>
        this.progress.update(url, fetchingLabel(display, fraction, bytes), fraction, () => fetching.abort()),
      );
    } catch (error) {
      this.messages.error(`${display} could not be fetched: ${reasonOf(error)}`);
      return;
    } finally {
      this.progress.done(url);
    }
    const { maxImportBytes } = await this.runtime.engine.limits();
    const find = besideAddress(this.runtime, url, location.href, maxImportBytes, fetching.signal, {
      progress: (address, fraction, bytes) =>
        this.progress.update(address, fetchingLabel(nameLabel(address), fraction, bytes), fraction, () => fetching.abort()),
      done: (address) => this.progress.done(address),
    });
    await this.add(model, name, url, find);
  }

  stop(): void {
    this.linked.abort();
  }

  /** Fetches an opened link's models one after another; as each arrives the scene is built
   * again, which gives the object that was waiting for it its body. */
  fetch(models: PendingModel[]): void {
    this.linked = new AbortController();
    void fetchModels(
      this.runtime,
      models,
      {
        progress: (model, fraction, bytes, cancel) =>
          this.progress.update(model.url, fetchingLabel(nameLabel(model.object), fraction, bytes), fraction, cancel),
        done: (model) => this.progress.done(model.url),
        arrived: (model) => {
          this.onTheirWay.add(model.name);
          return this.changes.rebuild().finally(() => this.onTheirWay.delete(model.name));
        },
        failed: (message) => this.messages.error(message),
      },
      this.linked.signal,
    );
  }
}

/** How a refusal of the model shown as `display` begins. */
function refusedWords(display: string): string {
  return `${display} could not be added:`;
}

/** What a model's faces that pointed into its closed parts, and were turned (`ImportSummary.turned`
 * of its `triangles`), say. */
function turnedNote(turned: number, triangles: number): string | null {
  if (turned === 0) return null;
  const what = turned === triangles ? 'Its faces' : `${turned} of its ${triangles} faces`;
  const were = turned === 1 ? 'it was' : 'they were';
  return `${what} pointed inward (wound clockwise seen from outside, where glTF winds them counter-clockwise), which would have drawn what comes near into it: ${were} turned to face out.`;
}
