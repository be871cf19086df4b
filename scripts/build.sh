#!/usr/bin/env bash
# Builds the static site into dist/: the chapter page, the guide, cspace-widgets.js and the release .wasm.
# Relative paths only, so dist/ works from any static file server. Usage: scripts/build.sh [--dev]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="${TOOLS_ROOT:-$HOME/.cargo}/bin:$PWD/node_modules/.bin:$PATH"
mode=--release
[ "${1:-}" = "--dev" ] && mode=--dev
out=target/pkg
mkdir -p target
wasm-pack build crates/cspace-wasm --target web $mode --no-opt --no-pack --no-typescript --out-dir ../../$out >/dev/null 2>target/wasm-pack.log \
  || { cat target/wasm-pack.log >&2; exit 1; }
if [ "$mode" = --release ]; then
  node_modules/.bin/wasm-opt -O3 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
    "$out/cspace_wasm_bg.wasm" -o "$out/cspace_wasm_bg.wasm"
fi
rm -rf dist
mkdir -p dist/pkg
cp www/*.html www/*.css www/*.svg www/*.js dist/
# The chapter's TeX becomes MathML (no script, font or style sheet at run time).
node scripts/math.mjs www/index.html dist/index.html >/dev/null
mkdir -p dist/authors && cp www/authors/*.html dist/authors/
cp web/*.js web/*.css dist/
cp "$out/cspace_wasm.js" "$out/cspace_wasm_bg.wasm" dist/pkg/
node scripts/hash-assets.mjs dist >/dev/null
node scripts/guide-tables.mjs dist/embed.html >/dev/null
raw=$(stat -c %s dist/pkg/cspace_wasm_bg.wasm)
gz=$(gzip -9 -c dist/pkg/cspace_wasm_bg.wasm | wc -c)
echo "[build] dist/ ready: cspace_wasm_bg.wasm $raw bytes raw, $gz bytes gzip" >&2
