//! The flat node layout, written down once.
//!
//! Every node of the tree is one `u32` slot. The children of an internal node are `CHILDREN`
//! consecutive slots (a *group*) in `Tree::slots`; the internal node's own slot holds the index of
//! that group. A leaf's slot holds the index of its repulsion direction in `Tree::directions`,
//! and a flag for whether it holds surface. Nothing else is stored per leaf: its depth is known
//! on the way down and its magnitude follows from depth and surface (`forces::magnitude`).
//!
//! ```text
//! bit 31      30         29..0
//!     LEAF=1  SURFACE    direction index
//!     LEAF=0  (group index, 31 bits)
//! ```
//! Child order inside a group: bit `a` of the child number is the upper half along axis `a`
//! (x = bit 0, y = bit 1, z = bit 2), so the child of a cell is `coords << 1 | bit` per axis.

pub(crate) const LEAF: u32 = 1 << 31;
pub(crate) const SURFACE: u32 = 1 << 30;
const INDEX: u32 = SURFACE - 1;

// A tree has fewer direction entries than nodes, so every index fits beside the flags.
const _: () = assert!(super::MAX_NODES as u32 <= INDEX);

#[inline(always)]
pub(crate) fn is_leaf(slot: u32) -> bool {
    slot & LEAF != 0
}

#[inline(always)]
pub(crate) fn is_surface(slot: u32) -> bool {
    slot & SURFACE != 0
}

#[inline(always)]
pub(crate) fn direction_index(slot: u32) -> usize {
    (slot & INDEX) as usize
}

#[inline(always)]
pub(crate) fn group_index(slot: u32) -> usize {
    slot as usize
}

pub(crate) fn leaf_slot(direction: u32, surface: bool) -> u32 {
    debug_assert!(direction <= INDEX);
    LEAF | if surface { SURFACE } else { 0 } | direction
}

pub(crate) fn internal_slot(group: u32) -> u32 {
    debug_assert!(group < LEAF);
    group
}
