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

A second table, "ParaView's saved pictures" (--saved-scenes; one pvbatch per rank count draws
them all, as the ctest fixtures do): ParaView's own saved N-rank picture (FXAA off) against its
1-rank picture, beside what the ranks drew composited here (by the nearest depth for MIP and
MinIP, as IceT's z-buffer compositing; by the ideal 8-bit "over" for composite), and for MIP and
MinIP how near the saved picture is to the depth composite and to the "over" composite of the
same pictures in visibility order (the Ranks*.mip/minip-pieces ctests assert the first far below
the second: ParaView composited by depth). The sources as the ctests draw them: the head phantom,
the Wavelet, the CT reduced to a .vti (--ct-file, the fixture MedVis.ParaView.CT's), the CT's
DICOM files read by the plugin's reader (--dicom-dir), with each rank's decoded slices.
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
                                  quantisation_alone, read, visibility_order)

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--pvbatch", default="pvbatch")
parser.add_argument("--mpiexec", default="mpiexec")
parser.add_argument("--paraview-pythonpath", default="/opt/medvis-paraview/usr/lib/python3/dist-packages")
parser.add_argument("--size", type=int, default=200, help="as the *-pieces ctests")
parser.add_argument("--ranks", type=int, nargs="+", default=[2, 4])
parser.add_argument("--scenes", nargs="+", default=["composite", "shaded", "clip"])
parser.add_argument("--workdir", required=True, help="where the PNGs go")
parser.add_argument("--out", default=os.path.join(here, "results", "paraview-pieces.md"))
parser.add_argument("--saved-scenes", nargs="*",
                    default=["phantom/mip", "wavelet/minip", "ct/composite", "dicom/mip"],
                    help="SOURCE/SCENE for the second table (none: no second table)")
parser.add_argument("--ct-file", default=os.path.join(root, "build", "Testing", "Temporary",
                                                      "paraview", "ct-wholebody-4x4x2.vti"),
                    help="the CT reduced to a .vti (ctest -R MedVis.ParaView.CT writes it)")
parser.add_argument("--dicom-dir", default=os.path.join(root, "..", "shared", "data",
                                                        "ct-wholebody-tcga-thca"))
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
    return visibility_order(eye, pieces), result.stdout


def render_saved(specs, ranks):
    """One pvbatch on `ranks` ranks draws the scenes `specs` (SOURCE/SCENE) in turn, as the
    ctest fixtures do (medvis_pvbatch_scene.py --scenes). Returns per spec: ParaView's saved
    picture (RGB), the ranks' pictures nearest first and their depth composite (RGB; None on
    1 rank), and the scene's part of pvbatch's output."""
    outdir = os.path.join(args.workdir, "saved-%d" % ranks)
    os.makedirs(outdir, exist_ok=True)
    for name in os.listdir(outdir):
        os.remove(os.path.join(outdir, name))
    scenes = ["%s/%d%s" % (spec, args.size, "/pieces" if ranks > 1 else "") for spec in specs]
    command = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
               args.pvbatch, "--force-offscreen-rendering",
               os.path.join(testing, "medvis_pvbatch_scene.py"), "--outdir", outdir,
               "--ct-file", args.ct_file, "--dicom-dir", args.dicom_dir, "--scenes"] + scenes
    started = time.time()
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            timeout=900, env=dict(os.environ, PYTHONPATH=args.paraview_pythonpath))
    print("saved scenes on %d: %.0f s, rc %d" % (ranks, time.time() - started, result.returncode),
          flush=True)
    if result.returncode != 0 or "%d scenes drawn" % len(scenes) not in result.stdout:
        print(result.stdout)
        sys.exit("pvbatch failed for the saved scenes on %d ranks" % ranks)
    found = {}
    for spec in specs:
        name = spec.replace("/", "-")
        part = result.stdout.split("scene %s begin" % name, 1)[1].split("scene %s end" % name)[0]
        if "FAILED" in part:
            print(part)
            sys.exit("pvbatch failed to draw %s on %d ranks" % (spec, ranks))
        base = os.path.join(outdir, "%s-%dranks" % (name, ranks))
        saved = read(base + ".png")
        if ranks == 1:
            found[spec] = (saved, None, None, part)
            continue
        eye = [float(v) for v in
               next(line for line in part.splitlines() if "eye" in line).split()[-3:]]
        bounds, colours, depths = [], [], []
        for r in range(ranks):
            piece = "%s-piece-rank%d" % (base, r)
            bounds.append([float(v) for v in open(piece + ".txt").read().split()])
            colours.append(read(piece + ".png", alpha=True))
            depths.append(numpy.fromfile(piece + ".depth", dtype=numpy.float32)
                          .reshape(colours[-1].shape[:2]))
        # The nearest depth per pixel, ties to the lower rank (as medvis_pvbatch_test.py).
        nearest = numpy.argmin(numpy.stack(depths), axis=0)
        by_depth = numpy.take_along_axis(numpy.stack(colours), nearest[None, :, :, None],
                                         axis=0)[0][:, :, :3]
        found[spec] = (saved, visibility_order(eye, list(zip(bounds, colours))), by_depth, part)
    return found


