// The sky: a gradient from a blue zenith to a pale horizon behind the (transparent) canvas,
// and the scene's fog in the horizon's colour, so that distant terrain fades into it. Drawn by
// the page, not the GPU: a sky dome shaded every frame cost as much as the terrain under
// software rendering.
import * as THREE from 'three';

const HORIZON = new THREE.Color(0xdce8f2);
const ZENITH = '#7aa7d8';

export class Sky {
  constructor(
    private readonly scene: THREE.Scene,
    container: HTMLElement,
  ) {
    container.style.background = `linear-gradient(to bottom, ${ZENITH} 0%, #b9d2ea 45%, #${HORIZON.getHexString()} 75%)`;
    scene.fog = new THREE.Fog(HORIZON, 250, 600);
  }

  /** Fog for a camera `distance` from the middle of a scene of `radius`: none on the scene
   * itself, thick a few times its size beyond. */
  fit(distance: number, radius: number): void {
    const fog = this.scene.fog as THREE.Fog;
    fog.near = distance + radius;
    fog.far = distance + radius * 6;
  }
}
