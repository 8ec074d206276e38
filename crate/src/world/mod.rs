//! The world: field objects, uniform fields and particles, advanced by a fixed-step integrator.
//!
//! Each step every particle is located in every field object's octree; its acceleration is the
//! sum of the uniform fields at its position and the repulsion of each object (paper section 3:
//! objects "move according to the combined forces of all vector fields present at their current
//! location"), integrated as `integrate` says.

mod body;
mod guard;
mod inspect;
mod integrate;
mod library;
mod metrics;
mod object;
mod particles;

use body::Budget;
pub use body::{Body, BodyError};
use guard::{Motion, Seen};
pub use inspect::{
    BodyInspection, CellView, FieldHere, HitHere, Inspection, MAX_SHOWN_TRIANGLES, PATH_SECONDS,
    Placement, TreeHere, TreeMemory,
};
pub use integrate::trace;
pub use library::MeshLibrary;
pub use metrics::Clearance;
pub use object::FieldObject;
pub use particles::Particles;

use crate::field::FieldSet;
use crate::geometry::{Aabb, GeometryError, Heightfield, Mesh, Pose, Triangle};
use crate::scene::{ObjectSpec, Scene, SceneError};
use crate::tree::{Located, Octree, TreeError};
use glam::Vec3;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use thiserror::Error;

/// Particles are re-sorted along a Morton curve this often (in steps), which keeps the tree
/// lookups of a step close together in memory as the cloud moves.
const MORTON_EVERY: u64 = 16;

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

/// What the stats panel shows, after the last step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct Stats {
    pub particles: u32,
    pub steps: u64,
    pub leaves: u32,
    pub tree_depth: u8,
    pub tree_bytes: u64,
    #[serde(flatten)]
    pub clearance: Clearance,
    /// Particles inside an object's closed mesh (counted in `penetrations` too).
    pub inside_objects: u32,
    /// Objects touching the terrain or each other now, by exact triangle tests.
    pub intersections: u32,
    /// Whether the exact checks behind `inside_objects` and `intersections` looked at
    /// everything; false when they ran out of their work budget (`STATS_WORK`), and those two
    /// count only what was looked at.
    pub checks_complete: bool,
    pub objects: u32,
    /// Whether the guard corrects what the field lets through (`StepSettings::guard`).
    pub guard: bool,
    /// Particle substeps of the last step that entered a surface and were stopped by the guard,
    /// and since the particles were emitted (0 with the guard off, which checks nothing: the
    /// penetrations say what the field alone lets through).
    pub crossings_prevented: u32,
    pub crossings_prevented_total: u64,
    /// Body substeps of the last step shortened because the new pose touched another object or
    /// the terrain, and since the scene started (0 with the guard off).
    pub contacts_prevented: u32,
    pub contacts_prevented_total: u64,
}

