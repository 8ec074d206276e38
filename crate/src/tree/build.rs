//! Building the N-objects tree (paper section 3): "the surrounding volume is recursively
//! subdivided into smaller cubes until no more than N pieces of the object's triangular mesh lie
//! in any one octant".
//!
//! A piece belongs to every child its geometry overlaps, not only to the child of its centroid, so
//! a leaf's count is the true number of pieces inside it. The build is depth first over one
//! scratch list of piece indices: a node's children get their lists appended behind it, and the
//! list shrinks back when the node is done, so nothing is allocated per node.

use super::forces::{Magnitudes, direction};
use super::jump::JumpTable;
use super::layout::{internal_slot, is_leaf, leaf_slot};
use super::runs::Runs;
use super::{Allowance, Cell, SurroundingVolume, Tree, TreeError, TreeParams};
use crate::geometry::{Aabb, Primitive, Vector};
use std::marker::PhantomData;
use std::ops::Range;

#[cfg(feature = "threads")]
mod spread;

impl<P: Primitive> Tree<P> {
    /// Builds the tree around pieces that `Mesh` or `Polyline` validated (finite, nonzero size),
    /// within `allowance` (and `Allowance::MAX`), calling `progress` with the fraction of the
    /// volume done, about a hundred times, and again every `PROGRESS_EVERY_NODES` nodes.
    pub(crate) fn from_primitives(
        primitives: &[P],
        params: &TreeParams,
        allowance: Allowance,
        lists: Lists,
        progress: &mut dyn FnMut(f32),
    ) -> Result<Self, TreeError> {
        Self::from_primitives_in(primitives, params, None, allowance, lists, progress)
    }

    /// As `from_primitives`, in `volume` if given (pieces outside it are left out), else in the
    /// surrounding volume of the pieces' bounds and the dead space.
    pub(crate) fn from_primitives_in(
        primitives: &[P],
        params: &TreeParams,
        volume: Option<SurroundingVolume<P::V>>,
        allowance: Allowance,
        lists: Lists,
        progress: &mut dyn FnMut(f32),
    ) -> Result<Self, TreeError> {
        Self::build_spread_above(
            primitives,
            params,
            volume,
            allowance,
            lists,
            progress,
            SPREAD_DEPTH,
        )
    }

    /// As `from_primitives_in`, with the nodes nearer the root than `spread_depth` building
    /// their children side by side (with `threads`; `spread`).
    fn build_spread_above(
        primitives: &[P],
        params: &TreeParams,
        volume: Option<SurroundingVolume<P::V>>,
        allowance: Allowance,
        lists: Lists,
        progress: &mut dyn FnMut(f32),
        spread_depth: u8,
    ) -> Result<Self, TreeError> {
        params.validate()?;
        let (bounds, normals): (Vec<Aabb<P::V>>, Vec<P::V>) = both(
            || primitives.iter().map(|p| p.bounds()).collect(),
            || primitives.iter().map(|p| p.normal()).collect(),
        );
        let all = bounds
            .iter()
            .copied()
            .reduce(Aabb::union)
            .ok_or(TreeError::NoPieces)?;
        let everything = 0..primitives.len() as u32;
        // The pieces' own volume holds them all; a given one may leave some out.
        let (volume, inside): (_, Vec<u32>) = match volume {
            None => (
                SurroundingVolume::around(all, params.dead_space),
                everything.collect(),
            ),
            Some(v) => {
                let half = P::V::splat(v.size * 0.5);
                let center = v.min + half;
                let inside = everything
                    .filter(|&i| primitives[i as usize].overlaps_box(center, half))
                    .collect();
                (v, inside)
            }
        };
        if inside.is_empty() {
            return Err(TreeError::NoPieces);
        }
        let shared = Shared {
            primitives,
            normals: &normals,
            bounds: &bounds,
            params: *params,
            allowance: Allowance {
                nodes: allowance.nodes.min(Allowance::MAX.nodes),
                pieces: allowance.pieces.min(Allowance::MAX.pieces),
            },
            volume,
            spread_depth,
            lists,
        };
        let mut builder = Builder::new(shared, inside, progress);
        builder.node(0, 0..builder.counts[0] as usize, Cell::ROOT)?;
        builder.encode_pending();
        (builder.progress)(1.0);
        let finest = 1u32 << (params.max_depth - 1);
        let listed = match lists {
            Lists::Kept => Some(builder.pieces_in_slot_order()),
            Lists::CountsOnly => None,
        };
        let (slots, counts) = (&builder.slots, &builder.counts);
        let (jump, (runs, internal_counts)) = both(
            || JumpTable::build(slots, P::V::DIM, builder.deepest),
            || {
                let runs = match listed {
                    Some((starts, pieces)) => Runs::Listed { starts, pieces },
                    None => Runs::counted(slots, counts),
                };
                (runs, internal_counts(slots, counts, P::V::CHILDREN))
            },
        );
        Ok(Tree {
            volume,
            params: *params,
            magnitudes: Magnitudes::new(params),
            finest,
            cells_per_unit: finest as f32 / volume.size,
            jump,
            slots: builder.slots,
            internal_counts,
            runs,
            piece_bounds: all,
            leaf_count: builder.leaf_count,
            deepest: builder.deepest,
            primitive_count: primitives.len(),
            id: super::NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            _primitive: PhantomData,
        })
    }
}

