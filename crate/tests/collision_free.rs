//! Collision-free for certain: with the guard on, nothing crosses a surface at any substep of
//! any preset, over many terrains and winds, and in the cases that defeat the paper's field
//! (a fast particle at a thin plate, a fast object through a still cloud, fast airplanes
//! head-on); with it off, the same runs show what the field alone lets through. Every substep
//! is checked by `common/crossings.rs`, which knows nothing of the tree or the guard.
//!
//! `npm test` runs a matrix sized for its time budget; `cargo test --release --test
//! collision_free -- --ignored --nocapture` (run by `npm run bench`) runs the whole one and
//! prints its table.

#[path = "common/crossings.rs"]
mod crossings;

use crossings::Found;
use glam::Vec3;
use octofield::field::{FieldKind, Region, UniformField};
use octofield::scene::{Emitter, EmitterShape, MeshSource, Model, ObjectSpec};
use octofield::world::MeshLibrary;
use octofield::{Mesh, Scene, World};
use std::sync::Arc;

/// What a run showed: the checker's findings over every substep, and the guard's own counts.
#[derive(Debug, Default)]
struct Run {
    found: Found,
    prevented: u64,
    contacts: u64,
    /// The stats' penetrations, summed over the steps' samples.
    penetrations: u64,
}

/// Steps `world` `steps` times (or until `done`), checking every substep.
fn run(world: &mut World, steps: usize, done: impl Fn(&World) -> bool) -> Run {
    let mut found = Found::default();
    let mut penetrations = 0;
    for _ in 0..steps {
        world.step_watched(&mut |w, substep| found.add(crossings::check(w, substep)));
        penetrations += world.stats().clearance.penetrations as u64;
        if done(world) {
            break;
        }
    }
    let stats = world.stats();
    Run {
        found,
        prevented: stats.crossings_prevented_total,
        contacts: stats.contacts_prevented_total,
        penetrations,
    }
}

fn with_guard(mut scene: Scene, guard: bool) -> Scene {
    scene.step.guard = guard;
    scene
}

/// The default cloud over terrain `seed` with the wind at `wind`, `count` particles.
fn cloud(seed: u32, wind: f32, count: u32) -> Scene {
    let mut scene = Scene::default();
    scene.terrain.seed = seed;
    scene.emitters[0].count = count;
    for f in &mut scene.fields {
        if f.kind == FieldKind::Wind {
            f.acceleration.x = wind;
        }
    }
    scene
}

/// The cloud has left the terrain (blown off its far edge) or fallen still.
fn cloud_gone(world: &World) -> bool {
    world.stats().clearance.over_terrain == 0
}

fn assert_clean(what: &str, r: &Run) {
    assert_eq!(r.found, Found::default(), "{what}: {r:?}");
    assert_eq!(r.penetrations, 0, "{what}: {r:?}");
}

/// The cloud over `seeds` x winds -8, -16, -32 with `count` particles for at most `steps`:
/// clean with the guard, and with it off at least one run lets crossings through (else the
/// matrix proves nothing). Returns the table's lines.
fn cloud_matrix(seeds: std::ops::RangeInclusive<u32>, count: u32, steps: usize) -> Vec<String> {
    let mut lines = vec![format!(
        "{:>4} {:>5} {:>10} {:>10} {:>12}",
        "seed", "wind", "prevented", "field off", "below (off)"
    )];
    let mut let_through = 0;
    for seed in seeds {
        for wind in [-8.0, -16.0, -32.0] {
            let scene = cloud(seed, wind, count);
            let on = run(
                &mut World::from_scene(&with_guard(scene.clone(), true)).unwrap(),
                steps,
                cloud_gone,
            );
            assert_clean(&format!("cloud seed {seed} wind {wind}"), &on);
            let off = run(
                &mut World::from_scene(&with_guard(scene, false)).unwrap(),
                steps,
                cloud_gone,
            );
            let_through += off.found.terrain;
            lines.push(format!(
                "{seed:>4} {wind:>5} {:>10} {:>10} {:>12}",
                on.prevented, off.found.terrain, off.penetrations
            ));
        }
    }
    assert!(
        let_through > 0,
        "the field alone let nothing through: the matrix proves nothing"
    );
    lines
}

#[test]
fn the_cloud_never_enters_the_terrain_over_seeds_and_winds() {
    let lines = cloud_matrix(1..=3, 2000, 600);
    println!("{}", lines.join("\n"));
}

#[test]
#[ignore = "the whole matrix, in release: cargo test --release --test collision_free -- --ignored --nocapture"]
fn the_whole_cloud_matrix() {
    let lines = cloud_matrix(1..=30, 10_000, 2000);
    println!(
        "crossings over the cloud's run (10,000 particles, until it leaves):\n{}",
        lines.join("\n")
    );
}

