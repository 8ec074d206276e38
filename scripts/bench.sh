#!/usr/bin/env bash
# `npm run bench`: the native criterion benchmarks, then the same scene in WebAssembly in
# headless Chromium, printed side by side (scripts/bench-browser.mjs).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_node
ensure_rust
step "cargo bench (native, release)" "a benchmark failed to build or run: see above"
cargo bench --manifest-path crate/Cargo.toml --bench tree --bench step
bash scripts/build-web.sh
ensure_chromium
step "the benchmark page in headless Chromium" "see the browser's message above"
node scripts/bench-browser.mjs
