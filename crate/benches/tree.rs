//! The octree's build and point location on the benchmark scene (`Scene::benchmark`), one
//! thread each, and with `threads` the build on every core. Run with
//! `cargo bench --features threads --bench tree`; it also prints the tree's memory beside a
//! dense grid's.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use octofield::bench::Bench;
use octofield::{Octree, Scene};
use pools::{on, pool};
use std::hint::black_box;

mod pools;

fn tree(c: &mut Criterion) {
    let scene = Scene::benchmark();
    // The same work as the bench page's and the side by side's (`octofield::bench`).
    let bench = Bench::new().expect("the benchmark scene builds");
    let (mesh, tree) = (bench.mesh(), bench.tree());
    println!(
        "benchmark tree: {} triangles, {} nodes, {} leaves, depth {}, {:.2} MiB of which {:.2} MiB its leaves' piece counts (a dense grid at the finest leaf size: {:.0} MiB)",
        mesh.triangle_count(),
        tree.node_count(),
        tree.leaf_count(),
        tree.depth(),
        tree.memory_bytes() as f64 / (1 << 20) as f64,
        tree.piece_index_bytes() as f64 / (1 << 20) as f64,
        tree.dense_grid_bytes() as f64 / (1 << 20) as f64,
    );

    let mut group = c.benchmark_group("octree");
    group.sample_size(20);
    // As the world builds a terrain's tree: its leaves' counts only (its heightfield answers
    // the exact questions); an object's tree lists its leaves' pieces too.
    let build = || bench.build();
    let listed = || Octree::build(black_box(mesh), &scene.tree).unwrap();
    let one = pool(1);
    group.bench_function("build 130k triangles", |b| b.iter(|| on(&one, build)));
    group.bench_function("build 130k triangles, listing pieces", |b| {
        b.iter(|| on(&one, listed))
    });
    if cfg!(feature = "threads") {
        let all = pool(std::thread::available_parallelism().map_or(1, |n| n.get()));
        group.bench_function("build 130k triangles, all threads", |b| {
            b.iter(|| on(&all, build))
        });
    }
    // Each leaf's force is used.
    group.throughput(Throughput::Elements(scene.emitters[0].count as u64));
    group.bench_function("leaf_at 100k random points", |b| {
        b.iter(|| black_box(bench.leaf_at_pass()))
    });
    group.finish();
}

criterion_group!(benches, tree);
criterion_main!(benches);
