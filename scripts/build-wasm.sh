#!/usr/bin/env bash
# Builds the core for the browser, one step after another: cargo for wasm32 with SIMD128 (the
# binding crate, octofield-wasm in crate/wasm/, over the core), then wasm-bindgen (--target web)
# into web/pkg/, then wasm-opt (npm's binaryen; skipped with a line when it cannot be had), and the
# same for the bench page's module (web/pkg-bench/, the app's with the bench terrain), the
# element's module built for size (web/pkg-compact/), and with the pinned nightly the threaded
# module (web/pkg-threads/; skipped with a line when that nightly cannot be had). All are
# generated, not committed. The wasm-bindgen CLI is pinned to the binding crate's version in
# Cargo.lock (ensure_wasm_bindgen in lib.sh), since the two must match exactly.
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
# And what holds of Rust's code, which wasm-opt cannot see for itself: no access reaches the lowest
# KiB of memory by an address that wraps past 4 GiB (`--low-memory-unused`), so that `p + c` is
# folded into a load's offset (whose sum does not wrap). Rust lays the stack out first, from 1 MiB
# down, and never wraps a pointer; the stack's lowest KiB is still reached by its own addresses,
# which no fold changes. The app's module 1.9 KiB smaller gzipped (299.8 against 297.9).
WASM_FEATURES+=(--low-memory-unused)

# Cargo's output folder: CARGO_TARGET_DIR's when set, as cargo itself does.
target=${CARGO_TARGET_DIR:-crate/target}

