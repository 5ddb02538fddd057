#!/usr/bin/env bash
# The ParaView plugin's N-rank pictures against their references (a measurement, not a test):
# writes bench/results/paraview-parity.md (bench/paraview_parity.py says what each row compares).
#   MEDVIS_BUILD_DIR=<build> bench/paraview_parity.sh
# Needs what the plugin's ctests need (scripts/install-deps.sh) and the plugin built by them
# (<build>/paraview-plugin: ctest -R MedVis.ParaView.Build). About 20 pvbatch runs.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
plugin=$build/paraview-plugin/lib/paraview-5.11/plugins/MedVisVolume
if [ ! -f "$plugin/MedVisVolume.so" ]; then
  echo "paraview_parity: no plugin in $plugin (build it: ctest -R MedVis.ParaView.Build)" >&2
  exit 1
fi
export PV_PLUGIN_PATH=$plugin
exec env -u DISPLAY "$here/Testing/run_with_xvfb.py" -- /usr/bin/python3 "$here/bench/paraview_parity.py" \
  --workdir "$build/Testing/Temporary/paraview-parity" "$@"
