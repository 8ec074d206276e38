//! The paper's first demo (section 4, Figure 4) as a test: a cloud of particles blown by wind
//! over a valley and a ridge, with gravity, "moves across the surface of the terrain and deforms
//! to roughly follow the contour of the terrain", never entering it.

use octofield::{Scene, World};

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

/// The cloud's width across the wind (z): the range of its middle 90 %, so that a few
/// stragglers do not count.
fn width_across(world: &World) -> f32 {
    let mut z: Vec<f32> = world.particles().positions().iter().map(|p| p.z).collect();
    z.sort_by(f32::total_cmp);
    let at = |f: f32| z[((z.len() - 1) as f32 * f).round() as usize];
    at(0.95) - at(0.05)
}

/// The greatest height of a particle above the terrain under it.
fn highest_above_ground(world: &World) -> f32 {
    let terrain = world.terrain();
    world
        .particles()
        .positions()
        .iter()
        .filter_map(|p| terrain.height_at(p.x, p.z).map(|h| p.y - h))
        .fold(f32::MIN, f32::max)
}

#[test]
fn the_cloud_is_squeezed_in_the_valley_and_spreads_as_it_clears_the_ridge() {
    let mut world = World::from_scene(&Scene::default()).unwrap();
    assert_eq!(world.stats().particles, 10_000);
    let at_start = width_across(&world);
    let mut at_150 = 0.0;
    // Figures 4e-4g: "the cloud being compressed as it flows through a valley" (the ranges
    // stand from x = 5 to x = 28).
    let mut in_valley = f32::MAX;
    for step in 1..=800 {
        world.step();
        let center = world.stats().clearance.center;
        if (5.0..28.0).contains(&center.x) {
            in_valley = in_valley.min(width_across(&world));
        }
        if step == 150 {
            at_150 = width_across(&world);
        }
    }
    assert!(
        in_valley < 0.75 * at_start,
        "across the valley the cloud narrows: {at_start} -> {in_valley}"
    );
    // Figures 4h-4i: "the cloud expand as it clears the mountain ridge" (its crest is at
    // x = -14); after 800 steps it is past it, and still over the terrain.
    let stats = world.stats();
    assert!(stats.clearance.center.x < -14.0, "{stats:?}");
    assert_eq!(stats.clearance.over_terrain, 10_000);
    let past_ridge = width_across(&world);
    assert!(
        past_ridge > 2.0 * in_valley && past_ridge > at_start,
        "past the ridge the cloud spreads out again: {at_start} -> {in_valley} -> {past_ridge}"
    );
    assert!(
        past_ridge >= 0.6 * at_150,
        "wider than 60 % of its width at step 150: {at_150} -> {past_ridge}"
    );
}

#[test]
fn no_jet_the_cloud_stays_near_the_ground_whatever_the_emitter_seed() {
    // The default emitter and three others: the cloud's shape, not a lucky draw.
    for (seed, count) in [(7, 10_000), (1, 3000), (2, 3000), (3, 3000)] {
        let mut scene = Scene::default();
        scene.emitters[0].seed = seed;
        scene.emitters[0].count = count;
        let mut world = World::from_scene(&scene).unwrap();
        for step in 1..=800 {
            world.step();
            let c = world.stats().clearance;
            assert_eq!(
                c.penetrations, 0,
                "seed {seed}, step {step}: below the surface"
            );
            if [300, 450, 800].contains(&step) {
                let high = highest_above_ground(&world);
                assert!(
                    high <= 15.0,
                    "seed {seed}, step {step}: a particle {high} above the ground"
                );
            }
        }
    }
}

/// How far the top of the cloud demo's highest-reaching surface leaf is above the ground
/// under it, with N = `n`: where a surface leaf pushes ten times as hard as an empty one.
fn surface_leaf_reach(n: u32) -> f32 {
    let mut scene = Scene::default();
    scene.tree.max_per_leaf = n;
    let world = World::from_scene(&scene).unwrap();
    let terrain = world.terrain();
    let half = scene.terrain.size / 2.0;
    let mut reach = f32::MIN;
    for leaf in world.terrain_tree().leaves().filter(|l| l.surface()) {
        let (lo, hi) = (leaf.bounds.min, leaf.bounds.max);
        let mut ground = f32::MIN;
        for i in 0..=8 {
            for k in 0..=8 {
                let x = (lo.x + (hi.x - lo.x) * i as f32 / 8.0).clamp(-half, half);
                let z = (lo.z + (hi.z - lo.z) * k as f32 / 8.0).clamp(-half, half);
                ground = ground.max(terrain.height_at(x, z).unwrap());
            }
        }
        reach = reach.max(hi.y - ground);
    }
    reach
}

#[test]
fn no_surface_leaf_reaches_far_above_the_ground() {
    // The jet's cause: with N = 8, cells 7 units tall (depth 5) that hold only the tops of a
    // few bumps are surface leaves, and push ten times as hard all the way up.
    let volume = World::from_scene(&Scene::default())
        .unwrap()
        .terrain_tree()
        .volume()
        .bounds();
    let side = volume.max.x - volume.min.x;
    let cell = |depth: i32| side / 2f32.powi(depth - 1);
    assert!(surface_leaf_reach(8) > 0.9 * cell(5));
    let reach = surface_leaf_reach(Scene::default().tree.max_per_leaf);
    assert!(reach <= cell(6) + 1e-3, "{reach}");
}
