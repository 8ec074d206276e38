#!/usr/bin/env bash
# `npm test`: the same gates for a newcomer and for CI, cheapest first.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_rust

log "cargo fmt --check"
cargo fmt --manifest-path crate/Cargo.toml -- --check
log "cargo clippy"
cargo clippy --manifest-path crate/Cargo.toml --all-targets --quiet -- -D warnings
log "cargo test"
cargo test --manifest-path crate/Cargo.toml --quiet
