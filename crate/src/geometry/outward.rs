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

/// Turns the faces of the mesh's closed parts that point inward, and returns how many it turned.
/// A part is the triangles joined by shared corners, corners at one point being one (a file may
/// give each face its own copies). It is closed when its faces cross each of its edges as often
/// one way as the other (they bound a solid, consistently wound); then its signed volume, the sum
/// over its faces of `a · (b × c) / 6`, is its volume, negative when the faces point inward, and
/// they are turned to point out.
///
/// A part whose faces cross each edge an even number of times, but not as often each way, is
/// closed with faces wound against their neighbours. Its faces are first made to agree, across
/// every edge of two faces (`Agreed`), and each of its surfaces so wound is then taken as a
/// closed part is. An open part has no inside, and keeps the faces it was given; so do one whose
/// faces cannot agree (a Möbius strip) and one that encloses no volume (two sheets face to face).
///
/// Whether each edge is crossed as often each way is summed rather than counted: every crossing
/// adds a code of its edge (`rng::mix`), or takes it away when the other way, and a part is closed
/// when its sum is zero; and, for an even number of times, the codes are joined by exclusive or.
/// An open edge leaves its code in both, which other edges' codes take out only by a coincidence
/// of one in 2^64; no list of edges is sorted, and the module stays small.
pub(crate) fn turn_outward(positions: &[Vec3], triangles: &mut [[u32; 3]]) -> usize {
    let corner = welded(positions);
    let faces: Vec<[u32; 3]> = triangles
        .iter()
        .map(|t| t.map(|i| corner[i as usize]))
        .collect();
    // About the middle of the mesh, so that the products keep their precision far from the
    // origin (a closed part's volume is the same about any point).
    let middle = positions
        .iter()
        .fold(DVec3::ZERO, |sum, p| sum + p.as_dvec3())
        / positions.len() as f64;
    let part = corner_parts(&faces, positions.len());
    let at = Corners {
        positions,
        triangles,
        middle,
    };
    let given = Tally::of(&faces, &part, positions.len(), &[], &at);
    let mut turn: Vec<bool> = part.iter().map(|&p| given.inward(p)).collect();
    let mixed = |p: u32| given.even[p as usize] == 0 && given.crossings[p as usize] != 0;
    if part.iter().any(|&p| mixed(p)) {
        let taken: Vec<bool> = part.iter().map(|&p| mixed(p)).collect();
        let agreed = Agreed::of(&faces, positions.len(), &taken);
        let parts = agreed.agrees.len();
        let tally = Tally::of(&faces, &agreed.part, parts, &agreed.turned, &at);
        for (f, &p) in agreed.part.iter().enumerate() {
            if p != NONE && agreed.agrees[p as usize] && tally.solid(p) {
                turn[f] = agreed.turned[f] != tally.inward(p);
            }
        }
    }
    let mut turned = 0;
    for (t, turn) in triangles.iter_mut().zip(turn) {
        if turn {
            t.swap(1, 2);
            turned += 1;
        }
    }
    turned
}

/// Marks a face in no part of those taken.
const NONE: u32 = u32::MAX;

/// Where a mesh's faces' corners are, about its middle.
struct Corners<'a> {
    positions: &'a [Vec3],
    triangles: &'a [[u32; 3]],
    middle: DVec3,
}

/// Per part of a mesh's faces (`part`, `NONE` for a face left out), with the faces `turned` taken
/// as wound the other way (none if it is empty): the sum of its edges' crossings (zero when each is crossed as often
/// each way), their exclusive or (zero when each is crossed an even number of times), its signed
/// volume times 6, and the sum of the sizes of the volume's terms.
struct Tally {
    crossings: Vec<u64>,
    even: Vec<u64>,
    volume: Vec<f64>,
    size: Vec<f64>,
}

