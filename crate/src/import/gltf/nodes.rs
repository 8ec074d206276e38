//! The node tree: each node's local transform (matrix, or translation, rotation and scale),
//! and every use of a mesh by a node with its world transform (instancing).

use super::missing;
use crate::import::ImportError;
use ::gltf::json::{self, Root};
use glam::{Mat4, Quat, Vec3, Vec4};

/// One use of a mesh by a node.
pub(super) struct Instance {
    pub(super) mesh: usize,
    pub(super) world_from_local: Mat4,
}

/// Walks the scene's node trees with an explicit stack (a hostile file may nest nodes a million
/// deep), composing transforms on the way down. A node met twice means the hierarchy is not a
/// tree, as the specification requires; refusing it also stops cycles and the exponential
/// blow-up of a node shared down a chain.
pub(super) fn instances(root: &Root) -> Result<Vec<Instance>, ImportError> {
    let scene_roots: Vec<usize> = match root.scene {
        Some(scene) => root
            .scenes
            .get(scene.value())
            .ok_or_else(|| missing(format!("the default scene {scene} does not exist")))?
            .nodes
            .iter()
            .map(|n| n.value())
            .collect(),
        None => match root.scenes.first() {
            Some(scene) => scene.nodes.iter().map(|n| n.value()).collect(),
            None => {
                let mut is_child = vec![false; root.nodes.len()];
                for child in root.nodes.iter().flat_map(|n| n.children.iter().flatten()) {
                    if let Some(flag) = is_child.get_mut(child.value()) {
                        *flag = true;
                    }
                }
                (0..root.nodes.len())
                    .filter(|&n| is_child.get(n) == Some(&false))
                    .collect()
            }
        },
    };
    let mut seen = vec![false; root.nodes.len()];
    let mut stack: Vec<(usize, Mat4)> = scene_roots
        .into_iter()
        .rev()
        .map(|n| (n, Mat4::IDENTITY))
        .collect();
    let mut instances = Vec::new();
    while let Some((index, world_from_parent)) = stack.pop() {
        let (Some(node), Some(seen)) = (root.nodes.get(index), seen.get_mut(index)) else {
            return Err(missing(format!("node {index} does not exist")));
        };
        if *seen {
            return Err(ImportError::BadNodes(format!(
                "node {index} appears twice in the scene"
            )));
        }
        *seen = true;
        let world_from_local = world_from_parent * local_transform(node, index)?;
        if let Some(mesh) = node.mesh {
            if root.meshes.get(mesh.value()).is_none() {
                return Err(missing(format!(
                    "node {index} refers to mesh {mesh}, which does not exist"
                )));
            }
            instances.push(Instance {
                mesh: mesh.value(),
                world_from_local,
            });
        }
        for child in node.children.iter().flatten().rev() {
            stack.push((child.value(), world_from_local));
        }
    }
    Ok(instances)
}

/// The node's `parent_from_node` transform: its `matrix` (column-major, as glam stores it), else
/// translation * rotation * scale. The rotation is normalised here, since exporters round it.
fn local_transform(node: &json::Node, index: usize) -> Result<Mat4, ImportError> {
    let bad = || ImportError::NonFinite(format!("the transform of node {index}"));
    let transform = match node.matrix {
        Some(columns) => Mat4::from_cols_array(&columns),
        None => {
            let rotation = node.rotation.map_or(Vec4::W, |q| Vec4::from_array(q.0));
            let length = rotation.length();
            if !length.is_finite() {
                return Err(bad());
            }
            // Finite but no rotation at all: every number of it is finite, so it is not said
            // to be one that is not.
            if length == 0.0 {
                return Err(ImportError::BadJson(format!(
                    "the rotation of node {index} is (0, 0, 0, 0): a rotation is a unit quaternion (x, y, z, w)"
                )));
            }
            Mat4::from_scale_rotation_translation(
                node.scale.map_or(Vec3::ONE, Vec3::from_array),
                Quat::from_vec4(rotation / length),
                node.translation.map_or(Vec3::ZERO, Vec3::from_array),
            )
        }
    };
    if transform.is_finite() {
        Ok(transform)
    } else {
        Err(bad())
    }
}
