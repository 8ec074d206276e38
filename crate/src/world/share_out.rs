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
//! In WebAssembly a helper then stays awake for the next pass a while (`lingering`): there
//! rayon's idle threads sleep at once, and the benchmark's steps one after another each woke the
//! other thread anew, too late to share much of a 0.4 ms step; on the bench page two threads
//! went from 1.09-1.10 times as fast as one to 1.80-1.95 (two runs before, nine after, of which
//! one gave 1.30). Natively rayon's idle threads
//! already look for work a while before they sleep (yielding their core between looks), and a
//! helper that waited busily there lost more than it won (`scoped`).
//!
//! Which thread moves which chunk does not change what a step does: each chunk's particles read
//! only the objects, and what is summed across chunks is integer counts (`mover::CHUNK`).

use std::marker::PhantomData;
use std::ptr::null_mut;
use std::sync::atomic::{AtomicBool, AtomicPtr, AtomicUsize, Ordering};

/// Calls `work(i)` once for each `i` in `0..count`, on this thread and on as many of rayon's
/// as there are cores beside it.
pub(super) fn each_chunk(count: usize, work: impl Fn(usize) + Sync) {
    let way = if cfg!(target_arch = "wasm32") {
        lingering
    } else {
        scoped
    };
    share(way, count, &work);
}

/// A way of sharing a pass out: the pass, and how many helpers it wants.
type Way = fn(&Pass, usize);

fn share(way: Way, count: usize, work: &(dyn Fn(usize) + Sync)) {
    let pass = Pass {
        work,
        count,
        next: AtomicUsize::new(0),
    };
    // The pool has a thread a core; a thread outside it takes the place of one of them.
    way(
        &pass,
        (rayon::current_num_threads() - 1).min(count.saturating_sub(1)),
    );
}

/// One pass of `each_chunk`: the work, and the next chunk not yet taken.
struct Pass<'a> {
    work: &'a (dyn Fn(usize) + Sync),
    count: usize,
    next: AtomicUsize,
}

impl Pass<'_> {
    fn take(&self) {
        loop {
            let i = self.next.fetch_add(1, Ordering::Relaxed);
            if i >= self.count {
                break;
            }
            (self.work)(i);
        }
    }
}

/// The most times the asking thread looks for the others' last chunks to be done before it
/// leaves the waiting to rayon (which may put it to sleep), in `scoped`. A chunk takes tens of
/// microseconds, and a look is a load and a pause instruction, so this many outlast a chunk.
/// Not tuned: a bound, so that a helper taken off its core is not waited for busily.
const MOST_LOOKS: u32 = 10_000;