/// What every builder of one tree reads: the pieces, what was worked out of them once, and the
/// tree's settings.
#[derive(Clone, Copy)]
struct Shared<'a, P: Primitive> {
    primitives: &'a [P],
    normals: &'a [P::V],
    bounds: &'a [Aabb<P::V>],
    params: TreeParams,
    allowance: Allowance,
    volume: SurroundingVolume<P::V>,
    spread_depth: u8,
    lists: Lists,
}

/// Whether a tree's surface leaves list their pieces (`runs`): every tree's do but the
/// terrain's, whose exact questions its heightfield answers (`Heightfield::first_entry`,
/// `first_contact`, `height_at`), so that it keeps only each leaf's count and its build neither
/// copies nor reorders the lists (they were 3.4 of the 4.8 MiB of the benchmark terrain's tree).
/// A tree of counts has `lists_pieces` false, its queries of pieces find none, and it takes
/// nothing of the allowance's pieces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lists {
    Kept,
    CountsOnly,
}

struct Builder<'a, P: Primitive> {
    shared: Shared<'a, P>,
    /// Piece indices: the root's list, then each open node's children's lists behind it.
    scratch: Vec<u32>,
    /// Per piece of the node being split, the children it overlaps (bit `c` = child `c`).
    masks: Vec<u8>,
    slots: Vec<u32>,
    counts: Vec<u32>,
    /// The surface leaves' pieces in the order the leaves were finished (depth first), and,
    /// parallel to `slots`, where each surface leaf's run begins (`NOT_SURFACE` for the others).
    leaf_pieces: Vec<u32>,
    leaf_starts: Vec<u32>,
    leaf_count: usize,
    deepest: u8,
    /// Surface leaves whose direction is still to be encoded: their slot, and the direction
    /// (`encode_pending`).
    pending: Vec<(u32, P::V)>,
    /// The fraction of the volume covered by finished leaves.
    done: f64,
    next_report: f64,
    progress: &'a mut dyn FnMut(f32),
}

impl<'a, P: Primitive> Builder<'a, P> {
    /// A builder of the subtree whose root (slot 0) holds `items`, to be built by `node`.
    fn new(shared: Shared<'a, P>, items: Vec<u32>, progress: &'a mut dyn FnMut(f32)) -> Self {
        Self {
            shared,
            counts: vec![items.len() as u32],
            scratch: items,
            masks: Vec::new(),
            slots: vec![0],
            leaf_pieces: Vec::new(),
            leaf_starts: vec![NOT_SURFACE],
            pending: Vec::with_capacity(ENCODE_BATCH),
            leaf_count: 0,
            deepest: 1,
            done: 0.0,
            next_report: 0.01,
            progress,
        }
    }

    fn cell_box(&self, cell: Cell) -> (P::V, P::V) {
        // The volume's side times 2^-(depth - 1), exactly its quotient by 2^(depth - 1), without
        // a division for every node.
        let side = self.shared.volume.size * f32::from_bits((128 - u32::from(cell.depth)) << 23);
        let mut min = self.shared.volume.min;
        for a in 0..P::V::DIM {
            min = min.with_axis(a, min.axis(a) + cell.coords[a] as f32 * side);
        }
        let half = P::V::splat(side * 0.5);
        (min + half, half)
    }

