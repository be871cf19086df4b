#!/usr/bin/env bash
# npm start: install what is missing, build the release site, serve it on 127.0.0.1 (PORT, default 8080).
set -euo pipefail
cd "$(dirname "$0")/.."
# The page needs no mdBook (npm test and npm run book install it).
NEED_MDBOOK=0 bash scripts/build.sh
exec node scripts/serve.mjs dist --port "${PORT:-8080}"
