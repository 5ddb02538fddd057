"""N-rank pictures of the ParaView plugin against their references (a measurement, not a test):
the scenes of the plugin's ctests (Plugins/ParaView/Testing/medvis_pvbatch_scene.py) drawn by
pvbatch on 1, 2 and 4 ranks, written to bench/results/paraview-parity.md with issue 17's bounds
(max <= 2/255, mean <= 0.02/255) and whether each row meets them. Run through
bench/paraview_parity.sh (one Xvfb for every pvbatch run, the plugin from the build tree).

Three comparisons per scene and rank count, because two different things differ:
  split vs 1 rank      what a user sees: ParaView's parallel compositing and our pieces' seams
  whole vs 1 rank      the phantom made whole on rank 0 (SplitAcrossRanks off), drawn on N ranks:
                       only ParaView's path differs (IceT composites N ranks; pvbatch on one rank
                       does not composite through IceT at all), our mapper draws the same data
  split vs whole       both through IceT on N ranks: only our pieces' seams differ
and, for the composite scene on 2 ranks, the same "whole vs 1 rank" with ParaView's own Volume
representation (vtkSmartVolumeMapper), which shares ParaView's path but none of our code.
"""

import argparse
import os
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
testing = os.path.join(root, "Plugins", "ParaView", "Testing")
sys.path.insert(0, testing)
from medvis_image_compare import BOUND_MAX, BOUND_MEAN, difference, read, volume_pixels  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--pvbatch", default="pvbatch")
parser.add_argument("--mpiexec", default="mpiexec")
parser.add_argument("--paraview-pythonpath", default="/opt/medvis-paraview/usr/lib/python3/dist-packages")
parser.add_argument("--size", type=int, default=300)
parser.add_argument("--workdir", required=True, help="where the PNGs go")
parser.add_argument("--out", default=os.path.join(here, "results", "paraview-parity.md"))
args = parser.parse_args()
os.makedirs(args.workdir, exist_ok=True)


def render(source, scene, ranks, whole=False, representation="MedVis Volume"):
    tag = "%s-%s-%d%s%s" % (source, scene, ranks, "-whole" if whole else "",
                            "-pv" if representation != "MedVis Volume" else "")
    out = os.path.join(args.workdir, tag + ".png")
    if os.path.exists(out):
        os.remove(out)
    command = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
               args.pvbatch, "--force-offscreen-rendering",
               os.path.join(testing, "medvis_pvbatch_scene.py"), "--scene", scene,
               "--source", source, "--size", str(args.size), "--out", out,
               "--representation", representation]
    if whole:
        command.append("--whole-on-rank0")
    environment = dict(os.environ, PYTHONPATH=args.paraview_pythonpath)
    started = time.time()
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            timeout=600, env=environment)
    print("%s: %.0f s, rc %d" % (tag, time.time() - started, result.returncode), flush=True)
    if result.returncode != 0 or not os.path.exists(out):
        print(result.stdout)
        sys.exit("pvbatch failed for %s" % tag)
    image = read(out)
    if volume_pixels(image) < 0.05 * image.shape[0] * image.shape[1]:
        sys.exit("%s shows almost nothing: no comparison" % tag)
    return image


rows = []


def compare(scene, source, ranks, what, image, reference):
    largest, mean, over = difference(image, reference)
    met = largest <= BOUND_MAX and mean <= BOUND_MEAN
    rows.append("| %s | %s | %d | %s | %.0f | %.4f | %d | %s |"
                % (source, scene, ranks, what, largest, mean, over, "met" if met else "NOT met"))
    print(rows[-1], flush=True)


for scene in ("composite", "shaded", "clip"):
    one = render("phantom", scene, 1)
    for ranks in (2, 4):
        split = render("phantom", scene, ranks)
        whole = render("phantom", scene, ranks, whole=True)
        compare(scene, "phantom", ranks, "split vs 1 rank", split, one)
        compare(scene, "phantom", ranks, "whole vs 1 rank (ParaView's path)", whole, one)
        compare(scene, "phantom", ranks, "split vs whole (our seams)", split, whole)
# ParaView's own Volume representation on the same scene: ParaView's path without our code.
pv_one = render("phantom", "composite", 1, representation="Volume")
pv_whole = render("phantom", "composite", 2, whole=True, representation="Volume")
compare("composite", "phantom", 2, "ParaView's Volume: whole vs 1 rank", pv_whole, pv_one)
# ParaView's Wavelet is always split (no whole-on-rank-0 reference).
compare("composite", "wavelet", 2, "split vs 1 rank",
        render("wavelet", "composite", 2), render("wavelet", "composite", 1))

with open(args.out, "w") as report:
    report.write("""# ParaView plugin: N ranks against the reference (issue 17)

Written by `bench/paraview_parity.sh` (bench/paraview_parity.py; a measurement, not a test: these
comparisons do not meet issue 17's bounds yet, so they are not in ctest). pvbatch of Debian's
ParaView 5.11 (Mesa llvmpipe, Xvfb), %d x %d pixels, the scenes of the plugin's ctests
(Plugins/ParaView/Testing/medvis_pvbatch_scene.py: the head phantom 96^3, a quarter-voxel step).
Bound: max <= %g/255 and mean <= %g/255 (8-bit steps, largest channel difference; mean over
every channel of every pixel); "beyond" counts the pixels whose difference exceeds %g.

- split vs 1 rank: what a user sees (ParaView's parallel path and our pieces' seams).
- whole vs 1 rank: the phantom whole on rank 0 (MedVisHeadPhantom SplitAcrossRanks = 0) drawn on
  N ranks: the same data through IceT's compositing, which pvbatch on one rank does not use.
- split vs whole: both through IceT on N ranks; only the pieces' seams differ (the global sample
  lattice on, two ghost levels: see docs/PARAVIEW.md).
- ParaView's Volume: the same "whole vs 1 rank" with ParaView's own representation.

| source | scene | ranks | comparison | max /255 | mean /255 | beyond | bound |
|---|---|---|---|---|---|---|---|
""" % (args.size, args.size, BOUND_MAX, BOUND_MEAN, BOUND_MAX))
    report.write("\n".join(rows) + "\n")
print("wrote", args.out)
