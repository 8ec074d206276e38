//! Every number of a scene checked against the limits, each refusal naming the field at fault
//! by its path (`objects[2].tree.max_depth`), so that what reaches the core can be built. The
//! path comes from one place: a `Checker` knows where it is, and each nested check is handed
//! one a step further in.

use super::limits::{
    MAX_ACCELERATION, MAX_EMITTERS, MAX_EXTENT, MAX_FIELDS, MAX_NAME, MAX_OBJECTS, MAX_PARTICLES,
    MAX_RESOLUTION, MAX_SUBSTEPS, MAX_URL,
};
use super::{
    Camera, Emitter, EmitterShape, MeshSource, ObjectSpec, Scene, SceneError, StepSettings,
    TerrainSpec,
};
use crate::field::UniformField;
use crate::json::Path;
use crate::tree::TreeParams;
use glam::Vec3;

impl Scene {
    /// Checks every number against the limits, so that what reaches the core can be built.
    pub fn validate(&self) -> Result<(), SceneError> {
        let scene = Checker::default();
        terrain(&scene.key("terrain"), &self.terrain)?;
        fields(&scene.key("fields"), &self.fields)?;
        emitters(&scene.key("emitters"), &self.emitters)?;
        scene.key("tree").tree_params(&self.tree)?;
        objects(&scene.key("objects"), &self.objects)?;
        camera(&scene.key("camera"), &self.camera, self.objects.len())?;
        step(&scene.key("step"), &self.step)
    }
}

/// A model's address as a scene may name it (`check_model_url` for one typed in before it is
/// in a scene): an `http:` or `https:` URL, or one relative to the
/// page that opens the scene, with no user name or password in it (a link must not carry
/// credentials, nor send the reader's browser to log in somewhere). Read as a browser reads a
/// URL: a backslash counts as a slash, and letters of the scheme in either case.
pub fn check_model_url(url: &str) -> Result<(), SceneError> {
    Checker::default().key("url").url(url)
}

fn terrain(at: &Checker, t: &TerrainSpec) -> Result<(), SceneError> {
    at.key("size").positive(t.size, MAX_EXTENT)?;
    at.key("amplitude").within(t.amplitude, 0.0, MAX_EXTENT)?;
    at.key("resolution")
        .count_within(t.resolution, 2, MAX_RESOLUTION)
}

fn fields(at: &Checker, fields: &[UniformField]) -> Result<(), SceneError> {
    at.at_most(fields.len(), MAX_FIELDS, "fields")?;
    for (i, f) in fields.iter().enumerate() {
        let field = at.index(i);
        field
            .key("acceleration")
            .vector(f.acceleration, MAX_ACCELERATION)?;
        if let Some(r) = f.region {
            let region = field.key("region");
            region.key("min").vector(r.min, MAX_EXTENT)?;
            region.key("max").vector(r.max, MAX_EXTENT)?;
            if (0..3).any(|a| r.min[a] > r.max[a]) {
                return Err(region.refuse("min must not exceed max on any axis"));
            }
        }
    }
    Ok(())
}

fn emitters(at: &Checker, emitters: &[Emitter]) -> Result<(), SceneError> {
    at.at_most(emitters.len(), MAX_EMITTERS, "emitters")?;
    let total: u64 = emitters.iter().map(|e| e.count as u64).sum();
    if total > MAX_PARTICLES as u64 {
        // One emitter's count is the field to change; of several, no one is.
        let whose = if emitters.len() == 1 {
            at.index(0).key("count")
        } else {
            at.clone()
        };
        return Err(whose.refuse(format!(
            "at most {MAX_PARTICLES} particles in all, not {total}"
        )));
    }
    for (i, e) in emitters.iter().enumerate() {
        let shape = at.index(i).key("shape");
        match e.shape {
            EmitterShape::Ball { center, radius } => {
                shape.key("center").vector(center, MAX_EXTENT)?;
                shape.key("radius").within(radius, 0.0, MAX_EXTENT)?;
            }
            EmitterShape::Blanket { thickness } => {
                shape.key("thickness").within(thickness, 0.0, MAX_EXTENT)?;
            }
        }
    }
    Ok(())
}

fn objects(at: &Checker, objects: &[ObjectSpec]) -> Result<(), SceneError> {
    at.at_most(objects.len(), MAX_OBJECTS, "objects")?;
    for (i, o) in objects.iter().enumerate() {
        object(&at.index(i), o)?;
    }
    Ok(())
}

fn object(at: &Checker, o: &ObjectSpec) -> Result<(), SceneError> {
    at.key("name").name(&o.name, MAX_NAME)?;
    if let MeshSource::Imported { name, url } = &o.mesh {
        let mesh = at.key("mesh");
        mesh.key("name").name(name, MAX_NAME)?;
        if let Some(url) = url {
            mesh.key("url").url(url)?;
        }
    }
    at.key("position").vector(o.position, MAX_EXTENT)?;
    at.key("velocity").vector(o.velocity, MAX_ACCELERATION)?;
    at.key("thrust")
        .within(o.thrust, -MAX_ACCELERATION, MAX_ACCELERATION)?;
    let q = o.rotation;
    if !(q.is_finite() && q.length() > 1e-3 && q.length() < 1e3) {
        return Err(at
            .key("rotation")
            .refuse("must be a quaternion [x, y, z, w] of nonzero length"));
    }
    at.key("scale").positive(o.scale, MAX_EXTENT)?;
    at.key("tree").tree_params(&o.tree)?;
    if let Some(edge) = o.tessellate {
        at.key("tessellate").positive(edge, MAX_EXTENT)?;
    }
    Ok(())
}

