"""A ctest of the ParaView plugin: pvbatch renders one scene on 1 rank and on N ranks (mpiexec)
and the two PNGs are compared (run by /usr/bin/python3 inside one Xvfb of its own per test).

    medvis_pvbatch_test.py --ranks 2 --scene composite --outdir DIR [--max 2 --mean 0.02]
    medvis_pvbatch_test.py --ranks 2 --scene composite --reference whole --outdir DIR
    medvis_pvbatch_test.py --ranks 2 --scene mip --expect-refusal --outdir DIR
    medvis_pvbatch_test.py --ranks 1 --scene sphere --outdir DIR

Bounds are in 8-bit steps: the largest channel difference (--max) and the mean over every channel
of every pixel (--mean). --reference whole: the reference is not the 1-rank image but the N-rank
image of the phantom made whole on rank 0 (pvbatch composites through IceT only with more than
one rank, so that only this reference shares the split image's path). Each image must show the
volume (else a comparison proves nothing).
--expect-refusal: the N-rank run must print the representation's refusal and draw no volume.
With --ranks 1 and --scene sphere: the opaque sphere's nearest pixel keeps its red (the volume
stops at the scene depth, which ParaView keeps in a depth + stencil buffer).
"""

import argparse
import os
import re
import subprocess
import sys

import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from medvis_image_compare import BOUND_MAX, BOUND_MEAN, difference, read, volume_pixels  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--pvbatch", default="pvbatch")
parser.add_argument("--mpiexec", default="mpiexec")
parser.add_argument("--ranks", type=int, required=True)
parser.add_argument("--scene", required=True)
parser.add_argument("--source", default="phantom")
parser.add_argument("--size", type=int, default=300)
parser.add_argument("--outdir", required=True)
parser.add_argument("--max", type=float, default=BOUND_MAX, help="largest difference, 8-bit steps")
parser.add_argument("--mean", type=float, default=BOUND_MEAN, help="mean difference, 8-bit steps")
parser.add_argument("--expect-refusal", action="store_true")
parser.add_argument("--reference", choices=("1rank", "whole"), default="1rank",
                    help="whole: the reference is the N-rank image of the phantom made whole on "
                         "rank 0 (the same IceT path; only our pieces' seams differ)")
parser.add_argument("--pieces", action="store_true",
                    help="compare not ParaView's N-rank picture but what the N ranks drew "
                         "(each saves it: the representation's test hook), composited front to "
                         "back on the CPU, with the 1-rank picture: our pieces' seams alone")
parser.add_argument("--paraview-pythonpath", default="",
                    help="where python3-paraview was unpacked (pvbatch's PYTHONPATH only)")
args = parser.parse_args()
os.makedirs(args.outdir, exist_ok=True)


def pieces_prefix(ranks):
    return os.path.join(args.outdir, "%s-%s-%dranks-piece" % (args.source, args.scene, ranks))


def render(ranks, whole=False):
    """Runs pvbatch on `ranks` ranks; returns (png path, its output)."""
    out = os.path.join(args.outdir, "%s-%s-%dranks%s.png"
                       % (args.source, args.scene, ranks, "-whole" if whole else ""))
    for old in [out] + [pieces_prefix(ranks) + "-rank%d.%s" % (r, e)
                        for r in range(ranks) for e in ("png", "txt")]:
        if os.path.exists(old):
            os.remove(old)
    command = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
               args.pvbatch, "--force-offscreen-rendering",
               os.path.join(here, "medvis_pvbatch_scene.py"), "--scene", args.scene,
               "--source", args.source, "--size", str(args.size), "--out", out]
    if whole:
        command.append("--whole-on-rank0")
    if args.pieces and ranks > 1:
        command += ["--piece-images", pieces_prefix(ranks)]
    print("running:", " ".join(command), flush=True)
    environment = dict(os.environ)
    if args.paraview_pythonpath:
        # For pvbatch only: this interpreter imports Debian's VTK 9.1, pvbatch ParaView's VTK.
        environment["PYTHONPATH"] = args.paraview_pythonpath
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, timeout=600, env=environment)
    print(result.stdout, flush=True)
    if result.returncode != 0 or not os.path.exists(out):
        sys.exit("FAILED: pvbatch on %d ranks returned %d without %s"
                 % (ranks, result.returncode, out))
    return out, result.stdout


failures = []
if args.reference == "whole":
    if args.source != "phantom" or args.ranks < 2:
        sys.exit("FAILED: --reference whole needs the phantom and more than one rank")
    reference_path, reference_log = render(args.ranks, whole=True)
else:
    reference_path, reference_log = render(1)
