// The inspector's drawing: what the engine's explanation of a point or of a moving object says
// (web/src/engine/schema.ts: `Inspection`, `BodyInspection`), and nothing else. For a point,
// each tree's leaf box; for an empty leaf its parent outlined and the triangles whose normals it
// averaged highlighted on the mesh (the paper's Figure 3, in 3D), for a surface leaf its own;
// every force as an arrow to one scale; the path of a particle released there. For a moving
// object, its hit-test samples inside other objects' volumes and the leaves they fell in
// (section 3's hit test). Drawn over everything else, so that nothing of it hides in the terrain.
import * as THREE from 'three';
import type { BodyInspection, CellView, Inspection, Placement } from '../engine/schema';
import { FIELD_COLORS } from './fields';

type V3 = [number, number, number];

/** The inspector's colours, for the drawing and the card's key alike. */
export const INSPECTOR_COLORS = {
  leaf: 0xd81b60,
  parent: 0x6a1b9a,
  triangles: 0xffd600,
  resultant: 0x111111,
  tree: 0xe65100,
  thrust: 0x2e7d32,
  path: 0x0d47a1,
  samples: 0x00b8d4,
  level: { split: 0x546e7a, surface: 0xd81b60, empty: 0x9e9e9e },
};

/** How arrows are drawn: `perUnit` world units of length per unit of acceleration, the
 * longest at most `reach` long. */
export interface InspectScale {
  perUnit: number;
  reach: number;
}

/** Arrows shorter than this fraction of the reach are drawn without a label. */
const LABELLED = 0.15;

/** A scale for arrows whose strongest is `strongest` long at most `reach` world units: a round
 * number of acceleration units per unit of length (1, 2 or 5 times a power of ten), so that the
 * card can state it plainly. */
export function inspectScale(strongest: number, reach: number): InspectScale {
  const raw = Math.max(strongest, 1e-6) / Math.max(reach, 1e-6);
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].find((m) => m * power >= raw)! * power;
  return { perUnit: 1 / step, reach };
}

/** What the drawing shows, read back from what was drawn: for tests, through the hook. */
export interface InspectorReport {
  kind: 'point' | 'object';
  /** The point inspected, or the object's position. */
  at: V3;
  /** Each tree's leaf as drawn, in the world (its box's corners, placed by its object). */
  leaves: { name: string; min: V3; max: V3; depth: number; surface: boolean }[];
  /** Each tree's outlined parent (empty leaves only), likewise. */
  parents: { name: string; min: V3; max: V3 }[];
  /** The highlighted triangles' corners, 9 numbers a triangle, per tree. */
  highlighted: { name: string; corners: number[] }[];
  /** Every arrow: what it is, where it starts, its acceleration and its drawn length. */
  arrows: { what: string; from: V3; acceleration: V3; length: number }[];
  /** Points of the released particle's path drawn. */
  path: number;
  /** Hit-test samples drawn, hit leaves, and the deepest's depth, per object hit. */
  hits: { name: string; samples: number; leaves: number; depth: number }[];
  /** Cells of the build level drawn (the depth scrubber), and their labels. */
  level: { depth: number; cells: number; labels: string[] } | null;
  /** Every label in sight as the last frame placed it: its text, its point in the world, its size on
   * screen (pixels) and the sprite's `center` there (0 to 1 across it: where the point is). */
  labels: { text: string; at: V3; width: number; height: number; center: [number, number] }[];
}

