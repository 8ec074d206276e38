//! Objects in a scene: meshes with their own octree fields, at rest or moving (paper section 4:
//! "animation and collision avoidance for any number of objects").

use super::Model;
use crate::tree::TreeParams;
use glam::{Quat, Vec3};
use serde::{Deserialize, Serialize};

#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    /// Shown in the interface.
    pub name: String,
    pub mesh: MeshSource,
    /// A moving object is pushed by the uniform fields and, through the hit test, by every other
    /// object's field; a static one only pushes.
    pub moving: bool,
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub position: Vec3,
    /// A unit quaternion, `[x, y, z, w]`. A moving object's orientation follows its velocity.
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number, number]"))]
    pub rotation: Quat,
    /// Uniform scale of the mesh.
    pub scale: f32,
    /// The starting velocity of a moving object.
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub velocity: Vec3,
    /// A moving object's own engine: an acceleration along its velocity. The paper's airplane
    /// has none and is pushed by a driving field; objects on crossing courses need their own.
    pub thrust: f32,
    /// The object's own octree field, built once in its own frame.
    pub tree: TreeParams,
    /// The paper's optional tessellation before the tree is built: the longest edge wanted.
    pub tessellate: Option<f32>,
}

/// Where an object's mesh comes from. An imported mesh cannot ride in a scene's JSON: the scene
/// names it, and the running engine holds its triangles (`world::MeshLibrary`).
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
// ts-rs cannot read this attribute on an enum and warns; it changes nothing in the types.
#[cfg_attr(not(feature = "schema"), serde(deny_unknown_fields))]
pub enum MeshSource {
    Builtin {
        model: Model,
    },
    /// A glTF the user brought; `url` is where it came from, when it came from one.
    Imported {
        name: String,
        url: Option<String>,
    },
}

impl ObjectSpec {
    /// An airplane (Figure 5) at `position`, flying at `velocity`, with a small field of its own.
    pub fn airplane(name: &str, position: Vec3, velocity: Vec3) -> Self {
        Self {
            name: name.to_string(),
            mesh: MeshSource::Builtin {
                model: Model::Airplane,
            },
            moving: true,
            position,
            rotation: Quat::IDENTITY,
            scale: 1.0,
            velocity,
            thrust: 0.0,
            tree: TreeParams {
                max_per_leaf: 4,
                max_depth: 6,
                dead_space: 2.5,
                ..TreeParams::default()
            },
            tessellate: Some(0.6),
        }
    }
}
