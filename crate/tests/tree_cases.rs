//! Octrees small enough to draw on paper, with every expected value worked out by hand.

use glam::{Quat, Vec3};
use octofield::tree::Cell;
use octofield::{FieldObject, Mesh, Octree, Pose, TreeParams};
use std::f32::consts::FRAC_PI_2;

fn params(max_per_leaf: u32, dead_space: f32) -> TreeParams {
    TreeParams {
        max_per_leaf,
        max_depth: 8,
        dead_space,
        strength: 1.0,
        surface_multiplier: 10.0,
    }
}

fn mesh(triangles: &[[[f32; 3]; 3]]) -> Mesh {
    let positions: Vec<f32> = triangles.iter().flatten().flatten().copied().collect();
    let indices: Vec<u32> = (0..3 * triangles.len() as u32).collect();
    Mesh::from_flat(&positions, &indices).unwrap()
}

/// Equal to within the precision of a leaf's stored direction (each component within 1/1022,
/// see `Vector::encode_unit`), relative to the length of `b`.
fn close(a: Vec3, b: Vec3) -> bool {
    (a - b).length() <= 2e-3 * b.length().max(1.0)
}

/// Normal +z, in the cube [0, 1]^3.
const A: [[f32; 3]; 3] = [[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [0.0, 0.5, 0.0]];
/// Normal +y, in the cube [1, 2]^3.
const A2: [[f32; 3]; 3] = [[1.5, 1.5, 1.5], [1.5, 1.5, 1.9], [1.9, 1.5, 1.5]];
/// Normal +x, in the plane x = 4 near the corner (4, 4, 4).
const B: [[f32; 3]; 3] = [[4.0, 3.0, 3.0], [4.0, 4.0, 3.0], [4.0, 3.0, 4.0]];

#[test]
fn one_triangle_is_a_root_leaf() {
    // Bounds [0, 0.5] x [0, 0.5] x [0, 0]: extent 0.5, plus 1 of dead space each side = side 2.5,
    // centred on (0.25, 0.25, 0).
    let tree = Octree::build(&mesh(&[A]), &params(1, 1.0)).unwrap();
    let v = tree.volume();
    assert!(close(v.min, Vec3::new(-1.0, -1.0, -1.25)));
    assert_eq!(v.size, 2.5);
    assert_eq!(tree.leaf_count(), 1);
    assert_eq!(tree.depth(), 1);
    let leaf = tree.leaf_at(Vec3::new(1.2, 1.2, 1.2)).unwrap();
    assert_eq!((leaf.depth, leaf.surface), (1, true));
    assert_eq!(leaf.direction, Vec3::Z);
    assert_eq!(leaf.magnitude, 1.0 * 1.0 * 10.0);
    assert!(tree.leaf_at(Vec3::new(1.6, 0.0, 0.0)).is_none());
}

/// The root [0, 4]^3 holds A and B: more than N = 1, so it splits at (2, 2, 2). A lies in child 0
/// (all lower halves), B in child 7 (all upper); children 1-6 are empty.
#[test]
fn two_triangles_with_different_normals_and_n_1() {
    let tree = Octree::build(&mesh(&[A, B]), &params(1, 0.0)).unwrap();
    assert_eq!(tree.volume().min, Vec3::ZERO);
    assert_eq!(tree.volume().size, 4.0);
    assert_eq!(tree.leaf_count(), 8);
    assert_eq!(tree.depth(), 2);
    let a = tree.leaf_at(Vec3::new(0.5, 0.5, 0.5)).unwrap();
    assert_eq!((a.depth, a.surface, a.direction), (2, true, Vec3::Z));
    let b = tree.leaf_at(Vec3::new(3.5, 3.5, 3.5)).unwrap();
    assert_eq!((b.depth, b.surface, b.direction), (2, true, Vec3::X));
    // An empty child takes the root's average: (z + x) / |z + x|.
    let empty = tree.leaf_at(Vec3::new(3.0, 1.0, 1.0)).unwrap();
    assert_eq!((empty.depth, empty.surface), (2, false));
    assert!(close(empty.direction, Vec3::new(1.0, 0.0, 1.0).normalize()));

    let leaves: Vec<_> = tree.leaves().collect();
    assert_eq!(leaves.len(), 8);
    assert_eq!(
        leaves.iter().map(|l| l.count).collect::<Vec<_>>(),
        [1, 0, 0, 0, 0, 0, 0, 1]
    );
    assert!(leaves[1..7].iter().all(|l| l.averaged_from == 2));
    assert_eq!(leaves[5].cell.coords, [1, 0, 1]);
    assert_eq!(leaves[5].bounds.min, Vec3::new(2.0, 0.0, 2.0));
}

/// Child 0 of the root now holds A and A2 (normals +z and +y): with N = 1 it splits again at
/// (1, 1, 1), A going to grandchild 0 and A2 to grandchild 7. Its six empty children take the
/// average of the pieces of their parent, child 0: (z + y) / |z + y|, not the root's
/// (x + y + z) / |x + y + z|, which the root's own six empty children take.
#[test]
fn an_empty_leaf_takes_its_parents_average() {
    let tree = Octree::build(&mesh(&[A, A2, B]), &params(1, 0.0)).unwrap();
    assert_eq!(tree.leaf_count(), 7 + 8);
    assert_eq!(tree.depth(), 3);
    let grandchild = tree.leaf_at(Vec3::new(1.5, 0.5, 0.5)).unwrap();
    assert_eq!((grandchild.depth, grandchild.surface), (3, false));
    assert!(close(
        grandchild.direction,
        Vec3::new(0.0, 1.0, 1.0).normalize()
    ));
    let child = tree.leaf_at(Vec3::new(3.0, 1.0, 1.0)).unwrap();
    assert_eq!((child.depth, child.surface), (2, false));
    assert!(close(child.direction, Vec3::ONE.normalize()));
    let a2 = tree.leaf_at(Vec3::new(1.7, 1.7, 1.7)).unwrap();
    assert_eq!((a2.depth, a2.surface, a2.direction), (3, true, Vec3::Y));
    let inherited = tree
        .leaves()
        .find(|l| l.cell.depth == 3 && l.count == 0)
        .unwrap();
    assert_eq!(inherited.averaged_from, 2);
    assert_eq!(
        inherited.cell.parent(),
        Some(Cell {
            depth: 2,
            coords: [0; 3]
        })
    );
}

#[test]
fn magnitude_is_linear_in_depth_with_the_surface_factor() {
    let p = TreeParams {
        strength: 1.5,
        ..params(1, 0.0)
    };
    let tree = Octree::build(&mesh(&[A, A2, B]), &p).unwrap();
    let mut seen = Vec::new();
    for leaf in tree.leaves() {
        let expected = match (leaf.cell.depth, leaf.surface()) {
            (2, false) => 3.0,
            (2, true) => 30.0,
            (3, false) => 4.5,
            (3, true) => 45.0,
            other => panic!("no leaf should be {other:?}"),
        };
        assert_eq!(leaf.magnitude, expected, "{:?}", leaf.cell);
        seen.push((leaf.cell.depth, leaf.surface()));
    }
    for kind in [(2, false), (2, true), (3, false), (3, true)] {
        assert!(seen.contains(&kind));
    }
    let plain = TreeParams {
        surface_multiplier: 1.0,
        ..p
    };
    let tree = Octree::build(&mesh(&[A, A2, B]), &plain).unwrap();
    assert_eq!(
        tree.leaf_at(Vec3::new(0.5, 0.5, 0.1)).unwrap().magnitude,
        4.5
    );
}

#[test]
fn hit_test_averages_directions_and_takes_the_deepest_magnitude() {
    let tree = Octree::build(&mesh(&[A, A2, B]), &params(1, 0.0)).unwrap();
    // One point in A's leaf (+z, depth 3, surface), one in an empty depth-2 leaf
    // ((1, 1, 1) / sqrt 3), one outside the volume, which is discarded.
    let hit = tree.hit_test([
        Vec3::new(0.2, 0.2, 0.2),
        Vec3::new(3.0, 1.0, 1.0),
        Vec3::new(9.0, 0.0, 0.0),
    ]);
    let s = 1.0 / 3f32.sqrt();
    assert_eq!(hit.hits, 2);
    assert!(close(hit.direction, Vec3::new(s, s, 1.0 + s).normalize()));
    assert_eq!((hit.depth, hit.surface), (3, true));
    assert_eq!(hit.magnitude, 1.0 * 3.0 * 10.0);
    // At the same greatest depth, one surface leaf is enough for the surface multiplier.
    let hit = tree.hit_test([Vec3::new(1.5, 0.5, 0.5), Vec3::new(0.2, 0.2, 0.2)]);
    assert_eq!((hit.depth, hit.surface, hit.magnitude), (3, true, 30.0));
    let hit = tree.hit_test([Vec3::new(1.5, 0.5, 0.5), Vec3::new(3.0, 1.0, 1.0)]);
    assert_eq!((hit.depth, hit.surface, hit.magnitude), (3, false, 3.0));
    let miss = tree.hit_test([Vec3::splat(-1.0)]);
    assert_eq!((miss.hits, miss.force()), (0, Vec3::ZERO));
}

#[test]
fn a_moved_and_rotated_field_object_repels_as_at_rest() {
    let triangles = mesh(&[A, A2, B]);
    let tree = Octree::build(&triangles, &params(1, 0.0)).unwrap();
    // A quarter turn about +y takes local +z to world +x and local +x to world -z.
    let pose = Pose::new(Quat::from_rotation_y(FRAC_PI_2), Vec3::new(10.0, -2.0, 5.0));
    let object = FieldObject::new(tree.clone(), std::sync::Arc::new(triangles), pose);
    for local in [
        Vec3::new(0.2, 0.2, 0.2),
        Vec3::new(1.5, 0.5, 0.5),
        Vec3::new(3.0, 1.0, 1.0),
        Vec3::new(3.5, 3.5, 3.5),
    ] {
        let world = pose.transform_point(local);
        let at_rest = tree.leaf_at(local).unwrap().force();
        assert!(
            close(object.force_at(world), pose.transform_vector(at_rest)),
            "{local}"
        );
    }
    let in_a = pose.transform_point(Vec3::new(0.2, 0.2, 0.2));
    assert!(close(object.force_at(in_a), Vec3::new(30.0, 0.0, 0.0)));
    let in_b = pose.transform_point(Vec3::new(3.5, 3.5, 3.5));
    assert!(close(object.force_at(in_b), Vec3::new(0.0, 0.0, -20.0)));
    // The local point (0.2, 0.2, 0.2) is inside; the same world point is not once moved away.
    assert_eq!(object.force_at(Vec3::new(0.2, 0.2, 0.2)), Vec3::ZERO);
    let hit = object.hit_test([in_a, in_b]);
    assert!(close(hit.direction, Vec3::new(1.0, 0.0, -1.0).normalize()));
    assert_eq!(hit.magnitude, 30.0);
}

#[test]
fn a_double_sided_plate_has_a_direction_and_no_nan() {
    // The same triangle twice, facing up and facing down: the normals cancel in every cell.
    let up = [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]];
    let down = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let tree = Octree::build(&mesh(&[up, down]), &params(8, 0.5)).unwrap();
    assert_eq!(tree.leaf_count(), 1);
    // The root's centre is the plate's centre (0.5, 0, 0.5); the pieces' centroids average to
    // (1/3, 0, 1/3), so the fallback points from there to the centre: along +x+z.
    let leaf = tree.leaf_at(Vec3::new(0.5, 0.5, 0.5)).unwrap();
    assert!(close(leaf.direction, Vec3::new(1.0, 0.0, 1.0).normalize()));
    // With N = 1 the two always share a cell, so the tree splits down to its depth limit and
    // the normals cancel in every cell; whichever step of the rule decides, the direction is a
    // unit vector (to the stored precision), never NaN.
    let tree = Octree::build(&mesh(&[up, down]), &params(1, 0.0)).unwrap();
    assert_eq!(tree.depth(), 8);
    for leaf in tree.leaves() {
        assert!((leaf.direction.length() - 1.0).abs() < 2e-3, "{leaf:?}");
    }
}

