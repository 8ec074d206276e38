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

/// A version 3 scene's JSON (before scenes carried a camera) made from a scene of today.
fn version_3(scene: &Scene) -> String {
    let mut value = serde_json::to_value(scene).unwrap();
    value.as_object_mut().unwrap().remove("camera");
    value["version"] = 3.into();
    value.to_string()
}

/// Where a world point lands in a 45-degree perspective view of aspect 1.6 (an embed of 640 x
/// 400) from `eye` towards `target`, y up: `[-1, 1]` on both axes is in the picture.
fn in_view(eye: Vec3, target: Vec3, point: Vec3) -> (f32, f32) {
    let forward = (target - eye).normalize();
    let right = forward.cross(Vec3::Y).normalize();
    let up = right.cross(forward);
    let d = point - eye;
    let depth = d.dot(forward);
    let half = 22.5f32.to_radians().tan();
    (
        d.dot(right) / (depth * half * 1.6),
        d.dot(up) / (depth * half),
    )
}

#[test]
fn an_older_scene_gets_the_camera_the_app_gave_it() {
    use octofield::scene::Camera;
    // A flight is seen from behind its first moving object.
    let canyon = Scene::from_json(&version_3(&Scene::canyon(1))).unwrap();
    assert_eq!(canyon.camera, Camera::Follow { object: 0 });
    let mut parked = Scene::canyon(1);
    parked
        .objects
        .insert(0, Scene::canyon(1).objects[0].clone());
    parked.objects[0].moving = false;
    let parked = Scene::from_json(&version_3(&parked)).unwrap();
    assert_eq!(parked.camera, Camera::Follow { object: 1 });

    // The cloud: from above, on the +z side (so the wind towards -x blows right to left), the
    // whole terrain in the picture and filling a fair part of it.
    let cloud = Scene::from_json(&version_3(&Scene::default())).unwrap();
    let Camera::Orbit { position, target } = cloud.camera else {
        panic!("an orbit camera, not {:?}", cloud.camera);
    };
    assert!(
        position.y > target.y + 10.0 && position.z > target.z + 10.0,
        "{position} {target}"
    );
    let (half, top) = (cloud.terrain.size / 2.0, cloud.terrain.amplitude);
    let mut widest = 0.0f32;
    for corner in [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)] {
        for y in [0.0, top] {
            let (x, v) = in_view(
                position,
                target,
                Vec3::new(corner.0 * half, y, corner.1 * half),
            );
            assert!(
                x.abs() <= 1.0 && v.abs() <= 1.0,
                "corner {corner:?} at y {y} is out of the picture: {x}, {v}"
            );
            widest = widest.max(x.abs()).max(v.abs());
        }
    }
    assert!(
        widest > 0.5,
        "the terrain is a speck: it reaches {widest} of the picture"
    );
    assert_eq!(cloud, Scene::default());
}

#[test]
fn a_camera_that_cannot_be_is_named() {
    let follow = |object: u32| with(&["camera"], json!({ "kind": "follow", "object": object }));
    // The cloud has no objects to follow.
    let error = Scene::from_json(&follow(0)).unwrap_err().to_string();
    assert!(
        error.contains("camera.object") && error.contains("the scene has no objects"),
        "{error}"
    );
    let mut canyon = serde_json::to_value(Scene::canyon(1)).unwrap();
    canyon["camera"] = json!({ "kind": "follow", "object": 1 });
    let error = Scene::from_json(&canyon.to_string())
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("camera.object")
            && error.contains("no object 1 to follow: the scene has one object, 0"),
        "{error}"
    );

    let orbit = |position: Value, target: Value| {
        with(
            &["camera"],
            json!({ "kind": "orbit", "position": position, "target": target }),
        )
    };
    // Inside a tagged enum serde knows the field only as far as the enum.
    let error = Scene::from_json(&orbit(json!([0, null, 0]), json!([0, 0, 0])))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("`camera`") && error.contains("null"),
        "{error}"
    );
    assert_eq!(
        field_error(&orbit(json!([0, 1e9, 0]), json!([0, 0, 0]))),
        "camera.position"
    );
    assert_eq!(
        field_error(&orbit(json!([1, 2, 3]), json!([1, 2, 3]))),
        "camera.target"
    );
    assert_eq!(
        field_error(&with(&["camera"], json!({ "kind": "dolly" }))),
        "camera.kind"
    );
    // A fixed view that can be is taken as it is.
    let fixed = with(
        &["camera"],
        json!({ "kind": "fixed", "position": [0, 50, 80], "target": [0, 0, 0] }),
    );
    assert_eq!(
        Scene::from_json(&fixed).unwrap().camera,
        octofield::scene::Camera::Fixed {
            position: Vec3::new(0.0, 50.0, 80.0),
            target: Vec3::ZERO
        }
    );
}

