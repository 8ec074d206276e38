//! Objects with fields of their own (paper section 3: "objects in the scene are placed in their
//! individual surrounding volumes"). Each has a mesh and an octree built once in its own frame;
//! a moving one is pushed by the uniform fields and by the hit test of its triangle centroids
//! against every other object's octree, and its orientation follows its velocity.

use super::FieldObject;
use crate::geometry::{GeometryError, Mesh, Pose, Triangle};
use crate::scene::ObjectSpec;
use crate::scene::limits::MAX_TRIANGLES;
use crate::tree::{Octree, TreeError};
use glam::{Quat, Vec3};
use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum BodyError {
    #[error("object `{name}`: {source}")]
    Geometry { name: String, source: GeometryError },
    #[error("object `{name}`'s field: {source}")]
    Tree { name: String, source: TreeError },
}

#[derive(Clone, Debug)]
pub struct Body {
    pub name: String,
    pub moving: bool,
    thrust: f32,
    /// The mesh in the body's own frame, scaled.
    mesh: Mesh,
    /// Where the hit test samples the body: its triangle centroids, in its own frame (after the
    /// paper's optional tessellation, when the scene asks for it, so they cover it evenly).
    samples: Vec<Vec3>,
    pub position: Vec3,
    pub velocity: Vec3,
    pub orientation: Quat,
    /// The current bank angle, radians, positive rolling the right wing down.
    bank: f32,
}

impl Body {
    /// The body and its field object, from a spec and its (unscaled) mesh.
    pub fn build(
        spec: &ObjectSpec,
        mesh: &Mesh,
        progress: &mut dyn FnMut(f32),
    ) -> Result<(Body, FieldObject), BodyError> {
        let geometry = |source| BodyError::Geometry {
            name: spec.name.clone(),
            source,
        };
        let scaled: Vec<Vec3> = mesh.positions().iter().map(|p| *p * spec.scale).collect();
        let mesh = Mesh::new(scaled, mesh.indices().to_vec()).map_err(geometry)?;
        let field_mesh = match spec.tessellate {
            Some(edge) => mesh.tessellate(edge, MAX_TRIANGLES).map_err(geometry)?,
            None => mesh.clone(),
        };
        let tree =
            Octree::build_with_progress(&field_mesh, &spec.tree, progress).map_err(|source| {
                BodyError::Tree {
                    name: spec.name.clone(),
                    source,
                }
            })?;
        let pose = Pose::new(spec.rotation, spec.position);
        // Every centroid, as the paper samples an object, up to a cap: a million-triangle model
        // is sampled at evenly spaced triangles instead, so that moving it stays cheap.
        let stride = field_mesh.triangle_count().div_ceil(MAX_SAMPLES);
        let body = Body {
            name: spec.name.clone(),
            moving: spec.moving,
            thrust: spec.thrust,
            samples: field_mesh.centroids().step_by(stride).collect(),
            mesh,
            position: spec.position,
            velocity: if spec.moving {
                spec.velocity
            } else {
                Vec3::ZERO
            },
            orientation: pose.rotation,
            bank: 0.0,
        };
        Ok((body, FieldObject::new(tree, pose)))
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
        let pose = self.pose();
        out.clear();
        out.extend(self.samples.iter().map(|p| pose.transform_point(*p)));
    }

    /// The mesh's triangles in world space.
    pub fn triangles_in_world(&self) -> Vec<Triangle> {
        let pose = self.pose();
        self.mesh
            .triangles()
            .map(|t| Triangle(t.0.map(|p| pose.transform_point(p))))
            .collect()
    }

    /// Turns the body to face its velocity, banked into turns. As the paper says of its
    /// airplane, "orientation of the airplane is not determined by the collision avoidance
    /// scheme, but is handled outside of that subsystem": nothing here changes the motion.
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
        self.orientation = Quat::from_rotation_y(yaw)
            * Quat::from_rotation_z(pitch)
            * Quat::from_rotation_x(self.bank);
    }
}

/// The most hit-test samples a body takes.
const MAX_SAMPLES: usize = 4096;

/// Seconds over which the bank follows the turn.
const BANK_EASING: f32 = 0.5;
