#!/usr/bin/env bash
# Run time against error (not a test): vtkMedVisRaycastMapper, vtkGPUVolumeRayCastMapper and
# vtkFixedPointVolumeRayCastMapper on the same scenes, properties and cameras, in one run on one
# machine. Writes bench/results/perf.csv, perf.md and perf_time_vs_error.png (bench/perf_report.py).
#   MEDVIS_BUILD_DIR=<build> bench/perf.sh [ct|paper|all]      (default: all)
# Environment knobs (defaults in brackets): FRAMES [5] timed frames per step, SIZE [812] frame
# size, REF_SIZE [406] size of the error images, OURS_STEPS [0.5,1,2,4], GPU_STEPS [0.5,1,2],
# CPU_STEPS [0.5,1,2,4] (in smallest voxel spacings), DATA [../shared/data], APPEND [0]: 1 adds
# to perf.csv instead of starting it afresh (to run the sets separately, e.g. the paper sizes
# with fewer steps; the report is always made from the whole file), MODES [composite mip minip,
# plus shaded and iso on ct and phantom256].
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
set_name=${1:-all}
frames=${FRAMES:-5}
size=${SIZE:-812}
ref_size=${REF_SIZE:-406}
ours_steps=${OURS_STEPS:-0.5,1,2,4}
gpu_steps=${GPU_STEPS:-0.5,1,2}
cpu_steps=${CPU_STEPS:-0.5,1,2,4}
data=${DATA:-$here/../shared/data}

# The plot needs matplotlib (a benchmark dependency, not a build or test one).
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  apt-get install -y -q python3-matplotlib >/dev/null
fi
bench_build="$build/bench"
cmake -S "$here/bench" -B "$bench_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DMedVis_DIR="$build/lib/cmake/MedVis" >/dev/null
cmake --build "$bench_build" --target perf >/dev/null
exe="$bench_build/perf"
export LD_LIBRARY_PATH="$build/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
cache="$bench_build/refcache"
mkdir -p "$cache" "$here/bench/results"
csv="$here/bench/results/perf.csv"
log="$bench_build/perf.log"
if [[ "${APPEND:-0}" != 1 || ! -s "$csv" ]]; then
  "$exe" --header >"$csv"
fi
: >"$log"

case "$set_name" in
  ct) scenes="ct" ;;
  paper) scenes="phantom128 phantom256 phantom512x128 phantom512x256 phantom512x460" ;;
  paper-large) scenes="phantom512x128 phantom512x256 phantom512x460" ;;
  all) scenes="ct phantom128 phantom256 phantom512x128 phantom512x256 phantom512x460" ;;
  *) echo "perf.sh: unknown set '$set_name' (ct, paper, paper-large, all)" >&2; exit 2 ;;
esac
if [[ " $scenes " == *" ct "* && ! -d "$data/ct-wholebody-tcga-thca" ]]; then
  echo "perf.sh: the real CT is not in $data; run with 'paper' or set DATA" >&2
  exit 1
fi

run() {
  xvfb-run -a -s '-noreset -screen 0 1280x1024x24' "$exe" --data "$data" --frames "$frames" --size "$size" \
    --ref-size "$ref_size" --ref-cache "$cache" "$@" 2>>"$log" | tee -a "$csv"
}
for scene in $scenes; do
  modes=${MODES:-composite mip minip}
  # Shaded composite and the isosurface (issue 7) on the real CT and the 256^3 phantom.
  [[ -z "${MODES:-}" && ( "$scene" == ct || "$scene" == phantom256 ) ]] && modes="$modes shaded iso"
  for mode in $modes; do
    latency=0
    [[ "$scene" == ct && "$mode" == composite ]] && latency=7
    # Ours first: it computes the reference image the others are scored against.
    run --scene "$scene" --mode "$mode" --mapper medvis --steps "$ours_steps" --window-latency "$latency"
    run --scene "$scene" --mode "$mode" --mapper vtkgpu --steps "$gpu_steps" --window-latency "$latency"
    # (vtkFixedPointVolumeRayCastMapper has no isosurface mode.)
    [[ "$mode" != iso ]] && run --scene "$scene" --mode "$mode" --mapper vtkcpu --steps "$cpu_steps"
    if [[ "$scene" == ct ]]; then
      # What the skipping buys: ours without it, at the default step.
      run --scene "$scene" --mode "$mode" --mapper medvis --steps 1 --no-skipping
    fi
  done
done
renderer=$(sed -n 's/^renderer: *//p' "$log" | head -1)
/usr/bin/python3 "$here/bench/perf_report.py" "$csv" "$here/bench/results" "$(nproc)" \
  "${renderer:-unknown}" "$frames"
cat "$here/bench/results/perf.md"
