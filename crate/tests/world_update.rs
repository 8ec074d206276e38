//! Changing a running scene rebuilds only what the change needs, and a bad change changes nothing.

use glam::Vec3;
use octofield::scene::{MeshSource, Model, ObjectSpec};
use octofield::world::Rebuilt;
use octofield::{Scene, World};

fn small() -> Scene {
    let mut scene = Scene::default();
    scene.emitters[0].count = 300;
    scene
}

#[test]
fn new_tree_parameters_rebuild_the_field_and_keep_the_particles() {
    let mut world = World::from_scene(&small()).unwrap();
    for _ in 0..10 {
        world.step();
    }
    let before: Vec<Vec3> = world.particles().positions().to_vec();
    let leaves = world.terrain_tree().leaf_count();
    let mut scene = small();
    scene.tree.max_per_leaf += 3;
    let rebuilt = world.update(&scene, &mut |_| {}).unwrap();
    assert_eq!(
        rebuilt,
        Rebuilt {
            terrain: false,
            field: true,
            particles: false,
            objects: false,
        }
    );
    assert_eq!(world.particles().positions(), &before[..]);
    assert_eq!(world.stats().steps, 10);
    // The N-objects rule: a larger N splits less.
    assert!(world.terrain_tree().leaf_count() < leaves);
}

#[test]
fn new_wind_applies_without_rebuilding() {
    let mut world = World::from_scene(&small()).unwrap();
    let mut scene = small();
    scene.fields[1].acceleration = Vec3::new(0.0, 0.0, 6.0);
    assert_eq!(
        world.update(&scene, &mut |_| {}).unwrap(),
        Rebuilt::default()
    );
    let z0 = world.stats().clearance.center.z;
    for _ in 0..60 {
        world.step();
    }
    assert!(
        world.stats().clearance.center.z > z0 + 1.0,
        "the cloud now drifts towards +z"
    );
}

#[test]
fn a_new_emitter_or_terrain_starts_afresh() {
    let mut world = World::from_scene(&small()).unwrap();
    world.step();
    let mut scene = small();
    scene.emitters[0].count = 500;
    let rebuilt = world.update(&scene, &mut |_| {}).unwrap();
    assert_eq!(
        rebuilt,
        Rebuilt {
            terrain: false,
            field: false,
            particles: true,
            objects: false,
        }
    );
    assert_eq!((world.stats().particles, world.stats().steps), (500, 0));
    scene.terrain.seed = 9;
    let rebuilt = world.update(&scene, &mut |_| {}).unwrap();
    assert_eq!(
        rebuilt,
        Rebuilt {
            terrain: true,
            field: true,
            particles: true,
            objects: true,
        }
    );
}

#[test]
fn a_bad_update_changes_nothing() {
    let mut world = World::from_scene(&small()).unwrap();
    world.step();
    let before = world.particles().positions().to_vec();
    let mut bad = small();
    bad.tree.max_per_leaf = 0;
    bad.fields[1].acceleration.x = f32::NAN;
    assert!(world.update(&bad, &mut |_| {}).is_err());
    assert_eq!(world.scene(), &small());
    assert_eq!(world.particles().positions(), &before[..]);
    assert_eq!(world.stats().steps, 1);
}

#[test]
fn changing_one_object_keeps_the_others_flying() {
    let mut world = World::from_scene(&Scene::squadron(1)).unwrap();
    let start: Vec<Vec3> = world.bodies().iter().map(|b| b.position).collect();
    for _ in 0..120 {
        world.step();
    }
    let flown: Vec<Vec3> = world.bodies().iter().map(|b| b.position).collect();
    let flown_ids: Vec<u64> = world.bodies().iter().map(|b| b.id).collect();
    let mut scene = world.scene().clone();
    scene.objects[2].scale = 1.2;
    let rebuilt = world.update(&scene, &mut |_| {}).unwrap();
    assert!(rebuilt.objects);
    let now: Vec<Vec3> = world.bodies().iter().map(|b| b.position).collect();
    // The two unchanged airplanes are where they had flown to; the changed one starts over.
    assert_eq!(&now[..2], &flown[..2]);
    assert_eq!(now[2], start[2]);
    assert!(flown[0].distance(start[0]) > 5.0);
    assert_eq!(world.bodies()[2].index, 2);
    // Kept bodies are the same build (the page keeps their meshes); the changed one is new.
    let ids: Vec<u64> = world.bodies().iter().map(|b| b.id).collect();
    assert_eq!(&ids[..2], &flown_ids[..2]);
    assert_ne!(ids[2], flown_ids[2]);
}

/// A unit box cut into triangles of edge `1.414 / 440`: 12 x 440^2 = 2,323,200 of them, more
/// than half of the 4 million a scene's fields may hold together.
fn big_box(name: &str, x: f32) -> ObjectSpec {
    ObjectSpec {
        mesh: MeshSource::Builtin { model: Model::Box },
        moving: false,
        tessellate: Some(std::f32::consts::SQRT_2 / 439.5),
        ..ObjectSpec::airplane(name, Vec3::new(x, 20.0, 0.0), Vec3::ZERO)
    }
}

