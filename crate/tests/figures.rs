//! The paper's 2D figures say things of their trees; the presets must make them true.

use octofield::Quadtree;
use octofield::figures::figure1;

#[test]
fn figure_1_is_a_6_object_quadtree_of_depth_4() {
    let (blob, params) = figure1();
    assert_eq!(params.max_per_leaf, 6);
    assert!(blob.is_closed());
    assert!(blob.segments().len() >= 40, "many short segments");
    let tree = Quadtree::build(&blob, &params).unwrap();
    // Depth 4 comes from the N = 6 rule, not from the depth limit.
    assert_eq!(tree.depth(), 4);
    assert!(params.max_depth > 4);
    for leaf in tree.leaves() {
        assert!(leaf.count <= 6, "{leaf:?}");
        if let Some(parent) = leaf.cell.parent() {
            assert!(tree.pieces_in(parent, blob.segments()).len() > 6);
        }
    }
}

/// Figures 2 and 3 show Figure 1's tree again: every surface leaf points along the average of
/// its own segments' normals, outward from the closed blob, and every empty leaf along the
/// average of its parent's segments (Figure 3: "the force of this quadrant is determined by the
/// force that would have been assigned to its parent").
#[test]
fn figures_2_and_3_directions_come_from_the_leaf_or_its_parent() {
    use glam::Vec2;
    use octofield::geometry::Primitive;
    let (blob, params) = figure1();
    let segments = blob.segments();
    let tree = Quadtree::build(&blob, &params).unwrap();
    let average = |pieces: &[usize]| {
        pieces
            .iter()
            .fold(Vec2::ZERO, |s, &i| s + segments[i].normal())
            .normalize()
    };
    let mut empty_corners = 0;
    for leaf in tree.leaves() {
        let expected = if leaf.count > 0 {
            let own = tree.pieces_in(leaf.cell, segments);
            // Outward: the blob is star-shaped about the origin.
            assert!(leaf.direction.dot(leaf.bounds.center()) > 0.0, "{leaf:?}");
            average(&own)
        } else {
            empty_corners += 1;
            average(&tree.pieces_in(leaf.cell.parent().unwrap(), segments))
        };
        assert!((leaf.direction - expected).length() < 2e-3, "{leaf:?}");
    }
    // Figure 3 needs an empty quadrant to point at: this tree has 14.
    assert_eq!(empty_corners, 14);
}

/// The teaching view holds the square still while a vertex is dragged: the tree is built in the
/// square given, and a segment dragged out of it is left out rather than moving the square.
#[test]
fn a_quadtree_in_a_given_square_keeps_it_and_leaves_out_what_is_outside() {
    use glam::Vec2;
    use octofield::geometry::Polyline;
    use octofield::tree::{SurroundingVolume, TreeError};
    let (blob, params) = figure1();
    let fitted = Quadtree::build(&blob, &params).unwrap();
    let square = *fitted.volume();
    let same = Quadtree::build_in(&blob, &params, square).unwrap();
    assert_eq!(same.volume(), &square);
    assert_eq!(same.leaf_count(), fitted.leaf_count());

    // One vertex far out to the right: the fitted square grows, the given one stays, and the
    // two segments to that vertex are counted only where they cross the square.
    let mut points = blob.vertices().to_vec();
    points[0] = Vec2::new(square.min.x + 3.0 * square.size, points[0].y);
    let stretched = Polyline::new(points, true).unwrap();
    let grown = Quadtree::build(&stretched, &params).unwrap();
    assert!(grown.volume().size > 2.0 * square.size);
    let held = Quadtree::build_in(&stretched, &params, square).unwrap();
    assert_eq!(held.volume(), &square);
    let outside = SurroundingVolume {
        min: square.min + Vec2::splat(10.0 * square.size),
        size: 1.0,
    };
    assert_eq!(
        Quadtree::build_in(&blob, &params, outside).unwrap_err(),
        TreeError::NoPieces
    );
}
