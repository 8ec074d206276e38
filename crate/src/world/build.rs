//! A world from a scene, and a running world moved to a new scene. Building is where a scene
//! can still be refused (a tree over the budget, an emitter underground), so `World::update`
//! builds everything the new scene needs first (`Plan`) and changes the world only once all of
//! it succeeded (`commit`): a refused edit leaves the running scene as it was.

use super::body::Budget;
use super::guard::Seen;
use super::{Body, BodyError, FieldObject, MeshLibrary, Particles, Scratch, World, WorldError};
use crate::field::FieldSet;
use crate::geometry::{Heightfield, Mesh, Pose};
use crate::scene::{ObjectSpec, Scene};
use crate::tree::{Lists, Octree, TreeParams};
use glam::Vec3;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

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

/// A new terrain: nothing of the world before is kept.
const EVERYTHING: Rebuilt = Rebuilt {
    terrain: true,
    field: true,
    particles: true,
    objects: true,
};

/// What `World::update` puts in place, all of it built and charged to one `Budget` before any
/// of it is.
struct Plan {
    /// The terrain's field, when the tree parameters changed.
    tree: Option<Octree>,
    /// The objects, when their specs changed or a missing mesh arrived.
    objects: Option<Built>,
    /// Emitted afresh, when the emitters changed.
    particles: Option<Particles>,
}

/// An object of the running world that may be kept: its spec, body and field.
type Kept = (ObjectSpec, Body, FieldObject);

/// A scene's objects, built or, when an object of the same spec is in `kept`, kept as they are.
#[derive(Default)]
struct Built {
    bodies: Vec<Body>,
    fields: Vec<FieldObject>,
    left_out: Vec<String>,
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
        let sources = sources(&scene.objects, meshes, Vec::new());
        let weights = std::iter::once(terrain_mesh.triangle_count()).chain(weights(&sources));
        let mut progress = Weighted::new(weights, progress);
        let mut budget = Budget::default();
        let tree = terrain_tree(&terrain_mesh, &scene.tree, &mut budget, &mut progress)?;
        let particles = emit(scene, &terrain)?;
        let built = build_objects(&scene.objects, sources, &mut budget, &mut progress)?;
        let terrain_field = FieldObject::new(tree, terrain_mesh.clone(), Pose::IDENTITY);
        Ok(Self {
            scene: scene.clone(),
            terrain,
            terrain_mesh,
            objects: std::iter::once(terrain_field).chain(built.fields).collect(),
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
            return Ok(EVERYTHING);
        }
        let plan = self.plan(scene, progress)?;
        Ok(self.commit(scene, plan))
    }

    /// Everything `scene` needs that the world does not have, built; what it keeps charged to
    /// the same budget as what is new, so that a scene built up edit by edit is held to the
    /// total of one built at once. Kept objects are shared, not copied. An object left out for
    /// want of its mesh is built once the mesh is here (a link's model that arrived after its
    /// scene).
    fn plan(&self, scene: &Scene, progress: &mut dyn FnMut(f32)) -> Result<Plan, WorldError> {
        let tree_changed = scene.tree != self.scene.tree;
        let objects_changed = scene.objects != self.scene.objects || self.arrived(scene);
        let sources = if objects_changed {
            let meshes = resolve(&scene.objects, &self.library);
            sources(&scene.objects, meshes, self.kept())
        } else {
            Vec::new()
        };
        // One weight per build that will run, in the order they run.
        let terrain_weight = tree_changed.then(|| self.terrain_mesh.triangle_count());
        let weights = terrain_weight.into_iter().chain(weights(&sources));
        let mut progress = Weighted::new(weights, progress);
        let mut budget = Budget::default();
        let tree = if tree_changed {
            let tree = terrain_tree(&self.terrain_mesh, &scene.tree, &mut budget, &mut progress)?;
            Some(tree)
        } else {
            budget.charge(self.terrain_tree())?;
            None
        };
        let objects = if objects_changed {
            let built = build_objects(&scene.objects, sources, &mut budget, &mut progress)?;
            Some(built)
        } else {
            for field in &self.objects[1..] {
                budget.charge(field.tree())?;
            }
            None
        };
        let particles = (scene.emitters != self.scene.emitters)
            .then(|| emit(scene, &self.terrain))
            .transpose()?;
        Ok(Plan {
            tree,
            objects,
            particles,
        })
    }

    /// Puts `plan` in place; this cannot fail.
    fn commit(&mut self, scene: &Scene, plan: Plan) -> Rebuilt {
        let rebuilt = Rebuilt {
            terrain: false,
            field: plan.tree.is_some(),
            particles: plan.particles.is_some(),
            objects: plan.objects.is_some(),
        };
        if let Some(tree) = plan.tree {
            self.objects[0] = FieldObject::new(tree, self.terrain_mesh.clone(), Pose::IDENTITY);
        }
        if let Some(built) = plan.objects {
            self.objects.truncate(1);
            self.objects.extend(built.fields);
            self.scratch.accelerations = vec![Vec3::ZERO; built.bodies.len()];
            self.bodies = built.bodies;
            self.left_out = built.left_out;
        }
        if let Some(particles) = plan.particles {
            self.particles = particles;
            self.steps = 0;
            self.seen = Seen::default();
            self.seen_total = [0; 2];
        }
        self.fields = FieldSet::new(&scene.fields);
        self.scene = scene.clone();
        rebuilt
    }

