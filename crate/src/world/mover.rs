//! What moves things through one substep. The moving bodies go first, each by the uniform
//! fields, its thrust and the paper's hit test of its samples against every other object
//! (section 3: the hit leaves' average direction, with the magnitude of the deepest); then the
//! particles, each by the fields at its position. With the guard on, both are checked exactly
//! after the fields moved them (`guard`).

use super::guard::{self, Motion};
use super::particles::{WORD, mark_unempty};
use super::{Body, FieldObject, Particles, World, integrate};
use crate::field::FieldSet;
use crate::geometry::{Heightfield, Pose, Triangle};
use crate::tree::{Descent, KnownLeaf, Located};
use glam::Vec3;

impl World {
    /// Moves the moving bodies one substep: each one's acceleration is the uniform fields at
    /// its position plus the paper's hit test of its samples against every other object's
    /// octree, all from the poses at the start of the substep. Then each takes its new pose,
    /// checked by the guard: one that would touch the terrain or another object stops at the
    /// last free pose, and with `correct` loses its velocity into the contact.
    pub(super) fn step_bodies(&mut self, h: f32, damping: f32, correct: bool) {
        let scratch = &mut self.scratch;
        let (bodies, objects) = (&mut self.bodies, &mut self.objects);
        let samples_in_world = &mut scratch.samples_in_world;
        accelerations(
            bodies,
            objects,
            &self.fields,
            samples_in_world,
            &mut scratch.accelerations,
        );
        for (i, body) in bodies.iter_mut().enumerate() {
            if !body.moving {
                continue;
            }
            let start = body.pose();
            let a = scratch.accelerations[i];
            integrate::advance(&mut body.position, &mut body.velocity, a, h, damping);
            body.orient(a, h);
            let own = i + 1;
            // With the guard off nothing is held back, and the stats' `intersections` say
            // what touches.
            if correct {
                let contacts = &mut scratch.contacts;
                self.seen.contacts +=
                    held_back(body, start, own, &self.terrain, objects, contacts) as u32;
            }
            objects[own].set_pose(body.pose());
        }
    }
}

/// Each moving body's acceleration into `out`, from the poses at the start of the substep.
fn accelerations(
    bodies: &[Body],
    objects: &[FieldObject],
    fields: &FieldSet,
    samples_in_world: &mut Vec<Vec3>,
    out: &mut [Vec3],
) {
    for (i, body) in bodies.iter().enumerate() {
        if !body.moving {
            continue;
        }
        body.samples_in_world(samples_in_world);
        let mut a = fields.acceleration_at(body.position) + body.thrust();
        for (j, object) in objects.iter().enumerate() {
            if j != i + 1 {
                a += object.hit_test(samples_in_world.iter().copied()).force();
            }
        }
        out[i] = a;
    }
}

/// A body's triangles in world space, and in another object's frame: the guard's scratch for
/// a body's contacts.
#[derive(Clone, Debug, Default)]
pub(super) struct ContactScratch {
    triangles_in_world: Vec<Triangle>,
    triangles_in_local: Vec<Triangle>,
}

/// The guard's check of `body`'s move from `start` to its pose now (`own` its field object):
/// on a contact the turn gives way, then the move is shortened (`guard::body_substep`). Whether
/// the new pose touched.
fn held_back(
    body: &mut Body,
    start: Pose,
    own: usize,
    terrain: &Heightfield,
    objects: &[FieldObject],
    scratch: &mut ContactScratch,
) -> bool {
    let end = body.pose();
    let mut contact = |pose: Pose| {
        body.triangles_in_world(pose, &mut scratch.triangles_in_world);
        let in_local = &mut scratch.triangles_in_local;
        guard::body_contact(terrain, objects, own, &scratch.triangles_in_world, in_local)
    };
    if contact(end).is_none() {
        return false;
    }
    let scale = objects[0].tree().volume().size;
    let scale = scale.max(end.translation.abs().max_element());
    if let Some((pose, normal)) = guard::body_substep(start, end, scale, contact) {
        body.position = pose.translation;
        body.orientation = pose.rotation;
        if let Some(normal) = normal {
            guard::remove_approach(&mut body.velocity, normal, Vec3::ZERO);
        }
    }
    true
}