#[test]
fn a_scene_built_edit_by_edit_is_held_to_the_same_budget_as_one_built_at_once() {
    let mut scene = small();
    scene.objects = vec![big_box("one", -10.0)];
    let mut world = World::from_scene(&scene).unwrap();
    assert_eq!(world.objects()[1].tree().primitive_count(), 2_323_200);
    // The first box is kept as it is, but still counts: a second one is refused, as it would
    // be if the two came at once (a reload, a shared link), and the world stays as it was.
    scene.objects.push(big_box("two", 10.0));
    let refused = world.update(&scene, &mut |_| {}).unwrap_err();
    assert!(refused.to_string().contains("object `two`"), "{refused}");
    assert!(World::from_scene(&scene).is_err());
    assert_eq!(world.bodies().len(), 1);
    assert_eq!(world.scene().objects.len(), 1);
}

/// A link's model may arrive after its scene is running: the object left out for want of it is
/// built on the next update of the same scene, and the others fly on.
#[test]
fn an_object_left_out_is_built_when_its_mesh_arrives() {
    let mut scene = small();
    let mut model = ObjectSpec::airplane("linked", Vec3::new(0.0, 30.0, 0.0), Vec3::ZERO);
    model.mesh = MeshSource::Imported {
        name: "linked.glb".into(),
        url: Some("models/linked.glb".into()),
    };
    model.moving = false;
    scene.objects = vec![
        ObjectSpec::airplane(
            "plane",
            Vec3::new(-30.0, 30.0, 0.0),
            Vec3::new(4.0, 0.0, 0.0),
        ),
        model,
    ];
    let mut world = World::from_scene(&scene).unwrap();
    assert_eq!(world.left_out(), ["linked"]);
    for _ in 0..5 {
        world.step();
    }
    let plane = world.bodies()[0].clone();
    assert_eq!(
        world.update(&scene, &mut |_| {}).unwrap(),
        Rebuilt::default()
    );
    world.add_mesh("linked.glb", Model::Box.mesh());
    let rebuilt = world.update(&scene, &mut |_| {}).unwrap();
    assert!(rebuilt.objects && !rebuilt.particles, "{rebuilt:?}");
    assert!(world.left_out().is_empty());
    let indices: Vec<usize> = world.bodies().iter().map(|b| b.index).collect();
    assert_eq!(indices, [0, 1]);
    // The airplane was kept as it flew, not built again.
    assert_eq!(world.bodies()[0].id, plane.id);
    assert_eq!(world.bodies()[0].position, plane.position);
}

/// The progress a build reports: never back, never past 1, and 1 at the end, whatever the
/// update builds (the terrain's field, one object of several, an object whose mesh arrived).
fn reports(build: impl FnOnce(&mut dyn FnMut(f32))) -> Vec<f32> {
    let mut seen = Vec::new();
    build(&mut |f| seen.push(f));
    seen
}

fn assert_runs_to_the_end(seen: &[f32], what: &str) {
    assert!(!seen.is_empty(), "{what}: no progress at all");
    assert!(
        seen.windows(2).all(|w| w[1] >= w[0]) && seen.iter().all(|f| (0.0..=1.0).contains(f)),
        "{what}: {seen:?}"
    );
    let last = *seen.last().unwrap();
    assert!((last - 1.0).abs() < 1e-4, "{what}: ends at {last}");
}

#[test]
fn a_build_reports_its_progress_to_the_end_whatever_it_rebuilds() {
    let mut scene = small();
    let plane = |name: &str, x: f32| {
        ObjectSpec::airplane(name, Vec3::new(x, 30.0, 0.0), Vec3::new(4.0, 0.0, 0.0))
    };
    let mut linked = plane("linked", 30.0);
    linked.mesh = MeshSource::Imported {
        name: "linked.glb".into(),
        url: Some("models/linked.glb".into()),
    };
    scene.objects = vec![plane("one", -30.0), plane("two", 0.0), linked];
    let mut world = None;
    let seen =
        reports(|p| world = Some(World::from_scene_with(&scene, Default::default(), p).unwrap()));
    assert_runs_to_the_end(&seen, "the whole scene, one object left out");
    let mut world = world.unwrap();

    // Only the second airplane changes: the first is kept, the third still has no mesh.
    scene.objects[1].position.z = 5.0;
    let seen = reports(|p| assert!(world.update(&scene, p).unwrap().objects));
    assert_runs_to_the_end(&seen, "one object of three");

    world.add_mesh("linked.glb", Model::Box.mesh());
    let seen = reports(|p| assert!(world.update(&scene, p).unwrap().objects));
    assert_runs_to_the_end(&seen, "the object whose mesh arrived");

    scene.tree.max_per_leaf += 1;
    let seen = reports(|p| assert!(world.update(&scene, p).unwrap().field));
    assert_runs_to_the_end(&seen, "the terrain's field alone");
}
