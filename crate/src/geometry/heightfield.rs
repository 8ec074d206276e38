use super::sweep::EDGE_SLACK;
use super::{Entry, GeometryError, Mesh, Primitive, Triangle, segment_enters, triangles_intersect};
use glam::{Vec2, Vec3, Vec3A};

/// A terrain: heights on a square grid of `resolution x resolution` vertices in the xz plane,
/// y up. Its mesh has two triangles per grid cell, split along the diagonal from the cell's
/// (x, z) corner to its (x + 1, z + 1) corner, facing up; `height_at` is exact on that mesh, which
/// is what the penetration metric needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Heightfield {
    /// The (x, z) of vertex (0, 0).
    origin: Vec2,
    spacing: f32,
    /// `1 / spacing`: `height_at` runs for every particle every step.
    per_unit: f32,
    resolution: usize,
    heights: Vec<f32>,
    /// At least the longest edge of any of the mesh's triangles: how far past a cell the edge
    /// slack of `segment_enters` reaches.
    longest_edge: f32,
    ceilings: Ceilings,
}

/// 1.5 x 2^23: added to a value in [-2^22, 2^22), the sum lies in [2^23, 2^24), where an `f32`'s
/// units are its mantissa's lowest bit, so the value is rounded to the nearest integer, and the
/// sum's bits less this constant's are that integer.
const ROUNDING: f32 = 12_582_912.0;

/// What the guard asks of the terrain for every particle in every substep (`clear_above`), kept
/// beside the heights: per grid cell, the highest vertex of the 3 x 3 cells around it (one `f32`
/// a cell, so as much memory again as the heights, up to four times that where the side is
/// rounded up to a power of two). A segment that starts in a cell, moves less
/// than a cell along x and along z, and stays above that cell's ceiling cannot meet the surface:
/// every terrain triangle it could reach lies in those nine cells, below their highest vertex.
#[derive(Clone, Debug, PartialEq)]
struct Ceilings {
    grid: CeilingGrid,
    /// Row after row, x fastest, as the heights.
    tops: Vec<f32>,
}

/// Where a point's cell of the ceilings is, and how far it may move.
#[derive(Clone, Copy, Debug, PartialEq)]
struct CeilingGrid {
    /// The grid's (x, 0, z) corner moved in by half a cell, and cells per unit, as vectors for
    /// one subtraction and one product per particle: a point's cell coordinate less a half,
    /// which rounded to the nearest integer (`ROUNDING`) is the cell it lies in.
    half_in: Vec3A,
    per_unit: Vec3A,
    /// Less than a cell along x and z, by the rounding of a cell coordinate (`slack`); no limit
    /// along y.
    reach: Vec3A,
    /// The grid's cells per side rounded up to a power of two, `1 << bits`, so that one compare
    /// bounds both cell coordinates and a shift makes the index; the cells past the grid's are
    /// never clear (infinitely high).
    cells: u32,
    bits: u32,
}

/// The terrain's test of a particle's segment (`clear_above`), by value: a loop over the
/// particles keeps it in registers instead of reading the terrain again for each (it cannot
/// know that writing its results leaves the terrain as it was).
#[derive(Clone, Copy, Debug)]
pub struct Clearance<'a> {
    grid: CeilingGrid,
    tops: &'a [f32],
}

impl Ceilings {
    fn new(origin: Vec2, spacing: f32, resolution: usize, heights: &[f32]) -> Self {
        let (n, cells) = (resolution, resolution - 1);
        // The highest vertex of the window of vertices `i - 1 ..= i + 2` (clipped to the grid)
        // around each cell `i` of a line of `n` vertices read by `at`.
        let window = |i: usize, at: &dyn Fn(usize) -> f32| {
            (i.saturating_sub(1)..=(i + 2).min(n - 1))
                .map(at)
                .fold(f32::NEG_INFINITY, f32::max)
        };
        let mut rows = vec![0.0; n * cells];
        for j in 0..n {
            for i in 0..cells {
                rows[j * cells + i] = window(i, &|a| heights[j * n + a]);
            }
        }
        let bits = cells.next_power_of_two().trailing_zeros();
        let mut tops = vec![f32::INFINITY; 1 << (2 * bits)];
        for j in 0..cells {
            for i in 0..cells {
                tops[j << bits | i] = window(j, &|b| rows[b * cells + i]);
            }
        }
        // How far a computed cell coordinate (or a vertex's place) can be from the true one, in
        // cells: a few roundings of the largest coordinate on the grid.
        let size = spacing * cells as f32;
        let slack = 8.0 * f32::EPSILON * (origin.abs().max_element() + size) / spacing;
        let reach = spacing * (1.0 - 2.0 * slack);
        let grid = CeilingGrid {
            half_in: Vec3A::new(origin.x, 0.0, origin.y) + 0.5 * spacing,
            per_unit: Vec3A::splat(1.0 / spacing),
            reach: Vec3A::new(reach, f32::INFINITY, reach),
            cells: 1 << bits,
            bits,
        };
        Self { grid, tops }
    }
}

