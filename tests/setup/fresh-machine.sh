#!/usr/bin/env bash
# The fresh-machine path of the setup scripts (scripts/lib.sh), run with the real tools taken
# away: PATH holds only a folder of plain system tools and stubs of cargo, rustup and rustc that
# record what they are asked. Each case checks what a newcomer would see: the missing tool is
# installed (at the pinned version), the script goes on after it, and a failure says in one line
# what failed and what to do. Run by `npm test`; needs no network and changes nothing outside a
# temporary folder.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
want=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' "$root/crate/Cargo.lock")
failures=0

# Plain system tools only, linked one by one, so no wasm-bindgen (or real cargo) can be found.
sys=$(mktemp -d)
trap 'rm -rf "$sys"' EXIT
for tool in bash sh env awk grep sed sort head tail cat printf mkdir chmod rm id dirname basename tr mktemp cut wc; do
  found=$(command -v "$tool") && ln -s "$found" "$sys/$tool"
done

# A machine, described by: rustc's version, whether the wasm32 target is installed, the
# wasm-bindgen it has (or none), and whether `cargo install` works.
make_machine() {
  local rustc_version=$1 target=$2 bindgen=$3 install_works=$4
  machine=$(mktemp -d -p "$sys")
  mkdir -p "$machine/stubs" "$machine/home/.cargo/bin"
  calls="$machine/calls.log"
  : >"$calls"
  cat >"$machine/stubs/cargo" <<STUB
#!/usr/bin/env bash
echo "cargo \$*" >> "$calls"
case "\$1" in
  --version) echo "cargo $rustc_version (stub)" ;;
  install)
    [ "$install_works" = yes ] || { echo "error: could not reach crates.io (stub)" >&2; exit 101; }
    # What it would install, into ~/.cargo/bin (not on PATH, as in a new shell).
    version=\$(echo "\$*" | sed -n 's/.*--version \([^ ]*\).*/\1/p')
    printf '#!/usr/bin/env bash\\necho "wasm-bindgen %s"\\n' "\$version" > "$machine/home/.cargo/bin/wasm-bindgen"
    chmod +x "$machine/home/.cargo/bin/wasm-bindgen" ;;
esac
exit 0
STUB
  cat >"$machine/stubs/rustup" <<STUB
#!/usr/bin/env bash
echo "rustup \$*" >> "$calls"
case "\$*" in
  "target list --installed") echo x86_64-unknown-linux-gnu; [ "$target" = yes ] && echo wasm32-unknown-unknown ;;
esac
exit 0
STUB
  cat >"$machine/stubs/rustc" <<STUB
#!/usr/bin/env bash
echo "rustc \$*" >> "$calls"
[ "\$1" = --version ] && echo "rustc $rustc_version (stub 2026-01-01)"
exit 0
STUB
  if [ "$bindgen" != none ]; then
    printf '#!/usr/bin/env bash\necho "wasm-bindgen %s"\n' "$bindgen" >"$machine/stubs/wasm-bindgen"
  fi
  chmod +x "$machine/stubs/"*
}

# Runs shell code with lib.sh sourced on the machine, as the scripts do; sets $out and $rc.
run_on_machine() {
  out=$(cd "$root" && env -i HOME="$machine/home" PATH="$machine/stubs:$sys" TERM=dumb \
    bash -c "set -euo pipefail; source scripts/lib.sh; $1" 2>&1)
  rc=$?
}

check() {
  local name=$1 condition=$2
  if eval "$condition"; then
    echo "  ok   $name"
  else
    echo "  FAIL $name"
    echo "       wanted: $condition"
    echo "       exit $rc; printed: $(tr '\n' '|' <<<"$out" | cut -c1-400)"
    echo "       asked: $(tr '\n' ';' <"$calls" | cut -c1-400)"
    failures=$((failures + 1))
  fi
}

echo "fresh-machine setup (wasm-bindgen-cli pinned at $want):"

make_machine 1.95.0 yes none yes
run_on_machine ensure_wasm_toolchain
check "no wasm-bindgen: installs wasm-bindgen-cli $want" "grep -qx 'cargo install wasm-bindgen-cli --version $want' '$calls'"
check "no wasm-bindgen: says what it installs and how long it takes" "grep -q 'installing wasm-bindgen-cli $want.*minutes' <<<\"\$out\""
check "no wasm-bindgen: finds the installed CLI and carries on (exit 0)" "[ $rc -eq 0 ]"
check "no wasm-bindgen: says how long the install took" "grep -q 'installed wasm-bindgen-cli $want.* in [0-9]* s' <<<\"\$out\""