/// What moves the particles through one substep.
pub(super) struct Mover<'a> {
    /// The terrain's heights, for the guard's test of the terrain (`Clearance::clear_above`).
    pub ground: &'a Heightfield,
    pub objects: &'a [FieldObject],
    pub fields: &'a FieldSet,
    pub motions: &'a [Motion],
    pub h: f32,
    pub damping: f32,
}

/// Particles per chunk of a substep's pass. With `threads` each chunk is taken by one thread
/// (`share_out`), its field pass and then the guard's exact checks of its particles; what a
/// step does does not depend on the number of threads, since each particle's move reads only
/// the objects, and nothing but integer counts is summed across particles.
const CHUNK: usize = 4096;
const _: () = assert!(
    CHUNK.is_multiple_of(WORD),
    "a chunk is whole words of `Particles::unempty`"
);

/// A chunk's own scratch for the guard: where its particles started (in a scene with objects
/// beside the terrain), where each started in every object but the terrain (`others` a
/// particle, one after another), its particles that need a closer look, each with where it
/// started (by number in the chunk), where one of those started in every object, and the
/// crossings the guard stopped.
#[derive(Clone, Debug, Default)]
pub(super) struct Chunk {
    starts: Vec<Vec3>,
    located: Vec<Located>,
    moved: Vec<u32>,
    under_way: Vec<Descent>,
    pending: Vec<(u32, Vec3)>,
    here: Vec<Located>,
    crossings: u32,
}

/// `f(j)` for each bit `j` set in `bits`, lowest first.
#[inline(always)]
fn each_bit(mut bits: u64, mut f: impl FnMut(usize)) {
    while bits != 0 {
        f(bits.trailing_zeros() as usize);
        bits &= bits - 1;
    }
}

