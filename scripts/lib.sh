# Shared by the scripts in this folder: logging and the idempotent installers.
# Every installer checks first and does nothing when the tool is already there.

log() { printf '\033[1m[octofield %4ss]\033[0m %s\n' "$SECONDS" "$*" >&2; }

root_dir() { cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd; }

# The wasm-bindgen CLI must be exactly the version of the wasm-bindgen crate in Cargo.lock:
# the generated JS glue and the WASM module's custom section are checked against each other.
wasm_bindgen_version() {
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' \
    "$(root_dir)/crate/Cargo.lock"
}

ensure_rust() {
  command -v cargo >/dev/null 2>&1 && return 0
  log "cargo is missing: install Rust from https://rustup.rs and run this again"
  exit 1
}

ensure_wasm_toolchain() {
  ensure_rust
  if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
    log "adding the rustup target wasm32-unknown-unknown"
    rustup target add wasm32-unknown-unknown
  fi
  local want have
  want=$(wasm_bindgen_version)
  have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')
  if [ "$have" != "$want" ]; then
    log "installing wasm-bindgen-cli $want (found '${have:-none}'); this takes a few minutes, once"
    cargo install wasm-bindgen-cli --version "$want"
  fi
}

# The Chromium that Playwright drives: $CHROMIUM_PATH, else Debian's /usr/bin/chromium, which
# this installs when it can (as root, or with sudo), since Playwright's own download may be
# unreachable.
ensure_chromium() {
  if [ -n "${CHROMIUM_PATH:-}" ] || [ -x /usr/bin/chromium ]; then return 0; fi
  if command -v apt-get >/dev/null 2>&1; then
    local sudo=""
    [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1 && sudo="sudo"
    if [ "$(id -u)" -eq 0 ] || [ -n "$sudo" ]; then
      log "installing Debian's chromium for the browser tests"
      $sudo apt-get update -qq && $sudo apt-get install -y -qq chromium >/dev/null
      return 0
    fi
  fi
  log "no Chromium found: set CHROMIUM_PATH, or run 'npx playwright install chromium'"
}
