// The trees' memory beside the dense grids they stand in for, every object's: what the paper's
// adaptive octree saves (section 3: big cells far from the surface, small ones at it). Asked of
// the engine when the panel is open, once per scene.
import type { TreeMemory } from '../engine/schema';
import { escapeHtml } from './html';

function bytes(n: number): string {
  const units = ['bytes', 'KiB', 'MiB', 'GiB', 'TiB', 'PiB', 'EiB'];
  let i = 0;
  while (n >= 1024 && i < units.length - 1) {
    n /= 1024;
    i++;
  }
  return i === 0 ? `${n} bytes` : `${n >= 100 ? n.toFixed(0) : n.toFixed(1)} ${units[i]}`;
}

/** How `dense` compares with `tree`, said so that a huge ratio still reads, and a grid
 * smaller than the tree says so. */
function ratio(dense: number, tree: number): string {
  const r = dense / Math.max(tree, 1);
  const times = (x: number) =>
    x >= 1e6 ? x.toExponential(1).replace('e+', ' × 10^') : x >= 10 ? Math.round(x).toLocaleString('en') : x.toFixed(1);
  return r >= 1 ? `${times(r)}× the tree` : `1/${times(1 / r)} of the tree`;
}

const cell = (size: number) => (size >= 10 ? size.toFixed(1) : size.toPrecision(2));

export class MemoryPanel {
  readonly element: HTMLDetailsElement;
  private readonly table: HTMLTableElement;
  private stale = true;

  /** `ask`: the engine's figures for the running scene. */
  constructor(
    parent: HTMLElement,
    private readonly ask: () => Promise<TreeMemory[]>,
  ) {
    this.element = document.createElement('details');
    this.element.className = 'memory';
    const summary = document.createElement('summary');
    summary.textContent = 'Memory beside dense grids';
    this.table = document.createElement('table');
    this.table.className = 'stats memory-table';
    this.element.append(summary, this.table);
    this.element.addEventListener('toggle', () => void this.refresh());
    parent.appendChild(this.element);
  }

  /** A new scene runs: its figures are asked for when the panel is (or next is) open. */
  invalidate(): void {
    this.stale = true;
    void this.refresh();
  }

  private async refresh(): Promise<void> {
    if (!this.element.open || !this.stale) return;
    this.stale = false;
    try {
      this.show(await this.ask());
    } catch {
      // The engine stopped: it says so itself; the figures come with the scene it restarts.
      this.stale = true;
    }
  }

  private show(trees: TreeMemory[]): void {
    const head =
      '<thead><tr><th scope="col">Tree</th><th scope="col">Octree</th><th scope="col">Dense, finest leaf</th><th scope="col">Dense, same error</th></tr></thead>';
    const rows = trees.map(
      (t) => `<tr data-tree="${escapeHtml(t.name)}">
      <th scope="row">${escapeHtml(t.name)}</th>
      <td>${bytes(t.tree_bytes)}</td>
      <td title="cells ${cell(t.finest_cell)} wide (depth ${t.finest_depth})">${bytes(t.dense_finest_bytes)}<br><span class="note">${ratio(t.dense_finest_bytes, t.tree_bytes)}, cells ${cell(t.finest_cell)} wide</span></td>
      <td title="cells ${cell(t.same_error_cell)} wide (depth ${t.same_error_depth}), the coarsest leaf at the surface">${bytes(t.dense_same_error_bytes)}<br><span class="note">${ratio(t.dense_same_error_bytes, t.tree_bytes)}, cells ${cell(t.same_error_cell)} wide</span></td>
    </tr>`,
    );
    this.table.innerHTML = `<caption>A dense grid keeps a direction and a magnitude (16 bytes) in every cell: at the finest leaf's size, or at the coarsest surface leaf's (the same worst error at the surface as the tree).</caption>${head}<tbody>${rows.join('')}</tbody>`;
  }
}
