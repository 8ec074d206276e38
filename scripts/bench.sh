#!/usr/bin/env bash
# `npm run bench`: the native criterion benchmarks, then the same scene in WebAssembly in
# headless Chromium, printed side by side (scripts/bench-browser.mjs).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_rust
cargo bench --manifest-path crate/Cargo.toml --bench tree --bench step
bash scripts/build-web.sh
ensure_chromium
node scripts/bench-browser.mjs
