//! What the stats panel shows after a step: the collision check that does not rely on the field
//! itself, particles measured against the terrain's exact surface. It costs about as much as a
//! step, so it runs when asked for (`World::stats`), not inside every step.

use crate::geometry::Heightfield;
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// Measurements of the particles against the terrain after a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct Clearance {
    /// Particles above (or below) the terrain's grid, the ones measured.
    pub over_terrain: u32,
    /// Particles below the terrain surface.
    pub penetrations: u32,
    /// The least height of a particle above the surface; `None` with nothing over the terrain.
    pub min_clearance: Option<f32>,
    /// The mean height of particles above the surface.
    pub mean_clearance: Option<f32>,
    /// The mean position of all particles.
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub center: Vec3,
}

impl Clearance {
    pub fn measure(terrain: &Heightfield, positions: &[Vec3]) -> Self {
        let mut c = Clearance::default();
        let (mut min, mut sum, mut center) = (f32::INFINITY, 0.0f64, Vec3::ZERO);
        for p in positions {
            center += *p;
            let Some(h) = terrain.height_at(p.x, p.z) else {
                continue;
            };
            let clearance = p.y - h;
            c.over_terrain += 1;
            c.penetrations += (clearance < 0.0) as u32;
            min = min.min(clearance);
            sum += clearance as f64;
        }
        if c.over_terrain > 0 {
            c.min_clearance = Some(min);
            c.mean_clearance = Some((sum / c.over_terrain as f64) as f32);
        }
        if !positions.is_empty() {
            c.center = center / positions.len() as f32;
        }
        c
    }
}
