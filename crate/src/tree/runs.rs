//! What a tree keeps of its surface leaves' pieces (`layout` documents the lists): the lists
//! themselves, for the exact checks beside the field, or, for a tree whose exact questions are
//! answered by something else (the terrain's, by its heightfield), only how many pieces each
//! leaf holds, for the overlay and the teaching views.

use super::layout::is_leaf;

/// A leaf's count in one byte below this, from it on in `Counts::large`.
const SMALL: u8 = u8::MAX;
const SMALL_U32: u32 = SMALL as u32;

#[derive(Clone, Debug, PartialEq)]
pub(super) enum Runs {
    /// The pieces of the node at position `i` are `pieces[starts[i]..starts[i + 1]]`.
    Listed {
        starts: Vec<u32>,
        pieces: Vec<u32>,
    },
    Counted(Counts),
}

/// Each node's piece count in a byte (0 for internal nodes, which `Tree::internal_counts`
/// has), and the few of `SMALL` or more by position, in order: the lists' index costs four
/// bytes a node and four a piece, this about one a node.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Counts {
    small: Vec<u8>,
    large: Vec<(u32, u32)>,
}

impl Runs {
    /// The pieces of the node at position `at`: empty for internal nodes, empty leaves, and
    /// every node of a tree that only counts.
    #[inline]
    pub(super) fn run(&self, at: usize) -> &[u32] {
        match self {
            Runs::Listed { starts, pieces } => {
                &pieces[starts[at] as usize..starts[at + 1] as usize]
            }
            Runs::Counted(_) => &[],
        }
    }

    /// How many pieces the leaf at position `at` holds.
    pub(super) fn count(&self, at: usize) -> u32 {
        match self {
            Runs::Listed { starts, .. } => starts[at + 1] - starts[at],
            Runs::Counted(counts) => match counts.small[at] {
                SMALL => {
                    let i = counts.large.partition_point(|&(p, _)| (p as usize) < at);
                    counts.large[i].1
                }
                small => small as u32,
            },
        }
    }

    /// Only the counts: each leaf's in `counts` (by position, as `slots`); internal nodes' are
    /// `Tree::internal_counts`.
    pub(super) fn counted(slots: &[u32], counts: &[u32]) -> Self {
        let mut large = Vec::new();
        let small = slots
            .iter()
            .zip(counts)
            .enumerate()
            .map(|(at, (&slot, &count))| match count {
                _ if !is_leaf(slot) => 0,
                0..SMALL_U32 => count as u8,
                _ => {
                    large.push((at as u32, count));
                    SMALL
                }
            })
            .collect();
        Runs::Counted(Counts { small, large })
    }

    pub(super) fn is_listed(&self) -> bool {
        matches!(self, Runs::Listed { .. })
    }

    /// Entries of the lists (a piece once per leaf it is in).
    pub(super) fn entries(&self) -> usize {
        match self {
            Runs::Listed { pieces, .. } => pieces.len(),
            Runs::Counted(_) => 0,
        }
    }

    pub(super) fn memory_bytes(&self) -> usize {
        match self {
            Runs::Listed { starts, pieces } => {
                std::mem::size_of_val(starts.as_slice()) + std::mem::size_of_val(pieces.as_slice())
            }
            Runs::Counted(Counts { small, large }) => {
                std::mem::size_of_val(small.as_slice()) + std::mem::size_of_val(large.as_slice())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::TreeParams;
    use crate::tree::layout::LEAF;

    #[test]
    fn counts_alone_keep_every_leafs_count_small_and_large() {
        // Leaves of 0, 3, 254, 255, 0 and 1,000 pieces, and an internal node (its count is
        // `Tree::internal_counts`').
        let lengths = [0u32, 3, 254, 255, 0, 1000, 7];
        let slots = [LEAF, LEAF, LEAF, LEAF, LEAF, LEAF, 0];
        let counted = Runs::counted(&slots, &lengths);
        for (at, &l) in lengths.iter().enumerate().take(6) {
            assert_eq!(counted.count(at), l, "node {at}");
            assert!(counted.run(at).is_empty());
        }
        assert_eq!(counted.entries(), 0);
        // A byte a node and two words for each of the two large counts.
        assert_eq!(counted.memory_bytes(), lengths.len() + 2 * 8);
        assert!(!counted.is_listed());
    }

    #[test]
    fn a_tree_that_only_counts_is_the_listing_tree_less_its_lists() {
        // The benchmark's terrain, both ways, as the world builds it and (leaves of hundreds of
        // pieces at max depth 4) shallow: the same slots, and every node's count the length of
        // the listing tree's run, for about a byte a node instead of the lists.
        use crate::tree::{Allowance, Lists, Octree};
        let world = crate::World::from_scene(&crate::Scene::benchmark()).expect("builds");
        let mesh = world.terrain_mesh();
        let shallow = TreeParams {
            max_depth: 4,
            ..world.scene().tree
        };
        for params in [world.scene().tree, shallow] {
            let listed = Octree::build(mesh, &params).expect("builds");
            let counts = Lists::CountsOnly;
            let counted = Octree::build_within(mesh, &params, Allowance::MAX, counts, &mut |_| {})
                .expect("builds");
            assert!(listed.lists_pieces() && !counted.lists_pieces());
            assert_eq!(listed.slots, counted.slots);
            assert_eq!(listed.internal_counts, counted.internal_counts);
            for at in 0..listed.slots.len() {
                assert_eq!(listed.count(at), counted.count(at), "node {at}");
            }
            let saved = listed.memory_bytes() - counted.memory_bytes();
            let lists = 4 * (listed.slots.len() + 1 + listed.piece_entries());
            assert_eq!(saved, lists - counted.piece_index_bytes());
        }
        let most = Octree::build(mesh, &shallow)
            .unwrap()
            .leaves()
            .map(|l| l.count)
            .max();
        assert!(most > Some(255), "a count past a byte: {most:?}");
        assert_eq!(
            world.terrain_tree().slots,
            Octree::build(mesh, &world.scene().tree).unwrap().slots
        );
        assert!(!world.terrain_tree().lists_pieces());
    }
}
