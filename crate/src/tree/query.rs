//! Finding the leaf at a point, and the paper's octree hit test (section 3).

use super::layout::{child_position, direction_bits, is_leaf, is_surface};
use super::{Cell, Tree};
use crate::geometry::{Aabb, Primitive, Triangle, Vector, truncate};
use glam::{Vec3, Vec3A, Vec4};
use std::ops::ControlFlow;

/// The leaf a point falls in, with its force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leaf<V> {
    pub depth: u8,
    /// Whether the leaf holds pieces of the object (and so has the surface multiplier).
    pub surface: bool,
    /// Unit repulsion direction.
    pub direction: V,
    pub magnitude: f32,
}

impl<V: Vector> Leaf<V> {
    pub fn force(&self) -> V {
        self.direction * self.magnitude
    }
}

/// The resultant of a hit test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit<V> {
    /// The normalised average of the hit leaves' directions; zero when nothing was hit or the
    /// hits cancel exactly (an object squeezed evenly from opposite sides).
    pub direction: V,
    /// The magnitude of the deepest hit leaf (a surface leaf if any at that depth held surface).
    pub magnitude: f32,
    /// How many points fell inside the surrounding volume.
    pub hits: u32,
    /// The greatest depth among the hit leaves; 0 when nothing was hit.
    pub depth: u8,
    pub surface: bool,
}

impl<V: Vector> Hit<V> {
    pub const NONE: Self = Hit {
        direction: V::ZERO,
        magnitude: 0.0,
        hits: 0,
        depth: 0,
        surface: false,
    };

    pub fn force(&self) -> V {
        self.direction * self.magnitude
    }
}

/// A leaf as the overlay and the teaching view draw it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LeafInfo<V> {
    pub cell: Cell,
    pub bounds: Aabb<V>,
    /// Pieces inside the leaf; 0 for an empty leaf.
    pub count: u32,
    /// Pieces its direction was averaged over: `count`, or its parent's count if it is empty.
    pub averaged_from: u32,
    pub direction: V,
    pub magnitude: f32,
}

/// Any node of the tree, internal or leaf, as the construction step-through shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeInfo {
    pub cell: Cell,
    /// Pieces that overlap the node's cell.
    pub count: u32,
    pub leaf: bool,
}

impl<V: Vector> LeafInfo<V> {
    pub fn surface(&self) -> bool {
        self.count > 0
    }
}

/// Where a point fell in a tree: its finest cell coordinates, its leaf's depth (0 when the point
/// is outside the surrounding volume), whether that leaf holds surface, and its place in
/// `slots`. Enough to tell, without another descent, whether a second point lies in the same
/// leaf (the guard's common case, `in_same_leaf`), and to list the leaf's pieces (`pieces_at`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Located {
    coords: [u32; 3],
    /// The leaf's position in `slots`, or `UNPLACED` when the jump table gave the leaf itself.
    at: u32,
    depth: u8,
    surface: bool,
}

impl Located {
    /// A point outside the surrounding volume.
    pub const OUTSIDE: Self = Self {
        coords: [0; 3],
        at: UNPLACED,
        depth: 0,
        surface: false,
    };

    pub fn is_inside(&self) -> bool {
        self.depth > 0
    }

    /// Whether the leaf holds pieces of the object.
    pub fn surface(&self) -> bool {
        self.surface
    }
}

impl Default for Located {
    fn default() -> Self {
        Self::OUTSIDE
    }
}

const UNPLACED: u32 = u32::MAX;

/// A particle's leaf, kept from one step to the next: its force and its cell, as the range of
/// finest-cell coordinates it covers. Most particles are in the same leaf after a step as
/// before it (over 90 % of the benchmark's), and those find their force by two compares an axis
/// of the point's unrounded cell coordinates with that range, instead of rounding them and
/// descending (`LeafKeeper::holds_lanes`); it also tells the guard that a particle stayed in one empty
/// leaf, which it cannot have left through a surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KnownLeaf<V> {
    force: V,
    flags: u32,
    /// The cell's first finest coordinates (the first `V::DIM` lanes) and its side (the last),
    /// in finest cells: integers below 2^19, so `lo + side` is exact. NaN outside the volume,
    /// where no point is in the range. In the lanes of one aligned load for `holds_lanes`'s
    /// compare, where `lo` and `side` apart took three loads and two shuffles: the benchmark's
    /// step 0.313 ms instead of 0.328 (natively, in turns, three runs of each).
    lo_side: Vec4,
}

