//! The TypeScript types of the scene and the stats are generated from these Rust definitions
//! (ts-rs), never written twice. This test fails when `web/src/engine/schema.ts` is stale;
//! `UPDATE_SCHEMA=1 cargo test --features schema --test schema` rewrites it.
#![cfg(feature = "schema")]

use octofield::field::{FieldKind, Region, UniformField};
use octofield::scene::{
    Camera, Emitter, EmitterShape, MeshSource, Model, ObjectSpec, Scene, StepSettings,
    TerrainPreset, TerrainSpec,
};
use octofield::tree::TreeParams;
use octofield::world::{
    BodyInspection, CellView, Clearance, FieldHere, HitHere, Inspection, Placement, Rebuilt, Stats,
    TreeHere, TreeMemory,
};
use ts_rs::{Config, TS};

fn declarations() -> String {
    // Integers that JavaScript holds as plain numbers (steps and byte counts stay below 2^53).
    let cfg = Config::new().with_large_int("number");
    let decls = [
        Scene::decl(&cfg),
        TerrainSpec::decl(&cfg),
        TerrainPreset::decl(&cfg),
        UniformField::decl(&cfg),
        FieldKind::decl(&cfg),
        Region::decl(&cfg),
        Emitter::decl(&cfg),
        EmitterShape::decl(&cfg),
        StepSettings::decl(&cfg),
        ObjectSpec::decl(&cfg),
        MeshSource::decl(&cfg),
        Model::decl(&cfg),
        Camera::decl(&cfg),
        TreeParams::decl(&cfg),
        Stats::decl(&cfg),
        Clearance::decl(&cfg),
        Rebuilt::decl(&cfg),
        Inspection::decl(&cfg),
        TreeHere::decl(&cfg),
        CellView::decl(&cfg),
        Placement::decl(&cfg),
        FieldHere::decl(&cfg),
        BodyInspection::decl(&cfg),
        HitHere::decl(&cfg),
        TreeMemory::decl(&cfg),
    ];
    let mut out = String::from(
        "// Generated from the Rust definitions in crate/ by crate/tests/schema.rs. Do not edit:\n\
         // change the Rust types, then run `UPDATE_SCHEMA=1 cargo test --features schema --test schema`.\n\n",
    );
    for d in decls {
        out.push_str("export ");
        out.push_str(&d);
        out.push_str("\n\n");
    }
    out.truncate(out.trim_end().len());
    out.push('\n');
    out
}

#[test]
fn the_typescript_schema_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../web/src/engine/schema.ts");
    let generated = declarations();
    if std::env::var_os("UPDATE_SCHEMA").is_some() {
        std::fs::write(path, &generated).unwrap();
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == generated,
        "web/src/engine/schema.ts is stale: run `UPDATE_SCHEMA=1 cargo test --features schema --test schema`"
    );
}
