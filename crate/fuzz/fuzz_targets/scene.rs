//! Any text as a scene: `Scene::from_json` accepts it or names what is wrong, and whatever it
//! accepts `World::from_scene` builds or refuses with a typed error; a built world steps and
//! measures. None of it may panic. Scenes that are valid but slow to build (the budgets allow
//! seconds of work) are skipped after parsing, so that the fuzzer spends its time on parsing
//! and validation rather than on legitimate builds.
#![no_main]

use libfuzzer_sys::fuzz_target;
use octofield::{Scene, World};

fuzz_target!(|bytes: &[u8]| {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    let Ok(scene) = Scene::from_json(text) else {
        return;
    };
    // The parsed scene writes and reads back as itself.
    assert_eq!(Scene::from_json(&scene.to_json()).as_ref(), Ok(&scene));
    let particles: u32 = scene.emitters.iter().map(|e| e.count).sum();
    let deep = std::iter::once(&scene.tree)
        .chain(scene.objects.iter().map(|o| &o.tree))
        .any(|t| t.max_depth > 9 || t.max_per_leaf < 2);
    let tessellated = scene.objects.iter().any(|o| o.tessellate.is_some_and(|e| e < 0.5 * o.scale));
    if scene.terrain.resolution > 129 || particles > 5_000 || scene.objects.len() > 8 || deep || tessellated {
        return;
    }
    if let Ok(mut world) = World::from_scene(&scene) {
        world.step();
        let stats = world.stats();
        assert_eq!(stats.particles as usize, world.particles().len());
    }
});