#[test]
fn cancelled_normals_below_the_root_point_from_their_own_pieces() {
    // Two double-sided plates in opposite corners, N = 2: the root splits, each plate is a
    // leaf of its own, and the other six children are empty. The pieces span (0, 0, 0) to
    // (9, 8, 9): the volume is the cube of side 9 from (0, -0.5, 0), its centre (4.5, 4, 4.5).
    let up = [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]];
    let down = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let far = |t: [[f32; 3]; 3]| t.map(|p| p.map(|x| x + 8.0));
    let tree = Octree::build(&mesh(&[up, down, far(up), far(down)]), &params(2, 0.0)).unwrap();
    assert_eq!(tree.leaf_count(), 8);
    // The first plate's leaf, centred at (2.25, 1.75, 2.25), points from its pieces' mean
    // centroid (1/3, 0, 1/3) to there.
    let leaf = tree.leaf_at(Vec3::new(1.0, 1.0, 1.0)).unwrap();
    assert!(leaf.surface);
    let away = Vec3::new(2.25 - 1.0 / 3.0, 1.75, 2.25 - 1.0 / 3.0).normalize();
    assert!(close(leaf.direction, away), "{leaf:?}");
    // An empty child takes the root's: from the mean of all four centroids, (13/3, 4, 13/3),
    // to the root's centre.
    let leaf = tree.leaf_at(Vec3::new(7.0, 1.0, 1.0)).unwrap();
    assert!(!leaf.surface);
    assert!(
        close(leaf.direction, Vec3::new(1.0, 0.0, 1.0).normalize()),
        "{leaf:?}"
    );
}
