//! The triangle mesh every object becomes before its field is built (paper section 3: "the object
//! is converted into a triangular mesh so that the system has a uniform object type").

use super::{Aabb, Primitive, Triangle, Vector};
use glam::Vec3;
use thiserror::Error;

/// Why a mesh or a polyline was refused. Every case names where the bad data is.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum GeometryError {
    #[error("the object has no vertices")]
    NoVertices,
    #[error("vertex {vertex} has a coordinate that is not a finite number")]
    NonFinite { vertex: usize },
    #[error("triangle {triangle} refers to vertex {index}, but there are only {vertex_count}")]
    IndexOutOfRange {
        triangle: usize,
        index: u32,
        vertex_count: usize,
    },
    #[error("{len} indices is not a whole number of triangles")]
    NotTriples { len: usize },
    #[error("{len} coordinates is not a whole number of vertices")]
    NotPoints { len: usize },
    /// No piece has any size: `dropped` of them had none (zero-area triangles of an object, or
    /// with `segments` zero-length segments of a 2D shape), and were dropped.
    #[error("{}", no_size(*dropped, *segments))]
    NoPieces { dropped: usize, segments: bool },
    #[error(
        "tessellating it would make {} triangles, more than the {} there is room for: a longer edge makes fewer",
        grouped(*would_be),
        grouped(*limit)
    )]
    TooManyTriangles { would_be: u64, limit: u64 },
    #[error("the tessellation edge length must be a positive number, not {0}")]
    BadEdgeLength(f32),
}

/// `n` with its thousands apart, as a reader counts them: 86,400,379,308.
pub(crate) fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, d) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(d);
    }
    out
}

/// `GeometryError::NoPieces` in words: a mesh's triangles, or a 2D shape's segments.
fn no_size(dropped: usize, segments: bool) -> String {
    let (whole, piece, size, why) = if segments {
        ("shape", "segment", "length", "its ends at one point")
    } else {
        ("object", "triangle", "area", "its corners on one line")
    };
    match dropped {
        0 => format!("the {whole} has no {piece}s"),
        1 => format!("the {whole}'s one {piece} has no {size} ({why})"),
        n => format!("none of the {whole}'s {n} {piece}s has any {size}"),
    }
}

/// A validated, indexed triangle mesh: finite coordinates, indices in range, no zero-area
/// triangles. Faces are counter-clockwise seen from outside, so normals point outward.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    positions: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    dropped: usize,
}

/// A triangle whose area is below this fraction of its longest edge squared has no usable normal.
/// The one rule for the points of a mesh or a polyline: at least one, and every one finite
/// (a NaN or an infinity would make every box test of the tree answer nonsense).
pub(crate) fn check_points<V: Vector>(points: &[V]) -> Result<(), GeometryError> {
    if points.is_empty() {
        return Err(GeometryError::NoVertices);
    }
    match points.iter().position(|p| !p.is_finite()) {
        Some(vertex) => Err(GeometryError::NonFinite { vertex }),
        None => Ok(()),
    }
}

const DEGENERATE: f32 = 1e-6;

