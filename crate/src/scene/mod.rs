//! The scene: everything needed to reproduce a run, as versioned JSON. Runs are seeded and
//! deterministic, so the same scene gives the same particle positions after the same steps.

mod camera;
mod models;
mod objects;
mod terrain;

pub use camera::Camera;
pub use models::Model;
pub use objects::{MeshSource, ObjectSpec};
pub use terrain::{TerrainPreset, TerrainSpec};

use crate::field::{FieldKind, Region, UniformField};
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
    /// Triangles of one object after tessellation.
    pub const MAX_TRIANGLES: u64 = 4_000_000;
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
    fn field(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Field {
            path: path.into(),
            message: message.into(),
        }
    }
}

impl Default for Scene {
    /// The paper's first demo (section 4, Figure 4): a cloud blown by wind over a valley and a
    /// ridge, with gravity over the whole scene. The numbers are chosen for how the cloud moves:
    ///
    /// - N = 1: with N = 8, a cell 7 units on a side that catches only the tops of a few bumps
    ///   of the flat ground is a surface leaf, ten times as strong as the empty leaves around it
    ///   (section 3) throughout its 7 units, and throws the particles that drift into it 20
    ///   units up (the jet of earlier versions). With N = 1 every cell that holds more than one
    ///   triangle is split, so a surface leaf is about as small as the triangles it holds.
    /// - strength 1.8: the push of an empty leaf (strength x depth) beats gravity from depth 6
    ///   down, so the cloud floats within a depth-5 cell (7 units) of the ground, where the
    ///   paper's cloud "deforms to roughly follow the contour of the terrain". At strength 2 it
    ///   beat gravity from depth 5, in cells of 14 units: the cloud rode at whatever height the
    ///   14-unit grid put their tops, and a slope rising into the next cell lifted it 14 more.
    /// - drag 2 with a wind of 12 (a steady speed of 6 units a second over flat ground): the
    ///   cloud follows the field rather than overshooting it, so rising ground lifts it instead
    ///   of throwing it; it reaches the ridge after about 10 seconds (600 steps).
    fn default() -> Self {
        let terrain = TerrainSpec {
            preset: TerrainPreset::ValleyRidge,
            seed: 1,
            size: 100.0,
            resolution: 65,
            amplitude: 14.0,
        };
        Self {
            version: SCENE_VERSION,
            terrain,
            fields: vec![
                UniformField {
                    kind: FieldKind::Gravity,
                    acceleration: Vec3::new(0.0, -9.8, 0.0),
                    region: None,
                },
                UniformField {
                    kind: FieldKind::Wind,
                    acceleration: Vec3::new(-12.0, 0.0, 0.0),
                    region: None,
                },
            ],
            emitters: vec![Emitter {
                count: 10_000,
                seed: 7,
                shape: EmitterShape::Ball {
                    center: Vec3::new(40.0, 8.0, 0.0),
                    radius: 7.0,
                },
            }],
            tree: TreeParams {
                max_per_leaf: 1,
                strength: 1.8,
                ..TreeParams::default()
            },
            step: StepSettings {
                dt: 1.0 / 60.0,
                substeps: 2,
                drag: 2.0,
                guard: true,
            },
            objects: Vec::new(),
            camera: Camera::overview(&terrain),
        }
    }
}

