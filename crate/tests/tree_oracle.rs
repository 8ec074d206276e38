//! The accelerated tree against the obvious answer: for random objects and points, a reference
//! that re-derives the leaf from the paper's rule alone (descend while the cell holds more than
//! N pieces, counting pieces by brute force over all of them) must agree with `leaf_at`, over a
//! matrix of N, max depth and dead space. The seed is in every failure message.

use glam::{Vec2, Vec3};
use octofield::geometry::{Primitive, Vector};
use octofield::rng::Rng;
use octofield::tree::Cell;
use octofield::{Mesh, Octree, Polyline, Quadtree, Tree, TreeParams};

/// Normals that nearly cancel take the documented fallback (`tree::forces`), not the paper's
/// average; the reference leaves those directions unchecked.
fn paper_average<V: Vector>(sum: V, count: usize) -> Option<V> {
    (sum.length() > 1e-2 * count as f32).then(|| sum.normalize_or_zero())
}

/// What the paper's rule says of the leaf at `p`: depth, surface, direction.
fn reference<P: Primitive>(
    tree: &Tree<P>,
    pieces: &[P],
    params: &TreeParams,
    p: P::V,
) -> Option<(u8, bool, Option<P::V>)> {
    if !tree.volume().bounds().contains(p) {
        return None;
    }
    let average = |set: &[usize]| {
        let mut sum = P::V::default();
        for &i in set {
            sum += pieces[i].normal();
        }
        paper_average(sum, set.len())
    };
    let mut cell = Cell::ROOT;
    let mut set: Vec<usize> = (0..pieces.len()).collect();
    loop {
        if set.len() <= params.max_per_leaf as usize || cell.depth == params.max_depth {
            return Some((cell.depth, true, average(&set)));
        }
        let mid = tree.cell_bounds(cell).center();
        let child = (0..P::V::DIM).fold(0, |c, a| c | ((p.axis(a) >= mid.axis(a)) as usize) << a);
        let child_cell = cell.child(child);
        let inside = tree.pieces_in(child_cell, pieces);
        let child_set: Vec<usize> = set.iter().copied().filter(|i| inside.contains(i)).collect();
        if child_set.is_empty() {
            return Some((child_cell.depth, false, average(&set)));
        }
        cell = child_cell;
        set = child_set;
    }
}

/// Whether `p` is so near a face of some cell that rounding may put it on either side.
fn near_a_face<P: Primitive>(tree: &Tree<P>, p: P::V, depth: u8) -> bool {
    let v = tree.volume();
    let side = v.size / (1u32 << (depth.max(2) - 1)) as f32;
    (0..P::V::DIM).any(|a| {
        let t = (p.axis(a) - v.min.axis(a)) / side;
        (t - t.round()).abs() < 1e-4
    })
}

fn check<P: Primitive>(
    pieces: &[P],
    tree: &Tree<P>,
    params: &TreeParams,
    points: &[P::V],
    seed: u64,
) {
    let mut checked = 0;
    for &p in points {
        let expected = reference(tree, pieces, params, p);
        let got = tree.leaf_at(p).map(|l| (l.depth, l.surface, l.direction));
        if let (Some(e), Some(g)) = (expected, got)
            && e.0 == g.0
            && e.1 == g.1
            && e.2.is_none_or(|d| (d - g.2).length() < 2e-3)
        {
            checked += 1;
            continue;
        }
        if expected.is_none() && got.is_none() {
            checked += 1;
            continue;
        }
        if near_a_face(
            tree,
            p,
            expected.map_or(1, |e| e.0).max(got.map_or(1, |g| g.0)),
        ) {
            continue;
        }
        panic!("seed {seed}, {params:?}, point {p:?}: expected {expected:?}, got {got:?}");
    }
    assert!(
        checked > points.len() / 2,
        "seed {seed}: too few points checked"
    );
}

fn parameter_matrix() -> Vec<TreeParams> {
    let mut all = Vec::new();
    for max_per_leaf in [1, 3, 8] {
        for max_depth in [1, 4, 7] {
            for dead_space in [0.0, 2.5] {
                all.push(TreeParams {
                    max_per_leaf,
                    max_depth,
                    dead_space,
                    ..TreeParams::default()
                });
            }
        }
    }
    all
}

#[test]
fn octree_leaves_agree_with_the_brute_force_rule() {
    for seed in 1..=4u64 {
        let mut rng = Rng::new(seed);
        let mut positions = Vec::new();
        for _ in 0..120 {
            let c = Vec3::new(
                rng.range(0.0, 10.0),
                rng.range(0.0, 10.0),
                rng.range(0.0, 10.0),
            );
            for _ in 0..3 {
                let d = Vec3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                );
                positions.extend((c + d * 1.5).to_array());
            }
        }
        let indices: Vec<u32> = (0..positions.len() as u32 / 3).collect();
        let mesh = Mesh::from_flat(&positions, &indices).unwrap();
        let triangles: Vec<_> = mesh.triangles().collect();
        let points: Vec<Vec3> = (0..400)
            .map(|_| {
                Vec3::new(
                    rng.range(-4.0, 14.0),
                    rng.range(-4.0, 14.0),
                    rng.range(-4.0, 14.0),
                )
            })
            .collect();
        for params in parameter_matrix() {
            let tree = Octree::build(&mesh, &params).unwrap();
            check(&triangles, &tree, &params, &points, seed);
        }
    }
}

