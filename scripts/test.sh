#!/usr/bin/env bash
# npm test: installs what is missing, then runs every test of every layer — what CI runs (.ci/run calls this).
#   formatting and lints; native tests (debug, and the chapter contract again in release); the no_std build;
#   the release site; wasm-bindgen tests under node and in headless Chromium and Firefox; JS unit tests; end-to-end
#   tests in Chromium (Playwright) and in Firefox ESR and WebKitGTK (W3C WebDriver).
# Ends with one "N passed, N failed" line summing every runner.
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh || exit 1
export PATH="${TOOLS_ROOT:-$HOME/.cargo}/bin:$PWD/node_modules/.bin:$PATH"
log=target/test-log.txt
mkdir -p target
: >"$log"
status=0
step() {
  local name="$1"; shift
  echo "== $name" | tee -a "$log"
  local t0=$SECONDS
  if "$@" 2>&1 | tee -a "$log"; then
    echo "== $name: ok ($((SECONDS - t0)) s)" | tee -a "$log"
  else
    echo "== $name: FAILED ($((SECONDS - t0)) s)" | tee -a "$log"
    status=1
  fi
}
step "rustfmt" cargo fmt --all -- --check
step "clippy (host)" cargo clippy --workspace --all-targets -q -- -D warnings
step "clippy (wasm32)" cargo clippy -p cspace-wasm -p cspace --target wasm32-unknown-unknown -q -- -D warnings
step "native tests (debug)" cargo test --workspace --tests -q
step "chapter contract (release)" cargo test --release -p cspace --test chapter_contract -q
step "no_std build (thumbv7em-none-eabihf)" cargo build -p cspace --no-default-features --target thumbv7em-none-eabihf -q
step "release site" bash scripts/build.sh
step "wasm tests under node" bash -c "cd crates/cspace-wasm && wasm-pack test --node --release"
step "wasm tests in headless Chromium" bash -c "cd crates/cspace-wasm && wasm-pack test --headless --chrome --release"
step "wasm tests in headless Firefox" bash -c "cd crates/cspace-wasm && wasm-pack test --headless --firefox --release"
step "JS unit tests" node --test tests/js
# The end-to-end tiers compare with the native command; the debug build the native tests made is fast enough.
export CSPACE_CLI=target/debug/cspace
step "cspace command (debug)" cargo build -p cspace-cli -q
step "end-to-end (Chromium)" node tests/e2e/run.mjs dist
step "end-to-end (Firefox ESR, WebKitGTK)" node tests/webdriver/run.mjs dist
passed=$(grep -hoE '(test result: (ok|FAILED)\. )?[0-9]+ passed' "$log" | grep -oE '[0-9]+ passed' | awk '{s+=$1} END {print s+0}')
failed=$(grep -hoE '[0-9]+ failed' "$log" | awk '{s+=$1} END {print s+0}')
# The e2e runner prints its total twice (its own line and the plain one); count it once.
# node --test reports "# pass N" and "# fail N".
passed=$((passed + $(grep -oE '^# pass [0-9]+' "$log" | awk '{s+=$3} END {print s+0}')))
failed=$((failed + $(grep -oE '^# fail [0-9]+' "$log" | awk '{s+=$3} END {print s+0}')))
for runner in e2e webdriver; do
  p=$(grep -oE "^$runner: [0-9]+ passed" "$log" | grep -oE '[0-9]+' | head -1)
  f=$(grep -oE "^$runner: [0-9]+ passed, [0-9]+ failed" "$log" | grep -oE '[0-9]+ failed' | grep -oE '[0-9]+' | head -1)
  passed=$((passed - ${p:-0})); failed=$((failed - ${f:-0}))
done
steps_failed=$(grep -c ': FAILED (' "$log")
[ "$status" = 0 ] || failed=$((failed > 0 ? failed : steps_failed))
echo
echo "all tiers: $passed passed, $failed failed"
echo "$passed passed, $failed failed"
exit $status
