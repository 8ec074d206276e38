//! Leaf forces, as section 3 of the paper assigns them.
//!
//! Direction: "the normal vector of each triangle in the octant is calculated. These normals are
//! then averaged and normalized to determine the repulsive direction." An empty leaf takes "the
//! average normal of all object pieces that fall within the parent octant". Normals are unit
//! normals, each piece counting once whatever its size, as the paper says.
//!
//! Magnitude: "increasing the force linearly according to the depth of the octree", and "in
//! octants actually enclosing portions of the surface area the repulsive force is increased by an
//! order of magnitude": `strength * depth`, times `surface_multiplier` in leaves with pieces.
//!
//! Where the normals cancel (a thin double-sided plate, a closed object inside one cell) the paper
//! is silent and the average has no direction. The fallback, so that no NaN can come out:
//! 1. the direction from the centroid of the pieces to the centre of the cell they were averaged
//!    in, so the force still points away from the object;
//! 2. if that too is (nearly) zero, "up": +y in both dimensions.

use super::{MAX_DEPTH, TreeParams};
use crate::geometry::Vector;

/// An average normal shorter than this has cancelled: the normals disagree too much to point
/// anywhere.
const CANCELLED: f32 = 1e-3;

/// The repulsion direction of a cell with `count` pieces whose unit normals add up to
/// `normal_sum`, centred at `cell_center` with side `cell_size`. `centroid` (the mean of the
/// pieces' centroids) is only asked for when the normals cancel. Never NaN, always unit length.
pub(crate) fn direction<V: Vector>(
    normal_sum: V,
    count: usize,
    centroid: impl FnOnce() -> V,
    cell_center: V,
    cell_size: f32,
) -> V {
    debug_assert!(count > 0);
    let average = normal_sum * (1.0 / count as f32);
    if average.length() > CANCELLED {
        return average.normalize_or_zero();
    }
    let away = cell_center - centroid();
    if away.length() > CANCELLED * cell_size {
        away.normalize_or_zero()
    } else {
        V::UP
    }
}

/// A leaf's magnitude, from its depth and whether it holds surface.
#[inline(always)]
pub(crate) fn magnitude(params: &TreeParams, depth: u8, surface: bool) -> f32 {
    let m = params.strength * depth as f32;
    if surface {
        m * params.surface_multiplier
    } else {
        m
    }
}

/// Every magnitude a leaf of a tree with these parameters can have, by depth and surface:
/// `magnitude`'s, looked up, so that a lookup takes the surface multiplier without a branch.
/// Picking between two floats is a branch in V8's code for WebAssembly, taken by whichever
/// kind of leaf a point is in: with it `leaf_at` took 3 % longer in WebAssembly (side by side,
/// in turns).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Magnitudes([f32; 2 * (MAX_DEPTH as usize + 1)]);

impl Magnitudes {
    pub(crate) fn new(params: &TreeParams) -> Self {
        Self(std::array::from_fn(|i| {
            magnitude(params, (i / 2) as u8, i % 2 == 1)
        }))
    }

    #[inline(always)]
    pub(crate) fn get(&self, depth: u8, surface: bool) -> f32 {
        self.0[(depth as usize) << 1 | surface as usize]
    }
}
