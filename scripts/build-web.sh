#!/usr/bin/env bash
# `npm run build`: the WASM module, then the static site in dist/ (relative paths, no server code)
# with the embeddable element's library in dist/lib/.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$(root_dir)"
ensure_node
bash scripts/build-wasm.sh
step "vite build (the site, then the <octofield-scene> library into dist/lib)" \
  "see Vite's message above; 'npm install' first if a package is missing"
npx vite build --logLevel warn
npx vite build --config vite.lib.config.ts --logLevel warn