    /// The running objects, each with the spec it was built from, for a new scene to keep.
    fn kept(&self) -> Vec<Kept> {
        self.bodies
            .iter()
            .zip(&self.objects[1..])
            .map(|(b, f)| (self.scene.objects[b.index].clone(), b.clone(), f.clone()))
            .collect()
    }

    /// Whether an object of `scene` that was left out for want of its mesh has it now.
    fn arrived(&self, scene: &Scene) -> bool {
        scene.objects.iter().enumerate().any(|(i, spec)| {
            !self.bodies.iter().any(|b| b.index == i) && self.library.resolve(spec).is_some()
        })
    }
}

/// The terrain's octree field, charged to `budget`.
fn terrain_tree(
    mesh: &Mesh,
    params: &TreeParams,
    budget: &mut Budget,
    progress: &mut Weighted,
) -> Result<Octree, WorldError> {
    // Its exact questions are the heightfield's, so its leaves need no lists.
    let (trees, counts) = (budget.trees, Lists::CountsOnly);
    let tree = Octree::build_within(mesh, params, trees, counts, &mut progress.next())?;
    budget.charge(&tree)?;
    Ok(tree)
}

fn emit(scene: &Scene, terrain: &Heightfield) -> Result<Particles, WorldError> {
    Particles::emit_all(&scene.emitters, terrain).map_err(WorldError::EmitterBuried)
}

/// Each object's mesh from the library, or `None` when it is not there.
fn resolve(specs: &[ObjectSpec], library: &MeshLibrary) -> Vec<Option<Arc<Mesh>>> {
    specs.iter().map(|spec| library.resolve(spec)).collect()
}

/// Where each object of a scene comes from: kept from the running world (the first running
/// object of the same spec), built from its mesh, or left out for want of one. Decided before
/// anything is built, so that the progress is weighed by the builds that will run.
enum Source {
    Kept(Box<(Body, FieldObject)>),
    Built(Arc<Mesh>),
    LeftOut,
}

fn sources(specs: &[ObjectSpec], meshes: Vec<Option<Arc<Mesh>>>, kept: Vec<Kept>) -> Vec<Source> {
    let mut kept: Vec<Option<Kept>> = kept.into_iter().map(Some).collect();
    specs
        .iter()
        .zip(meshes)
        .map(|(spec, mesh)| {
            let same = kept
                .iter_mut()
                .find(|k| k.as_ref().is_some_and(|(s, _, _)| s == spec))
                .and_then(Option::take);
            match (same, mesh) {
                (Some((_, body, field)), _) => Source::Kept(Box::new((body, field))),
                (None, Some(mesh)) => Source::Built(mesh),
                (None, None) => Source::LeftOut,
            }
        })
        .collect()
}

/// The triangle counts of the objects to build: the weights of their builds' progress.
fn weights(sources: &[Source]) -> impl Iterator<Item = usize> + '_ {
    sources.iter().filter_map(|source| match source {
        Source::Built(mesh) => Some(mesh.triangle_count()),
        Source::Kept(..) | Source::LeftOut => None,
    })
}

fn build_objects(
    specs: &[ObjectSpec],
    sources: Vec<Source>,
    budget: &mut Budget,
    progress: &mut Weighted,
) -> Result<Built, WorldError> {
    let mut built = Built::default();
    for (index, (spec, source)) in specs.iter().zip(sources).enumerate() {
        let (body, field) = match source {
            Source::Kept(kept) => {
                let (body, field) = *kept;
                keep(index, spec, body, field, budget)?
            }
            Source::Built(mesh) => Body::build(index, spec, &mesh, budget, &mut progress.next())?,
            Source::LeftOut => {
                built.left_out.push(spec.name.clone());
                continue;
            }
        };
        built.bodies.push(body);
        built.fields.push(field);
    }
    Ok(built)
}

/// A kept object as scene object `index`, charged to `budget` as a new one would be.
fn keep(
    index: usize,
    spec: &ObjectSpec,
    mut body: Body,
    field: FieldObject,
    budget: &mut Budget,
) -> Result<(Body, FieldObject), BodyError> {
    budget
        .charge(field.tree())
        .map_err(|source| BodyError::Tree {
            name: spec.name.clone(),
            source,
        })?;
    body.index = index;
    Ok((body, field))
}

/// Progress over several builds, each weighed by its triangle count: `next` once per build, in
/// the order of `weights`.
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
