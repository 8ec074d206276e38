use crate::geometry::Pose;
use crate::tree::{Hit, Octree};
use glam::{Affine3A, Mat3A, Vec3};
use std::sync::Arc;

/// An object that carries an octree vector field: the tree is built once in the object's local
/// frame and moves with the object's pose. Queries take world-space points, move them into the
/// local frame, and turn the local repulsion back into world space.
#[derive(Clone, Debug)]
pub struct FieldObject {
    /// Shared, so that a world can be rebuilt around objects that did not change.
    tree: Arc<Octree>,
    world_from_local: Pose,
    /// The pose as matrices, for the per-particle path: a SIMD multiply-add each way instead of
    /// two quaternion products.
    local_from_world: Affine3A,
    rotation: Mat3A,
    /// At rest in the world frame (the terrain): queries skip the transforms.
    unmoved: bool,
}

impl FieldObject {
    pub fn new(tree: Octree, world_from_local: Pose) -> Self {
        let mut object = Self {
            tree: Arc::new(tree),
            world_from_local,
            local_from_world: Affine3A::IDENTITY,
            rotation: Mat3A::IDENTITY,
            unmoved: true,
        };
        object.set_pose(world_from_local);
        object
    }

    pub fn tree(&self) -> &Octree {
        &self.tree
    }

    pub fn pose(&self) -> Pose {
        self.world_from_local
    }

    pub fn set_pose(&mut self, world_from_local: Pose) {
        let inverse = world_from_local.inverse();
        self.world_from_local = world_from_local;
        self.local_from_world =
            Affine3A::from_rotation_translation(inverse.rotation, inverse.translation);
        self.rotation = Mat3A::from_quat(world_from_local.rotation);
        self.unmoved = world_from_local == Pose::IDENTITY;
    }

    /// The repulsion at a world point (an acceleration); zero outside the surrounding volume.
    #[inline]
    pub fn force_at(&self, point_in_world: Vec3) -> Vec3 {
        if self.unmoved {
            return self
                .tree
                .leaf_at(point_in_world)
                .map_or(Vec3::ZERO, |l| l.force());
        }
        let point_in_local = self.local_from_world.transform_point3(point_in_world);
        match self.tree.leaf_at(point_in_local) {
            Some(leaf) => self.rotation * leaf.force(),
            None => Vec3::ZERO,
        }
    }

    /// The paper's hit test of another object's triangle centroids, given in world space; the
    /// resultant direction comes back in world space.
    pub fn hit_test(&self, centroids_in_world: impl IntoIterator<Item = Vec3>) -> Hit<Vec3> {
        let to_local = self.local_from_world;
        let hit = self.tree.hit_test(
            centroids_in_world
                .into_iter()
                .map(|p| to_local.transform_point3(p)),
        );
        Hit {
            direction: self.rotation * hit.direction,
            ..hit
        }
    }
}
