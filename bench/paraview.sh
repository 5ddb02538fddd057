#!/usr/bin/env bash
# Issue 17's ParaView benchmark: "MedVis Volume" in pvbatch on 1, 2 and 4 ranks, the whole-body CT
# (full resolution) and the CT tiled 4x along z, composite and MIP at 400 x 400: frame time, first
# frame and every rank's peak memory. Writes bench/results/paraview.csv and paraview.md
# (bench/paraview_bench.py says what each column is).
#   MEDVIS_BUILD_DIR=<build> bench/paraview.sh [paraview_bench.py options]
# Needs what the plugin's ctests need (scripts/install-deps.sh), the standalone build (its DICOM
# reader makes the data) and the plugin built by the ctests (ctest -R MedVis.ParaView.Build).
# The data (2.4 GB: the CT and the tiled CT as .vti and as .pvti pieces for 2 and 4 ranks) go into
# <build>/bench-paraview, made once. Run it on a quiet machine: the times are wall clocks.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
series=${MEDVIS_DICOM_DATA:-$here/../shared/data}/ct-wholebody-tcga-thca
plugin=$build/paraview-plugin/lib/paraview-5.11/plugins/MedVisVolume
if [ ! -f "$plugin/MedVisVolume.so" ]; then
  echo "paraview-bench: no plugin in $plugin (build it: ctest -R MedVis.ParaView.Build)" >&2
  exit 1
fi
data=$build/bench-paraview
PYTHONPATH="$build/lib/python3/dist-packages" /usr/bin/python3 "$here/bench/paraview_bench_data.py" \
  --series "$series" --outdir "$data"
export PV_PLUGIN_PATH=$plugin
export PYTHONPATH=${MEDVIS_PARAVIEW_PYTHON_PREFIX:-/opt/medvis-paraview}/usr/lib/python3/dist-packages
# /usr/bin/python3 itself imports nothing from there (the driver uses no VTK).
exec env -u DISPLAY "$here/Testing/run_with_xvfb.py" -- /usr/bin/python3 "$here/bench/paraview_bench.py" \
  --data "$data" --workdir "$data/runs" --series "$series" "$@"