# wasm-bindgen, then wasm-opt at `level`, then the module's size: $1 the cargo output, $2 the
# package folder, $3 wasm-opt's level, $4 what the module is, then any more wasm-opt features.
# The output is named `octofield` (octofield.js, octofield_bg.wasm), which the web side imports,
# whatever cargo named the module.
package() {
  local built=$1 out=$2 level=$3 what=$4
  shift 4
  local wasm=$out/octofield_bg.wasm
  # Made before from these very bytes by the same tools (the stamp beside it): wasm-bindgen and
  # wasm-opt would take most of a build that cargo found up to date (a minute for the three).
  local stamp=$out/.made-from made=""
  if [ -f "$built" ]; then
    made="$(cksum <"$built") wasm-bindgen $(wasm_bindgen_version) ${wasm_opt:-no wasm-opt} binaryen $(binaryen_version) $level $*"
    if [ -f "$wasm" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$made" ]; then
      log "$wasm: up to date, $(wasm_size "$wasm")"
      return 0
    fi
  fi
  rm -f "$stamp"
  step "wasm-bindgen --target web ($what)" \
    "see wasm-bindgen's message above; 'cargo clean --manifest-path crate/Cargo.toml' and a rebuild may help"
  # The function names (85 kB, 21 kB gzipped) serve only a debugger's stack traces, and every
  # reader of an embed downloads the module: they go.
  wasm-bindgen --target web --out-dir "$out" --out-name octofield \
    --remove-name-section --remove-producers-section "$built"
  [ -f "$wasm" ] || return 0
  if [ -n "$wasm_opt" ]; then
    local start=$EPOCHSECONDS
    if "$wasm_opt" "$level" "${WASM_FEATURES[@]}" "$@" "$wasm" -o "$wasm.opt"; then
      mv "$wasm.opt" "$wasm"
      log "wasm-opt $level ($what) in $((EPOCHSECONDS - start)) s"
    else
      rm -f "$wasm.opt"
      log "wasm-opt failed on $wasm; keeping the module as wasm-bindgen wrote it"
      made=""
    fi
  fi
  log "$wasm: $(wasm_size "$wasm")"
  [ -z "$made" ] || echo "$made" >"$stamp"
}

# The binding crate's cdylib, with the core in it (crate/wasm/Cargo.toml).
binding=octofield-wasm module=octofield_wasm.wasm
step "cargo build -p $binding --target wasm32-unknown-unknown --release (SIMD128)" \
  "the Rust crates (the core, or its binding in crate/wasm) do not compile for wasm32: see the errors above"
cargo build --manifest-path crate/Cargo.toml -p $binding --target wasm32-unknown-unknown --release --lib --quiet
package "$target/wasm32-unknown-unknown/release/$module" web/pkg -O3 "the app's module"
# The bench page's module (web/pkg-bench/): the app's, built the same way, with the bench terrain
# (the binding's `bench`), which the app's module leaves out. Its own target folder, so that
# neither build undoes the other's.
step "cargo build -p $binding --features bench --target wasm32-unknown-unknown --release (the bench page's module)" \
  "the Rust crates (the core, or its binding in crate/wasm) do not compile for wasm32: see the errors above"
cargo build --manifest-path crate/Cargo.toml -p $binding --features bench --target wasm32-unknown-unknown --release --lib \
  --quiet --target-dir "$target/bench"
package "$target/bench/wasm32-unknown-unknown/release/$module" web/pkg-bench -O3 "the bench page's module"
# The <octofield-scene> library's module (web/pkg-compact/): the same code built for size, since
# every reader of a docs page downloads it: 30 KiB less gzipped, for steps about 1.5 times as
# long as the app's, which the small scenes of a docs page can spare.
step "cargo build -p $binding --target wasm32-unknown-unknown --release, for size (the element's module)" \
  "the Rust crates (the core, or its binding in crate/wasm) do not compile for wasm32: see the errors above"
# Without the app's own pages (the teaching figures, the bench terrain: the binding's `pages`).
CARGO_PROFILE_RELEASE_OPT_LEVEL=s cargo build --manifest-path crate/Cargo.toml -p $binding --target wasm32-unknown-unknown \
  --release --lib --quiet --target-dir "$target/compact" --no-default-features
# wasm-opt -O1 only: -Os, -Oz and -O2 make it smaller raw but 7 % larger gzipped (265 against
# 246 KiB), and gzipped is what a reader downloads.
package "$target/compact/wasm32-unknown-unknown/release/$module" web/pkg-compact -O1 "the element's module"

# The threaded module (web/pkg-threads/): the same binding with its `threads` feature (the step on
# rayon's pool of Web Workers, wasm-bindgen-rayon), which the worker loads on cross-origin
# isolated pages only (README, Threads). WebAssembly threads need atomics and bulk memory in every
# function, std compiled again with them (-Z build-std, so nightly, pinned in lib.sh), and a memory
# that is shared and imported (every worker instantiates the module over the one memory), with a
# maximum: a shared memory cannot move, so its most is reserved up front, here the 4 GiB that the
# single-threaded module may grow to. wasm-bindgen sets up each thread's stack and TLS through
# the exported __wasm_init_tls and __tls_*. Its own target folder, as every flag differs.
threaded=web/pkg-threads
if ensure_nightly; then
  nightly=$(nightly_toolchain)
  step "cargo +$nightly build -p $binding --features threads,bench --target wasm32-unknown-unknown --release -Z build-std (the threaded module)" \
    "the threaded module does not compile with $nightly: see the errors above (OCTOFIELD_NIGHTLY=none skips it)"
  CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="-C target-feature=+atomics,+bulk-memory,+mutable-globals,+simd128 \
-C link-arg=--shared-memory -C link-arg=--import-memory -C link-arg=--max-memory=4294967296 \
-C link-arg=--export=__wasm_init_tls -C link-arg=--export=__tls_size -C link-arg=--export=__tls_align \
-C link-arg=--export=__tls_base" \
    rustup run "$nightly" cargo build --manifest-path crate/Cargo.toml -p $binding --features threads,bench \
    --target wasm32-unknown-unknown --release --lib --quiet --target-dir "$target/threads" -Z build-std=panic_abort,std
  package "$target/threads/wasm32-unknown-unknown/release/$module" $threaded -O3 "the threaded module" --enable-threads
  # wasm-bindgen-rayon's worker script imports the module's glue as its package, three folders
  # up from its snippet (`import … from '../../..'`): this says which file that is.
  [ ! -d $threaded ] || printf '{ "name": "octofield-threads", "type": "module", "main": "octofield.js" }\n' >$threaded/package.json
else
  # An older threaded module would not match this build's code.
  rm -rf $threaded
fi