impl Mover<'_> {
    /// `run` with the guard on or off: the crossings it stopped, none with it off (which
    /// checks nothing).
    pub(super) fn run_with(
        &self,
        guard: bool,
        particles: &mut Particles,
        chunks: &mut Vec<Chunk>,
    ) -> u32 {
        if guard {
            self.run::<true>(particles, chunks)
        } else {
            self.run::<false>(particles, chunks);
            0
        }
    }

    /// Moves every particle by the fields; with `GUARD`, then checks and corrects it
    /// (`guard::particle`). Returns the crossings the guard stopped. Separate instances for
    /// the guard on and off, and for scenes with and without objects beside the terrain, so
    /// that the paper's field alone pays nothing for the guard and the common scene nothing for
    /// objects it does not have.
    fn run<const GUARD: bool>(&self, particles: &mut Particles, chunks: &mut Vec<Chunk>) -> u32 {
        chunks.resize_with(particles.len().div_ceil(CHUNK), Chunk::default);
        particles.know_leaves(self.objects[0].tree());
        if self.objects.len() == 1 {
            self.field_pass::<GUARD, false>(particles, chunks);
        } else {
            self.field_pass::<GUARD, true>(particles, chunks);
        }
        chunks.iter().map(|c| c.crossings).sum()
    }

    /// Every chunk of particles, on every core with `threads` (`share_out`).
    fn field_pass<const GUARD: bool, const OBJECTS: bool>(
        &self,
        particles: &mut Particles,
        chunks: &mut [Chunk],
    ) {
        let Particles {
            positions,
            velocities,
            leaves,
            unempty,
            ..
        } = particles;
        debug_assert_eq!(
            unempty.len(),
            leaves.len().div_ceil(WORD),
            "a bit a kept leaf"
        );
        #[cfg(feature = "threads")]
        {
            use super::share_out::{Chunks, each_chunk};
            let count = chunks.len();
            let (positions, velocities) = (
                Chunks::new(positions, CHUNK),
                Chunks::new(velocities, CHUNK),
            );
            let (leaves, chunks) = (Chunks::new(leaves, CHUNK), Chunks::new(chunks, 1));
            let unempty = Chunks::new(unempty, CHUNK / WORD);
            each_chunk(count, |i| {
                // SAFETY: `each_chunk` gives each chunk's number once.
                let (p, v, l, u, c) = unsafe {
                    (
                        positions.get(i),
                        velocities.get(i),
                        leaves.get(i),
                        unempty.get(i),
                        chunks.get(i),
                    )
                };
                self.move_chunk::<GUARD, OBJECTS>(p, v, l, u, &mut c[0]);
            });
        }
        #[cfg(not(feature = "threads"))]
        for ((((p, v), l), u), c) in positions
            .chunks_mut(CHUNK)
            .zip(velocities.chunks_mut(CHUNK))
            .zip(leaves.chunks_mut(CHUNK))
            .zip(unempty.chunks_mut(CHUNK / WORD))
            .zip(chunks)
        {
            self.move_chunk::<GUARD, OBJECTS>(p, v, l, u, c);
        }
    }

    /// One chunk's substep: the field's pass, then with `GUARD` the guard's tests.
    #[inline(always)]
    fn move_chunk<const GUARD: bool, const OBJECTS: bool>(
        &self,
        positions: &mut [Vec3],
        velocities: &mut [Vec3],
        leaves: &mut [KnownLeaf<Vec3>],
        unempty: &mut [u64],
        chunk: &mut Chunk,
    ) {
        self.chunk_pass::<GUARD, OBJECTS>(positions, velocities, leaves, unempty, chunk);
        if GUARD {
            self.settle::<OBJECTS>(positions, chunk);
            self.exact_checks(positions, velocities, leaves, unempty, chunk);
        }
    }

    /// The field's pass over one chunk: each one's acceleration and its move, and its leaf of
    /// the terrain's tree kept for the next (`LeafKeeper`: the force at the start is the one
    /// kept, which the last step found where the particle is now; a particle the leaf no longer
    /// holds has its new one found after the loop, side by side with the others, by
    /// `LeafKeeper::find_all`). With `GUARD`, in a scene with objects, where each started in
    /// each object but the terrain, for `settle`; in a scene of the terrain alone, the
    /// terrain's first quick test right here: a particle that stayed in one empty leaf cannot
    /// have crossed it (over 90 % of the benchmark's); the rest go into `pending`, for `settle`.
    /// The next test (`Clearance::clear_above`) waits for `settle`, over those few: in the loop,
    /// its table and constants took registers the loop needs.
    ///
    /// The loop over the particles has no branch on what it finds (stop 29). It goes a word
    /// (`WORD`, 64) of particles at a time, noting in a bit of `left` each that its leaf no
    /// longer holds, and lists them after the word's loop; the guard's are those and the ones
    /// whose leaf at the start was not empty, whose bits `Particles::unempty` keeps. With a
    /// branch on the leaf's compare, which comes late in a particle's work, each of the few
    /// particles that took the other way (about 3 % left their leaf, 4 % were the guard's)
    /// threw away the work begun on the next ones: on the benchmark's running world, natively
    /// in turns, the step took 0.31-0.33 ms with the guard on (0.28-0.29 off) and takes
    /// 0.29 (0.26-0.27), of which the kept leaf's compare reading its cell's corner and side in
    /// one load (`KnownLeaf`) gave 0.015; in WebAssembly, side by side, 0.38 (0.34) and 0.33
    /// (0.29). The same bits.
    #[inline(always)]
    fn chunk_pass<const GUARD: bool, const OBJECTS: bool>(
        &self,
        positions: &mut [Vec3],
        velocities: &mut [Vec3],
        leaves: &mut [KnownLeaf<Vec3>],
        unempty: &mut [u64],
        chunk: &mut Chunk,
    ) {
        // The terrain (always first, never moved) gets the lookup of most scenes to itself,
        // outside the loop over the other objects.
        let (terrain, others) = self.objects.split_first().expect("a world has its terrain");
        let terrain = terrain.tree().leaf_keeper();
        if GUARD && OBJECTS {
            chunk.located.clear();
            chunk
                .located
                .resize(positions.len() * others.len(), Located::OUTSIDE);
            chunk.starts.resize(positions.len(), Vec3::ZERO);
        }
        let (moved, pending) = (&mut chunk.moved, &mut chunk.pending);
        moved.clear();
        pending.clear();
        let (fields, h, damping) = (self.fields.by_value(), self.h, self.damping);
        let mut starts = [Vec3::ZERO; WORD];
        let words = positions
            .chunks_mut(WORD)
            .zip(velocities.chunks_mut(WORD))
            .zip(leaves.chunks(WORD));
        for (w, ((positions, velocities), leaves)) in words.enumerate() {
            let base = w * WORD;
            let mut left = 0u64;
            let particles = positions.iter_mut().zip(velocities).zip(leaves);
            for (j, ((p, v), known)) in particles.enumerate() {
                let (i, from) = (base + j, *p);
                if GUARD && OBJECTS {
                    // SAFETY: `starts` was given an entry for each of the chunk's `n` particles.
                    unsafe { *chunk.starts.get_unchecked_mut(i) = from };
                }
                if GUARD && !OBJECTS {
                    starts[j] = from;
                }
                // Outside the volume the kept force is +0: added, it leaves the fields' sum as it
                // was, since a sum of accelerations from +0 is never -0 (`FieldSet`).
                let mut a = fields.acceleration_at(from) + known.force();
                if OBJECTS {
                    for (k, object) in others.iter().enumerate() {
                        if GUARD {
                            let (force, leaf) = object.located_force(from);
                            a += force;
                            chunk.located[i * others.len() + k] = leaf;
                        } else {
                            a += object.force_at(from);
                        }
                    }
                }
                let to = integrate::advance_particle(p, v, a, h, damping);
                let held = terrain.holds_lanes(known, to);
                // Shifted in from the top, so that no shift waits for `j`.
                left = left >> 1 | (!held as u64) << 63;
            }
            // Particle `j`'s bit at bit `j`.
            left >>= (WORD - positions.len()) as u32;
            each_bit(left, |j| moved.push((base + j) as u32));
            if GUARD && !OBJECTS {
                // The terrain's first quick test: one that stayed in one empty leaf is clear.
                let unclear = left | unempty[w];
                each_bit(unclear, |j| pending.push(((base + j) as u32, starts[j])));
            }
        }
        terrain.find_all(&chunk.moved, positions, leaves, &mut chunk.under_way);
        for &i in &chunk.moved {
            mark_unempty(unempty, i as usize, &leaves[i as usize]);
        }
    }

    /// The guard's quick tests, after the field's pass: over the terrain, whether a particle's
    /// segment kept above the highest vertex around (`Clearance::clear_above`; in a scene with
    /// objects for every particle, else for those the pass left in `pending`), and past every
    /// other object (`guard::settled`); then, for those left, whether its box misses the
    /// terrain's pieces. The others stay in the chunk's
    /// `pending`, for the exact check (`exact_checks`). With objects, a loop of its own after the
    /// field's, so that the field's loop stays short.
    fn settle<const OBJECTS: bool>(&self, positions: &[Vec3], chunk: &mut Chunk) {
        let (terrain, others) = self.objects.split_first().expect("a world has its terrain");
        let (terrain, others_moved) = (terrain.tree(), &self.motions[1..]);
        let ground = self.ground.clearance();
        let located = |i: usize| &chunk.located[i * others.len()..(i + 1) * others.len()];
        let past_others = |i: usize, from: Vec3, to: Vec3| {
            !OBJECTS || guard::settled(others, others_moved, located(i), from, to)
        };
        let mut pending = std::mem::take(&mut chunk.pending);
        if OBJECTS {
            for (i, (&from, &to)) in chunk.starts.iter().zip(positions).enumerate() {
                if !(ground.clear_above(from, to) && past_others(i, from, to)) {
                    pending.push((i as u32, from));
                }
            }
        }
        pending.retain(|&(i, from)| {
            let (i, to) = (i as usize, positions[i as usize]);
            // With objects, what is here already failed `clear_above` or another object's test.
            let above = !OBJECTS && ground.clear_above(from, to);
            !(above || guard::misses_ground(terrain, from, to) && past_others(i, from, to))
        });
        chunk.pending = pending;
    }

    /// The guard's exact check and correction (`guard::particle`) of the chunk's particles that
    /// `settle` left; counts what it stopped into `chunk.crossings`. A particle it moved has its
    /// leaf of the terrain found again.
    fn exact_checks(
        &self,
        positions: &mut [Vec3],
        velocities: &mut [Vec3],
        leaves: &mut [KnownLeaf<Vec3>],
        unempty: &mut [u64],
        chunk: &mut Chunk,
    ) {
        chunk.crossings = 0;
        let (ground, objects, motions) = (self.ground, self.objects, self.motions);
        for &(i, from) in &chunk.pending {
            chunk.here.clear();
            chunk
                .here
                .extend(objects[1..].iter().map(|object| object.located(from)));
            let (p, v) = (&mut positions[i as usize], &mut velocities[i as usize]);
            let entered = guard::particle(ground, objects, motions, &chunk.here, from, p, v);
            if entered {
                let i = i as usize;
                leaves[i] = objects[0].tree().known_leaf(*p);
                mark_unempty(unempty, i, &leaves[i]);
            }
            chunk.crossings += entered as u32;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::WORD;
    use crate::{FieldKind, Scene, World};

    /// Whether every particle's kept leaf (`Particles::leaves`) is the leaf that `leaf_at`
    /// finds at its position: inside the volume or not, the same force to the bit, the same
    /// surface flag.
    fn leaves_hold(world: &World) -> Result<(), String> {
        let (tree, particles) = (world.terrain_tree(), world.particles());
        assert_eq!(particles.leaves.len(), particles.len());
        for (i, (p, known)) in particles
            .positions()
            .iter()
            .zip(&particles.leaves)
            .enumerate()
        {
            let leaf = tree.leaf_at(*p);
            let same = match leaf {
                Some(leaf) => {
                    known.is_inside()
                        && known.force().to_array().map(f32::to_bits)
                            == leaf.force().to_array().map(f32::to_bits)
                        && known.surface() == leaf.surface
                }
                None => !known.is_inside(),
            };
            if !same {
                return Err(format!(
                    "particle {i} at {p}: kept {known:?}, found {leaf:?}"
                ));
            }
            // Its bit: set unless the leaf is inside, holds no pieces, and no side of the
            // pieces' bounds (but the top and the bottom) cuts through it below their top.
            let bit = particles.unempty[i / WORD] >> (i % WORD) & 1 == 1;
            let at_side = leaf.is_some_and(|leaf| {
                let volume = tree.volume();
                let side = volume.size / (1u32 << (leaf.depth - 1)) as f32;
                let c = ((*p - volume.min) / side).floor().as_uvec3();
                let cell = tree.cell_bounds(crate::tree::Cell {
                    depth: leaf.depth,
                    coords: c.to_array(),
                });
                let pieces = tree.piece_bounds();
                cell.min.y < pieces.max.y
                    && [0, 2].into_iter().any(|a| {
                        [pieces.min[a], pieces.max[a]]
                            .into_iter()
                            .any(|at| cell.min[a] < at && at < cell.max[a])
                    })
            });
            let unempty = leaf.is_none_or(|leaf| leaf.surface) || at_side;
            if bit != unempty {
                return Err(format!("particle {i} at {p}: bit {bit} for {leaf:?}"));
            }
        }
        Ok(())
    }

    #[test]
    fn every_particles_kept_leaf_is_the_leaf_at_where_it_is() {
        // The cloud blown at -32 over terrain 20, where the guard stops hundreds of crossings
        // (so it moves particles the field moved), for 40 steps (two re-sorts along the Morton
        // curve); then the tree's parameters change (the terrain's tree is built again, the
        // particles are kept), and it goes on to step 400; then a copy steps on. Checked after
        // every step; and after a step that sends them all into the ground.
        let mut scene = Scene::default();
        scene.terrain.seed = 20;
        for f in &mut scene.fields {
            if f.kind == FieldKind::Wind {
                f.acceleration.x = -32.0;
            }
        }
        let mut world = World::from_scene(&scene).expect("builds");
        let mut changed = 0;
        for step in 0..400 {
            if step == 40 {
                let before = world.terrain_tree().id();
                scene.tree.max_per_leaf += 2;
                world.update(&scene, &mut |_| {}).expect("updates");
                assert_ne!(world.terrain_tree().id(), before, "a new tree");
            }
            let before: Vec<_> = world.particles().leaves.clone();
            world.step();
            changed += before
                .iter()
                .zip(&world.particles().leaves)
                .filter(|(a, b)| a != b)
                .count();
            leaves_hold(&world).unwrap_or_else(|e| panic!("after step {step}: {e}"));
        }
        assert!(
            world.stats().crossings_prevented_total > 0,
            "the guard moved some"
        );
        assert!(changed > 1000, "particles changed leaves {changed} times");
        let mut copy = world.clone();
        copy.step();
        leaves_hold(&copy).unwrap();
        // The cloud fired into the ground at 500 units/s: the guard puts each particle back far
        // from where the field's pass left it (and found its leaf), above the surface.
        let mut fired = World::from_scene(&Scene::default()).expect("builds");
        fired.step();
        fired
            .particles
            .velocities
            .fill(glam::Vec3::new(0.0, -500.0, 0.0));
        fired.step();
        let stopped = fired.stats().crossings_prevented;
        assert!(stopped > 1000, "{stopped} stopped");
        leaves_hold(&fired).unwrap();
    }
}
