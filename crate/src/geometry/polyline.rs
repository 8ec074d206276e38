//! The 2D object of the paper's Figures 1-3: "each line of the figure is actually defined as many
//! smaller line segments (imitating the 3D equivalent, the subdivided triangular mesh)".

use super::mesh::check_points;
use super::{Aabb, GeometryError, Segment};
use glam::Vec2;

/// A validated open or closed chain of segments with finite vertices and no zero-length segment.
/// Each segment's normal is its right-hand side (`Segment::normal`). A closed outline's normals
/// face out, whichever way round it was drawn: one drawn clockwise has each segment's ends taken
/// the other way (segment `i` still joins vertices `i` and `i + 1`), as the paper's field pushes
/// away from the object, and a student drawing a shape by hand goes either way round (the 3D
/// meshes' `turn_outward` does the same for closed parts).
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    vertices: Vec<Vec2>,
    closed: bool,
    segments: Vec<Segment>,
    dropped: usize,
}

impl Polyline {
    pub fn new(vertices: Vec<Vec2>, closed: bool) -> Result<Self, GeometryError> {
        check_points(&vertices)?;
        let n = vertices.len();
        let pairs = if closed && n > 2 { n } else { n - 1 };
        let clockwise = closed && signed_area(&vertices) < 0.0;
        let all = (0..pairs).map(|i| {
            let (a, b) = (vertices[i], vertices[(i + 1) % n]);
            Segment(if clockwise { [b, a] } else { [a, b] })
        });
        let segments: Vec<Segment> = all.filter(|s| s.length() > 0.0).collect();
        let dropped = pairs - segments.len();
        if segments.is_empty() {
            return Err(GeometryError::NoPieces {
                dropped,
                segments: true,
            });
        }
        Ok(Self {
            vertices,
            closed,
            segments,
            dropped,
        })
    }

    pub fn vertices(&self) -> &[Vec2] {
        &self.vertices
    }

    pub fn is_closed(&self) -> bool {
        self.closed
    }

    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// How many zero-length segments `new` dropped.
    pub fn dropped_degenerate(&self) -> usize {
        self.dropped
    }

    pub fn bounds(&self) -> Aabb<Vec2> {
        Aabb::of_points(self.vertices.iter().copied()).expect("a Polyline has vertices")
    }
}

/// Twice the area the closed outline through `vertices` encloses (the shoelace formula, in
/// `f64`), positive when it runs counter-clockwise; for an outline that crosses itself, each
/// loop counts by the way it runs.
fn signed_area(vertices: &[Vec2]) -> f64 {
    let n = vertices.len();
    (0..n)
        .map(|i| {
            let (a, b) = (vertices[i].as_dvec2(), vertices[(i + 1) % n].as_dvec2());
            a.x * b.y - b.x * a.y
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Primitive;

    fn square() -> Vec<Vec2> {
        vec![
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 0.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(0.0, 1.0),
        ]
    }

    #[test]
    fn closed_counter_clockwise_square_has_outward_normals() {
        let p = Polyline::new(square(), true).unwrap();
        let normals: Vec<Vec2> = p.segments().iter().map(|s| s.normal()).collect();
        assert_eq!(normals, vec![-Vec2::Y, Vec2::X, Vec2::Y, -Vec2::X]);
        assert_eq!(Polyline::new(square(), false).unwrap().segments().len(), 3);
    }

    #[test]
    fn closed_clockwise_square_has_outward_normals_too_and_an_open_one_keeps_its_right_hand_side() {
        // The square of the test above, the other way round: its top, right, bottom and left
        // sides.
        let clockwise: Vec<Vec2> = square().into_iter().rev().collect();
        let p = Polyline::new(clockwise.clone(), true).unwrap();
        let normals: Vec<Vec2> = p.segments().iter().map(|s| s.normal()).collect();
        assert_eq!(normals, vec![Vec2::Y, Vec2::X, -Vec2::Y, -Vec2::X]);
        // Segment i still joins vertices i and i + 1, whichever end comes first.
        for (i, s) in p.segments().iter().enumerate() {
            let ends = [clockwise[i], clockwise[(i + 1) % 4]];
            assert!(s.0 == ends || s.0 == [ends[1], ends[0]], "segment {i}");
        }
        // Open, there is no outside: the first segment runs (0, 1) to (1, 1), its right-hand
        // side -y, into the square.
        let open = Polyline::new(clockwise, false).unwrap();
        assert_eq!(open.segments()[0].normal(), -Vec2::Y);
    }

    #[test]
    fn bad_polylines() {
        assert_eq!(Polyline::new(vec![], true), Err(GeometryError::NoVertices));
        assert_eq!(
            Polyline::new(vec![Vec2::ZERO, Vec2::new(f32::NAN, 0.0)], false),
            Err(GeometryError::NonFinite { vertex: 1 })
        );
        let one_point = Polyline::new(vec![Vec2::ONE, Vec2::ONE], false).unwrap_err();
        assert_eq!(
            one_point,
            GeometryError::NoPieces {
                dropped: 1,
                segments: true
            }
        );
        assert_eq!(
            one_point.to_string(),
            "the shape's one segment has no length (its ends at one point)"
        );
        let closed = Polyline::new(vec![Vec2::ONE; 3], true)
            .unwrap_err()
            .to_string();
        assert_eq!(closed, "none of the shape's 3 segments has any length");
        let repeated = vec![Vec2::ZERO, Vec2::ZERO, Vec2::X];
        assert_eq!(
            Polyline::new(repeated, false).unwrap().dropped_degenerate(),
            1
        );
    }
}
