#!/usr/bin/env bash
# Builds the core for the browser, one step after another: cargo for wasm32, then wasm-bindgen
# (--target web) into web/pkg/, then wasm-opt only if it is installed. web/pkg/ is generated,
# not committed. The wasm-bindgen CLI is pinned to the crate's version in Cargo.lock
# (ensure_wasm_bindgen in lib.sh), since the two must match exactly.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_wasm_toolchain

step "cargo build --target wasm32-unknown-unknown --release" "the Rust core does not compile for wasm32: see the errors above"
cargo build --manifest-path crate/Cargo.toml --target wasm32-unknown-unknown --release --lib --quiet
step "wasm-bindgen --target web" "see wasm-bindgen's message above; 'cargo clean --manifest-path crate/Cargo.toml' and a rebuild may help"
# The function names (85 kB, 21 kB gzipped) serve only a debugger's stack traces, and every
# reader of an embed downloads the module: they go.
wasm-bindgen --target web --out-dir web/pkg --out-name octofield \
  --remove-name-section --remove-producers-section \
  crate/target/wasm32-unknown-unknown/release/octofield.wasm
# The <octofield-scene> library's module (web/pkg-compact/): the same code built for size, since
# every reader of a docs page downloads it: 30 KiB less gzipped, for steps about 1.5 times as
# long as the app's, which the small scenes of a docs page can spare.
step "cargo build --target wasm32-unknown-unknown --release, for size (the element's module)" \
  "the Rust core does not compile for wasm32: see the errors above"
CARGO_PROFILE_RELEASE_OPT_LEVEL=s cargo build --manifest-path crate/Cargo.toml --target wasm32-unknown-unknown \
  --release --lib --quiet --target-dir crate/target/compact
wasm-bindgen --target web --out-dir web/pkg-compact --out-name octofield \
  --remove-name-section --remove-producers-section \
  crate/target/compact/wasm32-unknown-unknown/release/octofield.wasm
if command -v wasm-opt >/dev/null 2>&1; then
  log "wasm-opt -O3"
  wasm-opt -O3 --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-mutable-globals \
    web/pkg/octofield_bg.wasm -o web/pkg/octofield_bg.wasm ||
    log "wasm-opt failed (an old version?); keeping the unoptimised module"
fi
