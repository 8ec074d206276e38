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

step "cargo fmt --check (the workspace: the core and crate/wasm)" "run 'cargo fmt --manifest-path $manifest --all' to format the Rust code"
cargo fmt --manifest-path $manifest --all -- --check
# The core knows nothing of the browser, and the compiler holds it to that: wasm-bindgen and
# js-sys belong to the binding crate (crate/wasm) alone. Asked for the host and for wasm32 (where
# a target's own dependency would hide), with every feature of the core.
step "the core's dependencies, native and wasm32 (cargo tree -p octofield -e normal)" \
  "see cargo's message above"
host=$(rustc -vV | sed -n 's/^host: //p')
for target in "$host" wasm32-unknown-unknown; do
  tree=$(cargo tree --manifest-path $manifest -p octofield -e normal --all-features --target "$target" \
    --prefix none --format '{p}')
  found=$(grep -oE '^(wasm-bindgen|js-sys|web-sys)[a-z-]* ' <<<"$tree" | sort -u | tr -d '\n' || true)
  [ -z "$found" ] || fail "the core (package octofield) depends on ${found% } for $target: only the binding crate, crate/wasm, may use wasm-bindgen or js-sys ('cargo tree --manifest-path $manifest -p octofield -e normal --target $target -i NAME' says through what)"
done
step "cargo clippy (the workspace natively, the core and the binding with threads, the schema check with its feature, and wasm32)" "fix the lints printed above"
cargo clippy --manifest-path $manifest --workspace --all-targets --quiet -- -D warnings
cargo clippy --manifest-path $manifest -p octofield --all-targets --features threads --quiet -- -D warnings
# The threaded module's binding, natively: its code is the binding's with `threads`, which lints
# the same here as for wasm32, without the nightly and std built again.
cargo clippy --manifest-path $manifest -p octofield-wasm --lib --features threads,bench --quiet -- -D warnings
cargo clippy --manifest-path $manifest -p octofield --features schema --test schema --quiet -- -D warnings
cargo clippy --manifest-path $manifest --workspace --target wasm32-unknown-unknown --lib --quiet -- -D warnings
# The bench page's binding (its terrain), and the element's, without the app's own pages
# (scripts/build-wasm.sh).
cargo clippy --manifest-path $manifest -p octofield-wasm --target wasm32-unknown-unknown --lib --features bench --quiet -- -D warnings
cargo clippy --manifest-path $manifest -p octofield-wasm --target wasm32-unknown-unknown --lib --no-default-features --quiet -- -D warnings
# The tests run the crates as they ship, without features: the `schema` feature changes the types
# (ts-rs cannot read `deny_unknown_fields` on tagged enums, so it is off there), and only the
# schema check (tests/schema.rs: the TypeScript types are generated from the Rust ones and
# current) is built with it.
step "cargo test (the workspace)" "a Rust test failed (named above); run it alone with 'cargo test --manifest-path $manifest --workspace NAME'"
cargo test --manifest-path $manifest --workspace --quiet
step "the step and the build on many threads, bit-identical to one (cargo test -p octofield --features threads --lib --test threads)" \
  "run it alone with 'cargo test --manifest-path $manifest -p octofield --features threads --lib --test threads'"
cargo test --manifest-path $manifest -p octofield --features threads --lib --test threads --quiet
step "the TypeScript schema (cargo test -p octofield --features schema --test schema)" \
  "regenerate it: UPDATE_SCHEMA=1 cargo test --manifest-path $manifest -p octofield --features schema --test schema"
cargo test --manifest-path $manifest -p octofield --features schema --test schema --quiet

bash scripts/build-web.sh
step "tsc --noEmit" "fix the TypeScript errors printed above"
npx tsc --noEmit -p .
step "biome ci (the TypeScript's format and lint)" "run 'npx biome check --write .' to format, then fix the lints printed above"
npx biome ci . --colors=off
ensure_chromium
step "playwright" "a browser test failed (named above; traces in test-results/); run it alone with 'npx playwright test tests/FILE.spec.ts'"
npx playwright test
