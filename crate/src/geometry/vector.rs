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
    /// Bit `a` set where `self.axis(a) < o.axis(a)`: one compare of all axes at once, so that
    /// the tree's build places a piece against a cell's mid planes without a branch per axis.
    fn lt_bits(self, o: Self) -> u32;
    /// A unit vector in 30 bits, so a tree leaf can hold its direction inline. This default,
    /// the 2D one, keeps each component in fixed point, 15 bits each (within 1/16383, 0 and ±1
    /// exact); `Vec3` maps the sphere onto an octahedron instead (`octahedral`).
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

/// The part of `Vector` that is glam's own for both dimensions: the same delegation, written once.
/// Inlined by hint: the binding crate's benchmark loop calls them across the crate boundary.
macro_rules! glam_delegates {
    ($v:ident, $dim:literal) => {
        const DIM: usize = $dim;
        const ZERO: Self = $v::ZERO;
        const UP: Self = $v::Y;
        #[inline]
        fn splat(v: f32) -> Self {
            $v::splat(v)
        }
        #[inline]
        fn axis(self, i: usize) -> f32 {
            self[i]
        }
        #[inline]
        fn with_axis(mut self, i: usize, v: f32) -> Self {
            self[i] = v;
            self
        }
        #[inline]
        fn min_by_axis(self, o: Self) -> Self {
            self.min(o)
        }
        #[inline]
        fn max_by_axis(self, o: Self) -> Self {
            self.max(o)
        }
        #[inline]
        fn length(self) -> f32 {
            $v::length(self)
        }
        #[inline]
        fn is_finite(self) -> bool {
            $v::is_finite(self)
        }
        #[inline]
        fn normalize_or_zero(self) -> Self {
            $v::normalize_or_zero(self)
        }
    };
}

impl Vector for Vec2 {
    #[inline(always)]
    fn lt_bits(self, o: Self) -> u32 {
        self.cmplt(o).bitmask()
    }

    glam_delegates!(Vec2, 2);
}

impl Vector for Vec3 {
    /// Octahedral: the unit sphere folded onto the octahedron |x| + |y| + |z| = 1 and flattened
    /// to its (x, y) square, two 15-bit components (`octahedral`).
    fn encode_unit(self) -> u32 {
        octahedral::encode(self)
    }

    #[inline(always)]
    fn decode_unit(code: u32) -> Self {
        octahedral::decode(code)
    }

    /// In SIMD lanes (`Vec3A`): glam's `Vec3` compares axis by axis.
    #[inline(always)]
    fn lt_bits(self, o: Self) -> u32 {
        glam::Vec3A::from(self)
            .cmplt(glam::Vec3A::from(o))
            .bitmask()
    }

    glam_delegates!(Vec3, 3);
}

/// The octahedral encoding of unit vectors (Meyer et al., "On Floating-Point Normal Vectors",
/// 2010; Cigolle et al., "A Survey of Efficient Representations for Independent Unit Vectors",
/// 2014): the sphere is mapped onto the octahedron, whose lower half is folded over the upper,
/// and the (x, y) of that square kept in two 15-bit components. Every direction comes back
/// within 0.006° (of the best of the four codes around it, chosen when encoding), and decoding
/// normalises, so the length is 1 to rounding, as the paper's "normalized" direction asks.
mod octahedral {
    use glam::{Vec2, Vec3, Vec4};

    /// Steps of a component: codes `0..=2 * STEPS` fit in 15 bits, with -1, 0 and 1 exact.
    pub(super) const STEPS: u32 = (1 << 14) - 1;
    pub(super) const BITS: u32 = 15;

    fn sign(v: f32) -> f32 {
        if v >= 0.0 { 1.0 } else { -1.0 }
    }

    /// The square's point of a unit vector.
    fn fold(v: Vec3) -> Vec2 {
        let p = v / (v.x.abs() + v.y.abs() + v.z.abs());
        if p.z >= 0.0 {
            Vec2::new(p.x, p.y)
        } else {
            Vec2::new((1.0 - p.y.abs()) * sign(p.x), (1.0 - p.x.abs()) * sign(p.y))
        }
    }

    /// The lower half's points move towards the axes by `t = max(-z, 0)`, taken towards the
    /// sign of each component. Written as `(|z| - z) / 2` and `copysign`, which give those
    /// very floats (`|z| - z` is 0 or `-2z`, exactly; `u` is never -0, `component` makes +0),
    /// because WebAssembly's `f32.max` and a float `select` become branches in V8's code,
    /// taken one way or the other by the direction at hand: with them `leaf_at` took 9 % longer
    /// in WebAssembly (side by side, in turns).
    #[inline(always)]
    fn unfold(u: f32, w: f32) -> Vec3 {
        let z = 1.0 - u.abs() - w.abs();
        let t = 0.5 * (z.abs() - z);
        let (x, y) = (u - t.copysign(u), w - t.copysign(w));
        Vec3::new(x, y, z).normalize()
    }

    fn component(code: u32) -> f32 {
        (code as i32 - STEPS as i32) as f32 * (1.0 / STEPS as f32)
    }