/** A rectangle of the view, in pixels from its top left corner. */
export interface ScreenRect {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/** What a label is, for placing it on screen: its sprite, where it prefers to sit against its
 * point (the sprite's `center`), its size on screen, and its rank (lower ranks are placed
 * first, and others make way for them). */
interface Label {
  text: string;
  sprite: THREE.Sprite;
  prefer: [number, number];
  width: number;
  height: number;
  rank: number;
}

/** The ranks of labels: the sum first, then the forces it adds up, the leaf and its parent,
 * the released particle's path, and the build level's cells. */
const RANK = { resultant: 0, force: 1, leaf: 2, parent: 3, path: 4, level: 5 };

/** The rows a label may take against its point, tried in turn: its own, then a row lower or
 * higher, and so on (in label heights); in each, the side of its point it prefers, the other,
 * or either slid into the view. */
const ROWS = [0, 1.2, -1.2, 2.4, -2.4, 3.6, -3.6, 4.8, -4.8, 6, -6];

/** Whether some of `a` lies over `b`. */
function overlaps(a: ScreenRect, b: ScreenRect): boolean {
  return Math.min(a.right, b.right) > Math.max(a.left, b.left) && Math.min(a.bottom, b.bottom) > Math.max(a.top, b.top);
}

/** Where a label `width` x `height` lies with `center` against its point at `x`, `y`. */
function rectOf(x: number, y: number, width: number, height: number, [cx, cy]: [number, number]): ScreenRect {
  return { left: x - cx * width, right: x + (1 - cx) * width, top: y - (1 - cy) * height, bottom: y + cy * height };
}

/** A report of nothing drawn yet at `at`, which the drawing fills in as it goes. */
function emptyReport(kind: InspectorReport['kind'], at: V3): InspectorReport {
  return { kind, at, leaves: [], parents: [], highlighted: [], arrows: [], path: 0, hits: [], level: null, labels: [] };
}

/** A dot on the released particle's path every this many steps (half a second at 1/60 s). */
const PATH_DOTS_EVERY = 30;

/** The twelve edges of a unit cube, as pairs of corners (bit 0 = x, 1 = y, 2 = z). */
const EDGES = [0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7];

/** Drawn after everything else and through it: the inspector is what the reader asked for. */
const ON_TOP = 10;

function onTop<T extends THREE.Object3D>(o: T): T {
  o.renderOrder = ON_TOP;
  o.traverse((c) => {
    const m = (c as THREE.Mesh).material as THREE.Material | undefined;
    if (m) {
      m.depthTest = false;
      m.transparent = true;
    }
  });
  return o;
}

/** The edges of a cell of a tree, in that tree's frame. */
function cellEdges(cell: CellView, color: number, opacity = 1): THREE.LineSegments {
  const p: number[] = [];
  for (const corner of EDGES) {
    p.push(
      cell.min[0] + (corner & 1 ? cell.size : 0),
      cell.min[1] + (corner & 2 ? cell.size : 0),
      cell.min[2] + (corner & 4 ? cell.size : 0),
    );
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(p, 3));
  return onTop(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color, opacity })));
}

/** The faces of a cell, faint: what makes a small leaf stand out from afar. */
function cellFaces(cell: CellView, color: number): THREE.Mesh {
  const box = new THREE.Mesh(new THREE.BoxGeometry(cell.size, cell.size, cell.size), new THREE.MeshBasicMaterial({ color, opacity: 0.22 }));
  box.position.set(cell.min[0] + cell.size / 2, cell.min[1] + cell.size / 2, cell.min[2] + cell.size / 2);
  return onTop(box);
}

/** A group placed as an object's frame is in the world. */
function framed(placement: Placement): THREE.Group {
  const g = new THREE.Group();
  g.position.set(...placement.position);
  g.quaternion.set(...placement.rotation);
  return g;
}

const fmt = (x: number) => (Math.abs(x) >= 100 ? x.toFixed(0) : Math.abs(x) >= 10 ? x.toFixed(1) : x.toFixed(2));
const length3 = (v: V3) => Math.hypot(v[0], v[1], v[2]);

export class InspectorView {
  readonly group = new THREE.Group();
  private report: InspectorReport | null = null;
  private labels: Label[] = [];
  private readonly projected = new THREE.Vector3();

  /** `pixel`: the height of a pixel in world units at distance 1 from the camera, for labels
   * that keep their size on screen. */
  constructor(
    parent: THREE.Object3D,
    private readonly pixel: () => number,
  ) {
    parent.add(this.group);
  }

  get drawn(): InspectorReport | null {
    return this.report;
  }

  clear(): void {
    this.group.traverse((o) => {
      const m = o as THREE.Mesh;
      m.geometry?.dispose();
      const material = m.material as THREE.Material & { map?: THREE.Texture | null };
      material?.map?.dispose();
      material?.dispose?.();
    });
    this.group.clear();
    this.labels = [];
    this.report = null;
  }

