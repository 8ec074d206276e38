//! Older scenes brought up to this version, one version at a time, saying what that dropped.

use super::{Camera, SCENE_VERSION};

/// Brings an older scene's JSON up to this version, one version at a time, and says what that
/// dropped: a field that an older version did not have, given anyway, which the migration
/// replaces (a version 1 scene's `objects`, a version 3 scene's `step.guard`).
pub(super) fn migrate(value: &mut serde_json::Value, from: u64) -> Vec<String> {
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