    /// A nonempty cell, at position `at` of `slots`: a surface leaf, or an internal node whose
    /// children are built in turn.
    fn node(&mut self, at: usize, items: Range<usize>, cell: Cell) -> Result<(), TreeError> {
        let (center, half) = self.cell_box(cell);
        if items.len() <= self.shared.params.max_per_leaf as usize
            || cell.depth >= self.shared.params.max_depth
        {
            if self.shared.lists == Lists::Kept {
                if self.leaf_pieces.len() + items.len() > self.shared.allowance.pieces {
                    return Err(TreeError::TooManyPieces {
                        limit: self.shared.allowance.pieces,
                    });
                }
                self.leaf_starts[at] = self.leaf_pieces.len() as u32;
                self.leaf_pieces
                    .extend_from_slice(&self.scratch[items.clone()]);
            }
            self.finish_leaf(cell);
            let direction = self.direction(items, center, half);
            self.pending.push((at as u32, direction));
            if self.pending.len() == ENCODE_BATCH {
                self.encode_pending();
            }
            return Ok(());
        }
        let children = P::V::CHILDREN;
        if self.slots.len() + children > self.shared.allowance.nodes {
            return Err(TreeError::TooManyNodes {
                limit: self.shared.allowance.nodes,
            });
        }
        let group = (self.slots.len() - 1) / children;
        let first = self.slots.len();
        // A tree that splits without end in a small part of its volume (N = 1 at depth 20)
        // may make millions of nodes before a hundredth of the volume is done: it says it is
        // still at work every so many nodes, so a caller can show it and offer to cancel.
        if first % PROGRESS_EVERY_NODES < children {
            (self.progress)(self.done as f32);
        }
        self.slots.resize(first + children, 0);
        self.counts.resize(first + children, 0);
        self.leaf_starts.resize(first + children, NOT_SURFACE);
        let lists_start = self.scratch.len();
        let lists = self.partition(items.clone(), center, half);
        // The empty children share one direction: the average over this node's pieces.
        let mut shared = None;
        // With `threads`, the first levels of a large tree build their children side by side.
        let spread = cfg!(feature = "threads")
            && cell.depth < self.shared.spread_depth
            && items.len() >= SPREAD_PIECES;
        let mut spread_children = Vec::new();
        for (c, list) in lists.into_iter().enumerate().take(children) {
            let child = cell.child(c);
            self.counts[first + c] = list.len() as u32;
            if list.is_empty() {
                let bits = *shared.get_or_insert_with(|| {
                    self.direction(items.clone(), center, half).encode_unit()
                });
                self.finish_leaf(child);
                self.slots[first + c] = leaf_slot(bits, false);
            } else if spread {
                spread_children.push((first + c, list, child));
            } else {
                self.node(first + c, list, child)?;
            }
        }
        #[cfg(feature = "threads")]
        if spread {
            self.build_spread(spread_children)?;
        }
        self.scratch.truncate(lists_start);
        self.slots[at] = internal_slot(group);
        Ok(())
    }

    /// The surface leaves' pieces rearranged into slot order, with where each node's run
    /// starts (`layout`): one pass, and the lists of the build let go.
    fn pieces_in_slot_order(&mut self) -> (Vec<u32>, Vec<u32>) {
        let mut starts = Vec::with_capacity(self.slots.len() + 1);
        let mut pieces = Vec::with_capacity(self.leaf_pieces.len());
        starts.push(0);
        for (at, &start) in self.leaf_starts.iter().enumerate() {
            if start != NOT_SURFACE {
                let start = start as usize;
                let count = self.counts[at] as usize;
                pieces.extend_from_slice(&self.leaf_pieces[start..start + count]);
            }
            starts.push(pieces.len() as u32);
        }
        self.leaf_pieces = Vec::new();
        self.leaf_starts = Vec::new();
        (starts, pieces)
    }

    /// The pending surface leaves' slots, their directions encoded (`Vector::encode_unit`) in
    /// one loop: an encoding is a chain of a division and two square roots, each waiting on the
    /// last, and encodings one after another overlap, where one a leaf among the build's other
    /// work did not. A batch at a time, so that the build keeps no more than `ENCODE_BATCH`
    /// directions. (The empty leaves' shared direction is encoded at once: their parent keeps
    /// its code for the empty children still to come.)
    fn encode_pending(&mut self) {
        for &(at, direction) in &self.pending {
            self.slots[at as usize] = leaf_slot(direction.encode_unit(), true);
        }
        self.pending.clear();
    }