/// A camera follows one of the scene's `objects` (from behind or above), or looks from
/// somewhere at something else.
fn camera(at: &Checker, camera: &Camera, objects: usize) -> Result<(), SceneError> {
    match *camera {
        Camera::Follow { object } | Camera::Overhead { object } => {
            if object as usize >= objects {
                let has = match objects {
                    0 => "no objects".to_string(),
                    1 => "one object, 0".to_string(),
                    n => format!("{n} objects, 0 to {}", n - 1),
                };
                return Err(at.key("object").refuse(format!(
                    "there is no object {object} to follow: the scene has {has}"
                )));
            }
        }
        Camera::Orbit { position, target } | Camera::Fixed { position, target } => {
            let from = at.key("position");
            from.vector(position, MAX_EXTENT)?;
            at.key("target").vector(target, MAX_EXTENT)?;
            if position.distance(target) < 1e-3 {
                return Err(at.key("target").refuse(format!(
                    "must be away from {}, which looks at it",
                    from.path
                )));
            }
        }
    }
    Ok(())
}

fn step(at: &Checker, s: &StepSettings) -> Result<(), SceneError> {
    at.key("dt").within(s.dt, 1e-5, 0.1)?;
    at.key("substeps")
        .count_within(s.substeps, 1, MAX_SUBSTEPS)?;
    at.key("drag").within(s.drag, 0.0, 100.0)
}

/// Where a check is in the scene. Each nested check gets its own, one step further in
/// (`key`, `index`), and every refusal takes its path from here (`refuse`).
#[derive(Clone, Debug, Default)]
struct Checker {
    path: Path,
}

impl Checker {
    fn key(&self, key: &str) -> Self {
        let mut path = self.path.clone();
        path.push_key(key);
        Self { path }
    }

    fn index(&self, index: usize) -> Self {
        let mut path = self.path.clone();
        path.push_index(index);
        Self { path }
    }

    fn refuse(&self, message: impl Into<String>) -> SceneError {
        SceneError::field(self.path.to_string(), message)
    }

    /// A list of no more than `limit` `what`.
    fn at_most(&self, len: usize, limit: usize, what: &str) -> Result<(), SceneError> {
        if len > limit {
            return Err(self.refuse(format!("at most {limit} {what}, not {len}")));
        }
        Ok(())
    }

    fn count_within(&self, v: u32, lo: u32, hi: u32) -> Result<(), SceneError> {
        if !(lo..=hi).contains(&v) {
            return Err(self.refuse(format!("must be from {lo} to {hi}, not {v}")));
        }
        Ok(())
    }

    fn within(&self, v: f32, lo: f32, hi: f32) -> Result<(), SceneError> {
        if v.is_finite() && (lo..=hi).contains(&v) {
            Ok(())
        } else {
            let v = crate::json::given(v);
            Err(self.refuse(format!("must be a number from {lo} to {hi}, not {v}")))
        }
    }

    fn positive(&self, v: f32, hi: f32) -> Result<(), SceneError> {
        if v.is_finite() && v > 0.0 && v <= hi {
            Ok(())
        } else {
            let v = crate::json::given(v);
            Err(self.refuse(format!(
                "must be a number above 0 and at most {hi}, not {v}"
            )))
        }
    }

    fn vector(&self, v: Vec3, limit: f32) -> Result<(), SceneError> {
        if v.is_finite() && v.abs().max_element() <= limit {
            Ok(())
        } else {
            Err(self.refuse(format!(
                "each component must be a number within ±{limit}, not {v}"
            )))
        }
    }

    /// The tree's own check, its field named under this path (`objects[2].tree.max_depth`).
    fn tree_params(&self, params: &TreeParams) -> Result<(), SceneError> {
        params.validate().map_err(|e| {
            self.key(e.field().unwrap_or_default())
                .refuse(e.to_string())
        })
    }

    /// A name or URL: not empty, not too long, no control characters.
    fn name(&self, text: &str, limit: usize) -> Result<(), SceneError> {
        if text.is_empty() || text.chars().count() > limit || text.chars().any(char::is_control) {
            return Err(self.refuse(format!(
                "must be 1 to {limit} characters with no control characters"
            )));
        }
        Ok(())
    }

    /// A model's address (`check_model_url`).
    fn url(&self, url: &str) -> Result<(), SceneError> {
        self.name(url, MAX_URL)?;
        if url.trim() != url {
            return Err(self.refuse("must not start or end with spaces"));
        }
        let url = url.replace('\\', "/");
        let rest = match scheme(&url) {
            Some(scheme) if scheme != "http" && scheme != "https" => {
                return Err(self.refuse(format!(
                    "must be an http(s) address or one relative to the page, not a `{scheme}:` one"
                )));
            }
            Some(scheme) => &url[scheme.len() + 1..],
            None => url.as_str(),
        };
        if let Some(authority) = rest.strip_prefix("//") {
            let host = authority.split(['/', '?', '#']).next().unwrap_or_default();
            if host.contains('@') {
                return Err(self.refuse("must not hold a user name or password (`user:password@`)"));
            }
        }
        Ok(())
    }
}

/// A URL's scheme, in lower case, if it has one (a letter, then letters, digits, `+`, `-` or
/// `.`, up to a colon); a URL without is relative.
fn scheme(url: &str) -> Option<String> {
    let end = url.find(|c: char| !(c.is_ascii_alphanumeric() || "+-.".contains(c)))?;
    let has = end > 0 && url[end..].starts_with(':') && url.as_bytes()[0].is_ascii_alphabetic();
    has.then(|| url[..end].to_ascii_lowercase())
}
