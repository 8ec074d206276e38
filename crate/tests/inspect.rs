//! Forces that explain themselves (`World::inspect`): at hand-worked points, the trees, leaves,
//! pieces and resultant are what the paper's rules give, worked out here by hand.

use glam::Vec3;
use octofield::field::{FieldKind, Region, UniformField};
use octofield::scene::{MeshSource, ObjectSpec};
use octofield::tree::TreeParams;
use octofield::world::MeshLibrary;
use octofield::{Mesh, Scene, World};
use std::sync::Arc;

const GRAVITY: Vec3 = Vec3::new(0.0, -9.8, 0.0);

fn close(a: Vec3, b: Vec3, tolerance: f32) -> bool {
    (a - b).length() <= tolerance
}

/// Two triangles at opposite corners of [0, 4]^3: A at the origin facing +z, B on the face
/// x = 4 facing +x. With N = 1 the root (the cube [-0.5, 4.5]^3, dead space 0.5) splits at
/// (2, 2, 2): A is in child 0, B in child 7, and the six children between are empty leaves of
/// depth 2 that take the root's average normal, (+x + +z) / 2, normalised.
fn two_triangles() -> Mesh {
    let v = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
    let positions = vec![
        v(0.0, 0.0, 0.0),
        v(1.0, 0.0, 0.0),
        v(0.0, 1.0, 0.0),
        v(4.0, 3.0, 3.0),
        v(4.0, 4.0, 3.0),
        v(4.0, 3.0, 4.0),
    ];
    Mesh::new(positions, vec![[0, 1, 2], [3, 4, 5]]).unwrap()
}

fn one_triangle() -> Mesh {
    let v = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
    Mesh::new(
        vec![v(0.0, 0.0, 0.0), v(2.0, 0.0, 0.0), v(0.0, 2.0, 0.0)],
        vec![[0, 1, 2]],
    )
    .unwrap()
}

const PARAMS: TreeParams = TreeParams {
    max_per_leaf: 1,
    max_depth: 4,
    dead_space: 0.5,
    strength: 2.0,
    surface_multiplier: 10.0,
};

fn obstacle(name: &str, mesh: &str, position: Vec3) -> ObjectSpec {
    ObjectSpec {
        mesh: MeshSource::Imported {
            name: mesh.into(),
            url: None,
        },
        moving: false,
        velocity: Vec3::ZERO,
        tessellate: None,
        tree: PARAMS,
        ..ObjectSpec::airplane(name, position, Vec3::ZERO)
    }
}

/// A flat, low terrain (its volume reaches y = 67 or so), gravity everywhere and a wind only in
/// a box far from every point inspected here.
fn world(objects: Vec<ObjectSpec>) -> World {
    let mut scene = Scene::head_on();
    scene.objects = objects;
    scene.fields = vec![
        UniformField {
            kind: FieldKind::Gravity,
            acceleration: GRAVITY,
            region: None,
        },
        UniformField {
            kind: FieldKind::Wind,
            acceleration: Vec3::new(-5.0, 0.0, 0.0),
            region: Some(Region {
                min: Vec3::splat(-50.0),
                max: Vec3::splat(-40.0),
            }),
        },
    ];
    let mut library = MeshLibrary::default();
    library.insert("two", two_triangles());
    library.insert("one", one_triangle());
    World::from_scene_with(&scene, Arc::new(library), &mut |_| {}).unwrap()
}

#[test]
fn a_one_triangle_tree_is_one_surface_leaf() {
    let at = Vec3::new(0.0, 100.0, 0.0);
    let w = world(vec![obstacle("tri", "one", at)]);
    let i = w.inspect(at + Vec3::new(0.5, 0.5, 0.3));
    assert_eq!(
        i.trees.len(),
        1,
        "above the terrain's volume, only the triangle's tree"
    );
    let t = &i.trees[0];
    assert_eq!((t.object, t.name.as_str()), (Some(0), "tri"));
    // One piece, N = 1: the root itself is the leaf, with surface, magnitude 2 x 1 x 10.
    assert_eq!(
        (t.leaf.depth, t.leaf.count, t.leaf.surface, t.parent),
        (1, 1, true, None)
    );
    assert_eq!(t.averaged_from, vec![0]);
    assert!(close(t.direction, Vec3::Z, 2e-3), "{}", t.direction);
    assert_eq!(t.magnitude, 20.0);
    // The triangle in world space, where the object is.
    assert_eq!(
        t.triangles,
        vec![0.0, 100.0, 0.0, 2.0, 100.0, 0.0, 0.0, 102.0, 0.0]
    );
    // Gravity acts there; the boxed wind does not.
    assert_eq!(i.fields.len(), 1);
    assert_eq!(i.fields[0].acceleration, GRAVITY);
    assert!(close(i.resultant, GRAVITY + t.force, 1e-4));
}

