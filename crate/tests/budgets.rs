//! Scene-wide budgets that keep hostile scenes (many large objects, a dense cloud, many small
//! fields) from stalling or exhausting the engine: the exact checks of `World::stats` share one
//! work budget, and every tree's jump table is charged with its nodes.

use glam::{Quat, Vec3};
use octofield::scene::{EmitterShape, MeshSource, Model, ObjectSpec};
use octofield::world::{MeshLibrary, STATS_WORK};
use octofield::{Octree, Scene, TreeParams, World};
use std::sync::Arc;
use std::time::{Duration, Instant};

fn big_box(i: usize, scale: f32) -> ObjectSpec {
    ObjectSpec {
        name: format!("box {i}"),
        mesh: MeshSource::Builtin { model: Model::Box },
        moving: i.is_multiple_of(2),
        position: Vec3::new(0.0, 14.0, 0.0),
        rotation: Quat::from_rotation_y(i as f32 * 0.1),
        scale,
        velocity: Vec3::ZERO,
        thrust: 0.0,
        tree: TreeParams {
            max_per_leaf: 4,
            max_depth: 6,
            dead_space: 1.0,
            ..TreeParams::default()
        },
        tessellate: Some(1.0),
    }
}

/// 32 boxes of 24 units, tessellated to edges of 1, all around one dense cloud of 200,000
/// particles: every particle is inside every box, and every moving box touches every other.
/// Checked in full, that is tens of millions of triangle tests for one measurement.
#[test]
fn stats_over_many_large_objects_stay_within_their_work() {
    let mut scene = Scene {
        objects: (0..32).map(|i| big_box(i, 24.0)).collect(),
        ..Scene::default()
    };
    scene.emitters[0].count = 200_000;
    scene.emitters[0].shape = EmitterShape::Ball {
        center: Vec3::new(0.0, 14.0, 0.0),
        radius: 8.0,
    };
    let world = World::from_scene(&scene).unwrap();
    let started = Instant::now();
    let stats = world.stats();
    let took = started.elapsed();
    assert!(!stats.checks_complete, "{stats:?}");
    // What was checked before the work ran out was counted: particles inside the first box.
    assert!(stats.inside_objects > 0, "{stats:?}");
    assert!(
        took < Duration::from_millis(1500),
        "one measurement took {took:?} (work {STATS_WORK})"
    );
}

/// The cloud demo with an obstacle in its path is checked in full, well within the budget.
#[test]
fn ordinary_scenes_are_checked_in_full() {
    let mut obstacle = big_box(1, 8.0);
    obstacle.position = Vec3::new(20.0, 4.0, 0.0);
    let scene = Scene {
        objects: vec![obstacle],
        ..Scene::default()
    };
    let mut world = World::from_scene(&scene).unwrap();
    for _ in 0..20 {
        world.step();
    }
    let stats = world.stats();
    assert!(stats.checks_complete, "{stats:?}");
    let canyon = World::from_scene(&Scene::squadron(1)).unwrap();
    assert!(canyon.stats().checks_complete);
}

/// A jump table of 64^3 cells (1.25 MiB) for every field, however small, was outside the
/// scene's budget: 64 small objects carried 80 MiB of tables. Now a table has at most a few
/// cells per node of its tree, and counts against the node allowance with them.
#[test]
fn a_small_field_carries_a_small_jump_table() {
    let airplane = Model::Airplane.mesh();
    let params = TreeParams {
        max_per_leaf: 4,
        max_depth: 7,
        dead_space: 2.5,
        ..TreeParams::default()
    };
    let tree = Octree::build(&airplane, &params).unwrap();
    assert!(
        tree.memory_bytes() < 200 * 1024,
        "{} nodes take {} bytes",
        tree.node_count(),
        tree.memory_bytes()
    );
    assert!(tree.allowance_nodes() > tree.node_count());
    assert!(tree.allowance_nodes() <= 9 * tree.node_count());

    // The benchmark terrain keeps its table of 64^3 cells, which makes its lookups fast.
    let benchmark = Scene::benchmark();
    let mesh = benchmark.terrain.heightfield().mesh().unwrap();
    let terrain = Octree::build(&mesh, &benchmark.tree).unwrap();
    assert_eq!(terrain.allowance_nodes() - terrain.node_count(), 1 << 18);
}

/// 64 small objects: their tables are counted with their nodes, and all of it is small.
#[test]
fn many_small_fields_take_little_memory() {
    let scene = Scene {
        emitters: Vec::new(),
        objects: (0..64).map(|i| big_box(i, 2.0)).collect(),
        ..Scene::default()
    };
    let world =
        World::from_scene_with(&scene, Arc::new(MeshLibrary::default()), &mut |_| {}).unwrap();
    let charged: usize = world
        .objects()
        .iter()
        .map(|o| o.tree().allowance_nodes())
        .sum();
    let nodes: usize = world.objects().iter().map(|o| o.tree().node_count()).sum();
    assert!(charged > nodes);
    let bytes: usize = world
        .objects()
        .iter()
        .map(|o| o.tree().memory_bytes())
        .sum();
    // Before, each of the 65 trees had a 1.25 MiB table: over 80 MiB.
    assert!(bytes < 16 << 20, "{bytes} bytes");
}
