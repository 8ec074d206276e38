//! A substep's chunks of particles handed out on every core (`threads`), the thread that steps
//! the world among those that take them. rayon's parallel iterators, asked from a thread outside
//! the pool (the browser's engine worker is one), put the whole pass on the pool and put the
//! asking thread to sleep until it is done: each substep waited for two threads to wake, one of
//! the pool's and then the asking one. Here the asking thread starts on the chunks at
//! once, the pool's threads join it as they wake, and each takes the next chunk not yet taken;
//! the asking thread waits for the last chunks of the others without sleeping, as those take
//! less time than being woken would. In the browser's threaded module the benchmark's step on
//! two threads went from a median of 1.3 ms to 0.78 (seven bench-page runs of each, in turns).
//!
//! Which thread moves which chunk does not change what a step does: each chunk's particles read
//! only the objects, and what is summed across chunks is integer counts (`mover::CHUNK`).

use std::marker::PhantomData;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The most times the asking thread looks for the others' last chunks to be done before it
/// leaves the waiting to rayon (which may put it to sleep). A chunk takes tens of microseconds;
/// natively a look is a load and a pause instruction, so this many outlast a chunk, but in
/// WebAssembly a look is a load alone (no pause), and a helper still at work after some
/// microseconds is waited for by rayon. Not tuned: a bound, so that a helper taken off its core
/// is not waited for busily.
const MOST_LOOKS: u32 = 10_000;

/// Calls `work(i)` once for each `i` in `0..count`, on this thread and on as many of rayon's
/// as there are cores beside it.
pub(super) fn each_chunk(count: usize, work: impl Fn(usize) + Sync) {
    let next = AtomicUsize::new(0);
    let take = || {
        loop {
            let i = next.fetch_add(1, Ordering::Relaxed);
            if i >= count {
                break;
            }
            work(i);
        }
    };
    // The pool has a thread a core; a thread outside it takes the place of one of them.
    let helpers = (rayon::current_num_threads() - 1).min(count.saturating_sub(1));
    let (started, finished) = (AtomicUsize::new(0), AtomicUsize::new(0));
    rayon::in_place_scope(|scope| {
        for _ in 0..helpers {
            scope.spawn(|_| {
                started.fetch_add(1, Ordering::Relaxed);
                take();
                finished.fetch_add(1, Ordering::Release);
            });
        }
        take();
        // Every chunk is taken: a helper still at work is on its last. One that has not
        // started will find none, and is not waited for here.
        let mut looks = 0;
        while finished.load(Ordering::Acquire) < started.load(Ordering::Relaxed)
            && looks < MOST_LOOKS
        {
            looks += 1;
            std::hint::spin_loop();
        }
    });
}

/// A slice cut into chunks of `size`, for `each_chunk`'s takers: each takes its own chunk by
/// number, while the others take theirs.
pub(super) struct Chunks<'a, T> {
    start: *mut T,
    len: usize,
    size: usize,
    slice: PhantomData<&'a mut [T]>,
}

// SAFETY: a `Chunks` hands out disjoint parts of a slice it holds mutably (`get`'s contract), so
// it may be shared with the threads that take them, as `par_chunks_mut` may.
unsafe impl<T: Send> Sync for Chunks<'_, T> {}

impl<'a, T> Chunks<'a, T> {
    pub(super) fn new(slice: &'a mut [T], size: usize) -> Self {
        Self {
            start: slice.as_mut_ptr(),
            len: slice.len(),
            size,
            slice: PhantomData,
        }
    }

    /// Chunk `i` (the last may be short).
    ///
    /// # Safety
    /// No chunk may be got twice while the `Chunks` lives (`each_chunk` numbers each once).
    pub(super) unsafe fn get(&self, i: usize) -> &'a mut [T] {
        let from = (i * self.size).min(self.len);
        let to = (from + self.size).min(self.len);
        // SAFETY: `from..to` lies in the slice, and no one else holds it (the contract above).
        unsafe { std::slice::from_raw_parts_mut(self.start.add(from), to - from) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    /// Each chunk's number, counted as it is worked.
    fn worked(count: usize, ask: impl FnOnce(&(dyn Fn(usize) + Sync))) -> Vec<u32> {
        let seen = Mutex::new(vec![0u32; count]);
        ask(&|i| seen.lock().unwrap()[i] += 1);
        seen.into_inner().unwrap()
    }

    #[test]
    fn every_chunk_is_worked_once_from_inside_and_outside_the_pool() {
        for count in [0, 1, 2, 7, 100] {
            // From a thread outside every pool (the test's), as the browser's engine worker asks,
            // on rayon's global pool.
            assert_eq!(worked(count, |w| each_chunk(count, w)), vec![1; count]);
            // From one of a pool's threads, as `install` runs a step, on pools of every size.
            for threads in [1, 2, 3, 8] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                let seen = worked(count, |w| pool.install(|| each_chunk(count, w)));
                assert_eq!(seen, vec![1; count], "{threads} threads, {count} chunks");
            }
        }
    }
}