impl Tally {
    fn of(faces: &[[u32; 3]], part: &[u32], parts: usize, turned: &[bool], at: &Corners) -> Self {
        let mut tally = Self {
            crossings: vec![0; parts],
            even: vec![0; parts],
            volume: vec![0.0; parts],
            size: vec![0.0; parts],
        };
        for (f, &p) in part.iter().enumerate() {
            if p == NONE {
                continue;
            }
            let p = p as usize;
            let [mut a, b, mut c] = faces[f];
            let [mut pa, pb, mut pc] =
                at.triangles[f].map(|i| at.positions[i as usize].as_dvec3() - at.middle);
            if turned.get(f) == Some(&true) {
                (a, c, pa, pc) = (c, a, pc, pa);
            }
            for (from, to) in [(a, b), (b, c), (c, a)] {
                let edge = mix(u64::from(from.min(to)) << 32 | u64::from(from.max(to)));
                tally.crossings[p] = if from < to {
                    tally.crossings[p].wrapping_add(edge)
                } else {
                    tally.crossings[p].wrapping_sub(edge)
                };
                tally.even[p] ^= edge;
            }
            let term = pa.dot(pb.cross(pc));
            tally.volume[p] += term;
            tally.size[p] += term.abs();
        }
        tally
    }

    /// Whether part `p` is closed and bounds a volume that its faces point into, or out of. A
    /// volume that is nothing beside the sum of its terms' sizes encloses nothing (a sheet
    /// taken twice, face to face), and has no inside to point out of.
    fn inward(&self, p: u32) -> bool {
        self.solid(p) && self.volume[p as usize] < 0.0
    }

    fn solid(&self, p: u32) -> bool {
        let p = p as usize;
        self.crossings[p] == 0 && self.volume[p].abs() > SOLID * self.size[p]
    }
}

