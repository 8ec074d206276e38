//! Objects with fields of their own (paper section 3: "objects in the scene are placed in their
//! individual surrounding volumes"). Each has a mesh and an octree built once in its own frame;
//! a moving one is pushed by the uniform fields and by the hit test of its triangle centroids
//! against every other object's octree, and its orientation follows its velocity.

use super::FieldObject;
use crate::geometry::{GeometryError, Mesh, Pose, Triangle};
use crate::scene::ObjectSpec;
use crate::scene::limits::MAX_TRIANGLES;
use crate::tree::{Allowance, Lists, MAX_NODES, MAX_PIECES, Octree, TreeError};
use glam::{Quat, Vec3};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum BodyError {
    #[error("object `{name}`: {source}")]
    Geometry { name: String, source: GeometryError },
    #[error("object `{name}`'s field: {source}")]
    Tree { name: String, source: TreeError },
}

/// What all of a scene's fields may use together (triangles after tessellation, tree nodes with
/// their jump tables, and the leaves' piece lists), so that no scene, however small its JSON, can build more than a
/// browser tab holds.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Budget {
    pub triangles: u64,
    pub trees: Allowance,
}

impl Default for Budget {
    fn default() -> Self {
        Self {
            triangles: MAX_TRIANGLES,
            trees: Allowance::MAX,
        }
    }
}

impl Budget {
    /// Takes what `tree` holds, built now or kept from the scene before: a kept tree counts as
    /// much as a new one, so a scene built up edit by edit is held to the same total as one
    /// built at once (and can be built again at once, on a reload).
    pub(crate) fn charge(&mut self, tree: &Octree) -> Result<(), TreeError> {
        let triangles = tree.primitive_count() as u64;
        if triangles > self.triangles {
            return Err(TreeError::TooManyTriangles {
                limit: MAX_TRIANGLES,
            });
        }
        let nodes = tree.allowance_nodes();
        if nodes > self.trees.nodes {
            return Err(TreeError::TooManyNodes { limit: MAX_NODES });
        }
        if tree.piece_entries() > self.trees.pieces {
            return Err(TreeError::TooManyPieces { limit: MAX_PIECES });
        }
        self.triangles -= triangles;
        self.trees.nodes -= nodes;
        self.trees.pieces -= tree.piece_entries();
        Ok(())
    }
}

/// Where body ids come from: one sequence for the process, so no two builds share an id.
static NEXT_ID: AtomicU64 = AtomicU64::new(0);

#[derive(Clone, Debug)]
pub struct Body {
    /// This build of the body, unique in the process: a body kept through `World::update` keeps
    /// it and a rebuilt one gets a new one, so a viewer sends and draws again only what is new.
    pub id: u64,
    pub name: String,
    /// Which of the scene's objects this is (objects left out have no body).
    pub index: usize,
    pub moving: bool,
    thrust: f32,
    /// The mesh in the body's own frame, scaled; shared with the library when unscaled.
    mesh: Arc<Mesh>,
    /// Where the hit test samples the body: its triangle centroids, in its own frame (after the
    /// paper's optional tessellation, when the scene asks for it, so they cover it evenly).
    samples_in_local: Vec<Vec3>,
    pub position: Vec3,
    pub velocity: Vec3,
    pub orientation: Quat,
    /// The current bank angle, radians, positive rolling the right wing down.
    bank: f32,
}

impl Body {
    /// Scene object `index` and its field object, from its spec and (unscaled) mesh, taking
    /// what its field uses from `budget`.
    pub(crate) fn build(
        index: usize,
        spec: &ObjectSpec,
        mesh: &Arc<Mesh>,
        budget: &mut Budget,
        progress: &mut dyn FnMut(f32),
    ) -> Result<(Body, FieldObject), BodyError> {
        let geometry = |source| BodyError::Geometry {
            name: spec.name.clone(),
            source,
        };
        let mesh = if spec.scale == 1.0 {
            mesh.clone()
        } else {
            let scaled: Vec<Vec3> = mesh.positions().iter().map(|p| *p * spec.scale).collect();
            Arc::new(Mesh::new(scaled, mesh.indices().to_vec()).map_err(geometry)?)
        };
        let tessellated = match spec.tessellate {
            Some(edge) => Some(mesh.tessellate(edge, budget.triangles).map_err(geometry)?),
            None => None,
        };
        let field_mesh = tessellated.map_or_else(|| mesh.clone(), Arc::new);
        let triangles = field_mesh.triangle_count() as u64;
        if triangles > budget.triangles {
            return Err(geometry(GeometryError::TooManyTriangles {
                would_be: triangles,
                limit: budget.triangles,
            }));
        }
        let tree_error = |source| BodyError::Tree {
            name: spec.name.clone(),
            source,
        };
        let lists = Lists::Kept;
        let tree = Octree::build_within(&field_mesh, &spec.tree, budget.trees, lists, progress)
            .map_err(tree_error)?;
        budget.charge(&tree).map_err(tree_error)?;
        let pose = Pose::new(spec.rotation, spec.position);
        // Every centroid, as the paper samples an object, up to a cap: a million-triangle model
        // is sampled at evenly spaced triangles instead, so that moving it stays cheap.
        let stride = field_mesh.triangle_count().div_ceil(MAX_SAMPLES);
        let body = Body {
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
            name: spec.name.clone(),
            index,
            moving: spec.moving,
            thrust: spec.thrust,
            samples_in_local: field_mesh.centroids().step_by(stride).collect(),
            mesh: mesh.clone(),
            position: spec.position,
            velocity: if spec.moving {
                spec.velocity
            } else {
                Vec3::ZERO
            },
            orientation: pose.rotation,
            bank: 0.0,
        };
        Ok((body, FieldObject::new(tree, field_mesh, pose)))
    }

