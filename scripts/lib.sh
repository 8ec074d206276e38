# Shared by the scripts in this folder: logging, one-line failure messages, and the idempotent
# installers. Every installer checks first and does nothing when the tool is already there; when
# it installs, it says what and about how long, and afterwards how long it took.
#
# NOTE: the scripts run under `set -euo pipefail`. There, `x=$(tool …)` ends the script when the
# tool is missing or fails, before any line that was meant to install it. So every probe of a tool
# that may be absent goes through `probe`, which cannot fail, and the installers decide on what
# it printed. tests/setup/fresh-machine.sh runs these functions with the tools taken away.

# Bold (red for a failure) on a terminal; plain in a log file or CI.
if [ -t 2 ]; then bold=$'\033[1m' red=$'\033[1;31m' plain=$'\033[0m'; else bold="" red="" plain=""; fi
# Seconds since the outermost script started, so nested scripts keep one clock.
export OCTOFIELD_START=${OCTOFIELD_START:-$EPOCHSECONDS}
log() { printf '%s[octofield %4ss]%s %s\n' "$bold" "$((EPOCHSECONDS - OCTOFIELD_START))" "$plain" "$*" >&2; }

# One line that says what failed and what to do, then stop.
fail() {
  printf '%s[octofield] %s%s\n' "$red" "$*" "$plain" >&2
  exit 1
}

# The step under way and what to do if it fails, for the line the ERR trap prints.
OCTOFIELD_STEP="" OCTOFIELD_HINT=""
step() {
  OCTOFIELD_STEP=$1 OCTOFIELD_HINT=$2
  log "$1"
}

# Any command that fails outside an installer: one line naming it and the step, never a bare exit
# code. A nested script of ours has already said its line, so its caller stays quiet.
on_error() {
  local rc=$1 command=$2
  case "$command" in bash\ *) exit "$rc" ;; esac
  local what="'$command' failed (exit $rc)"
  [ -n "$OCTOFIELD_STEP" ] && what="$OCTOFIELD_STEP: $what"
  fail "$what. ${OCTOFIELD_HINT:-See the output above.}"
}
set -E
trap 'on_error $? "$BASH_COMMAND"' ERR

root_dir() { cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd; }

# What a command prints, or nothing when it is missing or fails: safe in `x=$(probe …)`.
probe() { command -v "$1" >/dev/null 2>&1 && "$@" 2>/dev/null || true; }

# Is version $1 at least $2 (dotted numbers)?
version_at_least() { [ "$(printf '%s\n%s\n' "$2" "$1" | sort -V | head -n 1)" = "$2" ]; }

# Runs an install, timed, with a line before (what, why, about how long) and after.
install_step() {
  local what=$1 why=$2 estimate=$3 hint=$4 start=$EPOCHSECONDS
  shift 4
  log "installing $what, $why ($estimate, once)"
  "$@" || fail "installing $what failed ('$*'): $hint"
  log "installed $what in $((EPOCHSECONDS - start)) s"
}

# The wasm-bindgen CLI must be exactly the version of the wasm-bindgen crate in Cargo.lock (the
# workspace's one lock, crate/Cargo.lock; the binding crate, crate/wasm, pins it with `=`): the
# generated JS glue and the WASM module's custom section are checked against each other.
wasm_bindgen_version() {
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' \
    "$(root_dir)/crate/Cargo.lock"
}

# The oldest Rust the crates build with: `rust-version` in crate/Cargo.toml ([workspace.package],
# which both crates inherit), written once there.
rust_version_required() {
  awk -F'"' '/^rust-version *=/ { print $2; exit }' "$(root_dir)/crate/Cargo.toml"
}

