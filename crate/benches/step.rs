//! One full step of the benchmark scene (`Scene::benchmark`): 100,000 particles located in the
//! terrain's octree, summed with the uniform fields and integrated; and, apart, the measurement
//! of all particles against the terrain that `World::stats` makes, the step with the guard off
//! (the guard's price), the integrator alone over the same particles (the floor a step is
//! measured against), and with `threads` the step on every core (asked from outside the pool).
//! Run with `cargo bench --features threads --bench step`.
//!
//! The world is stepped 16 times first, so the particles have been sorted along the Morton
//! curve once, as in any running world; the in-browser benchmark (web/src/bench) does the same.

use criterion::BatchSize::PerIteration;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use octofield::Scene;
use pools::{on, pool};
use std::hint::black_box;

mod pools;
mod worlds;

fn step(c: &mut Criterion) {
    let scene = Scene::benchmark();
    let world = worlds::benchmark(true);
    let unguarded = worlds::benchmark(false);
    let one = pool(1);
    let mut group = c.benchmark_group("world");
    group.sample_size(30);
    group.throughput(Throughput::Elements(scene.emitters[0].count as u64));
    group.bench_function("stats (measure 100k particles)", |b| {
        b.iter(|| black_box(world.stats()))
    });
    // Every step timed is the 17th from the same world (a copy made outside the timing), as in
    // the browser: thousands of steps in a row would blow the cloud off the terrain, into free
    // fall and, for the floor, into velocities that decay into subnormal floats.
    // One thread each: the guard's cost, the same step with it on (the default) and off (the
    // paper's field alone, its crossings still counted); and the floor.
    let fresh = PerIteration;
    group.bench_function("step 100k particles", |b| {
        b.iter_batched_ref(|| world.clone(), |w| on(&one, || w.step()), fresh)
    });
    group.bench_function("step 100k particles, guard off", |b| {
        b.iter_batched_ref(|| unguarded.clone(), |w| on(&one, || w.step()), fresh)
    });
    group.bench_function("integrator alone 100k particles", |b| {
        let particles = || world.particles().clone();
        b.iter_batched_ref(particles, |p| on(&one, || world.integrate_only(p)), fresh)
    });
    // Asked from this thread, outside every pool, as an app steps a world: rayon's global
    // pool, a thread a core (turns.rs, `Asker::Outside`, says why not `install`); so without
    // the one-thread cases' hand-off to their pool (`pools::on`).
    if cfg!(feature = "threads") {
        group.bench_function("step 100k particles, all threads", |b| {
            b.iter_batched_ref(|| world.clone(), |w| w.step(), fresh)
        });
    }
    group.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
