#!/usr/bin/env bash
# `npm test`: the same gates for a newcomer and for CI, cheapest first: the setup scripts on a
# machine without the tools, Rust formatting, lints (native and wasm32) and tests, the generated
# TypeScript schema, TypeScript checks, then the production build in a real Chromium.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
manifest=crate/Cargo.toml

step "the setup scripts on a machine without the tools (tests/setup/fresh-machine.sh)" \
  "a fresh machine would not get set up: run 'bash tests/setup/fresh-machine.sh' and read its failures"
bash tests/setup/fresh-machine.sh
ensure_node
ensure_wasm_toolchain

step "cargo fmt --check" "run 'cargo fmt --manifest-path $manifest' to format the Rust code"
cargo fmt --manifest-path $manifest -- --check
step "cargo clippy (native without and with threads, the schema check with its feature, and wasm32)" "fix the lints printed above"
cargo clippy --manifest-path $manifest --all-targets --quiet -- -D warnings
cargo clippy --manifest-path $manifest --all-targets --features threads --quiet -- -D warnings
cargo clippy --manifest-path $manifest --features schema --test schema --quiet -- -D warnings
cargo clippy --manifest-path $manifest --target wasm32-unknown-unknown --lib --quiet -- -D warnings
# The tests run the crate as it ships, without features: the `schema` feature changes the types
# (ts-rs cannot read `deny_unknown_fields` on tagged enums, so it is off there), and only the
# schema check (tests/schema.rs: the TypeScript types are generated from the Rust ones and
# current) is built with it.
step "cargo test" "a Rust test failed (named above); run it alone with 'cargo test --manifest-path $manifest NAME'"
cargo test --manifest-path $manifest --quiet
step "the step on many threads, bit-identical to one (cargo test --features threads --test threads)" \
  "run it alone with 'cargo test --manifest-path $manifest --features threads --test threads'"
cargo test --manifest-path $manifest --features threads --test threads --quiet
step "the TypeScript schema (cargo test --features schema --test schema)" \
  "regenerate it: UPDATE_SCHEMA=1 cargo test --manifest-path $manifest --features schema --test schema"
cargo test --manifest-path $manifest --features schema --test schema --quiet

bash scripts/build-web.sh
step "tsc --noEmit" "fix the TypeScript errors printed above"
npx tsc --noEmit -p .
step "biome ci (the TypeScript's format and lint)" "run 'npx biome check --write .' to format, then fix the lints printed above"
npx biome ci . --colors=off
ensure_chromium
step "playwright" "a browser test failed (named above; traces in test-results/); run it alone with 'npx playwright test tests/FILE.spec.ts'"
npx playwright test