impl Mesh {
    pub fn new(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Result<Self, GeometryError> {
        check_points(&positions)?;
        for (triangle, t) in triangles.iter().enumerate() {
            if let Some(&index) = t.iter().find(|&&i| i as usize >= positions.len()) {
                return Err(GeometryError::IndexOutOfRange {
                    triangle,
                    index,
                    vertex_count: positions.len(),
                });
            }
        }
        let before = triangles.len();
        let triangles: Vec<[u32; 3]> = triangles
            .into_iter()
            .filter(|t| !is_degenerate(&corners(&positions, t)))
            .collect();
        let dropped = before - triangles.len();
        if triangles.is_empty() {
            return Err(GeometryError::NoPieces {
                dropped,
                segments: false,
            });
        }
        Ok(Self {
            positions,
            triangles,
            dropped,
        })
    }

    /// From the flat arrays that glTF and JavaScript use: `xyz xyz ...` and `i j k i j k ...`.
    pub fn from_flat(positions: &[f32], indices: &[u32]) -> Result<Self, GeometryError> {
        if !positions.len().is_multiple_of(3) {
            return Err(GeometryError::NotPoints {
                len: positions.len(),
            });
        }
        if !indices.len().is_multiple_of(3) {
            return Err(GeometryError::NotTriples { len: indices.len() });
        }
        Self::new(
            positions.chunks_exact(3).map(Vec3::from_slice).collect(),
            indices
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]])
                .collect(),
        )
    }

    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    pub fn indices(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// How many zero-area triangles `new` dropped.
    pub fn dropped_degenerate(&self) -> usize {
        self.dropped
    }

    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Triangle `index` (of `indices`), which must be below `triangle_count`.
    #[inline]
    pub fn triangle(&self, index: usize) -> Triangle {
        Triangle(corners(&self.positions, &self.triangles[index]))
    }

    pub fn triangles(&self) -> impl ExactSizeIterator<Item = Triangle> + '_ {
        self.triangles
            .iter()
            .map(|t| Triangle(corners(&self.positions, t)))
    }

    pub fn normals(&self) -> impl ExactSizeIterator<Item = Vec3> + '_ {
        self.triangles().map(|t| t.normal())
    }

    pub fn centroids(&self) -> impl ExactSizeIterator<Item = Vec3> + '_ {
        self.triangles().map(|t| t.centroid())
    }

    pub fn bounds(&self) -> Aabb<Vec3> {
        // Only vertices that some triangle uses count.
        Aabb::of_points(
            self.triangles
                .iter()
                .flatten()
                .map(|&i| self.positions[i as usize]),
        )
        .expect("a Mesh has at least one triangle")
    }

    /// Turns the closed parts whose faces point inward to face out (`outward`); how many.
    pub fn turn_outward(&mut self) -> usize {
        super::outward::turn_outward(&self.positions, &mut self.triangles)
    }

    /// The paper's optional third step: split triangles until no edge is longer than `max_edge`,
    /// "assuring uniform distribution in the octree". Each triangle with longest edge `l` becomes
    /// a `k x k` barycentric grid of `k^2` triangles, `k = ceil(l / max_edge)`; neighbours may
    /// meet at T-junctions, which the field does not mind. Refused when the result would exceed
    /// `limit` triangles, which is checked before anything is allocated.
    pub fn tessellate(&self, max_edge: f32, limit: u64) -> Result<Self, GeometryError> {
        if !(max_edge.is_finite() && max_edge > 0.0) {
            return Err(GeometryError::BadEdgeLength(max_edge));
        }
        let splits = |t: &Triangle| -> u64 {
            let [a, b, c] = t.0;
            let longest = (b - a).length().max((c - b).length()).max((a - c).length());
            // `as` saturates, so a huge ratio stays huge and trips the limit below.
            ((longest / max_edge).ceil() as u64).max(1)
        };
        let would_be = self
            .triangles()
            .map(|t| splits(&t).saturating_pow(2))
            .fold(0u64, u64::saturating_add);
        if would_be > limit {
            return Err(GeometryError::TooManyTriangles { would_be, limit });
        }
        // Triangles short enough already keep their vertices; only split ones get new ones.
        let mut positions = self.positions.clone();
        let mut triangles = Vec::with_capacity(would_be as usize);
        for (t, corners) in self.triangles().zip(&self.triangles) {
            let k = splits(&t) as u32;
            if k == 1 {
                triangles.push(*corners);
                continue;
            }
            let [a, b, c] = t.0;
            let base = positions.len() as u32;
            // Grid vertex (i, j) is a + (b - a) i/k + (c - a) j/k, for i + j <= k, row by row.
            let row_start = |j: u32| base + j * (k + 1) - j * (j.saturating_sub(1)) / 2;
            for j in 0..=k {
                for i in 0..=(k - j) {
                    let (u, v) = (i as f32 / k as f32, j as f32 / k as f32);
                    positions.push(a + (b - a) * u + (c - a) * v);
                }
            }
            for j in 0..k {
                for i in 0..(k - j) {
                    let p = row_start(j) + i;
                    let q = row_start(j + 1) + i;
                    triangles.push([p, p + 1, q]);
                    if i + 1 < k - j {
                        triangles.push([p + 1, q + 1, q]);
                    }
                }
            }
        }
        Self::new(positions, triangles)
    }
}

fn corners(positions: &[Vec3], t: &[u32; 3]) -> [Vec3; 3] {
    [
        positions[t[0] as usize],
        positions[t[1] as usize],
        positions[t[2] as usize],
    ]
}

fn is_degenerate(c: &[Vec3; 3]) -> bool {
    let t = Triangle(*c);
    let longest_sq = (c[1] - c[0])
        .length_squared()
        .max((c[2] - c[1]).length_squared())
        .max((c[0] - c[2]).length_squared());
    t.cross().length() <= DEGENERATE * longest_sq
}

#[cfg(test)]
mod tests {

    #[test]
    fn counts_are_written_with_their_thousands_apart() {
        let cases = [
            (0, "0"),
            (999, "999"),
            (1000, "1,000"),
            (3_991_808, "3,991,808"),
        ];
        for (n, words) in cases {
            assert_eq!(grouped(n), words);
        }
        let error = GeometryError::TooManyTriangles {
            would_be: 86_400_379_308,
            limit: 3_991_808,
        };
        assert_eq!(
            error.to_string(),
            "tessellating it would make 86,400,379,308 triangles, more than the 3,991,808 there is room for: a longer edge makes fewer"
        );
    }
    use super::*;

