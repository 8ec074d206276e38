//! Where a scene is seen from. It travels with the scene, so that a shared link or an embed
//! shows what its author saw: the airplane from behind, or the cloud from where they left it.

use super::{ObjectSpec, TerrainSpec};
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// The camera of a scene.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
// ts-rs cannot read this attribute on an enum and warns; it changes nothing in the types.
#[cfg_attr(not(feature = "schema"), serde(deny_unknown_fields))]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub enum Camera {
    /// Behind and above one of the scene's objects (by index in `objects`), looking where it
    /// goes, and easing after it as it moves.
    Follow { object: u32 },
    /// High straight above one of the scene's objects, looking down with +x to the right, as
    /// the paper's Figure 5 shows the canyon, and easing after it as it moves.
    Overhead { object: u32 },
    /// At `position`, looking at `target`; the reader may turn, pan and zoom about the target.
    Orbit {
        #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
        position: Vec3,
        #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
        target: Vec3,
    },
    /// At `position`, looking at `target`, and staying there: a figure that shows exactly
    /// what its author framed.
    Fixed {
        #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
        position: Vec3,
        #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
        target: Vec3,
    },
}

/// The direction the overview looks from (camera minus target): from the right and above, along
/// -z, so the paper's wind (towards -x) blows from right to left.
const OVERVIEW_FROM: Vec3 = Vec3::new(35.0, 62.0, 100.0);
/// The overview's distance over the radius of the terrain's bounding sphere: what fits that
/// sphere in the page's 45-degree vertical field of view (1 / sin 22.5°).
const OVERVIEW_DISTANCE: f32 = 2.613;

impl Camera {
    /// A scene's camera when it says nothing else: behind its first moving object (a flight is
    /// best seen from behind the airplane), else an overview of the terrain.
    pub fn default_for(terrain: &TerrainSpec, objects: &[ObjectSpec]) -> Self {
        let first_moving = objects.iter().position(|o| o.moving);
        Self::default_from(terrain.size, terrain.amplitude, first_moving)
    }

    /// `default_for`, from the few numbers it depends on: the terrain's size and amplitude and
    /// the index of the first moving object. (`migrate` reads them from an older scene's JSON,
    /// before it is parsed.)
    pub(super) fn default_from(size: f32, amplitude: f32, first_moving: Option<usize>) -> Self {
        match first_moving {
            Some(i) => Camera::Follow { object: i as u32 },
            None => Camera::overview_of(size, amplitude),
        }
    }

    /// An orbit camera that frames the whole terrain (its square, from the ground up to its
    /// amplitude), aimed a little right of its centre, where the cloud demo starts and where the
    /// app's panel leaves the least room.
    pub fn overview(terrain: &TerrainSpec) -> Self {
        Self::overview_of(terrain.size, terrain.amplitude)
    }

    fn overview_of(size: f32, amplitude: f32) -> Self {
        let (half, height) = (size * 0.5, amplitude);
        let radius = Vec3::new(half, height * 0.5, half).length();
        let target = Vec3::new(radius * 0.12, height * 0.5, 0.0);
        let position = target + OVERVIEW_FROM.normalize() * radius * OVERVIEW_DISTANCE;
        Camera::Orbit { position, target }
    }
}
