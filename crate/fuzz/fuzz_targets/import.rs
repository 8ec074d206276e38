//! Any bytes into the glTF importer: it must answer with a mesh or a typed error, never panic
//! (a panic kills the WASM module).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    if let Ok(import) = octofield::import::load(bytes) {
        // What came in is a valid mesh: its bounds are finite.
        assert!(import.mesh.bounds().min.is_finite());
    }
});