const INSIDE: u32 = 1;
const SURFACE: u32 = 2;
/// The cell crosses a side of the pieces' bounds (any axis but the vertical, 1) below their top:
/// for the terrain, whose ground is solid below its surface, the walls under its edges, which no
/// triangle of it stands in. A particle that stays in such a leaf may still have gone in through
/// one, so the leaf is not `empty` to the guard.
const AT_SIDE: u32 = 4;

impl<V: Vector> KnownLeaf<V> {
    fn outside() -> Self {
        Self {
            force: V::ZERO,
            flags: 0,
            lo_side: Vec4::NAN,
        }
    }

    /// Whether the point was inside the surrounding volume (else there is no force).
    #[inline(always)]
    pub fn is_inside(&self) -> bool {
        self.flags & INSIDE != 0
    }

    /// The leaf's force, as `Leaf::force` gives it.
    #[inline(always)]
    pub fn force(&self) -> V {
        self.force
    }

    /// Whether the leaf holds pieces of the object.
    #[inline(always)]
    pub fn surface(&self) -> bool {
        self.flags & SURFACE != 0
    }

    /// Whether the point was inside the volume, in a leaf with none of the object's pieces
    /// that crosses no side of their bounds (`AT_SIDE`).
    #[inline(always)]
    pub fn empty(&self) -> bool {
        self.flags == INSIDE
    }
}

/// The finest cells of a tree, by value.
#[derive(Clone, Copy, Debug)]
struct Grid<V> {
    min: V,
    cells_per_unit: f32,
    /// Cells per axis at `max_depth`.
    finest: u32,
}

impl<V: Vector> Grid<V> {
    /// A point's coordinates in finest cells, unrounded.
    #[inline(always)]
    fn unrounded(&self, point: V) -> V {
        (point - self.min) * self.cells_per_unit
    }

    /// The cell coordinates of a point, or `None` outside the grid (or for a NaN point).
    #[inline(always)]
    fn coords(&self, point: V) -> Option<[u32; 3]> {
        let mut c = [0u32; 3];
        let limit = self.finest as f32;
        let t = self.unrounded(point);
        for (a, c) in c.iter_mut().enumerate().take(V::DIM) {
            let t = t.axis(a);
            if !(t >= 0.0 && t <= limit) {
                return None;
            }
            // A point on the far face belongs to the last cell.
            *c = (t as u32).min(self.finest - 1);
        }
        Some(c)
    }
}

/// What keeps particles' leaves from step to step, for a loop over many: what its compare
/// reads copied out of the tree, so that the loop holds them in registers instead of reading
/// the tree again for each particle (it cannot know that its writes leave the tree as it was).
#[derive(Clone, Copy, Debug)]
pub struct LeafKeeper<'a, P: Primitive> {
    grid: Grid<P::V>,
    tree: &'a Tree<P>,
}

impl<P: Primitive> LeafKeeper<'_, P> {
    /// Makes `leaves[i]` the leaf at `points[i]` for every `i` in `which`, as `known_leaf`
    /// finds it, by descents made side by side: each round takes every descent still under way
    /// one level down, so that their loads from memory overlap, where a descent alone waits
    /// for each level's load before it can ask for the next (on the benchmark, the ~3,300
    /// particles a step that leave their leaf took a quarter of the step, descending one by
    /// one). `under_way` is scratch.
    pub fn find_all(
        &self,
        which: &[u32],
        points: &[P::V],
        leaves: &mut [KnownLeaf<P::V>],
        under_way: &mut Vec<Descent>,
    ) {
        let tree = self.tree;
        let max_depth = tree.params.max_depth;
        under_way.clear();
        for &i in which {
            match self.grid.coords(points[i as usize]) {
                Some(c) => {
                    let (slot, depth) = tree.jump.start(&c, P::V::DIM, max_depth);
                    under_way.push(Descent {
                        c,
                        slot,
                        depth,
                        particle: i,
                    });
                }
                None => leaves[i as usize] = KnownLeaf::outside(),
            }
        }
        while !under_way.is_empty() {
            under_way.retain_mut(|d| {
                if is_leaf(d.slot) {
                    leaves[d.particle as usize] = tree.known_from(&d.c, d.slot, d.depth);
                    return false;
                }
                let shift = (max_depth - d.depth - 1) as u32;
                // SAFETY: `d.slot` is an internal node's (it is not a leaf's).
                d.slot = unsafe { tree.child_slot(tree.child_toward(d.slot, &d.c, shift)) };
                d.depth += 1;
                true
            });
        }
    }
}

