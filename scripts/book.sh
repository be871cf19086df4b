#!/usr/bin/env bash
# npm run book: the mdBook example (examples/mdbook) built into dist/book/ with the widgets of the release site.
#   mdBook itself comes from scripts/setup.sh (cargo install at a pinned version, about a second when it is there);
#   the site is built first unless dist/ already holds it (npm test builds it once for every tier). Prints the
#   book's folder.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${TOOLS_ROOT:-$HOME/.cargo}/bin:$PATH"
bash scripts/setup.sh
[ -f dist/cspace-widgets.js ] || bash scripts/build.sh
book=examples/mdbook
widgets=$book/src/cspace
# The elements, the stylesheets and the content-hashed wasm and glue that dist/wasm.js loads: nothing else.
rm -rf "$widgets"
mkdir -p "$widgets/pkg"
for f in web/*.js web/*.css; do cp "dist/$(basename "$f")" "$widgets/"; done
cp dist/pkg/cspace_wasm.*.js dist/pkg/cspace_wasm_bg.*.wasm "$widgets/pkg/"
rm -rf dist/book
mdbook build "$book" --dest-dir "$PWD/dist/book" >/dev/null 2>target/mdbook.log || { cat target/mdbook.log >&2; exit 1; }
echo dist/book
