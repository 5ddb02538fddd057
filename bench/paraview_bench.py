"""Issue 17's ParaView benchmark: "MedVis Volume" in pvbatch on 1, 2 and 4 ranks, the whole-body
CT at full resolution and the CT tiled 4 times along z, composite and MIP at 400 x 400: frame
time (rank 0's wall clock around Render, IceT included), first frame, and every rank's peak
memory. Writes bench/results/paraview.csv and paraview.md; run through bench/paraview.sh (one
Xvfb for every run, the plugin from the build's ctest).

    paraview_bench.py --data build/bench-paraview --workdir build/bench-paraview/runs

Per data set: 1 rank reads the .vti; 2 and 4 ranks read it once as the single .vti (every rank
opens one file: what does a rank read then?) and once as the .pvti with one piece file per rank
(bench/paraview_bench_data.py writes both). The CT is also read from its DICOM files (--series)
by the plugin's MedVis DICOM Series Reader on 1, 2 and 4 ranks (format "dicom": each rank's piece a
slab of whole slices, the reader's SlabPieces as its ParaView proxy sets it; "dicom-blocks" on 2
and 4 ranks: SlabPieces off, ParaView's block split, as before session 13). Each run is
one fresh `mpiexec -np N pvbatch` (bench/paraview_bench_pvbatch.py says what each number is):
the peak memory is the process's whole life so far (read, then composite, then MIP: the peak
after MIP is the run's).
"""

import argparse
import csv
import json
import os
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--data", required=True, help="what paraview_bench_data.py wrote")
parser.add_argument("--workdir", required=True)
parser.add_argument("--pvbatch", default="pvbatch")
parser.add_argument("--mpiexec", default="mpiexec")
parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
parser.add_argument("--sets", nargs="+", default=["ct", "ct-z4"])
parser.add_argument("--formats", nargs="+", default=["vti", "pvti", "dicom", "dicom-blocks"])
parser.add_argument("--series", help="the CT's DICOM series (format dicom: the set ct only)")
parser.add_argument("--modes", nargs="+", default=["composite", "mip"])
parser.add_argument("--size", type=int, default=400)
parser.add_argument("--frames", type=int, default=6, help="frames after the first")
parser.add_argument("--lp-threads", type=int, nargs="+", default=[0, 1],
                    help="llvmpipe's threads per rank (LP_NUM_THREADS); 0: its default, as many "
                         "as the machine has cores")
parser.add_argument("--timeout", type=float, default=900.0)
parser.add_argument("--csv", default=os.path.join(here, "results", "paraview.csv"))
parser.add_argument("--md", default=os.path.join(here, "results", "paraview.md"))
parser.add_argument("--from-csv", action="store_true",
                    help="run nothing: write --md again from --csv (its rows and its first line, "
                         "the run's load and duration)")
args = parser.parse_args()
os.makedirs(args.workdir, exist_ok=True)


def load():
    return " ".join(open("/proc/loadavg").read().split()[:3])


def dims(name):
    """The data set's dimensions from its .vti header."""
    with open(os.path.join(args.data, name + ".vti"), "rb") as f:
        head = f.read(4096).decode(errors="replace")
    extent = [int(v) for v in head.split('WholeExtent="', 1)[1].split('"', 1)[0].split()]
    return "x".join(str(extent[2 * i + 1] - extent[2 * i] + 1) for i in range(3))