    fn direction(&self, items: Range<usize>, center: P::V, half: P::V) -> P::V {
        let pieces = &self.scratch[items];
        let mut normal_sum = P::V::default();
        for &i in pieces {
            normal_sum += self.shared.normals[i as usize];
        }
        let centroid = || {
            let mut sum = P::V::default();
            for &i in pieces {
                sum += self.shared.primitives[i as usize].centroid();
            }
            sum * (1.0 / pieces.len() as f32)
        };
        direction(
            normal_sum,
            pieces.len(),
            centroid,
            center,
            half.axis(0) * 2.0,
        )
    }

    /// Appends to `scratch`, for each child of the cell centred at `mid` with half extent
    /// `half`, the pieces of `items` that overlap it, and returns where each child's list lies.
    fn partition(&mut self, items: Range<usize>, mid: P::V, half: P::V) -> [Range<usize>; 8] {
        let children = P::V::CHILDREN;
        let child_half = half * 0.5;
        let shared = self.shared;
        // Out of `self` while it is filled, so that its length stays in a register.
        let mut masks = std::mem::take(&mut self.masks);
        masks.clear();
        masks.extend(self.scratch[items.clone()].iter().map(|&i| {
            let i = i as usize;
            let b = &shared.bounds[i];
            let mut mask = reach(b, mid);
            // A piece whose bounds reach one child overlaps it: it overlaps this cell, and its part
            // inside the cell lies in that child. Only pieces that straddle need a closer look:
            // a child holding one of the piece's corners overlaps it; the rest get the exact test.
            if !mask.is_power_of_two() {
                let p = &shared.primitives[i];
                let mut m = mask & !corner_children(p.corners(), mid, half);
                while m != 0 {
                    let c = m.trailing_zeros() as usize;
                    m &= m - 1;
                    if !p.overlaps_box(child_center(mid, child_half, c), child_half) {
                        mask &= !(1 << c);
                    }
                }
            }
            mask as u8
        }));
        let counts = child_counts(&masks);
        let base = self.scratch.len();
        let mut lists: [Range<usize>; 8] = Default::default();
        // Where each child's list starts behind `base`.
        let mut cursor = [0usize; 8];
        let mut at = 0;
        for c in 0..children {
            cursor[c] = at;
            lists[c] = base + at..base + at + counts[c];
            at += counts[c];
        }
        self.scratch.resize(base + at, 0);
        // The lists lie behind `items`: the one is read while the other is written.
        let (read, write) = self.scratch.split_at_mut(base);
        for (&piece, &m) in read[items].iter().zip(&masks) {
            let mut m = m;
            while m != 0 {
                let c = m.trailing_zeros() as usize;
                m &= m - 1;
                write[cursor[c]] = piece;
                cursor[c] += 1;
            }
        }
        self.masks = masks;
        lists
    }

    fn finish_leaf(&mut self, cell: Cell) {
        self.leaf_count += 1;
        self.deepest = self.deepest.max(cell.depth);
        // The leaf's share of the volume, 2^-(DIM (depth - 1)), exactly, from its exponent bits
        // (without `powi`, a library call in WebAssembly, or a division for every leaf).
        let exponent = 1023 - (P::V::DIM as u64 * (u64::from(cell.depth) - 1));
        self.done += f64::from_bits(exponent << 52);
        if self.done >= self.next_report {
            (self.progress)(self.done as f32);
            self.next_report = self.done + 0.01;
        }
    }
}

/// Each internal node's piece count, by the number of its children's group (of `children`).
fn internal_counts(slots: &[u32], counts: &[u32], children: usize) -> Vec<u32> {
    let mut internal = vec![0; (slots.len() - 1) / children];
    for (&slot, &count) in slots.iter().zip(counts) {
        if !is_leaf(slot) {
            internal[slot as usize] = count;
        }
    }
    internal
}

/// `a` and `b`, side by side with `threads`: the build's steps before and after its nodes (the
/// pieces' bounds and normals; the jump table, the counts), about 5 % of the benchmark terrain's
/// build on one thread, which would otherwise keep every core but one waiting.
fn both<A: Send, B: Send>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B + Send) -> (A, B) {
    #[cfg(feature = "threads")]
    return rayon::join(a, b);
    #[cfg(not(feature = "threads"))]
    (a(), b())
}

/// Nodes nearer the root than this depth, with at least `SPREAD_PIECES` pieces, build their
/// children side by side with `threads` (up to 8 x 8 subtrees at once, `spread`); none without.
const SPREAD_DEPTH: u8 = if cfg!(feature = "threads") { 3 } else { 0 };
const SPREAD_PIECES: usize = 4096;

