//! The crossing checker: whether anything crossed a surface during a substep, worked out
//! without the tree, the leaf index or the guard's tests (`World::step_watched` shows each
//! substep's before and after). Plain and in `f64`, so that it is an independent answer:
//!
//! - a particle's segment against the terrain: the height of the segment above the terrain's
//!   mesh is piecewise linear along it, with breaks only where its ground projection crosses a
//!   grid line or a cell's diagonal, so it dips below the surface exactly when it is below at one
//!   of those breaks or at an end (read from the mesh's own vertices);
//! - a particle's segment against every triangle of each object whose bounds it meets, in the
//!   object's frame (its pose before the substep at the start, after it at the end): crossing
//!   from the front of a triangle to behind it, through it;
//! - bodies against the terrain (points sampled over every triangle, none below the surface)
//!   and against each other (`meshes_intersect`, the brute-force triangle test).

use glam::{DVec3, Vec3};
use octofield::geometry::{Mesh, Pose, meshes_intersect};
use octofield::world::{Substep, World};

/// What crossed in one substep.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Found {
    /// Particles whose segment went below the terrain from above it (or from off the grid).
    pub terrain: u32,
    /// Particles whose segment crossed an object's triangle from its front to behind it.
    pub objects: u32,
    /// Particles with a coordinate that is not a finite number.
    pub nan: u32,
    /// Moving bodies reaching below the terrain, and pairs of bodies touching.
    pub bodies: u32,
}

impl Found {
    pub fn add(&mut self, o: Found) {
        self.terrain += o.terrain;
        self.objects += o.objects;
        self.nan += o.nan;
        self.bodies += o.bodies;
    }
}

/// Everything that crossed during the substep `world` has just taken.
pub fn check(world: &World, substep: &Substep) -> Found {
    let terrain = Terrain::of(world.terrain_mesh(), world.terrain().resolution());
    let mut found = Found::default();
    let after = world.particles().positions();
    for (p0, p1) in substep.positions_before.iter().zip(after) {
        if !p1.is_finite() {
            found.nan += 1;
            continue;
        }
        let (a, b) = (p0.as_dvec3(), p1.as_dvec3());
        found.terrain += terrain.goes_below(a, b) as u32;
        for (k, body) in world.bodies().iter().enumerate() {
            let before = substep.poses_before[k + 1];
            let q0 = local(&before, a);
            let q1 = local(&body.pose(), b);
            found.objects += crosses_a_triangle(body.mesh(), q0, q1) as u32;
        }
    }
    let bodies = world.bodies();
    for (i, a) in bodies.iter().enumerate() {
        if a.moving && terrain.reached_by(a.mesh(), &a.pose()) {
            found.bodies += 1;
        }
        for b in &bodies[i + 1..] {
            if (a.moving || b.moving) && meshes_intersect(a.mesh(), &a.pose(), b.mesh(), &b.pose())
            {
                found.bodies += 1;
            }
        }
    }
    found
}

fn local(world_from_local: &Pose, p: DVec3) -> DVec3 {
    let q = world_from_local.rotation.as_dquat().inverse();
    q * (p - world_from_local.translation.as_dvec3())
}

/// The terrain's mesh as a grid of `n x n` vertices, row by row (`Heightfield::mesh`).
struct Terrain {
    n: usize,
    origin: (f64, f64),
    spacing: f64,
    heights: Vec<f64>,
}

impl Terrain {
    fn of(mesh: &Mesh, n: usize) -> Self {
        let p = mesh.positions();
        assert_eq!(p.len(), n * n);
        let origin = (p[0].x as f64, p[0].z as f64);
        let spacing = (p[n - 1].x as f64 - origin.0) / (n - 1) as f64;
        Self {
            n,
            origin,
            spacing,
            heights: p.iter().map(|v| v.y as f64).collect(),
        }
    }

    fn h(&self, i: usize, j: usize) -> f64 {
        self.heights[j * self.n + i]
    }