def run_all():
    """Every run; returns the rows (one per run and mode)."""
    rows = []
    runs = [(lp, name, ranks, fmt) for lp in args.lp_threads for name in args.sets
            for ranks in args.ranks for fmt in args.formats]
    for lp, name, ranks, fmt in runs:
        environment = dict(os.environ)
        environment.pop("LP_NUM_THREADS", None)
        if lp > 0:
            environment["LP_NUM_THREADS"] = str(lp)
        if fmt in ("pvti", "dicom-blocks") and ranks == 1:
            continue  # one rank reads the whole either way
        if fmt.startswith("dicom") and (name != "ct" or not args.series):
            continue  # the tiled CT is no DICOM series
        path = {"vti": os.path.join(args.data, name + ".vti"),
                "pvti": os.path.join(args.data, "%s-%dpieces.pvti" % (name, ranks)),
                "dicom": args.series, "dicom-blocks": args.series}[fmt]
        if not os.path.exists(path):
            sys.exit("paraview-bench: FAILED: no %s (run bench/paraview_bench_data.py)" % path)
        statusdir = os.path.join(args.workdir, "%s-%s-%d-lp%d" % (name, fmt, ranks, lp))
        command = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
                   args.pvbatch, "--force-offscreen-rendering",
                   os.path.join(here, "paraview_bench_pvbatch.py"), "--file", path,
                   "--size", str(args.size), "--frames", str(args.frames),
                   "--outdir", statusdir, "--image", statusdir,
                   "--slab-pieces", "0" if fmt == "dicom-blocks" else "1", "--modes"] + args.modes
        run_load = load()
        print("running (load %s): %s" % (run_load, " ".join(command)), flush=True)
        began = time.time()
        result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, timeout=args.timeout, env=environment)
        wall = time.time() - began
        with open(statusdir + ".log", "w") as f:
            f.write(result.stdout)
        found = [json.loads(line.split("paraview-bench: ", 1)[1])
                 for line in result.stdout.splitlines()
                 if line.startswith("paraview-bench: {")]
        if result.returncode != 0 or len(found) != len(args.modes):
            print(result.stdout[-4000:])
            sys.exit("paraview-bench: FAILED: %d ranks on %s returned %d with %d of %d modes"
                     % (ranks, path, result.returncode, len(found), len(args.modes)))
        extents = [json.loads(line.split(": ", 1)[1]) for line in result.stdout.splitlines()
                   if line.startswith("paraview-bench-extents: ")]
        decoded = [json.loads(line.split(": ", 1)[1]) for line in result.stdout.splitlines()
                   if line.startswith("paraview-bench-decoded: ")]
        for row in found:
            row["rank_extents"] = extents[0] if extents else None
            row["rank_decoded"] = decoded[0] if decoded else None
            row.update(set=name, dims=dims(name), format=fmt, load=run_load,
                       run_s=round(wall, 1), lp_threads=lp or os.cpu_count())
            rows.append(row)
            print("  %s %s %d ranks %s: read %.2f s, first %.2f s, median %.3f s, peak %s MiB"
                  % (name, fmt, ranks, row["mode"], row["read_s"], row["first_s"],
                     row["median_s"], row["hwm_mib"]), flush=True)
    return rows


def read_csv():
    """The rows and the run's facts from --csv (as write_csv wrote them)."""
    with open(args.csv, newline="") as f:
        first = f.readline()
        if not first.startswith("# paraview-bench "):
            sys.exit("paraview-bench: FAILED: %s has no first line of run facts" % args.csv)
        meta = json.loads(first[len("# paraview-bench "):])
        rows = []
        for row in csv.DictReader(f):
            for key, value in row.items():
                if value.startswith("[") or value in ("null",):
                    row[key] = json.loads(value)
                elif key in ("ranks", "lp_threads", "size"):
                    row[key] = int(value)
                elif key.endswith("_s"):
                    row[key] = float(value)
            rows.append(row)
    return rows, meta