/// Surface leaves whose directions are encoded together (`Builder::encode_pending`).
const ENCODE_BATCH: usize = 1024;

/// Nodes made between progress reports that the volume done alone would not send.
const PROGRESS_EVERY_NODES: usize = 1 << 16;

/// Marks the nodes of `Builder::leaf_starts` that are not surface leaves.
const NOT_SURFACE: u32 = u32::MAX;

/// The children that hold at least one of `corners`, as a mask; corners outside the cell
/// centred at `mid` with half extent `half` count for none. A corner on a mid plane is the upper
/// child's; the lower one is left to the exact test.
fn corner_children<V: Vector>(corners: &[V], mid: V, half: V) -> u32 {
    let low = V::ZERO - half;
    let all = (1u32 << V::DIM) - 1;
    let mut mask = 0;
    for &p in corners {
        let d = p - mid;
        let outside = d.lt_bits(low) | half.lt_bits(d);
        mask |= ((outside == 0) as u32) << (!d.lt_bits(V::ZERO) & all);
    }
    mask
}

/// The children of the cell centred at `mid` that bounds inside it reach, from where they lie
/// against the mid planes: without a branch, as float compares on terrain data mispredict.
fn reach<V: Vector>(bounds: &Aabb<V>, mid: V) -> u32 {
    let below = bounds.max.lt_bits(mid);
    let above = mid.lt_bits(bounds.min);
    REACH[(below | above << 3) as usize] as u32 & ((1 << V::CHILDREN) - 1)
}

/// `REACH[below | above << 3]`: the children that bounds reach which lie wholly below the mid
/// plane of each axis in `below` and wholly above that of each axis in `above` (as bits by axis);
/// a quadtree's are the low four bits.
const REACH: [u8; 64] = {
    let mut table = [0u8; 64];
    let mut at = 0;
    while at < 64 {
        let mut mask = 0xffu32;
        let mut a = 0;
        while a < 3 {
            if at >> a & 1 == 1 {
                mask &= LOWER_HALF[a];
            }
            if at >> (3 + a) & 1 == 1 {
                mask &= !LOWER_HALF[a];
            }
            a += 1;
        }
        table[at] = mask as u8;
        at += 1;
    }
    table
};

/// How many of `masks` hold each child, counted a byte a child in one word: a mask's eight bits
/// spread into the eight bytes (`spread`), and the word emptied before a byte can overflow.
fn child_counts(masks: &[u8]) -> [usize; 8] {
    let mut counts = [0usize; 8];
    for part in masks.chunks(255) {
        let word: u64 = part.iter().map(|&m| spread(m)).sum();
        for (c, count) in counts.iter_mut().enumerate() {
            *count += (word >> (8 * c) & 0xff) as usize;
        }
    }
    counts
}

/// Bit `c` of `mask` as bit 0 of byte `c`. The multiplier puts copies of the low seven bits 7
/// apart, so that bit `c`'s copy at `c + 7c` is the only one on a multiple of 8 and no two
/// overlap (no carries); the eighth bit goes to its byte alone.
#[inline(always)]
fn spread(mask: u8) -> u64 {
    let low = (u64::from(mask & 0x7f) * 0x0002_0408_1020_4081) & 0x0101_0101_0101_0101;
    low | u64::from(mask >> 7) << 56
}

/// Per axis, the children whose bit for that axis is 0 (the lower half along it), as a mask of
/// child numbers; the same masks serve the quadtree's four children.
const LOWER_HALF: [u32; 3] = [0b0101_0101, 0b0011_0011, 0b0000_1111];

