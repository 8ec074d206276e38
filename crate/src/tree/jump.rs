//! A dense table of the tree's nodes at one level, so a query starts there instead of at the
//! root: the first levels of every descent become one load. The level is 7 for the octree
//! (64^3 cells, 1.25 MiB) and 10 for the quadtree, or the tree's depth if that is less, and
//! shallower for a tree of few nodes: the table has at most `CELLS_PER_NODE` cells per node of
//! the tree, so that it is charged to the scene's node allowance with the nodes (`cells`) and a
//! small object's field does not carry a table many times its own size. On the benchmark
//! terrain three quarters of the points lie in leaves no deeper than 7, and finish with that
//! one load.

use super::layout::{child_position, is_leaf};
use super::{Cell, MAX_DEPTH};

/// The most table cells per node of the tree: with 8, the benchmark terrain (about 40,000
/// nodes) keeps its table at level 7, and a small object's field gets one of a few thousand
/// cells instead of 262,144.
const CELLS_PER_NODE: usize = 8;

#[derive(Clone, Debug)]
pub(crate) struct JumpTable {
    /// The depth of the table's cells.
    level: u8,
    /// Per cell of the level, in x-fastest order: the slot of the node there, or of the leaf
    /// that covers it if the tree ends above the level.
    slots: Vec<u32>,
    /// The depth of that node or leaf.
    depths: Vec<u8>,
}

impl JumpTable {
    /// A table over a tree whose deepest leaf is at `depth`: at most 2^18 cells, and at most
    /// `CELLS_PER_NODE` per slot of the tree.
    pub(crate) fn build(slots: &[u32], dim: usize, depth: u8) -> Self {
        debug_assert!(depth <= MAX_DEPTH);
        let mut level = depth.min((18 / dim) as u8 + 1);
        while level > 1 && 1usize << ((level as usize - 1) * dim) > CELLS_PER_NODE * slots.len() {
            level -= 1;
        }
        let bits = (level - 1) as usize;
        let cells = 1usize << (bits * dim);
        let mut table = Self {
            level,
            slots: vec![0; cells],
            depths: vec![0; cells],
        };
        let mut stack = vec![(0usize, Cell::ROOT)];
        while let Some((at, cell)) = stack.pop() {
            let slot = slots[at];
            if is_leaf(slot) || cell.depth == level {
                // The block of table cells under this cell.
                let shift = level - cell.depth;
                let side = 1usize << shift;
                for k in 0..side.pow(dim as u32) {
                    let mut index = 0;
                    for a in 0..dim {
                        let offset = (k >> (a * shift as usize)) & (side - 1);
                        let coord = ((cell.coords[a] as usize) << shift) + offset;
                        index |= coord << (a * bits);
                    }
                    table.slots[index] = slot;
                    table.depths[index] = cell.depth;
                }
            } else {
                for c in 0..1 << dim {
                    stack.push((child_position(slot, 1 << dim, c), cell.child(c)));
                }
            }
        }
        table
    }

    /// Where a descent to the cell with finest coordinates `coords` (in a tree of `max_depth`)
    /// may start: a slot and its depth.
    #[inline(always)]
    pub(crate) fn start(&self, coords: &[u32; 3], dim: usize, max_depth: u8) -> (u32, u8) {
        let below = (max_depth - self.level) as u32;
        let bits = (self.level - 1) as usize;
        let mut index = 0;
        for (a, c) in coords.iter().enumerate().take(dim) {
            index |= ((c >> below) as usize) << (a * bits);
        }
        (self.slots[index], self.depths[index])
    }

    /// The table's cells, which a scene's node allowance counts as nodes (each is smaller).
    pub(crate) fn cells(&self) -> usize {
        self.slots.len()
    }

    pub(crate) fn memory_bytes(&self) -> usize {
        std::mem::size_of_val(self.slots.as_slice()) + self.depths.len()
    }
}
