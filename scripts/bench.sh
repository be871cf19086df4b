#!/usr/bin/env bash
# npm run bench: the native benchmark, then the same kernels in wasm under node with a summary line, then the frame
# benchmark in Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f dist/pkg/cspace_wasm_bg.wasm ] || bash scripts/build.sh
export PATH="${TOOLS_ROOT:-$HOME/.cargo}/bin:$PWD/node_modules/.bin:$PATH"
# The kernels live behind the `bench` feature (the product's wasm leaves them out): a release wasm with them.
wasm-pack build crates/cspace-wasm --target web --release --no-opt --no-pack --no-typescript --out-dir ../../target/pkg-bench \
  -- --features bench >/dev/null 2>target/wasm-pack-bench.log || { cat target/wasm-pack-bench.log >&2; exit 1; }
node_modules/.bin/wasm-opt -O3 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
  target/pkg-bench/cspace_wasm_bg.wasm -o target/pkg-bench/cspace_wasm_bg.wasm
cargo bench -q -p cspace-wasm --features bench --bench raster 2>/dev/null | tee target/bench-native.jsonl
node scripts/bench.mjs target/bench-native.jsonl
# Frames, not events (issue 34): every handle dragged with real input, one move a frame, deferred work and Long
# Animation Frames counted for 500 ms after; the page load's longest task and time to ready; ×1 and ×4.
node scripts/bench-frames.mjs dist 40