/// The whole message of a refused scene, as the page shows it.
fn refusal(text: &str) -> String {
    Scene::from_json(text).unwrap_err().to_string()
}

/// Runs natively without the `schema` feature (which turns `deny_unknown_fields` off on the
/// tagged enums for ts-rs): the build that ships refuses it, and so must the tests.
#[test]
fn an_unknown_field_in_an_emitter_shape_is_refused() {
    let shape = json!({ "kind": "ball", "center": [38, 8, 0], "radius": 7, "bogus": 1 });
    let error = refusal(&with(&["emitters", "0", "shape"], shape));
    assert!(
        error.contains("emitters[0].shape") && error.contains("unknown field `bogus`"),
        "{error}"
    );
    let mesh = json!({ "kind": "builtin", "model": "box", "extra": true });
    let mut canyon = serde_json::to_value(Scene::canyon(1)).unwrap();
    canyon["objects"][0]["mesh"] = mesh;
    let error = refusal(&canyon.to_string());
    assert!(
        error.contains("objects[0].mesh") && error.contains("unknown field `extra`"),
        "{error}"
    );
}

/// serde reads a struct from an array by position: `[8, 6, ...]` would become N = 8 and depth
/// 6 whatever the author meant by the order.
#[test]
fn a_struct_given_as_an_array_is_refused() {
    let tree = json!([8, 6, 6.0, 2.0, 10.0]);
    let error = refusal(&with(&["tree"], tree));
    assert_eq!(
        error,
        "scene field `tree`: must be an object {...} of named fields, not a list [...]"
    );
    let terrain = json!(["valley_ridge", 1, 100.0, 65, 14.0]);
    assert_eq!(field_error(&with(&["terrain"], terrain)), "terrain");
    let step = json!([0.016, 2, 1.0, true]);
    assert_eq!(field_error(&with(&["step"], step)), "step");
    // Vectors are lists, as they always were.
    assert!(Scene::from_json(&with(&["fields", "0", "acceleration"], json!([0, -9.8, 0]))).is_ok());
    // A list of the wrong length is named too.
    let error = refusal(&with(
        &["fields", "0", "acceleration"],
        json!([0, -9.8, 0, 1]),
    ));
    assert!(error.contains("fields[0].acceleration"), "{error}");
}

/// A key given twice is refused by the core before any parser resolves it (JSON.parse and
/// serde_json's Value both keep the last one silently).
#[test]
fn a_key_given_twice_is_refused_by_name() {
    let text = Scene::default().to_json();
    let twice = text.replacen("\"max_depth\":8", "\"max_depth\":8,\"max_depth\":20", 1);
    assert_ne!(twice, text);
    assert_eq!(
        refusal(&twice),
        "scene field `tree.max_depth`: is given twice: each field of a scene may appear only once"
    );
    let twice = text.replacen("{\"version\":5", "{\"version\":5,\"version\":5", 1);
    assert_eq!(field_error(&twice), "version");
}

#[test]
fn a_scene_that_is_not_an_object_says_what_it_is() {
    for (text, said) in [
        ("null", "null"),
        ("[]", "a list [...]"),
        ("[1, 2, 3]", "a list [...]"),
        ("42", "a number"),
        ("\"scene\"", "text"),
        ("true", "true or false"),
    ] {
        assert_eq!(
            refusal(text),
            format!("a scene is a JSON object {{...}}, not {said}"),
            "{text}"
        );
    }
    assert_eq!(
        refusal(&with(&["version"], json!("5"))),
        "the scene has no valid `version` number"
    );
}