fn child_center<V: Vector>(mid: V, child_half: V, c: usize) -> V {
    let mut p = mid;
    for a in 0..V::DIM {
        let sign = if c >> a & 1 == 1 { 1.0 } else { -1.0 };
        p = p.with_axis(a, mid.axis(a) + sign * child_half.axis(a));
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Triangle;
    use crate::rng::Rng;
    use glam::{Vec2, Vec3};

    #[test]
    fn cell_sides_and_volume_shares_are_the_quotients_by_powers_of_two() {
        let shared = |size: f32| Shared::<Triangle> {
            primitives: &[],
            normals: &[],
            bounds: &[],
            params: TreeParams::default(),
            allowance: Allowance::MAX,
            volume: SurroundingVolume {
                min: Vec3::splat(-1.5),
                size,
            },
            spread_depth: 0,
            lists: Lists::CountsOnly,
        };
        for size in [112.0, 1e-6, 3.0e5, 0.1] {
            let mut report = |_: f32| {};
            let mut builder = Builder::new(shared(size), Vec::new(), &mut report);
            for depth in 1..=crate::tree::MAX_DEPTH {
                let cell = Cell {
                    depth,
                    coords: [0; 3],
                };
                let (_, half) = builder.cell_box(cell);
                let side = size / (1u32 << (depth - 1)) as f32;
                assert_eq!(half, Vec3::splat(side * 0.5), "size {size}, depth {depth}");
                let before = builder.done;
                builder.finish_leaf(cell);
                let share = 1.0 / 8f64.powi(i32::from(depth) - 1);
                assert_eq!(builder.done - before, share, "depth {depth}");
                builder.done = 0.0;
            }
        }
    }

    #[test]
    fn a_mask_spreads_each_bit_into_its_own_byte() {
        for m in 0..=255u8 {
            let bytes = spread(m).to_le_bytes();
            let expected: [u8; 8] = std::array::from_fn(|c| m >> c & 1);
            assert_eq!(bytes, expected, "mask {m:#010b}");
        }
    }

    #[test]
    fn child_counts_match_a_count_of_each_bit_at_every_length() {
        let mut rng = Rng::new(7);
        // Lengths around the 255 masks a word can count before a byte would overflow.
        for len in [0, 1, 254, 255, 256, 510, 511, 2000] {
            // Every child in every mask, the worst case for a byte, then random ones.
            for random in [false, true] {
                let masks: Vec<u8> = (0..len)
                    .map(|_| if random { rng.next_u64() as u8 } else { 0xff })
                    .collect();
                let mut expected = [0usize; 8];
                for &m in &masks {
                    for (c, e) in expected.iter_mut().enumerate() {
                        if m & (1 << c) != 0 {
                            *e += 1;
                        }
                    }
                }
                assert_eq!(
                    child_counts(&masks),
                    expected,
                    "{len} masks, random {random}"
                );
            }
        }
    }

    /// The children whose closed box the box `lo..=hi` overlaps, by intervals, axis by axis.
    fn overlapped<V: Vector>(lo: V, hi: V, mid: V, half: V) -> u32 {
        (0..V::CHILDREN as u32)
            .filter(|&c| {
                (0..V::DIM).all(|a| {
                    let upper = c >> a & 1 == 1;
                    let (from, to) = if upper {
                        (mid.axis(a), mid.axis(a) + half.axis(a))
                    } else {
                        (mid.axis(a) - half.axis(a), mid.axis(a))
                    };
                    lo.axis(a) <= to && hi.axis(a) >= from
                })
            })
            .fold(0, |mask, c| mask | 1 << c)
    }

    fn reach_and_corners_agree<V: Vector>(rng: &mut Rng, point: impl Fn(&mut Rng) -> V) {
        let (mid, half) = (point(rng), V::splat(2.0));
        for _ in 0..2000 {
            // Within the cell, sometimes on a mid plane.
            let corner = |rng: &mut Rng| {
                let mut p = mid + point(rng) * 2.0;
                if rng.next_f32() < 0.2 {
                    p = p.with_axis(0, mid.axis(0));
                }
                p
            };
            let (a, b) = (corner(rng), corner(rng));
            let (lo, hi) = (a.min_by_axis(b), a.max_by_axis(b));
            assert_eq!(
                reach(&Aabb::new(lo, hi), mid),
                overlapped(lo, hi, mid, half),
                "{lo:?}..{hi:?}"
            );
            // A corner is in the children whose closed box holds it; the upper one of those on
            // a mid plane, and none when it is outside the cell.
            let p = corner(rng) + point(rng) * 0.5;
            let holding = overlapped(p, p, mid, half);
            let expected = if holding == 0 {
                0
            } else {
                1 << (31 - holding.leading_zeros())
            };
            assert_eq!(corner_children(&[p], mid, half), expected, "{p:?}");
        }
    }

    #[test]
    fn the_children_bounds_reach_and_corners_hold_are_those_their_boxes_overlap() {
        let mut rng = Rng::new(11);
        let v3 =
            |r: &mut Rng| Vec3::new(r.range(-1.0, 1.0), r.range(-1.0, 1.0), r.range(-1.0, 1.0));
        let v2 = |r: &mut Rng| Vec2::new(r.range(-1.0, 1.0), r.range(-1.0, 1.0));
        reach_and_corners_agree(&mut rng, v3);
        reach_and_corners_agree(&mut rng, v2);
    }
}
