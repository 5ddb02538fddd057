#!/usr/bin/env bash
# Run time against error (not a test): vtkMedVisRaycastMapper, vtkGPUVolumeRayCastMapper and
# vtkFixedPointVolumeRayCastMapper on the same scenes, properties and cameras, in one run on one
# machine. Writes bench/results/perf.csv, perf.md, perf_time_vs_error.png and, when interactive
# rows exist, perf_interactive.png (bench/perf_report.py).
#   MEDVIS_BUILD_DIR=<build> bench/perf.sh [SET]      (default: all)
# Sets: all (every scene below), ct (the real CT: composite mip minip shaded iso, all three
# mappers, ours also without empty-space skipping at step 1, window-change latency on
# composite), ct-targets (the same without the window-change latency: what the target tables
# need), paper (the seed paper's sizes: phantom128 phantom256 phantom512x128 phantom512x256
# phantom512x460), paper-large (the three 512x512 ones), interactive (the real CT, composite, the
# three mappers at 10 frames per second asked, each adjusting itself: rows of kind interactive),
# issue15 (the real CT's variants of issue 15, composite, ours and VTK's GPU mapper: ct-base,
# ct-labels, ct-labels-lungs, ct-comp2, ct-comp4, ct-crop, ct-isd2; see bench/perf.cxx; run it with APPEND=1 to add
# its rows to an earlier run's perf.csv: its ratios only compare rows of this set),
# issue16 (real scale: the CT stacked 1, 2, 4 and 8 times along z in memory, ct-stack1..8, up to
# 512x512x2152 and 1.1 GB; composite, ours bricking on its own and VTK's GPU mapper with z
# partitions set by hand, at STACK_STEPS [1]; each scene and mapper in its own process, so that
# peak_rss_mb is the row's own; columns first_frame_ms (upload, shader build and one frame),
# volume_texture_bytes and voxel_bytes; APPEND=1 as for issue15; ct-beyond4: the CT reduced 4x in
# plane, mean of 4x4, and stacked along z to at least 4x GL_MAX_3D_TEXTURE_SIZE, 128x128x8339 on
# llvmpipe: issue 16's "4x beyond the GL limit"; SCENES=ct-beyond4 runs it alone).
# Environment knobs (defaults in brackets): FRAMES [5] timed frames per step, SIZE [812] frame
# size, REF_SIZE [406] size of the error images, OURS_STEPS [0.5,1,2,3,4], GPU_STEPS [0.5,1,2],
# CPU_STEPS [0.5,1,2,4] (in smallest voxel spacings; the same for every mode and set),
# DATA [../shared/data], MODES [composite mip minip, plus shaded and iso on ct and phantom256],
# SCENES [the set's] to run only some of a set's scenes, WINDOW [egl]: egl runs each process
# without an X server (DISPLAY unset: our EGL window, MedVis::RenderingEGL), x under xvfb-run
# (VTK's X window); the CSV says which in its column window. COUNT [1]: 0 leaves out the
# work-counting frame (perf --no-count). APPEND [0]: 1 adds to perf.csv instead of starting it
# afresh (to run the sets or the windows separately, e.g. WINDOW=x APPEND=1 after a WINDOW=egl run;
# the report is always made from the whole file). RESULTS [bench/results] where the CSV and the
# report go; BENCH_BUILD_DIR [$MEDVIS_BUILD_DIR/bench] where the benchmark is built (its
# reference cache and log are there too).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
set_name=${1:-all}
frames=${FRAMES:-5}
size=${SIZE:-812}
ref_size=${REF_SIZE:-406}
ours_steps=${OURS_STEPS:-0.5,1,2,3,4}
gpu_steps=${GPU_STEPS:-0.5,1,2}
cpu_steps=${CPU_STEPS:-0.5,1,2,4}
data=${DATA:-$here/../shared/data}
window=${WINDOW:-egl}
results=${RESULTS:-$here/bench/results}
bench_build=${BENCH_BUILD_DIR:-$build/bench}
count_args=()
case "${COUNT:-1}" in
  1) ;;
  0) count_args=(--no-count) ;;
  *) echo "perf.sh: COUNT must be 0 or 1, not '${COUNT}'" >&2; exit 2 ;;