make_machine 1.95.0 yes none yes
run_on_machine "bash scripts/build-wasm.sh"
check "build-wasm.sh without wasm-bindgen: installs it, then builds for wasm32" \
  "grep -q 'cargo install wasm-bindgen-cli --version $want' '$calls' && grep -q 'cargo build .*wasm32-unknown-unknown' '$calls' && [ $rc -eq 0 ]"

make_machine 1.95.0 yes 0.2.1 yes
run_on_machine ensure_wasm_toolchain
check "an older wasm-bindgen: installs the pinned $want" "grep -qx 'cargo install wasm-bindgen-cli --version $want' '$calls' && [ $rc -eq 0 ]"

make_machine 1.95.0 yes "$want" yes
run_on_machine ensure_wasm_toolchain
check "everything present: installs nothing, says nothing" "! grep -q 'cargo install\|target add' '$calls' && [ -z \"\$out\" ] && [ $rc -eq 0 ]"

make_machine 1.95.0 no "$want" yes
run_on_machine ensure_wasm_toolchain
check "no wasm32 target: adds it with rustup and carries on" "grep -qx 'rustup target add wasm32-unknown-unknown' '$calls' && [ $rc -eq 0 ]"
check "no wasm32 target: says what it installs" "grep -q 'installing the Rust target wasm32-unknown-unknown' <<<\"\$out\""

make_machine 1.95.0 no none yes
run_on_machine ensure_wasm_toolchain
check "neither: adds the target, then installs the CLI" \
  "grep -q 'rustup target add wasm32-unknown-unknown' '$calls' && grep -q 'cargo install wasm-bindgen-cli --version $want' '$calls' && [ $rc -eq 0 ]"

make_machine 1.80.1 yes "$want" yes
run_on_machine ensure_wasm_toolchain
required=$(awk -F'"' '/^rust-version *=/ { print $2; exit }' "$root/crate/Cargo.toml")
check "crate/Cargo.toml states the minimum Rust version (1.88 or later)" "[ -n '$required' ] && [ \"\$(printf '%s\n' 1.88 '$required' | sort -V | head -n 1)\" = 1.88 ]"
check "Rust 1.80: stops with one line naming $required and 'rustup update'" \
  "[ $rc -ne 0 ] && [ \$(wc -l <<<\"\$out\") -eq 1 ] && grep -q '1.80.1 is older than the $required.*rustup update' <<<\"\$out\""

make_machine 1.95.0 yes none no
run_on_machine ensure_wasm_toolchain
check "cargo install fails: one line saying what failed and what to do" \
  "[ $rc -ne 0 ] && [ \$(grep -c '^\[octofield\]' <<<\"\$out\") -eq 1 ] && grep -q 'installing wasm-bindgen-cli $want failed.*crates.io' <<<\"\$out\""

make_machine 1.95.0 yes "$want" yes
run_on_machine 'step "a step of ours" "do this to fix it"; false; echo "went on"'
check "any other failure: one line naming the command, the step and what to do" \
  "[ $rc -ne 0 ] && ! grep -q 'went on' <<<\"\$out\" && grep -q \"a step of ours: 'false' failed (exit 1). do this to fix it\" <<<\"\$out\""

# wasm-opt (npm's binaryen): found in node_modules, installed with npm when missing, and when it
# cannot be had the build goes on without it.
make_machine 1.95.0 yes "$want" yes
modules="$machine/node_modules"
cat >"$machine/stubs/npm" <<STUB
#!/usr/bin/env bash
echo "npm \$*" >> "$calls"
[ "\$NPM_WORKS" = yes ] || { echo "npm error network (stub)" >&2; exit 1; }
mkdir -p "$modules/.bin" && printf '#!/usr/bin/env bash\n' > "$modules/.bin/wasm-opt" && chmod +x "$modules/.bin/wasm-opt"
STUB
chmod +x "$machine/stubs/npm"
binaryen=$(awk -F'"' '$2 == "binaryen" { print $4; exit }' "$root/package.json")
run_on_machine "export OCTOFIELD_NODE_MODULES='$modules' NPM_WORKS=no; echo \"found: \$(ensure_wasm_opt)\""
check "no wasm-opt, npm fails: says so and goes on without it (exit 0)" \
  "[ $rc -eq 0 ] && grep -q 'installing binaryen $binaryen (wasm-opt) failed' <<<\"\$out\" && grep -q 'built without it' <<<\"\$out\" && grep -qx 'found: ' <<<\"\$out\""
