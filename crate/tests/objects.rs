//! The paper's second demo and its main goal (section 4): objects with fields of their own,
//! moving among each other and over the terrain, checked by exact triangle tests that do not
//! rely on the fields.

use glam::{Quat, Vec3};
use octofield::scene::{EmitterShape, MeshSource, Model, ObjectSpec};
use octofield::{Scene, TreeParams, World};

/// Flies a scene until every moving body is past `end_x` (or `limit` steps), asserting at every
/// step that nothing touches the terrain or another body and, in a canyon, that every body is
/// below the lower of the canyon's rims where it is (Figure 5: through the canyon, not over
/// the mountains). Returns the steps taken.
fn fly(world: &mut World, end_x: f32, limit: usize, what: &str) -> usize {
    let spec = world.scene().terrain;
    let half = spec.size * 0.5;
    let terrain = world.terrain().clone();
    for step in 1..=limit {
        world.step();
        let stats = world.stats();
        assert!(
            stats.checks_complete,
            "{what}: the exact checks ran out at step {step}"
        );
        let positions: Vec<Vec3> = world.bodies().iter().map(|b| b.position).collect();
        assert_eq!(
            stats.intersections, 0,
            "{what}: an intersection at step {step}: {positions:?}"
        );
        for (i, p) in positions.iter().enumerate() {
            let Some(rims) = spec.canyon_rims(p.x).filter(|_| p.x.abs() < half) else {
                continue;
            };
            let rim = rims
                .iter()
                .filter_map(|&z| terrain.height_at(p.x, z.clamp(-half, half)))
                .fold(f32::MAX, f32::min);
            assert!(
                p.y < rim,
                "{what}: body {i} at step {step} is at {p}, above the canyon's rim at {rim}"
            );
        }
        if positions.iter().all(|p| p.x > end_x) {
            return step;
        }
    }
    panic!(
        "{what}: not through after {limit} steps: {:?}",
        world
            .bodies()
            .iter()
            .map(|b| b.position)
            .collect::<Vec<_>>()
    );
}

#[test]
fn every_airplane_of_the_canyon_presets_flies_the_whole_canyon_below_its_rim() {
    // The presets' own seed (1) and others: the canyon and its bends change with the seed.
    for seed in 1..=6 {
        for (name, scene) in [
            ("canyon", Scene::canyon(seed)),
            ("squadron", Scene::squadron(seed)),
        ] {
            let mut world = World::from_scene(&scene).unwrap();
            let end = scene.terrain.size * 0.5 - 10.0;
            fly(&mut world, end, 4000, &format!("{name} seed {seed}"));
        }
    }
}

/// The built-in box at `position`, `scale` across, at rest, with its own `tree` built over its
/// faces tessellated to edges of `tessellate`. */
fn boxed(
    name: &str,
    moving: bool,
    position: Vec3,
    scale: f32,
    tree: TreeParams,
    tessellate: f32,
) -> ObjectSpec {
    ObjectSpec {
        name: name.into(),
        mesh: MeshSource::Builtin { model: Model::Box },
        moving,
        position,
        rotation: Quat::IDENTITY,
        scale,
        velocity: Vec3::ZERO,
        thrust: 0.0,
        tree,
        tessellate: Some(tessellate),
    }
}

#[test]
fn the_airplane_faces_its_velocity() {
    let mut world = World::from_scene(&Scene::canyon(1)).unwrap();
    for _ in 0..300 {
        world.step();
    }
    let body = &world.bodies()[0];
    let nose = body.orientation * Vec3::X;
    assert!(
        nose.dot(body.velocity.normalize()) > 0.99,
        "{nose} vs {}",
        body.velocity
    );
}

#[test]
fn two_airplanes_on_a_head_on_course_pass_without_touching() {
    let scene = Scene::head_on();
    let mut world = World::from_scene(&scene).unwrap();
    let (west, east) = (world.bodies()[0].position, world.bodies()[1].position);
    // Their wings overlap across the course: without the fields they would collide.
    assert!((west.z - east.z).abs() < 4.4);
    let mut closest = f32::MAX;
    for step in 1..=1500 {
        world.step();
        assert_eq!(world.stats().intersections, 0, "touched at step {step}");
        let b = world.bodies();
        closest = closest.min(b[0].position.distance(b[1].position));
    }
    let b = world.bodies();
    assert!(
        b[0].position.x > east.x - 20.0 && b[1].position.x < west.x + 20.0,
        "each got past the other: {:?}",
        (b[0].position, b[1].position)
    );
    assert!(closest > 2.0, "they kept apart, at {closest} at closest");
}

