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
