//! The step on many threads (`threads`) does exactly what it does on one: the cloud demo's
//! positions and velocities after 600 steps are the same bits, as the scene's seed and the
//! links that share it promise. Run with `cargo test --features threads --test threads`.

use glam::Vec3;
use octofield::{Scene, World};

/// The default scene (the cloud demo) after 600 steps on a pool of `threads` threads.
fn cloud_after_600_steps(threads: usize) -> (Vec<[u32; 3]>, Vec<[u32; 3]>, u64) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool");
    pool.install(|| {
        let mut world = World::from_scene(&Scene::default()).expect("the default scene builds");
        for _ in 0..600 {
            world.step();
        }
        let bits = |v: &[Vec3]| v.iter().map(|p| p.to_array().map(f32::to_bits)).collect();
        let p = world.particles();
        (
            bits(p.positions()),
            bits(p.velocities()),
            world.stats().crossings_prevented_total,
        )
    })
}

#[test]
fn the_cloud_is_bit_identical_on_one_thread_and_many() {
    let one = cloud_after_600_steps(1);
    assert!(one.0.len() > 4096, "more than one chunk of particles");
    for threads in [2, 3, 8] {
        let many = cloud_after_600_steps(threads);
        assert!(one.0 == many.0, "positions differ on {threads} threads");
        assert!(one.1 == many.1, "velocities differ on {threads} threads");
        assert_eq!(one.2, many.2, "crossings prevented on {threads} threads");
    }
}
