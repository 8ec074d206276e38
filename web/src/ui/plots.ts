// Plots over time: how well the field does as the scene runs (clearance, penetrations, the
// guard's prevented crossings, particles, the cost of a step), one row per step whose stats the
// runtime measured, drawn with uPlot and exported as CSV. Folded at first: uPlot is fetched only
// when the panel is first opened, so the page does not carry it until then.
import type uPlot from 'uplot';
import type { ShownStats } from '../runtime/runtime';
import { counted } from '../engine/reason';

/** The columns kept per step measured, in the CSV's order. */
const COLUMNS = [
  'step',
  'time_s',
  'min_clearance',
  'mean_clearance',
  'penetrations',
  'crossings_prevented',
  'particles',
  'step_ms',
] as const;
type Column = (typeof COLUMNS)[number];

/** The most rows kept: a long run drops its oldest. */
const MAX_ROWS = 100_000;

/** The charts: a title, and the columns drawn in it against time, each in its colour. */
const CHARTS: { title: string; series: [Column, string, string][] }[] = [
  {
    title: 'Clearance over the terrain (units)',
    series: [
      ['min_clearance', 'minimum', '#c0271d'],
      ['mean_clearance', 'mean', '#2f6fdb'],
    ],
  },
  {
    title: 'Through the surface, per step',
    series: [
      ['penetrations', 'penetrations', '#c0271d'],
      ['crossings_prevented', "guard's prevented crossings", '#e07b16'],
    ],
  },
  { title: 'Particles in the scene', series: [['particles', 'particles', '#18a5a5']] },
  { title: 'Cost of a step (ms)', series: [['step_ms', 'step time', '#5b4a8a']] },
];

const WIDTH = 300;
const HEIGHT = 110;

/** How the plots write their values: 10K, 1.5M, 0.25. */
const SHORT = new Intl.NumberFormat('en', { notation: 'compact', maximumFractionDigits: 2 });

export class Plots {
  readonly element: HTMLDetailsElement;
  private readonly rows: Record<Column, (number | null)[]> = Object.fromEntries(COLUMNS.map((c) => [c, []])) as unknown as Record<
    Column,
    (number | null)[]
  >;
  private charts: uPlot[] | null = null;
  private loading: Promise<void> | null = null;
  private redrawQueued = false;
  private readonly holder: HTMLElement;
  private readonly count: HTMLElement;
  private readonly downloadButton: HTMLButtonElement;

  constructor(parent: HTMLElement) {
    this.element = document.createElement('details');
    this.element.className = 'plots';
    const summary = document.createElement('summary');
    summary.textContent = 'Plots over time';
    this.holder = document.createElement('div');
    this.holder.className = 'plot-charts';
    const tools = document.createElement('div');
    tools.className = 'plot-tools';
    const download = document.createElement('button');
    download.type = 'button';
    download.textContent = 'Download CSV';
    download.addEventListener('click', () => this.download());
    this.downloadButton = download;
    this.count = document.createElement('span');
    this.count.className = 'note';
    tools.append(download, this.count);
    this.showCount();
    this.element.append(summary, tools, this.holder);
    this.element.addEventListener('toggle', () => {
      if (this.element.open) void this.draw();
    });
    parent.appendChild(this.element);
  }

  /** Keeps a measurement (`dt`: the scene's step, for the time). A step measured again
   * replaces its row; a step count that went back (a reset, a new scene) starts afresh; a scene
   * measured before its first step has no step to keep. */
  record(stats: ShownStats, dt: number): void {
    const steps = this.rows.step;
    const last = steps.length > 0 ? steps[steps.length - 1]! : -1;
    if (stats.steps < last) this.clear();
    if (stats.steps === 0) return;
    if (stats.steps === last) for (const c of COLUMNS) this.rows[c].pop();
    const values: Record<Column, number | null> = {
      step: stats.steps,
      // To a microsecond: the step's f32 dt times the steps wrote 0.16666667999999998.
      time_s: Math.round(stats.steps * dt * 1e6) / 1e6,
      min_clearance: stats.min_clearance,
      mean_clearance: stats.mean_clearance,
      penetrations: stats.penetrations,
      crossings_prevented: stats.guard ? stats.crossings_prevented : null,
      particles: stats.particles,
      step_ms: stats.step_ms,
    };
    for (const c of COLUMNS) {
      this.rows[c].push(values[c]);
      if (this.rows[c].length > MAX_ROWS) this.rows[c].shift();
    }
    this.queueRedraw();
  }

  private clear(): void {
    for (const c of COLUMNS) this.rows[c].length = 0;
    this.showCount();
  }

  /** How many steps are kept; before the first, what will fill the charts, and no CSV to take. */
  private showCount(): void {
    const measured = this.rows.step.length;
    this.count.textContent =
      measured > 0 ? `${counted(measured, 'step')} measured` : 'Nothing measured yet: the charts fill as the scene runs (Play).';
    this.downloadButton.disabled = measured === 0;
  }

  /** The measurements as CSV, one row per step measured (an empty cell: nothing to measure). */
  private csv(): string {
    const lines = [COLUMNS.join(',')];
    for (let i = 0; i < this.rows.step.length; i++) lines.push(COLUMNS.map((c) => this.rows[c][i] ?? '').join(','));
    return `${lines.join('\n')}\n`;
  }

  private download(): void {
    const url = URL.createObjectURL(new Blob([this.csv()], { type: 'text/csv' }));
    const a = document.createElement('a');
    a.href = url;
    a.download = 'octofield-stats.csv';
    a.click();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  private queueRedraw(): void {
    this.showCount();
    if (this.redrawQueued || !this.element.open || !this.charts) return;
    this.redrawQueued = true;
    requestAnimationFrame(() => {
      this.redrawQueued = false;
      this.update();
    });
  }

  private update(): void {
    const time = this.rows.time_s as number[];
    for (const [k, chart] of CHARTS.entries())
      this.charts?.[k].setData([time, ...chart.series.map(([c]) => this.rows[c])] as uPlot.AlignedData);
  }

  /** Makes the charts the first time the panel opens (uPlot fetched then), and brings them up
   * to date. */
  private async draw(): Promise<void> {
    this.loading ??= (async () => {
      const [{ default: UPlot }] = await Promise.all([import('uplot'), import('uplot/dist/uPlot.min.css')]);
      this.charts = CHARTS.map((chart) => {
        const figure = document.createElement('figure');
        const caption = document.createElement('figcaption');
        caption.textContent = chart.title;
        figure.appendChild(caption);
        this.holder.appendChild(figure);
        return new UPlot(
          {
            width: WIDTH,
            height: HEIGHT,
            scales: { x: { time: false } },
            // Short numbers up the side ("10K"): "10,000" did not fit the axis' 44 px. Ticks
            // 16 px apart or more: at uPlot's 30 the chart's 60 px of height showed only "0".
            axes: [
              { label: 'time (s)', labelSize: 16, size: 30 },
              { size: 44, space: 16, values: (_, ticks) => ticks.map((t) => SHORT.format(t)) },
            ],
            series: [{ label: 'time (s)' }, ...chart.series.map(([, label, stroke]) => ({ label, stroke, width: 1.5, spanGaps: false }))],
            // A key of the lines; their values come with the cursor, where "--" stood before.
            legend: { show: true, live: false },
            cursor: { drag: { x: false, y: false } },
          },
          [[], ...chart.series.map(() => [])],
          figure,
        );
      });
    })();
    await this.loading;
    this.update();
  }
}