/// Every flight preset: no body ever touches the terrain or another, no particle crosses.
fn flights(canyon_seeds: std::ops::RangeInclusive<u32>) -> Vec<String> {
    let mut lines = vec![format!(
        "{:<14} {:>10} {:>10}",
        "preset", "contacts", "prevented"
    )];
    let mut scenes: Vec<(String, Scene)> = canyon_seeds
        .map(|s| (format!("canyon {s}"), Scene::canyon(s)))
        .collect();
    scenes.push(("squadron 1".into(), Scene::squadron(1)));
    scenes.push(("head-on".into(), Scene::head_on()));
    scenes.push(("cloud".into(), Scene::default()));
    for (name, scene) in scenes {
        let end = scene.terrain.size * 0.5 - 10.0;
        let mut world = World::from_scene(&scene).unwrap();
        let flown =
            |w: &World| !w.bodies().is_empty() && w.bodies().iter().all(|b| b.position.x > end);
        let steps = if scene.objects.is_empty() { 600 } else { 5000 };
        let r = run(&mut world, steps, flown);
        assert_clean(&name, &r);
        lines.push(format!("{name:<14} {:>10} {:>10}", r.contacts, r.prevented));
    }
    lines
}

#[test]
fn every_preset_is_collision_free() {
    println!("{}", flights(1..=4).join("\n"));
}

#[test]
#[ignore = "canyon seeds 1-30, in release: cargo test --release --test collision_free -- --ignored --nocapture"]
fn every_preset_over_thirty_canyons() {
    println!("guard actions per preset:\n{}", flights(1..=30).join("\n"));
}

/// A scene high over a flat terrain, with no gravity or wind and no drag: only what a test adds.
fn empty_sky() -> Scene {
    let mut scene = Scene::head_on();
    scene.objects.clear();
    scene.fields.clear();
    scene.emitters.clear();
    scene.step.drag = 0.0;
    scene
}

fn ball(center: Vec3, radius: f32, count: u32) -> Emitter {
    Emitter {
        count,
        seed: 5,
        shape: EmitterShape::Ball { center, radius },
    }
}

fn obstacle(name: &str, mesh: MeshSource, position: Vec3, scale: f32) -> ObjectSpec {
    ObjectSpec {
        mesh,
        moving: false,
        scale,
        velocity: Vec3::ZERO,
        tessellate: None,
        ..ObjectSpec::airplane(name, position, Vec3::ZERO)
    }
}

/// A square plate of side 8 in the plane x = 0, both faces (each its own pair of triangles, one
/// facing -x, the other +x): no thickness at all.
fn plate() -> Mesh {
    let v = |y: f32, z: f32| Vec3::new(0.0, y, z);
    let corners = vec![v(-4.0, -4.0), v(4.0, -4.0), v(4.0, 4.0), v(-4.0, 4.0)];
    Mesh::new(corners, vec![[0, 1, 2], [0, 2, 3], [0, 2, 1], [0, 3, 2]]).unwrap()
}

/// A push of 10,000 along `x_direction` over 12 units, from 30 units before the plate to 18
/// before it: about 490 units a second as a particle leaves it, coasting the rest of the way.
fn launcher(x_direction: f32, at: Vec3) -> UniformField {
    let (x0, x1) = if x_direction > 0.0 {
        (at.x - 31.0, at.x - 18.0)
    } else {
        (at.x + 18.0, at.x + 31.0)
    };
    UniformField {
        kind: FieldKind::Drive,
        acceleration: Vec3::new(10_000.0 * x_direction, 0.0, 0.0),
        region: Some(Region {
            min: Vec3::new(x0, at.y - 3.0, at.z - 3.0),
            max: Vec3::new(x1, at.y + 3.0, at.z + 3.0),
        }),
    }
}

#[test]
fn a_particle_at_500_units_a_second_stops_at_a_thin_plate_from_either_side() {
    let at = Vec3::new(0.0, 60.0, 0.0);
    let mut scene = empty_sky();
    scene.objects = vec![obstacle(
        "plate",
        MeshSource::Imported {
            name: "plate".into(),
            url: None,
        },
        at,
        1.0,
    )];
    scene.fields = vec![launcher(1.0, at), launcher(-1.0, at)];
    scene.emitters = vec![
        ball(at - Vec3::new(30.0, 0.0, 0.0), 0.5, 20),
        ball(at + Vec3::new(30.0, 0.0, 0.0), 0.5, 20),
    ];
    for guard in [true, false] {
        let mut library = MeshLibrary::default();
        library.insert("plate", plate());
        let scene = with_guard(scene.clone(), guard);
        let mut world = World::from_scene_with(&scene, Arc::new(library), &mut |_| {}).unwrap();
        // Emitted in order and re-sorted only every 16 steps: before that, the first 20 are the
        // ones fired from the left.
        let mut fastest: f32 = 0.0;
        let mut r = Run::default();
        for _ in 0..15 {
            world.step_watched(&mut |w, substep| r.found.add(crossings::check(w, substep)));
            fastest = world
                .particles()
                .velocities()
                .iter()
                .map(|v| v.length())
                .fold(fastest, f32::max);
        }
        let sides = world
            .particles()
            .positions()
            .iter()
            .map(|p| p.x < at.x)
            .collect::<Vec<_>>();
        if guard {
            assert!(fastest > 450.0, "they reach the plate at speed: {fastest}");
            assert_eq!(r.found, Found::default());
            assert!(
                sides[..20].iter().all(|&left| left),
                "the ones from the left stay left"
            );
            assert!(
                sides[20..].iter().all(|&left| !left),
                "the ones from the right stay right"
            );
            assert!(
                world.stats().crossings_prevented_total >= 40,
                "{:?}",
                world.stats()
            );
        } else {
            assert!(
                r.found.objects > 0,
                "without the guard the plate is passed through: {r:?}"
            );
        }
    }
}

