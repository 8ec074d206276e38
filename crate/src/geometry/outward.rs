//! Faces turned to point out of the closed parts of a mesh that were wound inside out.
//!
//! The field of an object pushes along the normals of its triangles (paper, section 3: the mean
//! of a leaf's normals), and the guard lets a point cross a face only from its back
//! (`segment_enters`): a model whose faces point inward pulls what comes near into itself and
//! then keeps it there. glTF's faces are counter-clockwise seen from outside; a file wound the
//! other way is read as it is written unless it is turned here.

use super::Aabb;
use crate::radix::{Morton, sort_by_code};
use crate::rng::mix;
use glam::{DVec3, Vec3};

/// Turns every closed part of the mesh whose faces point inward, and returns how many it turned.
/// A part is the triangles joined by shared corners, corners at one point being one (a file may
/// give each face its own copies). It is closed when its faces cross each of its edges as often
/// one way as the other (they bound a solid, consistently wound); then its signed volume, the
/// sum over its faces of `a · (b × c) / 6`, is its volume, negative when the faces point inward.
/// An open part has no inside, and keeps the faces it was given; so does a closed one with a face
/// wound against its neighbours, which is not consistent.
///
/// Whether each edge is crossed as often each way is summed rather than counted: every crossing
/// adds a code of its edge (`rng::mix`), or takes it away when the other way, and a part is closed
/// when its sum is zero. An open edge leaves its code in the sum, which other edges' codes take
/// out only by a coincidence of one in 2^64; no list of edges is sorted, and the module stays
/// small.
pub(crate) fn turn_outward(positions: &[Vec3], triangles: &mut [[u32; 3]]) -> usize {
    let corner = welded(positions);
    let n = positions.len();
    let mut parts = Parts((0..n as u32).collect());
    for t in triangles.iter() {
        let [a, b, c] = t.map(|i| corner[i as usize]);
        parts.join(a, b);
        parts.join(a, c);
    }
    // Each vertex's part, found once: what follows looks it up for every face.
    let part: Vec<u32> = (0..n as u32)
        .map(|i| parts.root(corner[i as usize]))
        .collect();
    // About the middle of the mesh, so that the products keep their precision far from the
    // origin (a closed part's volume is the same about any point).
    let middle = positions
        .iter()
        .fold(DVec3::ZERO, |sum, p| sum + p.as_dvec3())
        / n as f64;
    let mut volume = vec![0.0f64; n];
    let mut boundary = vec![0u64; n];
    for t in triangles.iter() {
        let ends = t.map(|i| corner[i as usize]);
        let root = part[t[0] as usize] as usize;
        for (k, &from) in ends.iter().enumerate() {
            let to = ends[(k + 1) % 3];
            let edge = mix(u64::from(from.min(to)) << 32 | u64::from(from.max(to)));
            boundary[root] = if from < to {
                boundary[root].wrapping_add(edge)
            } else {
                boundary[root].wrapping_sub(edge)
            };
        }
        let [a, b, c] = t.map(|i| positions[i as usize].as_dvec3() - middle);
        volume[root] += a.dot(b.cross(c));
    }
    let inward = |root: usize| boundary[root] == 0 && volume[root] < 0.0;
    let turned = (0..n).filter(|&root| inward(root)).count();
    if turned > 0 {
        for t in triangles.iter_mut() {
            if inward(part[t[0] as usize] as usize) {
                t.swap(1, 2);
            }
        }
    }
    turned
}

/// For each vertex, the first vertex at the same point (-0 and +0 alike): the vertices sorted
/// by the Morton code of their point over the mesh's bounds (a radix sort, and near points near
/// each other: a comparison sort of a million-triangle model's corners took 0.2 s), then, among
/// those of one code, each matched with the first at its point. Only the first `MATCHED` points
/// of one code are matched against, so that a crowd of points in one cell cannot take time
/// without end; a corner left apart can only make its part look open, which keeps its faces.
fn welded(positions: &[Vec3]) -> Vec<u32> {
    let at = |i: usize| (positions[i] + Vec3::ZERO).to_array().map(f32::to_bits);
    let bounds = Aabb::of_points(positions.iter().copied()).expect("a mesh has vertices");
    let morton = Morton::over(&bounds);
    let mut keys: Vec<u64> = (0..positions.len())
        .map(|i| u64::from(morton.code(positions[i])) << 32 | i as u64)
        .collect();
    sort_by_code(&mut keys, &mut Vec::new());
    let mut corner: Vec<u32> = (0..positions.len() as u32).collect();
    let mut firsts: Vec<usize> = Vec::new();
    for (k, &key) in keys.iter().enumerate() {
        if k == 0 || key >> 32 != keys[k - 1] >> 32 {
            firsts.clear();
        }
        let i = (key & 0xFFFF_FFFF) as usize;
        match firsts.iter().find(|&&first| at(first) == at(i)) {
            Some(&first) => corner[i] = first as u32,
            None if firsts.len() < MATCHED => firsts.push(i),
            None => {}
        }
    }
    corner
}

