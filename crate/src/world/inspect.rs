//! Forces that explain themselves: for a point, every field that acts there and why (the leaf of
//! each object's octree that holds it, the pieces its direction was averaged over, the uniform
//! fields, their sum, and where a particle released there goes); for a moving object, what its
//! hit test found. The inspector of the app draws these and nothing else. One question at a
//! time, off the per-step path.

use super::guard::Motion;
use super::mover::Mover;
use super::{FieldObject, Particles, World, integrate};
use crate::field::FieldKind;
use crate::geometry::Pose;
use crate::tree::{Cell, NodeView, Octree};
use glam::Vec3;
use serde::Serialize;

/// The most triangles an inspection lists for one leaf (a coarse empty leaf's parent can hold
/// thousands); the rest are counted.
pub const MAX_SHOWN_TRIANGLES: usize = 2048;

/// How long the path of a released particle is followed, in seconds of simulated time.
pub const PATH_SECONDS: f32 = 4.0;

/// A cell of a tree as the inspector draws it, in the tree's own frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct CellView {
    pub depth: u8,
    /// Pieces that overlap the cell: against N (`max_per_leaf`), why it was split or not.
    pub count: u32,
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub min: Vec3,
    pub size: f32,
    pub leaf: bool,
    pub surface: bool,
}

impl From<NodeView<Vec3>> for CellView {
    fn from(n: NodeView<Vec3>) -> Self {
        CellView {
            depth: n.cell.depth,
            count: n.count,
            min: n.bounds.min,
            size: n.bounds.size().x,
            leaf: n.leaf,
            surface: n.surface,
        }
    }
}

/// Where an object's frame is in the world.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct Placement {
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub position: Vec3,
    /// `[x, y, z, w]`.
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number, number]"))]
    pub rotation: glam::Quat,
}

impl From<Pose> for Placement {
    fn from(p: Pose) -> Self {
        Placement {
            position: p.translation,
            rotation: p.rotation,
        }
    }
}

/// One object's octree at the inspected point (paper section 3).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct TreeHere {
    /// The scene's index of the object, or `None` for the terrain.
    pub object: Option<u32>,
    pub name: String,
    pub world_from_local: Placement,
    pub max_per_leaf: u32,
    /// The leaf that holds the point.
    pub leaf: CellView,
    /// For an empty leaf, its parent: the cell whose pieces gave it its direction.
    pub parent: Option<CellView>,
    /// The leaf's repulsion, in world space: unit direction, magnitude, and the force.
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub direction: Vec3,
    pub magnitude: f32,
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub force: Vec3,
    /// The pieces whose normals were averaged for the direction (the leaf's own, or an empty
    /// leaf's parent's), as indices of the mesh the tree was built from.
    pub averaged_from: Vec<u32>,
    /// Those triangles in world space, 9 numbers each, the first `MAX_SHOWN_TRIANGLES`.
    #[cfg_attr(feature = "schema", ts(type = "Array<number>"))]
    pub triangles: Vec<f32>,
    /// How many of `averaged_from` are not in `triangles`.
    pub triangles_left_out: u32,
    /// The build around the point, level by level from the root to the leaf's depth: the cells
    /// next to the point's at each level, with their counts.
    pub levels: Vec<Vec<CellView>>,
}

/// A uniform field acting at the point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct FieldHere {
    /// Its index in the scene's `fields`.
    pub index: u32,
    pub kind: FieldKind,
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub acceleration: Vec3,
}

/// Everything that acts at a point.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct Inspection {
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub point: Vec3,
    /// Every object whose surrounding volume holds the point, the terrain first.
    pub trees: Vec<TreeHere>,
    pub fields: Vec<FieldHere>,
    /// The acceleration of a particle there: the fields' and the trees' forces together.
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub resultant: Vec3,
    /// Where a particle released there at rest goes, one point per step for `PATH_SECONDS`.
    #[cfg_attr(feature = "schema", ts(type = "Array<[number, number, number]>"))]
    pub path: Vec<Vec3>,
}

/// What one other object's octree made of a moving object's hit test.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct HitHere {
    pub object: Option<u32>,
    pub name: String,
    pub world_from_local: Placement,
    /// The samples (triangle centroids) inside that object's volume, in world space.
    #[cfg_attr(feature = "schema", ts(type = "Array<[number, number, number]>"))]
    pub samples: Vec<Vec3>,
    /// The leaves they fell in, each once, in that object's frame.
    pub leaves: Vec<CellView>,
    /// The greatest depth among them, whose magnitude the force takes (section 3).
    pub depth: u8,
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub force: Vec3,
}

