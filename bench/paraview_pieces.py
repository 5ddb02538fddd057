"""Where the N-rank pieces' difference from 1 rank comes from (issue 17, a measurement, not a
test): each rank's saved picture (the representation's test hook) against the 1-rank picture,
composited with three arithmetics, beside what the 8-bit rounding of each picture alone
predicts, and where in the picture the difference lies. Written to
bench/results/paraview-pieces.md; run through bench/paraview_pieces.sh.

Per scene (composite, shaded, clip of the plugin's ctests, the head phantom 96^3) and rank count:
  round / icet / float   the pictures composited by an ideal 8-bit compositor (the *-pieces
                         tests' arithmetic), by IceT's truncating 8-bit blend, and in float
                         (rounded once): max and mean against 1 rank, in 8-bit steps
  8-bit alone            quantisation_alone() (medvis_image_compare.py): the mean that rounding
                         each picture to 8 bits gives by itself; matching "round" means the
                         pieces add nothing measurable on top (no seam, ghost or gradient error)
  signed                 the mean signed difference ("round"): a seam sampled twice or skipped
                         would brighten or darken every ray through it
  k = 1 / k >= 2         share of channels off by >= 1 where one piece, or several, drew
  near cut / inside      the same for k >= 2 within one pixel of where k changes (the cut
                         planes' outlines on the screen) and everywhere else
"""

import argparse
import os
import subprocess
import sys
import time

import numpy

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
testing = os.path.join(root, "Plugins", "ParaView", "Testing")
sys.path.insert(0, testing)
from medvis_image_compare import (BOUND_MAX, BOUND_MEAN, composite, difference,  # noqa: E402
                                  quantisation_alone, read)

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--pvbatch", default="pvbatch")
parser.add_argument("--mpiexec", default="mpiexec")
parser.add_argument("--paraview-pythonpath", default="/opt/medvis-paraview/usr/lib/python3/dist-packages")
parser.add_argument("--size", type=int, default=200, help="as the *-pieces ctests")
parser.add_argument("--ranks", type=int, nargs="+", default=[2, 4])
parser.add_argument("--scenes", nargs="+", default=["composite", "shaded", "clip"])
parser.add_argument("--workdir", required=True, help="where the PNGs go")
parser.add_argument("--out", default=os.path.join(here, "results", "paraview-pieces.md"))
args = parser.parse_args()
os.makedirs(args.workdir, exist_ok=True)


def load():
    return open("/proc/loadavg").read().split()[:3]


def render(scene, ranks):
    """pvbatch on `ranks` ranks; (1-rank picture RGB, or the ranks' pictures nearest first)."""
    out = os.path.join(args.workdir, "%s-%d.png" % (scene, ranks))
    prefix = os.path.join(args.workdir, "%s-%d-piece" % (scene, ranks))
    for old in [out] + ["%s-rank%d.%s" % (prefix, r, e) for r in range(ranks) for e in ("png", "txt")]:
        if os.path.exists(old):
            os.remove(old)
    command = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
               args.pvbatch, "--force-offscreen-rendering",
               os.path.join(testing, "medvis_pvbatch_scene.py"), "--scene", scene,
               "--size", str(args.size), "--out", out]
    if ranks > 1:
        command += ["--piece-images", prefix]
    started = time.time()
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            timeout=600, env=dict(os.environ, PYTHONPATH=args.paraview_pythonpath))
    print("%s on %d: %.0f s, rc %d" % (scene, ranks, time.time() - started, result.returncode),
          flush=True)
    if result.returncode != 0 or not os.path.exists(out):
        print(result.stdout)
        sys.exit("pvbatch failed for %s on %d ranks" % (scene, ranks))
    if ranks == 1:
        return read(out), result.stdout
    eye = [float(v) for v in
           next(line for line in result.stdout.splitlines() if "eye" in line).split()[-3:]]
    pieces = [([float(v) for v in open("%s-rank%d.txt" % (prefix, r)).read().split()],
               read("%s-rank%d.png" % (prefix, r), alpha=True)) for r in range(ranks)]

    def before(a, b):  # the tests' visibility rule (medvis_pvbatch_test.py)
        for axis in range(3):
            if a[0][2 * axis + 1] <= b[0][2 * axis] + 1e-6:
                return eye[axis] < a[0][2 * axis + 1]
            if b[0][2 * axis + 1] <= a[0][2 * axis] + 1e-6:
                return not eye[axis] < b[0][2 * axis + 1]
        return False
    order = []
    for piece in pieces:
        i = 0
        while i < len(order) and before(order[i], piece):
            i += 1
        order.insert(i, piece)
    return [rgba for _, rgba in order], result.stdout