const MATCHED: usize = 64;

/// The parts of a mesh as they are joined, a union-find over its corners.
struct Parts(Vec<u32>);

impl Parts {
    fn root(&mut self, mut i: u32) -> u32 {
        while self.0[i as usize] != i {
            let up = self.0[self.0[i as usize] as usize];
            self.0[i as usize] = up;
            i = up;
        }
        i
    }

    fn join(&mut self, a: u32, b: u32) {
        let (a, b) = (self.root(a), self.root(b));
        self.0[a.max(b) as usize] = a.min(b);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tetrahedron of four corners, each face with its own copies of them, wound outward.
    fn tetrahedron(offset: Vec3) -> (Vec<Vec3>, Vec<[u32; 3]>) {
        let [o, x, y, z] = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z].map(|p| p + offset);
        let faces = [[o, y, x], [o, x, z], [o, z, y], [x, y, z]];
        let positions = faces.iter().flatten().copied().collect();
        let triangles = (0..4).map(|f| [3 * f, 3 * f + 1, 3 * f + 2]).collect();
        (positions, triangles)
    }

    /// Whether every face's normal points away from the part's centre `inside`.
    fn outward(positions: &[Vec3], triangles: &[[u32; 3]], inside: Vec3) -> bool {
        triangles.iter().all(|t| {
            let [a, b, c] = t.map(|i| positions[i as usize]);
            (b - a).cross(c - a).dot((a + b + c) / 3.0 - inside) > 0.0
        })
    }

    fn inside_out(triangles: &[[u32; 3]]) -> Vec<[u32; 3]> {
        triangles.iter().map(|&[a, b, c]| [a, c, b]).collect()
    }

    #[test]
    fn a_closed_part_wound_inward_is_turned_and_one_wound_outward_is_not() {
        let far = Vec3::splat(1000.0);
        let (p, t) = tetrahedron(far);
        let centre = far + Vec3::splat(0.25);
        assert!(outward(&p, &t, centre), "the fixture is wound outward");
        let mut kept = t.clone();
        assert_eq!(turn_outward(&p, &mut kept), 0);
        assert_eq!(kept, t);
        let mut turned = inside_out(&t);
        assert_eq!(turn_outward(&p, &mut turned), 1);
        assert!(outward(&p, &turned, centre));
    }

    #[test]
    fn each_closed_part_is_turned_on_its_own() {
        let (mut p, mut t) = tetrahedron(Vec3::ZERO);
        let (q, u) = tetrahedron(Vec3::new(5.0, 0.0, 0.0));
        let base = p.len() as u32;
        p.extend(q);
        // The second part inside out, the first as it was.
        t.extend(inside_out(&u).iter().map(|f| f.map(|i| i + base)));
        assert_eq!(turn_outward(&p, &mut t), 1);
        assert!(outward(&p, &t[..4], Vec3::splat(0.25)));
        assert!(outward(&p, &t[4..], Vec3::new(5.25, 0.25, 0.25)));
    }

    #[test]
    fn an_open_part_keeps_its_faces_whichever_way_they_point() {
        let (p, t) = tetrahedron(Vec3::ZERO);
        // Three faces of four: a corner of a box, open on one side.
        let mut open = inside_out(&t[..3]);
        let given = open.clone();
        assert_eq!(turn_outward(&p, &mut open), 0);
        assert_eq!(open, given);
        // Closed, but one face wound against the others: not consistent, so not turned.
        let mut mixed = inside_out(&t);
        mixed[3] = t[3];
        let given = mixed.clone();
        assert_eq!(turn_outward(&p, &mut mixed), 0);
        assert_eq!(mixed, given);
    }
}