/// What moves a moving object now.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct BodyInspection {
    pub object: u32,
    pub name: String,
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub position: Vec3,
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub velocity: Vec3,
    /// The objects whose volumes some of its samples are in.
    pub hits: Vec<HitHere>,
    pub fields: Vec<FieldHere>,
    /// Its own engine's push.
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub thrust: Vec3,
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub resultant: Vec3,
}

/// One tree's memory beside the dense grids it stands in for.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct TreeMemory {
    pub object: Option<u32>,
    pub name: String,
    /// What the tree keeps, its leaves' piece lists for the exact checks included. Byte counts
    /// are doubles, as JSON numbers are: a dense grid of the deepest tree allowed has 2^57 cells.
    pub tree_bytes: f64,
    /// A dense grid of `(direction, magnitude)` at the finest leaf's size: what represents the
    /// same field exactly.
    pub dense_finest_bytes: f64,
    /// A dense grid at the coarsest surface leaf's size: the same worst-case resolution at the
    /// surface as the tree.
    pub dense_same_error_bytes: f64,
    /// The depth of the finest leaf, and the edge of its cell in the tree's units: the cells of
    /// `dense_finest_bytes`.
    pub finest_depth: u8,
    pub finest_cell: f32,
    /// The depth of the coarsest leaf that holds surface, and its cell's edge: the cells of
    /// `dense_same_error_bytes`, whose worst error at the surface is the tree's.
    pub same_error_depth: u8,
    pub same_error_cell: f32,
}

impl World {
    fn named_trees(&self) -> impl Iterator<Item = (Option<u32>, &str, &FieldObject)> {
        std::iter::once((None, "Terrain", &self.objects[0])).chain(
            self.bodies
                .iter()
                .zip(&self.objects[1..])
                .map(|(b, o)| (Some(b.index as u32), b.name.as_str(), o)),
        )
    }

    fn fields_at(&self, point: Vec3) -> Vec<FieldHere> {
        self.scene
            .fields
            .iter()
            .enumerate()
            .filter(|(_, f)| {
                f.region
                    .is_none_or(|r| crate::geometry::Aabb::from(r).contains(point))
            })
            .map(|(i, f)| FieldHere {
                index: i as u32,
                kind: f.kind,
                acceleration: f.acceleration,
            })
            .collect()
    }

    /// Everything that acts at `point` (world space), explained.
    pub fn inspect(&self, point: Vec3) -> Inspection {
        let fields = self.fields_at(point);
        let mut resultant: Vec3 = fields.iter().map(|f| f.acceleration).sum();
        let mut trees = Vec::new();
        for (object, name, field) in self.named_trees() {
            let Some(here) = tree_here(object, name, field, point) else {
                continue;
            };
            resultant += here.force;
            trees.push(here);
        }
        Inspection {
            point,
            trees,
            fields,
            resultant,
            path: self.path_from(point),
        }
    }

    /// Where a particle released at rest at `point` goes, with the world's fields and objects
    /// as they are now (held still) and its step settings, the guard included: the probe of the
    /// teaching view, in 3D.
    pub fn path_from(&self, point: Vec3) -> Vec<Vec3> {
        let settings = self.scene.step;
        let h = settings.dt / settings.substeps as f32;
        let motions: Vec<Motion> = self.objects.iter().map(Motion::at_rest).collect();
        let mover = Mover {
            ground: &self.terrain,
            objects: &self.objects,
            fields: &self.fields,
            motions: &motions,
            h,
            damping: integrate::damping(settings.drag, h),
        };
        let mut particle = Particles::at(point);
        let mut chunks = Vec::new();
        let steps = (PATH_SECONDS / settings.dt).ceil() as usize;
        let mut path = vec![point];
        for _ in 0..steps {
            for _ in 0..settings.substeps {
                mover.run_with(settings.guard, &mut particle, &mut chunks);
            }
            path.push(particle.positions[0]);
        }
        path
    }

