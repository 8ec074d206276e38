use crate::geometry::{
    Aabb, Entry, Mesh, Pose, Triangle, ray_hits, segment_enters, triangles_intersect,
};
use crate::tree::{Hit, Located, Octree};
use glam::{Affine3A, Mat3A, Vec3};
use std::ops::ControlFlow;
use std::sync::Arc;

/// An object that carries an octree vector field: the tree is built once in the object's local
/// frame and moves with the object's pose. Queries take world-space points, move them into the
/// local frame, and turn the local repulsion back into world space. Beside the field, the mesh
/// the tree was built from answers the exact questions the field cannot (`first_entry`,
/// `first_contact`, `contains`), each looking only at the triangles its surface leaves list.
#[derive(Clone, Debug)]
pub struct FieldObject {
    /// Shared, so that a world can be rebuilt around objects that did not change.
    tree: Arc<Octree>,
    /// The mesh the tree was built from (tessellated, when the scene asks for it), in the local
    /// frame: the leaves' piece lists are indices of its triangles.
    mesh: Arc<Mesh>,
    world_from_local: Pose,
    /// The pose as matrices, for the per-particle path: a SIMD multiply-add each way instead of
    /// two quaternion products.
    local_from_world: Affine3A,
    rotation: Mat3A,
    /// At rest in the world frame (the terrain): queries skip the transforms.
    unmoved: bool,
}

/// A hair of slack around the boxes of the exact queries, relative to the volume's size, so that
/// a point the rounding put on the wrong side of a cell face still finds the leaf beyond it.
const BOX_SLACK: f32 = 1e-5;

/// The ray of `contains`: nearly straight up, so the leaves it passes are a thin column, and
/// skewed a little, so it does not run along the edges of axis-aligned models.
const CONTAINS_RAY: Vec3 = Vec3::new(0.012_298_4, 0.999_658_6, 0.023_086_5);

impl FieldObject {
    /// The field of `tree`, built from `mesh`, at `world_from_local`.
    pub fn new(tree: Octree, mesh: Arc<Mesh>, world_from_local: Pose) -> Self {
        let mut object = Self {
            tree: Arc::new(tree),
            mesh,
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

    /// The mesh the tree was built from, in the local frame.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    pub fn pose(&self) -> Pose {
        self.world_from_local
    }

    pub(crate) fn local_from_world(&self) -> Affine3A {
        self.local_from_world
    }

    pub fn set_pose(&mut self, world_from_local: Pose) {
        let inverse = world_from_local.inverse();
        self.world_from_local = world_from_local;
        self.local_from_world =
            Affine3A::from_rotation_translation(inverse.rotation, inverse.translation);
        self.rotation = Mat3A::from_quat(world_from_local.rotation);
        self.unmoved = world_from_local == Pose::IDENTITY;
    }

    #[inline(always)]
    pub(crate) fn to_local(&self, point_in_world: Vec3) -> Vec3 {
        if self.unmoved {
            point_in_world
        } else {
            self.local_from_world.transform_point3(point_in_world)
        }
    }

    /// A direction of the local frame in world space.
    #[inline(always)]
    pub(crate) fn to_world_vector(&self, vector_in_local: Vec3) -> Vec3 {
        if self.unmoved {
            vector_in_local
        } else {
            self.rotation * vector_in_local
        }
    }

    /// The repulsion at a world point (an acceleration); zero outside the surrounding volume.
    #[inline]
    pub fn force_at(&self, point_in_world: Vec3) -> Vec3 {
        self.located_force(point_in_world).0
    }

    /// The repulsion at a world point and where in the tree the point is, for the guard's
    /// shortcut (`Octree::in_same_leaf`): `None` outside the surrounding volume.
    #[inline(always)]
    pub(crate) fn located_force(&self, point_in_world: Vec3) -> (Vec3, Option<Located<Vec3>>) {
        match self.tree.locate_leaf(self.to_local(point_in_world)) {
            Some(at) => (self.to_world_vector(at.leaf.force()), Some(at)),
            None => (Vec3::ZERO, None),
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

    /// The box around some local points, grown by the slack, if it reaches the pieces at all.
    fn query_box(&self, points: &[Vec3]) -> Option<Aabb<Vec3>> {
        let b = Aabb::of_points(points.iter().copied())?;
        let slack = Vec3::splat(BOX_SLACK * self.tree.volume().size);
        let b = Aabb::new(b.min - slack, b.max + slack);
        b.overlaps(&self.tree.piece_bounds()).then_some(b)
    }

    /// Where the local segment `from -> to` first enters the object's surface through a
    /// triangle's front (`geometry::segment_enters`), among the triangles of the surface leaves
    /// its box reaches.
    pub fn first_entry(&self, from_in_local: Vec3, to_in_local: Vec3) -> Option<Entry> {
        let bounds = self.query_box(&[from_in_local, to_in_local])?;
        let mut first: Option<Entry> = None;
        let _ = self.tree.for_each_surface_leaf_in(&bounds, |pieces| {
            for &i in pieces {
                let t = self.mesh.triangle(i as usize);
                if let Some(e) = segment_enters(&t, from_in_local, to_in_local)
                    && first.is_none_or(|f| e.at < f.at)
                {
                    first = Some(e);
                }
            }
            ControlFlow::Continue(())
        });
        first
    }

    /// The unit normal (local) of a triangle of the object's surface that one of `triangles`
    /// (local) touches, if any touches.
    pub fn first_contact(&self, triangles_in_local: &[Triangle]) -> Option<Vec3> {
        let mut found = None;
        for t in triangles_in_local {
            let Some(bounds) = self.query_box(&t.0) else {
                continue;
            };
            let _ = self.tree.for_each_surface_leaf_in(&bounds, |pieces| {
                for &i in pieces {
                    let surface = self.mesh.triangle(i as usize);
                    if triangles_intersect(t, &surface) {
                        found = Some(surface.cross().normalize_or_zero());
                        return ControlFlow::Break(());
                    }
                }
                ControlFlow::Continue(())
            });
            if found.is_some() {
                break;
            }
        }
        found
    }

    /// Whether a local point is inside the object's closed mesh: the parity of the triangles a
    /// ray from it crosses, looking only at the leaves along the ray. `seen` is scratch space
    /// (a triangle listed by several leaves is counted once).
    pub fn contains(&self, point_in_local: Vec3, seen: &mut Vec<u32>) -> bool {
        let pieces = self.tree.piece_bounds();
        if !pieces.contains(point_in_local) {
            return false;
        }
        let reach = (pieces.max.y - point_in_local.y) / CONTAINS_RAY.y;
        let Some(bounds) = self.query_box(&[point_in_local, point_in_local + CONTAINS_RAY * reach])
        else {
            return false;
        };
        seen.clear();
        let _ = self.tree.for_each_surface_leaf_in(&bounds, |leaf| {
            seen.extend_from_slice(leaf);
            ControlFlow::Continue(())
        });
        seen.sort_unstable();
        seen.dedup();
        let crossings = seen
            .iter()
            .filter(|&&i| {
                ray_hits(
                    point_in_local,
                    CONTAINS_RAY,
                    &self.mesh.triangle(i as usize),
                )
            })
            .count();
        crossings % 2 == 1
    }
}
