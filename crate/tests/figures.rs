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
