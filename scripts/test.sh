#!/usr/bin/env bash
# `npm test`: the same gates for a newcomer and for CI, cheapest first: Rust formatting, lints
# (native and wasm32) and tests, the generated TypeScript schema, TypeScript checks, then the
# production build in a real Chromium.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_wasm_toolchain
manifest=crate/Cargo.toml

log "cargo fmt --check"
cargo fmt --manifest-path $manifest -- --check
log "cargo clippy (native, with the schema feature, and wasm32)"
cargo clippy --manifest-path $manifest --all-targets --features schema --quiet -- -D warnings
cargo clippy --manifest-path $manifest --target wasm32-unknown-unknown --lib --quiet -- -D warnings
# One build for every test, the schema check (tests/schema.rs: the TypeScript types are
# generated from the Rust ones and current) among them.
log "cargo test"
cargo test --manifest-path $manifest --features schema --quiet

bash scripts/build-web.sh
log "tsc --noEmit"
npx tsc --noEmit -p .
ensure_chromium
log "playwright"
npx playwright test