# What the table can and cannot show on this machine (the numbers are in the tables above).
WHAT_SCALES = """## What scales on 2 cores and what cannot

{load_note}
- **DICOM: slabs decode 1/N of the slices per rank, blocks every slice.** With the reader's
  SlabPieces (on in the plugin's proxy, format .dicom) each rank's piece is a slab of whole
  slices and its reader decodes only those and 2 ghost slices each side (*slices decoded*, of
  269); with ParaView's block split (SlabPieces
  off, .dicom-blocks, the plugin before session 13) every rank decodes all 269 and keeps its
  rectangle of each. What a rank keeps is the same either way (*read adds*, *peak*): slabs save
  decoding, not memory. The saving is small on this CT (uncompressed slices from the page cache):
  {read_cpu_note}. What every rank still does whole is the header scan of all 269 files
  (RequestInformation: the series' geometry needs every slice's position), likely most of a
  slab's read here (not measured apart: a per-file scan cost and a per-slice decoding cost fitted
  to the 1-rank row, 269 slices in 0.15 s, and the 4-rank slab rows, 70 in 0.08 s, put the scan
  at about 0.06 s of those 0.08 s, session 13); compressed slices or a slow file system would
  make the decoding's share, and the slabs' saving, larger. *update* is not the decoding (below).
- **What a rank reads scales; its peak less.** *read adds* is what a rank's piece costs when it
  is read: about 1/N of 1 rank's for the single .vti (VTK's XML image reader reads only the
  requested extent of a raw appended array: a .vti is not read whole on every rank) and for the
  DICOM files (the plugin's reader keeps only its piece; with slabs it decodes only its piece's
  slices too, above); 2/N for the .pvti. The peak
  per rank falls less (*peak* and *data* ratios), for two reasons the columns show. ParaView's
  own footprint (*context*: the process, the window, the GL context, IceT) is the same on every
  rank. And on more than one rank the representation asks for 2 ghost layers, so its update
  (*update*) runs the reader again for the piece with its ghosts while the first read's output
  is still held, and VTK's executive adds the ghost arrays vtkGhostType (one byte per point and
  one per cell: as much again as the 16-bit values); with the texture that llvmpipe keeps in
  system memory a rank holds about three to four times its piece above *context*, where one
  rank (no ghosts, no second read) holds about twice the whole volume. The first read without
  ghosts is what ParaView's GUI does too (*Apply* updates the reader before the representation
  asks for ghosts). (ParaView's own crop of the ghost layers, a further copy of the piece, is
  avoided since session 12: vtkMedVisVolumeRepresentation::RequestData.)
- **The update on N > 1 ranks is slow** (*update*, against 0 on 1 rank) and grows with the whole
  volume, not with the piece (about the same on 2 and 4 ranks). A perf profile of rank 1 taken
  by hand before the crop was avoided (`perf record -g` around pvbatch, the CT .vti on 2 ranks;
  not part of this script) put the largest share of its samples in ParaView's crop (gone now)
  and the next largest in ParaView's data information (the value ranges of the represented
  data, gathered for rank 0) and VTK's ghost arrays; what remains is not isolated further.
- **The .pvti does not help here:** its piece files let each rank open its own file (and its
  neighbours' for the ghost layers), but its read costs a rank twice its piece and its peak is
  above the single .vti's (compare the .pvti and .vti rows; why is not isolated:
  vtkXMLPImageDataReader assembles the output from the pieces it reads, a copy the single file
  does not need).
"""

if args.from_csv:
    rows, meta = read_csv()
else:
    meta = {"load_before": load(), "cores": os.cpu_count()}
    started = time.time()
    rows = run_all()
    meta.update(load_after=load(), seconds=round(time.time() - started))

fields = ["set", "dims", "format", "ranks", "lp_threads", "mode", "size", "read_s", "update_s",
          "first_s", "median_s", "frames_s", "start_hwm_mib", "context_hwm_mib", "read_hwm_mib",
          "hwm_mib", "rss_mib", "read_cpu_s", "rank_extents", "rank_decoded", "load", "run_s"]
os.makedirs(os.path.dirname(args.csv), exist_ok=True)
if not args.from_csv:
    with open(args.csv, "w", newline="") as f:
        f.write("# paraview-bench " + json.dumps(meta) + "\n")
        writer = csv.writer(f)
        writer.writerow(fields)
        for row in rows:
            writer.writerow([json.dumps(row[k]) if isinstance(row[k], list) else row[k]
                             for k in fields])


def mib(values):
    return " / ".join("%.0f" % v for v in values)


def read_adds(row):
    """What the read added per rank: VmHWM after the read minus before it, the largest rank's."""
    return max(a - b for a, b in zip(row["read_hwm_mib"], row["context_hwm_mib"]))


def pieces(row):
    """Each rank's piece as dimensions, e.g. 512x256x269 / 512x257x269."""
    if not row.get("rank_extents"):
        return "?"
    return " / ".join("x".join(str(e[2 * i + 1] - e[2 * i] + 1) for i in range(3))
                      for e in row["rank_extents"] if e)


