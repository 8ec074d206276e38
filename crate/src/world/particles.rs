use crate::geometry::Aabb;
use crate::geometry::Heightfield;
use crate::radix::{Morton, sort_by_code};
use crate::rng::Rng;
use crate::scene::{Emitter, EmitterShape};
use crate::tree::{KnownLeaf, Octree};
use glam::Vec3;

/// Particles as structure-of-arrays: one flat buffer per attribute, so positions can be handed
/// to the GPU (and to JavaScript) as they lie in memory, `x y z x y z ...`.
#[derive(Clone, Debug, Default)]
pub struct Particles {
    pub(crate) positions: Vec<Vec3>,
    pub(crate) velocities: Vec<Vec3>,
    /// Each particle's leaf of the terrain's tree (the one whose id is `leaves_of`, 0 for
    /// none), kept by the step from one to the next (`LeafKeeper`); found anew for
    /// another tree (`know_leaves`), and for a particle that the guard moved.
    pub(crate) leaves: Vec<KnownLeaf<Vec3>>,
    /// Bit `j` of word `w` is set when the kept leaf of particle `WORD * w + j` is not an
    /// empty one inside the volume (`KnownLeaf::empty`), where the guard must look at the
    /// particle's move whether it left the leaf or not (`Mover::chunk_pass`). Kept with
    /// `leaves`, so that the step's loop over the particles need not test each one's leaf.
    pub(crate) unempty: Vec<u64>,
    leaves_of: u64,
    /// Reused by `sort_along_morton` so that stepping never allocates.
    keys: Vec<u64>,
    spare_keys: Vec<u64>,
    spare: Vec<Vec3>,
    spare_leaves: Vec<KnownLeaf<Vec3>>,
}

impl Particles {
    /// Every emitter's particles, in emitter order; `Err(i)` when emitter `i`'s ball is so far
    /// underground that a hundred tries per particle do not fill it.
    pub fn emit_all(emitters: &[Emitter], terrain: &Heightfield) -> Result<Self, usize> {
        let mut all = Self::default();
        for (i, e) in emitters.iter().enumerate() {
            let one = Self::emit(e, terrain).ok_or(i)?;
            all.positions.extend(one.positions);
        }
        let n = all.positions.len();
        all.velocities = vec![Vec3::ZERO; n];
        all.keys = Vec::with_capacity(n);
        all.spare = Vec::with_capacity(n);
        Ok(all)
    }

    /// Places the emitter's particles, at rest; the same seed gives the same particles. `None`
    /// when a ball is so far underground that a hundred tries per particle do not fill it.
    pub fn emit(emitter: &Emitter, terrain: &Heightfield) -> Option<Self> {
        let mut rng = Rng::new(emitter.seed as u64);
        let n = emitter.count as usize;
        let mut positions = Vec::with_capacity(n);
        match emitter.shape {
            EmitterShape::Ball { center, radius } => {
                let above_ground = |p: Vec3| terrain.height_at(p.x, p.z).is_none_or(|h| p.y > h);
                let mut tries = 100 * n as u64 + 1000;
                while positions.len() < n {
                    tries = tries.checked_sub(1)?;
                    let p = Vec3::new(
                        rng.range(-1.0, 1.0),
                        rng.range(-1.0, 1.0),
                        rng.range(-1.0, 1.0),
                    );
                    let p_in_world = center + p * radius;
                    if p.length_squared() <= 1.0 && above_ground(p_in_world) {
                        positions.push(p_in_world);
                    }
                }
            }
            EmitterShape::Blanket { thickness } => {
                let (origin, size) = terrain.extent();
                for _ in 0..n {
                    let x = origin.x + rng.range(0.0, size);
                    let z = origin.y + rng.range(0.0, size);
                    let h = terrain.height_at(x, z).unwrap_or(0.0);
                    positions.push(Vec3::new(x, h + thickness * (1.0 - rng.next_f32()), z));
                }
            }
        }
        Some(Self {
            velocities: vec![Vec3::ZERO; n],
            keys: Vec::with_capacity(n),
            spare: Vec::with_capacity(n),
            positions,
            ..Self::default()
        })
    }

