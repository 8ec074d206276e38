// The in-browser benchmark: the same scene and the same measurements as the native criterion
// benches (crate/benches), timed with performance.now(). `npm run bench` runs this page in
// headless Chromium and prints its figures beside the native ones.
import init, { BenchTerrain, Engine, Library, benchmarkScene } from '../../pkg/octofield.js';

export interface BenchResult {
  name: string;
  /** Mean milliseconds per iteration. */
  meanMs: number;
  medianMs: number;
  iterations: number;
}

function measure(name: string, warmup: number, iterations: number, f: () => void): BenchResult {
  for (let i = 0; i < warmup; i++) f();
  const times: number[] = [];
  for (let i = 0; i < iterations; i++) {
    const t = performance.now();
    f();
    times.push(performance.now() - t);
  }
  return summary(name, times);
}

function summary(name: string, times: number[]): BenchResult {
  const sorted = [...times].sort((a, b) => a - b);
  return {
    name,
    meanMs: times.reduce((a, b) => a + b, 0) / times.length,
    medianMs: sorted[Math.floor(sorted.length / 2)],
    iterations: times.length,
  };
}

async function run(): Promise<BenchResult[]> {
  await init();
  const terrain = new BenchTerrain();
  const build = measure('octree/build 130k triangles', 2, 12, () => terrain.buildTree());
  const unguarded = JSON.parse(benchmarkScene());
  unguarded.step.guard = false;
  const engines = [benchmarkScene(), JSON.stringify(unguarded)].map((scene) => {
    const engine = new Engine(scene, () => undefined, new Library());
    // As natively: the particles have been re-sorted along the Morton curve once (16 steps).
    engine.step(16);
    return engine;
  });
  // The guard's price: the step with it on and off, in turns, so that a machine whose speed
  // drifts weighs on both alike.
  const times: [number[], number[]] = [[], []];
  for (let i = 0; i < 30; i++) {
    engines.forEach((engine, k) => {
      const t = performance.now();
      engine.step(1);
      times[k].push(performance.now() - t);
    });
  }
  const [step, stepUnguarded] = (['world/step 100k particles', 'world/step 100k particles, guard off'] as const).map((name, k) =>
    summary(name, times[k]),
  );
  for (const engine of engines) engine.free();
  terrain.free();
  return [build, step, stepUnguarded];
}

declare global {
  interface Window {
    benchResults: Promise<BenchResult[]>;
  }
}

window.benchResults = run();
window.benchResults.then(
  (results) => {
    const table = document.querySelector('#results')!;
    table.innerHTML = '<tr><th>benchmark</th><th>mean</th><th>median</th><th>iterations</th></tr>';
    for (const r of results) {
      const row = document.createElement('tr');
      row.innerHTML = `<td>${r.name}</td><td>${r.meanMs.toFixed(2)} ms</td><td>${r.medianMs.toFixed(2)} ms</td><td>${r.iterations}</td>`;
      table.appendChild(row);
    }
    document.querySelector('#status')!.textContent = 'Done.';
  },
  (error: unknown) => {
    document.querySelector('#status')!.textContent = `Failed: ${String(error)}`;
  },
);