#[test]
fn a_particle_inside_a_closed_box_leaves_it_and_never_comes_back() {
    let at = Vec3::new(0.0, 60.0, 0.0);
    let mut scene = empty_sky();
    scene.objects = vec![obstacle(
        "box",
        MeshSource::Builtin { model: Model::Box },
        at,
        8.0,
    )];
    scene.emitters = vec![ball(at, 2.0, 200)];
    let mut world = World::from_scene(&scene).unwrap();
    assert_eq!(world.stats().inside_objects, 200, "they start inside");
    let r = run(&mut world, 900, |_| false);
    // Leaving crosses the faces from behind, which is allowed; coming back would be a crossing.
    assert_eq!(r.found, Found::default(), "{r:?}");
    let bounds = octofield::Aabb::new(at - Vec3::splat(4.0), at + Vec3::splat(4.0));
    let inside = world
        .particles()
        .positions()
        .iter()
        .filter(|p| bounds.contains(**p))
        .count();
    assert_eq!(inside, 0, "every particle has left the box");
}

#[test]
fn a_box_moving_fast_through_a_still_cloud_takes_no_particle_inside() {
    let mut scene = empty_sky();
    let start = Vec3::new(-40.0, 60.0, 0.0);
    scene.objects = vec![ObjectSpec {
        moving: true,
        velocity: Vec3::new(60.0, 0.0, 0.0),
        thrust: 0.0,
        ..obstacle("box", MeshSource::Builtin { model: Model::Box }, start, 6.0)
    }];
    scene.emitters = vec![ball(Vec3::new(0.0, 60.0, 0.0), 5.0, 3000)];
    for guard in [true, false] {
        let mut world = World::from_scene(&with_guard(scene.clone(), guard)).unwrap();
        let r = run(&mut world, 90, |_| false);
        assert!(
            world.bodies()[0].position.x > 30.0,
            "it went through the cloud: {:?}",
            world.bodies()[0].position
        );
        if guard {
            assert_clean("a fast box through a still cloud", &r);
            assert!(r.prevented > 0, "the guard had work to do: {r:?}");
        } else {
            assert!(
                r.found.objects > 0,
                "without the guard the box swallows particles: {r:?}"
            );
        }
    }
}

#[test]
fn airplanes_head_on_at_three_times_the_speed_never_touch() {
    let mut scene = Scene::head_on();
    for o in &mut scene.objects {
        o.velocity *= 3.0;
        o.thrust *= 3.0;
    }
    let mut world = World::from_scene(&scene).unwrap();
    let r = run(&mut world, 900, |_| false);
    assert_clean("head-on at three times the speed", &r);
    let [a, b] = [&world.bodies()[0], &world.bodies()[1]];
    assert!(
        a.position.x > b.position.x,
        "they have passed each other: {} {}",
        a.position,
        b.position
    );
}

#[test]
fn a_cloud_blown_in_under_the_terrains_edge_is_stopped_at_the_wall_under_it() {
    // The default cloud's ball past the terrain's edge at x = 50, its centre 3 below the edge's
    // height there, the wind blowing it in: under the edge is the solid ground, which no triangle
    // closes. The guard let all of it in (the stats counted them under the surface).
    let mut scene = cloud(1, -16.0, 2000);
    let terrain = World::from_scene(&scene).unwrap().terrain().clone();
    let edge = terrain.height_at(49.999, 0.0).unwrap();
    scene.emitters = vec![ball(Vec3::new(56.0, edge - 3.0, 0.0), 2.0, 2000)];
    let on = run(
        &mut World::from_scene(&with_guard(scene.clone(), true)).unwrap(),
        300,
        |_| false,
    );
    assert_clean("a cloud under the edge", &on);
    assert!(on.prevented > 0, "{on:?}");
    // With the guard off they go in: the case is one.
    let off = run(
        &mut World::from_scene(&with_guard(scene, false)).unwrap(),
        300,
        |_| false,
    );
    assert!(off.penetrations > 0, "{off:?}");
}
