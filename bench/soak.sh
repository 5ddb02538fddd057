#!/usr/bin/env bash
# Full soak of vtkMedVisRaycastMapper (not a ctest; ctest runs the 300-frame MedVis.Soak): builds
# MedVisSoak in a MedVis build tree, runs it headless (DISPLAY unset: the EGL window) at low
# priority and writes bench/results/soak.md. It exits with the soak's status (1 on any violation).
#   MEDVIS_BUILD_DIR=<build> bench/soak.sh [frames (10000)] [seed (1)] [min-size (64)] [max-size (128)]
# On 2 loaded llvmpipe cores 10,000 frames take most of an hour; the log goes to <build>/soak.log.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
frames=${1:-10000}
seed=${2:-1}
min_size=${3:-64}
max_size=${4:-128}
cmake --build "$build" --target MedVisSoak >/dev/null
mkdir -p "$here/bench/results"
set +e
env -u DISPLAY nice -n 10 "$build/bin/MedVisSoak" --frames "$frames" --seed "$seed" \
  --min-size "$min_size" --max-size "$max_size" --progress 500 \
  --report "$here/bench/results/soak.md" 2>&1 | tee "$build/soak.log"
status=${PIPESTATUS[0]}
set -e
echo "soak.sh: MedVisSoak exited with $status; report: bench/results/soak.md"
exit "$status"