rows = []
load_before = load()
for scene in args.scenes:
    reference, _ = render(scene, 1)
    for ranks in args.ranks:
        pictures, _ = render(scene, ranks)
        figures = {a: difference(composite(pictures, a)[:, :, :3], reference) for a in
                   ("round", "icet", "float")}
        alone, spread = quantisation_alone(pictures, "round")
        alone_icet, _ = quantisation_alone(pictures, "icet")
        signed = float((composite(pictures, "round")[:, :, :3] - reference).mean())
        off = numpy.abs(composite(pictures, "round")[:, :, :3] - reference) > 0
        k = sum((p[:, :, 3] > 0).astype(int) for p in pictures)
        edge = numpy.zeros(k.shape, dtype=bool)
        for dy, dx in ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (-1, -1), (1, -1), (-1, 1)):
            edge |= numpy.roll(numpy.roll(k, dy, 0), dx, 1) != k

        def rate(mask):
            return "%.3f (%d px)" % (off[mask].mean() if mask.any() else 0.0, mask.sum())
        met = figures["round"][0] <= BOUND_MAX and figures["round"][1] <= BOUND_MEAN
        rows.append("| %s | %d | %.0f / %.4f | %.0f / %.4f | %.0f / %.4f | %.4f +- %.4f (icet %.4f) "
                    "| %+.4f | %s | %s | %s | %s | %s |"
                    % (scene, ranks, figures["round"][0], figures["round"][1], figures["icet"][0],
                       figures["icet"][1], figures["float"][0], figures["float"][1], alone, spread,
                       alone_icet, signed, rate(k == 1), rate(k >= 2), rate((k >= 2) & edge),
                       rate((k >= 2) & ~edge), "met" if met else "NOT met"))
        print(rows[-1], flush=True)
load_after = load()

with open(args.out, "w") as report:
    report.write("""# ParaView plugin: where the N-rank pieces' difference comes from (issue 17)

Written by `bench/paraview_pieces.sh` (bench/paraview_pieces.py says what each column is; a
measurement, not a test). pvbatch of Debian's ParaView 5.11 (Mesa llvmpipe, Xvfb), %d x %d
pixels, the head phantom 96^3 at a quarter-voxel step, the scenes of the plugin's ctests; each
rank saves what it drew (8-bit premultiplied RGBA, what IceT reads back and composites),
composited here in visibility order against the 1-rank picture. Issue 17's bound: max <= %g/255,
mean <= %g/255 over every channel of every pixel, on the ideal compositor's figure ("round",
what the Ranks2.*-pieces ctests assert). Load average (1, 5, 15 min) before: %s, after: %s (2
cores; the figures do not depend on the load, only the run times do).

| scene | ranks | round max / mean | IceT max / mean | float max / mean | 8-bit alone (mean) | signed | off, k = 1 | off, k >= 2 | k >= 2 near cut | k >= 2 inside | bound |
|---|---|---|---|---|---|---|---|---|---|---|---|
""" % (args.size, args.size, BOUND_MAX, BOUND_MEAN, " ".join(load_before), " ".join(load_after)))
    report.write("\n".join(rows) + "\n")
print("wrote", args.out)