/// What `World::update` rebuilt.
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Rebuilt {
    pub terrain: bool,
    /// The terrain's octree field.
    pub field: bool,
    pub particles: bool,
    pub objects: bool,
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
    samples: Vec<Vec3>,
    accelerations: Vec<Vec3>,
    /// Per field object: its motion over the substep.
    motions: Vec<Motion>,
    /// One per `CHUNK` of particles: the substep's pass over it (a task of its own with
    /// `threads`).
    chunks: Vec<Chunk>,
    /// A body's triangles in world space, and in another object's frame.
    triangles: Vec<Triangle>,
    local: Vec<Triangle>,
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
    pub fn from_scene(scene: &Scene) -> Result<Self, WorldError> {
        Self::from_scene_with(scene, Arc::default(), &mut |_| {})
    }

    /// Builds a scene whose imported objects take their meshes from `library`; objects whose
    /// mesh is not there are left out (`left_out`). `progress` gets the fraction of all the
    /// fields built, weighed by triangles. All of the scene's fields share one `Budget`.
    pub fn from_scene_with(
        scene: &Scene,
        library: Arc<MeshLibrary>,
        progress: &mut dyn FnMut(f32),
    ) -> Result<Self, WorldError> {
        scene.validate()?;
        let terrain = scene.terrain.heightfield();
        let terrain_mesh = Arc::new(terrain.mesh()?);
        let meshes = resolve(&scene.objects, &library);
        let weights = std::iter::once(terrain_mesh.triangle_count())
            .chain(meshes.iter().flatten().map(|m| m.triangle_count()));
        let mut progress = Weighted::new(weights, progress);
        let mut budget = Budget::default();
        let tree = Octree::build_within(
            &terrain_mesh,
            &scene.tree,
            budget.trees,
            &mut progress.next(),
        )?;
        budget.charge(&tree)?;
        let particles =
            Particles::emit_all(&scene.emitters, &terrain).map_err(WorldError::EmitterBuried)?;
        let built = build_objects(
            &scene.objects,
            meshes,
            Vec::new(),
            &mut budget,
            &mut progress,
        )?;
        Ok(Self {
            scene: scene.clone(),
            terrain,
            terrain_mesh: terrain_mesh.clone(),
            objects: std::iter::once(FieldObject::new(tree, terrain_mesh.clone(), Pose::IDENTITY))
                .chain(built.fields)
                .collect(),
            scratch: Scratch {
                accelerations: vec![Vec3::ZERO; built.bodies.len()],
                ..Scratch::default()
            },
            bodies: built.bodies,
            left_out: built.left_out,
            library,
            fields: FieldSet::new(&scene.fields),
            particles,
            steps: 0,
            seen: Seen::default(),
            seen_total: [0; 2],
        })
    }

    /// Moves the world to `scene`, rebuilding only what changed: a new terrain rebuilds
    /// everything; new tree parameters rebuild the terrain's field and leave the particles
    /// where they are; new emitters start the particles (and the step count) afresh; objects
    /// whose spec changed are built again, and the others keep their fields and their motion;
    /// fields and step settings apply at once. On error the world is as it was.
    pub fn update(
        &mut self,
        scene: &Scene,
        progress: &mut dyn FnMut(f32),
    ) -> Result<Rebuilt, WorldError> {
        scene.validate()?;
        if scene.terrain != self.scene.terrain {
            *self = Self::from_scene_with(scene, self.library.clone(), progress)?;
            return Ok(Rebuilt {
                terrain: true,
                field: true,
                particles: true,
                objects: true,
            });
        }
        // Everything that can fail first, into locals; nothing changes until all of it has
        // succeeded. Kept objects are shared, not copied. An object left out for want of its
        // mesh is built once the mesh is here (a link's model that arrived after its scene).
        let objects_changed = scene.objects != self.scene.objects || self.arrived(scene);
        let tree_changed = scene.tree != self.scene.tree;
        let kept: Vec<Kept> = if objects_changed {
            let specs = self
                .bodies
                .iter()
                .map(|b| self.scene.objects[b.index].clone());
            specs
                .zip(&self.bodies)
                .zip(&self.objects[1..])
                .map(|((s, b), f)| (s, b.clone(), f.clone()))
                .collect()
        } else {
            Vec::new()
        };
        let meshes = if objects_changed {
            resolve(&scene.objects, &self.library)
        } else {
            Vec::new()
        };
        let weights = std::iter::once(if tree_changed {
            self.terrain_mesh.triangle_count()
        } else {
            0
        })
        .chain(meshes.iter().flatten().map(|m| m.triangle_count()));
        let mut progress = Weighted::new(weights, progress);
        let mut budget = Budget::default();
        let tree = if tree_changed {
            let tree = Octree::build_within(
                &self.terrain_mesh,
                &scene.tree,
                budget.trees,
                &mut progress.next(),
            )?;
            budget.charge(&tree)?;
            Some(tree)
        } else {
            budget.charge(self.terrain_tree())?;
            None
        };
        let built = if objects_changed {
            Some(build_objects(
                &scene.objects,
                meshes,
                kept,
                &mut budget,
                &mut progress,
            )?)
        } else {
            for field in &self.objects[1..] {
                budget.charge(field.tree())?;
            }
            None
        };
        let particles = (scene.emitters != self.scene.emitters)
            .then(|| {
                Particles::emit_all(&scene.emitters, &self.terrain)
                    .map_err(WorldError::EmitterBuried)
            })
            .transpose()?;
        let rebuilt = Rebuilt {
            terrain: false,
            field: tree.is_some(),
            particles: particles.is_some(),
            objects: objects_changed,
        };
        if let Some(tree) = tree {
            self.objects[0] = FieldObject::new(tree, self.terrain_mesh.clone(), Pose::IDENTITY);
        }
        if let Some(built) = built {
            self.objects.truncate(1);
            self.objects.extend(built.fields);
            self.scratch.accelerations = vec![Vec3::ZERO; built.bodies.len()];
            self.bodies = built.bodies;
            self.left_out = built.left_out;
        }
        if let Some(particles) = particles {
            self.particles = particles;
            self.steps = 0;
            self.seen = Seen::default();
            self.seen_total = [0; 2];
        }
        self.fields = FieldSet::new(&scene.fields);
        self.scene = scene.clone();
        Ok(rebuilt)
    }

    /// Whether an object of `scene` that was left out for want of its mesh has it now.
    fn arrived(&self, scene: &Scene) -> bool {
        scene.objects.iter().enumerate().any(|(i, spec)| {
            !self.bodies.iter().any(|b| b.index == i) && self.library.resolve(spec).is_some()
        })
    }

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

    /// Advances one step of `scene.step.dt` seconds. Allocates nothing.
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
        for _ in 0..settings.substeps {
            for (p, v) in particles
                .positions
                .iter_mut()
                .zip(&mut particles.velocities)
            {
                let a = self.fields.acceleration_at(*p);
                integrate::advance(p, v, a, h, damping);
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

    /// One substep of `h` seconds: the bodies first (so that the particles are checked against
    /// where the objects are now), then the particles, each moved by the field and then, with
    /// `guard`, checked and corrected by the guard.
    fn substep(&mut self, h: f32, damping: f32, guard: bool) {
        self.scratch.motions.clear();
        self.scratch
            .motions
            .extend(self.objects.iter().map(|o| Motion {
                before: o.local_from_world(),
                moved: false,
                velocity: Vec3::ZERO,
            }));
        self.step_bodies(h, damping, guard);
        let Self {
            particles,
            objects,
            fields,
            scratch,
            bodies,
            seen,
            ..
        } = self;
        for (i, body) in bodies.iter().enumerate() {
            let motion = &mut scratch.motions[i + 1];
            motion.moved = body.moving;
            motion.velocity = body.velocity;
        }
        let (motions, chunks) = (&scratch.motions, &mut scratch.chunks);
        let mover = Mover {
            objects,
            fields,
            motions,
            h,
            damping,
        };
        if guard {
            seen.crossings += mover.run::<true>(particles, chunks);
        } else {
            mover.run::<false>(particles, chunks);
        }
    }

    /// Moves the moving bodies one substep: each one's acceleration is the uniform fields at
    /// its position plus the paper's hit test of its samples against every other object's
    /// octree, all from the poses at the start of the substep. Then each takes its new pose,
    /// checked by the guard: one that would touch the terrain or another object stops at the
    /// last free pose, and with `correct` loses its velocity into the contact.
    fn step_bodies(&mut self, h: f32, damping: f32, correct: bool) {
        let Self {
            bodies,
            objects,
            fields,
            scratch,
            terrain,
            seen,
            ..
        } = self;
        for (i, body) in bodies.iter().enumerate() {
            if !body.moving {
                continue;
            }
            body.samples_in_world(&mut scratch.samples);
            let mut a = fields.acceleration_at(body.position) + body.thrust();
            for (j, object) in objects.iter().enumerate() {
                if j != i + 1 {
                    a += object.hit_test(scratch.samples.iter().copied()).force();
                }
            }
            scratch.accelerations[i] = a;
        }
        let scale = objects[0].tree().volume().size;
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
                let end = body.pose();
                let mut contact = |pose: Pose| {
                    body.triangles_in_world(pose, &mut scratch.triangles);
                    guard::body_contact(
                        terrain,
                        objects,
                        own,
                        &scratch.triangles,
                        &mut scratch.local,
                    )
                };
                if contact(end).is_some() {
                    seen.contacts += 1;
                    let scale = scale.max(end.translation.abs().max_element());
                    if let Some((pose, normal)) = guard::body_substep(start, end, scale, contact) {
                        body.position = pose.translation;
                        body.orientation = pose.rotation;
                        if let Some(normal) = normal {
                            guard::remove_approach(&mut body.velocity, normal, Vec3::ZERO);
                        }
                    }
                }
            }
            objects[own].set_pose(body.pose());
        }
    }

    /// The numbers of the stats panel, measuring the particles against the terrain and the
    /// objects now: an O(particles) pass, so call it when the numbers are wanted (a few times a
    /// second in the app, every step in the tests). The exact checks against the objects share
    /// one `STATS_WORK` for the whole scene, so that no scene (many large objects, many
    /// particles) can make a measurement take long; past it, `checks_complete` is false and
    /// `inside_objects` and `intersections` count what was checked.
    pub fn stats(&self) -> Stats {
        let tree = self.terrain_tree();
        let mut clearance = Clearance::measure(&self.terrain, self.particles.positions());
        let mut work = Work::new(STATS_WORK);
        let inside_objects = self.particles_inside_objects(&mut work);
        let intersections = self.intersections(&mut work);
        clearance.penetrations += inside_objects;
        let guard = self.scene.step.guard;
        Stats {
            particles: self.particles.len() as u32,
            steps: self.steps,
            leaves: tree.leaf_count() as u32,
            tree_depth: tree.depth(),
            tree_bytes: tree.memory_bytes() as u64,
            clearance,
            inside_objects,
            intersections,
            checks_complete: !work.exhausted(),
            objects: self.bodies.len() as u32,
            guard,
            crossings_prevented: self.seen.crossings,
            crossings_prevented_total: self.seen_total[0],
            contacts_prevented: self.seen.contacts,
            contacts_prevented_total: self.seen_total[1],
        }
    }

    /// Particles inside the closed mesh of any object, looking only at the triangles of the
    /// leaves along each test ray, until `work` runs out.
    fn particles_inside_objects(&self, work: &mut Work) -> u32 {
        let mut inside = 0;
        let mut seen = Vec::new();
        for field in &self.objects[1..] {
            for p in self.particles.positions() {
                match field.contains_within(field.to_local(*p), &mut seen, work) {
                    Some(found) => inside += found as u32,
                    None => return inside,
                }
            }
        }
        inside
    }

    /// Moving bodies touching the terrain, and pairs of bodies (one of them moving) touching
    /// each other, now, by exact triangle tests (against the other's leaves' triangles), until
    /// `work` runs out. Obstacles stay where the scene put them, so they are not checked
    /// against the terrain or each other.
    fn intersections(&self, work: &mut Work) -> u32 {
        let mut count = 0;
        let mut triangles = Vec::new();
        let mut local = Vec::new();
        for (i, a) in self.bodies.iter().enumerate() {
            if work.exhausted() {
                break;
            }
            a.triangles_in_world(a.pose(), &mut triangles);
            if a.moving {
                // The heightfield's test looks at the cells under each triangle: a few each.
                if !work.take(triangles.len() as u64) {
                    break;
                }
                count += self.terrain.touches(&triangles) as u32;
            }
            for (j, b) in self.bodies.iter().enumerate().skip(i + 1) {
                if !(a.moving || b.moving) {
                    continue;
                }
                let other = &self.objects[j + 1];
                let to_local = other.local_from_world();
                local.clear();
                local.extend(
                    triangles
                        .iter()
                        .map(|t| Triangle(t.0.map(|p| to_local.transform_point3(p)))),
                );
                match other.first_contact_within(&local, work) {
                    Some(contact) => count += contact.is_some() as u32,
                    None => return count,
                }
            }
        }
        count
    }
}