/// No Rust type names (`u32`, `f32`, `struct TerrainSpec`, `Vec3`) in what the user reads.
#[test]
fn messages_are_in_words_not_type_names() {
    let cases = [
        (
            with(&["tree", "max_per_leaf"], json!("eight")),
            "must be a whole number, 0 or more, not the text \"eight\"",
        ),
        (
            with(&["emitters", "0", "count"], json!(-5)),
            "must be a whole number, 0 or more, not -5",
        ),
        (
            with(&["tree", "strength"], json!(null)),
            "must be a number, not null",
        ),
        (
            with(&["step", "guard"], json!(1)),
            "must be true or false, not 1",
        ),
        // Past f32's range, which reads as an infinity: said as a number, not "inf".
        (
            with(&["tree", "strength"], json!(1e308)),
            "not 3.4e38 or more",
        ),
        (
            with(&["terrain"], json!(7)),
            "must be an object {...} of named fields, not a number",
        ),
        (
            with(&["fields", "0", "acceleration"], json!({ "x": 0 })),
            "must be a list of 3 numbers, not an object {...}",
        ),
        (
            with(&["objects"], json!({})),
            "must be a list [...], not an object {...}",
        ),
    ];
    for (text, said) in cases {
        let error = refusal(&text);
        assert!(error.ends_with(said), "{error}");
        for leak in ["u32", "f32", "struct", "Vec3", "Vec<", "expected"] {
            assert!(!error.contains(leak), "{error}");
        }
    }
    let mut v4 = serde_json::to_value(Scene::default()).unwrap();
    v4.as_object_mut().unwrap().remove("terrain");
    assert_eq!(
        refusal(&v4.to_string()),
        "the scene: missing field `terrain`"
    );
}

/// A version 1 scene had no objects: one that holds some anyway loses them in bringing it up
/// to date, and says so.
#[test]
fn a_migration_that_drops_data_says_what() {
    let mut v1 = serde_json::to_value(Scene::canyon(1)).unwrap();
    let scene = v1.as_object_mut().unwrap();
    scene.remove("camera");
    scene.insert("version".into(), json!(1));
    scene.insert(
        "emitter".into(),
        json!({ "count": 10, "seed": 1, "shape": { "kind": "blanket", "thickness": 1 } }),
    );
    scene.remove("emitters");
    let parsed = Scene::parse(&v1.to_string()).unwrap();
    assert!(parsed.scene.objects.is_empty());
    assert_eq!(
        parsed.dropped,
        vec!["`objects`, which a version 1 scene does not have".to_string()]
    );
    // A version 3 scene that turned a guard off it could not have had.
    let mut v3 = serde_json::to_value(Scene::default()).unwrap();
    v3["version"] = json!(3);
    v3["step"]["guard"] = json!(false);
    v3.as_object_mut().unwrap().remove("camera");
    let parsed = Scene::parse(&v3.to_string()).unwrap();
    assert!(parsed.scene.step.guard);
    assert_eq!(
        parsed.dropped,
        vec!["`step.guard`, which a version 3 scene does not have".to_string()]
    );
    // Nothing dropped from a scene of today, or from an older one that has only its own fields.
    assert!(
        Scene::parse(&Scene::default().to_json())
            .unwrap()
            .dropped
            .is_empty()
    );
    assert!(
        Scene::parse(&version_3(&Scene::canyon(1)))
            .unwrap()
            .dropped
            .is_empty()
    );
}

#[test]
fn a_model_address_must_be_http_without_credentials() {
    let with_url = |url: &str| {
        let mut scene = serde_json::to_value(Scene::canyon(1)).unwrap();
        scene["objects"][0]["mesh"] = json!({ "kind": "imported", "name": "m.glb", "url": url });
        scene.to_string()
    };
    for good in [
        "models/box.glb",
        "/models/box.glb",
        "https://example.org/box.glb",
        "HTTP://example.org:8080/a/b.glb?x=1#y",
        "//example.org/box.glb",
        "box.glb?v=user@example",
    ] {
        assert!(Scene::from_json(&with_url(good)).is_ok(), "{good}");
    }
    for bad in [
        "javascript:alert(1)",
        "JavaScript:alert(1)",
        "data:model/gltf-binary;base64,Z2xURg==",
        "file:///etc/passwd",
        "blob:https://example.org/1234",
        "https://user:secret@example.org/box.glb",
        "//user@example.org/box.glb",
        "https:\\\\user:pw@example.org/box.glb",
        " https://example.org/box.glb",
    ] {
        assert_eq!(field_error(&with_url(bad)), "objects[0].mesh.url", "{bad}");
    }
    let error = refusal(&with_url("javascript:alert(1)"));
    assert!(error.ends_with("not a `javascript:` one"), "{error}");
    let error = refusal(&with_url("https://user:secret@example.org/box.glb"));
    assert!(error.contains("user name or password"), "{error}");
}
