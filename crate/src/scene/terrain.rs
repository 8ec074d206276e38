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
    /// which squeezes the cloud, then a ridge across its path, past which it spreads again.
    ValleyRidge,
    /// Seeded rolling hills.
    Rolling,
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
                    let along = plateau(u, 0.0, 0.3, 0.08);
                    let walls = smoothstep(0.06, 0.24, w.abs());
                    let ridge = 0.6 * (-((u + 0.2) / 0.12).powi(2)).exp();
                    a * (along * walls + ridge + 0.08 * noise.at(u, w))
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
