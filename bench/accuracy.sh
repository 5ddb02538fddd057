#!/usr/bin/env bash
# Accuracy report (not a test): runs the stress suite and the VTK parity comparison with their
# report options and writes bench/results/stress.{md,csv} and bench/results/parity.md.
#   MEDVIS_BUILD_DIR=<build> bench/accuracy.sh
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
results="$here/bench/results"
mkdir -p "$results"
driver="$build/bin/MedVisVolumeRaycastCxxTests"
run() { xvfb-run -a -s '-noreset -screen 0 1280x1024x24' "$driver" "$@" -T "$build/Testing/Temporary"; }
run TestMedVisStress -report "$results/stress.md" -csv "$results/stress.csv" | grep -E "case|FAIL" || true
run TestMedVisParityVTK -data "$here/../shared/data" -report "$results/parity.md" | tail -1
echo "wrote $results/stress.md, $results/stress.csv, $results/parity.md"
