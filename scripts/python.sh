#!/usr/bin/env bash
# The Python package (python/): its one pure wheel and the environment its tests run in; idempotent, and prints the
# environment's folder. Writes python/src/cspace_widgets/static/: the notebook front end (web/anywidget.js with the
# elements and the wasm glue, bundled into one module: anywidget inlines it, so it cannot import its siblings), the
# stylesheet in one file, the release wasm (which the attribute check runs too, in wasmtime) and the interface
# table. Builds target/python/cspace_widgets-VERSION-py3-none-any.whl from it, then a virtual environment
# (CSPACE_VENV, default ~/.cache/cspace/venv) with the pinned python/requirements-test.txt (and the JupyterLite
# site's wheels of python/requirements-lite.txt in ~/.cache/cspace/lite-wheels), made again only when one of
# the two files changes, with the wheel installed into it. The wheels the package depends on are kept in
# ~/.cache/cspace/wheels (CSPACE_WHEELS) too, so that a fresh environment installs it offline (tests/notebook).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${TOOLS_ROOT:-$HOME/.cargo}/bin:$PWD/node_modules/.bin:$PATH"
[ -f dist/cspace-widgets.js ] || bash scripts/build.sh
static=python/src/cspace_widgets/static
rm -rf "$static"
mkdir -p "$static"
esbuild dist/anywidget.js --bundle --format=esm --log-level=warning --outfile="$static/cspace_anywidget.js"
# anywidget puts the CSS in a <style>, where the stylesheet's @import of the palette would not resolve.
{ cat dist/cspace-palette.css; grep -v '^@import' dist/cspace-widgets.css; } >"$static/cspace-widgets.css"
cp dist/pkg/cspace_wasm_bg.wasm "$static/"
node -e "import('./web/interface.js').then(({ ELEMENTS }) => console.log(JSON.stringify(ELEMENTS, null, 1)))" >"$static/elements.json"

venv="${CSPACE_VENV:-$HOME/.cache/cspace/venv}"
wheels="${CSPACE_WHEELS:-$HOME/.cache/cspace/wheels}"
lite_wheels="${CSPACE_LITE_WHEELS:-$HOME/.cache/cspace/lite-wheels}"
if ! cat python/requirements-test.txt python/requirements-lite.txt | cmp -s - "$venv/.requirements" 2>/dev/null \
   || [ ! -d "$wheels" ] || [ ! -d "$lite_wheels" ]; then
  echo "[python] a virtual environment in $venv: JupyterLab, JupyterLite, anywidget, wasmtime, nbclient (about a minute)" >&2
  rm -rf "$venv" "$wheels" "$lite_wheels"
  python3 -m venv "$venv" || { echo "[python] python3 -m venv failed: a Python 3.9+ with its venv module is needed (Debian: python3-venv)" >&2; exit 1; }
  "$venv/bin/pip" install -q --disable-pip-version-check -r python/requirements-test.txt
  # The package's own dependencies (anywidget, wasmtime and theirs), as wheels for an offline install.
  grep -E '^(anywidget|wasmtime)==' python/requirements-test.txt >"$venv/.runtime"
  "$venv/bin/pip" download -q --disable-pip-version-check -d "$wheels" -r "$venv/.runtime"
  # The JupyterLite site's packages (scripts/lite.sh): pure wheels for Pyodide's Python, whatever this one is.
  "$venv/bin/pip" download -q --disable-pip-version-check --no-deps --only-binary=:all: --platform any \
    --python-version 3.14 --implementation py -d "$lite_wheels" -r python/requirements-lite.txt
  cat python/requirements-test.txt python/requirements-lite.txt >"$venv/.requirements"
fi
rm -rf target/python
"$venv/bin/pip" wheel -q --disable-pip-version-check --no-deps --no-build-isolation -w target/python ./python >/dev/null
rm -rf python/build python/src/*.egg-info
"$venv/bin/pip" install -q --disable-pip-version-check --no-deps --force-reinstall target/python/cspace_widgets-*.whl >/dev/null
echo "$venv"