impl LeafKeeper<'_, Triangle> {
    /// Whether `point` (in SIMD lanes, as `integrate::advance_particle` gives it) lies in the
    /// leaf `known` (found in this tree, as `Tree::known_leaf` finds it): exactly when
    /// `known_leaf(point)` would find that leaf, since a point whose unrounded coordinates `t`
    /// are in `lo <= t < lo + side` on every axis rounds into the leaf's cell. Never for a point
    /// on the far face of the volume (which belongs to the last cell), nor for `known` outside
    /// the volume: `find_all` finds those. The three axes at once, where V8's code for
    /// WebAssembly made a compare and a branch of each of the six.
    #[inline(always)]
    pub fn holds_lanes(&self, known: &KnownLeaf<Vec3>, point: Vec3A) -> bool {
        let t = (point - Vec3A::from(self.grid.min)) * self.grid.cells_per_unit;
        let lo = Vec3A::from_vec4(known.lo_side);
        (t.cmpge(lo) & t.cmplt(lo + Vec3A::splat(known.lo_side.w))).all()
    }
}

/// A descent under way in `LeafKeeper::find_all`: the point's finest coordinates, the slot and
/// depth reached, and whose leaf it is.
#[derive(Clone, Copy, Debug, Default)]
pub struct Descent {
    c: [u32; 3],
    slot: u32,
    depth: u8,
    particle: u32,
}

impl<P: Primitive> Tree<P> {
    /// The cell coordinates at `max_depth` of a point in the tree's own frame, or `None` outside
    /// the surrounding volume (or for a NaN point).
    #[inline(always)]
    pub(super) fn finest_coords(&self, point: P::V) -> Option<[u32; 3]> {
        self.grid().coords(point)
    }

    #[inline(always)]
    fn grid(&self) -> Grid<P::V> {
        Grid {
            min: self.volume.min,
            cells_per_unit: self.cells_per_unit,
            finest: self.finest,
        }
    }

    /// Descends along the bits of the point's integer cell coordinates, one level per step with
    /// no floating-point compare chain, starting from the jump table's level: the leaf's slot
    /// and depth.
    #[inline(always)]
    fn locate(&self, point: P::V) -> Option<(u32, u8)> {
        let c = self.finest_coords(point)?;
        let (slot, depth, _) = self.descend(&c);
        Some((slot, depth))
    }

    /// The leaf's slot, depth and position in `slots` (`UNPLACED` if the jump table gave it).
    #[inline(always)]
    fn descend(&self, c: &[u32; 3]) -> (u32, u8, u32) {
        let max_depth = self.params.max_depth;
        let (mut slot, mut depth) = self.jump.start(c, P::V::DIM, max_depth);
        let mut shift = (max_depth - depth) as u32;
        let mut at = UNPLACED;
        while !is_leaf(slot) {
            shift -= 1;
            at = self.child_toward(slot, c, shift);
            // SAFETY: `slot` is an internal node's (it is not a leaf's).
            slot = unsafe { self.child_slot(at) };
            depth += 1;
        }
        (slot, depth, at)
    }

    /// The slot at `at`, unchecked: the descent that asks for it is the hot loop of every
    /// lookup (5 % of `leaf_at` natively, 3 % in WebAssembly, side by side).
    ///
    /// # Safety
    /// `at` must be what `child_toward` gave for the slot of an internal node of this tree: the
    /// builder pushed the slots of every group it numbered, so a child's position lies in
    /// `slots` (checked in debug builds).
    #[inline(always)]
    unsafe fn child_slot(&self, at: u32) -> u32 {
        debug_assert!((at as usize) < self.slots.len());
        // SAFETY: the caller's promise, above.
        unsafe { *self.slots.get_unchecked(at as usize) }
    }

