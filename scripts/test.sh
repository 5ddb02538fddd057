#!/usr/bin/env bash
# The whole test suite, headless: install what is missing, build, run ctest under Xvfb.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
# --sanitize: ASan + UBSan in build-sanitize/ instead (scripts/test-sanitize.sh).
if [ "${1:-}" = "--sanitize" ]; then
  shift
  exec "$here/scripts/test-sanitize.sh" "$@"
fi
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
build=${MEDVIS_BUILD_DIR:-$here/build}
cd "$build"
xvfb-run -a -s '-screen 0 1280x1024x24' ctest --output-on-failure -j "$(nproc)" "$@"
