//! The paper's 2D figures (section 3) as polylines and tree parameters, shared by the teaching
//! view and the tests that check the figures say what the paper says of them.

use crate::geometry::Polyline;
use crate::tree::TreeParams;
use glam::Vec2;
use std::f32::consts::TAU;

/// Figure 1, "Quadtree around a 2-dimensional object": a closed blob "defined as many smaller
/// line segments", in "a 6-object quadtree with a depth of 4".
pub fn figure1() -> (Polyline, TreeParams) {
    let blob = blob(64);
    let params = TreeParams {
        max_per_leaf: 6,
        max_depth: 8,
        dead_space: 1.0,
        ..TreeParams::default()
    };
    (blob, params)
}

/// A closed, counter-clockwise blob about 8 units across, of `segments` equal-angle pieces.
pub fn blob(segments: usize) -> Polyline {
    let vertices = (0..segments)
        .map(|i| {
            let t = i as f32 / segments as f32 * TAU;
            let r = 4.0 * (1.0 + 0.22 * (2.0 * t).sin() + 0.1 * (3.0 * t + 0.5).cos());
            Vec2::new(r * t.cos(), r * t.sin())
        })
        .collect();
    Polyline::new(vertices, true).expect("the blob is finite with distinct vertices")
}
