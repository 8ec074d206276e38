#!/usr/bin/env bash
# Builds the core for the browser, one step after another: cargo for wasm32 with SIMD128 (the
# binding crate, octofield-wasm in crate/wasm/, over the core), then wasm-bindgen (--target web)
# into web/pkg/, then wasm-opt (npm's binaryen; skipped with a line when it cannot be had), and the
# same for the element's module built for size (web/pkg-compact/). Both are generated, not
# committed. The wasm-bindgen CLI is pinned to the binding crate's version in Cargo.lock
# (ensure_wasm_bindgen in lib.sh), since the two must match exactly.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_wasm_toolchain
wasm_opt=$(ensure_wasm_opt)

# SIMD128 for the wasm32 target only: build scripts and proc macros still run natively. Every
# browser the app supports has had it since 2021.
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="-C target-feature=+simd128"

# What rustc 1.87+ emits for wasm32 by default, plus SIMD: wasm-opt must be told each one.
WASM_FEATURES=(--enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext
  --enable-mutable-globals --enable-reference-types --enable-multivalue)

# wasm-bindgen, then wasm-opt at `level`, then the module's size: $1 the cargo output, $2 the
# package folder, $3 wasm-opt's level, $4 what the module is. The output is named `octofield`
# (octofield.js, octofield_bg.wasm), which the web side imports, whatever cargo named the module.
package() {
  local built=$1 out=$2 level=$3 what=$4
  step "wasm-bindgen --target web ($what)" \
    "see wasm-bindgen's message above; 'cargo clean --manifest-path crate/Cargo.toml' and a rebuild may help"
  # The function names (85 kB, 21 kB gzipped) serve only a debugger's stack traces, and every
  # reader of an embed downloads the module: they go.
  wasm-bindgen --target web --out-dir "$out" --out-name octofield \
    --remove-name-section --remove-producers-section "$built"
  local wasm=$out/octofield_bg.wasm
  [ -f "$wasm" ] || return 0
  if [ -n "$wasm_opt" ]; then
    local start=$EPOCHSECONDS
    if "$wasm_opt" "$level" "${WASM_FEATURES[@]}" "$wasm" -o "$wasm.opt"; then
      mv "$wasm.opt" "$wasm"
      log "wasm-opt $level ($what) in $((EPOCHSECONDS - start)) s"
    else
      rm -f "$wasm.opt"
      log "wasm-opt failed on $wasm; keeping the module as wasm-bindgen wrote it"
    fi
  fi
  log "$wasm: $(wasm_size "$wasm")"
}

# The binding crate's cdylib, with the core in it (crate/wasm/Cargo.toml).
binding=octofield-wasm module=octofield_wasm.wasm
step "cargo build -p $binding --target wasm32-unknown-unknown --release (SIMD128)" \
  "the Rust crates (the core, or its binding in crate/wasm) do not compile for wasm32: see the errors above"
cargo build --manifest-path crate/Cargo.toml -p $binding --target wasm32-unknown-unknown --release --lib --quiet
package crate/target/wasm32-unknown-unknown/release/$module web/pkg -O3 "the app's module"
# The <octofield-scene> library's module (web/pkg-compact/): the same code built for size, since
# every reader of a docs page downloads it: 30 KiB less gzipped, for steps about 1.5 times as
# long as the app's, which the small scenes of a docs page can spare.
step "cargo build -p $binding --target wasm32-unknown-unknown --release, for size (the element's module)" \
  "the Rust crates (the core, or its binding in crate/wasm) do not compile for wasm32: see the errors above"
CARGO_PROFILE_RELEASE_OPT_LEVEL=s cargo build --manifest-path crate/Cargo.toml -p $binding --target wasm32-unknown-unknown \
  --release --lib --quiet --target-dir crate/target/compact
# wasm-opt -O1 only: -Os, -Oz and -O2 make it smaller raw but 7 % larger gzipped (265 against
# 246 KiB), and gzipped is what a reader downloads.
package crate/target/compact/wasm32-unknown-unknown/release/$module web/pkg-compact -O1 "the element's module"