    fn unit_triangle() -> Mesh {
        Mesh::from_flat(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], &[0, 1, 2]).unwrap()
    }

    #[test]
    fn normals_and_centroids() {
        let m = unit_triangle();
        assert_eq!(m.normals().collect::<Vec<_>>(), vec![Vec3::Z]);
        assert_eq!(
            m.centroids().next().unwrap(),
            Vec3::new(1.0 / 3.0, 1.0 / 3.0, 0.0)
        );
    }

    #[test]
    fn bad_input_gives_typed_errors() {
        assert_eq!(Mesh::from_flat(&[], &[]), Err(GeometryError::NoVertices));
        assert_eq!(
            Mesh::from_flat(&[0., 0., 0., f32::NAN, 0., 0., 0., 1., 0.], &[0, 1, 2]),
            Err(GeometryError::NonFinite { vertex: 1 })
        );
        assert_eq!(
            Mesh::from_flat(&[0., 0., 0., 1., 0., f32::INFINITY], &[0, 1, 0]),
            Err(GeometryError::NonFinite { vertex: 1 })
        );
        assert_eq!(
            Mesh::from_flat(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], &[0, 1, 2, 0, 1, 7]),
            Err(GeometryError::IndexOutOfRange {
                triangle: 1,
                index: 7,
                vertex_count: 3
            })
        );
        assert_eq!(
            Mesh::from_flat(&[0., 0., 0., 1.], &[]),
            Err(GeometryError::NotPoints { len: 4 })
        );
        assert_eq!(
            Mesh::from_flat(&[0., 0., 0.], &[0, 0]),
            Err(GeometryError::NotTriples { len: 2 })
        );
        assert_eq!(
            Mesh::from_flat(&[0., 0., 0.], &[]),
            Err(GeometryError::NoPieces {
                dropped: 0,
                segments: false
            })
        );
    }

    #[test]
    fn an_object_of_no_size_says_how_many_pieces_it_had_in_words() {
        let no_size = |indices: &[u32]| {
            Mesh::from_flat(&[0., 0., 0.], indices)
                .unwrap_err()
                .to_string()
        };
        assert_eq!(no_size(&[]), "the object has no triangles");
        assert_eq!(
            no_size(&[0, 0, 0]),
            "the object's one triangle has no area (its corners on one line)"
        );
        assert_eq!(
            no_size(&[0, 0, 0, 0, 0, 0]),
            "none of the object's 2 triangles has any area"
        );
    }

    #[test]
    fn zero_area_triangles_are_dropped_and_counted() {
        // Triangle 1 repeats a vertex, triangle 2 is three points on a line.
        let positions = [0., 0., 0., 1., 0., 0., 0., 1., 0., 2., 0., 0.];
        let m = Mesh::from_flat(&positions, &[0, 1, 2, 0, 0, 1, 0, 1, 3]).unwrap();
        assert_eq!(m.triangle_count(), 1);
        assert_eq!(m.dropped_degenerate(), 2);
        assert_eq!(
            Mesh::from_flat(&positions, &[0, 1, 3]),
            Err(GeometryError::NoPieces {
                dropped: 1,
                segments: false
            })
        );
    }

    #[test]
    fn tessellation_bounds_edges_and_keeps_area_and_normal() {
        let m = unit_triangle(); // longest edge sqrt(2) = 1.414
        let t = m.tessellate(0.5, 1000).unwrap();
        // k = ceil(1.414 / 0.5) = 3, so 9 triangles.
        assert_eq!(t.triangle_count(), 9);
        let area: f32 = t.triangles().map(|t| t.area()).sum();
        assert!((area - 0.5).abs() < 1e-5);
        for tri in t.triangles() {
            assert!((tri.normal() - Vec3::Z).length() < 1e-5);
            let [a, b, c] = tri.0;
            for e in [b - a, c - b, a - c] {
                assert!(e.length() <= 0.5 + 1e-5);
            }
        }
        // Short enough already: the same mesh.
        assert_eq!(m.tessellate(2.0, 1000).unwrap(), m);
    }

    #[test]
    fn tessellation_refuses_past_its_limit_and_bad_lengths() {
        let m = unit_triangle();
        assert_eq!(
            m.tessellate(0.5, 8),
            Err(GeometryError::TooManyTriangles {
                would_be: 9,
                limit: 8
            })
        );
        assert!(matches!(
            m.tessellate(1e-30, 1_000_000),
            Err(GeometryError::TooManyTriangles { .. })
        ));
        assert_eq!(
            m.tessellate(0.0, 10),
            Err(GeometryError::BadEdgeLength(0.0))
        );
        assert!(matches!(
            m.tessellate(f32::NAN, 10),
            Err(GeometryError::BadEdgeLength(_))
        ));
    }
}
