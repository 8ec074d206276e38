//! The one abstraction over dimension: the tree (paper section 3) is the same algorithm in the
//! plane (quadtree, Figures 1-3) and in space (octree), so it is written once over this trait.

use glam::{Vec2, Vec3};
use std::ops::{Add, AddAssign, Mul, Sub};

/// A point or direction in 2D or 3D space, implemented by `glam::Vec2` and `glam::Vec3`.
pub trait Vector:
    Copy
    + PartialEq
    + std::fmt::Debug
    + Default
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<f32, Output = Self>
    + AddAssign
    + Send
    + Sync
    + 'static
{
    /// Number of axes: 2 for the quadtree, 3 for the octree.
    const DIM: usize;
    /// Children per node, `2^DIM`.
    const CHILDREN: usize = 1 << Self::DIM;
    const ZERO: Self;
    /// The direction of last resort when every average cancels (see `tree::forces`): "up".
    const UP: Self;

    fn splat(v: f32) -> Self;
    fn axis(self, i: usize) -> f32;
    fn with_axis(self, i: usize, v: f32) -> Self;
    fn min_by_axis(self, o: Self) -> Self;
    fn max_by_axis(self, o: Self) -> Self;
    fn length(self) -> f32;
    fn is_finite(self) -> bool;
    fn normalize_or_zero(self) -> Self;
    /// A unit vector in 30 bits, so a tree leaf can hold its direction inline: each component
    /// in fixed point, `30 / DIM` bits (10 in 3D, 15 in 2D). Decoding is a multiply per
    /// component, with no square root, which matters as every particle decodes a direction
    /// every step. Components 0 and ±1 come back exactly; the others within 1/1022 (3D) or
    /// 1/32766 (2D), so the decoded length is 1 within 0.2% (3D).
    fn encode_unit(self) -> u32 {
        let steps = component_steps(Self::DIM);
        let bits = 30 / Self::DIM;
        (0..Self::DIM).fold(0, |code, a| {
            code | quantize(self.axis(a), steps) << (a * bits)
        })
    }

    #[inline(always)]
    fn decode_unit(code: u32) -> Self {
        let steps = component_steps(Self::DIM);
        let bits = 30 / Self::DIM;
        let mut v = Self::ZERO;
        for a in 0..Self::DIM {
            v = v.with_axis(a, dequantize(code >> (a * bits) & ((1 << bits) - 1), steps));
        }
        v
    }
}

/// The fixed-point scale of a component: `2^(bits - 1) - 1`, so that 0 and ±1 are exact.
const fn component_steps(dim: usize) -> u32 {
    (1 << (30 / dim - 1)) - 1
}

/// Quantises `v` in [-1, 1] to `0..=2 * steps`, with 0, -1 and 1 exact.
#[inline(always)]
fn quantize(v: f32, steps: u32) -> u32 {
    ((v.clamp(-1.0, 1.0) * steps as f32).round() as i32 + steps as i32) as u32
}

#[inline(always)]
fn dequantize(q: u32, steps: u32) -> f32 {
    (q as i32 - steps as i32) as f32 * (1.0 / steps as f32)
}

impl Vector for Vec2 {
    const DIM: usize = 2;
    const ZERO: Self = Vec2::ZERO;
    const UP: Self = Vec2::Y;
    fn splat(v: f32) -> Self {
        Vec2::splat(v)
    }
    fn axis(self, i: usize) -> f32 {
        self[i]
    }
    fn with_axis(mut self, i: usize, v: f32) -> Self {
        self[i] = v;
        self
    }
    fn min_by_axis(self, o: Self) -> Self {
        self.min(o)
    }
    fn max_by_axis(self, o: Self) -> Self {
        self.max(o)
    }
    fn length(self) -> f32 {
        Vec2::length(self)
    }
    fn is_finite(self) -> bool {
        Vec2::is_finite(self)
    }
    fn normalize_or_zero(self) -> Self {
        Vec2::normalize_or_zero(self)
    }
}

impl Vector for Vec3 {
    const DIM: usize = 3;
    const ZERO: Self = Vec3::ZERO;
    const UP: Self = Vec3::Y;
    fn splat(v: f32) -> Self {
        Vec3::splat(v)
    }
    fn axis(self, i: usize) -> f32 {
        self[i]
    }
    fn with_axis(mut self, i: usize, v: f32) -> Self {
        self[i] = v;
        self
    }
    fn min_by_axis(self, o: Self) -> Self {
        self.min(o)
    }
    fn max_by_axis(self, o: Self) -> Self {
        self.max(o)
    }
    fn length(self) -> f32 {
        Vec3::length(self)
    }
    fn is_finite(self) -> bool {
        Vec3::is_finite(self)
    }
    fn normalize_or_zero(self) -> Self {
        Vec3::normalize_or_zero(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    #[test]
    fn axis_directions_survive_encoding_exactly() {
        for v in [Vec3::X, Vec3::Y, Vec3::Z, -Vec3::X, -Vec3::Y, -Vec3::Z] {
            assert_eq!(Vec3::decode_unit(v.encode_unit()), v);
        }
        for v in [Vec2::X, Vec2::Y, -Vec2::X, -Vec2::Y] {
            assert_eq!(Vec2::decode_unit(v.encode_unit()), v);
        }
    }

    #[test]
    fn any_direction_survives_encoding_closely() {
        let mut rng = Rng::new(5);
        let mut worst = 0.0f32;
        for _ in 0..100_000 {
            let v = Vec3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            );
            let v = v.normalize_or_zero();
            if v == Vec3::ZERO {
                continue;
            }
            let bits = v.encode_unit();
            assert!(bits < 1 << 30);
            worst = worst.max((Vec3::decode_unit(bits) - v).length());
            let w = v.truncate().normalize();
            assert!(
                (Vec2::decode_unit(w.encode_unit()) - w).length() < 1e-4,
                "{w}"
            );
        }
        assert!(worst < 2e-3, "worst error {worst}");
    }
}
