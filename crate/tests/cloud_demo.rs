//! The paper's first demo (section 4, Figure 4) as a test: a cloud of particles blown by wind
//! over a valley and a ridge, with gravity, "moves across the surface of the terrain and deforms
//! to roughly follow the contour of the terrain", never entering it.

use glam::Vec3;
use octofield::{Scene, World};

fn spread(positions: &[Vec3], axis: usize) -> f32 {
    let n = positions.len() as f32;
    let mean = positions.iter().map(|p| p[axis]).sum::<f32>() / n;
    (positions
        .iter()
        .map(|p| (p[axis] - mean).powi(2))
        .sum::<f32>()
        / n)
        .sqrt()
}

#[test]
fn the_cloud_flows_over_the_terrain_without_entering_it() {
    let mut scene = Scene::default();
    scene.emitters[0].count = 2000;
    assert!(
        scene.fields.iter().any(|f| f.acceleration.x < 0.0),
        "wind blows towards -x"
    );
    let mut world = World::from_scene(&scene).unwrap();
    let start = world.stats().clearance.center;
    for step in 1..=600 {
        world.step();
        let c = world.stats().clearance;
        assert_eq!(
            c.penetrations, 0,
            "step {step}: a particle is below the surface"
        );
        assert_eq!(
            c.over_terrain, 2000,
            "step {step}: the cloud is still over the terrain"
        );
        let mean = c.mean_clearance.unwrap();
        assert!(
            (2.0..12.0).contains(&mean),
            "step {step}: mean height above the terrain {mean} left the band: it should follow the contour"
        );
        assert!(c.min_clearance.unwrap() > 0.0);
    }
    let end = world.stats().clearance.center;
    assert!(
        start.x - end.x > 30.0,
        "the cloud moved downwind: {start} -> {end}"
    );
    assert!(
        (end.z - start.z).abs() < 2.0,
        "and not sideways: {start} -> {end}"
    );
}

#[test]
fn the_cloud_is_squeezed_in_the_valley_and_spreads_past_the_ridge() {
    let mut world = World::from_scene(&Scene::default()).unwrap();
    assert_eq!(world.stats().particles, 10_000);
    let across_at_start = spread(world.particles().positions(), 2);
    // Figures 4e-4g: "the cloud being compressed as it flows through a valley".
    while world.stats().clearance.center.x > 10.0 {
        world.step();
    }
    let across_in_valley = spread(world.particles().positions(), 2);
    assert!(
        across_in_valley < 0.5 * across_at_start,
        "across the valley the cloud narrows: {across_at_start} -> {across_in_valley}"
    );
    // Figures 4h-4i: "the cloud expand as it clears the mountain ridge" (the ridge is at x = -20).
    while world.stats().clearance.center.x > -14.0 {
        world.step();
    }
    let along_at_ridge = spread(world.particles().positions(), 0);
    while world.stats().clearance.center.x > -30.0 {
        world.step();
    }
    let along_past_ridge = spread(world.particles().positions(), 0);
    assert!(
        along_past_ridge > 2.0 * along_at_ridge,
        "past the ridge the cloud stretches out: {along_at_ridge} -> {along_past_ridge}"
    );
    assert_eq!(world.stats().clearance.penetrations, 0);
}
