//! One full step of the benchmark scene (`Scene::benchmark`): 100,000 particles located in the
//! terrain's octree, summed with the uniform fields and integrated; and, apart, the measurement
//! of all particles against the terrain that `World::stats` makes.
//! Run with `cargo bench --bench step`.
//!
//! Each step is timed from the same state, the scene after 16 steps (so the particles have been
//! sorted along the Morton curve once, as they are in a running world), because stepping one
//! world for the whole benchmark would blow the cloud off the terrain and time an empty sky.

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use octofield::{Scene, World};
use std::hint::black_box;

fn step(c: &mut Criterion) {
    let scene = Scene::benchmark();
    let mut world = World::from_scene(&scene).expect("the benchmark scene builds");
    for _ in 0..16 {
        world.step();
    }
    let mut group = c.benchmark_group("world");
    group.sample_size(30);
    group.throughput(Throughput::Elements(scene.emitter.count as u64));
    group.bench_function("step 100k particles", |b| {
        b.iter_batched_ref(|| world.clone(), |w| w.step(), BatchSize::LargeInput)
    });
    group.bench_function("stats (measure 100k particles)", |b| {
        b.iter(|| black_box(world.stats()))
    });
    group.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