    pub(super) fn encode(v: Vec3) -> u32 {
        let f = fold(v) * STEPS as f32 + Vec2::splat(STEPS as f32);
        // `as` truncates, which is the floor here: the fold's components lie in [-1, 1].
        let (u0, w0) = (f.x as u32, f.y as u32);
        // Of the four codes around the point, the one that decodes closest to `v`: the four
        // decoded side by side in SIMD lanes, each lane with `unfold`'s arithmetic in its order
        // (its max and select give the floats that `unfold`'s abs and copysign give), so that
        // each candidate is exactly what `decode` gives for it.
        let top = 2 * STEPS;
        let us = [u0, u0 + 1, u0, u0 + 1].map(|u| u.min(top));
        let ws = [w0, w0, w0 + 1, w0 + 1].map(|w| w.min(top));
        let (u, w) = (Vec4::from(us.map(component)), Vec4::from(ws.map(component)));
        let z = Vec4::ONE - u.abs() - w.abs();
        let t = (-z).max(Vec4::ZERO);
        let toward = |c: Vec4| c - Vec4::select(c.cmpge(Vec4::ZERO), t, -t);
        let (x, y) = (toward(u), toward(w));
        let r = (x * x + y * y + z * z).sqrt().recip();
        let (x, y, z) = (x * r, y * r, z * r);
        let (cx, cy, cz) = (y * v.z - z * v.y, z * v.x - x * v.z, x * v.y - y * v.x);
        // The sine of the angle: its cosine is 1 to within f32's precision at these angles.
        // The first of the closest, without a branch on which (a build encodes a direction
        // per leaf, and which is closest is a coin toss).
        let off = (cx * cx + cy * cy + cz * cz).sqrt();
        // A direction of no length has every lane NaN and no closest: the first, as before
        // (the bit past the four lanes makes that 4, and `& 3` the first).
        let closest = off.cmpeq(Vec4::splat(off.min_element())).bitmask() | 1 << 4;
        let best = (closest.trailing_zeros() & 3) as usize;
        us[best] | ws[best] << BITS
    }

    #[inline(always)]
    pub(super) fn decode(code: u32) -> Vec3 {
        let mask = (1 << BITS) - 1;
        unfold(component(code & mask), component(code >> BITS & mask))
    }
}

/// The largest angle, in degrees, between a direction and what comes back from its 30 bits,
/// over `samples` seeded random directions: the figure `npm run bench` reports.
pub fn worst_direction_error_degrees(samples: usize, seed: u64) -> f32 {
    let mut rng = crate::rng::Rng::new(seed);
    let mut worst = 0.0f32;
    for _ in 0..samples {
        let v = Vec3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        )
        .normalize_or_zero();
        if v != Vec3::ZERO {
            let back = Vec3::decode_unit(v.encode_unit());
            // From the dot and cross products of the unit vectors: exact at small angles.
            worst = worst.max(back.cross(v).length().atan2(back.dot(v)).to_degrees());
        }
    }
    worst
}

/// A cell coordinate from its real value, in one instruction: without the fix-ups of a saturating
/// `as` on x86_64, where a value out of range (or NaN) gives `i32::MIN`, which no cell has, so it
/// cannot match; elsewhere `as` saturates, as WebAssembly's own conversion does (NaN gives 0).
/// Truncation towards zero puts a point a fraction of a cell outside the low face in cell 0,
/// which is harmless where it is used (no piece lies outside the grid).
#[inline(always)]
pub(crate) fn truncate(t: f32) -> i32 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_cvttss_si32, _mm_set_ss};
        // SAFETY: SSE is part of every x86_64 target.
        unsafe { _mm_cvttss_si32(_mm_set_ss(t)) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        t as i32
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
            let back = Vec3::decode_unit(bits);
            assert!(
                (back.length() - 1.0).abs() < 1e-6,
                "{back}: length {}",
                back.length()
            );
            let w = v.truncate().normalize();
            assert!(
                (Vec2::decode_unit(w.encode_unit()) - w).length() < 1e-4,
                "{w}"
            );
        }
        let worst = worst_direction_error_degrees(100_000, 5);
        assert!(worst < 0.01, "worst error {worst} degrees");
        println!("worst direction error {worst} degrees");
    }

    /// The angle between `v` and what `code` decodes to, in f64 so that its rounding is not
    /// the encoder's.
    fn angle(v: Vec3, code: u32) -> f64 {
        let (a, b) = (v.as_dvec3(), Vec3::decode_unit(code).as_dvec3());
        a.cross(b).length().atan2(a.dot(b))
    }

    #[test]
    fn a_direction_gets_the_nearest_of_the_codes_beside_its_own() {
        let mut rng = Rng::new(9);
        use octahedral::{BITS, STEPS};
        let mask = (1 << BITS) - 1;
        for _ in 0..200_000 {
            let v = Vec3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            )
            .normalize_or_zero();
            if v == Vec3::ZERO {
                continue;
            }
            let code = v.encode_unit();
            let (u, w) = (code & mask, code >> BITS);
            let chosen = angle(v, code);
            for (du, dw) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
                let (nu, nw) = (u as i32 + du, w as i32 + dw);
                let codes = 0..=2 * STEPS as i32;
                if codes.contains(&nu) && codes.contains(&nw) {
                    let other = angle(v, nu as u32 | (nw as u32) << BITS);
                    // Within f32's precision of the sine the encoder compares (1e-7 radians,
                    // against codes 1e-4 apart).
                    assert!(chosen <= other + 1e-7, "{v}: {chosen} against {other}");
                }
            }
        }
    }
}
