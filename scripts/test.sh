#!/usr/bin/env bash
# The whole test suite, headless: install what is missing, build, run ctest with DISPLAY unset.
# Every render window is then MedVis' EGL window (no X server); the few tests that need X (the Qt
# viewer, the X-equals-EGL proofs) start an Xvfb of their own (Testing/run_with_xvfb.py).
# docs/HEADLESS.md says why the suite no longer runs inside one xvfb-run.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
# --sanitize: ASan + UBSan in build-sanitize/ instead (scripts/test-sanitize.sh).
if [ "${1:-}" = "--sanitize" ]; then
  shift
  exec "$here/scripts/test-sanitize.sh" "$@"
fi
# --vtk 9.5: the suite against pip's VTK 9.5.0 in build-vtk95/ instead (scripts/test-vtk95.sh).
if [ "${1:-}" = "--vtk" ]; then
  [ "${2:-}" = "9.5" ] || { echo "usage: $0 --vtk 9.5 [ctest arguments]" >&2; exit 2; }
  shift 2
  exec "$here/scripts/test-vtk95.sh" "$@"
fi
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
build=${MEDVIS_BUILD_DIR:-$here/build}
cd "$build"
# ctest starts the costliest tests first only when it knows their times: seed a fresh tree with
# the times of a full run (Testing/ctest-costs.txt, scripts/update-test-costs.sh); ctest then
# keeps its own record up to date.
if [ ! -f Testing/Temporary/CTestCostData.txt ] && [ -f "$here/Testing/ctest-costs.txt" ]; then
  mkdir -p Testing/Temporary
  cp "$here/Testing/ctest-costs.txt" Testing/Temporary/CTestCostData.txt
fi
status=0
env -u DISPLAY -u XAUTHORITY -u WAYLAND_DISPLAY ctest --output-on-failure -j "$(nproc)" "$@" || status=$?
# The VTK 9.5 leg (issue 18) follows only where the flag file .ci/vtk95 exists. It is not
# committed: the leg builds DCMTK and the project twice more and does not fit CI's time on 2
# cores (bench/results/vtk95-leg.md), so CI (.ci/run, this script) runs it only when asked.
if [ "$status" -eq 0 ] && [ -f "$here/.ci/vtk95" ]; then
  "$here/scripts/test-vtk95.sh" "$@" || status=$?
fi
exit "$status"
