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
