//! The "pieces of the object" that the N-objects tree counts (paper section 3): triangles in 3D,
//! line segments in 2D, each with the exact test of whether it overlaps a tree cell.
//!
//! The overlap tests use plain compare-and-select (`lo`/`hi` below) rather than `f32::min`/`max`:
//! those are NaN-correct and cost about twice as much in WebAssembly, and every coordinate that
//! reaches this module has been checked finite by `Mesh`/`Polyline`.

use super::{Aabb, Vector};
use glam::{Vec2, Vec3, Vec3A, Vec3Swizzles};

/// What the tree needs of a primitive.
pub trait Primitive: Copy + Send + Sync {
    type V: Vector;
    /// The unit normal, or zero if the piece has no area (validated meshes have none such).
    fn normal(&self) -> Self::V;
    fn centroid(&self) -> Self::V;
    /// The corners: a triangle's three vertices, a segment's two ends.
    fn corners(&self) -> &[Self::V];
    fn bounds(&self) -> Aabb<Self::V>;
    /// Exact overlap with a closed box given by its centre and half extent; touching counts.
    fn overlaps_box(&self, center: Self::V, half: Self::V) -> bool;
}

/// A triangle of a `Mesh`, in the mesh's own frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle(pub [Vec3; 3]);

/// A segment of a `Polyline`, from `0` to `1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment(pub [Vec2; 2]);

#[inline(always)]
fn lo(a: f32, b: f32) -> f32 {
    if a < b { a } else { b }
}

