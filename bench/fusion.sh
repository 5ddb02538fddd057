#!/usr/bin/env bash
# Cost of a second input (issue 19), not a test: the real CT alone and with a synthetic PET fused
# over it, ours (input 0 + overlay 1) against VTK's vtkGPUVolumeRayCastMapper (vtkMultiVolume for
# two), in one process through the EGL window (bench/fusion.py says how the PET is derived).
# Writes bench/results/fusion.csv and fusion.md, with the machine's load beside the numbers.
#   MEDVIS_BUILD_DIR=<build> bench/fusion.sh      FRAMES [5], SIZE [512], STEP [1] (mm), DATA,
#   SCENES (a subset, e.g. medvis:ct,medvis:ct+pet; all rows when unset), NAME [fusion]: the
#   results' file names (a subset run gets a name of its own, so as not to replace fusion.md)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${MEDVIS_BUILD_DIR:-$here/build}
frames=${FRAMES:-5}
size=${SIZE:-512}
step=${STEP:-1}
data=${DATA:-$here/../shared/data}
results=${RESULTS:-$here/bench/results}
if [[ ! -d "$data/ct-wholebody-tcga-thca" ]]; then
  echo "fusion.sh: the real CT is not at $data/ct-wholebody-tcga-thca" >&2
  exit 1
fi
export PYTHONPATH="$build/lib/python3/dist-packages"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
name=${NAME:-fusion}
csv="$results/$name.csv"
env -u DISPLAY /usr/bin/python3 "$here/bench/fusion.py" "$data" "$frames" "$size" "$step" \
  "${SCENES:-}" > "$csv.tmp"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
mv "$csv.tmp" "$csv"
/usr/bin/python3 - "$csv" "$results/$name.md" "$load_before" "$load_after" "$(nproc)" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
by = {(r["mapper"], r["scene"]): float(r["median_ms"]) for r in rows}
cpu = {(r["mapper"], r["scene"]): float(r["cpu_ms"]) for r in rows}
out = open(sys.argv[2], "w")
out.write("# Two inputs against one (issue 19): the real CT and a synthetic PET\n\n")
# Loaded: a 1-minute load average above the core count before or after the run.
loaded = max(float(sys.argv[3].split()[0]), float(sys.argv[4].split()[0])) > int(sys.argv[5])
out.write("Written by bench/fusion.sh (do not edit by hand). %s cores; load average (1, 5, 15 min) "
          "before %s, after %s: %s\n\n"
          % (sys.argv[5], sys.argv[3], sys.argv[4],
             "a loaded machine, rerun quietly before quoting." if loaded else "a quiet machine."))
r0 = rows[0]
out.write("CT %s, PET %s (4 mm), %sx%s pixels, step %s mm, median of the timed frames.\n\n"
          % (r0["ct_dims"], r0["pet_dims"], r0["size"], r0["size"], r0["step_mm"]))
out.write("Every row frames the CT's bounds (the same view with one input or two).\n\n")
out.write("Work of one more, counted frame of ours (bench/fusion.py): rays marched, samples taken, "
          "brick look-ups and leaps of empty-space skipping.\n\n")
out.write("CPU ms: the process's CPU time per frame, median (llvmpipe's threads included; other load "
          "inflates it less than the wall clock).\n\n")
out.write("| mapper | scene | median ms | min ms | first frame ms | CPU ms | rays | samples | "
          "bricks visited | bricks leapt |\n|---|---|---|---|---|---|---|---|---|---|\n")
for r in rows:
    out.write("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n" % (
        r["mapper"], r["scene"], r["median_ms"], r["min_ms"], r["first_frame_ms"], r["cpu_ms"],
        r.get("rays") or "", r.get("samples") or "", r.get("bricks_visited") or "",
        r.get("bricks_leapt") or ""))
out.write("\n")
for mapper in ("medvis", "vtk-gpu"):
    if (mapper, "ct") in by and (mapper, "ct+pet") in by:
        out.write("- %s: two inputs / one = %.2fx%s\n" % (mapper, by[(mapper, "ct+pet")] / by[(mapper, "ct")],
                  " (target 1.6x)" if mapper == "medvis" else ""))
if ("medvis", "ct") in cpu and ("medvis", "ct+pet") in cpu:
    out.write("- medvis: two inputs / one in CPU time = %.2fx\n"
              % (cpu[("medvis", "ct+pet")] / cpu[("medvis", "ct")]))
if ("medvis", "ct-noskip") in by and ("medvis", "ct+pet-noskip") in by:
    out.write("- medvis: two inputs / one, both without empty-space skipping = %.2fx\n"
              % (by[("medvis", "ct+pet-noskip")] / by[("medvis", "ct-noskip")]))
if ("medvis", "ct-noproxy") in by and ("medvis", "ct+pet-noproxy") in by:
    out.write("- medvis: two inputs / one, both leaping without the brick proxy = %.2fx\n"
              % (by[("medvis", "ct+pet-noproxy")] / by[("medvis", "ct-noproxy")]))
if ("medvis", "ct+pet-noproxy") in by and ("medvis", "ct+pet") in by:
    out.write("- medvis: two inputs with the brick proxy / without = %.2fx\n"
              % (by[("medvis", "ct+pet")] / by[("medvis", "ct+pet-noproxy")]))
if ("medvis", "ct-mip") in by and ("medvis", "ct+pet-mip") in by:
    out.write("- medvis: MIP, two inputs / one = %.2fx\n"
              % (by[("medvis", "ct+pet-mip")] / by[("medvis", "ct-mip")]))
if ("medvis", "ct+pet-mip-noproxy") in by and ("medvis", "ct+pet-mip") in by:
    out.write("- medvis: MIP, two inputs with the brick proxy / without = %.2fx\n"
              % (by[("medvis", "ct+pet-mip")] / by[("medvis", "ct+pet-mip-noproxy")]))
if ("medvis", "ct-shaded") in by and ("medvis", "ct") in by:
    out.write("- medvis: one input shaded / unshaded = %.2fx\n"
              % (by[("medvis", "ct-shaded")] / by[("medvis", "ct")]))
if ("medvis", "ct+pet-shaded") in by and ("medvis", "ct+pet") in by:
    out.write("- medvis: two inputs shaded / unshaded = %.2fx\n"
              % (by[("medvis", "ct+pet-shaded")] / by[("medvis", "ct+pet")]))
if ("medvis", "ct+pet-shaded") in by and ("medvis", "ct-shaded") in by:
    out.write("- medvis: two inputs / one, both shaded = %.2fx\n"
              % (by[("medvis", "ct+pet-shaded")] / by[("medvis", "ct-shaded")]))
if ("vtk-gpu", "ct+pet-shaded") in by and ("vtk-gpu", "ct+pet") in by:
    out.write("- vtk-gpu: two inputs shaded / unshaded = %.2fx\n"
              % (by[("vtk-gpu", "ct+pet-shaded")] / by[("vtk-gpu", "ct+pet")]))
if ("medvis", "ct+pet-shaded") in by and ("vtk-gpu", "ct+pet-shaded") in by:
    out.write("- two inputs shaded, ours / VTK's multi-volume = %.2fx\n"
              % (by[("medvis", "ct+pet-shaded")] / by[("vtk-gpu", "ct+pet-shaded")]))
if ("medvis", "ct+pet") in by and ("vtk-gpu", "ct+pet") in by:
    out.write("- two inputs, ours / VTK's multi-volume = %.2fx\n"
              % (by[("medvis", "ct+pet")] / by[("vtk-gpu", "ct+pet")]))
PY
cat "$results/$name.md"