    /// Where in `slots` the child of the internal node `slot` lies that holds the finest cell
    /// `c`, the child's level `shift` levels above the finest: one bit of each coordinate.
    #[inline(always)]
    fn child_toward(&self, slot: u32, c: &[u32; 3], shift: u32) -> u32 {
        let mut child = 0;
        for (a, c) in c.iter().enumerate().take(P::V::DIM) {
            child |= ((c >> shift) & 1) << a;
        }
        child_position(slot, P::V::CHILDREN, child as usize) as u32
    }

    fn leaf_from_slot(&self, slot: u32, depth: u8) -> Leaf<P::V> {
        let surface = is_surface(slot);
        Leaf {
            depth,
            surface,
            direction: P::V::decode_unit(direction_bits(slot)),
            magnitude: self.magnitudes.get(depth, surface),
        }
    }

    /// The leaf holding a point given in the tree's own frame; `None` outside the surrounding
    /// volume, where the object exerts no force. O(depth).
    #[inline]
    pub fn leaf_at(&self, point: P::V) -> Option<Leaf<P::V>> {
        self.locate(point)
            .map(|(slot, depth)| self.leaf_from_slot(slot, depth))
    }

    /// As `leaf_at`, and where the point is, for `in_same_leaf` and `pieces_at`.
    #[inline(always)]
    pub fn locate_leaf(&self, point: P::V) -> Option<(Leaf<P::V>, Located)> {
        let coords = self.finest_coords(point)?;
        let (slot, depth, at) = self.descend(&coords);
        let leaf = self.leaf_from_slot(slot, depth);
        let surface = leaf.surface;
        Some((
            leaf,
            Located {
                coords,
                at,
                depth,
                surface,
            },
        ))
    }

    /// The leaf at `point` as a particle keeps it from step to step (`LeafKeeper`).
    #[inline]
    pub fn known_leaf(&self, point: P::V) -> KnownLeaf<P::V> {
        match self.finest_coords(point) {
            Some(c) => self.known_at(c),
            None => KnownLeaf::outside(),
        }
    }

    #[inline(never)]
    fn known_at(&self, c: [u32; 3]) -> KnownLeaf<P::V> {
        let (slot, depth, _) = self.descend(&c);
        self.known_from(&c, slot, depth)
    }

    /// The kept leaf of the leaf with slot `slot` at `depth` over the finest cell `c`.
    fn known_from(&self, c: &[u32; 3], slot: u32, depth: u8) -> KnownLeaf<P::V> {
        let leaf = self.leaf_from_slot(slot, depth);
        let shift = (self.params.max_depth - depth) as u32;
        let mut lo_side = [0.0; 4];
        for (lo, c) in lo_side.iter_mut().zip(c).take(P::V::DIM) {
            *lo = (c >> shift << shift) as f32;
        }
        let side = (1u32 << shift) as f32;
        lo_side[3] = side;
        let grid = self.grid();
        let (from, to) = (self.piece_bounds.min, self.piece_bounds.max);
        let units = |a: usize, at: f32| (at - grid.min.axis(a)) * grid.cells_per_unit;
        // Walls stand no higher than the pieces: a cell above them all is cut by none.
        let low = lo_side[1] < units(1, to.axis(1));
        let crosses = low
            && (0..P::V::DIM).filter(|&a| a != 1).any(|a| {
                let cut = |at: f32| {
                    let t = units(a, at);
                    lo_side[a] < t && t < lo_side[a] + side
                };
                cut(from.axis(a)) || cut(to.axis(a))
            });
        KnownLeaf {
            force: leaf.force(),
            lo_side: Vec4::from_array(lo_side),
            flags: INSIDE
                | if leaf.surface { SURFACE } else { 0 }
                | if crosses { AT_SIDE } else { 0 },
        }
    }