#[inline(always)]
fn hi(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

#[inline(always)]
fn lo3(a: f32, b: f32, c: f32) -> f32 {
    lo(lo(a, b), c)
}

#[inline(always)]
fn hi3(a: f32, b: f32, c: f32) -> f32 {
    hi(hi(a, b), c)
}

impl Triangle {
    /// The unnormalised face normal, `(b - a) x (c - a)`: counter-clockwise faces point at the viewer.
    pub fn cross(&self) -> Vec3 {
        let [a, b, c] = self.0;
        (b - a).cross(c - a)
    }

    pub fn area(&self) -> f32 {
        0.5 * self.cross().length()
    }
}

impl Primitive for Triangle {
    type V = Vec3;

    fn corners(&self) -> &[Vec3] {
        &self.0
    }

    fn normal(&self) -> Vec3 {
        self.cross().normalize_or_zero()
    }

    fn centroid(&self) -> Vec3 {
        (self.0[0] + self.0[1] + self.0[2]) / 3.0
    }

    fn bounds(&self) -> Aabb<Vec3> {
        let [a, b, c] = self.0;
        Aabb::new(
            Vec3::new(lo3(a.x, b.x, c.x), lo3(a.y, b.y, c.y), lo3(a.z, b.z, c.z)),
            Vec3::new(hi3(a.x, b.x, c.x), hi3(a.y, b.y, c.y), hi3(a.z, b.z, c.z)),
        )
    }

    /// The separating-axis test of Akenine-Möller ("Fast 3D Triangle-Box Overlap Testing", 2001):
    /// the three box axes, the triangle's plane, and the nine edge-by-axis cross products. The
    /// three axes of one edge `e` are tested at once, in SIMD lanes: a vertex's projections on
    /// `x × e`, `y × e` and `z × e` are the components of `e × v`, each the same product and
    /// difference as the axis's own dot product, so the test decides as one axis at a time would.
    ///
    /// Past the box axes (bounds apart, which a far box is, and a child of a cell its piece
    /// overlaps never), every axis is tested and the answers joined, with no branch until the
    /// last: which of them separates, if any, is a coin toss for the pieces the build tests
    /// against a cell's children, and a test that returned at the first separating one
    /// mispredicted most times (the benchmark terrain's build took 10 % longer).
    fn overlaps_box(&self, center: Vec3, half: Vec3) -> bool {
        let c = Vec3A::from(center);
        let v = self.0.map(|p| Vec3A::from(p) - c);
        let h = Vec3A::from(half);
        let (lo, hi) = (lo3a(v[0], v[1], v[2]), hi3a(v[0], v[1], v[2]));
        if (lo.cmpgt(h) | hi.cmplt(-h)).any() {
            return false;
        }
        let mut apart = glam::BVec3A::FALSE;
        let edges = [v[1] - v[0], v[2] - v[1], v[0] - v[2]];
        let n = Vec3::from(cross(edges[0], edges[1]));
        let plane_apart = n.dot(Vec3::from(v[0])).abs() > half.dot(n.abs());
        // Per lane, the radius `half · |axis|` of the box on that edge's axis.
        let (h_yxx, h_zzy) = (h.yxx(), h.zzy());
        for e in edges {
            let p = v.map(|v| cross(e, v));
            let a = e.abs();
            let r = h_yxx * a.zzy() + h_zzy * a.yxx();
            apart |= lo3a(p[0], p[1], p[2]).cmpgt(r) | hi3a(p[0], p[1], p[2]).cmplt(-r);
        }
        !(apart.any() | plane_apart)
    }
}

/// `a × b` with a product and a difference a lane, as `Vec3::cross` computes it: glam's
/// `Vec3A::cross` fuses them where the target has FMA (and on aarch64), which would let the
/// test decide otherwise on one machine than on another, or than in WebAssembly.
#[inline(always)]
fn cross(a: Vec3A, b: Vec3A) -> Vec3A {
    a.yzx() * b.zxy() - a.zxy() * b.yzx()
}

/// `lo3` and `hi3` lane by lane, as compare-and-select.
#[inline(always)]
fn lo3a(a: Vec3A, b: Vec3A, c: Vec3A) -> Vec3A {
    let ab = Vec3A::select(a.cmplt(b), a, b);
    Vec3A::select(ab.cmplt(c), ab, c)
}

#[inline(always)]
fn hi3a(a: Vec3A, b: Vec3A, c: Vec3A) -> Vec3A {
    let ab = Vec3A::select(a.cmpgt(b), a, b);
    Vec3A::select(ab.cmpgt(c), ab, c)
}

impl Segment {
    pub fn length(&self) -> f32 {
        (self.0[1] - self.0[0]).length()
    }
}

impl Primitive for Segment {
    type V = Vec2;

    fn corners(&self) -> &[Vec2] {
        &self.0
    }

    /// The right-hand normal: outward for a closed counter-clockwise outline.
    fn normal(&self) -> Vec2 {
        let d = self.0[1] - self.0[0];
        Vec2::new(d.y, -d.x).normalize_or_zero()
    }

    fn centroid(&self) -> Vec2 {
        (self.0[0] + self.0[1]) * 0.5
    }

    fn bounds(&self) -> Aabb<Vec2> {
        let [a, b] = self.0;
        Aabb::new(
            Vec2::new(lo(a.x, b.x), lo(a.y, b.y)),
            Vec2::new(hi(a.x, b.x), hi(a.y, b.y)),
        )
    }

    /// Separating axes in the plane: the two box axes and the segment's normal.
    fn overlaps_box(&self, center: Vec2, half: Vec2) -> bool {
        let (a, b) = (self.0[0] - center, self.0[1] - center);
        for i in 0..2 {
            if lo(a[i], b[i]) > half[i] || hi(a[i], b[i]) < -half[i] {
                return false;
            }
        }
        let d = b - a;
        let n = Vec2::new(-d.y, d.x);
        n.dot(a).abs() <= half.dot(n.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> Triangle {
        Triangle([a.into(), b.into(), c.into()])
    }

    #[test]
    fn triangle_inside_and_far_away() {
        let t = tri([0.1, 0.1, 0.1], [0.2, 0.1, 0.1], [0.1, 0.2, 0.1]);
        assert!(t.overlaps_box(Vec3::ZERO, Vec3::ONE));
        assert!(!t.overlaps_box(Vec3::splat(5.0), Vec3::ONE));
    }

    #[test]
    fn triangle_whose_bounds_overlap_but_plane_misses_the_box() {
        // A large slanted triangle x + y + z = 3.5 passes near the corner (1,1,1) of the unit box
        // [-1,1]^3 without touching it: the box's farthest corner has x + y + z = 3.
        let t = tri([3.5, 0.0, 0.0], [0.0, 3.5, 0.0], [0.0, 0.0, 3.5]);
        assert!(
            t.bounds()
                .overlaps(&Aabb::new(Vec3::splat(-1.0), Vec3::ONE))
        );
        assert!(!t.overlaps_box(Vec3::ZERO, Vec3::ONE));
        // x + y + z = 2.9 cuts the corner off.
        let t = tri([2.9, 0.0, 0.0], [0.0, 2.9, 0.0], [0.0, 0.0, 2.9]);
        assert!(t.overlaps_box(Vec3::ZERO, Vec3::ONE));
    }

    #[test]
    fn triangle_separated_only_by_an_edge_axis() {
        // In the plane z = 0 a thin triangle runs diagonally past the corner (1,1) of the box:
        // its bounds overlap the box, its plane cuts the box, only an edge-cross axis separates.
        let t = tri([0.0, 2.5, 0.0], [2.5, 0.0, 0.0], [3.0, 3.0, 0.0]);
        assert!(!t.overlaps_box(Vec3::ZERO, Vec3::ONE));
        let t = tri([0.0, 1.9, 0.0], [1.9, 0.0, 0.0], [3.0, 3.0, 0.0]);
        assert!(t.overlaps_box(Vec3::ZERO, Vec3::ONE));
    }

    #[test]
    fn touching_a_face_counts() {
        let t = tri([1.0, -0.5, -0.5], [1.0, 0.5, -0.5], [1.0, 0.0, 0.5]);
        assert!(t.overlaps_box(Vec3::ZERO, Vec3::ONE));
        assert!(t.overlaps_box(Vec3::new(2.0, 0.0, 0.0), Vec3::ONE));
    }

    #[test]
    fn segment_against_box() {
        let s = Segment([Vec2::new(0.0, 2.5), Vec2::new(2.5, 0.0)]);
        assert!(
            s.bounds()
                .overlaps(&Aabb::new(Vec2::splat(-1.0), Vec2::ONE))
        );
        assert!(!s.overlaps_box(Vec2::ZERO, Vec2::ONE));
        let s = Segment([Vec2::new(0.0, 1.9), Vec2::new(1.9, 0.0)]);
        assert!(s.overlaps_box(Vec2::ZERO, Vec2::ONE));
        let s = Segment([Vec2::new(-3.0, 0.0), Vec2::new(3.0, 0.0)]);
        assert!(s.overlaps_box(Vec2::ZERO, Vec2::ONE));
    }

    #[test]
    fn outward_normals() {
        // Counter-clockwise: the bottom edge of a square, left to right, faces down (outward).
        let s = Segment([Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0)]);
        assert_eq!(s.normal(), Vec2::new(0.0, -1.0));
        let t = tri([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        assert_eq!(t.normal(), Vec3::Z);
    }
}