  /** Places every label where it is on screen, in the view's `width` x `height` pixels seen
   * by `camera`: in rank order, each where it prefers if that is in the view and clear of the
   * labels placed before it and of `covered` (what lies over the view: the inspector's card,
   * the HUD), else in the first of its other places (`ROWS`) that is; none with no such place,
   * and none whose point is out of the view. Without it the labels of nearby points were drawn
   * over one another, past the view's edge and under the card, most of all on a phone. */
  layout(camera: THREE.Camera, width: number, height: number, covered: ScreenRect[]): void {
    if (this.labels.length === 0) return;
    const taken = [...covered];
    const shown: InspectorReport['labels'] = [];
    // In place: sorted by the first frame, the frames after it move nothing.
    for (const l of this.labels.sort((a, b) => a.rank - b.rank)) {
      const p = l.sprite.getWorldPosition(this.projected);
      const at = p.toArray();
      p.project(camera);
      const [x, y] = [((p.x + 1) / 2) * width, ((1 - p.y) / 2) * height];
      // A label whose point is out of sight would name nothing in the picture.
      l.sprite.visible = Math.abs(p.z) <= 1 && x >= 0 && x <= width && y >= 0 && y <= height;
      if (!l.sprite.visible) continue;
      const [cx, cy] = l.prefer;
      // Either side of its point, or that side slid along its row into the view.
      const into = (side: number) => Math.min(Math.max(side, 1 - (width - x) / l.width), x / l.width);
      const sides = [cx, 1 - cx, into(cx), into(1 - cx)];
      let free: { center: [number, number]; rect: ScreenRect } | undefined;
      for (const row of ROWS) {
        for (const side of sides) {
          const center: [number, number] = [side, cy + row];
          const r = rectOf(x, y, l.width, l.height, center);
          if (r.left >= 0 && r.right <= width && r.top >= 0 && r.bottom <= height && !taken.some((t) => overlaps(r, t))) {
            free = { center, rect: r };
            break;
          }
        }
        if (free) break;
      }
      // One with no place clear of the others is not drawn over them (the card has its number).
      l.sprite.visible = free !== undefined;
      if (!free) continue;
      l.sprite.center.set(...free.center);
      taken.push(free.rect);
      shown.push({ text: l.text, at, width: l.width, height: l.height, center: free.center });
    }
    if (this.report) this.report.labels = shown;
  }

