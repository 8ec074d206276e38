// The legend: a key to everything the 3D view draws at the moment, from the same colours the
// views draw with.
import * as THREE from 'three';
import type { FieldKind, Scene } from '../engine/schema';
import type { ArrowScale } from '../view3d/arrows';
import { FIELD_COLORS, FIELD_NAMES } from '../view3d/fields';
import { OVERLAY_COLORS } from '../view3d/overlay';
import type { ViewSettings } from '../runtime/runtime';

export interface LegendInput {
  scene: Scene;
  view: ViewSettings;
  /** The overlay's drawn geometry (null until it is first shown, or when it is too large). */
  overlay: { deepest: number; scale: ArrowScale } | null;
  /** The objects drawn: a scene's whose models did not come (a link's from files) are not. */
  objects: number;
}

const css = (c: THREE.Color) => `#${c.getHexString()}`;
const hex = (n: number) => `#${n.toString(16).padStart(6, '0')}`;

function row(swatch: string, text: string, note = ''): string {
  return `<li><span class="swatch" style="${swatch}"></span><span>${text}${note ? ` <span class="note">${note}</span>` : ''}</span></li>`;
}

const fmt = (x: number) => (x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x.toPrecision(2));

export class Legend {
  readonly element: HTMLDetailsElement;
  private readonly list: HTMLUListElement;

  constructor(parent: HTMLElement, open: boolean) {
    this.element = document.createElement('details');
    this.element.className = 'legend';
    this.element.open = open;
    this.element.hidden = true;
    const summary = document.createElement('summary');
    summary.textContent = 'Legend';
    this.list = document.createElement('ul');
    this.element.append(summary, this.list);
    parent.appendChild(this.element);
  }

  show({ scene, view, overlay, objects }: LegendInput): void {
    const rows: string[] = [];
    if (scene.emitters.length > 0) {
      rows.push(row('background:#fff;border:1px solid #8796ad;border-radius:50%;width:12px', 'Particles of the cloud'));
      rows.push(row('border:1px dashed #9fb8d6;border-radius:50%;width:12px', 'Emitter', 'where its particles start'));
    }
    if (objects > 0) rows.push(row('background:#d64933', 'Objects', 'each with an octree field of its own'));
    if (view.fields) {
      const kinds = [...new Set(scene.fields.map((f) => f.kind))] as FieldKind[];
      for (const kind of kinds) {
        rows.push(
          row(`border:2px solid ${hex(FIELD_COLORS[kind])}`, `${FIELD_NAMES[kind]} field`, 'box and arrows: where it acts, which way'),
        );
      }
    }
    if ((view.boxes || view.arrows) && overlay) {
      const { shallow, deep, emptyFade } = OVERLAY_COLORS;
      if (view.boxes) {
        rows.push(
          row(
            `background:linear-gradient(90deg,${css(shallow)},${css(deep)})`,
            `Leaf boxes by depth, 1 to ${overlay.deepest}`,
            'deeper is smaller and stronger',
          ),
        );
        const faded = shallow.clone().lerp(new THREE.Color(1, 1, 1), emptyFade);
        rows.push(row(`border:2px solid ${css(shallow)}`, 'Leaf holding surface', 'pushes ten times as hard'));
        rows.push(row(`border:2px solid ${css(faded)}`, 'Empty leaf', "its parent's direction"));
      }
      if (view.arrows) {
        const s = overlay.scale;
        rows.push(row(`background:${css(OVERLAY_COLORS.surfaceArrow)};height:3px`, 'Force of a surface leaf'));
        rows.push(row(`background:${css(OVERLAY_COLORS.emptyArrow)};height:3px`, 'Force of an empty leaf'));
        rows.push(
          `<li class="note">Arrow length ∝ force: 1 unit of length is ${fmt(1 / s.perUnit)} units/s²; the strongest (${fmt(s.strongest)}) is ${fmt(s.strongest * s.perUnit)} long; none is drawn shorter than ${fmt(s.floor)}.</li>`,
        );
      }
    }
    this.list.innerHTML = rows.join('');
    this.element.hidden = rows.length === 0;
  }
}
