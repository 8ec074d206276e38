//! The world: field objects, uniform fields and particles, advanced by a fixed-step integrator.
//!
//! Each step every particle is located in every field object's octree; its acceleration is the
//! sum of the uniform fields at its position and the repulsion of each object (paper section 3:
//! objects "move according to the combined forces of all vector fields present at their current
//! location"), integrated as `integrate` says.
//!
//! Here the world and its step; `build` makes a world from a scene and moves it to another,
//! `mover` moves the bodies and the particles through a substep, `guard` corrects what the
//! fields let through, and `stats` and `metrics` measure the result exactly.

mod body;
mod build;
mod guard;
mod inspect;
mod integrate;
mod library;
mod metrics;
mod mover;
mod object;
mod particles;
#[cfg(feature = "threads")]
mod share_out;
mod stats;

pub use body::{Body, BodyError};
pub use build::Rebuilt;
pub use inspect::{
    BodyInspection, CellView, FieldHere, HitHere, Inspection, MAX_SHOWN_TRIANGLES, PATH_SECONDS,
    Placement, TreeHere, TreeMemory,
};
pub use integrate::trace;
pub use library::MeshLibrary;
pub use metrics::Clearance;
pub use object::FieldObject;
pub use particles::Particles;
pub use stats::{STATS_WORK, Stats, Work};

use crate::field::FieldSet;
use crate::geometry::{Aabb, GeometryError, Heightfield, Mesh, Pose};
use crate::scene::{Scene, SceneError};
use crate::tree::{Octree, TreeError};
use glam::Vec3;
use guard::{Motion, Seen};
use mover::{Chunk, ContactScratch, Mover};
use std::sync::Arc;
use thiserror::Error;