ensure_node() {
  local have want=20.19.0
  have=$(probe node --version)
  have=${have#v}
  [ -n "$have" ] || fail "node is missing: install Node.js $want or later (https://nodejs.org), then run this again"
  version_at_least "$have" "$want" ||
    fail "Node.js $have is older than the $want that Vite needs: install a newer Node.js, then run this again"
}

ensure_rust() {
  command -v cargo >/dev/null 2>&1 ||
    fail "cargo is missing: install Rust from https://rustup.rs, then run this again"
  local have want
  want=$(rust_version_required)
  have=$(probe rustc --version | awk '{ print $2 }')
  [ -n "$have" ] || fail "rustc does not answer 'rustc --version': reinstall Rust from https://rustup.rs"
  have=${have%%-*}
  version_at_least "$have" "$want" ||
    fail "Rust $have is older than the $want this crate needs (rust-version in crate/Cargo.toml): run 'rustup update stable', then run this again"
}

ensure_wasm_target() {
  local installed
  installed=$(probe rustup target list --installed)
  grep -qx wasm32-unknown-unknown <<<"$installed" && return 0
  command -v rustup >/dev/null 2>&1 ||
    fail "the Rust target wasm32-unknown-unknown is needed and there is no rustup to add it: install Rust with rustup (https://rustup.rs)"
  install_step "the Rust target wasm32-unknown-unknown" "which the browser build needs" "rustup downloads it: about 30 s" \
    "check that static.rust-lang.org is reachable, then run this again" \
    rustup target add wasm32-unknown-unknown
}

ensure_wasm_bindgen() {
  local want have
  want=$(wasm_bindgen_version)
  [ -n "$want" ] || fail "crate/Cargo.lock names no wasm-bindgen: run 'cargo generate-lockfile --manifest-path crate/Cargo.toml'"
  have=$(probe wasm-bindgen --version | awk '{ print $2 }')
  [ "$have" = "$want" ] && return 0
  install_step "wasm-bindgen-cli $want" "the version of the crate in Cargo.lock (found ${have:-none})" \
    "cargo compiles it from source: about 3 to 6 minutes" \
    "check that crates.io is reachable, then run this again" \
    cargo install wasm-bindgen-cli --version "$want"
  # cargo installs into its own bin folder, which a fresh shell may not have on PATH yet.
  have=$(probe wasm-bindgen --version | awk '{ print $2 }')
  if [ "$have" != "$want" ]; then
    PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
    have=$(probe wasm-bindgen --version | awk '{ print $2 }')
  fi
  [ "$have" = "$want" ] ||
    fail "wasm-bindgen-cli $want was installed but 'wasm-bindgen --version' says '${have:-nothing}': put ${CARGO_HOME:-$HOME/.cargo}/bin first on PATH"
}

ensure_wasm_toolchain() {
  ensure_rust
  ensure_wasm_target
  ensure_wasm_bindgen
}

# The nightly Rust that builds the threaded module (web/pkg-threads/, scripts/build-wasm.sh):
# WebAssembly threads need std built again with atomics (-Z build-std), which only nightly does,
# and wasm-bindgen-rayon is tested against fixed nightlies, so this one is pinned (the nightly of
# 2026-05-20: rustc 1.97.0-nightly e50aa6fba). OCTOFIELD_NIGHTLY names another, or `none` to build
# without it (the tests name
# one that does not exist, to see the build go on without it).
nightly_toolchain() { echo "${OCTOFIELD_NIGHTLY:-nightly-2026-05-20}"; }

# The pinned nightly with rust-src (which -Z build-std compiles), installed with rustup when
# missing. The threaded module is optional: when either cannot be had, this says so in one line
# and returns 1, and the build goes on with the single-threaded module alone.
ensure_nightly() {
  local toolchain installed
  toolchain=$(nightly_toolchain)
  [ "$toolchain" != none ] || {
    log "OCTOFIELD_NIGHTLY=none: the threaded module is skipped (the pages run one thread)"
    return 1
  }
  command -v rustup >/dev/null 2>&1 || {
    log "no rustup to install Rust $toolchain: the threaded module is skipped (the pages run one thread)"
    return 1
  }
  installed=$(probe rustup toolchain list)
  if ! grep -q "^$toolchain-" <<<"$installed"; then
    try_install_step "Rust $toolchain (rustup's minimal profile, with rust-src)" "which builds the threaded WASM module" \
      "rustup downloads it: about 20 s to a minute" "the threaded module is skipped (the pages run one thread)" \
      rustup toolchain install "$toolchain" --profile minimal --component rust-src >&2 || return 1
    installed=$(probe rustup toolchain list)
    grep -q "^$toolchain-" <<<"$installed" || {
      log "rustup installed $toolchain but does not list it: the threaded module is skipped (the pages run one thread)"
      return 1
    }
  fi
  installed=$(probe rustup component list --toolchain "$toolchain" --installed)
  grep -q '^rust-src' <<<"$installed" && return 0
  try_install_step "rust-src for $toolchain" "which -Z build-std compiles for the threaded module" \
    "rustup downloads it: about 10 s" "the threaded module is skipped (the pages run one thread)" \
    rustup component add rust-src --toolchain "$toolchain" >&2 || return 1
}

# The Chromium that Playwright drives: $CHROMIUM_PATH, else Debian's /usr/bin/chromium, which
# this installs when it can (as root, or with sudo), since Playwright's own download may be
# unreachable.
ensure_chromium() {
  if [ -n "${CHROMIUM_PATH:-}" ]; then
    [ -x "$CHROMIUM_PATH" ] || fail "CHROMIUM_PATH=$CHROMIUM_PATH is not an executable: point it at a Chromium, or unset it"
    return 0
  fi
  [ -x /usr/bin/chromium ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1 && sudo="sudo"
  if command -v apt-get >/dev/null 2>&1 && { [ "$(id -u)" -eq 0 ] || [ -n "$sudo" ]; }; then
    install_step "Debian's chromium" "for the browser tests" "apt-get: about 1 to 2 minutes" \
      "install Chromium yourself and set CHROMIUM_PATH to it" \
      bash -c "$sudo apt-get update -qq && $sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null"
    return 0
  fi
  log "no Chromium at /usr/bin/chromium and no apt-get to install it: using Playwright's own browser (if missing, set CHROMIUM_PATH or run 'npx playwright install chromium')"
}

# As install_step, for a tool the build can do without: a failure says so in one line and
# returns 1 instead of stopping the script.
try_install_step() {
  local what=$1 why=$2 estimate=$3 without=$4 start=$EPOCHSECONDS
  shift 4
  log "installing $what, $why ($estimate, once)"
  if "$@"; then
    log "installed $what in $((EPOCHSECONDS - start)) s"
  else
    log "installing $what failed ('$*') after $((EPOCHSECONDS - start)) s: $without"
    return 1
  fi
}

# The folder of the npm packages, which the tests of this file point elsewhere.
node_modules_dir() { echo "${OCTOFIELD_NODE_MODULES:-$(root_dir)/node_modules}"; }

# The binaryen (wasm-opt) pinned in package.json.
binaryen_version() { awk -F'"' '$2 == "binaryen" { print $4; exit }' "$(root_dir)/package.json"; }

# Prints the wasm-opt to use, or nothing (after a line saying why) when there is none: the
# build goes on without it. It is npm's binaryen, pinned in package.json, and not Debian's:
# Debian's binaryen 108 cannot parse what rustc emits today (reference types' table.fill).
ensure_wasm_opt() {
  local bin want
  bin="$(node_modules_dir)/.bin/wasm-opt"
  [ -x "$bin" ] && { echo "$bin"; return 0; }
  want=$(binaryen_version)
  if command -v npm >/dev/null 2>&1 &&
    try_install_step "binaryen $want (wasm-opt)" "which shrinks and speeds up the WASM modules" \
      "npm downloads it: about 10 s" "building without wasm-opt" \
      npm install --no-audit --no-fund --no-save --prefix "$(dirname "$(node_modules_dir)")" "binaryen@$want" >&2 &&
    [ -x "$bin" ]; then
    echo "$bin"
    return 0
  fi
  log "no wasm-opt (npm's binaryen $want is not in $(node_modules_dir)): the WASM modules are built without it"
}

# "N KiB, N KiB gzipped" for a file (gzip -9, as a static host would serve it).
wasm_size() {
  local raw gz
  raw=$(wc -c <"$1")
  gz=$(gzip -9 -c "$1" | wc -c)
  echo "$((raw / 1024)) KiB, $((gz / 1024)) KiB gzipped"
}