impl Clearance<'_> {
    /// Whether the segment from `from` to `to` surely keeps off the surface: it moves less than a
    /// grid cell along x and z and stays above the highest vertex of the cells it can reach
    /// (`Ceilings`). False where that is not sure (near the surface, off the grid, a long move,
    /// NaN), which says nothing: the guard then asks the terrain's field exactly. The guard's
    /// test for the terrain, made for every particle in every substep, so a few instructions.
    #[inline(always)]
    pub fn clear_above(&self, from: Vec3, to: Vec3) -> bool {
        let c = &self.grid;
        let (a, b) = (Vec3A::from(from), Vec3A::from(to));
        let near = (b - a).abs().cmplt(c.reach).all();
        // The cells by the float's own rounding (`ROUNDING`), no conversion. Anything below the
        // grid (or NaN, or far off) leaves bits that are no cell: too large as an unsigned
        // number.
        let rounded = (a - c.half_in) * c.per_unit + ROUNDING;
        let cell = |t: f32| t.to_bits().wrapping_sub(ROUNDING.to_bits());
        let (i, j) = (cell(rounded.x), cell(rounded.z));
        if !(near & ((i | j) < c.cells)) {
            return false;
        }
        // SAFETY: i and j are below `cells`, a power of two, and `tops` has `cells * cells`
        // entries.
        let top = unsafe { *self.tops.get_unchecked((j << c.bits | i) as usize) };
        // Both ends above, without a branch; a NaN fails.
        (from.y > top) & (to.y > top)
    }
}

