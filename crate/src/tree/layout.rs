//! The flat node layout, written down once.
//!
//! Every node of the tree is one `u32` slot in `Tree::slots`: the root at position 0, then the
//! children of each internal node as `CHILDREN` consecutive slots (a *group*); an internal
//! node's slot holds the number of its children's group. A leaf's slot holds everything a query
//! needs: a flag for whether it holds surface, and its repulsion direction, encoded in 30 bits
//! (`Vector::encode_unit`). Its depth is known on the way down and its magnitude follows from
//! depth and surface (`forces::magnitude`), so a query touches one slot per level and nothing
//! else. `Tree::internal_counts` has each internal node's piece count, by the number of its
//! children's group, which only the enumeration of nodes and leaves reads (a leaf's count is
//! the length of its piece list, below).
//!
//! Each surface leaf also knows its pieces, for the exact checks that the field cannot give (the
//! guard against crossings, the stats' collision counts): `pieces` lists piece indices
//! (into the mesh or polyline the tree was built from) leaf after leaf in slot order, and
//! `starts`, one longer than `slots`, says where each node's run begins, so the pieces of
//! the node at position `i` are `pieces[starts[i]..starts[i + 1]]`: empty for internal nodes and
//! empty leaves. A piece that overlaps several leaves is listed in each (as three-mesh-bvh keeps
//! a leaf as a range of one primitive list, but without reordering the mesh). Both live in
//! `Tree::runs` (`runs.rs`), which a tree whose exact questions something else answers (the
//! terrain's: its heightfield) does without, keeping each leaf's count in a byte
//! (`Lists::CountsOnly`).
//!
//! ```text
//! bit 31      30         29..0
//!     LEAF=1  SURFACE    direction
//!     LEAF=0  (group number, 31 bits)
//! ```
//! Child order inside a group: bit `a` of the child number is the upper half along axis `a`
//! (x = bit 0, y = bit 1, z = bit 2), so the child of a cell is `coords << 1 | bit` per axis.

pub(crate) const LEAF: u32 = 1 << 31;
const SURFACE: u32 = 1 << 30;
pub(crate) const DIRECTION_BITS: u32 = 30;
const DIRECTION: u32 = (1 << DIRECTION_BITS) - 1;

// Group numbers must stay clear of the leaf flag.
const _: () = assert!(super::MAX_NODES < LEAF as usize);

#[inline(always)]
pub(crate) fn is_leaf(slot: u32) -> bool {
    slot & LEAF != 0
}

#[inline(always)]
pub(crate) fn is_surface(slot: u32) -> bool {
    slot & SURFACE != 0
}

#[inline(always)]
pub(crate) fn direction_bits(slot: u32) -> u32 {
    slot & DIRECTION
}

/// Where child `child` of the internal node with slot `slot` lies in `slots`.
#[inline(always)]
pub(crate) fn child_position(slot: u32, children: usize, child: usize) -> usize {
    1 + slot as usize * children + child
}

pub(crate) fn leaf_slot(direction_bits: u32, surface: bool) -> u32 {
    debug_assert!(direction_bits <= DIRECTION);
    LEAF | if surface { SURFACE } else { 0 } | direction_bits
}

pub(crate) fn internal_slot(group: usize) -> u32 {
    debug_assert!(group < LEAF as usize);
    group as u32
}
