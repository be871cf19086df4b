#!/usr/bin/env bash
# npm run bench: the native benchmark, then the same kernels in wasm under node, then one summary line.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f dist/pkg/cspace_wasm_bg.wasm ] || bash scripts/build.sh
cargo bench -q -p cspace-wasm --bench raster 2>/dev/null | tee target/bench-native.jsonl
node scripts/bench.mjs target/bench-native.jsonl
