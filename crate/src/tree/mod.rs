//! The N-objects tree of the paper's section 3, one implementation for both dimensions: the
//! octree over a triangle mesh and the quadtree over a polyline (the paper's 2D Figures 1-3).
//!
//! - `build`: the surrounding volume is split until no cell holds more than N pieces;
//! - `forces`: each leaf's repulsion direction and magnitude;
//! - `query`: `leaf_at`, `hit_test` and the enumeration of leaves.

mod build;
mod explain;
mod forces;
mod jump;
mod layout;
mod query;
mod runs;

pub use build::Lists;
pub use explain::NodeView;
pub use query::{Descent, Hit, KnownLeaf, Leaf, LeafInfo, LeafKeeper, Located, NodeInfo};

use crate::geometry::{Aabb, Mesh, Polyline, Primitive, Segment, Triangle, Vector};
use glam::Vec2;
use serde::{Deserialize, Serialize};
use std::borrow::Borrow;
use std::marker::PhantomData;
use thiserror::Error;

/// The deepest tree allowed. Cell coordinates are integers with `MAX_DEPTH - 1` bits, and an
/// `f32` position resolves no finer than about 2^-20 of the volume anyway.
pub const MAX_DEPTH: u8 = 20;

/// The most nodes a scene's trees may have together, the cells of their jump tables counted as
/// nodes (with their piece ranges and the internal nodes' counts, about 136 MiB): past it the
/// build stops with an error rather than exhausting a browser tab.
pub const MAX_NODES: usize = 1 << 24;

/// The most entries the surface leaves' piece lists (`layout`) of a scene's trees may have
/// together (128 MiB). A piece is listed once per leaf it overlaps: about three times per
/// triangle on the benchmark terrain.
pub const MAX_PIECES: usize = 1 << 25;

/// What one build may make at most: the part of the scene's allowance still free.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Allowance {
    pub nodes: usize,
    pub pieces: usize,
}

impl Allowance {
    pub const MAX: Self = Self {
        nodes: MAX_NODES,
        pieces: MAX_PIECES,
    };
}

/// How the tree is split and how strong its field is (paper section 3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct TreeParams {
    /// N of the N-objects tree: a cell with more pieces than this is split.
    pub max_per_leaf: u32,
    /// The deepest level; the root is depth 1. Cells at this depth are leaves whatever they hold.
    pub max_depth: u8,
    /// The user-set "dead space" between the object's bounds and the faces of the surrounding cube.
    pub dead_space: f32,
    /// Magnitude per level of depth: a leaf at depth `d` has magnitude `strength * d`.
    pub strength: f32,
    /// Extra factor in leaves that hold surface; the paper uses an order of magnitude.
    pub surface_multiplier: f32,
}

impl Default for TreeParams {
    fn default() -> Self {
        Self {
            max_per_leaf: 8,
            max_depth: 8,
            dead_space: 6.0,
            strength: 2.0,
            surface_multiplier: 10.0,
        }
    }
}

#[derive(Debug, Error, Clone, PartialEq)]
pub enum TreeError {
    #[error("max_per_leaf (N) must be at least 1, not {0}")]
    MaxPerLeaf(u32),
    #[error("max_depth must be from 1 to {MAX_DEPTH}, not {0}")]
    MaxDepth(u8),
    #[error("{field} must be a number from 0 to {limit}, not {}", crate::json::given(*.value))]
    OutOfRange {
        field: &'static str,
        value: f32,
        limit: f32,
    },
    #[error(
        "the fields would have more than {limit} nodes; raise N (max per leaf) or lower the depth limit of the tree"
    )]
    TooManyNodes { limit: usize },
    #[error(
        "the fields' leaves would list more than {limit} triangles in all; raise N (max per leaf) or lower the depth limit of the tree"
    )]
    TooManyPieces { limit: usize },
    #[error(
        "the fields would hold more than {limit} triangles in all; use fewer or smaller objects"
    )]
    TooManyTriangles { limit: u64 },
    #[error("there is nothing to build a tree around")]
    NoPieces,
}

impl TreeError {
    /// The `TreeParams` field at fault, for errors about parameters.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            TreeError::MaxPerLeaf(_) => Some("max_per_leaf"),
            TreeError::MaxDepth(_) => Some("max_depth"),
            TreeError::OutOfRange { field, .. } => Some(field),
            TreeError::TooManyNodes { .. }
            | TreeError::TooManyPieces { .. }
            | TreeError::TooManyTriangles { .. }
            | TreeError::NoPieces => None,
        }
    }
}

impl TreeParams {
    /// Dead space is in the object's units, so its bound only keeps arithmetic finite;
    /// the strength bound keeps `strength * depth * surface_multiplier` far from overflow.
    pub fn validate(&self) -> Result<(), TreeError> {
        if self.max_per_leaf == 0 {
            return Err(TreeError::MaxPerLeaf(self.max_per_leaf));
        }
        if !(1..=MAX_DEPTH).contains(&self.max_depth) {
            return Err(TreeError::MaxDepth(self.max_depth));
        }
        for (field, value, limit) in [
            ("dead_space", self.dead_space, 1e5),
            ("strength", self.strength, 1e4),
            ("surface_multiplier", self.surface_multiplier, 1e3),
        ] {
            if !(value.is_finite() && (0.0..=limit).contains(&value)) {
                return Err(TreeError::OutOfRange {
                    field,
                    value,
                    limit,
                });
            }
        }
        Ok(())
    }
}

