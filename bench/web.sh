#!/usr/bin/env bash
# medvis-web in headless chromium on the shared CT (bench/web.py): writes bench/results/web.md.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
venv=${MEDVIS_WEB_VENV:-$here/build-web-venv}
export PYTHONPATH="$build/lib/python3/dist-packages"
export MEDVIS_WEB_DATA=${MEDVIS_DATA_DIR:-$here/../shared/data}
export MEDVIS_WEB_OUTPUT=$build/Testing/Temporary/medvis-web-bench
exec env -u DISPLAY "$venv/bin/python" "$here/bench/web.py" "$@"