esac
case "$window" in
  egl|x) ;;
  *) echo "perf.sh: WINDOW must be egl or x, not '$window'" >&2; exit 2 ;;
esac
if [[ "$window" == x ]] && ! command -v xvfb-run >/dev/null; then
  echo "perf.sh: WINDOW=x needs xvfb-run (Debian: apt-get install xvfb xauth)" >&2
  exit 1
fi

case "$set_name" in
  ct|ct-targets|interactive) scenes="ct" ;;
  issue15) scenes="ct-base ct-labels ct-labels-lungs ct-comp2 ct-comp4 ct-crop ct-isd2" ;;
  issue16) scenes="ct-stack1 ct-stack2 ct-stack4 ct-stack8 ct-beyond4" ;;
  paper) scenes="phantom128 phantom256 phantom512x128 phantom512x256 phantom512x460" ;;
  paper-large) scenes="phantom512x128 phantom512x256 phantom512x460" ;;
  all) scenes="ct phantom128 phantom256 phantom512x128 phantom512x256 phantom512x460" ;;
  *) echo "perf.sh: unknown set '$set_name' (all, ct, ct-targets, paper, paper-large, interactive, issue15, issue16)" >&2
     exit 2 ;;
esac
if [[ -n "${SCENES:-}" ]]; then
  for s in $SCENES; do
    if [[ " $scenes " != *" $s "* ]]; then
      echo "perf.sh: scene '$s' is not in set '$set_name' ($scenes)" >&2
      exit 2
    fi
  done
  scenes=$SCENES
fi
if [[ " $scenes " == *" ct"* && ! -d "$data/ct-wholebody-tcga-thca" ]]; then
  echo "perf.sh: the real CT is not in $data; run with 'paper' or set DATA" >&2
  exit 1
fi

# The plot needs matplotlib (a benchmark dependency, not a build or test one).
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  apt-get install -y -q python3-matplotlib >/dev/null
fi
cmake -S "$here/bench" -B "$bench_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DMedVis_DIR="$build/lib/cmake/MedVis" >/dev/null
cmake --build "$bench_build" --target perf >/dev/null
exe="$bench_build/perf"
export LD_LIBRARY_PATH="$build/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
cache="$bench_build/refcache"
mkdir -p "$cache" "$results"
csv="$results/perf.csv"
log="$bench_build/perf.log"
header=$("$exe" --header)
if [[ "${APPEND:-0}" == 1 && -s "$csv" ]]; then
  # A file from before the last column (first_frame_ms) existed: its rows get that column empty,
  # the one change to the columns since (perf_report.py reads an empty value as not measured).
  if [[ "$(head -1 "$csv")" == "${header%,first_frame_ms}" && "$header" == *,first_frame_ms ]]; then
    sed -i -e '1s/$/,first_frame_ms/' -e '2,$s/$/,/' "$csv"
  fi
  if [[ "$(head -1 "$csv")" != "$header" ]]; then
    echo "perf.sh: $csv has other columns than this perf writes (an older run?); APPEND=1 would" \
      "mix them. Move it away or run without APPEND=1." >&2
    exit 1
  fi
else
  echo "$header" >"$csv"
fi
: >"$log"

# The machine's load beside every process's rows: perf-load.csv gets the process's arguments and
# the 1-minute load average before and after it (the report prints them beside the timings).
loads="$results/perf-load.csv"
if [[ "${APPEND:-0}" != 1 || ! -s "$loads" ]]; then
  echo "args,load_before,load_after" >"$loads"
