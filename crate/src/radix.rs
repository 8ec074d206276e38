//! The one radix sort of the crate, for keys of a code and a number, and the Morton code that
//! both of its users sort by.

use crate::geometry::Aabb;
use glam::Vec3;

/// Sorts `keys` (a code of 30 bits in the high 32, a number in the low, made in number order)
/// by code: a stable radix sort, three passes of 10 bits, so that equal codes keep number order
/// and the result is that of sorting the distinct keys, on any number of threads. The particles'
/// Morton re-sort (`Particles::sort_along_morton`) and the welding of a mesh's corners
/// (`geometry::outward`) sort by it. Linear, where a comparison sort is not: the whole re-sort
/// of the benchmark's 100,000 particles, 16 steps after the last, takes 2.4 ms instead of 3.2.
/// Not inlined: one copy in the module for its two callers, not two.
#[inline(never)]
pub(crate) fn sort_by_code(keys: &mut Vec<u64>, spare: &mut Vec<u64>) {
    const BITS: u32 = 10;
    const BUCKETS: usize = 1 << BITS;
    spare.clear();
    spare.resize(keys.len(), 0);
    for pass in 0..3 {
        let digit = |k: u64| (k >> (32 + pass * BITS)) as usize & (BUCKETS - 1);
        let mut starts = [0usize; BUCKETS];
        for &k in keys.iter() {
            starts[digit(k)] += 1;
        }
        let mut sum = 0;
        for s in &mut starts {
            (*s, sum) = (sum, sum + *s);
        }
        for &k in keys.iter() {
            let d = digit(k);
            spare[starts[d]] = k;
            starts[d] += 1;
        }
        std::mem::swap(keys, spare);
    }
}

/// Morton (Z-order) codes of 30 bits over a box, 10 bits an axis: points near in space get
/// near codes, and equal points equal codes.
pub(crate) struct Morton {
    min: Vec3,
    scale: Vec3,
}

impl Morton {
    pub(crate) fn over(bounds: &Aabb<Vec3>) -> Self {
        let scale = Vec3::splat(1023.0) / bounds.size().max(Vec3::splat(f32::MIN_POSITIVE));
        Self {
            min: bounds.min,
            scale,
        }
    }

    /// The code of `p`'s cell, a point outside the box in the nearest one.
    pub(crate) fn code(&self, p: Vec3) -> u32 {
        let q = ((p - self.min) * self.scale).clamp(Vec3::ZERO, Vec3::splat(1023.0));
        spread(q.x as u32) | spread(q.y as u32) << 1 | spread(q.z as u32) << 2
    }
}

/// Spreads the low 10 bits of `v` to every third bit.
fn spread(v: u32) -> u32 {
    let mut x = v & 0x3FF;
    x = (x | x << 16) & 0x0300_00FF;
    x = (x | x << 8) & 0x0300_F00F;
    x = (x | x << 4) & 0x030C_30C3;
    (x | x << 2) & 0x0924_9249
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_interleaves() {
        assert_eq!(spread(0b11), 0b1001);
        assert_eq!(spread(0x3FF), 0x0924_9249);
    }
}