    /// What keeps particles' leaves from step to step (`LeafKeeper`).
    pub fn leaf_keeper(&self) -> LeafKeeper<'_, P> {
        LeafKeeper {
            grid: self.grid(),
            tree: self,
        }
    }

    /// Whether `point` lies in the leaf of `located` (a place in this tree): then a segment
    /// between the two stays inside that one cell, which is convex. False outside the volume.
    #[inline(always)]
    pub fn in_same_leaf(&self, located: &Located, point: P::V) -> bool {
        if !located.is_inside() {
            return false;
        }
        let shift = (self.params.max_depth - located.depth) as u32;
        let mut differ = 0u32;
        for a in 0..P::V::DIM {
            let t = (point.axis(a) - self.volume.min.axis(a)) * self.cells_per_unit;
            differ |= truncate(t) as u32 ^ located.coords[a];
        }
        differ >> shift == 0
    }

    /// The bounds of a located leaf's cell (which must be inside the volume).
    pub fn leaf_bounds(&self, located: &Located) -> Aabb<P::V> {
        self.cell_bounds(self.cell_of(located))
    }

    fn cell_of(&self, located: &Located) -> Cell {
        let shift = (self.params.max_depth - located.depth) as u32;
        Cell {
            depth: located.depth,
            coords: located.coords.map(|c| c >> shift),
        }
    }

    /// The pieces of a located leaf: empty for an empty leaf or outside the volume.
    #[inline]
    pub fn pieces_at(&self, located: &Located) -> &[u32] {
        if !located.surface {
            return &[];
        }
        if located.at == UNPLACED {
            return self.leaf_pieces(self.cell_of(located));
        }
        self.runs.run(located.at as usize)
    }

    /// Calls `visit` with the pieces of every surface leaf whose closed cell overlaps `bounds`
    /// (in the tree's frame), one leaf at a time, until it breaks; a piece in several leaves
    /// comes once per leaf. The exact checks beside the field use it to test only the pieces
    /// near a point, segment or triangle.
    pub fn for_each_surface_leaf_in(
        &self,
        bounds: &Aabb<P::V>,
        mut visit: impl FnMut(&[u32]) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let (volume_min, limit) = (self.volume.min, self.finest as f32);
        let mut lo = [0u32; 3];
        let mut hi = [0u32; 3];
        for a in 0..P::V::DIM {
            let t0 = (bounds.min.axis(a) - volume_min.axis(a)) * self.cells_per_unit;
            let t1 = (bounds.max.axis(a) - volume_min.axis(a)) * self.cells_per_unit;
            // Outside the volume on this axis (or NaN): no leaf is there.
            if !(t1 >= 0.0 && t0 <= limit) {
                return ControlFlow::Continue(());
            }
            lo[a] = (t0.max(0.0) as u32).min(self.finest - 1);
            hi[a] = (t1.min(limit) as u32).min(self.finest - 1);
        }
        // Start from the smallest node whose cell holds the whole box, not from the root.
        let differ = (0..P::V::DIM).fold(0, |d, a| d | (lo[a] ^ hi[a]));
        let common = self.params.max_depth - (u32::BITS - differ.leading_zeros()) as u8;
        let shift = (self.params.max_depth - common) as u32;
        let (at, cell) = self.node_over(Cell {
            depth: common,
            coords: lo.map(|c| c >> shift),
        });
        self.surface_leaves_under(at, cell, &lo, &hi, &mut visit)
    }

    /// The node on the way from the root to `cell` that is `cell` itself or the leaf the tree
    /// ends in above it, with its position in `slots`.
    pub(super) fn node_over(&self, cell: Cell) -> (usize, Cell) {
        let (mut at, mut here) = (0, Cell::ROOT);
        while here.depth < cell.depth && !is_leaf(self.slots[at]) {
            let shift = (cell.depth - here.depth - 1) as u32;
            let child = (0..P::V::DIM).fold(0, |n, a| n | ((cell.coords[a] >> shift) & 1) << a);
            at = child_position(self.slots[at], P::V::CHILDREN, child as usize);
            here = here.child(child as usize);
        }
        (at, here)
    }

    /// `for_each_surface_leaf_in` below the node at `at`, for finest coordinates `lo..=hi`.
    /// Recursive, at most `MAX_DEPTH` deep, so the per-particle path allocates nothing.
    fn surface_leaves_under(
        &self,
        at: usize,
        cell: Cell,
        lo: &[u32; 3],
        hi: &[u32; 3],
        visit: &mut impl FnMut(&[u32]) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let shift = (self.params.max_depth - cell.depth) as u32;
        let overlaps = (0..P::V::DIM)
            .all(|a| cell.coords[a] >= lo[a] >> shift && cell.coords[a] <= hi[a] >> shift);
        if !overlaps {
            return ControlFlow::Continue(());
        }
        let slot = self.slots[at];
        if is_leaf(slot) {
            let run = self.runs.run(at);
            return if run.is_empty() {
                ControlFlow::Continue(())
            } else {
                visit(run)
            };
        }
        for c in 0..P::V::CHILDREN {
            let child = child_position(slot, P::V::CHILDREN, c);
            self.surface_leaves_under(child, cell.child(c), lo, hi, visit)?;
        }
        ControlFlow::Continue(())
    }

    /// The pieces a leaf holds, by its cell: empty for an empty leaf or a cell that is not a leaf.
    pub fn leaf_pieces(&self, cell: Cell) -> &[u32] {
        let (at, here) = self.node_over(cell);
        if here != cell || !is_leaf(self.slots[at]) {
            return &[];
        }
        self.runs.run(at)
    }

    /// The paper's octree hit test: each point (an approaching object's triangle centroids, in
    /// this tree's frame) is located; points outside the volume are discarded. "The direction of
    /// this final force is computed by taking the average direction of the forces from all
    /// octants that had successful intersection tests. The magnitude of the force is computed as
    /// a function of the greatest leaf octant depth": here the magnitude of a leaf at that depth,
    /// with the surface multiplier if any hit leaf at that depth holds surface.
    pub fn hit_test(&self, points: impl IntoIterator<Item = P::V>) -> Hit<P::V> {
        let mut sum = P::V::default();
        let (mut hits, mut depth, mut surface) = (0u32, 0u8, false);
        for p in points {
            let Some((slot, d)) = self.locate(p) else {
                continue;
            };
            sum += P::V::decode_unit(direction_bits(slot));
            hits += 1;
            if d > depth {
                (depth, surface) = (d, is_surface(slot));
            } else if d == depth {
                surface |= is_surface(slot);
            }
        }
        if hits == 0 {
            return Hit::NONE;
        }
        Hit {
            direction: (sum * (1.0 / hits as f32)).normalize_or_zero(),
            magnitude: self.magnitudes.get(depth, surface),
            hits,
            depth,
            surface,
        }
    }

    /// Every node, internal ones included, level by level in child order: the order in which
    /// the build could be narrated, one level of splits at a time.
    pub fn nodes(&self) -> Vec<NodeInfo> {
        let mut out = Vec::new();
        let mut queue = std::collections::VecDeque::from([(0usize, Cell::ROOT)]);
        while let Some((at, cell)) = queue.pop_front() {
            let slot = self.slots[at];
            out.push(NodeInfo {
                cell,
                count: self.count(at),
                leaf: is_leaf(slot),
            });
            if !is_leaf(slot) {
                for c in 0..P::V::CHILDREN {
                    queue.push_back((child_position(slot, P::V::CHILDREN, c), cell.child(c)));
                }
            }
        }
        out
    }

    /// Every leaf, depth first in child order.
    pub fn leaves(&self) -> impl Iterator<Item = LeafInfo<P::V>> + '_ {
        // (position in `slots`, cell, the parent's piece count)
        let mut stack = vec![(0usize, Cell::ROOT, self.count(0))];
        std::iter::from_fn(move || {
            while let Some((at, cell, parent_count)) = stack.pop() {
                let slot = self.slots[at];
                if is_leaf(slot) {
                    let count = self.count(at);
                    return Some(LeafInfo {
                        cell,
                        bounds: self.cell_bounds(cell),
                        count,
                        averaged_from: if count > 0 { count } else { parent_count },
                        direction: P::V::decode_unit(direction_bits(slot)),
                        magnitude: self.magnitudes.get(cell.depth, is_surface(slot)),
                    });
                }
                for c in (0..P::V::CHILDREN).rev() {
                    let child = child_position(slot, P::V::CHILDREN, c);
                    stack.push((child, cell.child(c), self.count(at)));
                }
            }
            None
        })
    }
}