def decoded_slices(part):
    """The slices each rank's DICOM reader decoded, as the scene printed them ("-": none)."""
    counts = [line.split("decoded slices ")[1].strip() for line in part.splitlines()
              if "piece extent" in line and "decoded slices" in line]
    return " / ".join(counts) if counts and counts[0] != "-1" else "-"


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
saved_rows = []
specs = [spec for spec in args.saved_scenes
         if not (spec.startswith("ct/") and not os.path.exists(args.ct_file)) and
         not (spec.startswith("dicom/") and not os.path.isdir(args.dicom_dir))]
skipped = [spec for spec in args.saved_scenes if spec not in specs]
if specs:
    references = render_saved(specs, 1)
    for ranks in args.ranks:
        drawn = render_saved(specs, ranks)
        for spec in specs:
            reference = references[spec][0]
            saved, pictures, by_depth, part = drawn[spec]
            depth_scene = spec.split("/")[1] in ("mip", "minip")
            over_composite = composite(pictures, "round")[:, :, :3]
            ours = by_depth if depth_scene else over_composite
            saved_max, saved_mean, _ = difference(saved, reference)
            ours_max, ours_mean, _ = difference(ours, reference)
            near = ("%.4f / %.4f" % (difference(saved, by_depth)[1],
                                     difference(saved, over_composite)[1])
                    if depth_scene else "-")
            saved_rows.append("| %s | %d | %.0f / %.4f | %s | %.0f / %.4f | %s | %s |"
                              % (spec, ranks, saved_max, saved_mean,
                                 "nearest depth" if depth_scene else "ideal 8-bit \"over\"",
                                 ours_max, ours_mean, near, decoded_slices(part)))
            print(saved_rows[-1], flush=True)
load_after = load()

SAVED_HEADER = """
## ParaView's saved pictures (FXAA off), and whether ParaView composited MIP and MinIP by depth

One pvbatch per rank count draws these scenes in turn (as the ctest fixtures do), %d x %d.
*saved vs 1 rank*: ParaView's saved N-rank picture (IceT's compositing: by the nearest depth
for MIP and MinIP, its truncating 8-bit "over" for composite) against its 1-rank picture.
*ranks composited here*: what the ranks drew (the representation's test hook), composited as
named, against 1 rank (what the *-pieces ctests assert). *saved vs depth / vs "over"* (MIP and
MinIP): ParaView's saved picture against the depth composite and against the "over" composite
of the same pictures in visibility order, mean in 8-bit steps: ParaView composited by depth when
the first is far below the second. *slices decoded*: each rank's DICOM reader's own count (its
SlabPieces, on in the plugin's proxy: slabs of whole slices, 2 ghost slices each side).
Sources: phantom (the head phantom 96^3), wavelet (ParaView's Wavelet 81^3), ct (the whole-body
CT averaged 4 x 4 x 2 to 128 x 128 x 134, a .vti read by ParaView's XML reader), dicom (the same
CT at 512 x 512 x 269 from its DICOM files).%s

| source/scene | ranks | saved vs 1 rank max / mean | ranks composited by | ranks composited here vs 1 rank max / mean | saved vs depth / vs "over" (mean) | slices decoded per rank |
|---|---|---|---|---|---|---|
"""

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
    if saved_rows:
        report.write(SAVED_HEADER % (args.size, args.size, (" Not drawn (no data): %s."
                                                           % ", ".join(skipped)) if skipped else ""))
        report.write("\n".join(saved_rows) + "\n")
print("wrote", args.out)