#[test]
fn a_body_that_starts_to_fall_in_the_cloud_turns_at_half_a_turn_a_second_and_its_steps_stay_quick()
{
    // A finely tessellated box (30,000 triangles) let go in the cloud, as the app adds a moving
    // model at its finest tessellation: it starts to fall, and to face its way down. Snapped
    // round in one substep, its frame swept every particle about it through its 30,000
    // triangles, and the step took 17 s here.
    let mut scene = Scene::default();
    let EmitterShape::Ball { center, .. } = scene.emitters[0].shape else {
        panic!("the cloud demo's emitter is a ball");
    };
    let tree = TreeParams {
        max_per_leaf: 4,
        max_depth: 7,
        dead_space: 10.2,
        strength: 4.0,
        ..TreeParams::default()
    };
    scene
        .objects
        .push(boxed("Falling box", true, center, 12.0, tree, 0.24));
    let mut world = World::from_scene(&scene).unwrap();
    let h = scene.step.dt / scene.step.substeps as f32;
    let (mut turned, mut slowest) = (0.0f32, 0.0f64);
    for _ in 0..120 {
        let start = std::time::Instant::now();
        world.step_watched(&mut |world, substep| {
            let (before, now) = (
                substep.poses_before[1].rotation,
                world.bodies()[0].orientation,
            );
            // Within the rounding of `angle_between` (an arccosine).
            let angle = before.angle_between(now);
            assert!(
                angle <= std::f32::consts::PI * h * 1.01,
                "turned {angle} rad in {h} s"
            );
            turned += angle;
        });
        slowest = slowest.max(start.elapsed().as_secs_f64());
    }
    // It did turn: it fell, nose down, a quarter of a turn from where it started.
    assert!(turned > 1.0, "turned {turned} rad in all");
    // 2 ms a step here, against 17 s: a bound far above the one and far below the other.
    assert!(slowest < 1.0, "the slowest step took {slowest} s");
}

#[test]
fn the_cloud_flows_around_a_static_obstacle() {
    let mut scene = Scene::default();
    scene.emitters[0].count = 1500;
    // A 10-unit box in the cloud's path, on the valley floor just downwind of the cloud.
    let box_at = Vec3::new(22.0, 6.0, 0.0);
    // Strong enough to stop the wind's 8 units/s within the dead space: the empty leaves in
    // front of a face push with up to 4 x 6 = 24 against the wind's 8.
    let tree = TreeParams {
        max_per_leaf: 2,
        max_depth: 6,
        dead_space: 6.0,
        strength: 4.0,
        ..TreeParams::default()
    };
    scene
        .objects
        .push(boxed("Boulder", false, box_at, 10.0, tree, 2.0));
    let mut world = World::from_scene(&scene).unwrap();
    let start = world.stats().clearance.center;
    let mut inside = 0;
    for _ in 0..900 {
        world.step();
        inside += world.stats().inside_objects;
    }
    assert_eq!(inside, 0, "particles got inside the box");
    let past = world
        .particles()
        .positions()
        .iter()
        .filter(|p| p.x < box_at.x - 5.0)
        .count();
    let end = world.stats().clearance.center;
    // Most of it: a few particles stay in the stagnation pocket in front of the upwind face,
    // where the face's push balances the wind exactly.
    assert!(
        past > 1200,
        "the cloud got past it, over and around: {past} of 1500, {start} -> {end}"
    );
}

#[test]
fn older_scenes_are_migrated() {
    // Version 1 had no objects, version 2 one emitter instead of a list.
    let mut v2: serde_json::Value = serde_json::to_value(Scene::default()).unwrap();
    let emitter = v2["emitters"][0].clone();
    v2.as_object_mut().unwrap().remove("emitters");
    v2["emitter"] = emitter;
    v2["version"] = 2.into();
    assert_eq!(Scene::from_json(&v2.to_string()).unwrap(), Scene::default());
    let mut v1 = v2.clone();
    v1["version"] = 1.into();
    v1.as_object_mut().unwrap().remove("objects");
    assert_eq!(Scene::from_json(&v1.to_string()).unwrap(), Scene::default());
}

#[test]
fn bad_objects_name_the_field() {
    let bad = |f: &dyn Fn(&mut ObjectSpec)| {
        let mut scene = Scene::canyon(1);
        f(&mut scene.objects[0]);
        match Scene::from_json(&scene.to_json()) {
            Err(octofield::SceneError::Field { path, .. }) => path,
            other => panic!("{other:?}"),
        }
    };
    assert_eq!(bad(&|o| o.name = "<script>\u{7}".into()), "objects[0].name");
    assert_eq!(
        bad(&|o| o.rotation = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)),
        "objects[0].rotation"
    );
    assert_eq!(bad(&|o| o.scale = -1.0), "objects[0].scale");
    assert_eq!(
        bad(&|o| o.tree.max_per_leaf = 0),
        "objects[0].tree.max_per_leaf"
    );
    let mut scene = Scene::default();
    scene.emitters[0].shape = EmitterShape::Blanket { thickness: 2.0 };
    scene
        .objects
        .push(ObjectSpec::airplane("Lost", Vec3::ZERO, Vec3::ZERO));
    scene.objects[0].mesh = MeshSource::Imported {
        name: "mine.glb".into(),
        url: None,
    };
    // A mesh that is not in the library leaves its object out, and says so.
    let world = World::from_scene(&scene).unwrap();
    assert_eq!(world.left_out(), ["Lost"]);
    assert!(world.bodies().is_empty());
}
