#!/usr/bin/env bash
# `npm start`: build the WASM module and serve the app with Vite at http://localhost:5173/.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_node
bash scripts/build-wasm.sh
log "serving on http://localhost:5173/ (Ctrl+C stops it)"
exec npx vite
