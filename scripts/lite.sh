#!/usr/bin/env bash
# The JupyterLite site (issue 32.3): JupyterLab and a Python kernel that both run in the browser, with the example
# notebook and the package's one pure wheel, built into target/lite/site/ (a static folder: serve it from any host).
# It needs no network, when it is built or when it runs:
#   - Pyodide's core from npm's `pyodide` (the version jupyterlite-pyodide-kernel loads), in static/pyodide/, with
#     a lock file that lists only the two packages Pyodide's loader installs itself (micropip and packaging);
#   - every other package the kernel installs (IPython, jedi, comm and theirs; anywidget and ipywidgets; this
#     package) as pure wheels in pypi/, which piplite installs from, with PyPI turned off;
#   - the notebook is examples/jupyter/lab.ipynb after a first cell that installs the package (`%pip install`).
# scripts/python.sh makes the wheel, the virtual environment with jupyterlite-core and the wheels (python/
# requirements-lite.txt). Prints the site's folder.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${TOOLS_ROOT:-$HOME/.cargo}/bin:$PWD/node_modules/.bin:$PATH"
venv=$(bash scripts/python.sh | tail -1)
lite_wheels="${CSPACE_LITE_WHEELS:-$HOME/.cache/cspace/lite-wheels}"
src=target/lite/src
site=target/lite/site
rm -rf target/lite
mkdir -p "$src/static/pyodide" "$src/pypi" "$src/files"

pyodide=node_modules/pyodide
cp "$pyodide"/{pyodide.mjs,pyodide.js,pyodide.asm.mjs,pyodide.asm.wasm,python_stdlib.zip,package.json} "$src/static/pyodide/"
cp "$lite_wheels"/micropip-*.whl "$lite_wheels"/packaging-*.whl "$src/static/pyodide/"
find "$lite_wheels" -name '*.whl' ! -name 'micropip-*' ! -name 'packaging-*' -exec cp {} "$src/pypi/" \;
cp target/python/cspace_widgets-*-py3-none-any.whl "$src/pypi/"
node scripts/lite-files.mjs "$pyodide/pyodide-lock.json" "$src"

# In target/lite, because the build keeps its record of what is done (.jupyterlite.doit.db) in the folder it runs
# in; an old record skips steps whose output is gone (the local Pyodide's pyodideUrl among them).
( cd target/lite && "$venv/bin/jupyter-lite" build --lite-dir src --output-dir site >build.log 2>&1 ) \
  || { tail -30 target/lite/build.log >&2; echo "[lite] jupyter lite build failed (target/lite/build.log)" >&2; exit 1; }
echo "$site"