run_on_machine "export OCTOFIELD_NODE_MODULES='$modules' NPM_WORKS=yes; echo \"found: \$(ensure_wasm_opt)\""
check "no wasm-opt: installs the pinned binaryen $binaryen with npm, says how long, and uses it" \
  "[ $rc -eq 0 ] && grep -q 'npm install .*binaryen@$binaryen' '$calls' && grep -q 'installed binaryen $binaryen (wasm-opt) in [0-9]* s' <<<\"\$out\" && grep -qx 'found: $modules/.bin/wasm-opt' <<<\"\$out\""
: >"$calls"
run_on_machine "export OCTOFIELD_NODE_MODULES='$modules' NPM_WORKS=yes; echo \"found: \$(ensure_wasm_opt)\""
check "wasm-opt present: installs nothing, says nothing" \
  "[ $rc -eq 0 ] && ! grep -q npm '$calls' && [ \"\$out\" = 'found: $modules/.bin/wasm-opt' ]"

# The pinned nightly of the threaded module: installed with rustup when missing, and when it
# cannot be had the build goes on with the single-threaded module (ensure_nightly returns 1).
nightly=$(cd "$root" && bash -c 'source scripts/lib.sh; nightly_toolchain')
nightly_machine() {
  local listed=$1 src=$2 install_works=$3
  make_machine 1.95.0 yes "$want" yes
  cat >"$machine/stubs/rustup" <<STUB
#!/usr/bin/env bash
echo "rustup \$*" >> "$calls"
case "\$*" in
  "target list --installed") echo wasm32-unknown-unknown ;;
  "toolchain list") echo "stable-x86_64-unknown-linux-gnu (default)"; [ "$listed" = yes ] && echo "$nightly-x86_64-unknown-linux-gnu" ;;
  "component list --toolchain $nightly --installed") [ "$src" = yes ] && echo rust-src; echo rustc-x86_64-unknown-linux-gnu ;;
  toolchain\ install*|component\ add*) [ "$install_works" = yes ] || { echo "error: could not download (stub)" >&2; exit 1; } ;;
esac
exit 0
STUB
  chmod +x "$machine/stubs/rustup"
}
nightly_machine no no no
run_on_machine 'ensure_nightly && echo threaded || echo skipped'
check "no $nightly, rustup cannot get it: one line that the threaded module is skipped, and goes on (exit 0)" \
  "[ $rc -eq 0 ] && grep -qx skipped <<<\"\$out\" && grep -q 'installing Rust $nightly .*failed.*the threaded module is skipped' <<<\"\$out\" && grep -q 'rustup toolchain install $nightly --profile minimal --component rust-src' '$calls'"
nightly_machine no no yes
run_on_machine 'ensure_nightly && echo threaded || echo skipped'
check "no $nightly: installs it with rustup, says what and how long, and gives up when rustup still does not list it" \
  "[ $rc -eq 0 ] && grep -q 'installing Rust $nightly .*minute' <<<\"\$out\" && grep -q 'installed Rust $nightly .* in [0-9]* s' <<<\"\$out\" && grep -qx skipped <<<\"\$out\""
nightly_machine yes no yes
run_on_machine 'ensure_nightly && echo threaded || echo skipped'
check "$nightly without rust-src: adds it and builds threaded" \
  "[ $rc -eq 0 ] && grep -qx threaded <<<\"\$out\" && grep -q 'rustup component add rust-src --toolchain $nightly' '$calls'"
nightly_machine yes yes yes
run_on_machine 'ensure_nightly && echo threaded || echo skipped'
check "$nightly with rust-src present: installs nothing, says nothing" \
  "[ $rc -eq 0 ] && [ \"\$out\" = threaded ] && ! grep -q 'toolchain install\\|component add' '$calls'"
: >"$calls"
run_on_machine 'OCTOFIELD_NIGHTLY=none; ensure_nightly && echo threaded || echo skipped'
check "OCTOFIELD_NIGHTLY=none: skips the threaded module in one line, asks rustup nothing" \
  "[ $rc -eq 0 ] && grep -q 'OCTOFIELD_NIGHTLY=none: the threaded module is skipped' <<<\"\$out\" && grep -qx skipped <<<\"\$out\" && [ ! -s '$calls' ]"

rm -rf "$sys/tmp."* 2>/dev/null
if [ $failures -gt 0 ]; then
  echo "$failures fresh-machine check(s) failed"
  exit 1
fi