    pub fn pose(&self) -> Pose {
        Pose::new(self.orientation, self.position)
    }

    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The acceleration of the body's own engine.
    pub(crate) fn thrust(&self) -> Vec3 {
        self.velocity.normalize_or_zero() * self.thrust
    }

    /// The hit-test points in world space, into `out`.
    pub(crate) fn samples_in_world(&self, out: &mut Vec<Vec3>) {
        let world_from_local = self.pose();
        out.clear();
        out.extend(
            self.samples_in_local
                .iter()
                .map(|p| world_from_local.transform_point(*p)),
        );
    }

    /// The mesh's triangles in world space at `world_from_local` (the body's pose, or one it
    /// is about to take), into `out`.
    pub fn triangles_in_world(&self, world_from_local: Pose, out: &mut Vec<Triangle>) {
        out.clear();
        out.extend(
            self.mesh
                .triangles()
                .map(|t| Triangle(t.0.map(|p| world_from_local.transform_point(p)))),
        );
    }

    /// Turns the body towards facing its velocity, banked into turns, by at most `MAX_TURN` a
    /// second. As the paper says of its airplane, "orientation of the airplane is not determined
    /// by the collision avoidance scheme, but is handled outside of that subsystem": nothing
    /// here changes the motion.
    pub(crate) fn orient(&mut self, acceleration: Vec3, dt: f32) {
        let speed = self.velocity.length();
        if speed < 0.5 {
            return;
        }
        let forward = self.velocity / speed;
        let yaw = (-forward.z).atan2(forward.x);
        let pitch = forward.y.clamp(-1.0, 1.0).asin();
        // Bank as a coordinated turn would: the roll that tilts the lift towards the sideways
        // acceleration, eased in over about half a second.
        let left = Vec3::Y.cross(forward).normalize_or_zero();
        let sideways = acceleration.dot(left);
        let target = -(sideways / 9.8).atan().clamp(-1.0, 1.0);
        self.bank += (target - self.bank) * (1.0 - (-dt / BANK_EASING).exp());
        let facing = Quat::from_rotation_y(yaw)
            * Quat::from_rotation_z(pitch)
            * Quat::from_rotation_x(self.bank);
        self.orientation = self.orientation.rotate_towards(facing, MAX_TURN * dt);
    }
}

/// The most hit-test samples a body takes.
const MAX_SAMPLES: usize = 4096;

/// The fastest a body turns, in radians a second: half a turn. Snapped round at once, a body
/// that starts to fall (or whose course passes straight up) swung its frame through the particles
/// about it, and the guard checks each particle's move in that frame along a straight line: for
/// one 40 units off, a chord of 80 through the body, every surface leaf under it tested (a
/// 30,000-triangle box took 17 s over one step).
const MAX_TURN: f32 = std::f32::consts::PI;

/// Seconds over which the bank follows the turn.
const BANK_EASING: f32 = 0.5;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{MeshSource, Model};

    fn boxed(tessellate: Option<f32>) -> ObjectSpec {
        ObjectSpec {
            mesh: MeshSource::Builtin { model: Model::Box },
            moving: false,
            tessellate,
            ..ObjectSpec::airplane("box", Vec3::ZERO, Vec3::ZERO)
        }
    }

    #[test]
    fn objects_share_one_budget() {
        let mesh = Arc::new(Model::Box.mesh());
        // Tessellated with edges of 0.5, each face's two triangles (longest edge 1.41) become
        // 2 x 3^2: 108 triangles for the box.
        let mut budget = Budget {
            triangles: 200,
            trees: Allowance::MAX,
        };
        Body::build(0, &boxed(Some(0.5)), &mesh, &mut budget, &mut |_| {}).unwrap();
        assert_eq!(budget.triangles, 92);
        let second = Body::build(1, &boxed(Some(0.5)), &mesh, &mut budget, &mut |_| {});
        assert!(matches!(
            second,
            Err(BodyError::Geometry {
                source: GeometryError::TooManyTriangles {
                    would_be: 108,
                    limit: 92
                },
                ..
            })
        ));
        let mut few_nodes = Budget {
            triangles: 1000,
            trees: Allowance {
                nodes: 8,
                pieces: MAX_PIECES,
            },
        };
        let tree = Body::build(0, &boxed(Some(0.5)), &mesh, &mut few_nodes, &mut |_| {});
        // A tree's jump table counts with its nodes: an allowance of exactly its nodes is short.
        let built = Octree::build(&mesh, &boxed(None).tree).unwrap();
        let mut exact = Budget {
            triangles: 1000,
            trees: Allowance {
                nodes: built.node_count(),
                pieces: MAX_PIECES,
            },
        };
        assert!(matches!(
            exact.charge(&built),
            Err(TreeError::TooManyNodes { .. })
        ));
        exact.trees.nodes = built.allowance_nodes();
        exact.charge(&built).unwrap();
        assert_eq!(exact.trees.nodes, 0);
        assert!(matches!(
            tree,
            Err(BodyError::Tree {
                source: TreeError::TooManyNodes { limit: 8 },
                ..
            })
        ));
    }
}
