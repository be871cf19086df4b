#!/usr/bin/env bash
# npm run notebook: the Python package and its environment (scripts/python.sh), then JupyterLab on 127.0.0.1 with
# the example notebook (examples/jupyter/lab.ipynb); JupyterLab prints the URL to open.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=$(bash scripts/python.sh | tail -1)
root=()
[ "$(id -u)" = 0 ] && root=(--allow-root)
exec "$venv/bin/jupyter-lab" --no-browser --ServerApp.ip=127.0.0.1 "${root[@]}" --ServerApp.root_dir=examples/jupyter