#[test]
fn quadtree_leaves_agree_with_the_brute_force_rule() {
    for seed in 10..=14u64 {
        let mut rng = Rng::new(seed);
        let vertices: Vec<Vec2> = (0..150)
            .map(|_| Vec2::new(rng.range(0.0, 10.0), rng.range(0.0, 10.0)))
            .collect();
        let polyline = Polyline::new(vertices, seed % 2 == 0).unwrap();
        let points: Vec<Vec2> = (0..800)
            .map(|_| Vec2::new(rng.range(-4.0, 14.0), rng.range(-4.0, 14.0)))
            .collect();
        for params in parameter_matrix() {
            let tree = Quadtree::build(&polyline, &params).unwrap();
            check(polyline.segments(), &tree, &params, &points, seed);
        }
    }
}

/// The invariants of the N-objects tree, leaf by leaf: at most N pieces unless at max depth,
/// counts that are the true overlap counts, and empty leaves pointing along their parent's
/// average.
#[test]
fn every_leaf_keeps_the_n_objects_rule() {
    for seed in 20..=23u64 {
        let mut rng = Rng::new(seed);
        let vertices: Vec<Vec2> = (0..60)
            .map(|_| Vec2::new(rng.range(0.0, 10.0), rng.range(0.0, 10.0)))
            .collect();
        let polyline = Polyline::new(vertices, true).unwrap();
        let segments = polyline.segments();
        for params in parameter_matrix() {
            let tree = Quadtree::build(&polyline, &params).unwrap();
            let mut area = 0.0;
            for leaf in tree.leaves() {
                let inside = tree.pieces_in(leaf.cell, segments);
                assert_eq!(leaf.count as usize, inside.len(), "seed {seed} {params:?}");
                let mut listed: Vec<usize> = tree
                    .leaf_pieces(leaf.cell)
                    .iter()
                    .map(|&i| i as usize)
                    .collect();
                listed.sort_unstable();
                assert_eq!(
                    listed, inside,
                    "seed {seed} {params:?}: the leaf's own pieces"
                );
                assert!(
                    leaf.count <= params.max_per_leaf || leaf.cell.depth == params.max_depth,
                    "seed {seed} {params:?} {leaf:?}"
                );
                if leaf.count == 0 {
                    let parent = tree.pieces_in(leaf.cell.parent().unwrap(), segments);
                    assert_eq!(leaf.averaged_from as usize, parent.len());
                    assert!(parent.len() > params.max_per_leaf as usize);
                    let sum = parent
                        .iter()
                        .fold(Vec2::ZERO, |s, &i| s + segments[i].normal());
                    if let Some(average) = paper_average(sum, parent.len()) {
                        assert!((leaf.direction - average).length() < 2e-3, "seed {seed}");
                    }
                }
                area += leaf.bounds.size().x * leaf.bounds.size().y;
            }
            // The leaves tile the surrounding volume.
            let side = tree.volume().size;
            assert!(
                (area - side * side).abs() < 1e-3 * side * side,
                "seed {seed}"
            );
        }
    }
}

/// The leaves' piece lists (what the exact checks read instead of every triangle): for random
/// boxes, every triangle that reaches into the box (found by sampling it, not by the tree's
/// overlap test) is listed by some visited surface leaf.
#[test]
fn surface_leaves_in_a_box_list_every_piece_there() {
    for seed in 30..=33u64 {
        let mut rng = Rng::new(seed);
        let positions: Vec<f32> = (0..600).map(|_| rng.range(0.0, 10.0)).collect();
        let indices: Vec<u32> = (0..198).collect();
        let mesh = Mesh::from_flat(&positions, &indices).unwrap();
        let triangles: Vec<_> = mesh.triangles().collect();
        for params in parameter_matrix() {
            let tree = Octree::build(&mesh, &params).unwrap();
            for _ in 0..40 {
                let lo = Vec3::new(
                    rng.range(-2.0, 11.0),
                    rng.range(-2.0, 11.0),
                    rng.range(-2.0, 11.0),
                );
                let size = Vec3::new(
                    rng.range(0.0, 2.0),
                    rng.range(0.0, 2.0),
                    rng.range(0.0, 2.0),
                );
                let query = octofield::Aabb::new(lo, lo + size);
                let mut seen = std::collections::BTreeSet::new();
                let _ = tree.for_each_surface_leaf_in(&query, |pieces| {
                    seen.extend(pieces.iter().copied());
                    std::ops::ControlFlow::Continue(())
                });
                for (i, t) in triangles.iter().enumerate() {
                    if triangle_touches_box(t, &query) {
                        assert!(
                            seen.contains(&(i as u32)),
                            "seed {seed} {params:?}: triangle {i} overlaps {query:?} but no visited leaf lists it"
                        );
                    }
                }
            }
        }
    }
}

/// A triangle against a box, written plainly for the test: sampled on a fine barycentric grid.
/// (It may miss a sliver of overlap, never invent one, which is the direction the check needs.)
fn triangle_touches_box(t: &octofield::Triangle, b: &octofield::Aabb<Vec3>) -> bool {
    let steps = 24;
    (0..=steps).any(|i| {
        (0..=steps - i).any(|j| {
            let (u, v) = (i as f32 / steps as f32, j as f32 / steps as f32);
            let p = t.0[0] + (t.0[1] - t.0[0]) * u + (t.0[2] - t.0[0]) * v;
            (0..3).all(|a| p[a] >= b.min[a] && p[a] <= b.max[a])
        })
    })
}
