//! Scenes round-trip through JSON, and every way to get one wrong is named.

use glam::Vec3;
use octofield::scene::{EmitterShape, SCENE_VERSION};
use octofield::{Scene, SceneError, World, WorldError};
use serde_json::{Value, json};

fn with(path: &[&str], value: Value) -> String {
    let mut scene = serde_json::to_value(Scene::default()).unwrap();
    let mut at = &mut scene;
    for key in &path[..path.len() - 1] {
        at = match key.parse::<usize>() {
            Ok(i) => &mut at[i],
            Err(_) => &mut at[*key],
        };
    }
    at[path[path.len() - 1]] = value;
    scene.to_string()
}

fn field_error(text: &str) -> String {
    match Scene::from_json(text) {
        Err(SceneError::Field { path, .. }) => path,
        other => panic!("expected a field error, got {other:?}"),
    }
}

#[test]
fn a_scene_round_trips_through_json() {
    let scene = Scene::default();
    assert_eq!(Scene::from_json(&scene.to_json()).unwrap(), scene);
}

#[test]
fn parse_errors_name_the_wrong_field() {
    assert_eq!(
        field_error(&with(&["tree", "max_per_leaf"], json!("eight"))),
        "tree.max_per_leaf"
    );
    // JSON has no NaN: JavaScript writes it as null.
    assert_eq!(
        field_error(&with(&["fields", "1", "acceleration"], json!([null, 0, 0]))),
        "fields[1].acceleration[0]"
    );
    assert_eq!(
        field_error(&with(&["emitters", "0", "count"], json!(-5))),
        "emitters[0].count"
    );
    assert_eq!(
        field_error(&with(&["terrain", "preset"], json!("moon"))),
        "terrain.preset"
    );
    assert_eq!(
        field_error(&with(&["step", "bogus"], json!(1))),
        "step.bogus"
    );
}

#[test]
fn absurd_values_name_the_wrong_field() {
    assert_eq!(
        field_error(&with(&["tree", "max_per_leaf"], json!(0))),
        "tree.max_per_leaf"
    );
    assert_eq!(
        field_error(&with(&["tree", "max_depth"], json!(40))),
        "tree.max_depth"
    );
    assert_eq!(
        field_error(&with(&["tree", "dead_space"], json!(-1))),
        "tree.dead_space"
    );
    assert_eq!(
        field_error(&with(&["emitters", "0", "count"], json!(1_000_000))),
        "emitters[0].count"
    );
    assert_eq!(
        field_error(&with(&["terrain", "resolution"], json!(1))),
        "terrain.resolution"
    );
    assert_eq!(field_error(&with(&["step", "dt"], json!(0))), "step.dt");
    assert_eq!(
        field_error(&with(&["fields", "0", "acceleration"], json!([0, 1e30, 0]))),
        "fields[0].acceleration"
    );
    let region = json!({"min": [1, 0, 0], "max": [0, 1, 1]});
    assert_eq!(
        field_error(&with(&["fields", "0", "region"], region)),
        "fields[0].region"
    );
}

#[test]
fn versions_and_syntax() {
    assert!(matches!(
        Scene::from_json("{\"version\": 1,"),
        Err(SceneError::Syntax(_))
    ));
    assert_eq!(Scene::from_json("{}"), Err(SceneError::NoVersion));
    let future = with(&["version"], json!(SCENE_VERSION + 1));
    assert_eq!(
        Scene::from_json(&future),
        Err(SceneError::FutureVersion {
            found: SCENE_VERSION as u64 + 1
        })
    );
    let nested = "[".repeat(10_000);
    assert!(matches!(
        Scene::from_json(&nested),
        Err(SceneError::Syntax(_))
    ));
}

#[test]
fn a_buried_emitter_is_refused() {
    let mut scene = Scene::default();
    scene.emitters[0].shape = EmitterShape::Ball {
        center: Vec3::new(0.0, -40.0, 0.0),
        radius: 1.0,
    };
    assert!(matches!(
        World::from_scene(&scene),
        Err(WorldError::EmitterBuried(0))
    ));
}