impl Heightfield {
    /// Samples `height(x, z)` over the square `[origin, origin + size]` with `resolution` vertices
    /// per side (at least 2).
    pub fn from_fn(
        origin: Vec2,
        size: f32,
        resolution: usize,
        height: impl Fn(f32, f32) -> f32,
    ) -> Self {
        let resolution = resolution.max(2);
        let spacing = size / (resolution - 1) as f32;
        let mut heights = Vec::with_capacity(resolution * resolution);
        for j in 0..resolution {
            for i in 0..resolution {
                let x = origin.x + i as f32 * spacing;
                let z = origin.y + j as f32 * spacing;
                heights.push(height(x, z));
            }
        }
        let ceilings = Ceilings::new(origin, spacing, resolution, &heights);
        let (low, high) = heights
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), &y| {
                (l.min(y), h.max(y))
            });
        Self {
            origin,
            spacing,
            per_unit: 1.0 / spacing,
            resolution,
            longest_edge: 1.5 * spacing + (high - low),
            heights,
            ceilings,
        }
    }

    /// The (x, z) of the grid's first corner and the length of its side.
    pub fn extent(&self) -> (Vec2, f32) {
        (self.origin, self.spacing * (self.resolution - 1) as f32)
    }

    pub fn resolution(&self) -> usize {
        self.resolution
    }

    fn h(&self, i: usize, j: usize) -> f32 {
        self.heights[j * self.resolution + i]
    }

    /// The surface height under (x, z), or `None` off the grid.
    #[inline(always)]
    pub fn height_at(&self, x: f32, z: f32) -> Option<f32> {
        let fx = (x - self.origin.x) * self.per_unit;
        let fz = (z - self.origin.y) * self.per_unit;
        let cells = (self.resolution - 1) as u32;
        if !(fx >= 0.0 && fx <= cells as f32 && fz >= 0.0 && fz <= cells as f32) {
            return None;
        }
        let i = (fx as u32).min(cells - 1) as usize;
        let j = (fz as u32).min(cells - 1) as usize;
        let (u, w) = (fx - i as f32, fz - j as f32);
        let row = j * self.resolution + i;
        let (h00, h10) = (self.heights[row], self.heights[row + 1]);
        let next = row + self.resolution;
        let (h01, h11) = (self.heights[next], self.heights[next + 1]);
        // Both triangles' planes, then a select: which triangle a particle is over is a coin
        // toss, and a mispredicted branch here costs more than the second plane.
        let above_diagonal = h00 + (h11 - h01) * u + (h01 - h00) * w;
        let below_diagonal = h00 + (h10 - h00) * u + (h11 - h10) * w;
        Some(if w >= u {
            above_diagonal
        } else {
            below_diagonal
        })
    }

    /// The guard's test of the terrain (`Clearance::clear_above`).
    pub fn clearance(&self) -> Clearance<'_> {
        Clearance {
            grid: self.ceilings.grid,
            tops: &self.ceilings.tops,
        }
    }

    /// Whether any of these triangles (in world space) reaches the terrain: crosses or touches
    /// its surface, or has a vertex below it.
    pub fn touches(&self, triangles: &[Triangle]) -> bool {
        self.first_contact(triangles).is_some()
    }

    /// The upward unit normal of a terrain triangle that one of these triangles (in world
    /// space) reaches, as `touches` sees it; `None` when none does. Only the grid cells under
    /// each triangle are tested, so an object against a large terrain costs little.
    pub fn first_contact(&self, triangles: &[Triangle]) -> Option<Vec3> {
        let cells = (self.resolution - 1) as f32;
        let cell = |v: f32, o: f32| ((v - o) * self.per_unit).clamp(0.0, cells - 1.0) as usize;
        for t in triangles {
            for p in t.0 {
                if self.height_at(p.x, p.z).is_some_and(|h| p.y < h) {
                    let (i, j) = (cell(p.x, self.origin.x), cell(p.z, self.origin.y));
                    return Some(self.cell_triangles(i, j)[0].normal());
                }
            }
            let b = t.bounds();
            let (i0, i1) = (cell(b.min.x, self.origin.x), cell(b.max.x, self.origin.x));
            let (j0, j1) = (cell(b.min.z, self.origin.y), cell(b.max.z, self.origin.y));
            for j in j0..=j1 {
                for i in i0..=i1 {
                    let corners = [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)];
                    let top = corners
                        .iter()
                        .map(|&(a, c)| self.h(a, c))
                        .fold(f32::MIN, f32::max);
                    if b.min.y > top {
                        continue;
                    }
                    if let Some(c) = self
                        .cell_triangles(i, j)
                        .iter()
                        .find(|c| triangles_intersect(t, c))
                    {
                        return Some(c.normal());
                    }
                }
            }
        }
        None
    }

    /// Where the segment `from -> to` first enters the surface through a triangle's front side
    /// (`segment_enters`, counting `slack` past the edges), among the triangles of the grid cells
    /// under it: the guard's exact check of the terrain, which needs no lists of the terrain
    /// tree's leaves (it keeps none). Column by column of the grid, the part of the segment over
    /// the column (widened by the edges' reach) names the cells to look at, and a cell whose
    /// highest corner is below that part is passed over; so a long move costs its length in
    /// cells, not the square of it.
    pub fn first_entry(&self, from: Vec3, to: Vec3, slack: f32) -> Option<Entry> {
        if !(from.is_finite() && to.is_finite()) {
            return None;
        }
        // The part of a triangle's plane `segment_enters` takes as its own lies within this of
        // the triangle; it also covers the rounding of the parts' ends, which `slack` (for a
        // frame of this size) is many times over.
        let reach = slack + EDGE_SLACK * self.longest_edge;
        let last = (self.resolution - 2) as f32;
        let cell = |v: f32, o: f32| ((v - o) * self.per_unit).floor();
        let d = to - from;
        let i0 = cell(from.x.min(to.x) - reach, self.origin.x).max(0.0);
        let i1 = cell(from.x.max(to.x) + reach, self.origin.x).min(last);
        // Both ends are finite, so are the cells: off the grid, the range is empty.
        if i0 > i1 {
            return None;
        }
        let mut first: Option<Entry> = None;
        for i in i0 as usize..=i1 as usize {
            let x0 = self.origin.x + i as f32 * self.spacing - reach;
            let x1 = x0 + self.spacing + 2.0 * reach;
            let (t0, t1) = if d.x == 0.0 {
                (0.0, 1.0)
            } else {
                let (a, b) = ((x0 - from.x) / d.x, (x1 - from.x) / d.x);
                (a.min(b).max(0.0), a.max(b).min(1.0))
            };
            if t0 > t1 {
                continue;
            }
            let (p, q) = (from + d * t0, from + d * t1);
            let j0 = cell(p.z.min(q.z) - reach, self.origin.y).max(0.0);
            let j1 = cell(p.z.max(q.z) + reach, self.origin.y).min(last);
            if j0 > j1 {
                continue;
            }
            let low = p.y.min(q.y) - reach;
            for j in j0 as usize..=j1 as usize {
                let top = [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
                    .map(|(a, c)| self.h(a, c))
                    .into_iter()
                    .fold(f32::NEG_INFINITY, f32::max);
                if low > top {
                    continue;
                }
                for t in &self.cell_triangles(i, j) {
                    if let Some(e) = segment_enters(t, from, to, slack)
                        && first.is_none_or(|f| e.at < f.at)
                    {
                        first = Some(e);
                    }
                }
            }
        }
        match self.side_entry(from, to) {
            Some(e) if first.is_none_or(|f| e.at < f.at) => Some(e),
            _ => first,
        }
    }

    /// Where the segment `from -> to` goes in through one of the walls under the grid's edges,
    /// from beside the terrain to under its surface: the ground is solid below the surface (the
    /// stats count a particle there as a penetration), and no triangle stands in the way there.
    /// Each wall is the vertical plane of one edge of the grid, below the edge's heights, its
    /// normal out; the earliest crossed from outside.
    fn side_entry(&self, from: Vec3, to: Vec3) -> Option<Entry> {
        let (origin, size) = self.extent();
        let d = to - from;
        let mut first: Option<Entry> = None;
        for (axis, other) in [(0, 2), (2, 0)] {
            let (lo, hi) = (origin[axis / 2], origin[axis / 2] + size);
            for (plane, out) in [(lo, -1.0), (hi, 1.0)] {
                let (start, end) = (out * (from[axis] - plane), out * (to[axis] - plane));
                if !(start > 0.0 && end <= 0.0) {
                    continue;
                }
                let at = start / (start - end);
                let mut p = from + d * at;
                let range = (origin[other / 2], origin[other / 2] + size);
                if !(p[other] >= range.0 && p[other] <= range.1) {
                    continue;
                }
                // Its height a hair inside the edge, where the rounding of `plane` cannot put
                // it off the grid.
                p[axis] = plane - out * size * 1e-6;
                let below = self.height_at(p.x, p.z).is_some_and(|h| p.y < h);
                if below && first.is_none_or(|f| at < f.at) {
                    let mut normal = Vec3::ZERO;
                    normal[axis] = out;
                    first = Some(Entry {
                        at,
                        start_distance: start,
                        end_distance: end,
                        normal,
                    });
                }
            }
        }
        first
    }

    /// The two triangles of grid cell (i, j), as `mesh` makes them.
    fn cell_triangles(&self, i: usize, j: usize) -> [Triangle; 2] {
        let p = |a: usize, c: usize| {
            glam::Vec3::new(
                self.origin.x + a as f32 * self.spacing,
                self.h(a, c),
                self.origin.y + c as f32 * self.spacing,
            )
        };
        let (p00, p10, p01, p11) = (p(i, j), p(i + 1, j), p(i, j + 1), p(i + 1, j + 1));
        [Triangle([p00, p01, p11]), Triangle([p00, p11, p10])]
    }

    pub fn mesh(&self) -> Result<Mesh, GeometryError> {
        let n = self.resolution;
        let mut positions = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                let x = self.origin.x + i as f32 * self.spacing;
                let z = self.origin.y + j as f32 * self.spacing;
                positions.push(Vec3::new(x, self.h(i, j), z));
            }
        }
        let mut triangles = Vec::with_capacity(2 * (n - 1) * (n - 1));
        let at = |i: usize, j: usize| (j * n + i) as u32;
        for j in 0..n - 1 {
            for i in 0..n - 1 {
                triangles.push([at(i, j), at(i, j + 1), at(i + 1, j + 1)]);
                triangles.push([at(i, j), at(i + 1, j + 1), at(i + 1, j)]);
            }
        }
        Mesh::new(positions, triangles)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Primitive;

    /// One cell of side 2 with heights 0, 1, 2 and 4 at its corners (x, z) = (0, 0), (2, 0),
    /// (0, 2) and (2, 2).
    fn one_cell() -> Heightfield {
        let corners = |x: f32, z: f32| match (x > 1.0, z > 1.0) {
            (false, false) => 0.0,
            (true, false) => 1.0,
            (false, true) => 2.0,
            (true, true) => 4.0,
        };
        Heightfield::from_fn(Vec2::ZERO, 2.0, 2, corners)
    }

    #[test]
    fn height_is_exact_on_the_mesh_triangles() {
        let hf = one_cell();
        assert_eq!(hf.height_at(0.0, 0.0), Some(0.0));
        assert_eq!(hf.height_at(2.0, 2.0), Some(4.0));
        // On the diagonal both triangles agree: half way from 0 to 4.
        assert_eq!(hf.height_at(1.0, 1.0), Some(2.0));
        // Below the diagonal (x > z) the triangle (0,0), (2,2), (2,0): at (1.5, 0.5) the height
        // is 0 + (1 - 0) * 0.75 + (4 - 1) * 0.25 = 1.5.
        assert_eq!(hf.height_at(1.5, 0.5), Some(1.5));
        // Above it the triangle (0,0), (0,2), (2,2): 0 + (4 - 2) * 0.25 + (2 - 0) * 0.75 = 2.
        assert_eq!(hf.height_at(0.5, 1.5), Some(2.0));
        assert_eq!(hf.height_at(2.1, 1.0), None);
        assert_eq!(hf.height_at(f32::NAN, 1.0), None);
        let mesh = hf.mesh().unwrap();
        assert_eq!(mesh.triangle_count(), 2);
        assert!(mesh.triangles().all(|t| t.normal().y > 0.0));
        let v = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
        // Upright over (1.5, 0.5), where the surface is at 1.5: from 1.2 to 2 it pierces it...
        let piercing = Triangle([v(1.4, 1.2, 0.5), v(1.6, 1.2, 0.5), v(1.5, 2.0, 0.5)]);
        assert!(hf.touches(&[piercing]));
        // ...from 1.6 up it clears it, and a triangle off the grid touches nothing.
        let above = Triangle([v(1.4, 1.6, 0.5), v(1.6, 1.6, 0.5), v(1.5, 2.0, 0.5)]);
        assert!(!hf.touches(&[above]));
        let away = Triangle([v(5.0, -1.0, 5.0), v(6.0, -1.0, 5.0), v(5.5, 0.0, 5.0)]);
        assert!(!hf.touches(&[away]));
        // Wholly under the surface counts: a vertex is below it.
        let buried = Triangle([v(1.4, 0.5, 0.5), v(1.6, 0.5, 0.5), v(1.5, 0.8, 0.5)]);
        assert!(hf.touches(&[buried]));
    }

    #[test]
    fn clear_above_takes_the_highest_vertex_around_and_a_move_of_less_than_a_cell() {
        // The cell of side 2 with heights 0, 1, 2, 4 (as above): its ceiling is 4, the top
        // corner, though the surface under (0.5, 0.5) is only at 0.5.
        let hf = one_cell();
        let clear = |from, to| hf.clearance().clear_above(from, to);
        let v = Vec3::new;
        assert!(clear(v(0.5, 4.1, 0.5), v(1.5, 4.2, 1.5)));
        // Above the surface all the way, but not above 4: not sure, so not settled.
        assert!(!clear(v(0.5, 3.9, 0.5), v(0.6, 3.9, 0.6)));
        assert!(!clear(v(0.5, 4.1, 0.5), v(0.6, 3.9, 0.6)));
        // A move of a cell or more along x or z, however high.
        assert!(!clear(v(0.5, 9.0, 0.5), v(2.5, 9.0, 0.5)));
        assert!(!clear(v(0.5, 9.0, 0.5), v(0.5, 9.0, 2.5)));
        // On the grid's edges; off the grid, and NaN.
        assert!(clear(v(0.0, 9.0, 0.0), v(0.1, 9.0, 0.1)));
        assert!(clear(v(2.0, 9.0, 2.0), v(1.9, 9.0, 1.9)));
        assert!(!clear(v(-0.1, 9.0, 0.5), v(0.0, 9.0, 0.5)));
        assert!(!clear(v(2.1, 9.0, 0.5), v(2.0, 9.0, 0.5)));
        assert!(!clear(v(-5.0, 9.0, 0.5), v(-5.0, 9.0, 0.6)));
        assert!(!clear(v(f32::NAN, 9.0, 0.5), v(0.5, 9.0, 0.5)));
        assert!(!clear(v(0.5, 9.0, 0.5), v(0.5, f32::NAN, 0.5)));
        assert!(!clear(v(0.5, 9.0, 0.5), v(f32::NAN, 9.0, 0.5)));
    }

    /// A bumpy 9 x 9 grid of spacing 1 off the origin (heights from 0 to 3 drawn from `rng`),
    /// and its corner.
    fn bumpy(rng: &mut crate::rng::Rng) -> (Heightfield, Vec2) {
        let heights: Vec<f32> = (0..81).map(|_| rng.range(0.0, 3.0)).collect();
        let origin = Vec2::new(-3.0, 2.0);
        let hf = Heightfield::from_fn(origin, 8.0, 9, |x, z| {
            heights[((z - origin.y).round() as usize) * 9 + (x - origin.x).round() as usize]
        });
        (hf, origin)
    }

    #[test]
    fn a_segment_clear_above_meets_no_terrain_triangle() {
        // A bumpy 9 x 9 grid off the origin, and segments in and around it, up to one and a half
        // cells long: every one that `clear_above` settles is checked against every triangle of
        // the mesh, exactly and in f64, independently of the ceilings.
        let mut rng = crate::rng::Rng::new(7);
        let (hf, origin) = bumpy(&mut rng);
        let mesh = hf.mesh().unwrap();
        let triangles: Vec<Triangle> = mesh.triangles().collect();
        let (mut settled, mut meeting) = (0, 0);
        for _ in 0..20_000 {
            // A quarter of the starts on a grid line along x or z, where a cell's number is
            // decided by a rounding.
            let (x, z) = (
                rng.range(origin.x - 1.5, origin.x + 9.5),
                rng.range(origin.y - 1.5, origin.y + 9.5),
            );
            let (snap_x, snap_z) = (rng.range(0.0, 1.0) < 0.25, rng.range(0.0, 1.0) < 0.25);
            let on_line = |t: f32, o: f32, snap: bool| if snap { (t - o).round() + o } else { t };
            let from = Vec3::new(
                on_line(x, origin.x, snap_x),
                rng.range(-1.0, 5.0),
                on_line(z, origin.y, snap_z),
            );
            let to = from
                + Vec3::new(
                    rng.range(-1.5, 1.5),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.5, 1.5),
                );
            let meets = triangles
                .iter()
                .any(|t| segment_meets_triangle(from, to, t));
            meeting += meets as usize;
            if hf.clearance().clear_above(from, to) {
                settled += 1;
                assert!(!meets, "{from} to {to} meets the terrain, yet was settled");
            }
        }
        // Both kinds are there, so the check above could fail.
        assert!(
            settled > 1_000 && meeting > 1_000,
            "settled {settled}, meeting {meeting}"
        );
    }

    #[test]
    fn first_entry_finds_the_earliest_entry_of_any_triangle() {
        // The bumpy grid of the test above, and segments from short to twelve cells long (some
        // straight down, some along a grid line, some ending on one, some off the grid): the walk over the cells
        // under a segment must find what a search of every triangle finds, and every segment
        // from above the surface to below it (by `height_at`, independently) must enter.
        let mut rng = crate::rng::Rng::new(11);
        let (hf, origin) = bumpy(&mut rng);
        let triangles: Vec<Triangle> = hf.mesh().unwrap().triangles().collect();
        let slack = 40.0 * f32::EPSILON * 8.0;
        let (mut entering, mut through, mut walls) = (0, 0, 0);
        for n in 0..20_000 {
            let from = Vec3::new(
                rng.range(origin.x - 1.0, origin.x + 9.0),
                rng.range(-1.0, 5.0),
                rng.range(origin.y - 1.0, origin.y + 9.0),
            );
            let reach = [0.5, 2.0, 12.0][n % 3];
            let mut to = from
                + Vec3::new(
                    rng.range(-reach, reach),
                    rng.range(-4.0, 2.0),
                    rng.range(-reach, reach),
                );
            // Some ends on grid lines, where the triangle that is met is decided by rounding.
            let line = |t: f32, o: f32| (t - o).round() + o;
            match n % 10 {
                0 => to = Vec3::new(from.x, to.y, from.z),
                1 => to.z = from.z,
                2 => to = Vec3::new(line(from.x, origin.x), to.y, line(from.z, origin.y)),
                3 => to.z = line(to.z, origin.y),
                4 => to.x = line(to.x, origin.x),
                _ => {}
            }
            let every = triangles
                .iter()
                .filter_map(|t| segment_enters(t, from, to, slack))
                .map(|e| e.at)
                .reduce(f32::min);
            let walked = hf.first_entry(from, to, slack);
            let above = |p: Vec3| hf.height_at(p.x, p.z).map(|h| p.y > h);
            match walked {
                // Before any triangle, through a wall under an edge: from beside the grid, a
                // point on the grid's edge (by `height_at`, a hair either side) under its height,
                // the normal out along one axis.
                Some(e) if every.is_none_or(|t| e.at < t) => {
                    let at = from + (to - from) * e.at;
                    let out = e.normal * 1e-3;
                    assert_eq!(
                        above(from),
                        None,
                        "{from} to {to}: a wall's entry from over the grid"
                    );
                    assert_eq!(
                        above(at + out),
                        None,
                        "{from} to {to}: {at} is not at an edge"
                    );
                    assert_eq!(
                        above(at - out),
                        Some(false),
                        "{from} to {to}: {at} is over the edge"
                    );
                    assert_eq!(e.normal.abs().max_element(), 1.0);
                    assert_eq!(e.normal.y, 0.0);
                    walls += 1;
                }
                _ => assert_eq!(walked.map(|e| e.at), every, "{from} to {to}"),
            }
            entering += walked.is_some() as usize;
            // From over the surface or beside the grid to under the surface, it goes in.
            if above(from) != Some(false) && above(to) == Some(false) {
                through += 1;
                assert!(
                    walked.is_some(),
                    "{from} to {to} goes under, yet enters nothing"
                );
            }
        }
        assert!(
            entering > 2_000 && through > 1_000 && walls > 50,
            "{entering}, {through}, {walls}"
        );
        let nan = Vec3::new(0.0, f32::NAN, 4.0);
        assert_eq!(hf.first_entry(Vec3::new(0.0, 5.0, 4.0), nan, slack), None);
    }

    /// Whether the closed segment `p`-`q` touches triangle `t`, in f64 (Moller and Trumbore).
    fn segment_meets_triangle(p: Vec3, q: Vec3, t: &Triangle) -> bool {
        let f = |v: Vec3| v.as_dvec3();
        let (p, d) = (f(p), f(q) - f(p));
        let [a, b, c] = t.0.map(f);
        let (e1, e2) = (b - a, c - a);
        let h = d.cross(e2);
        let det = e1.dot(h);
        if det.abs() < 1e-12 {
            return false;
        }
        let s = p - a;
        let u = s.dot(h) / det;
        let k = s.cross(e1);
        let w = d.dot(k) / det;
        let t = e2.dot(k) / det;
        (0.0..=1.0).contains(&u) && w >= 0.0 && u + w <= 1.0 && (0.0..=1.0).contains(&t)
    }
}
