#!/usr/bin/env bash
# `npm run bench`: the native criterion benchmarks (one thread and, with `threads`, every core),
# then the same scene in WebAssembly in headless Chromium, printed side by side and written to
# bench.json (scripts/bench-browser.mjs). Run it nice'd on a shared machine; read ratios, not
# times.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_node
ensure_rust
step "cargo bench (native, release)" "a benchmark failed to build or run: see above"
cargo bench --manifest-path crate/Cargo.toml -p octofield --features threads --bench tree --bench step --bench turns
# The whole matrix of collision-free runs (npm test runs a smaller one): its table says how
# often the guard had to stop what the paper's field let through.
step "collision-free over every preset, 30 canyons and 30 terrains x 3 winds (release, about 6 minutes)" \
  "a run crossed a surface: see the failing case above"
cargo test --manifest-path crate/Cargo.toml -p octofield --release --test collision_free -- --ignored --nocapture
bash scripts/build-web.sh
ensure_chromium
step "the benchmark page in headless Chromium" "see the browser's message above"
node scripts/bench-browser.mjs
