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

/// Levels between the coarse table and the table's own level: blocks of 8^3 cells in 3D.
const BLOCK_LEVELS: u8 = 3;

/// The table, kept in two levels so that it takes little memory: a coarse table at `level -
/// BLOCK_LEVELS` whose every cell points at its block of cells of the table's level, and a
/// block whose cells are all the same (the air above a terrain, a leaf above the level) is kept
/// as one cell. A lookup is a load of the coarse table (a few KiB, always in cache) and one of
/// the block, with no branch; the benchmark terrain's table takes a third of its dense size.
#[derive(Clone, Debug)]
pub(crate) struct JumpTable {
    /// The depth of the table's cells.
    level: u8,
    /// The coarse table's level below `level` (`BLOCK_LEVELS`, or less for a shallow table).
    block_levels: u8,
    /// Per coarse cell, in x-fastest order: where its block starts in `slots`, and the mask of
    /// a cell's index in the block (0 for a block kept as one cell).
    coarse: Vec<[u32; 2]>,
    /// The blocks' cells, each block in x-fastest order: the slot of the node there, or of the
    /// leaf that covers it if the tree ends above the level.
    slots: Vec<u32>,
    /// The depth of that node or leaf.
    depths: Vec<u8>,
    /// The cells of the table at `level` were it dense.
    dense_cells: usize,
}

impl JumpTable {
    /// A table over a tree whose deepest leaf is at `depth`: at most 2^18 cells, and at most
    /// `CELLS_PER_NODE` per slot of the tree (counted as if it were dense).
    pub(crate) fn build(slots: &[u32], dim: usize, depth: u8) -> Self {
        debug_assert!(depth <= MAX_DEPTH);
        let mut level = depth.min((18 / dim) as u8 + 1);
        while level > 1 && 1usize << ((level as usize - 1) * dim) > CELLS_PER_NODE * slots.len() {
            level -= 1;
        }
        let (dense_slots, dense_depths) = dense(slots, dim, level);
        let block_levels = BLOCK_LEVELS.min(level - 1);
        let (bits, shift) = ((level - 1) as usize, block_levels as usize);
        let coarse_bits = bits - shift;
        let block = 1usize << (shift * dim);
        let mut table = Self {
            level,
            block_levels,
            coarse: Vec::with_capacity(1 << (coarse_bits * dim)),
            slots: Vec::new(),
            depths: Vec::new(),
            dense_cells: dense_slots.len(),
        };
        let mut cells: Vec<usize> = Vec::with_capacity(block);
        for coarse in 0..1usize << (coarse_bits * dim) {
            // The dense indices of the coarse cell's block, in the block's own x-fastest order.
            cells.clear();
            cells.extend((0..block).map(|local| {
                let mut index = 0;
                for a in 0..dim {
                    let high = (coarse >> (a * coarse_bits)) & ((1 << coarse_bits) - 1);
                    let low = (local >> (a * shift)) & ((1 << shift) - 1);
                    index |= (high << shift | low) << (a * bits);
                }
                index
            }));
            let first = cells[0];
            let same = cells.iter().all(|&i| {
                dense_slots[i] == dense_slots[first] && dense_depths[i] == dense_depths[first]
            });
            let kept = if same { &cells[..1] } else { &cells[..] };
            let mask = if same { 0 } else { block as u32 - 1 };
            table.coarse.push([table.slots.len() as u32, mask]);
            table.slots.extend(kept.iter().map(|&i| dense_slots[i]));
            table.depths.extend(kept.iter().map(|&i| dense_depths[i]));
        }
        table
    }

    /// Where a descent to the cell with finest coordinates `coords` (in a tree of `max_depth`)
    /// may start: a slot and its depth.
    #[inline(always)]
    pub(crate) fn start(&self, coords: &[u32; 3], dim: usize, max_depth: u8) -> (u32, u8) {
        let below = (max_depth - self.level) as u32;
        let shift = self.block_levels as usize;
        let coarse_bits = (self.level - 1 - self.block_levels) as usize;
        let (mut coarse, mut local) = (0, 0);
        for (a, c) in coords.iter().enumerate().take(dim) {
            let q = (c >> below) as usize;
            coarse |= (q >> shift) << (a * coarse_bits);
            local |= (q & ((1 << shift) - 1)) << (a * shift);
        }
        let [start, mask] = self.coarse[coarse];
        let at = start as usize + (local & mask as usize);
        debug_assert!(at < self.slots.len());
        // SAFETY: `build` pushed `mask + 1` cells of each block from its `start` on, into
        // `slots` and `depths` alike, and nothing changes them after. Unchecked, as the hot
        // path of every lookup (`Tree::child_slot`).
        unsafe {
            (
                *self.slots.get_unchecked(at),
                *self.depths.get_unchecked(at),
            )
        }
    }

    /// The table's cells as if it were dense, which a scene's node allowance counts as nodes
    /// (each is smaller): the allowance stays what it was before the table was kept in blocks.
    pub(crate) fn cells(&self) -> usize {
        self.dense_cells
    }

    pub(crate) fn memory_bytes(&self) -> usize {
        std::mem::size_of_val(self.coarse.as_slice())
            + std::mem::size_of_val(self.slots.as_slice())
            + self.depths.len()
    }
}

/// The dense table at `level`, in x-fastest order: each cell's slot and depth.
fn dense(slots: &[u32], dim: usize, level: u8) -> (Vec<u32>, Vec<u8>) {
    let bits = (level - 1) as usize;
    let cells = 1usize << (bits * dim);
    let (mut table_slots, mut depths) = (vec![0; cells], vec![0; cells]);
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
                table_slots[index] = slot;
                depths[index] = cell.depth;
            }
        } else {
            for c in 0..1 << dim {
                stack.push((child_position(slot, 1 << dim, c), cell.child(c)));
            }
        }
    }
    (table_slots, depths)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Heightfield, Octree, Scene, TreeParams};
    use glam::Vec2;

    /// Every cell of the table in blocks gives what the dense table gives, on a tree with
    /// blocks of both kinds (uniform air, and the terrain's fine cells).
    #[test]
    fn the_blocks_give_what_the_dense_table_gives() {
        let ground = Heightfield::from_fn(Vec2::splat(-8.0), 16.0, 33, |x, z| {
            (x * 0.7).sin() * 1.5 + (z * 0.4).cos()
        });
        let params = TreeParams {
            max_per_leaf: 2,
            max_depth: 9,
            ..Scene::default().tree
        };
        let tree = Octree::build(&ground.mesh().unwrap(), &params).unwrap();
        let (table, max_depth) = (&tree.jump, params.max_depth);
        assert_eq!(table.level, 7);
        let (slots, depths) = dense(&tree.slots, 3, table.level);
        assert_eq!(table.cells(), slots.len());
        let uniform = table.coarse.iter().filter(|[_, mask]| *mask == 0).count();
        assert!(0 < uniform && uniform < table.coarse.len(), "{uniform}");
        assert!(table.memory_bytes() < slots.len() * 5 / 2);
        let side = 1u32 << (table.level - 1);
        let below = (max_depth - table.level) as u32;
        for index in 0..slots.len() {
            let q =
                [0, 1, 2].map(|a| (index as u32 >> (a * (table.level - 1) as u32)) & (side - 1));
            let coords = q.map(|c| c << below);
            assert_eq!(
                table.start(&coords, 3, max_depth),
                (slots[index], depths[index])
            );
        }
    }
}
