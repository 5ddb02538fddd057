#!/usr/bin/env bash
# Where the N-rank pieces' difference from 1 rank comes from (a measurement, not a test):
# writes bench/results/paraview-pieces.md (bench/paraview_pieces.py says what each column is).
#   MEDVIS_BUILD_DIR=<build> bench/paraview_pieces.sh
# Needs what the plugin's ctests need (scripts/install-deps.sh) and the plugin built by them
# (<build>/paraview-plugin: ctest -R MedVis.ParaView.Build), for the second table the CT reduced
# to a .vti (ctest -R MedVis.ParaView.CT) and the CT's DICOM series (MEDVIS_DICOM_DATA, as
# bench/paraview.sh). 9 pvbatch runs for the first table, 3 for the second: about 6 minutes on 2 cores.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
plugin=$build/paraview-plugin/lib/paraview-5.11/plugins/MedVisVolume
if [ ! -f "$plugin/MedVisVolume.so" ]; then
  echo "paraview_pieces: no plugin in $plugin (build it: ctest -R MedVis.ParaView.Build)" >&2
  exit 1
fi
export PV_PLUGIN_PATH=$plugin
exec env -u DISPLAY "$here/Testing/run_with_xvfb.py" -- /usr/bin/python3 "$here/bench/paraview_pieces.py" \
  --workdir "$build/Testing/Temporary/paraview-pieces" \
  --ct-file "$build/Testing/Temporary/paraview/ct-wholebody-4x4x2.vti" \
  --dicom-dir "${MEDVIS_DICOM_DATA:-$here/../shared/data}/ct-wholebody-tcga-thca" "$@"
