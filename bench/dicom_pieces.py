"""Peak memory of one rank reading its piece of the whole-body CT (issue 17, item 5): each
measurement is a fresh process that reads piece 0 (and the last piece) of N with
vtkMedVisDICOMSeriesReader.UpdatePiece(piece, N, ghosts) and reports its peak resident set
(ru_maxrss) above the same process after UpdateInformation (the header scan), and the time of the
read. Run by bench/dicom_pieces.sh; writes bench/results/dicom-pieces.md.

    dicom_pieces.py --data DIR --out results.md [--pieces 1 2 4] [--ghosts 2]
"""

import argparse
import json
import os
import resource
import subprocess
import sys
import time


def measure(data, piece, pieces, ghosts):
    """In this process: one piece read; prints a JSON line."""
    from medvis import vtkMedVisDICOMSeriesReader  # noqa: E402 (the build's Python package)

    reader = vtkMedVisDICOMSeriesReader()
    reader.SetDirectoryName(data)
    reader.UpdateInformation()
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    start = time.perf_counter()
    reader.UpdatePiece(piece, pieces, ghosts)
    seconds = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    image = reader.GetOutput()
    print(json.dumps({
        "piece": piece, "pieces": pieces, "extent": list(image.GetExtent()),
        "slices": reader.GetNumberOfDecodedSlices(),
        "output_mib": image.GetActualMemorySize() / 1024.0,
        "peak_mib": (peak - before) / 1024.0, "seconds": seconds}))


parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--data", required=True)
parser.add_argument("--out")
parser.add_argument("--pieces", type=int, nargs="+", default=[1, 2, 4])
parser.add_argument("--ghosts", type=int, nargs="+", default=[0, 2])
parser.add_argument("--one", type=int, nargs=2, metavar=("PIECE", "PIECES"), help=argparse.SUPPRESS)
args = parser.parse_args()
if args.one:
    measure(args.data, args.one[0], args.one[1], args.ghosts[0])
    sys.exit(0)

rows = []
for ghosts in args.ghosts:
    for pieces in args.pieces:
        if pieces == 1 and ghosts != args.ghosts[0]:
            continue  # one piece has no ghosts
        for piece in sorted({0, pieces - 1}):
            out = subprocess.run([sys.executable, __file__, "--data", args.data, "--ghosts",
                                  str(ghosts), "--one", str(piece), str(pieces)],
                                 check=True, stdout=subprocess.PIPE, text=True).stdout
            row = json.loads(out.strip().splitlines()[-1])
            row["ghosts"] = ghosts if pieces > 1 else 0
            print(row, flush=True)
            rows.append(row)
load = open("/proc/loadavg").read().split()[:3]
whole = next(r for r in rows if r["pieces"] == 1)
lines = [
    "# DICOM reader: one rank's piece of the whole-body CT (issue 17, item 5)",
    "",
    "Written by `bench/dicom_pieces.sh` (bench/dicom_pieces.py): each row is a fresh process that",
    "reads one piece with `vtkMedVisDICOMSeriesReader.UpdatePiece(piece, N, ghost levels)`;",
    "peak = the process's peak resident memory above its state after UpdateInformation (the",
    "header scan); output = the piece's GetActualMemorySize(). The extent translator's block mode",
    "splits the longest axes first (x, y of 512 x 512 x 269), so each piece decodes every slice",
    "and keeps its rectangle of each. With ghost levels VTK's executive adds a point and a cell",
    "ghost array (vtkGhostType, one byte per point and per cell) to the 16-bit scalars: twice",
    "the memory of the values alone, which no reader can avoid (ParaView's ranks need the cell",
    "array).",
    "Machine: %d cores, load average %s when it ran (shared machine: rerun quietly)." % (
        os.cpu_count(), " ".join(load)),
    "",
    "| pieces | ghost levels | piece | extent | slices decoded | output MiB | peak MiB | peak / whole | read s |",
    "|---|---|---|---|---|---|---|---|---|",
]
for r in rows:
    lines.append("| %d | %d | %d | %s | %d | %.1f | %.1f | %.2f | %.2f |" % (
        r["pieces"], r["ghosts"], r["piece"], " ".join(str(v) for v in r["extent"]), r["slices"],
        r["output_mib"], r["peak_mib"], r["peak_mib"] / whole["peak_mib"], r["seconds"]))
text = "\n".join(lines) + "\n"
print(text)
if args.out:
    open(args.out, "w").write(text)
