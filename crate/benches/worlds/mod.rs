//! The world the step's benches time (`step.rs`, `turns.rs`).

use octofield::{Scene, World};

/// The benchmark world (`Scene::benchmark`) with the guard on or off, stepped 16 times, so that
/// its particles have been sorted along the Morton curve once, as in any running world.
pub fn benchmark(guard: bool) -> World {
    let mut scene = Scene::benchmark();
    scene.step.guard = guard;
    let mut world = World::from_scene(&scene).expect("the benchmark scene builds");
    for _ in 0..16 {
        world.step();
    }
    world
}
