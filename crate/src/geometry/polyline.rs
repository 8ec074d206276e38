//! The 2D object of the paper's Figures 1-3: "each line of the figure is actually defined as many
//! smaller line segments (imitating the 3D equivalent, the subdivided triangular mesh)".

use super::mesh::check_points;
use super::{Aabb, GeometryError, Segment};
use glam::Vec2;

/// A validated open or closed chain of segments with finite vertices and no zero-length segment.
/// Each segment's normal is its right-hand side, so a closed outline drawn counter-clockwise has
/// outward normals.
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
        let all = (0..pairs).map(|i| Segment([vertices[i], vertices[(i + 1) % n]]));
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