def row_load(row):
    return float(str(row["load"]).split()[0])


def load_note(rows, meta):
    """The first point of WHAT_SCALES, from the loads measured (not typed)."""
    loads = [row_load(r) for r in rows]
    cores = meta["cores"]
    text = ("- **Load.** The 1-minute load when the rows started: %.2f to %.2f on %d cores. "
            % (min(loads), max(loads), cores))
    if max(loads) > cores:
        text += ("Above the core count some rows shared the cores with other work (or with this "
                 "benchmark's own 4-rank runs just before them): their frame, update and read "
                 "times are upper bounds, the memory columns do not depend on it, nor much the "
                 "CPU times.")
    else:
        text += "No row shared the cores with other work."
    text += (" The rows with one llvmpipe thread per rank (LP_NUM_THREADS=1, what a cluster's one "
             "core per rank looks like) ran in the same run as the others.")
    return text


def read_cpu_note(rows, meta):
    """Every rank's read CPU time, slabs against blocks, per rank count (default llvmpipe
    threads), from the rows."""
    parts = []
    for ranks in (1, 2, 4):
        spans = {}
        for fmt in ("dicom", "dicom-blocks"):
            cpu = [c for r in rows if r["format"] == fmt and r["ranks"] == ranks and
                   r["lp_threads"] == meta["cores"] for c in (r.get("read_cpu_s") or [])
                   if c is not None]
            if cpu:
                lo, hi = "%.2f" % min(cpu), "%.2f" % max(cpu)
                spans[fmt] = (lo if lo == hi else lo + "-" + hi) + " s"
        if "dicom" in spans and "dicom-blocks" in spans:
            parts.append("on %d ranks each rank's read CPU %s with slabs against %s with blocks"
                         % (ranks, spans["dicom"], spans["dicom-blocks"]))
        elif "dicom" in spans:
            parts.append("%d rank%s reads in %s CPU" % (ranks, "" if ranks == 1 else "s",
                                                          spans["dicom"]))
    return "; ".join(parts) if parts else "(no DICOM rows in this run)"


def decoded(row):
    # The slices each rank's DICOM reader decoded, e.g. 137 / 137 ("-" for the .vti files).
    counts = row.get("rank_decoded")
    # (The .vti files were written from the DICOM reader's output and carry its field data
    # array of the read that made them: only the DICOM rows' counts are this run's.)
    if not row["format"].startswith("dicom") or not counts or not any(c is not None and c >= 0 for c in counts):
        return "-"
    return " / ".join("?" if c is None else str(c) for c in counts)