  /** Draws an explanation of a point; `level` is the depth of the build to show around it
   * (the scrubber), or 0 for none. */
  showPoint(i: Inspection, scale: InspectScale, level: number): void {
    this.clear();
    const report = emptyReport('point', i.point);
    const labels: string[] = [];
    let cells = 0;
    for (const t of i.trees) {
      const frame = framed(t.world_from_local);
      frame.add(cellEdges(t.leaf, INSPECTOR_COLORS.leaf), cellFaces(t.leaf, INSPECTOR_COLORS.leaf));
      report.leaves.push({ name: t.name, ...this.worldBox(frame, t.leaf), depth: t.leaf.depth, surface: t.leaf.surface });
      const corner: V3 = [t.leaf.min[0] + t.leaf.size, t.leaf.min[1], t.leaf.min[2] + t.leaf.size];
      // Below the box's corner, out of the way of the arrows that start in it.
      const leafLabel = this.label(
        `${t.name}'s leaf: depth ${t.leaf.depth}, ${t.leaf.count} of N = ${t.max_per_leaf}, ${t.leaf.surface ? 'surface' : 'empty'}`,
        INSPECTOR_COLORS.leaf,
        corner,
        RANK.leaf,
        14,
        [-0.05, 1.2],
      );
      frame.add(leafLabel);
      if (t.parent) {
        frame.add(cellEdges(t.parent, INSPECTOR_COLORS.parent));
        report.parents.push({ name: t.name, ...this.worldBox(frame, t.parent) });
        const top: V3 = [t.parent.min[0], t.parent.min[1] + t.parent.size, t.parent.min[2]];
        frame.add(this.label(`parent: depth ${t.parent.depth}, ${t.parent.count} pieces`, INSPECTOR_COLORS.parent, top, RANK.parent));
      }
      if (level > 0 && t.levels.length > 0) {
        const shown = t.levels[Math.min(level, t.levels.length) - 1];
        for (const c of shown) {
          const kind = c.leaf ? (c.surface ? 'surface' : 'empty') : 'split';
          frame.add(cellEdges(c, INSPECTOR_COLORS.level[kind], 0.7));
          const text = `${c.count}/${t.max_per_leaf}${c.leaf ? '' : ' split'}`;
          frame.add(
            this.label(
              text,
              INSPECTOR_COLORS.level[kind],
              [c.min[0] + c.size / 2, c.min[1] + c.size / 2, c.min[2] + c.size / 2],
              RANK.level,
              13,
            ),
          );
          labels.push(text);
          cells++;
        }
      }
      this.group.add(frame);
      // The triangles are sent in the world already.
      const corners = new Float32Array(t.triangles);
      if (corners.length > 0) this.group.add(this.highlight(corners));
      report.highlighted.push({ name: t.name, corners: Array.from(corners) });
      this.arrow(report, scale, `${t.name}'s leaf`, i.point, t.force, INSPECTOR_COLORS.tree);
    }
    if (level > 0) report.level = { depth: level, cells, labels };
    for (const f of i.fields) this.arrow(report, scale, f.kind, i.point, f.acceleration, FIELD_COLORS[f.kind]);
    this.arrow(report, scale, 'resultant', i.point, i.resultant, INSPECTOR_COLORS.resultant, true);
    this.group.add(this.marker(i.point));
    if (i.path.length > 1) {
      const g = new THREE.BufferGeometry().setFromPoints(i.path.map((p) => new THREE.Vector3(...p)));
      this.group.add(onTop(new THREE.Line(g, new THREE.LineBasicMaterial({ color: INSPECTOR_COLORS.path }))));
      // A dot every half second, so the path reads as a speed too.
      const dots = i.path.filter((_, k) => k % PATH_DOTS_EVERY === 0).map((p) => new THREE.Vector3(...p));
      const d = new THREE.BufferGeometry().setFromPoints(dots);
      this.group.add(
        onTop(new THREE.Points(d, new THREE.PointsMaterial({ color: INSPECTOR_COLORS.path, size: 5, sizeAttenuation: false }))),
      );
      const end = i.path[i.path.length - 1];
      this.group.add(this.label('path after 4 s', INSPECTOR_COLORS.path, end, RANK.path, 13, [1.05, 1.1]));
    }
    report.path = i.path.length;
    this.report = report;
  }

  /** Draws what moves an object: its samples inside each other object's volume, the leaves
   * they fell in, and the forces (the hit test's per object, the fields, its engine, their sum). */
  showBody(b: BodyInspection, scale: InspectScale): void {
    this.clear();
    const report = emptyReport('object', b.position);
    for (const hit of b.hits) {
      const frame = framed(hit.world_from_local);
      for (const leaf of hit.leaves) {
        const deepest = leaf.depth === hit.depth;
        frame.add(cellEdges(leaf, deepest ? INSPECTOR_COLORS.leaf : INSPECTOR_COLORS.level.split, deepest ? 1 : 0.6));
      }
      this.group.add(frame);
      const g = new THREE.BufferGeometry().setFromPoints(hit.samples.map((p) => new THREE.Vector3(...p)));
      this.group.add(
        onTop(new THREE.Points(g, new THREE.PointsMaterial({ color: INSPECTOR_COLORS.samples, size: 3, sizeAttenuation: false }))),
      );
      report.hits.push({ name: hit.name, samples: hit.samples.length, leaves: hit.leaves.length, depth: hit.depth });
      this.arrow(report, scale, `${hit.name}'s hit test`, b.position, hit.force, INSPECTOR_COLORS.tree);
    }
    for (const f of b.fields) this.arrow(report, scale, f.kind, b.position, f.acceleration, FIELD_COLORS[f.kind]);
    this.arrow(report, scale, 'thrust', b.position, b.thrust, INSPECTOR_COLORS.thrust);
    this.arrow(report, scale, 'resultant', b.position, b.resultant, INSPECTOR_COLORS.resultant, true);
    this.report = report;
  }

  /** A box of `frame` (placed, not yet in the scene) as it is in the world. */
  private worldBox(frame: THREE.Group, cell: CellView): { min: V3; max: V3 } {
    frame.updateMatrixWorld();
    const box = new THREE.Box3(new THREE.Vector3(...cell.min), new THREE.Vector3(...cell.min).addScalar(cell.size)).applyMatrix4(
      frame.matrixWorld,
    );
    return { min: box.min.toArray(), max: box.max.toArray() };
  }