/// How much the exact checks of one `World::stats` may do in all, in triangles looked at (a
/// ray or triangle test each, and the leaf lists gathered): about 50 ms natively. On the app's
/// scenes they need a small part of it; a scene of 64 large objects in a dense cloud needs far
/// more, and its stats stay quick.
pub const STATS_WORK: u64 = 2_000_000;

/// What a bounded computation may still do (`STATS_WORK`).
pub struct Work {
    left: u64,
    exhausted: bool,
}

impl Work {
    pub fn new(units: u64) -> Self {
        Self {
            left: units,
            exhausted: false,
        }
    }

    /// Takes `units` if they are left; once they are not, nothing more is taken.
    pub fn take(&mut self, units: u64) -> bool {
        if self.exhausted || units > self.left {
            self.exhausted = true;
            return false;
        }
        self.left -= units;
        true
    }

    pub fn exhausted(&self) -> bool {
        self.exhausted
    }
}

/// What moves the particles through one substep.
struct Mover<'a> {
    objects: &'a [FieldObject],
    fields: &'a FieldSet,
    motions: &'a [Motion],
    h: f32,
    damping: f32,
}

/// Particles per chunk of a substep's pass. With `threads` each chunk is one rayon task, its
/// field pass and then the guard's exact checks of its particles; what a step does does not
/// depend on the number of threads, since each particle's move reads only the objects, and
/// nothing but integer counts is summed across particles.
const CHUNK: usize = 4096;

