#!/usr/bin/env bash
# Frame times of two builds of vtkMedVisRaycastMapper in one session (a benchmark, not a test):
# the CT rows of bench/perf.sh for our mapper (composite, MIP, MinIP, shaded composite and the
# isosurface at 1 and 2 voxel steps, composite without skipping at 1), run ROUNDS times with the
# builds alternating (old, new, old, new, ...) so that the run-to-run noise is measured in the
# same session as the difference. For a change that must not make frames slower (a refactor).
#   bench/compare_perf.sh OLD_BUILD NEW_BUILD [ROUNDS]   (default 3)
# Knobs: FRAMES [5], SIZE [812], MODES [composite mip minip shaded iso], DATA [../shared/data],
# OUT [bench/results/compare_perf]: writes
# OUT.csv (every run) and OUT.md (bench/compare_perf_report.py). The error columns use a 16-pixel
# reference image (cheap: only the times are compared; the error must be the same in both builds).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
old=$(cd "$1" && pwd)
new=$(cd "$2" && pwd)
rounds=${3:-3}
frames=${FRAMES:-5}
size=${SIZE:-812}
data=${DATA:-$here/../shared/data}
out=${OUT:-$here/bench/results/compare_perf}
if [[ ! -d "$data/ct-wholebody-tcga-thca" ]]; then
  echo "compare_perf.sh: the real CT is not in $data (set DATA)" >&2
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The perf binary of each build, built against that build tree's MedVis package.
for label in old new; do
  build=$old
  [[ $label == new ]] && build=$new
  cmake -S "$here/bench" -B "$work/$label" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DMedVis_DIR="$build/lib/cmake/MedVis" >/dev/null
  cmake --build "$work/$label" --target perf >/dev/null
done
# As bench/perf.sh runs it: an X window on a private Xvfb that never resets (docs/HEADLESS.md).
run() {
  local build=$1
  shift
  LD_LIBRARY_PATH="$build/lib" xvfb-run -a -s '-noreset -screen 0 1280x1024x24' "$@" \
    2>>"$work/perf.log"
}
echo "build,round,$("$work/old/perf" --header)" >"$out.csv"
for round in $(seq 1 "$rounds"); do
  for label in old new; do
    build=$old
    [[ $label == new ]] && build=$new
    for mode in ${MODES:-composite mip minip shaded iso}; do
      args=(--data "$data" --scene ct --mapper medvis --mode "$mode" --frames "$frames" --size "$size"
        --ref-size 16 --ref-cache "$work/refcache")
      run "$build" "$work/$label/perf" "${args[@]}" --steps 1,2 | sed "s/^/$label,$round,/" |
        tee -a "$out.csv"
      if [[ $mode == composite ]]; then
        run "$build" "$work/$label/perf" "${args[@]}" --steps 1 --no-skipping |
          sed "s/^/$label,$round,/" | tee -a "$out.csv"
      fi
    done
  done
done
renderer=$(sed -n 's/^renderer: *//p' "$work/perf.log" | head -1)
/usr/bin/python3 "$here/bench/compare_perf_report.py" "$out.csv" "$out.md" "$(nproc)" \
  "${renderer:-unknown}" "$old" "$new"
cat "$out.md"
