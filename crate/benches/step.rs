//! One full step of the benchmark scene (`Scene::benchmark`): 100,000 particles located in the
//! terrain's octree, summed with the uniform fields, integrated and measured.
//! Run with `cargo bench --bench step`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use octofield::{Scene, World};

fn step(c: &mut Criterion) {
    let scene = Scene::benchmark();
    let mut world = World::from_scene(&scene).expect("the benchmark scene builds");
    let mut group = c.benchmark_group("world");
    group.sample_size(30);
    group.throughput(Throughput::Elements(scene.emitter.count as u64));
    group.bench_function("step 100k particles", |b| b.iter(|| world.step()));
    group.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
