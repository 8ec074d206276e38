#!/usr/bin/env bash
# `npm run bench`: the native criterion benchmarks of the benchmark scene.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_rust
cargo bench --manifest-path crate/Cargo.toml --bench tree --bench step