impl Scene {
    /// The benchmark scene of the project's performance targets, the same natively and in the
    /// browser: the `Sines` terrain of 256 x 256 vertices over 100 x 100 units (130,050
    /// triangles), N = 8, max depth 10, dead space 6, and 100,000 particles spread uniformly
    /// within 6 units above the surface, in random order. Gravity is its only uniform field, so
    /// the particles settle over the terrain and every step costs about the same: a wind would
    /// blow them off it during a long benchmark.
    pub fn benchmark() -> Self {
        let default = Self::default();
        let terrain = TerrainSpec {
            preset: TerrainPreset::Sines,
            seed: 0,
            size: 100.0,
            resolution: 256,
            amplitude: 1.0,
        };
        Self {
            fields: default
                .fields
                .iter()
                .filter(|f| f.kind == FieldKind::Gravity)
                .copied()
                .collect(),
            terrain,
            camera: Camera::overview(&terrain),
            tree: TreeParams {
                max_per_leaf: 8,
                max_depth: 10,
                dead_space: 6.0,
                ..TreeParams::default()
            },
            emitters: vec![Emitter {
                count: 100_000,
                seed: 1,
                shape: EmitterShape::Blanket { thickness: 6.0 },
            }],
            // The step of the benchmark as first measured, whatever the demo's settings.
            step: StepSettings {
                dt: 1.0 / 60.0,
                substeps: 1,
                drag: 1.0,
                guard: true,
            },
            ..default
        }
    }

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
                _ => SceneError::Whole(message),
            }
        })?;
        scene.validate()?;
        Ok(Parsed { scene, dropped })
    }

    /// The paper's second demo (section 4, Figure 5): an airplane at the mouth of a winding
    /// canyon, with gravity over the whole scene and a driving force that pushes along the
    /// canyon: a chain of uniform boxes down its course, each pushing along the course where it
    /// is, so the airplane is steered by the walls' fields only where it strays.
    ///
    /// A box every 5 units, so that the push turns with the bends: with boxes 14 units long the
    /// push at a bend still pointed the old way and carried the airplane into the outer wall,
    /// whose surface leaves (ten times as strong) threw it out of the canyon. Drag 2 with a
    /// drive of 10 keeps the cruising speed of 5 units a second and damps what a wall gives.
    pub fn canyon(seed: u32) -> Self {
        let terrain = TerrainSpec {
            preset: TerrainPreset::Canyon,
            seed,
            size: 200.0,
            resolution: 129,
            amplitude: 40.0,
        };
        let start = terrain.size * -0.5 + 12.0;
        let airplane = ObjectSpec::airplane(
            "Airplane",
            terrain.above_canyon_floor(start, 6.0),
            terrain.along_canyon(start) * 6.0,
        );
        let mut scene = Self::flight(terrain, vec![airplane]);
        scene.fields.truncate(1);
        scene.fields.extend(canyon_drive(&terrain, 40, 10.0));
        scene.step.drag = 2.0;
        scene
    }

    /// Three airplanes in the canyon, one behind another, 22 units apart: farther than the
    /// follow camera sits behind the leader, and far enough that when they bunch up in a bend
    /// one's field never throws the next against a wall.
    pub fn squadron(seed: u32) -> Self {
        let mut scene = Self::canyon(seed);
        let terrain = scene.terrain;
        let last = terrain.size * -0.5 + 12.0;
        scene.objects = (0..3)
            .map(|i| {
                let x = last + 22.0 * (2 - i) as f32;
                ObjectSpec::airplane(
                    &format!("Airplane {}", i + 1),
                    terrain.above_canyon_floor(x, 6.0),
                    terrain.along_canyon(x) * 6.0,
                )
            })
            .collect();
        scene
    }

    /// Two airplanes on a head-on course, 3 units apart across it so that their wings (4.4 units
    /// across) overlap by 1.4, high over the
    /// terrain (out of its field) with no gravity: each flies on its own thrust, and only their
    /// fields keep them apart as they meet.
    pub fn head_on() -> Self {
        let terrain = TerrainSpec {
            preset: TerrainPreset::Rolling,
            seed: 3,
            size: 120.0,
            resolution: 65,
            amplitude: 2.0,
        };
        let flying = |name: &str, x: f32, z: f32, vx: f32| ObjectSpec {
            thrust: 9.0,
            ..ObjectSpec::airplane(name, Vec3::new(x, 80.0, z), Vec3::new(vx, 0.0, 0.0))
        };
        let objects = vec![
            flying("West", -40.0, 1.5, 6.0),
            flying("East", 40.0, -1.5, -6.0),
        ];
        let mut scene = Self::flight(terrain, objects);
        scene.fields.clear();
        scene
    }

    /// A flight scene: gravity, a driving force along +x, no cloud. The terrain's field is
    /// weaker than the cloud's, so that strength x depth balances gravity at depth 7, a few
    /// units over the ground, and the heavier hits of a whole airplane stay gentle.
    fn flight(terrain: TerrainSpec, objects: Vec<ObjectSpec>) -> Self {
        let default = Self::default();
        Self {
            tree: TreeParams {
                strength: 1.4,
                ..TreeParams::default()
            },
            terrain,
            fields: vec![
                default.fields[0],
                UniformField {
                    kind: FieldKind::Drive,
                    acceleration: Vec3::new(5.0, 0.0, 0.0),
                    region: None,
                },
            ],
            emitters: Vec::new(),
            step: StepSettings {
                drag: 1.5,
                ..default.step
            },
            camera: Camera::default_for(&terrain, &objects),
            objects,
            ..default
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a Scene always serialises")
    }

    /// Checks every number against the limits, so that what reaches the core can be built.
    pub fn validate(&self) -> Result<(), SceneError> {
        use limits::*;
        let t = &self.terrain;
        positive("terrain.size", t.size, MAX_EXTENT)?;
        within("terrain.amplitude", t.amplitude, 0.0, MAX_EXTENT)?;
        if !(2..=MAX_RESOLUTION).contains(&t.resolution) {
            return Err(SceneError::field(
                "terrain.resolution",
                format!("must be from 2 to {MAX_RESOLUTION}, not {}", t.resolution),
            ));
        }
        if self.fields.len() > MAX_FIELDS {
            return Err(SceneError::field(
                "fields",
                format!("at most {MAX_FIELDS} fields, not {}", self.fields.len()),
            ));
        }
        for (i, f) in self.fields.iter().enumerate() {
            vector(
                &format!("fields[{i}].acceleration"),
                f.acceleration,
                MAX_ACCELERATION,
            )?;
            if let Some(r) = f.region {
                vector(&format!("fields[{i}].region.min"), r.min, MAX_EXTENT)?;
                vector(&format!("fields[{i}].region.max"), r.max, MAX_EXTENT)?;
                if (0..3).any(|a| r.min[a] > r.max[a]) {
                    return Err(SceneError::field(
                        format!("fields[{i}].region"),
                        "min must not exceed max on any axis",
                    ));
                }
            }
        }
        if self.emitters.len() > MAX_EMITTERS {
            return Err(SceneError::field(
                "emitters",
                format!(
                    "at most {MAX_EMITTERS} emitters, not {}",
                    self.emitters.len()
                ),
            ));
        }
        let total: u64 = self.emitters.iter().map(|e| e.count as u64).sum();
        if total > MAX_PARTICLES as u64 {
            let path = if self.emitters.len() == 1 {
                "emitters[0].count"
            } else {
                "emitters"
            };
            return Err(SceneError::field(
                path,
                format!("at most {MAX_PARTICLES} particles in all, not {total}"),
            ));
        }
        for (i, e) in self.emitters.iter().enumerate() {
            let at = |field: &str| format!("emitters[{i}].shape.{field}");
            match e.shape {
                EmitterShape::Ball { center, radius } => {
                    vector(&at("center"), center, MAX_EXTENT)?;
                    within(&at("radius"), radius, 0.0, MAX_EXTENT)?;
                }
                EmitterShape::Blanket { thickness } => {
                    within(&at("thickness"), thickness, 0.0, MAX_EXTENT)?;
                }
            }
        }
        tree_params("tree", &self.tree)?;
        if self.objects.len() > MAX_OBJECTS {
            return Err(SceneError::field(
                "objects",
                format!("at most {MAX_OBJECTS} objects, not {}", self.objects.len()),
            ));
        }
        for (i, o) in self.objects.iter().enumerate() {
            let at = |field: &str| format!("objects[{i}].{field}");
            name(&at("name"), &o.name, MAX_NAME)?;
            if let MeshSource::Imported { name: mesh, url } = &o.mesh {
                name(&at("mesh.name"), mesh, MAX_NAME)?;
                if let Some(url) = url {
                    name(&at("mesh.url"), url, MAX_URL)?;
                    model_url(&at("mesh.url"), url)?;
                }
            }
            vector(&at("position"), o.position, MAX_EXTENT)?;
            vector(&at("velocity"), o.velocity, MAX_ACCELERATION)?;
            within(&at("thrust"), o.thrust, -MAX_ACCELERATION, MAX_ACCELERATION)?;
            let q = o.rotation;
            if !(q.is_finite() && q.length() > 1e-3 && q.length() < 1e3) {
                return Err(SceneError::field(
                    at("rotation"),
                    "must be a quaternion [x, y, z, w] of nonzero length",
                ));
            }
            positive(&at("scale"), o.scale, MAX_EXTENT)?;
            tree_params(&format!("objects[{i}].tree"), &o.tree)?;
            if let Some(edge) = o.tessellate {
                positive(&at("tessellate"), edge, MAX_EXTENT)?;
            }
        }
        self.validate_camera()?;
        let s = &self.step;
        within("step.dt", s.dt, 1e-5, 0.1)?;
        if !(1..=MAX_SUBSTEPS).contains(&s.substeps) {
            return Err(SceneError::field(
                "step.substeps",
                format!("must be from 1 to {MAX_SUBSTEPS}, not {}", s.substeps),
            ));
        }
        within("step.drag", s.drag, 0.0, 100.0)?;
        Ok(())
    }
}

