// The stats panel: what the engine measured, and the page's own timings. The step count and
// the simulated time are the timeline's (timeline.ts).
import type { EngineInfo } from '../engine/protocol';
import type { ShownStats } from '../runtime/runtime';

const ROWS: [keyof ShownStats, string, (s: ShownStats) => string][] = [
  ['particles', 'Particles', (s) => s.particles.toLocaleString('en')],
  ['step_ms', 'Cost of a step', (s) => `${s.step_ms.toFixed(2)} ms`],
  ['fps', 'Frame rate', (s) => `${s.fps.toFixed(0)} fps`],
  ['terrain_leaves', 'Octree leaves', (s) => `${s.terrain_leaves.toLocaleString('en')} (depth ${s.terrain_depth})`],
  ['min_clearance', 'Min clearance', (s) => (s.min_clearance === null ? '–' : s.min_clearance.toFixed(2))],
  ['penetrations', 'Penetrations', penetrationsText],
  ['objects', 'Objects', (s) => String(s.objects)],
  ['intersections', 'Intersections', (s) => atLeast(s, s.intersections)],
  ['guard', 'Guard', guardText],
  ['engine', 'Engine', (s) => engineText(s.engine)],
];

/** Which module runs the step: "WASM, 2 threads", or "WASM, 1 thread (why)". */
export function engineText(engine: EngineInfo | null): string {
  if (engine === null) return 'WASM';
  const threads = `WASM, ${engine.threads} ${engine.threads === 1 ? 'thread' : 'threads'}`;
  return engine.reason === null ? threads : `${threads} (${engine.reason})`;
}

/** A count of the exact checks, which on a scene too large to check in full within their work
 * budget count what they looked at. */
function atLeast(s: ShownStats, n: number): string {
  return s.checks_complete ? String(n) : `at least ${n} (not all checked)`;
}

/** The particles below the terrain or inside an object. With the guard on none can move into an
 * object, so one inside was placed there: emitted inside it, or covered by an object put, moved or
 * grown over the cloud. */
function penetrationsText(s: ShownStats): string {
  const count = atLeast(s, s.penetrations);
  if (!s.guard || s.inside_objects === 0) return count;
  return `${count}; ${s.inside_objects} of them inside an object, placed there, not gone in`;
}

/** How often the exact guard had to stop what the field let through. */
function guardText(s: ShownStats): string {
  if (!s.guard) return 'off (field alone)';
  const n = (x: number) => x.toLocaleString('en');
  const contacts = s.contacts_prevented_total > 0 ? `, ${n(s.contacts_prevented_total)} contacts` : '';
  return `stopped ${n(s.crossings_prevented_total)}${contacts}`;
}

export class StatsPanel {
  readonly element: HTMLDetailsElement;
  private readonly summary: HTMLElement;
  private readonly cells = new Map<keyof ShownStats, HTMLElement>();

  constructor(parent: HTMLElement, open: boolean) {
    this.element = document.createElement('details');
    this.element.className = 'stats-box';
    this.element.open = open;
    this.element.hidden = true;
    const summary = document.createElement('summary');
    summary.textContent = 'Statistics';
    this.summary = summary;
    const table = document.createElement('table');
    table.className = 'stats';
    table.setAttribute('aria-label', 'Simulation statistics');
    for (const [key, label] of ROWS) {
      const row = table.insertRow();
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = label;
      row.appendChild(th);
      const td = row.insertCell();
      td.dataset.stat = key;
      this.cells.set(key, td);
    }
    this.element.append(summary, table);
    parent.appendChild(this.element);
  }

  show(stats: ShownStats): void {
    this.element.hidden = false;
    // Folded, it still says what the paper is about: nothing went through anything.
    const crossings = [`${stats.penetrations} penetrations`, ...(stats.objects > 0 ? [`${stats.intersections} intersections`] : [])];
    this.summary.textContent = `Statistics: ${crossings.join(', ')}`;
    for (const [key, , format] of ROWS) this.cells.get(key)!.textContent = format(stats);
    this.cells.get('penetrations')!.classList.toggle('bad', stats.penetrations > 0);
    this.cells.get('intersections')!.classList.toggle('bad', stats.intersections > 0);
    this.cells.get('guard')!.title = stats.guard
      ? `Since the start, the exact guard stopped ${stats.crossings_prevented_total} particle moves that the field alone would have let into a surface, and shortened ${stats.contacts_prevented_total} moves of objects that would have touched.`
      : "The guard is off: only the paper's field avoids collisions, and Penetrations counts what it lets through.";
    this.cells.get('engine')!.title =
      stats.engine?.reason === null
        ? 'The threaded WebAssembly module: each step spreads its particles over one thread per core.'
        : 'The single-threaded WebAssembly module. The threaded one runs only where the page is cross-origin isolated (served with COOP and COEP headers).';
  }
}