reference = read(reference_path)
drawn = volume_pixels(reference)
print("reference: %d of %d pixels show the scene" % (drawn, reference.shape[0] * reference.shape[1]))
if drawn < 0.05 * reference.shape[0] * reference.shape[1]:
    failures.append("the reference image shows almost nothing (%d pixels)" % drawn)

if args.scene == "sphere":
    match = re.search(r"sphere centre pixel (\d+) (\d+)", reference_log)
    if not match:
        failures.append("the scene did not say where the sphere's centre is")
    else:
        x, y = int(match.group(1)), int(match.group(2))
        pixel = reference[y, x]
        print("sphere centre pixel (%d, %d) = %s" % (x, y, pixel))
        # Within 20/255 of pure red: ParaView's light kit tints the unlit sphere by a few steps;
        # the skull behind it, drawn over it when the depth is ignored, adds about a hundred
        # (TestMedVisSceneDepthStencil saw (238, 119, 101) there before the depth-stencil fix).
        if not (pixel[0] >= 235 and pixel[1] <= 20 and pixel[2] <= 20):
            failures.append("the opaque sphere in front of the volume is not red: the "
                            "volume was drawn over it (%s)" % pixel)
    if "Cannot read the scene's depth buffer" in reference_log:
        failures.append("the mapper could not copy ParaView's depth buffer")

def composite_pieces(ranks, log):
    """What the ranks drew, composited front to back ("over", premultiplied, 8-bit after each
    step as IceT does) in visibility order: a piece before its face neighbour on the eye's side.
    RGB on black (the premultiplied colour), rows bottom up."""
    match = re.search(r"eye (\S+) (\S+) (\S+)", log)
    if not match:
        sys.exit("FAILED: the scene did not say where the eye is")
    eye = [float(v) for v in match.groups()]
    pieces = []
    for r in range(ranks):
        png, txt = pieces_prefix(ranks) + "-rank%d.png" % r, pieces_prefix(ranks) + "-rank%d.txt" % r
        if not (os.path.exists(png) and os.path.exists(txt)):
            sys.exit("FAILED: rank %d saved no picture of its piece" % r)
        pieces.append(([float(v) for v in open(txt).read().split()], read(png, alpha=True)))

    def before(a, b):
        for axis in range(3):
            if a[0][2 * axis + 1] <= b[0][2 * axis] + 1e-6:  # a below b along axis
                return eye[axis] < a[0][2 * axis + 1]
            if b[0][2 * axis + 1] <= a[0][2 * axis] + 1e-6:
                return not eye[axis] < b[0][2 * axis + 1]
        return False
    order = []
    for piece in pieces:  # insertion by the pairwise rule (the pieces form a grid)
        i = 0
        while i < len(order) and before(order[i], piece):
            i += 1
        order.insert(i, piece)
    result = numpy.zeros_like(order[0][1])
    for _, rgba in order:
        result = numpy.round(result + (1.0 - result[:, :, 3:4] / 255.0) * rgba)
    return result[:, :, :3]


if args.ranks > 1:
    path, log = render(args.ranks)
    image = read(path)
    if args.pieces and not args.expect_refusal:
        image = composite_pieces(args.ranks, log)
    if args.expect_refusal:
        if "is not drawn with %d ranks" % args.ranks not in log:
            failures.append("no refusal message on %d ranks" % args.ranks)
        shown = volume_pixels(image)
        print("%d ranks: %d pixels show anything" % (args.ranks, shown))
        if shown != 0:
            failures.append("the refused mode still drew %d pixels" % shown)
    else:
        if image.shape != reference.shape:
            failures.append("image sizes differ: %s and %s" % (image.shape, reference.shape))
        else:
            largest, mean, over = difference(image, reference, args.max)
            print("%d ranks%s against %s (%s, %s): max %.0f/255, mean %.4f/255, %d pixels "
                  "beyond %g (bounds: max %g, mean %g)"
                  % (args.ranks, " (what they drew, composited here)" if args.pieces else "",
                     "1 rank" if args.reference == "1rank" else "the whole on rank 0",
                     args.source, args.scene, largest, mean, over, args.max,
                     args.max, args.mean))
            if volume_pixels(image) < 0.05 * image.shape[0] * image.shape[1]:
                failures.append("the %d-rank image shows almost nothing" % args.ranks)
            if largest > args.max:
                failures.append("max difference %.0f/255 > %g/255" % (largest, args.max))
            if mean > args.mean:
                failures.append("mean difference %.4f/255 > %g/255" % (mean, args.mean))

for failure in failures:
    print("FAILED:", failure)
print("medvis-pvbatch-test: %s" % ("failed" if failures else "passed"))
sys.exit(1 if failures else 0)
