//! The tree explained: the nodes and pieces behind a point's force, for the inspector that shows
//! why something moves (the paper's Figures 2 and 3, in 3D). Nothing here is on the per-step
//! path; it answers one question at a time.

use super::layout::{child_position, is_leaf, is_surface};
use super::{Cell, Tree};
use crate::geometry::{Aabb, Primitive, Vector};

/// A node as the inspector shows it: its cell, its bounds in the tree's frame, how many pieces
/// overlap it, and whether it is a leaf (with surface, or empty).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeView<V> {
    pub cell: Cell,
    pub bounds: Aabb<V>,
    pub count: u32,
    pub leaf: bool,
    pub surface: bool,
}

impl<P: Primitive> Tree<P> {
    fn view(&self, at: usize, cell: Cell) -> NodeView<P::V> {
        let slot = self.slots[at];
        NodeView {
            cell,
            bounds: self.cell_bounds(cell),
            count: self.count(at),
            leaf: is_leaf(slot),
            surface: is_leaf(slot) && is_surface(slot),
        }
    }

    /// The node whose cell is `cell`; `None` when the tree ends above it (or `cell` is not one
    /// of its cells).
    pub fn node(&self, cell: Cell) -> Option<NodeView<P::V>> {
        let side = 1u32 << (cell.depth.max(1) - 1);
        if cell.depth == 0
            || cell.depth > self.params.max_depth
            || cell.coords.iter().any(|&c| c >= side)
        {
            return None;
        }
        let (at, here) = self.node_over(cell);
        (here == cell).then(|| self.view(at, here))
    }

    /// The leaf holding a point given in the tree's own frame; `None` outside the volume.
    pub fn leaf_node_at(&self, point: P::V) -> Option<NodeView<P::V>> {
        let (leaf, _) = self.locate_leaf(point)?;
        let coords = self.finest_coords(point)?;
        let shift = (self.params.max_depth - leaf.depth) as u32;
        let cell = Cell {
            depth: leaf.depth,
            coords: coords.map(|c| c >> shift),
        };
        self.node(cell)
    }

    /// The pieces that overlap `cell`'s node, each once, in order: the union of the pieces of
    /// the surface leaves under it. For an empty leaf's parent these are the pieces whose
    /// normals gave the leaf its direction (the paper's Figure 3).
    pub fn pieces_under(&self, cell: Cell) -> Vec<u32> {
        let (at, here) = self.node_over(cell);
        if here != cell {
            return Vec::new();
        }
        let mut pieces = Vec::new();
        let mut stack = vec![at];
        while let Some(at) = stack.pop() {
            let slot = self.slots[at];
            if is_leaf(slot) {
                pieces.extend_from_slice(self.runs.run(at));
            } else {
                stack.extend((0..P::V::CHILDREN).map(|c| child_position(slot, P::V::CHILDREN, c)));
            }
        }
        pieces.sort_unstable();
        pieces.dedup();
        pieces
    }

    /// The build at one level around a point: the nodes at `depth` among the cells next to the
    /// point's cell at that depth (3 per axis), or the leaves above them where the tree ends
    /// sooner, each once. What a step-through of the split shows near one place.
    pub fn nodes_around(&self, point: P::V, depth: u8) -> Vec<NodeView<P::V>> {
        let Some(coords) = self.finest_coords(point) else {
            return Vec::new();
        };
        let depth = depth.clamp(1, self.params.max_depth);
        let shift = (self.params.max_depth - depth) as u32;
        let last = (1i64 << (depth - 1)) - 1;
        let centre = coords.map(|c| (c >> shift) as i64);
        let mut out: Vec<NodeView<P::V>> = Vec::new();
        for k in 0..3usize.pow(P::V::DIM as u32) {
            let mut cell = Cell {
                depth,
                coords: [0; 3],
            };
            let mut inside = true;
            for (a, (&middle, coord)) in centre
                .iter()
                .zip(&mut cell.coords)
                .enumerate()
                .take(P::V::DIM)
            {
                let c = middle + (k / 3usize.pow(a as u32) % 3) as i64 - 1;
                inside &= (0..=last).contains(&c);
                *coord = c.clamp(0, last) as u32;
            }
            if !inside {
                continue;
            }
            let (at, here) = self.node_over(cell);
            if !out.iter().any(|n| n.cell == here) {
                out.push(self.view(at, here));
            }
        }
        out
    }

    /// The depth of the shallowest leaf that holds surface: the field's coarsest resolution at
    /// the object.
    pub fn shallowest_surface_depth(&self) -> u8 {
        self.leaves()
            .filter(|l| l.surface())
            .map(|l| l.cell.depth)
            .min()
            .unwrap_or(self.deepest)
    }

    /// Bytes a dense grid of `(direction, magnitude)` cells would take at the cell size of
    /// `depth`.
    pub fn dense_grid_bytes_at(&self, depth: u8) -> u128 {
        let per_axis = 1u128 << (depth.max(1) - 1);
        per_axis.pow(P::V::DIM as u32) * std::mem::size_of::<(P::V, f32)>() as u128
    }
}