/// A chunk's own scratch: where its particle was in each field object, its particles that need
/// the guard's exact check (by number in the chunk, with where they started), and the crossings
/// the guard stopped.
#[derive(Clone, Debug, Default)]
struct Chunk {
    located: Vec<Located>,
    pending: Vec<(u32, Vec3)>,
    crossings: u32,
}

impl Mover<'_> {
    /// Moves every particle by the fields; with `GUARD`, then checks and corrects it
    /// (`guard::particle`). Returns the crossings the guard stopped. Separate instances for
    /// the guard on and off, and for scenes with and without objects beside the terrain, so
    /// that the paper's field alone pays nothing for the guard and the common scene nothing for
    /// objects it does not have.
    fn run<const GUARD: bool>(&self, particles: &mut Particles, chunks: &mut Vec<Chunk>) -> u32 {
        chunks.resize_with(particles.len().div_ceil(CHUNK), Chunk::default);
        if self.objects.len() == 1 {
            self.field_pass::<GUARD, false>(particles, chunks);
        } else {
            self.field_pass::<GUARD, true>(particles, chunks);
        }
        chunks.iter().map(|c| c.crossings).sum()
    }

    /// Every chunk of particles, on rayon's threads with `threads`.
    fn field_pass<const GUARD: bool, const OBJECTS: bool>(
        &self,
        particles: &mut Particles,
        chunks: &mut [Chunk],
    ) {
        #[cfg(feature = "threads")]
        use rayon::prelude::*;
        let (positions, velocities) = (&mut particles.positions, &mut particles.velocities);
        #[cfg(feature = "threads")]
        let (positions, velocities, chunks) = (
            positions.par_chunks_mut(CHUNK),
            velocities.par_chunks_mut(CHUNK),
            chunks.par_iter_mut(),
        );
        #[cfg(not(feature = "threads"))]
        let (positions, velocities, chunks) = (
            positions.chunks_mut(CHUNK),
            velocities.chunks_mut(CHUNK),
            chunks.iter_mut(),
        );
        positions
            .zip(velocities)
            .zip(chunks)
            .for_each(|((positions, velocities), chunk)| {
                self.chunk_pass::<GUARD, OBJECTS>(positions, velocities, chunk);
                if GUARD {
                    self.exact_checks(positions, velocities, chunk);
                }
            });
    }

    /// The field's pass over one chunk: each one's
    /// acceleration, its move, and with `GUARD` the inline test that nearly every particle
    /// passes (`guard::stayed`); the others go into the chunk's `pending`, with where they
    /// started, for the exact check after the pass (`exact_checks`).
    #[inline(always)]
    fn chunk_pass<const GUARD: bool, const OBJECTS: bool>(
        &self,
        positions: &mut [Vec3],
        velocities: &mut [Vec3],
        chunk: &mut Chunk,
    ) {
        chunk.pending.clear();
        chunk.located.clear();
        chunk.located.resize(self.objects.len(), Located::OUTSIDE);
        if GUARD {
            chunk.pending.reserve(positions.len());
        }
        // The terrain (always first, never moved) gets the lookup of most scenes to itself,
        // outside the loop over the other objects.
        let (terrain, others) = self.objects.split_first().expect("a world has its terrain");
        let (terrain, others_located) = (terrain.tree(), &mut chunk.located[1..]);
        let (fields, h, damping) = (self.fields, self.h, self.damping);
        let others_moved = &self.motions[1..];
        for (i, (p, v)) in positions.iter_mut().zip(velocities).enumerate() {
            let from = *p;
            let mut a = fields.acceleration_at(from);
            let mut start = Located::OUTSIDE;
            if GUARD {
                if let Some((leaf, at)) = terrain.locate_leaf(from) {
                    a += leaf.force();
                    start = at;
                }
            } else if let Some(leaf) = terrain.leaf_at(from) {
                a += leaf.force();
            }
            if OBJECTS {
                for (object, at) in others.iter().zip(others_located.iter_mut()) {
                    if GUARD {
                        let (force, leaf) = object.located_force(from);
                        a += force;
                        *at = leaf;
                    } else {
                        a += object.force_at(from);
                    }
                }
            }
            integrate::advance(p, v, a, h, damping);
            if GUARD {
                let settled = guard::stayed(terrain, &start, from, *p)
                    && (!OBJECTS || guard::settled(others, others_moved, others_located, from, *p));
                if !settled {
                    chunk.pending.push((i as u32, from));
                }
            }
        }
    }

    /// The guard's exact check and correction (`guard::particle`) of the chunk's particles that
    /// the field's pass could not settle; counts what it stopped into `chunk.crossings`.
    fn exact_checks(&self, positions: &mut [Vec3], velocities: &mut [Vec3], chunk: &mut Chunk) {
        chunk.crossings = 0;
        for &(i, from) in &chunk.pending {
            for (object, at) in self.objects.iter().zip(chunk.located.iter_mut()) {
                *at = object.located_force(from).1;
            }
            let (p, v) = (&mut positions[i as usize], &mut velocities[i as usize]);
            let located = &chunk.located;
            chunk.crossings +=
                guard::particle(self.objects, self.motions, located, from, p, v) as u32;
        }
    }
}

