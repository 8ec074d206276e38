#!/usr/bin/env bash
# `npm run build`: the WASM module, then the static site in dist/ (relative paths, no server code).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
bash scripts/build-wasm.sh
log "vite build"
npx vite build --logLevel warn