    /// The surface height at grid coordinates (gx, gz) in cell units, on the mesh's triangles:
    /// (i, j), (i, j+1), (i+1, j+1) above the diagonal, (i, j), (i+1, j+1), (i+1, j) below.
    fn height(&self, gx: f64, gz: f64) -> f64 {
        let cells = (self.n - 1) as f64;
        let (i, j) = (
            gx.floor().clamp(0.0, cells - 1.0),
            gz.floor().clamp(0.0, cells - 1.0),
        );
        let (u, w) = (gx - i, gz - j);
        let (i, j) = (i as usize, j as usize);
        let (h00, h10, h01, h11) = (
            self.h(i, j),
            self.h(i + 1, j),
            self.h(i, j + 1),
            self.h(i + 1, j + 1),
        );
        if w >= u {
            h00 + (h11 - h01) * u + (h01 - h00) * w
        } else {
            h00 + (h10 - h00) * u + (h11 - h10) * w
        }
    }

    fn grid(&self, p: DVec3) -> (f64, f64) {
        (
            (p.x - self.origin.0) / self.spacing,
            (p.z - self.origin.1) / self.spacing,
        )
    }

    /// Whether the segment is below the surface somewhere over the grid, having started above
    /// it (or off the grid).
    fn goes_below(&self, a: DVec3, b: DVec3) -> bool {
        let cells = (self.n - 1) as f64;
        let ((ax, az), (bx, bz)) = (self.grid(a), self.grid(b));
        let on_grid = |gx: f64, gz: f64| (0.0..=cells).contains(&gx) && (0.0..=cells).contains(&gz);
        let below = |s: f64| {
            let (gx, gz) = (ax + (bx - ax) * s, az + (bz - az) * s);
            on_grid(gx, gz) && a.y + (b.y - a.y) * s < self.height(gx, gz)
        };
        if below(0.0) {
            return false;
        }
        // The breaks: where gx, gz or gx - gz passes a whole number.
        let mut breaks = vec![1.0];
        let mut crossings = |from: f64, to: f64| {
            let (lo, hi) = (from.min(to), from.max(to));
            let mut k = lo.ceil();
            while k <= hi {
                if to != from {
                    breaks.push((k - from) / (to - from));
                }
                k += 1.0;
            }
        };
        crossings(ax, bx);
        crossings(az, bz);
        crossings(ax - az, bx - bz);
        breaks
            .into_iter()
            .any(|s| (0.0..=1.0).contains(&s) && below(s))
    }

    /// Whether a posed mesh reaches below the surface: points on a fine barycentric grid over
    /// each of its triangles, tested against the height under them.
    fn reached_by(&self, mesh: &Mesh, pose: &Pose) -> bool {
        let steps = 6;
        mesh.triangles().any(|t| {
            let [a, b, c] = t.0.map(|p| pose.transform_point(p).as_dvec3());
            (0..=steps).any(|i| {
                (0..=steps - i).any(|j| {
                    let (u, v) = (i as f64 / steps as f64, j as f64 / steps as f64);
                    let p = a + (b - a) * u + (c - a) * v;
                    let (gx, gz) = self.grid(p);
                    let cells = (self.n - 1) as f64;
                    (0.0..=cells).contains(&gx)
                        && (0.0..=cells).contains(&gz)
                        && p.y < self.height(gx, gz)
                })
            })
        })
    }
}

/// Whether the local segment `q0 -> q1` passes from the front of one of the mesh's triangles
/// to behind it, through the triangle (its edges included).
fn crosses_a_triangle(mesh: &Mesh, q0: DVec3, q1: DVec3) -> bool {
    let (lo, hi) = (q0.min(q1), q0.max(q1));
    mesh.triangles().any(|t| {
        let [a, b, c] = t.0.map(Vec3::as_dvec3);
        let (tlo, thi) = (a.min(b).min(c), a.max(b).max(c));
        if (0..3).any(|k| thi[k] < lo[k] || tlo[k] > hi[k]) {
            return false;
        }
        let n = (b - a).cross(c - a);
        let (s0, s1) = ((q0 - a).dot(n), (q1 - a).dot(n));
        if !(s0 > 0.0 && s1 < 0.0) {
            return false;
        }
        let x = q0 + (q1 - q0) * (s0 / (s0 - s1));
        (b - a).cross(x - a).dot(n) >= 0.0
            && (c - b).cross(x - b).dot(n) >= 0.0
            && (a - c).cross(x - c).dot(n) >= 0.0
    })
}
