//! The benches' thread pools: a timing on one thread or on every core, with `threads`.

/// A pool of `threads` threads with `threads`; without it everything runs on this one.
#[cfg(feature = "threads")]
pub type Pool = rayon::ThreadPool;
#[cfg(not(feature = "threads"))]
pub struct Pool;

#[cfg(feature = "threads")]
pub fn pool(threads: usize) -> Pool {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build();
    pool.expect("a thread pool")
}
#[cfg(not(feature = "threads"))]
pub fn pool(_threads: usize) -> Pool {
    Pool
}

/// Runs `f` on `pool`'s threads. Its hand-off to the pool and back took 10-30 µs on the
/// development machine: criterion's one-thread cases (step.rs) include it, and `turns.rs`, whose
/// figures `npm run bench` judges by, times inside `f` instead.
pub fn on<R: Send>(pool: &Pool, f: impl FnOnce() -> R + Send) -> R {
    #[cfg(feature = "threads")]
    return pool.install(f);
    #[cfg(not(feature = "threads"))]
    {
        let Pool = pool;
        f()
    }
}
