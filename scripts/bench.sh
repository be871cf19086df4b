#!/usr/bin/env bash
# npm run bench: the native benchmark, then the same kernels in wasm under node with a summary line, then the drag
# benchmark in Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f dist/pkg/cspace_wasm_bg.wasm ] || bash scripts/build.sh
cargo bench -q -p cspace-wasm --bench raster 2>/dev/null | tee target/bench-native.jsonl
node scripts/bench.mjs target/bench-native.jsonl
# Every widget's main drag at 360 px, CPU ×1 and ×4 in Chromium (issue 12): one JSON line per handle and a summary.
node scripts/bench-drag.mjs dist 120