#[test]
fn an_empty_leaf_shows_its_parent_and_the_two_triangles_it_averaged() {
    let at = Vec3::new(10.0, 100.0, 0.0);
    let w = world(vec![obstacle("two", "two", at)]);
    // Local (3.5, 0.5, 0.5): high in x, low in y and z, child 1 of the root, empty.
    let i = w.inspect(at + Vec3::new(3.5, 0.5, 0.5));
    let t = &i.trees[0];
    assert_eq!((t.leaf.depth, t.leaf.count, t.leaf.surface), (2, 0, false));
    assert_eq!((t.leaf.min, t.leaf.size), (Vec3::new(2.0, -0.5, -0.5), 2.5));
    let parent = t.parent.expect("an empty leaf shows its parent");
    assert_eq!(
        (parent.depth, parent.count, parent.min, parent.size),
        (1, 2, Vec3::splat(-0.5), 5.0)
    );
    assert_eq!(t.averaged_from, vec![0, 1]);
    assert_eq!(t.triangles.len(), 18);
    let average = Vec3::new(1.0, 0.0, 1.0).normalize();
    assert!(close(t.direction, average, 2e-3), "{}", t.direction);
    // Not surface: strength x depth.
    assert_eq!(t.magnitude, 4.0);
    // The build at the point: the root (2 pieces > N, split), then the eight children around it.
    assert_eq!(t.levels.len(), 2);
    assert_eq!(t.levels[0].len(), 1);
    assert_eq!((t.levels[0][0].count, t.levels[0][0].leaf), (2, false));
    assert_eq!(t.levels[1].len(), 8);
    assert_eq!(t.levels[1].iter().filter(|c| c.count > 0).count(), 2);
    // A surface leaf of the same tree lists only its own triangle.
    let a = w.inspect(at + Vec3::new(0.2, 0.2, 0.05));
    assert!(a.trees[0].leaf.surface);
    assert_eq!(a.trees[0].averaged_from, vec![0]);
}

#[test]
fn a_point_in_two_volumes_feels_both_trees_and_outside_everything_only_the_fields() {
    // The triangle sits low, inside the terrain's surrounding volume.
    let at = Vec3::new(0.0, 10.0, 0.0);
    let w = world(vec![obstacle("tri", "one", at)]);
    let point = at + Vec3::new(0.5, 0.5, 0.3);
    let i = w.inspect(point);
    let names: Vec<&str> = i.trees.iter().map(|t| t.name.as_str()).collect();
    assert_eq!(names, ["Terrain", "tri"]);
    let terrain_leaf = w.terrain_tree().leaf_at(point).unwrap();
    assert!(close(i.trees[0].force, terrain_leaf.force(), 1e-5));
    assert!(close(
        i.resultant,
        GRAVITY + i.trees[0].force + i.trees[1].force,
        1e-4
    ));

    let nowhere = w.inspect(Vec3::new(0.0, 500.0, 0.0));
    assert!(nowhere.trees.is_empty());
    assert_eq!(nowhere.resultant, GRAVITY);
    // Released there, a particle falls as gravity alone says: semi-implicit Euler with the
    // head-on scene's drag, a step of 1/60 s in two substeps.
    let h = 1.0 / 120.0;
    let damping = 1.0 / (1.0 + 1.5 * h);
    let (mut y, mut v) = (500.0f32, 0.0f32);
    for _ in 0..2 {
        v = (v - 9.8 * h) * damping;
        y += v * h;
    }
    assert_eq!(nowhere.path.len() as f32, 1.0 + (4.0f32 * 60.0).ceil());
    assert!(
        (nowhere.path[1].y - y).abs() < 1e-4,
        "{} vs {y}",
        nowhere.path[1].y
    );
}

#[test]
fn a_moving_object_shows_the_samples_and_leaves_of_its_hit_test() {
    let mut w = World::from_scene(&Scene::head_on()).unwrap();
    // Before they meet, neither is in the other's volume nor the terrain's (they fly at 80).
    assert!(w.inspect_body(0).unwrap().hits.is_empty());
    while w.bodies()[0].position.distance(w.bodies()[1].position) > 5.0 {
        w.step();
    }
    let i = w.inspect_body(0).unwrap();
    assert_eq!(i.name, "West");
    let hit = i
        .hits
        .iter()
        .find(|h| h.name == "East")
        .expect("East's field is hit");
    // The samples listed are exactly West's centroids inside East's surrounding volume.
    let east = &w.objects()[2];
    let volume = east.tree().volume().bounds();
    let to_east = east.pose().inverse();
    assert!(!hit.samples.is_empty());
    for s in &hit.samples {
        assert!(
            volume.contains(to_east.transform_point(*s)),
            "{s} is outside East's volume"
        );
    }
    assert_eq!(hit.depth, hit.leaves.iter().map(|l| l.depth).max().unwrap());
    assert!(hit.force.length() > 0.0);
    assert!(
        close(i.resultant, hit.force + i.thrust, 1e-3),
        "no gravity in the head-on scene"
    );
    assert!(w.inspect_body(7).is_none());
}

#[test]
fn memory_is_shown_beside_the_dense_grids() {
    let w = world(vec![obstacle("two", "two", Vec3::new(0.0, 100.0, 0.0))]);
    let m = w.memory();
    assert_eq!(m[0].name, "Terrain");
    assert_eq!(m[0].tree_bytes, w.terrain_tree().memory_bytes() as f64);
    // The two-triangle tree is two levels deep and has surface leaves at depth 2: both dense
    // grids are its 8 children's cells of 16 bytes (direction and magnitude).
    assert_eq!(
        (m[1].dense_finest_bytes, m[1].dense_same_error_bytes),
        (128.0, 128.0)
    );
    // Those cells are the depth-2 halves of the volume [-0.5, 4.5]^3: 2.5 a side.
    assert_eq!((m[1].finest_depth, m[1].finest_cell), (2, 2.5));
    assert_eq!((m[1].same_error_depth, m[1].same_error_cell), (2, 2.5));
    // The terrain's finest cells are smaller than its coarsest surface leaf's, or the same.
    assert!(m[0].finest_cell <= m[0].same_error_cell);
    assert_eq!(
        m[0].dense_finest_bytes,
        16.0 * 8f64.powi(m[0].finest_depth as i32 - 1)
    );
}
