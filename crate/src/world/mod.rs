//! The world: field objects, uniform fields and particles, advanced by a fixed-step integrator.
//!
//! Each step every particle is located in every field object's octree; its acceleration is the
//! sum of the uniform fields at its position and the repulsion of each object (paper section 3:
//! objects "move according to the combined forces of all vector fields present at their current
//! location"), integrated as `integrate` says.

mod integrate;
mod metrics;
mod object;
mod particles;

pub use integrate::trace;
pub use metrics::Clearance;
pub use object::FieldObject;
pub use particles::Particles;

use crate::field::FieldSet;
use crate::geometry::{Aabb, GeometryError, Heightfield, Mesh, Pose};
use crate::scene::{Scene, SceneError};
use crate::tree::{Octree, TreeError};
use glam::Vec3;
use serde::{Deserialize, Serialize};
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
    #[error("the emitter's ball is (almost) all underground: move it up")]
    EmitterBuried,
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
}

/// What `World::update` rebuilt.
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Rebuilt {
    pub terrain: bool,
    /// The terrain's octree field.
    pub field: bool,
    pub particles: bool,
}

#[derive(Clone)]
pub struct World {
    scene: Scene,
    terrain: Heightfield,
    terrain_mesh: Mesh,
    /// Every object with a field; the first is the terrain.
    objects: Vec<FieldObject>,
    fields: FieldSet,
    particles: Particles,
    steps: u64,
}

impl World {
    pub fn from_scene(scene: &Scene) -> Result<Self, WorldError> {
        Self::from_scene_with_progress(scene, &mut |_| {})
    }

    /// As `from_scene`, calling `progress` with the fraction of the terrain's field built.
    pub fn from_scene_with_progress(
        scene: &Scene,
        progress: &mut dyn FnMut(f32),
    ) -> Result<Self, WorldError> {
        scene.validate()?;
        let terrain = scene.terrain.heightfield();
        let terrain_mesh = terrain.mesh()?;
        let tree = Octree::build_with_progress(&terrain_mesh, &scene.tree, progress)?;
        let particles =
            Particles::emit(&scene.emitter, &terrain).ok_or(WorldError::EmitterBuried)?;
        Ok(Self {
            scene: scene.clone(),
            terrain,
            terrain_mesh,
            objects: vec![FieldObject::new(tree, Pose::IDENTITY)],
            fields: FieldSet::new(&scene.fields),
            particles,
            steps: 0,
        })
    }

    /// Moves the world to `scene`, rebuilding only what changed: a new terrain rebuilds
    /// everything; new tree parameters rebuild the terrain's field and leave the particles
    /// where they are; a new emitter starts the particles (and the step count) afresh; fields
    /// and step settings apply at once. On error the world is as it was.
    pub fn update(
        &mut self,
        scene: &Scene,
        progress: &mut dyn FnMut(f32),
    ) -> Result<Rebuilt, WorldError> {
        scene.validate()?;
        if scene.terrain != self.scene.terrain {
            *self = Self::from_scene_with_progress(scene, progress)?;
            return Ok(Rebuilt {
                terrain: true,
                field: true,
                particles: true,
            });
        }
        // Everything that can fail first; nothing changes until all of it has succeeded.
        let tree = (scene.tree != self.scene.tree)
            .then(|| Octree::build_with_progress(&self.terrain_mesh, &scene.tree, progress))
            .transpose()?;
        let particles = (scene.emitter != self.scene.emitter)
            .then(|| {
                Particles::emit(&scene.emitter, &self.terrain).ok_or(WorldError::EmitterBuried)
            })
            .transpose()?;
        let rebuilt = Rebuilt {
            terrain: false,
            field: tree.is_some(),
            particles: particles.is_some(),
        };
        if let Some(tree) = tree {
            self.objects[0] = FieldObject::new(tree, Pose::IDENTITY);
        }
        if let Some(particles) = particles {
            self.particles = particles;
            self.steps = 0;
        }
        self.fields = FieldSet::new(&scene.fields);
        self.scene = scene.clone();
        Ok(rebuilt)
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
        let settings = self.scene.step;
        let h = settings.dt / settings.substeps as f32;
        let damping = integrate::damping(settings.drag, h);
        let particles = &mut self.particles;
        for _ in 0..settings.substeps {
            for (p, v) in particles
                .positions
                .iter_mut()
                .zip(&mut particles.velocities)
            {
                let mut a = self.fields.acceleration_at(*p);
                for object in &self.objects {
                    a += object.force_at(*p);
                }
                integrate::advance(p, v, a, h, damping);
            }
        }
        self.steps += 1;
        if self.steps.is_multiple_of(MORTON_EVERY) {
            let bounds: Aabb<Vec3> = self.objects[0].tree().volume().bounds();
            particles.sort_along_morton(&bounds);
        }
    }

    /// The numbers of the stats panel, measuring the particles against the terrain now: an
    /// O(particles) pass, so call it when the numbers are wanted (a few times a second in the
    /// app, every step in the tests).
    pub fn stats(&self) -> Stats {
        let tree = self.terrain_tree();
        Stats {
            particles: self.particles.len() as u32,
            steps: self.steps,
            leaves: tree.leaf_count() as u32,
            tree_depth: tree.depth(),
            tree_bytes: tree.memory_bytes() as u64,
            clearance: Clearance::measure(&self.terrain, self.particles.positions()),
        }
    }
}
