//! The build on every core (`threads`): the first levels of a large tree hand their children's
//! subtrees to rayon, each built by a builder of its own as the single-threaded build would
//! build it, then put behind their parent in child order, so that the tree is the same, slot for
//! slot, on any number of threads. The thread that asked for the tree keeps reporting progress
//! (a page's callback can only be called there) until they are done.

use super::{Builder, NOT_SURFACE};
use crate::geometry::{Primitive, Vector};
use crate::tree::layout::is_leaf;
use crate::tree::{Cell, TreeError};
use std::ops::Range;

/// One child's subtree as its own builder left it: its root at slot 0, its groups numbered from
/// 0, its surface leaves' runs from 0 of its own piece list.
struct Subtree {
    slots: Vec<u32>,
    counts: Vec<u32>,
    leaf_starts: Vec<u32>,
    leaf_pieces: Vec<u32>,
    leaf_count: usize,
    deepest: u8,
    done: f64,
}

impl<P: Primitive> Builder<'_, P> {
    /// Builds the subtrees of these children (their slot, list of pieces in `scratch`, and
    /// cell) side by side, and puts each behind this builder's slots, in order.
    pub(super) fn build_spread(
        &mut self,
        children: Vec<(usize, Range<usize>, Cell)>,
    ) -> Result<(), TreeError> {
        use std::sync::OnceLock;
        use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
        /// Progress in fixed point: a subtree's share of the volume in units of 2^-40.
        const UNIT: f64 = (1u64 << 40) as f64;
        let places: Vec<usize> = children.iter().map(|&(at, _, _)| at).collect();
        // Each job owns its list of pieces, which its builder takes as its scratch.
        let jobs: Vec<(Vec<u32>, Cell)> = children
            .into_iter()
            .map(|(_, list, cell)| (self.scratch[list].to_vec(), cell))
            .collect();
        let results: Vec<OnceLock<Result<Subtree, TreeError>>> =
            jobs.iter().map(|_| OnceLock::new()).collect();
        let (done, left) = (AtomicU64::new(0), AtomicUsize::new(jobs.len()));
        let shared = self.shared;
        let base = self.done;
        let progress = &mut self.progress;
        rayon::in_place_scope(|scope| {
            for ((items, cell), result) in jobs.into_iter().zip(&results) {
                let (done, left) = (&done, &left);
                scope.spawn(move |_| {
                    let mut reported = 0.0;
                    let mut report = |now: f32| {
                        let now = f64::from(now);
                        done.fetch_add(((now - reported) * UNIT) as u64, Ordering::Relaxed);
                        reported = now;
                    };
                    let count = items.len();
                    let mut builder = Builder::new(shared, items, &mut report);
                    let built = builder.node(0, 0..count, cell).map(|()| {
                        builder.encode_pending();
                        builder.into_subtree()
                    });
                    let _ = result.set(built);
                    left.fetch_sub(1, Ordering::Release);
                });
            }
            // Here, on the asking thread, while they work: a report a hundredth of the volume
            // apart, and one every hundred looks whatever the volume, as the single-threaded
            // build says it is still at work; between looks, the thread helps if it is one of
            // the pool's, else it waits a millisecond. One of the pool's with nothing to help
            // with (the last subtrees are being built on other threads) looks again at once,
            // without counting it: a millisecond's sleep there left a core idle at the end of
            // every spread. With this and `both` (build.rs), two threads built the benchmark
            // terrain 1.70 times as fast as one, from 1.60 (medians of 8 alternating runs of the
            // old and new code, 16 builds each).
            let (mut last, mut looks) = (base, 0u32);
            while left.load(Ordering::Acquire) > 0 {
                let looked = match rayon::yield_now() {
                    Some(rayon::Yield::Executed) => true,
                    Some(rayon::Yield::Idle) => {
                        std::thread::yield_now();
                        false
                    }
                    None => {
                        std::thread::sleep(std::time::Duration::from_millis(1));
                        true
                    }
                };
                looks += looked as u32;
                let now = base + done.load(Ordering::Relaxed) as f64 / UNIT;
                if now >= last + 0.01 || looked && looks % 100 == 0 {
                    (progress)(now as f32);
                    last = now;
                }
            }
        });
        for (at, result) in places.into_iter().zip(results) {
            let subtree = result.into_inner().expect("every job set its result")?;
            self.splice(at, subtree)?;
        }
        Ok(())
    }

    fn into_subtree(self) -> Subtree {
        Subtree {
            slots: self.slots,
            counts: self.counts,
            leaf_starts: self.leaf_starts,
            leaf_pieces: self.leaf_pieces,
            leaf_count: self.leaf_count,
            deepest: self.deepest,
            done: self.done,
        }
    }

    /// Puts `subtree` at slot `at` (its root) and behind the slots made so far (the rest), as
    /// the single-threaded build would have made it there: its groups renumbered after this
    /// builder's, its leaves' runs after this builder's pieces; then the tree's allowance, over
    /// the whole (each subtree had all of it).
    fn splice(&mut self, at: usize, subtree: Subtree) -> Result<(), TreeError> {
        let groups = ((self.slots.len() - 1) / P::V::CHILDREN) as u32;
        let pieces = self.leaf_pieces.len() as u32;
        let slot = |s: u32| if is_leaf(s) { s } else { s + groups };
        let start = |s: u32| if s == NOT_SURFACE { s } else { s + pieces };
        self.slots[at] = slot(subtree.slots[0]);
        self.slots
            .extend(subtree.slots[1..].iter().map(|&s| slot(s)));
        self.counts.extend_from_slice(&subtree.counts[1..]);
        self.leaf_starts[at] = start(subtree.leaf_starts[0]);
        self.leaf_starts
            .extend(subtree.leaf_starts[1..].iter().map(|&s| start(s)));
        self.leaf_pieces.extend_from_slice(&subtree.leaf_pieces);
        self.leaf_count += subtree.leaf_count;
        self.deepest = self.deepest.max(subtree.deepest);
        self.done += subtree.done;
        let limits = self.shared.allowance;
        if self.slots.len() > limits.nodes {
            return Err(TreeError::TooManyNodes {
                limit: limits.nodes,
            });
        }
        if self.leaf_pieces.len() > limits.pieces {
            return Err(TreeError::TooManyPieces {
                limit: limits.pieces,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::Lists;
    use crate::geometry::Triangle;
    use crate::tree::{Allowance, Octree};
    use crate::{Scene, World};

    /// The benchmark's terrain (130,000 triangles) spread over threads, or (`spread_depth` 0)
    /// built as without `threads`, keeping its `lists` or not, with the progress it reported: on a pool of `threads` if
    /// given (the asking thread then one of the pool's), else from this thread on rayon's
    /// global pool (as the app's worker asks).
    fn terrain_tree(threads: Option<usize>, spread_depth: u8, lists: Lists) -> (Octree, Vec<f32>) {
        let scene = Scene::benchmark();
        let world = World::from_scene(&scene).expect("the benchmark builds");
        let triangles: Vec<Triangle> = world.terrain_mesh().triangles().collect();
        let mut reports = Vec::new();
        let mut build = || {
            Octree::build_spread_above(
                &triangles,
                &scene.tree,
                None,
                Allowance::MAX,
                lists,
                &mut |done| reports.push(done),
                spread_depth,
            )
            .expect("the terrain's tree builds")
        };
        let tree = match threads {
            Some(n) => {
                let pool = rayon::ThreadPoolBuilder::new().num_threads(n).build();
                pool.expect("a pool").install(build)
            }
            None => build(),
        };
        (tree, reports)
    }

    /// Progress that goes from 0 to 1 without going back.
    fn check(reports: &[f32]) {
        assert!(reports.windows(2).all(|w| w[0] <= w[1]), "{reports:?}");
        assert!(
            reports.iter().all(|r| (0.0..=1.0).contains(r)),
            "{reports:?}"
        );
        assert_eq!(reports.last(), Some(&1.0));
    }

    #[test]
    fn a_tree_built_on_many_threads_is_the_single_threaded_one_slot_for_slot() {
        for lists in [Lists::Kept, Lists::CountsOnly] {
            same_on_threads(lists);
        }
    }

    fn same_on_threads(lists: Lists) {
        let (one, _) = terrain_tree(Some(1), 0, lists);
        assert!(one.leaf_count > 10_000, "a tree worth spreading");
        for threads in [1, 2, 3, 8] {
            let (many, reports) = terrain_tree(Some(threads), super::super::SPREAD_DEPTH, lists);
            check(&reports);
            assert!(one.slots == many.slots, "slots differ on {threads} threads");
            let counts = one.internal_counts == many.internal_counts;
            assert!(counts, "counts differ on {threads} threads");
            let runs = one.runs == many.runs;
            assert!(runs, "leaves' runs or pieces differ on {threads} threads");
            assert_eq!(one.leaf_count, many.leaf_count);
            assert_eq!(one.deepest, many.deepest);
        }
    }

    #[test]
    fn a_tree_spread_over_threads_reports_its_progress_while_it_builds() {
        // Asked from outside the pool, as the app's worker asks: the asking thread reports while
        // the pool builds, so a progress bar moves on (the single-threaded build: about 70
        // reports here), not only at the end.
        let (_, spread) = terrain_tree(None, super::super::SPREAD_DEPTH, Lists::Kept);
        check(&spread);
        let between = spread.iter().filter(|&&r| r > 0.0 && r < 1.0).count();
        assert!(
            between >= 10,
            "{between} reports between 0 and 1: {spread:?}"
        );
    }
}
