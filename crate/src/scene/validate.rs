//! Every number of a scene checked against the limits, each refusal naming the field at fault
//! by its path (`objects[2].tree.max_depth`), so that what reaches the core can be built.

use super::{Camera, EmitterShape, MeshSource, Scene, SceneError, limits};
use crate::tree::TreeParams;
use glam::Vec3;

impl Scene {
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