fi
run() {
  local launcher=(env -u DISPLAY)
  [[ "$window" == x ]] && launcher=(xvfb-run -a -s '-noreset -screen 0 1280x1024x24')
  echo "== perf $* (WINDOW=$window)" >>"$log"
  local before
  before=$(cut -d' ' -f1 /proc/loadavg)
  "${launcher[@]}" "$exe" --expect-window "$window" --data "$data" --frames "$frames" \
    --size "$size" --ref-size "$ref_size" --ref-cache "$cache" "${count_args[@]}" "$@" \
    2>>"$log" | tee -a "$csv"
  echo "\"WINDOW=$window $*\",$before,$(cut -d' ' -f1 /proc/loadavg)" >>"$loads"
}
if [[ "$set_name" == interactive ]]; then
  # Ours first: it computes the reference at SIZE the others are scored against (minutes on the
  # CT at 812 px; cached).
  for mapper in medvis vtkgpu vtkcpu; do
    run --scene ct --mode composite --mapper "$mapper" --interactive
  done
elif [[ "$set_name" == issue15 ]]; then
  for scene in $scenes; do
    # Ours first: it computes the reference image VTK's GPU mapper is scored against.
    run --scene "$scene" --mode composite --mapper medvis --steps "$ours_steps"
    run --scene "$scene" --mode composite --mapper vtkgpu --steps "$gpu_steps"
  done
elif [[ "$set_name" == issue16 ]]; then
  for scene in $scenes; do
    # The reference image first, in a process of its own whose rows are dropped: the reference
    # raycaster's memory (on ct-stack2 about 4x the int16 voxel bytes) would otherwise be in the
    # peak RSS of the first row.
    launcher=(env -u DISPLAY)
    [[ "$window" == x ]] && launcher=(xvfb-run -a -s '-noreset -screen 0 1280x1024x24')
    echo "== perf --scene $scene (the reference only, rows dropped)" >>"$log"
    "${launcher[@]}" "$exe" --expect-window "$window" --data "$data" --frames 1 --size "$ref_size" \
      --ref-size "$ref_size" --ref-cache "$cache" --no-count --scene "$scene" --mode composite \
      --mapper medvis --steps 1 2>>"$log" >/dev/null
    run --scene "$scene" --mode composite --mapper medvis --steps "${STACK_STEPS:-1}"
    run --scene "$scene" --mode composite --mapper vtkgpu --steps "${STACK_STEPS:-1}"
  done
else
  for scene in $scenes; do
    modes=${MODES:-composite mip minip}
    # Shaded composite and the isosurface (issue 7) on the real CT and the 256^3 phantom.
    [[ -z "${MODES:-}" && ( "$scene" == ct || "$scene" == phantom256 ) ]] && modes="$modes shaded iso"
    for mode in $modes; do
      latency=0
      [[ "$set_name" != ct-targets && "$scene" == ct && "$mode" == composite ]] && latency=7
      # Ours first: it computes the reference image the others are scored against.
      run --scene "$scene" --mode "$mode" --mapper medvis --steps "$ours_steps" --window-latency "$latency"
      run --scene "$scene" --mode "$mode" --mapper vtkgpu --steps "$gpu_steps" --window-latency "$latency"
      # (vtkFixedPointVolumeRayCastMapper has no isosurface mode.)
      [[ "$mode" != iso ]] && run --scene "$scene" --mode "$mode" --mapper vtkcpu --steps "$cpu_steps"
      if [[ "$scene" == ct ]]; then
        # What the skipping buys: ours without it, at the default step, and (composite and
        # additive use it) skipping without the brick proxy.
        run --scene "$scene" --mode "$mode" --mapper medvis --steps 1 --no-skipping
        [[ "$mode" == composite || "$mode" == shaded ]] &&
          run --scene "$scene" --mode "$mode" --mapper medvis --steps 1,2 --no-proxy
      fi
    done
  done
fi
renderer=$(sed -n 's/^renderer: *//p' "$log" | head -1)
/usr/bin/python3 "$here/bench/perf_report.py" "$csv" "$results" "$(nproc)" \
  "${renderer:-unknown}" "$frames"
cat "$results/perf.md"