  /** Triangles (9 numbers each, in the world) filled over the mesh, with their edges. */
  private highlight(corners: Float32Array): THREE.Group {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(corners, 3));
    const group = new THREE.Group();
    const fill = new THREE.Mesh(
      g,
      new THREE.MeshBasicMaterial({ color: INSPECTOR_COLORS.triangles, opacity: 0.55, side: THREE.DoubleSide }),
    );
    group.add(fill, new THREE.LineSegments(new THREE.WireframeGeometry(g), new THREE.LineBasicMaterial({ color: 0x5d4037, opacity: 0.9 })));
    return onTop(group);
  }

  /** An arrow of `acceleration` from `from`, to the drawing's scale, with its size written at
   * its tip unless it is too short for a label of its own (the card lists every number). A
   * zero one is listed but not drawn. */
  private arrow(report: InspectorReport, scale: InspectScale, what: string, from: V3, acceleration: V3, color: number, bold = false): void {
    const magnitude = length3(acceleration);
    const length = magnitude * scale.perUnit;
    report.arrows.push({ what, from, acceleration, length });
    if (length <= 1e-6 || length < LABELLED * scale.reach) return;
    const dir = new THREE.Vector3(...acceleration).normalize();
    const head = Math.min(length * 0.3, Math.max(length * 0.15, 0.6));
    const arrow = new THREE.ArrowHelper(dir, new THREE.Vector3(...from), length, color, head, head * (bold ? 0.6 : 0.45));
    this.group.add(onTop(arrow));
    const tip = new THREE.Vector3(...from).addScaledVector(dir, length);
    // The sum's label to the left of its tip, the others' to the right: the two longest arrows
    // often point nearly the same way.
    const [rank, prefer]: [number, [number, number]] = bold ? [RANK.resultant, [1.05, -0.2]] : [RANK.force, [-0.05, -0.2]];
    this.group.add(this.label(`${what} ${fmt(magnitude)}`, color, tip.toArray(), rank, 13, prefer));
  }

  /** A small cross where the point is. */
  private marker(at: V3): THREE.LineSegments {
    const g = new THREE.BufferGeometry();
    const s = 0.4;
    const [x, y, z] = at;
    g.setAttribute(
      'position',
      new THREE.Float32BufferAttribute([x - s, y, z, x + s, y, z, x, y - s, z, x, y + s, z, x, y, z - s, x, y, z + s], 3),
    );
    return onTop(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: INSPECTOR_COLORS.resultant })));
  }

  /** Text at a point, the same size on screen however far away (`px` pixels tall), dark on a
   * light card so that it reads over terrain and sky alike. */
  private label(text: string, color: number, at: V3, rank: number, px = 14, prefer: [number, number] = [-0.05, -0.2]): THREE.Sprite {
    const ratio = 2;
    const canvas = document.createElement('canvas');
    const ctx = canvas.getContext('2d')!;
    const font = `600 ${px * ratio}px system-ui, sans-serif`;
    ctx.font = font;
    const pad = 4 * ratio;
    canvas.width = Math.ceil(ctx.measureText(text).width) + 2 * pad;
    canvas.height = Math.ceil(px * ratio * 1.4);
    ctx.font = font;
    ctx.fillStyle = 'rgba(255,255,255,0.88)';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.fillStyle = `#${new THREE.Color(color).multiplyScalar(0.75).getHexString()}`;
    ctx.textBaseline = 'middle';
    ctx.fillText(text, pad, canvas.height / 2);
    const texture = new THREE.CanvasTexture(canvas);
    texture.colorSpace = THREE.SRGBColorSpace;
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, sizeAttenuation: false }));
    const h = (canvas.height / ratio) * this.pixel();
    sprite.scale.set((h * canvas.width) / canvas.height, h, 1);
    sprite.center.set(...prefer);
    sprite.position.set(...at);
    this.labels.push({ text, sprite, prefer, width: canvas.width / ratio, height: canvas.height / ratio, rank });
    return onTop(sprite);
  }
}
