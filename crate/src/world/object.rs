use crate::geometry::Pose;
use crate::tree::{Hit, Octree};
use glam::Vec3;

/// An object that carries an octree vector field: the tree is built once in the object's local
/// frame and moves with the object's pose. Queries take world-space points, move them into the
/// local frame, and turn the local repulsion back into world space.
#[derive(Clone, Debug)]
pub struct FieldObject {
    tree: Octree,
    world_from_local: Pose,
    local_from_world: Pose,
}

impl FieldObject {
    pub fn new(tree: Octree, world_from_local: Pose) -> Self {
        Self {
            tree,
            world_from_local,
            local_from_world: world_from_local.inverse(),
        }
    }

    pub fn tree(&self) -> &Octree {
        &self.tree
    }

    pub fn pose(&self) -> Pose {
        self.world_from_local
    }

    pub fn set_pose(&mut self, world_from_local: Pose) {
        self.world_from_local = world_from_local;
        self.local_from_world = world_from_local.inverse();
    }

    /// The repulsion at a world point (an acceleration); zero outside the surrounding volume.
    #[inline]
    pub fn force_at(&self, point_in_world: Vec3) -> Vec3 {
        let point_in_local = self.local_from_world.transform_point(point_in_world);
        match self.tree.leaf_at(point_in_local) {
            Some(leaf) => self.world_from_local.transform_vector(leaf.force()),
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
                .map(|p| to_local.transform_point(p)),
        );
        Hit {
            direction: self.world_from_local.transform_vector(hit.direction),
            ..hit
        }
    }
}
