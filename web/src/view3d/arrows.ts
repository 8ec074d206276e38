// How long a leaf's force arrow is drawn, in the teaching view's quadtree and the 3D overlay
// alike (the paper's Figure 2): in proportion to the leaf's magnitude, the strongest as long as
// 0.85 of the smallest leaf, with a floor so that the weak forces of large empty cells still
// show their direction.

export interface ArrowScale {
  /** Length per unit of magnitude (acceleration). */
  perUnit: number;
  /** No arrow is drawn shorter than this. */
  floor: number;
  /** The strongest magnitude, drawn `perUnit * strongest` long. */
  strongest: number;
}

export function arrowScale(strongest: number, smallestLeaf: number): ArrowScale {
  return { perUnit: (0.85 * smallestLeaf) / Math.max(strongest, 1e-9), floor: 0.3 * smallestLeaf, strongest };
}

/** The drawn length of an arrow of `magnitude`. */
export function arrowLength(scale: ArrowScale, magnitude: number): number {
  return Math.max(magnitude * scale.perUnit, scale.floor);
}
