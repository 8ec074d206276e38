use super::Work;
use super::guard::BOX_SLACK;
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
    /// Each triangle's plane, `[normal, normal · corner]`: the guard's first test of a
    /// triangle, that a segment ends in front of it, in one load instead of three.
    planes: Arc<[[f32; 4]]>,
    world_from_local: Pose,
    /// The pose as matrices, for the per-particle path: a SIMD multiply-add each way instead of
    /// two quaternion products.
    local_from_world: Affine3A,
    rotation: Mat3A,
    /// At rest in the world frame (the terrain): queries skip the transforms.
    unmoved: bool,
}

/// The ray of `contains`: nearly straight up, so the leaves it passes are a thin column, and
/// skewed a little, so it does not run along the edges of axis-aligned models.
const CONTAINS_RAY: Vec3 = Vec3::new(0.012_298_4, 0.999_658_6, 0.023_086_5);

impl FieldObject {
    /// The field of `tree`, built from `mesh`, at `world_from_local`.
    pub fn new(tree: Octree, mesh: Arc<Mesh>, world_from_local: Pose) -> Self {
        let planes = mesh
            .triangles()
            .map(|t| {
                let n = t.cross().normalize_or_zero();
                [n.x, n.y, n.z, n.dot(t.0[0])]
            })
            .collect();
        let mut object = Self {
            tree: Arc::new(tree),
            mesh,
            planes,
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

    /// `triangles_in_world` in this object's frame, into `out`, for the exact contact tests.
    pub(crate) fn triangles_to_local(
        &self,
        triangles_in_world: &[Triangle],
        out: &mut Vec<Triangle>,
    ) {
        let local_from_world = self.local_from_world;
        out.clear();
        out.extend(
            triangles_in_world
                .iter()
                .map(|t| Triangle(t.0.map(|p| local_from_world.transform_point3(p)))),
        );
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
        match self.tree.leaf_at(self.to_local(point_in_world)) {
            Some(leaf) => self.to_world_vector(leaf.force()),
            None => Vec3::ZERO,
        }
    }

    /// The repulsion at a world point and where in the tree the point is, for the guard's
    /// shortcut (`Octree::in_same_leaf`).
    #[inline(always)]
    pub(crate) fn located_force(&self, point_in_world: Vec3) -> (Vec3, Located) {
        match self.tree.locate_leaf(self.to_local(point_in_world)) {
            Some((leaf, at)) => (self.to_world_vector(leaf.force()), at),
            None => (Vec3::ZERO, Located::OUTSIDE),
        }
    }

    /// Where in the tree a world point is, without its force (the guard's exact check, after
    /// the field's pass).
    pub(crate) fn located(&self, point_in_world: Vec3) -> Located {
        self.tree
            .locate_leaf(self.to_local(point_in_world))
            .map_or(Located::OUTSIDE, |(_, at)| at)
    }

    /// The paper's hit test of another object's triangle centroids, given in world space; the
    /// resultant direction comes back in world space.
    pub fn hit_test(&self, centroids_in_world: impl IntoIterator<Item = Vec3>) -> Hit<Vec3> {
        let local_from_world = self.local_from_world;
        let hit = self.tree.hit_test(
            centroids_in_world
                .into_iter()
                .map(|p| local_from_world.transform_point3(p)),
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
            first = self.earliest(first, pieces, from_in_local, to_in_local);
            ControlFlow::Continue(())
        });
        first
    }

    /// As `first_entry`, for a segment whose start is known to lie in the leaf `start`: when the
    /// segment stays in that leaf, or passes straight from it into the leaf of its end, only
    /// those leaves' triangles can be crossed (none, if they are empty), so most segments are
    /// settled without a search of the tree.
    #[inline]
    pub(crate) fn first_entry_from(
        &self,
        start: &Located,
        from_in_local: Vec3,
        to_in_local: Vec3,
    ) -> Option<Entry> {
        let tree = &*self.tree;
        if tree.in_same_leaf(start, to_in_local) {
            return self.earliest(None, tree.pieces_at(start), from_in_local, to_in_local);
        }
        let Some((_, end)) = tree.locate_leaf(to_in_local) else {
            return self.first_entry(from_in_local, to_in_local);
        };
        let exit = exit_point(&tree.leaf_bounds(start), from_in_local, to_in_local);
        if !tree.leaf_bounds(&end).contains(exit) {
            return self.first_entry(from_in_local, to_in_local);
        }
        let first = self.earliest(None, tree.pieces_at(start), from_in_local, to_in_local);
        self.earliest(first, tree.pieces_at(&end), from_in_local, to_in_local)
    }

    /// How far past a triangle's edge a segment in this object's frame still enters it: the
    /// rounding of a point carried from the world into the frame, forty times over (`f32` keeps
    /// about seven digits of the larger of the frame's offset and the object's size).
    pub(crate) fn edge_slack(&self) -> f32 {
        let reach = self.world_from_local.translation.abs().max_element() + self.tree.volume().size;
        40.0 * f32::EPSILON * reach
    }

    /// The earlier of `first` and the first entry into one of `pieces`.
    #[inline]
    fn earliest(
        &self,
        mut first: Option<Entry>,
        pieces: &[u32],
        from: Vec3,
        to: Vec3,
    ) -> Option<Entry> {
        let slack = self.edge_slack();
        for &i in pieces {
            let [x, y, z, offset] = self.planes[i as usize];
            let ahead = x * to.x + y * to.y + z * to.z;
            // In front of the plane by more than its rounding: not entered. The exact test
            // decides the rest.
            if ahead - offset > 4.0 * f32::EPSILON * (offset.abs() + ahead.abs()) {
                continue;
            }
            if let Some(e) = segment_enters(&self.mesh.triangle(i as usize), from, to, slack)
                && first.is_none_or(|f| e.at < f.at)
            {
                first = Some(e);
            }
        }
        first
    }

    /// The unit normal (local) of a triangle of the object's surface that one of `triangles`
    /// (local) touches, if any touches.
    pub fn first_contact(&self, triangles_in_local: &[Triangle]) -> Option<Vec3> {
        self.first_contact_within(triangles_in_local, &mut Work::new(u64::MAX))
            .flatten()
    }

    /// As `first_contact`, taking a unit of `work` for each surface triangle tested; `None`
    /// when the work ran out before the answer was known.
    pub fn first_contact_within(
        &self,
        triangles_in_local: &[Triangle],
        work: &mut Work,
    ) -> Option<Option<Vec3>> {
        let mut found = None;
        for t in triangles_in_local {
            let Some(bounds) = self.query_box(&t.0) else {
                continue;
            };
            let flow = self.tree.for_each_surface_leaf_in(&bounds, |pieces| {
                if !work.take(pieces.len() as u64) {
                    return ControlFlow::Break(());
                }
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
            if flow.is_break() {
                return None;
            }
        }
        Some(found)
    }

    /// Whether a local point is inside the object's closed mesh: the parity of the triangles a
    /// ray from it crosses, looking only at the leaves along the ray. `seen` is scratch space
    /// (a triangle listed by several leaves is counted once).
    pub fn contains(&self, point_in_local: Vec3, seen: &mut Vec<u32>) -> bool {
        self.contains_within(point_in_local, seen, &mut Work::new(u64::MAX))
            .unwrap_or(false)
    }

    /// As `contains`, taking a unit of `work` for each triangle the ray's leaves list; `None`
    /// when the work ran out before the answer was known.
    pub fn contains_within(
        &self,
        point_in_local: Vec3,
        seen: &mut Vec<u32>,
        work: &mut Work,
    ) -> Option<bool> {
        let pieces = self.tree.piece_bounds();
        if !pieces.contains(point_in_local) {
            return Some(false);
        }
        let reach = (pieces.max.y - point_in_local.y) / CONTAINS_RAY.y;
        let Some(bounds) = self.query_box(&[point_in_local, point_in_local + CONTAINS_RAY * reach])
        else {
            return Some(false);
        };
        seen.clear();
        let flow = self.tree.for_each_surface_leaf_in(&bounds, |leaf| {
            if !work.take(leaf.len() as u64) {
                return ControlFlow::Break(());
            }
            seen.extend_from_slice(leaf);
            ControlFlow::Continue(())
        });
        if flow.is_break() {
            return None;
        }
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
        Some(crossings % 2 == 1)
    }
}

/// Where the segment `from -> to`, which starts inside the box `cell`, leaves it (its end, if it
/// does not): the slab method, one axis at a time.
fn exit_point(cell: &Aabb<Vec3>, from: Vec3, to: Vec3) -> Vec3 {
    let d = to - from;
    let mut t = 1.0f32;
    for a in 0..3 {
        let wall = if d[a] > 0.0 {
            cell.max[a]
        } else if d[a] < 0.0 {
            cell.min[a]
        } else {
            continue;
        };
        t = t.min(((wall - from[a]) / d[a]).max(0.0));
    }
    from + d * t
}
