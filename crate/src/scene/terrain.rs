//! Procedural terrains: every one is a seeded function of (x, z), so a scene reproduces its
//! terrain exactly from a handful of numbers.

use crate::geometry::Heightfield;
use crate::rng::Rng;
use glam::Vec2;
use serde::{Deserialize, Serialize};
use std::f32::consts::TAU;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub enum TerrainPreset {
    /// For the paper's cloud demo (Figure 4): wind from +x meets a valley between two ranges,
    /// which squeezes the cloud (Figures 4e-4g), then a mountain ridge across its path whose
    /// crest is highest where the cloud crosses it, so that its slopes push the cloud apart as
    /// it clears it (4h-4i).
    ValleyRidge,
    /// Seeded rolling hills.
    Rolling,
    /// For the paper's airplane demo (Figure 5): mountains cut by a river canyon that winds
    /// through several turns from x = -size/2 to x = +size/2 (`canyon_center` says where).
    Canyon,
    /// The benchmark surface `8 sin(0.08x) cos(0.06z) + 4 sin(0.23x + 1) sin(0.19z)` over
    /// `[0, size]^2`, shifted to be centred; amplitude scales it (1 = as written), seed unused.
    Sines,
}

/// A terrain as a scene stores it: a square of side `size` centred on the origin.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct TerrainSpec {
    pub preset: TerrainPreset,
    pub seed: u32,
    pub size: f32,
    /// Vertices per side.
    pub resolution: u32,
    /// Height scale.
    pub amplitude: f32,
}

impl TerrainSpec {
    pub fn heightfield(&self) -> Heightfield {
        let (size, a) = (self.size, self.amplitude);
        let origin = Vec2::splat(-0.5 * size);
        let n = self.resolution as usize;
        match self.preset {
            TerrainPreset::ValleyRidge => {
                let noise = Roughness::new(self.seed, 4);
                Heightfield::from_fn(origin, size, n, |x, z| {
                    let (u, w) = (x / size, z / size);
                    // The ranges: a floor 20 units wide between walls that rise over 16 more,
                    // narrower than the cloud, so the walls squeeze it from the sides.
                    let along = plateau(u, 0.05, 0.28, 0.06);
                    let walls = smoothstep(0.1, 0.26, w.abs());
                    // Highest on the cloud's course (w = 0) and gone at the sides: its slopes
                    // push the cloud outwards as it climbs and clears it. Particles do not push
                    // each other, so a cloud squeezed between walls stays narrow on level
                    // ground, and a ridge level across the terrain would only hold it back.
                    let ridge = 0.5 * (-((u + 0.14) / 0.14).powi(2) - (w / 0.15).powi(2)).exp();
                    a * (along * walls + ridge + 0.08 * noise.at(u, w))
                })
            }
            TerrainPreset::Canyon => {
                let noise = Roughness::new(self.seed, 4);
                let path = CanyonPath::new(self.seed);
                Heightfield::from_fn(origin, size, n, |x, z| {
                    let (u, w) = (x / size, z / size);
                    let across = (w - path.at(u)).abs() * path.steepness(u);
                    let walls = smoothstep(CANYON_FLOOR, CANYON_FLOOR + CANYON_SLOPE, across);
                    a * (walls * (0.8 + 0.2 * noise.at(u, w)) + 0.015 * noise.at(4.0 * u, 4.0 * w))
                })
            }
            TerrainPreset::Rolling => {
                let noise = Roughness::new(self.seed, 5);
                Heightfield::from_fn(origin, size, n, |x, z| a * noise.at(x / size, z / size))
            }
            TerrainPreset::Sines => Heightfield::from_fn(origin, size, n, |x, z| {
                let (x, z) = (x + 0.5 * size, z + 0.5 * size);
                a * (8.0 * (0.08 * x).sin() * (0.06 * z).cos()
                    + 4.0 * (0.23 * x + 1.0).sin() * (0.19 * z).sin())
            }),
        }
    }
}

/// Half the width of the canyon's floor, and the width of its walls, as fractions of the size,
/// measured square to the canyon's course.
const CANYON_FLOOR: f32 = 0.07;
const CANYON_SLOPE: f32 = 0.025;