impl Scene {
    /// A camera follows one of this scene's objects (from behind or above), or looks from
    /// somewhere at something else.
    fn validate_camera(&self) -> Result<(), SceneError> {
        match self.camera {
            Camera::Follow { object } | Camera::Overhead { object } => {
                let count = self.objects.len();
                if object as usize >= count {
                    let has = match count {
                        0 => "no objects".to_string(),
                        1 => "one object, 0".to_string(),
                        n => format!("{n} objects, 0 to {}", n - 1),
                    };
                    return Err(SceneError::field(
                        "camera.object",
                        format!("there is no object {object} to follow: the scene has {has}"),
                    ));
                }
            }
            Camera::Orbit { position, target } | Camera::Fixed { position, target } => {
                vector("camera.position", position, limits::MAX_EXTENT)?;
                vector("camera.target", target, limits::MAX_EXTENT)?;
                if position.distance(target) < 1e-3 {
                    return Err(SceneError::field(
                        "camera.target",
                        "must be away from camera.position, which looks at it",
                    ));
                }
            }
        }
        Ok(())
    }
}

/// `boxes` driving-force boxes along the canyon of `terrain`, each pushing with `strength`
/// along the canyon's course at its middle, covering the canyon's width and height. The last
/// reaches a quarter of the terrain past its end, so that airplanes through the canyon fly on
/// out of the scene instead of slowing down in the way of the ones behind.
fn canyon_drive(terrain: &TerrainSpec, boxes: usize, strength: f32) -> Vec<UniformField> {
    let half = terrain.size * 0.5;
    let length = terrain.size / boxes as f32;
    let center = |x: f32| terrain.canyon_center(x).unwrap_or(0.0);
    (0..boxes)
        .map(|i| {
            let x0 = -half + i as f32 * length;
            let x1 = if i + 1 == boxes {
                half + 0.25 * terrain.size
            } else {
                x0 + length
            };
            let zs = (0..=8).map(|k| center(x0 + (x1 - x0) * k as f32 / 8.0));
            let (z0, z1) = zs.fold((f32::MAX, f32::MIN), |(lo, hi), z| (lo.min(z), hi.max(z)));
            let course = terrain.along_canyon(0.5 * (x0 + x1.min(half)));
            UniformField {
                kind: FieldKind::Drive,
                acceleration: course * strength,
                region: Some(Region {
                    min: Vec3::new(x0, -20.0, z0 - 0.15 * terrain.size),
                    max: Vec3::new(x1, terrain.amplitude * 2.0, z1 + 0.15 * terrain.size),
                }),
            }
        })
        .collect()
}