/// The cube around an object in which its field acts: the object's bounds, centred, grown on
/// every side by the dead space so that an approaching object "will enter the area of influence
/// of the object's repulsive force before a collision occurs" (section 3). Outside it there is
/// no force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurroundingVolume<V> {
    pub min: V,
    /// The length of every side.
    pub size: f32,
}

impl<V: Vector> SurroundingVolume<V> {
    pub fn around(bounds: Aabb<V>, dead_space: f32) -> Self {
        let extent = (0..V::DIM)
            .map(|a| bounds.size().axis(a))
            .fold(0.0, f32::max);
        let size = extent + 2.0 * dead_space;
        Self {
            min: bounds.center() - V::splat(size * 0.5),
            size,
        }
    }

    pub fn bounds(&self) -> Aabb<V> {
        Aabb::new(self.min, self.min + V::splat(self.size))
    }
}

/// A cell of the tree: its depth (root = 1) and integer coordinates among the `2^(depth-1)`
/// cells per axis at that depth. Unused axes (z in 2D) are 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Cell {
    pub depth: u8,
    pub coords: [u32; 3],
}

impl Cell {
    pub const ROOT: Cell = Cell {
        depth: 1,
        coords: [0; 3],
    };

    pub fn child(&self, number: usize) -> Cell {
        let mut coords = self.coords;
        for (a, c) in coords.iter_mut().enumerate() {
            *c = *c << 1 | ((number >> a) & 1) as u32;
        }
        Cell {
            depth: self.depth + 1,
            coords,
        }
    }

    /// The cell one level up; the root has none.
    pub fn parent(&self) -> Option<Cell> {
        (self.depth > 1).then(|| Cell {
            depth: self.depth - 1,
            coords: self.coords.map(|c| c >> 1),
        })
    }
}

/// An N-objects tree over primitives `P`, with the repulsion of every leaf (paper section 3).
/// Only leaves are kept: "once all the octree forces have been calculated the values for
/// interior nodes are discarded".
#[derive(Clone, Debug)]
pub struct Tree<P: Primitive> {
    volume: SurroundingVolume<P::V>,
    params: TreeParams,
    /// Its leaves' magnitudes, from `params`.
    magnitudes: forces::Magnitudes,
    /// Cells per axis at `max_depth`, and how many of them fit in one unit of length.
    finest: u32,
    cells_per_unit: f32,
    /// The root's slot, then groups of `CHILDREN` slots (see `layout`).
    slots: Vec<u32>,
    /// Pieces per internal node, by the number of its children's group (its slot): a leaf's
    /// count is its run's (none for an empty leaf), so only these are kept (`count`).
    internal_counts: Vec<u32>,
    /// Each surface leaf's pieces, or only their counts (`runs`, `layout`).
    runs: runs::Runs,
    /// The bounds of the pieces themselves: the volume less the dead space.
    piece_bounds: Aabb<P::V>,
    jump: jump::JumpTable,
    leaf_count: usize,
    deepest: u8,
    primitive_count: usize,
    /// This build, unique in the process (a copy keeps it): what a particle's `KnownLeaf` was
    /// found in.
    id: u64,
    _primitive: PhantomData<P>,
}

/// Where tree ids come from: one sequence for the process, so no two builds share an id.
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// The octree around a triangle mesh.
pub type Octree = Tree<Triangle>;
/// The quadtree around a polyline: the paper's 2D teaching analogue.
pub type Quadtree = Tree<Segment>;

impl Octree {
    pub fn build(mesh: &Mesh, params: &TreeParams) -> Result<Self, TreeError> {
        Self::build_with_progress(mesh, params, &mut |_| {})
    }

    /// As `build`, calling `progress` with the fraction of the volume done (0 to 1), about a
    /// hundred times over the build, so a caller can show it.
    pub fn build_with_progress(
        mesh: &Mesh,
        params: &TreeParams,
        progress: &mut dyn FnMut(f32),
    ) -> Result<Self, TreeError> {
        Self::build_within(mesh, params, Allowance::MAX, Lists::Kept, progress)
    }

    /// As `build_with_progress`, refusing to make more nodes or piece entries than `allowance`
    /// (at most `Allowance::MAX`): a scene's trees share one allowance, so that no scene can
    /// exhaust memory. `lists` says whether its surface leaves list their pieces.
    pub fn build_within(
        mesh: &Mesh,
        params: &TreeParams,
        allowance: Allowance,
        lists: Lists,
        progress: &mut dyn FnMut(f32),
    ) -> Result<Self, TreeError> {
        let triangles: Vec<Triangle> = mesh.triangles().collect();
        Self::from_primitives(&triangles, params, allowance, lists, progress)
    }
}