impl TerrainSpec {
    /// A point `height` above the canyon's floor at `x` (above the middle of the terrain for
    /// other presets): where the canyon presets start their airplanes.
    pub fn above_canyon_floor(&self, x: f32, height: f32) -> glam::Vec3 {
        let z = self.canyon_center(x).unwrap_or(0.0);
        let floor = self.heightfield().height_at(x, z).unwrap_or(0.0);
        glam::Vec3::new(x, floor + height, z)
    }

    /// The unit horizontal direction down the canyon at `x` (+x for other presets).
    pub fn along_canyon(&self, x: f32) -> glam::Vec3 {
        let z = |x: f32| self.canyon_center(x).unwrap_or(0.0);
        glam::Vec3::new(1.0, 0.0, z(x + 0.5) - z(x - 0.5)).normalize()
    }

    /// The z of the canyon's two rims at x, where its walls reach their full height on either
    /// side, for the canyon preset; `None` for other presets.
    pub fn canyon_rims(&self, x: f32) -> Option<[f32; 2]> {
        (self.preset == TerrainPreset::Canyon).then(|| {
            let path = CanyonPath::new(self.seed);
            let u = x / self.size;
            let half = (CANYON_FLOOR + CANYON_SLOPE) / path.steepness(u) * self.size;
            let z = path.at(u) * self.size;
            [z - half, z + half]
        })
    }

    /// The z of the canyon's floor at x, for the canyon preset; `None` for other presets.
    pub fn canyon_center(&self, x: f32) -> Option<f32> {
        (self.preset == TerrainPreset::Canyon)
            .then(|| CanyonPath::new(self.seed).at(x / self.size) * self.size)
    }
}

/// The canyon's course: z as a function of x in unit coordinates, two seeded waves that make
/// three or four turns across the terrain.
struct CanyonPath {
    waves: [(f32, f32, f32); 2],
}

impl CanyonPath {
    fn new(seed: u32) -> Self {
        let mut rng = Rng::new(seed as u64 ^ 0xC0FFEE);
        Self {
            waves: [
                (0.11, 1.25 * TAU * rng.range(0.9, 1.1), rng.range(0.0, TAU)),
                (0.025, 2.7 * TAU * rng.range(0.9, 1.1), rng.range(0.0, TAU)),
            ],
        }
    }

    fn at(&self, u: f32) -> f32 {
        self.waves
            .iter()
            .map(|(a, k, phase)| a * (k * u + phase).sin())
            .sum()
    }

    /// `cos` of the course's angle to the x axis: turns an across-z distance into one square
    /// to the course, so the canyon is as wide in its bends as on its straights.
    fn steepness(&self, u: f32) -> f32 {
        let slope: f32 = self
            .waves
            .iter()
            .map(|(a, k, phase)| a * k * (k * u + phase).cos())
            .sum();
        1.0 / (1.0 + slope * slope).sqrt()
    }
}

/// Seeded sine octaves of random direction and phase, about -1 to 1, over unit coordinates.
struct Roughness {
    waves: Vec<(Vec2, f32, f32)>,
}

impl Roughness {
    fn new(seed: u32, octaves: u32) -> Self {
        let mut rng = Rng::new(seed as u64);
        let waves = (0..octaves)
            .map(|k| {
                let angle = rng.range(0.0, TAU);
                let frequency = 1.5 * 2f32.powi(k as i32) * rng.range(0.8, 1.25);
                let direction = Vec2::from_angle(angle) * frequency * TAU;
                (direction, rng.range(0.0, TAU), 0.5f32.powi(k as i32))
            })
            .collect();
        Self { waves }
    }

    fn at(&self, u: f32, w: f32) -> f32 {
        let p = Vec2::new(u, w);
        self.waves
            .iter()
            .map(|(d, phase, amp)| amp * (d.dot(p) + phase).sin())
            .sum()
    }
}

fn smoothstep(lo: f32, hi: f32, x: f32) -> f32 {
    let t = ((x - lo) / (hi - lo)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// 1 on `[lo, hi]`, easing to 0 over `edge` on either side.
fn plateau(x: f32, lo: f32, hi: f32, edge: f32) -> f32 {
    smoothstep(lo - edge, lo, x) * (1.0 - smoothstep(hi, hi + edge, x))
}