/// Brings an older scene's JSON up to this version, one version at a time, and says what that
/// dropped: a field that an older version did not have, given anyway, which the migration
/// replaces (a version 1 scene's `objects`, a version 3 scene's `step.guard`).
fn migrate(value: &mut serde_json::Value, from: u64) -> Vec<String> {
    use serde_json::Value;
    let mut dropped = Vec::new();
    let mut put =
        |map: &mut serde_json::Map<String, Value>, key: &str, value: Value, path: &str| {
            if let Some(old) = map.insert(key.into(), value.clone())
                && old != value
            {
                dropped.push(format!(
                    "`{path}`, which a version {from} scene does not have"
                ));
            }
        };
    if from < 2
        && let Some(scene) = value.as_object_mut()
    {
        // Version 2 added objects; a version 1 scene had none.
        put(scene, "objects", Value::Array(Vec::new()), "objects");
    }
    if from < 3
        && let Some(scene) = value.as_object_mut()
        && let Some(emitter) = scene.remove("emitter")
    {
        // Version 3 has any number of emitters; a version 2 scene had one.
        put(scene, "emitters", Value::Array(vec![emitter]), "emitters");
    }
    if from < 4
        && let Some(step) = value.get_mut("step").and_then(|s| s.as_object_mut())
    {
        // Version 4 added the guard, on unless a scene turns it off.
        put(step, "guard", true.into(), "step.guard");
    }
    if from < 5
        && let Some(scene) = value.as_object_mut()
        && !scene.contains_key("camera")
        && let Some(camera) = default_camera(scene)
    {
        // Version 5 carries its camera; an older scene gets the one the app gave it.
        put(scene, "camera", camera, "camera");
    }
    if let Some(scene) = value.as_object_mut() {
        scene.insert("version".into(), SCENE_VERSION.into());
    }
    dropped
}