    /// One particle at rest at `point`: the probe of the inspector.
    pub(crate) fn at(point: Vec3) -> Self {
        Self {
            positions: vec![point],
            velocities: vec![Vec3::ZERO],
            ..Self::default()
        }
    }

    pub fn len(&self) -> usize {
        self.positions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    pub fn velocities(&self) -> &[Vec3] {
        &self.velocities
    }

    /// Makes `leaves` each particle's leaf of `tree`, unless they already are.
    pub(crate) fn know_leaves(&mut self, tree: &Octree) {
        if self.leaves_of == tree.id() && self.leaves.len() == self.positions.len() {
            return;
        }
        self.leaves.clear();
        self.leaves
            .extend(self.positions.iter().map(|p| tree.known_leaf(*p)));
        self.leaves_of = tree.id();
        self.mark_all_unempty();
    }

    /// Makes `unempty` the bits of `leaves`.
    fn mark_all_unempty(&mut self) {
        self.unempty.clear();
        self.unempty.extend(self.leaves.chunks(WORD).map(|word| {
            let bits = word.iter().enumerate();
            bits.fold(0, |bits, (j, known)| bits | (!known.empty() as u64) << j)
        }));
    }

    /// The positions, to be moved by something that does not keep `leaves`: they are found
    /// anew at the next step.
    pub(crate) fn positions_to_move(&mut self) -> (&mut [Vec3], &mut [Vec3]) {
        self.leaves_of = 0;
        (&mut self.positions, &mut self.velocities)
    }

    /// Reorders the particles along a Morton (Z-order) curve over `bounds`, so that particles
    /// that are near in space are near in memory and the tree lookups of one step walk the same
    /// few nodes in turn. Deterministic: ties keep their current order.
    pub fn sort_along_morton(&mut self, bounds: &Aabb<Vec3>) {
        let morton = Morton::over(bounds);
        self.keys.clear();
        self.keys.extend(
            self.positions
                .iter()
                .enumerate()
                .map(|(i, p)| u64::from(morton.code(*p)) << 32 | i as u64),
        );
        sort_by_code(&mut self.keys, &mut self.spare_keys);
        for buffer in [&mut self.positions, &mut self.velocities] {
            permute(buffer, &self.keys, &mut self.spare);
        }
        if self.leaves.len() == self.positions.len() {
            permute(&mut self.leaves, &self.keys, &mut self.spare_leaves);
            self.mark_all_unempty();
        }
    }
}

/// Particles a word of `Particles::unempty`.
pub(crate) const WORD: usize = 64;

/// Sets particle `i`'s bit in `unempty` (a chunk's words, `i` its number in the chunk) for
/// its kept leaf `known`.
#[inline]
pub(crate) fn mark_unempty(unempty: &mut [u64], i: usize, known: &KnownLeaf<Vec3>) {
    let (word, bit) = (&mut unempty[i / WORD], 1 << (i % WORD));
    *word = if known.empty() {
        *word & !bit
    } else {
        *word | bit
    };
}

/// `buffer` in the order of the particle numbers in the low bits of `keys`, by way of `spare`.
fn permute<T: Copy>(buffer: &mut Vec<T>, keys: &[u64], spare: &mut Vec<T>) {
    spare.clear();
    spare.extend(keys.iter().map(|k| buffer[(*k & 0xFFFF_FFFF) as usize]));
    std::mem::swap(buffer, spare);
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec2;

    /// A flat ground at y = 0 over [-10, 10]^2.
    fn flat() -> Heightfield {
        Heightfield::from_fn(Vec2::splat(-10.0), 20.0, 3, |_, _| 0.0)
    }

    fn ball(center: Vec3, radius: f32, seed: u32) -> Emitter {
        Emitter {
            count: 500,
            seed,
            shape: EmitterShape::Ball { center, radius },
        }
    }

    #[test]
    fn a_ball_is_seeded_and_above_the_ground() {
        let e = ball(Vec3::new(1.0, 2.0, 3.0), 2.0, 9);
        let a = Particles::emit(&e, &flat()).unwrap();
        assert_eq!(a.len(), 500);
        assert_eq!(
            a.positions(),
            Particles::emit(&e, &flat()).unwrap().positions()
        );
        assert!(
            a.positions()
                .iter()
                .all(|p| p.distance(Vec3::new(1.0, 2.0, 3.0)) <= 2.0 + 1e-5)
        );
        let other = Particles::emit(&ball(Vec3::new(1.0, 2.0, 3.0), 2.0, 10), &flat()).unwrap();
        assert_ne!(a.positions(), other.positions());
        // Centred on the ground: only its upper half is used.
        let half = Particles::emit(&ball(Vec3::ZERO, 2.0, 9), &flat()).unwrap();
        assert!(half.positions().iter().all(|p| p.y > 0.0));
        // Entirely underground (and over the grid): refused.
        assert!(Particles::emit(&ball(Vec3::new(0.0, -3.0, 0.0), 2.0, 9), &flat()).is_none());
    }

    #[test]
    fn a_blanket_covers_the_terrain_within_its_thickness() {
        let e = Emitter {
            count: 2000,
            seed: 1,
            shape: EmitterShape::Blanket { thickness: 6.0 },
        };
        let p = Particles::emit(&e, &flat()).unwrap();
        assert!(p.positions().iter().all(|p| p.y > 0.0 && p.y <= 6.0));
        assert!(
            p.positions()
                .iter()
                .all(|p| p.x.abs() <= 10.0 && p.z.abs() <= 10.0)
        );
        // Every quarter of the terrain gets about a quarter of the particles.
        let north_east = p
            .positions()
            .iter()
            .filter(|p| p.x > 0.0 && p.z > 0.0)
            .count();
        assert!((400..600).contains(&north_east), "{north_east}");
    }

    #[test]
    fn sorting_by_code_orders_the_keys_as_a_sort_of_them_does() {
        // Codes of 30 bits, many repeated (the cloud's particles share cells), a few at the
        // extremes, with the particles' numbers in the low bits, made in number order; checked
        // against the standard library's sort.
        let mut rng = crate::rng::Rng::new(5);
        let mut keys: Vec<u64> = (0..20_000u64)
            .map(|i| {
                let code = match i % 4 {
                    0 => 0,
                    1 => (1 << 30) - 1,
                    _ => (rng.range(0.0, 1.0) * (1u32 << 30) as f32) as u64 & ((1 << 30) - 1),
                };
                let code = if i % 3 == 0 { code & !0xFFFF } else { code };
                code << 32 | i
            })
            .collect();
        let mut expected = keys.clone();
        expected.sort();
        sort_by_code(&mut keys, &mut Vec::new());
        assert_eq!(keys, expected);
    }

    #[test]
    fn morton_sort_keeps_the_same_particles_in_curve_order() {
        let e = Emitter {
            count: 64,
            seed: 3,
            shape: EmitterShape::Ball {
                center: Vec3::new(0.0, 5.0, 0.0),
                radius: 1.0,
            },
        };
        let mut p = Particles::emit(&e, &flat()).unwrap();
        p.velocities = p.positions.iter().map(|x| *x * 2.0).collect();
        let bounds = Aabb::new(Vec3::new(-1.0, 4.0, -1.0), Vec3::new(1.0, 6.0, 1.0));
        let mut before: Vec<[f32; 3]> = p.positions().iter().map(|v| v.to_array()).collect();
        p.sort_along_morton(&bounds);
        let mut after: Vec<[f32; 3]> = p.positions().iter().map(|v| v.to_array()).collect();
        // Velocities moved with their particles.
        assert!(
            p.positions
                .iter()
                .zip(&p.velocities)
                .all(|(x, v)| *v == *x * 2.0)
        );
        // Along a Z-order curve each octant of the bounds is one run: seven changes at most.
        let octant = |v: &Vec3| (v.x > 0.0, v.y > 5.0, v.z > 0.0);
        let changes = p
            .positions
            .windows(2)
            .filter(|w| octant(&w[0]) != octant(&w[1]));
        assert!(changes.count() <= 7);
        before.sort_by(|a, b| a.partial_cmp(b).unwrap());
        after.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert_eq!(before, after);
    }
}
