#!/usr/bin/env bash
# Idempotent set-up: installs only what this machine lacks, so it is cheap (about a second) on a ready machine.
#   rustup targets (wasm32 for the widgets, thumbv7em-none-eabihf to prove the core is no_std),
#   Debian's chromium + chromedriver, firefox-esr, webkit2gtk-driver and xvfb (browser tests in three engines),
#   wasm-bindgen-cli at the version Cargo.lock pins, wasm-pack, geckodriver, mdBook (the book example), and the npm dev dependencies
#   (wasm-opt from npm `binaryen`, playwright-core, axe-core).
# Never installs Debian's binaryen: its wasm-opt 108 corrupts wasm-bindgen 0.2.130 output.
set -euo pipefail
cd "$(dirname "$0")/.."

WASM_PACK_VERSION="${WASM_PACK_VERSION:-0.15.1}"
TOOLS_ROOT="${TOOLS_ROOT:-$HOME/.cargo}"
NEED_BROWSER="${NEED_BROWSER:-1}"
NEED_MDBOOK="${NEED_MDBOOK:-1}"
export PATH="$TOOLS_ROOT/bin:$PATH"
log() { printf '[setup] %s\n' "$*" >&2; }
version_of() { "$1" --version 2>/dev/null | head -1 | awk '{print $2}'; }

# The wasm-bindgen CLI must equal the crate version in Cargo.lock exactly.
WASM_BINDGEN_VERSION=$(awk '/^name = "wasm-bindgen"$/{getline; gsub(/version = |"/,""); print; exit}' Cargo.lock 2>/dev/null || true)
WASM_BINDGEN_VERSION="${WASM_BINDGEN_VERSION:-0.2.130}"

for target in wasm32-unknown-unknown thumbv7em-none-eabihf; do
  if ! rustup target list --installed 2>/dev/null | grep -qx "$target"; then
    log "rustup target add $target"
    rustup target add "$target"
  fi
done

if ! rustup component list --installed 2>/dev/null | grep -q '^clippy'; then rustup component add clippy rustfmt; fi

# Browsers: Chromium (Playwright and wasm tests), Firefox ESR and WebKitGTK under Xvfb (WebDriver). apt runs in the
# background while the cargo installs below compile; it is waited for at the end.
APT_PID=
if [ "$NEED_BROWSER" = 1 ]; then
  need=()
  command -v chromium >/dev/null 2>&1 || need+=(chromium)
  command -v chromedriver >/dev/null 2>&1 || need+=(chromium-driver)
  command -v firefox-esr >/dev/null 2>&1 || need+=(firefox-esr)
  command -v WebKitWebDriver >/dev/null 2>&1 || need+=(webkit2gtk-driver)
  command -v xvfb-run >/dev/null 2>&1 || need+=(xvfb xauth)
  if [ ${#need[@]} -gt 0 ]; then
    log "apt-get install ${need[*]} (about a minute, in the background)"
    ( apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" fonts-dejavu-core >/dev/null ) \
      >"${TMPDIR:-/tmp}/cspace-apt.log" 2>&1 &
    APT_PID=$!
  fi
fi

if [ "$(version_of wasm-bindgen)" != "$WASM_BINDGEN_VERSION" ] \
   || [ "$(version_of wasm-bindgen-test-runner)" != "$WASM_BINDGEN_VERSION" ]; then
  log "cargo install wasm-bindgen-cli $WASM_BINDGEN_VERSION (about 3 minutes)"
  # --locked fails on this registry mirror (webpki-roots); the unlocked install works.
  cargo install --locked --force --root "$TOOLS_ROOT" wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" 2>/dev/null \
    || cargo install --force --root "$TOOLS_ROOT" wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
fi

if [ "$(version_of wasm-pack)" != "$WASM_PACK_VERSION" ]; then
  log "cargo install wasm-pack $WASM_PACK_VERSION (about 2 minutes)"
  cargo install --locked --force --root "$TOOLS_ROOT" wasm-pack --version "$WASM_PACK_VERSION"
fi

GECKODRIVER_VERSION="${GECKODRIVER_VERSION:-0.37.1}"
if [ "$NEED_BROWSER" = 1 ] && [ "$(version_of geckodriver)" != "$GECKODRIVER_VERSION" ]; then
  log "cargo install geckodriver $GECKODRIVER_VERSION (about 3 minutes)"
  cargo install --locked --force --root "$TOOLS_ROOT" geckodriver --version "$GECKODRIVER_VERSION" 2>/dev/null \
    || cargo install --force --root "$TOOLS_ROOT" geckodriver --version "$GECKODRIVER_VERSION"
fi

# mdBook for the book example (npm run book): only the search feature; the book is served by the project's server,
# so mdBook's own server and file watcher (two thirds of its build time) are left out.
MDBOOK_VERSION="${MDBOOK_VERSION:-0.4.52}"
if [ "$NEED_MDBOOK" = 1 ] && [ "$(mdbook --version 2>/dev/null | awk '{print $2}')" != "v$MDBOOK_VERSION" ]; then
  log "cargo install mdbook $MDBOOK_VERSION (about 2 minutes)"
  cargo install --locked --force --root "$TOOLS_ROOT" mdbook --version "$MDBOOK_VERSION" --no-default-features --features search
fi

if [ -f package.json ]; then
  if [ ! -d node_modules ] || ! npm ls --depth=0 >/dev/null 2>&1; then
    log "npm ci"
    export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
    if [ -f package-lock.json ]; then npm ci --no-audit --no-fund >/dev/null; else npm install --no-audit --no-fund >/dev/null; fi
  fi
fi
if [ -n "$APT_PID" ]; then
  wait "$APT_PID" || { cat "${TMPDIR:-/tmp}/cspace-apt.log" >&2; rm -f "${TMPDIR:-/tmp}/cspace-apt.log"; log "apt-get failed"; exit 1; }
  rm -f "${TMPDIR:-/tmp}/cspace-apt.log"
fi
log "ready in ${SECONDS}s (wasm-bindgen $(version_of wasm-bindgen), wasm-pack $(version_of wasm-pack), geckodriver $(version_of geckodriver), mdbook $(version_of mdbook))"