/// Each face's part, by shared corners: a union-find over the corners, each part numbered by its
/// root corner.
fn corner_parts(faces: &[[u32; 3]], corners: usize) -> Vec<u32> {
    let mut up: Vec<u32> = (0..corners as u32).collect();
    let root = |up: &mut Vec<u32>, mut i: u32| {
        while up[i as usize] != i {
            let next = up[up[i as usize] as usize];
            up[i as usize] = next;
            i = next;
        }
        i
    };
    for &[a, b, c] in faces {
        for other in [b, c] {
            let (x, y) = (root(&mut up, a), root(&mut up, other));
            up[x.max(y) as usize] = x.min(y);
        }
    }
    faces.iter().map(|f| root(&mut up, f[0])).collect()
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

/// The least volume of a solid, as a share of the sum of its terms' sizes: a closed surface
/// about its middle has terms of both signs only where it folds back, and a sheet taken twice
/// has a volume of rounding errors alone, about 1e-16 of it in doubles.
const SOLID: f64 = 1e-9;

/// Faces made to agree: joined across their shared edges into surfaces, a face wound against
/// the one it was reached from taken as turned (two faces of one surface run the other way round
/// across their edge), each surface outward from its first face. An edge of more than two faces
/// joins none of them: a face's neighbour across it is not one face.
struct Agreed {
    /// Each face's surface, `NONE` for a face not taken.
    part: Vec<u32>,
    /// Whether each face is wound against the first face of its surface.
    turned: Vec<bool>,
    /// Whether the faces of each surface agree, every face and its neighbour across an edge
    /// running the other way round.
    agrees: Vec<bool>,
}

impl Agreed {
    /// The surfaces of the faces `taken` (by their welded corners, of `corners` in all).
    fn of(faces: &[[u32; 3]], corners: usize, taken: &[bool]) -> Self {
        // The faces taken around each corner: `around[start[c]..start[c + 1]]`.
        let mut start = vec![0u32; corners + 1];
        for f in (0..faces.len()).filter(|&f| taken[f]) {
            for &c in &faces[f] {
                start[c as usize + 1] += 1;
            }
        }
        for c in 0..corners {
            start[c + 1] += start[c];
        }
        let mut around = vec![0u32; start[corners] as usize];
        let mut next = start.clone();
        for f in (0..faces.len()).filter(|&f| taken[f]) {
            for &c in &faces[f] {
                around[next[c as usize] as usize] = f as u32;
                next[c as usize] += 1;
            }
        }
        let mut agreed = Self {
            part: vec![NONE; faces.len()],
            turned: vec![false; faces.len()],
            agrees: Vec::new(),
        };
        let mut reached = Vec::new();
        for first in (0..faces.len()).filter(|&f| taken[f]) {
            if agreed.part[first] != NONE {
                continue;
            }
            let id = agreed.agrees.len() as u32;
            agreed.agrees.push(true);
            agreed.part[first] = id;
            reached.push(first);
            while let Some(f) = reached.pop() {
                let [a, b, c] = faces[f];
                let edges = if agreed.turned[f] {
                    [(a, c), (c, b), (b, a)]
                } else {
                    [(a, b), (b, c), (c, a)]
                };
                for (from, to) in edges.into_iter().filter(|(from, to)| from != to) {
                    let range = start[from as usize] as usize..start[from as usize + 1] as usize;
                    let mut beside = around[range]
                        .iter()
                        .map(|&g| g as usize)
                        .filter(|&g| g != f && faces[g].contains(&to));
                    let (Some(g), None) = (beside.next(), beside.next()) else {
                        continue;
                    };
                    // Wound against `f` where, as `f` runs, `g` runs from `from` to `to` too.
                    let along = (0..3).any(|k| faces[g][k] == from && faces[g][(k + 1) % 3] == to);
                    if agreed.part[g] == NONE {
                        agreed.part[g] = id;
                        agreed.turned[g] = along;
                        reached.push(g);
                    } else if agreed.turned[g] != along {
                        agreed.agrees[id as usize] = false;
                    }
                }
            }
        }
        agreed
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
        assert_eq!(turn_outward(&p, &mut turned), 4);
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
        assert_eq!(turn_outward(&p, &mut t), 4);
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
    }

    #[test]
    fn a_sheet_taken_twice_encloses_nothing_and_keeps_its_faces() {
        // A face twice, wound alike: taken as agreeing (one turned), the two close each other's
        // edges, and bound no volume.
        let p = vec![Vec3::ZERO, Vec3::X, Vec3::Y];
        let mut twice = vec![[0, 1, 2], [0, 1, 2]];
        assert_eq!(turn_outward(&p, &mut twice), 0);
        assert_eq!(twice, [[0, 1, 2], [0, 1, 2]]);
    }

    #[test]
    fn faces_wound_against_the_rest_of_a_closed_part_are_turned_to_face_out() {
        let (p, t) = tetrahedron(Vec3::ZERO);
        let centre = Vec3::splat(0.25);
        // One face of four inward: that one is turned.
        let mut one = t.clone();
        one[2] = inside_out(&t[2..3])[0];
        assert_eq!(turn_outward(&p, &mut one), 1);
        assert_eq!(one[2], t[2]);
        assert!(outward(&p, &one, centre));
        // Three of four inward, the first of them where the part is begun: the three are.
        let mut three = inside_out(&t);
        three[3] = t[3];
        assert_eq!(turn_outward(&p, &mut three), 3);
        assert!(outward(&p, &three, centre));
    }

    #[test]
    fn two_closed_parts_on_one_edge_are_each_turned_on_their_own() {
        // Two tetrahedra sharing the edge from (0, 0, 0) to (1, 0, 0), the second the first
        // turned half a turn about x: four faces on the edge, so it joins none, and each part is
        // closed by its own faces.
        let (mut p, t) = tetrahedron(Vec3::ZERO);
        let half_turned: Vec<Vec3> = p.iter().map(|v| Vec3::new(v.x, -v.y, -v.z)).collect();
        let base = p.len() as u32;
        p.extend(half_turned);
        // One face of the first inward, and all of the second.
        let mut both: Vec<[u32; 3]> = t.clone();
        both[1] = inside_out(&t[1..2])[0];
        both.extend(inside_out(&t).iter().map(|f| f.map(|i| i + base)));
        assert_eq!(turn_outward(&p, &mut both), 5);
        assert!(outward(&p, &both[..4], Vec3::splat(0.25)));
        assert!(outward(&p, &both[4..], Vec3::new(0.25, -0.25, -0.25)));
    }
}
