//! The scene: everything needed to reproduce a run, as versioned JSON. Runs are seeded and
//! deterministic, so the same scene gives the same particle positions after the same steps.

mod camera;
mod migrate;
mod models;
mod objects;
mod presets;
mod terrain;
mod validate;

pub use camera::Camera;
pub use models::Model;
pub use objects::{MeshSource, ObjectSpec};
pub use terrain::{TerrainPreset, TerrainSpec};
pub use validate::check_model_url;

use migrate::migrate;

use crate::field::UniformField;
use crate::json;
use crate::tree::TreeParams;
use glam::Vec3;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The schema version this build writes. It reads this one and every older one (`migrate`).
pub const SCENE_VERSION: u32 = 5;

/// Bounds that keep a scene within what a browser tab can run.
pub mod limits {
    /// Particles, all emitters together.
    pub const MAX_PARTICLES: u32 = 200_000;
    pub const MAX_EMITTERS: usize = 16;
    pub const MAX_RESOLUTION: u32 = 1025;
    pub const MAX_FIELDS: usize = 64;
    pub const MAX_SUBSTEPS: u32 = 16;
    /// Lengths (terrain size, radii, positions) stay within this many units of the origin.
    pub const MAX_EXTENT: f32 = 100_000.0;
    /// Accelerations and strengths stay below this.
    pub const MAX_ACCELERATION: f32 = 10_000.0;
    pub const MAX_OBJECTS: usize = 64;
    pub const MAX_NAME: usize = 80;
    pub const MAX_URL: usize = 2048;
    /// Triangles of one object after tessellation: as many as an import may bring, so that
    /// any model that imports can be tessellated up to the same bound.
    pub use crate::import::limits::MAX_TRIANGLES;
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct Scene {
    pub version: u32,
    pub terrain: TerrainSpec,
    /// Uniform fields: gravity, wind, driving forces.
    pub fields: Vec<UniformField>,
    /// Clouds of particles.
    pub emitters: Vec<Emitter>,
    /// The terrain's octree field.
    pub tree: TreeParams,
    pub step: StepSettings,
    /// Objects with fields of their own: airplanes, obstacles, imported models.
    pub objects: Vec<ObjectSpec>,
    /// Where the scene is seen from. The engine ignores it; the page that shows the scene
    /// starts there.
    pub camera: Camera,
}

/// A scene as `Scene::parse` read it.
#[derive(Clone, Debug, PartialEq)]
pub struct Parsed {
    pub scene: Scene,
    /// What bringing an older scene up to date left out, one line each (a version 1 scene's
    /// `objects`, which that version did not have): empty for a scene of this version.
    pub dropped: Vec<String>,
}

/// Particles at rest, placed uniformly at random (from `seed`) in a shape, never underground.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct Emitter {
    pub count: u32,
    pub seed: u32,
    pub shape: EmitterShape,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
// ts-rs cannot read this attribute on an enum and warns; it changes nothing in the types.
#[cfg_attr(not(feature = "schema"), serde(deny_unknown_fields))]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub enum EmitterShape {
    /// A cloud: the part of a ball that is above the ground.
    Ball {
        #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
        center: Vec3,
        radius: f32,
    },
    /// A layer over the whole terrain, from the surface up to `thickness` above it.
    Blanket { thickness: f32 },
}

/// The fixed time step: each `World::step` advances `dt` seconds in `substeps` equal parts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct StepSettings {
    pub dt: f32,
    pub substeps: u32,
    /// Linear drag: an acceleration of `-drag * velocity`.
    pub drag: f32,
    /// Whether the exact guard stops what the field lets through (`world::guard`), so that no
    /// particle or object ever crosses a surface. Off shows the paper's field alone.
    pub guard: bool,
}

#[derive(Debug, Error, Clone, PartialEq)]
pub enum SceneError {
    #[error("the scene is not valid JSON: {0}")]
    Syntax(String),
    #[error("a scene is a JSON object {{...}}, not {found}")]
    NotAnObject { found: &'static str },
    #[error("scene field `{path}`: {message}")]
    Field { path: String, message: String },
    /// Wrong as a whole (a field missing at the top, say), not in one field.
    #[error("the scene: {0}")]
    Whole(String),
    #[error("the scene is version {found}, newer than this build reads ({SCENE_VERSION})")]
    FutureVersion { found: u64 },
    #[error("the scene has no valid `version` number")]
    NoVersion,
}

impl SceneError {
    /// A field's error: its path (the keys of the text as written) and message made safe to
    /// show (`json::shown`).
    fn field(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Field {
            path: json::shown(&path.into()),
            message: json::shown(&message.into()),
        }
    }
}

impl Scene {
    /// Parses and validates a scene. Errors name the field that is wrong, as a dotted path.
    pub fn from_json(text: &str) -> Result<Self, SceneError> {
        Self::parse(text).map(|parsed| parsed.scene)
    }

    /// As `from_json`, saying also what bringing an older scene up to date dropped. Every
    /// struct must be a JSON object (an array is not read by position), and no object may give
    /// a key twice (which JSON parsers resolve silently, each its own way).
    pub fn parse(text: &str) -> Result<Parsed, SceneError> {
        let mut value = json::parse_unique(text).map_err(|e| match e {
            json::ParseError::Syntax(e) => SceneError::Syntax(e.to_string()),
            json::ParseError::Duplicate(d) => SceneError::field(
                d.path,
                "is given twice: each field of a scene may appear only once",
            ),
        })?;
        if !value.is_object() {
            return Err(SceneError::NotAnObject {
                found: json::describe(&value),
            });
        }
        let version = match value.get("version").and_then(|v| v.as_u64()) {
            Some(found) if found > SCENE_VERSION as u64 => {
                return Err(SceneError::FutureVersion { found });
            }
            Some(found) if found >= 1 => found,
            _ => return Err(SceneError::NoVersion),
        };
        let dropped = migrate(&mut value, version);
        let scene: Scene = json::deserialize(value).map_err(|(path, e)| {
            let message = json::plain(&e.to_string());
            match path {
                Some(path) if !path.is_empty() => SceneError::field(path, message),
                _ => SceneError::Whole(json::shown(&message)),
            }
        })?;
        scene.validate()?;
        Ok(Parsed { scene, dropped })
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a Scene always serialises")
    }
}
