//! One full step of the benchmark scene (`Scene::benchmark`): 100,000 particles located in the
//! terrain's octree, summed with the uniform fields and integrated; and, apart, the measurement
//! of all particles against the terrain that `World::stats` makes, and the step with the guard
//! off, to price the guard.
//! Run with `cargo bench --bench step`.
//!
//! The world is stepped 16 times first, so the particles have been sorted along the Morton
//! curve once, as in any running world; the in-browser benchmark (web/src/bench) does the same.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use octofield::{Scene, World};
use std::hint::black_box;

/// The benchmark world with the guard on or off, stepped 16 times.
fn world(guard: bool) -> World {
    let mut scene = Scene::benchmark();
    scene.step.guard = guard;
    let mut world = World::from_scene(&scene).expect("the benchmark scene builds");
    for _ in 0..16 {
        world.step();
    }
    world
}

fn step(c: &mut Criterion) {
    let scene = Scene::benchmark();
    let mut world = world(true);
    let mut unguarded = self::world(false);
    let mut group = c.benchmark_group("world");
    group.sample_size(30);
    group.throughput(Throughput::Elements(scene.emitters[0].count as u64));
    group.bench_function("stats (measure 100k particles)", |b| {
        b.iter(|| black_box(world.stats()))
    });
    // The guard's cost: the same step with it on (the default) and off (the paper's field
    // alone, its crossings still counted).
    group.bench_function("step 100k particles", |b| b.iter(|| world.step()));
    group.bench_function("step 100k particles, guard off", |b| {
        b.iter(|| unguarded.step())
    });
    group.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