with open(args.md, "w") as f:
    f.write("# ParaView plugin: frame time and peak memory per rank, 1 / 2 / 4 ranks (issue 17)\n\n")
    f.write("Written by `bench/paraview.sh` (bench/paraview_bench.py, bench/paraview_bench_pvbatch.py; "
            "the data by bench/paraview_bench_data.py). `mpiexec -np N pvbatch` under one Xvfb, "
            "Mesa llvmpipe, \"MedVis Volume\" at %d x %d, FXAA off, the sample distance the "
            "representation's default (the smallest voxel spacing), the camera of the plugin's "
            "test scenes, turned 2 degrees before each of %d frames after the first. Each row "
            "pair (composite, then MIP) is one fresh pvbatch run.\n\n"
            % (args.size, args.size, args.frames))
    f.write("Machine: %d cores; load average %s before, %s after (%.0f s in all); each row's "
            "load is the load average when its run started. Above ~2 another job shared the "
            "cores, and the times are upper bounds.\n\n"
            % (meta["cores"], meta["load_before"], meta["load_after"], meta["seconds"]))
    f.write("Columns (rank 0's wall clock unless said): *pieces* each rank's extent of the data "
            "as ParaView splits it, with the 2 ghost layers the representation asks for; "
            "*slices decoded* each rank's DICOM reader's own count (NumberOfDecodedSlices) "
            "for its piece with the ghost layers (.dicom: slabs of whole slices, the reader's "
            "SlabPieces; .dicom-blocks: SlabPieces off, ParaView's block split); "
            "*read* the reader's UpdatePipeline; *read CPU* every rank's CPU time (all its "
            "threads) from the empty view's render to the end of that read: the reader's work "
            "on each rank, decoding for DICOM; *update* the view's Update before the mode's "
            "first frame (the reader again, with the ghost layers, and the pieces delivered to "
            "the representation); *first* that first frame (texture upload, shader build, IceT); "
            "*median* of the later frames (each rank's ray casting, IceT's compositing, the "
            "image gathered on rank 0); *context* VmHWM after the empty view's first render "
            "(ParaView, the window, the GL context, IceT: before any data); *read adds* the "
            "largest rank's VmHWM after the read minus *context*; *peak* every rank's VmHWM "
            "after the mode's frames (the process's peak so far: the MIP row's is the run's).\n\n")
    f.write("| data | file | ranks | llvmpipe threads / rank | pieces | slices decoded | mode | "
            "read s | read CPU s per rank | update s | first s | median s | frames s | "
            "context MiB (max) | read adds MiB (max) | peak MiB per rank | load |\n")
    f.write("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    for row in rows:
        cpu = row.get("read_cpu_s")
        f.write("| %s %s | .%s | %d | %d | %s | %s | %s | %.2f | %s | %.2f | %.2f | %.3f | %s | "
                "%.0f | %.0f | %s | %s |\n"
                % (row["set"], row["dims"], row["format"], row["ranks"], row["lp_threads"],
                   pieces(row), decoded(row), row["mode"], row["read_s"],
                   " / ".join("%.2f" % c for c in cpu) if cpu else "-", row["update_s"],
                   row["first_s"],
                   row["median_s"], " ".join("%.2f" % v for v in row["frames_s"]),
                   max(row["context_hwm_mib"]), read_adds(row), mib(row["hwm_mib"]),
                   row["load"]))
    f.write("\n")
    # Against 1 rank: the same data, mode and llvmpipe threads; 1 rank reads the .vti (or, for
    # the dicom rows, the DICOM files).
    f.write("## Against 1 rank\n\n"
            "Per data set, file, llvmpipe threads and mode: *frame* the median frame time on N "
            "ranks / on 1 rank (below 1: faster); *peak* the largest rank's VmHWM / 1 rank's; "
            "*data* the largest rank's peak above *context* / 1 rank's (what the volume costs a "
            "rank: about 1/N if the pieces scale); *read* the largest rank's *read adds* / 1 "
            "rank's.\n\n")
    f.write("| data | file | llvmpipe threads / rank | mode | ranks | frame | peak | data | read |\n")
    f.write("|---|---|---|---|---|---|---|---|---|\n")
    for row in rows:
        if row["ranks"] == 1:
            continue
        base = [r for r in rows if r["ranks"] == 1 and r["set"] == row["set"]
                and r["mode"] == row["mode"] and r["lp_threads"] == row["lp_threads"]
                and r["format"] == ("dicom" if row["format"].startswith("dicom") else "vti")]
        if not base:
            continue
        base = base[0]
        data = max(h - c for h, c in zip(row["hwm_mib"], row["context_hwm_mib"]))
        base_data = max(h - c for h, c in zip(base["hwm_mib"], base["context_hwm_mib"]))
        f.write("| %s | .%s | %d | %s | %d | %.2f | %.2f | %.2f | %.2f |\n"
                % (row["set"], row["format"], row["lp_threads"], row["mode"], row["ranks"],
                   row["median_s"] / base["median_s"], max(row["hwm_mib"]) / max(base["hwm_mib"]),
                   data / base_data, read_adds(row) / read_adds(base)))
    f.write("\n")
    f.write(WHAT_SCALES.replace("{load_note}", load_note(rows, meta))
            .replace("{read_cpu_note}", read_cpu_note(rows, meta)))
print("paraview-bench: wrote %s and %s (load %s before, %s after)"
      % (args.csv, args.md, meta["load_before"], meta["load_after"]))
