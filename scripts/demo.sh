#!/usr/bin/env bash
# The main job: install what is missing, build, and render the built-in CT head phantom in
# composite, MIP and MinIP to PNG (medvis-output/), printing the frame times. Extra arguments
# go to MedVisRenderPhantom (e.g. --size 512x512 --phantom-size 128).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
build=${MEDVIS_BUILD_DIR:-$here/build}
# No X server: with DISPLAY unset the program renders through MedVis' EGL window.
exec env -u DISPLAY "$build/bin/MedVisRenderPhantom" --out "$here/medvis-output" "$@"