/// Each object's mesh from the library, or `None` when it is not there.
fn resolve(specs: &[ObjectSpec], library: &MeshLibrary) -> Vec<Option<Arc<Mesh>>> {
    specs.iter().map(|spec| library.resolve(spec)).collect()
}

/// An object of the running world that may be kept: its spec, body and field.
type Kept = (ObjectSpec, Body, FieldObject);

/// A scene's objects, built or, when an object of the same spec is in `kept`, kept as they are.
struct Built {
    bodies: Vec<Body>,
    fields: Vec<FieldObject>,
    left_out: Vec<String>,
}

fn build_objects(
    specs: &[ObjectSpec],
    meshes: Vec<Option<Arc<Mesh>>>,
    kept: Vec<Kept>,
    budget: &mut Budget,
    progress: &mut Weighted,
) -> Result<Built, WorldError> {
    let mut kept: Vec<Option<Kept>> = kept.into_iter().map(Some).collect();
    let mut built = Built {
        bodies: Vec::new(),
        fields: Vec::new(),
        left_out: Vec::new(),
    };
    for (index, (spec, mesh)) in specs.iter().zip(meshes).enumerate() {
        let mut report = progress.next();
        let same = kept
            .iter_mut()
            .find(|k| k.as_ref().is_some_and(|(s, _, _)| s == spec));
        let (body, field) = match (same.and_then(Option::take), mesh) {
            (Some((_, mut body, field)), _) => {
                budget
                    .charge(field.tree())
                    .map_err(|source| BodyError::Tree {
                        name: spec.name.clone(),
                        source,
                    })?;
                body.index = index;
                (body, field)
            }
            (None, Some(mesh)) => Body::build(index, spec, &mesh, budget, &mut report)?,
            (None, None) => {
                built.left_out.push(spec.name.clone());
                continue;
            }
        };
        built.bodies.push(body);
        built.fields.push(field);
    }
    Ok(built)
}

/// Progress over several builds, each weighed by its triangle count.
struct Weighted<'a> {
    weights: Vec<f32>,
    done: f32,
    next: usize,
    report: &'a mut dyn FnMut(f32),
}

impl<'a> Weighted<'a> {
    fn new(weights: impl Iterator<Item = usize>, report: &'a mut dyn FnMut(f32)) -> Self {
        let weights: Vec<f32> = weights.map(|w| w as f32).collect();
        let total = weights.iter().sum::<f32>().max(1.0);
        Self {
            weights: weights.iter().map(|w| w / total).collect(),
            done: 0.0,
            next: 0,
            report,
        }
    }

    /// The progress callback for the next build.
    fn next(&mut self) -> impl FnMut(f32) + '_ {
        let weight = self.weights.get(self.next).copied().unwrap_or(0.0);
        let start = self.done;
        self.done += weight;
        self.next += 1;
        move |f: f32| (self.report)(start + weight * f)
    }
}