impl Quadtree {
    pub fn build(polyline: &Polyline, params: &TreeParams) -> Result<Self, TreeError> {
        let segments = polyline.segments();
        Self::from_primitives(segments, params, Allowance::MAX, Lists::Kept, &mut |_| {})
    }

    /// The tree in a given square rather than the one around the polyline: the teaching view
    /// keeps the square still while a vertex is dragged, so the figure does not move under the
    /// pointer. Segments outside it are left out; none inside is an error.
    pub fn build_in(
        polyline: &Polyline,
        params: &TreeParams,
        volume: SurroundingVolume<Vec2>,
    ) -> Result<Self, TreeError> {
        Self::from_primitives_in(
            polyline.segments(),
            params,
            Some(volume),
            Allowance::MAX,
            Lists::Kept,
            &mut |_| {},
        )
    }
}

impl<P: Primitive> Tree<P> {
    pub fn volume(&self) -> &SurroundingVolume<P::V> {
        &self.volume
    }

    /// This build of the tree: every build has its own, copies share it.
    pub fn id(&self) -> u64 {
        self.id
    }

    pub fn params(&self) -> &TreeParams {
        &self.params
    }

    pub fn leaf_count(&self) -> usize {
        self.leaf_count
    }

    /// All nodes, internal ones included.
    pub fn node_count(&self) -> usize {
        self.slots.len()
    }

    /// What the tree takes of a scene's node allowance: its nodes, and the cells of its jump
    /// table (a few per node at most, each smaller than a node).
    pub fn allowance_nodes(&self) -> usize {
        self.slots.len() + self.jump.cells()
    }

    /// The depth of the deepest leaf.
    pub fn depth(&self) -> u8 {
        self.deepest
    }

    pub fn primitive_count(&self) -> usize {
        self.primitive_count
    }

    /// How many entries the surface leaves' piece lists have (a piece once per leaf it is in);
    /// none in a tree that only counts them (`Lists::CountsOnly`).
    pub fn piece_entries(&self) -> usize {
        self.runs.entries()
    }

    /// Whether the surface leaves list their pieces, for the exact checks (`pieces_at`,
    /// `for_each_surface_leaf_in`, `pieces_under`): every tree as built does.
    pub fn lists_pieces(&self) -> bool {
        self.runs.is_listed()
    }

    /// The bounds of the pieces the tree was built around, in its own frame.
    pub fn piece_bounds(&self) -> Aabb<P::V> {
        self.piece_bounds
    }

    /// Bytes the tree keeps: its slots, the internal nodes' piece counts, each surface leaf's
    /// pieces (or counts), and the jump table.
    pub fn memory_bytes(&self) -> usize {
        std::mem::size_of_val(self.slots.as_slice())
            + std::mem::size_of_val(self.internal_counts.as_slice())
            + self.runs.memory_bytes()
            + self.jump.memory_bytes()
    }

    /// How many pieces overlap the node at position `at` of `slots`.
    pub(crate) fn count(&self, at: usize) -> u32 {
        let slot = self.slots[at];
        if layout::is_leaf(slot) {
            self.runs.count(at)
        } else {
            self.internal_counts[slot as usize]
        }
    }

    /// Bytes of `memory_bytes` that are the surface leaves' piece lists or counts (`runs`):
    /// the guard's index, or what is left of it.
    pub fn piece_index_bytes(&self) -> usize {
        self.runs.memory_bytes()
    }

    /// Bytes a dense grid of `(direction, magnitude)` cells at the deepest leaf's size would take.
    pub fn dense_grid_bytes(&self) -> u128 {
        self.dense_grid_bytes_at(self.deepest)
    }

    /// The edge of a cell at `depth` (the root's, the volume's, at depth 1).
    pub fn cell_size(&self, depth: u8) -> f32 {
        self.volume.size / (1u32 << (depth.max(1) - 1)) as f32
    }

    pub fn cell_bounds(&self, cell: Cell) -> Aabb<P::V> {
        let side = self.cell_size(cell.depth);
        let mut min = self.volume.min;
        for a in 0..P::V::DIM {
            min = min.with_axis(a, min.axis(a) + cell.coords[a] as f32 * side);
        }
        Aabb::new(min, min + P::V::splat(side))
    }

    /// The pieces that overlap a cell, by brute force over `primitives` (the ones the tree was
    /// built from). For the teaching view, which shows which segments gave a cell its direction,
    /// and the inspector over a tree that keeps no lists (`Lists::CountsOnly`).
    pub fn pieces_in<Q: Borrow<P>>(
        &self,
        cell: Cell,
        primitives: impl IntoIterator<Item = Q>,
    ) -> Vec<usize> {
        let b = self.cell_bounds(cell);
        let (center, half) = (b.center(), b.size() * 0.5);
        primitives
            .into_iter()
            .enumerate()
            .filter(|(_, p)| p.borrow().overlaps_box(center, half))
            .map(|(i, _)| i)
            .collect()
    }
}
