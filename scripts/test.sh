#!/usr/bin/env bash
# npm test: installs what is missing, then runs every test of every layer — what CI runs (.ci/run calls this).
#   formatting and lints; native tests (debug, and the chapter contract again in release); the hostile-cost sweep
#   of the release command (tests/cost/sweep.mjs); the no_std build;
#   the release site; wasm-bindgen tests under node and in headless Chromium and Firefox; JS unit tests; end-to-end
#   tests in Chromium (Playwright; the mdBook example among them) and in Firefox ESR and WebKitGTK (W3C WebDriver);
#   the Python package in its own virtual environment, and the example notebook in a real JupyterLab.
# Ends with one "N passed, N failed" line summing every runner.
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh || exit 1
export PATH="${TOOLS_ROOT:-$HOME/.cargo}/bin:$PWD/node_modules/.bin:$PATH"
log=target/test-log.txt
counts=target/test-counts.tsv
mkdir -p target
: >"$log"
printf 'tier\tpassed\tfailed\tseconds\n' >"$counts"
status=0
# One tier's own counts from its own output: cargo's and wasm-bindgen's "test result: … N passed; M failed" lines,
# node --test's "# pass N" / "# fail N", or the e2e and WebDriver runners' closing "N passed, N failed" line.
tier_counts() {
  local out="$1"
  local p f
  if grep -qE '^[0-9]+ passed, [0-9]+ failed$' "$out"; then
    read -r p f < <(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$out" | tail -1 | awk '{print $1, $3}')
  elif grep -qE '^# pass [0-9]+' "$out"; then
    p=$(grep -oE '^# pass [0-9]+' "$out" | awk '{s+=$3} END {print s+0}')
    f=$(grep -oE '^# fail [0-9]+' "$out" | awk '{s+=$3} END {print s+0}')
  else
    p=$(grep -oE 'test result: (ok|FAILED)\. [0-9]+ passed; [0-9]+ failed' "$out" | awk '{s+=$4} END {print s+0}')
    f=$(grep -oE 'test result: (ok|FAILED)\. [0-9]+ passed; [0-9]+ failed' "$out" | awk '{s+=$6} END {print s+0}')
  fi
  echo "${p:-0} ${f:-0}"
}
step() {
  local name="$1"; shift
  echo "== $name" | tee -a "$log"
  local t0=$SECONDS out
  out=$(mktemp)
  if "$@" 2>&1 | tee -a "$log" "$out"; then
    echo "== $name: ok ($((SECONDS - t0)) s)" | tee -a "$log"
  else
    echo "== $name: FAILED ($((SECONDS - t0)) s)" | tee -a "$log"
    status=1
    echo "FAILED" >>"$out"
  fi
  read -r p f < <(tier_counts "$out")
  # A tier that failed without a failing test (a build, a lint) counts as one failure.
  grep -q '^FAILED$' "$out" && [ "$f" = 0 ] && f=1
  printf '%s\t%s\t%s\t%s\n' "$name" "$p" "$f" "$((SECONDS - t0))" >>"$counts"
  rm -f "$out"
}
step "rustfmt" cargo fmt --all -- --check
step "clippy (host)" cargo clippy --workspace --all-targets --features cspace-wasm/bench -q -- -D warnings
step "clippy (wasm32)" cargo clippy -p cspace-wasm -p cspace --target wasm32-unknown-unknown -q -- -D warnings
step "native tests (debug)" cargo test --workspace --tests -q
step "chapter contract (release)" cargo test --release -p cspace --test chapter_contract -q
step "hostile-cost sweep (the release command)" bash -c "cargo build --release -p cspace-cli -q && node tests/cost/sweep.mjs target/release/cspace"
step "no_std build (thumbv7em-none-eabihf)" cargo build -p cspace --no-default-features --target thumbv7em-none-eabihf -q
step "release site" bash scripts/build.sh
step "TypeScript consumer (tsc --strict)" node tests/types/check.mjs
step "mdBook example (dist/book)" bash scripts/book.sh
step "Python package, its environment and the JupyterLite site" bash scripts/lite.sh
# The wasm test binaries are optimized without the product's fat LTO: each binary links in seconds instead of a
# minute (the tier took 4 min; the product's LTO wasm is what the end-to-end tiers test).
export CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16
step "wasm tests under node" bash -c "cd crates/cspace-wasm && wasm-pack test --node --release"
step "wasm tests in headless Chromium" bash -c "cd crates/cspace-wasm && wasm-pack test --headless --chrome --release"
step "wasm tests in headless Firefox" bash -c "cd crates/cspace-wasm && wasm-pack test --headless --firefox --release"
unset CARGO_PROFILE_RELEASE_LTO CARGO_PROFILE_RELEASE_CODEGEN_UNITS
step "JS unit tests" node --test tests/js
# The end-to-end tiers compare with the native command; the debug build the native tests made is fast enough.
export CSPACE_CLI=target/debug/cspace
step "cspace command (debug)" cargo build -p cspace-cli -q
step "end-to-end (Chromium)" node tests/e2e/run.mjs dist
step "end-to-end (Firefox ESR, WebKitGTK)" node tests/webdriver/run.mjs dist
step "notebook (Python, nbclient, JupyterLab in Chromium)" node tests/notebook/run.mjs "${CSPACE_VENV:-$HOME/.cache/cspace/venv}"
echo
column -t -s $'\t' "$counts" 2>/dev/null || cat "$counts"
passed=$(awk -F'\t' 'NR > 1 {s+=$2} END {print s+0}' "$counts")
failed=$(awk -F'\t' 'NR > 1 {s+=$3} END {print s+0}' "$counts")
echo
echo "all tiers: $passed passed, $failed failed"
echo "$passed passed, $failed failed"
exit $status
