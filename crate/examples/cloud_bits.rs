//! The cloud demo's particle positions after `STEPS` steps (600 unless given), natively, as the
//! bits of each float (x, y, z of each particle in turn), one JSON array on stdout.
//! tests/threads.spec.ts compares them with the WebAssembly modules' positions, which must be the
//! same bits: the step is deterministic and the same code on both.
//!
//! `cargo run --manifest-path crate/Cargo.toml -p octofield --example cloud_bits -- STEPS`

use octofield::{Scene, World};

fn main() {
    let steps = match std::env::args().nth(1).map(|s| s.parse::<u32>()) {
        None => 600,
        Some(Ok(steps)) => steps,
        Some(Err(e)) => {
            eprintln!("cloud_bits: STEPS must be a whole number of steps: {e}");
            std::process::exit(2);
        }
    };
    let mut world = World::from_scene(&Scene::default()).expect("the default scene builds");
    for _ in 0..steps {
        world.step();
    }
    let bits: Vec<String> = world
        .particles()
        .positions()
        .iter()
        .flat_map(|p| p.to_array())
        .map(|x| x.to_bits().to_string())
        .collect();
    println!("[{}]", bits.join(","));
}
