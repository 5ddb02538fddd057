#!/usr/bin/env bash
# Clip-plane benchmark (not a test): builds bench/clip_planes against a MedVis build tree, renders
# the head phantom (256^3 and 128^3) at 812x812 with 0/8/64/1024 planes and writes
# bench/results/clip_planes.csv and bench/results/clip_planes.md (median frame times, and the
# overhead against 0 planes; the issue's target is < 10% for 64 planes).
#   MEDVIS_BUILD_DIR=<build> bench/clip_planes.sh [frames] [width]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
frames=${1:-9}
width=${2:-812}
bench_build="$build/bench"
cmake -S "$here/bench" -B "$bench_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DMedVis_DIR="$build/lib/cmake/MedVis" >/dev/null
cmake --build "$bench_build" --target clip_planes >/dev/null
exe="$bench_build/clip_planes"
export LD_LIBRARY_PATH="$build/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
mkdir -p "$here/bench/results"
csv="$here/bench/results/clip_planes.csv"
echo "phantom,width,planes,set,frames,median_ms,min_ms,planes_in_shader" >"$csv"
for n in 256 128; do
  xvfb-run -a -s '-noreset -screen 0 1280x1024x24' "$exe" "$n" "$width" "$frames" 0 8 64 1024 \
    2>"$bench_build/clip_planes.$n.err" | tail -n +2 | tee -a "$csv"
done
renderer=$(sed -n 's/^renderer: *//p' "$bench_build/clip_planes.256.err" | head -1)
/usr/bin/python3 - "$csv" "$here/bench/results/clip_planes.md" "$(nproc)" "$frames" "${renderer:-unknown}" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
out = open(sys.argv[2], "w")
out.write("# Clip-plane benchmark: head phantom, composite, %s px (`bench/clip_planes.sh`)\n\n" % (rows[0]["width"] + "x" + rows[0]["width"]))
out.write("%s CPU cores, renderer: %s. Median of %s frames per configuration (camera turning 2 degrees "
          "per frame, Render() + glFinish()), after one untimed warm-up frame. Planes tangent to a sphere "
          "about the centre, keep mode unless said: `enclosing` (radius 1.5 x the box's half-diagonal: "
          "the mapper drops them on the CPU, the shader loops over none); `grazing` (0.98 x the box's "
          "half-size: every plane crosses the box and is looped over per ray, only air is cut, but the "
          "rays through air get shorter); `corner` (through a point 2 voxels inside one corner, normals "
          "near the diagonal: every plane is looped over, only a tip of air is cut: the bare cost of the "
          "plane loop in keep mode); `tiny` (cut-away, a ball of 2 voxels removed from the centre: the "
          "bare cost in cut-away mode); `cutting` (0.6 x the half-size: a faceted ball of the head, the "
          "rays get shorter). Frame times on llvmpipe vary by up to about +-10%% between configurations "
          "that run the very same shader (compare the `enclosing` rows, which loop over no plane, with "
          "0 planes): differences below that are noise.\n\n"
          % (sys.argv[3], sys.argv[5], sys.argv[4]))
out.write("| phantom | planes | set | planes in shader | median (ms) | min (ms) | vs 0 planes |\n|---|---|---|---|---|---|---|\n")
base = {r["phantom"]: float(r["median_ms"]) for r in rows if r["planes"] == "0"}
for r in rows:
    ratio = float(r["median_ms"]) / base[r["phantom"]] - 1.0
    out.write("| %s^3 | %s | %s | %s | %s | %s | %+.1f%% |\n" % (r["phantom"], r["planes"], r["set"], r["planes_in_shader"], r["median_ms"], r["min_ms"], 100 * ratio))
out.write("\nTarget (issue 4): 64 planes cost under 10% more frame time than 0 planes.\n")
for p, b in base.items():
    for kind in ("enclosing", "grazing", "corner", "tiny", "cutting"):
        r = next(r for r in rows if r["phantom"] == p and r["planes"] == "64" and r["set"] == kind)
        ratio = float(r["median_ms"]) / b - 1.0
        out.write("- %s^3, 64 %s planes: %+.1f%% (%s)\n" % (p, kind, 100 * ratio, "met" if ratio < 0.10 else "NOT met"))
PY
cat "$here/bench/results/clip_planes.md"
