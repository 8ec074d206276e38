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
    /// A unit vector in 30 bits, so a tree leaf can hold its direction inline. Axis directions
    /// come back exactly; others within 2e-4 radians (3D) or 1e-6 (2D).
    fn encode_unit(self) -> u32;
    fn decode_unit(bits: u32) -> Self;
}

/// Quantises `v` in [-1, 1] to `0..=2 * steps`, with 0, -1 and 1 exact.
#[inline(always)]
fn quantize(v: f32, steps: u32) -> u32 {
    ((v.clamp(-1.0, 1.0) * steps as f32).round() as i32 + steps as i32) as u32
}

#[inline(always)]
fn dequantize(q: u32, steps: u32) -> f32 {
    (q as i32 - steps as i32) as f32 / steps as f32
}

const STEPS_2D: u32 = (1 << 23) - 1;
const STEPS_3D: u32 = (1 << 14) - 1;

#[inline(always)]
fn sign_not_zero(v: f32) -> f32 {
    if v < 0.0 { -1.0 } else { 1.0 }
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
    /// The point of the unit diamond |x| + |y| = 1 along the vector: its x in 29 bits, the sign
    /// of y in bit 29.
    fn encode_unit(self) -> u32 {
        let t = self.x / (self.x.abs() + self.y.abs());
        quantize(t, STEPS_2D) | ((self.y < 0.0) as u32) << 29
    }
    fn decode_unit(bits: u32) -> Self {
        let x = dequantize(bits & ((1 << 29) - 1), STEPS_2D);
        let y = (1.0 - x.abs()) * if bits >> 29 & 1 == 1 { -1.0 } else { 1.0 };
        Vec2::new(x, y).normalize()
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
    /// Octahedral encoding (Cigolle et al., "A Survey of Efficient Representations for
    /// Independent Unit Vectors", 2014), 15 bits per coordinate.
    fn encode_unit(self) -> u32 {
        let p = self / (self.x.abs() + self.y.abs() + self.z.abs());
        let (x, y) = if p.z >= 0.0 {
            (p.x, p.y)
        } else {
            ((1.0 - p.y.abs()) * sign_not_zero(p.x), (1.0 - p.x.abs()) * sign_not_zero(p.y))
        };
        quantize(x, STEPS_3D) | quantize(y, STEPS_3D) << 15
    }
    fn decode_unit(bits: u32) -> Self {
        let x = dequantize(bits & 0x7FFF, STEPS_3D);
        let y = dequantize(bits >> 15 & 0x7FFF, STEPS_3D);
        let z = 1.0 - x.abs() - y.abs();
        let (x, y) = if z >= 0.0 {
            (x, y)
        } else {
            ((1.0 - y.abs()) * sign_not_zero(x), (1.0 - x.abs()) * sign_not_zero(y))
        };
        Vec3::new(x, y, z).normalize()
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
            let v = Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let v = v.normalize_or_zero();
            if v == Vec3::ZERO {
                continue;
            }
            let bits = v.encode_unit();
            assert!(bits < 1 << 30);
            worst = worst.max((Vec3::decode_unit(bits) - v).length());
            let w = v.truncate().normalize();
            // For unit vectors this close, the chord is the angle.
            assert!((Vec2::decode_unit(w.encode_unit()) - w).length() < 1e-6, "{w}");
        }
        assert!(worst < 2e-4, "worst angle {worst}");
    }
}