/// `pass` on this thread and `helpers` of rayon's jobs, each spawned for this pass alone.
fn scoped(pass: &Pass, helpers: usize) {
    let (started, finished) = (AtomicUsize::new(0), AtomicUsize::new(0));
    rayon::in_place_scope(|scope| {
        for _ in 0..helpers {
            scope.spawn(|_| {
                started.fetch_add(1, Ordering::Relaxed);
                pass.take();
                finished.fetch_add(1, Ordering::Release);
            });
        }
        pass.take();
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

/// The pass helpers may join, while `STATE` is `OPEN` (`lingering`): one at a time in the
/// process, its asking thread holding `OWNED`; another asking thread meanwhile works its pass
/// alone.
static PASS: AtomicPtr<Pass<'static>> = AtomicPtr::new(null_mut());
static OWNED: AtomicBool = AtomicBool::new(false);
/// `OPEN` while helpers may join `PASS`; the helpers inside it, in units of `ONE_HELPER` (no
/// more than a pool's threads); the pass's number, in units of `ONE_PASS`, so that a helper done
/// with a pass does not join it again (16 bits of it on wasm32: after a wrap a helper may skip
/// one pass). A helper joins by a compare-and-swap that needs `OPEN`, so none can join after the
/// asking thread closes the pass, and the asking thread returns (and its pass ends) only once
/// none is inside. Every write of it is a read-modify-write, so that each continues the release
/// sequences before it: a plain store would break the orderings below.
static STATE: AtomicUsize = AtomicUsize::new(0);
const OPEN: usize = 1;
const ONE_HELPER: usize = 2;
const HELPERS_INSIDE: usize = 0xfffe;
const ONE_PASS: usize = 0x1_0000;
/// Helpers spawned and not yet gone (each one of rayon's jobs, `help`): queued, at work, waiting
/// for a pass, or leaving. One about to leave still counts, so a pass may get less help than it
/// asks for; the next one spawns again.
static HELPERS: AtomicUsize = AtomicUsize::new(0);

/// How many looks a helper makes for the next pass before it leaves (and rayon may put its
/// thread to sleep): in WebAssembly, where a look is a load, about half a millisecond, longer
/// than the serial work between one substep's pass and the next, or between steps run one after
/// another, and far shorter than a frame. libgomp's threads wait this way too (GOMP_SPINCOUNT).
/// Natively, where only the tests take this way, a look waits a pause instruction, and fewer
/// last about as long.
const LINGER: u32 = if cfg!(target_arch = "wasm32") {
    500_000
} else {
    20_000
};

/// Looks the asking thread makes for its helpers' last chunks to be done between yields of
/// its core (natively, to a helper taken off it; in WebAssembly a yield is nothing, and the
/// asking thread looks until the helper is done).
const LOOKS_BEFORE_YIELD: u32 = 10_000;

/// `pass` on this thread and on helpers that stay for the next passes (`help`): as many as
/// `helpers` spawned, fewer when some are still leaving, and none while another thread's pass
/// is open.
fn lingering(pass: &Pass, helpers: usize) {
    if helpers == 0 || OWNED.swap(true, Ordering::Acquire) {
        pass.take();
        return;
    }
    PASS.store(
        (pass as *const Pass).cast_mut().cast::<Pass<'static>>(),
        Ordering::Relaxed,
    );
    STATE.fetch_add(ONE_PASS | OPEN, Ordering::Release);
    // Closes the pass however this returns, a panic of `work` on this thread too: no helper
    // may find it open, or be inside it, once its `Pass` is gone.
    let _open = Opened;
    for _ in HELPERS.load(Ordering::Relaxed)..helpers {
        HELPERS.fetch_add(1, Ordering::Relaxed);
        rayon::spawn(help);
    }
    pass.take();
}

/// An open pass of `lingering`'s, closed when this is dropped.
struct Opened;

impl Drop for Opened {
    fn drop(&mut self) {
        STATE.fetch_and(!OPEN, Ordering::Relaxed);
        // Every chunk is taken (or this thread is unwinding): a helper inside is on its last.
        let mut looks = 0u32;
        while STATE.load(Ordering::Acquire) & HELPERS_INSIDE != 0 {
            looks += 1;
            if looks.is_multiple_of(LOOKS_BEFORE_YIELD) {
                std::thread::yield_now();
            } else {
                std::hint::spin_loop();
            }
        }
        OWNED.store(false, Ordering::Release);
    }
}

/// A helper of `lingering`: joins each pass it finds open, until it has found none for `LINGER`
/// looks.
fn help() {
    // Counted out however this returns (a pool with a panic handler goes on after a panic).
    let _spawned = Spawned;
    let mut idle = 0;
    let mut last = None;
    loop {
        let state = STATE.load(Ordering::Relaxed);
        let number = state / ONE_PASS;
        if state & OPEN != 0 && last != Some(number) {
            if STATE
                .compare_exchange_weak(
                    state,
                    state + ONE_HELPER,
                    Ordering::Acquire,
                    Ordering::Relaxed,
                )
                .is_ok()
            {
                let _inside = Inside;
                // SAFETY: the pass was open when this helper joined it, and its asking thread
                // keeps it alive until no helper is inside (`Opened`).
                let pass = unsafe { &*PASS.load(Ordering::Relaxed) };
                pass.take();
                last = Some(number);
                idle = 0;
            }
            continue;
        }
        if idle == LINGER {
            break;
        }
        idle += 1;
        std::hint::spin_loop();
    }
}

/// A helper inside the open pass, let out when this is dropped: after its chunks, or as a panic
/// in one unwinds, so that the asking thread is not left waiting.
struct Inside;

impl Drop for Inside {
    fn drop(&mut self) {
        STATE.fetch_sub(ONE_HELPER, Ordering::Release);
    }
}

/// A spawned helper, counted out of `HELPERS` when this is dropped.
struct Spawned;

impl Drop for Spawned {
    fn drop(&mut self) {
        HELPERS.fetch_sub(1, Ordering::Relaxed);
    }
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

    /// Both ways, whichever `each_chunk` takes on this machine.
    const WAYS: [(&str, Way); 2] = [("scoped", scoped), ("lingering", lingering)];

    /// Each chunk's number, counted as it is worked; counted late on every thread but the one
    /// that asks, so that a pass that ended before its helpers were done would miss it.
    fn worked(count: usize, ask: impl FnOnce(&(dyn Fn(usize) + Sync))) -> Vec<u32> {
        let seen = Mutex::new(vec![0u32; count]);
        let asker = std::thread::current().id();
        ask(&|i| {
            if std::thread::current().id() != asker {
                std::thread::sleep(std::time::Duration::from_micros(100));
            }
            seen.lock().unwrap()[i] += 1;
        });
        seen.into_inner().unwrap()
    }

    #[test]
    fn every_chunk_is_worked_once_from_inside_and_outside_the_pool() {
        for (name, way) in WAYS {
            for count in [0, 1, 2, 7, 100] {
                // From a thread outside every pool (the test's), as the browser's engine worker
                // asks, on rayon's global pool.
                let seen = worked(count, |w| share(way, count, w));
                assert_eq!(seen, vec![1; count], "{name}, {count} chunks");
                // From one of a pool's threads, as `install` runs a step, on pools of every size.
                for threads in [1, 2, 3, 8] {
                    let pool = rayon::ThreadPoolBuilder::new()
                        .num_threads(threads)
                        .build()
                        .unwrap();
                    let seen = worked(count, |w| pool.install(|| share(way, count, w)));
                    assert_eq!(
                        seen,
                        vec![1; count],
                        "{name}, {threads} threads, {count} chunks"
                    );
                }
            }
        }
    }

    #[test]
    fn every_chunk_is_worked_once_when_threads_ask_at_once_pass_after_pass() {
        // Helpers that wait for the next pass, and askers that find the passes taken by
        // another (which work theirs alone): each pass of each asker still works each chunk once.
        for (name, way) in WAYS {
            std::thread::scope(|s| {
                for asker in 0..4 {
                    s.spawn(move || {
                        for pass in 0..200 {
                            let count = 1 + (asker * 7 + pass) % 40;
                            let seen = worked(count, |w| share(way, count, w));
                            assert_eq!(seen, vec![1; count], "{name}, asker {asker}, pass {pass}");
                        }
                    });
                }
            });
        }
    }

    #[test]
    fn helpers_take_chunks_of_passes_one_after_another() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(3)
            .build()
            .unwrap();
        for (name, way) in WAYS {
            let asker = Mutex::new(None);
            let by_others = AtomicUsize::new(0);
            pool.install(|| {
                *asker.lock().unwrap() = Some(std::thread::current().id());
                for _ in 0..50 {
                    share(way, 8, &|_| {
                        std::thread::sleep(std::time::Duration::from_micros(50));
                        if Some(std::thread::current().id()) != *asker.lock().unwrap() {
                            by_others.fetch_add(1, Ordering::Relaxed);
                        }
                    });
                }
            });
            assert!(
                by_others.into_inner() > 0,
                "{name}: the asking thread did every chunk"
            );
        }
    }

    #[test]
    fn a_panic_in_a_pass_leaves_no_pass_open_and_no_thread_waiting() {
        // A helper's panic, caught by its pool: the asking thread is not left waiting for it.
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(3)
            .panic_handler(|_| {})
            .build()
            .unwrap();
        pool.install(|| {
            let asker = std::thread::current().id();
            share(lingering, 40, &|_| {
                std::thread::sleep(std::time::Duration::from_micros(50));
                assert_eq!(std::thread::current().id(), asker, "a helper's chunk");
            });
        });
        // The asking thread's panic: it unwinds out of the pass, and later passes, helped
        // again, still work every chunk once.
        let asker = std::thread::current().id();
        let asked = std::panic::catch_unwind(|| {
            share(lingering, 40, &|_| {
                std::thread::sleep(std::time::Duration::from_micros(50));
                // On this thread alone: on a helper of the global pool a panic aborts.
                assert_ne!(
                    std::thread::current().id(),
                    asker,
                    "the asking thread's chunk"
                );
            })
        });
        assert!(asked.is_err());
        for count in [3, 40] {
            assert_eq!(
                worked(count, |w| share(lingering, count, w)),
                vec![1; count]
            );
        }
    }
}