/// Particles are re-sorted along a Morton curve this often (in steps), which keeps the tree
/// lookups of a step close together in memory as the cloud moves.
pub(crate) const MORTON_EVERY: u64 = 16;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum WorldError {
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error("terrain: {0}")]
    Geometry(#[from] GeometryError),
    #[error("terrain field: {0}")]
    Tree(#[from] TreeError),
    #[error("emitter {0}'s ball is (almost) all underground: move it up")]
    EmitterBuried(usize),
    #[error(transparent)]
    Body(#[from] BodyError),
}

#[derive(Clone)]
pub struct World {
    scene: Scene,
    terrain: Heightfield,
    terrain_mesh: Arc<Mesh>,
    /// Every object with a field; the first is the terrain, then one per body.
    objects: Vec<FieldObject>,
    /// The scene's objects that could be built, in order; body `i` has field object `i + 1`.
    bodies: Vec<Body>,
    /// Objects of the scene left out because their imported mesh is not in the library.
    left_out: Vec<String>,
    /// Shared, so that rebuilding a world (a reset, a new terrain) keeps the imported meshes
    /// without copying them.
    library: Arc<MeshLibrary>,
    fields: FieldSet,
    particles: Particles,
    steps: u64,
    /// What the guard saw in the last step, and in all since the particles were emitted.
    seen: Seen,
    seen_total: [u64; 2],
    /// Reused by `step` so that stepping never allocates.
    scratch: Scratch,
}

#[derive(Clone, Debug, Default)]
struct Scratch {
    /// A body's hit-test samples, carried into the world for the other objects' hit tests.
    samples_in_world: Vec<Vec3>,
    /// Per body: its acceleration, from the poses at the start of the substep.
    accelerations: Vec<Vec3>,
    /// Per field object: its motion over the substep.
    motions: Vec<Motion>,
    /// One per `mover::CHUNK` of particles: the substep's pass over it (a task of its own with
    /// `threads`).
    chunks: Vec<Chunk>,
    contacts: ContactScratch,
}

/// What `World::step_watched` calls after each substep.
pub type Watch<'a> = &'a mut dyn FnMut(&World, &Substep);

/// One substep as `World::step_watched` shows it: where the particles and the field objects
/// were before it (the world is after it).
pub struct Substep<'a> {
    pub positions_before: &'a [Vec3],
    pub poses_before: &'a [Pose],
}

impl World {
    /// Holds an imported mesh under `name`, for objects that name it (`MeshSource::Imported`).
    pub fn add_mesh(&mut self, name: impl Into<String>, mesh: Mesh) {
        Arc::make_mut(&mut self.library).insert(name, mesh);
    }

    pub fn library(&self) -> &Arc<MeshLibrary> {
        &self.library
    }

    /// Takes its imported meshes from `library` from now on (the next `update` uses them).
    pub fn set_library(&mut self, library: Arc<MeshLibrary>) {
        self.library = library;
    }

    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }

    /// Names of the scene's objects left out because their mesh is not in the library.
    pub fn left_out(&self) -> &[String] {
        &self.left_out
    }

    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    pub fn terrain(&self) -> &Heightfield {
        &self.terrain
    }

    pub fn terrain_mesh(&self) -> &Mesh {
        &self.terrain_mesh
    }

    pub fn terrain_tree(&self) -> &Octree {
        self.objects[0].tree()
    }

    pub fn objects(&self) -> &[FieldObject] {
        &self.objects
    }

    pub fn particles(&self) -> &Particles {
        &self.particles
    }

    /// Advances one step of `scene.step.dt` seconds. Allocates nothing but, with `threads`, a
    /// substep's task for each other core (`share_out`).
    pub fn step(&mut self) {
        self.step_with(None);
    }

    /// What a step is measured against (crate/benches/step.rs): a step's substeps of the
    /// integrator and the uniform fields over `particles` (a copy of this world's), with no
    /// field object looked up and no guard.
    pub fn integrate_only(&self, particles: &mut Particles) {
        let settings = self.scene.step;
        let h = settings.dt / settings.substeps as f32;
        let damping = integrate::damping(settings.drag, h);
        let (positions, velocities) = particles.positions_to_move();
        let fields = self.fields.by_value();
        for _ in 0..settings.substeps {
            for (p, v) in positions.iter_mut().zip(velocities.iter_mut()) {
                let a = fields.acceleration_at(*p);
                integrate::advance_particle(p, v, a, h, damping);
            }
        }
    }

    /// As `step`, calling `watch` after every substep with the world as it is then and where
    /// things were before the substep: for checks that look at each substep's motion (the
    /// tests' crossing checker). Copies the positions each substep, so it is for tests.
    pub fn step_watched(&mut self, watch: Watch) {
        self.step_with(Some(watch));
    }

    fn step_with(&mut self, mut watch: Option<Watch>) {
        let settings = self.scene.step;
        let h = settings.dt / settings.substeps as f32;
        let damping = integrate::damping(settings.drag, h);
        self.seen = Seen::default();
        for _ in 0..settings.substeps {
            let before = watch.as_ref().map(|_| {
                let poses: Vec<Pose> = self.objects.iter().map(|o| o.pose()).collect();
                (self.particles.positions.clone(), poses)
            });
            self.substep(h, damping, settings.guard);
            if let (Some(watch), Some((positions, poses))) = (watch.as_mut(), before) {
                let substep = Substep {
                    positions_before: &positions,
                    poses_before: &poses,
                };
                watch(self, &substep);
            }
        }
        self.end_step();
    }

    /// One substep of `h` seconds: the bodies first (so that the particles are checked against
    /// where the objects are now), then the particles, each moved by the field and then, with
    /// `guard`, checked and corrected by the guard.
    fn substep(&mut self, h: f32, damping: f32, guard: bool) {
        let motions = &mut self.scratch.motions;
        motions.clear();
        motions.extend(self.objects.iter().map(Motion::at_rest));
        self.step_bodies(h, damping, guard);
        for (motion, body) in self.scratch.motions[1..].iter_mut().zip(&self.bodies) {
            motion.moved = body.moving;
            motion.velocity = body.velocity;
        }
        let mover = Mover {
            ground: &self.terrain,
            objects: &self.objects,
            fields: &self.fields,
            motions: &self.scratch.motions,
            h,
            damping,
        };
        self.seen.crossings += mover.run_with(guard, &mut self.particles, &mut self.scratch.chunks);
    }

    /// After the substeps: what the guard saw joins the totals the stats give since the
    /// particles were emitted, and now and then the cloud is re-sorted (`MORTON_EVERY`).
    fn end_step(&mut self) {
        let total = [self.seen.crossings, self.seen.contacts];
        for (t, n) in self.seen_total.iter_mut().zip(total) {
            *t += n as u64;
        }
        self.steps += 1;
        if self.steps.is_multiple_of(MORTON_EVERY) {
            let bounds: Aabb<Vec3> = self.objects[0].tree().volume().bounds();
            self.particles.sort_along_morton(&bounds);
        }
    }
}
