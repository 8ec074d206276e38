//! Where a moving point enters a surface: the exact test behind the guard (`world::guard`),
//! which catches what the paper's field lets through ("collision avoidance is not absolutely
//! guaranteed by this technique", section 3).

use super::Triangle;
use glam::Vec3;

/// How far outside its edges a triangle still counts as hit, as a fraction of its longest edge:
/// a segment through an edge or vertex that two triangles share enters at least one of them,
/// however the rounding falls. The caller adds the slack its own frame needs (`segment_enters`).
pub(crate) const EDGE_SLACK: f32 = 1e-5;

/// How far behind its plane a start still counts as in front, relative to the coordinates'
/// magnitude: a point the rounding of its last move left a hair behind the surface is still
/// stopped rather than let in.
const PLANE_SLACK: f32 = 1e-6;

/// A segment entering a triangle through its front side (the side its normal points to).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Entry {
    /// Where along the segment it meets the triangle's plane, from 0 (its start) to 1.
    pub at: f32,
    /// The signed distances of the segment's start and end from the plane: the start in front
    /// (or on it), the end behind.
    pub start_distance: f32,
    pub end_distance: f32,
    /// The triangle's unit normal.
    pub normal: Vec3,
}

impl Entry {
    /// Where to stop a point moving `from -> to` so that it stays on the side it came from,
    /// `margin` in front of the plane: the point of the segment at that distance, or, when the
    /// start is already nearer than `margin`, the start moved out along the normal to it. Either
    /// way the way from `from` to the stop does not enter the triangle.
    pub fn stop(&self, from: Vec3, to: Vec3, margin: f32) -> Vec3 {
        if self.start_distance < margin {
            return from + self.normal * (margin - self.start_distance);
        }
        let fraction = (self.start_distance - margin) / (self.start_distance - self.end_distance);
        from + (to - from) * fraction.min(self.at)
    }
}

/// Whether the segment `from -> to` passes from the front of the triangle to behind it, through
/// the triangle or within `slack` (a distance) of its edges. Crossings from behind (out of a
/// closed object) are not entries. The slack is for the rounding of the frame the segment was
/// carried into: a point that slides along a face past its edge is, to the rounding of a
/// moved object's pose, on either side of that edge, and is stopped rather than let through.
pub fn segment_enters(t: &Triangle, from: Vec3, to: Vec3, slack: f32) -> Option<Entry> {
    let [a, b, c] = t.0;
    let cross = (b - a).cross(c - a);
    // Most triangles near a moving point are not entered: its end is in front of their plane.
    if (to - a).dot(cross) >= 0.0 {
        return None;
    }
    let area2 = cross.length();
    let normal = cross / area2;
    let (start_distance, end_distance) = ((from - a).dot(normal), (to - a).dot(normal));
    let scale = from.abs().max_element().max(a.abs().max_element()).max(1.0);
    if !(end_distance < 0.0 && start_distance >= -PLANE_SLACK * scale) {
        return None;
    }
    let at = (start_distance / (start_distance - end_distance)).max(0.0);
    let x = from + (to - from) * at;
    // Edge functions: each edge's length times the signed distance of x from it, positive
    // inside. So the slack, a distance, is scaled by the edge's length.
    let (ab, bc, ca) = (b - a, c - b, a - c);
    let reach = EDGE_SLACK * ab.length().max(bc.length()).max(ca.length()) + slack;
    let inside = ab.cross(x - a).dot(normal) >= -reach * ab.length()
        && bc.cross(x - b).dot(normal) >= -reach * bc.length()
        && ca.cross(x - c).dot(normal) >= -reach * ca.length();
    inside.then_some(Entry {
        at,
        start_distance,
        end_distance,
        normal,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The floor z = 0 over [0, 2] x [0, 2], as two triangles facing +z.
    fn floor() -> [Triangle; 2] {
        let v = |x: f32, y: f32| Vec3::new(x, y, 0.0);
        [
            Triangle([v(0.0, 0.0), v(2.0, 0.0), v(2.0, 2.0)]),
            Triangle([v(0.0, 0.0), v(2.0, 2.0), v(0.0, 2.0)]),
        ]
    }

    #[test]
    fn a_fall_through_the_floor_enters_it_where_it_meets_it() {
        let [t, _] = floor();
        let entry =
            segment_enters(&t, Vec3::new(1.5, 0.5, 1.0), Vec3::new(1.5, 0.5, -3.0), 0.0).unwrap();
        assert_eq!(entry.at, 0.25);
        assert_eq!(entry.normal, Vec3::Z);
        // Backed off to 0.1 above the floor, along the fall.
        let back = entry.stop(Vec3::new(1.5, 0.5, 1.0), Vec3::new(1.5, 0.5, -3.0), 0.1);
        assert!((back - Vec3::new(1.5, 0.5, 0.1)).length() < 1e-6, "{back}");
    }

    #[test]
    fn rising_out_of_the_floor_or_missing_it_is_no_entry() {
        let [t, _] = floor();
        assert_eq!(
            segment_enters(&t, Vec3::new(1.5, 0.5, -1.0), Vec3::new(1.5, 0.5, 1.0), 0.0),
            None
        );
        // Beside the triangle (its hypotenuse is x = y): (0.5, 1.5) is over the other one.
        assert_eq!(
            segment_enters(&t, Vec3::new(0.5, 1.5, 1.0), Vec3::new(0.5, 1.5, -1.0), 0.0),
            None
        );
        assert_eq!(
            segment_enters(&t, Vec3::new(1.5, 0.5, 2.0), Vec3::new(1.5, 0.5, 0.5), 0.0),
            None
        );
    }

    #[test]
    fn a_fall_through_the_shared_edge_enters_a_triangle() {
        let [t, u] = floor();
        // Down through (1, 1, 0), on the diagonal both triangles share, and at a slant across it.
        for (from, to) in [
            (Vec3::new(1.0, 1.0, 1.0), Vec3::new(1.0, 1.0, -1.0)),
            (Vec3::new(0.3, 1.7, 1.0), Vec3::new(1.7, 0.3, -1.0)),
        ] {
            assert!(
                segment_enters(&t, from, to, 0.0).is_some()
                    || segment_enters(&u, from, to, 0.0).is_some()
            );
        }
    }

    #[test]
    fn a_crossing_just_past_an_edge_counts_within_the_slack() {
        // The floor's triangle (0,0)-(2,0)-(2,2) has its edge y = 0; down through y = -0.001.
        let [t, _] = floor();
        let (from, to) = (Vec3::new(1.0, -0.001, 1.0), Vec3::new(1.0, -0.001, -1.0));
        assert_eq!(segment_enters(&t, from, to, 0.0), None);
        assert!(segment_enters(&t, from, to, 0.002).is_some());
        assert_eq!(segment_enters(&t, from, to, 0.0005), None);
    }

    #[test]
    fn a_start_nearer_than_the_margin_is_moved_out_to_it() {
        let [t, _] = floor();
        // 0.01 over the floor, or a hair under it (rounding), sliding down into it.
        for z in [0.01, -1e-7] {
            let (from, to) = (Vec3::new(1.5, 0.5, z), Vec3::new(1.7, 0.5, -1.0));
            let entry = segment_enters(&t, from, to, 0.0).unwrap();
            let stop = entry.stop(from, to, 0.1);
            assert!((stop - Vec3::new(1.5, 0.5, 0.1)).length() < 1e-6, "{stop}");
        }
    }
}