    /// What moves body `i` (of `bodies()`) now: the paper's hit test of its samples against
    /// every other object, its engine and the uniform fields. `None` for an index that is not a
    /// body.
    pub fn inspect_body(&self, i: usize) -> Option<BodyInspection> {
        let body = self.bodies.get(i)?;
        let mut samples_in_world = Vec::new();
        body.samples_in_world(&mut samples_in_world);
        let fields = self.fields_at(body.position);
        let thrust = body.thrust();
        let mut resultant = fields.iter().map(|f| f.acceleration).sum::<Vec3>() + thrust;
        let mut hits = Vec::new();
        for (k, (object, name, field)) in self.named_trees().enumerate() {
            if k == i + 1 {
                continue;
            }
            let hit = field.hit_test(samples_in_world.iter().copied());
            if hit.hits == 0 {
                continue;
            }
            let tree = field.tree();
            let mut inside = Vec::new();
            let mut leaves: Vec<CellView> = Vec::new();
            for &s in &samples_in_world {
                let Some(leaf) = tree.leaf_node_at(field.to_local(s)) else {
                    continue;
                };
                inside.push(s);
                let view = CellView::from(leaf);
                if !leaves.contains(&view) {
                    leaves.push(view);
                }
            }
            resultant += hit.force();
            hits.push(HitHere {
                object,
                name: name.to_string(),
                world_from_local: field.pose().into(),
                samples: inside,
                leaves,
                depth: hit.depth,
                force: hit.force(),
            });
        }
        Some(BodyInspection {
            object: body.index as u32,
            name: body.name.clone(),
            position: body.position,
            velocity: body.velocity,
            hits,
            fields,
            thrust,
            resultant,
        })
    }

    /// Every tree's memory beside the dense grids it stands in for, the terrain first.
    pub fn memory(&self) -> Vec<TreeMemory> {
        self.named_trees()
            .map(|(object, name, field)| {
                let tree: &Octree = field.tree();
                let finest_depth = tree.depth();
                let same_error_depth = tree.shallowest_surface_depth();
                TreeMemory {
                    object,
                    name: name.to_string(),
                    tree_bytes: tree.memory_bytes() as f64,
                    dense_finest_bytes: tree.dense_grid_bytes_at(finest_depth) as f64,
                    dense_same_error_bytes: tree.dense_grid_bytes_at(same_error_depth) as f64,
                    finest_depth,
                    finest_cell: tree.cell_size(finest_depth),
                    same_error_depth,
                    same_error_cell: tree.cell_size(same_error_depth),
                }
            })
            .collect()
    }
}

/// The pieces whose normals gave `cell` its direction: from the leaves' lists, or for a tree
/// that keeps none (the terrain's, `Lists::CountsOnly`) by brute force over its
/// mesh, about a millisecond for the benchmark's 130,050 triangles.
fn pieces_under(field: &FieldObject, cell: Cell) -> Vec<u32> {
    let tree = field.tree();
    if tree.lists_pieces() {
        return tree.pieces_under(cell);
    }
    let pieces = tree.pieces_in(cell, field.mesh().triangles());
    pieces.into_iter().map(|i| i as u32).collect()
}

/// One object's tree at a world point, if its volume holds it.
fn tree_here(
    object: Option<u32>,
    name: &str,
    field: &FieldObject,
    point: Vec3,
) -> Option<TreeHere> {
    let tree = field.tree();
    let point_in_local = field.to_local(point);
    let (leaf, _) = tree.locate_leaf(point_in_local)?;
    let node = tree.leaf_node_at(point_in_local)?;
    let parent = (!node.surface)
        .then(|| node.cell.parent().and_then(|c| tree.node(c)))
        .flatten();
    let averaged_from = pieces_under(field, parent.map_or(node.cell, |p| p.cell));
    let world_from_local = field.pose();
    let mut triangles = Vec::new();
    for &i in averaged_from.iter().take(MAX_SHOWN_TRIANGLES) {
        for corner in field.mesh().triangle(i as usize).0 {
            triangles.extend(world_from_local.transform_point(corner).to_array());
        }
    }
    let direction = field.to_world_vector(leaf.direction);
    Some(TreeHere {
        object,
        name: name.to_string(),
        world_from_local: world_from_local.into(),
        max_per_leaf: tree.params().max_per_leaf,
        leaf: node.into(),
        parent: parent.map(CellView::from),
        direction,
        magnitude: leaf.magnitude,
        force: direction * leaf.magnitude,
        triangles_left_out: averaged_from.len().saturating_sub(MAX_SHOWN_TRIANGLES) as u32,
        averaged_from,
        triangles,
        levels: (1..=node.cell.depth)
            .map(|d| {
                tree.nodes_around(point_in_local, d)
                    .into_iter()
                    .map(CellView::from)
                    .collect()
            })
            .collect(),
    })
}