/// `Camera::default_for` an older scene's JSON, as far as it can be read: nothing when its
/// terrain or objects are not what a scene has, which the scene's own errors then say. (Read
/// field by field: parsing the terrain and objects here would build a second copy of their
/// parsers into the WASM module, 15 kB gzipped.)
fn default_camera(scene: &serde_json::Map<String, serde_json::Value>) -> Option<serde_json::Value> {
    let terrain = scene.get("terrain")?;
    let number = |key: &str| terrain.get(key)?.as_f64().map(|v| v as f32);
    let objects = scene.get("objects")?.as_array()?;
    let first_moving = objects
        .iter()
        .position(|o| o.get("moving").and_then(serde_json::Value::as_bool) == Some(true));
    let camera = Camera::default_from(number("size")?, number("amplitude")?, first_moving);
    serde_json::to_value(camera).ok()
}

fn tree_params(path: &str, params: &TreeParams) -> Result<(), SceneError> {
    params.validate().map_err(|e| {
        let field = format!("{path}.{}", e.field().unwrap_or_default());
        SceneError::field(field, e.to_string())
    })
}

/// A name or URL: not empty, not too long, no control characters.
fn name(path: &str, text: &str, limit: usize) -> Result<(), SceneError> {
    if text.is_empty() || text.chars().count() > limit || text.chars().any(char::is_control) {
        return Err(SceneError::field(
            path,
            format!("must be 1 to {limit} characters with no control characters"),
        ));
    }
    Ok(())
}

/// A model's address as a scene may name it (`check_model_url` for one typed in before it is
/// in a scene): an `http:` or `https:` URL, or one relative to the
/// page that opens the scene, with no user name or password in it (a link must not carry
/// credentials, nor send the reader's browser to log in somewhere). Read as a browser reads a
/// URL: a backslash counts as a slash, and letters of the scheme in either case.
pub fn check_model_url(url: &str) -> Result<(), SceneError> {
    name("url", url, limits::MAX_URL)?;
    model_url("url", url)
}

fn model_url(path: &str, url: &str) -> Result<(), SceneError> {
    let refuse = |why: &str| Err(SceneError::field(path, why.to_string()));
    if url.trim() != url {
        return refuse("must not start or end with spaces");
    }
    let url = url.replace('\\', "/");
    let scheme_end = url.find(|c: char| !(c.is_ascii_alphanumeric() || "+-.".contains(c)));
    let rest = match scheme_end {
        Some(end)
            if end > 0
                && url[end..].starts_with(':')
                && url.as_bytes()[0].is_ascii_alphabetic() =>
        {
            let scheme = url[..end].to_ascii_lowercase();
            if scheme != "http" && scheme != "https" {
                return refuse(&format!(
                    "must be an http(s) address or one relative to the page, not a `{scheme}:` one"
                ));
            }
            &url[end + 1..]
        }
        _ => url.as_str(),
    };
    if let Some(authority) = rest.strip_prefix("//") {
        let host = authority.split(['/', '?', '#']).next().unwrap_or_default();
        if host.contains('@') {
            return refuse("must not hold a user name or password (`user:password@`)");
        }
    }
    Ok(())
}

fn within(path: &str, v: f32, lo: f32, hi: f32) -> Result<(), SceneError> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(SceneError::field(
            path,
            format!("must be a number from {lo} to {hi}, not {v}"),
        ))
    }
}

fn positive(path: &str, v: f32, hi: f32) -> Result<(), SceneError> {
    if v.is_finite() && v > 0.0 && v <= hi {
        Ok(())
    } else {
        Err(SceneError::field(
            path,
            format!("must be a number above 0 and at most {hi}, not {v}"),
        ))
    }
}

fn vector(path: &str, v: Vec3, limit: f32) -> Result<(), SceneError> {
    if v.is_finite() && v.abs().max_element() <= limit {
        Ok(())
    } else {
        Err(SceneError::field(
            path,
            format!("each component must be a number within ±{limit}, not {v}"),
        ))
    }
}
