"""A ctest of the ParaView plugin: pvbatch renders one scene on 1 rank and on N ranks (mpiexec)
and the two PNGs are compared (run by /usr/bin/python3 inside one Xvfb of its own per test).

    medvis_pvbatch_test.py --ranks 2 --scene composite --outdir DIR [--max 2 --mean 0.02]
    medvis_pvbatch_test.py --ranks 2 --scene composite --reference whole --outdir DIR
    medvis_pvbatch_test.py --ranks 2 --scene mip --expect-refusal --outdir DIR
    medvis_pvbatch_test.py --ranks 1 --scene sphere --outdir DIR
    medvis_pvbatch_test.py --rendered --ranks 2 --scene composite --pieces --outdir DIR

Bounds are in 8-bit steps: the largest channel difference (--max) and the mean over every channel
of every pixel (--mean). --reference whole: the reference is not the 1-rank image but the N-rank
image of the phantom made whole on rank 0 (pvbatch composites through IceT only with more than
one rank, so that only this reference shares the split image's path). Each image must show the
volume (else a comparison proves nothing).
--expect-refusal: the N-rank run must print the representation's refusal and draw no volume.
With --ranks 1 and --scene sphere: the opaque sphere's nearest pixel keeps its red (the volume
stops at the scene depth, which ParaView keeps in a depth + stencil buffer).
--rendered: pvbatch is not run here; the 1-rank and N-rank pictures (and the pieces) are those
the fixtures medvis_pvbatch_render.py wrote into --outdir, and the log read is this scene's part
of that run's log (between its "scene ... begin" and "end" lines) only. The same assertions and
bounds; a missing picture, log or log part fails the test.
--rendered --server-dir DIR: the N-rank picture, its pieces and its log part are those a pvpython
client got from an N-rank pvserver (the fixture medvis_pvserver_render.py, into DIR), held to
the same bounds against pvbatch's 1 rank; besides, the client's picture must equal pvbatch's on
N ranks (--server-max, default 0: ParaView delivers still renders losslessly), and the client's
other renders (medvis_pvbatch_scene.py --client-checks) must have been drawn by the server's
ranks and leave the scene's picture unchanged (OUT-again.png, max 0).
"""

import argparse
import os
import re
import subprocess
import sys

import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from medvis_paraview_env import paraview_environment  # noqa: E402
from medvis_image_compare import (BOUND_MAX, BOUND_MEAN, composite, difference,  # noqa: E402
                                  quantisation_alone, read, visibility_order,
                                  volume_pixels)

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
                         "back on the CPU by an ideal 8-bit compositor (exact 'over', rounded "
                         "after each step), with the 1-rank picture: our pieces' seams plus the "
                         "8-bit rounding of each rank's picture. IceT itself truncates in its "
                         "8-bit blend (more error): that figure is printed, not asserted. MIP "
                         "and MinIP: each pixel from the rank of the nearest depth, as IceT's "
                         "z-buffer compositing")
parser.add_argument("--rendered", action="store_true",
                    help="compare what the medvis_pvbatch_render.py fixtures wrote into --outdir "
                         "(--size is theirs then)")
parser.add_argument("--server-dir", metavar="DIR",
                    help="with --rendered: the N-rank pictures come from a pvserver and its "
                         "pvpython client (medvis_pvserver_render.py wrote DIR); see above")
parser.add_argument("--server-max", type=float, default=0.0,
                    help="--server-dir: largest difference of the client's picture from "
                         "pvbatch's on as many ranks, 8-bit steps")
parser.add_argument("--paraview-pythonpath", default="",
                    help="where python3-paraview was unpacked (pvbatch's PYTHONPATH only)")
args = parser.parse_args()
os.makedirs(args.outdir, exist_ok=True)
if args.rendered and args.reference == "whole":
    sys.exit("FAILED: --rendered has no whole-on-rank-0 pictures (the fixtures draw none)")
if args.server_dir and not (args.rendered and args.ranks > 1):
    sys.exit("FAILED: --server-dir needs --rendered and more than one rank")


def nranks_dir(ranks):
    """Where the pictures of `ranks` ranks are: the pvserver run's (--server-dir) for N."""
    return args.server_dir if args.server_dir and ranks == args.ranks else args.outdir


def pieces_prefix(ranks):
    return os.path.join(nranks_dir(ranks), "%s-%s-%dranks-piece" % (args.source, args.scene, ranks))


def rendered(ranks, directory=None):
    """The picture the fixture drew on `ranks` ranks and this scene's part of its log: (png
    path, log part). Fails the test when either is missing or the scene failed."""
    directory = directory or nranks_dir(ranks)
    out = os.path.join(directory, "%s-%s-%dranks.png" % (args.source, args.scene, ranks))
    log_path = os.path.join(directory, "render-%dranks.log" % ranks)
    if not os.path.exists(log_path):
        sys.exit("FAILED: no log of the %d-rank run (%s)" % (ranks, log_path))
    log = open(log_path).read()
    name = "%s-%s" % (args.source, args.scene)
    match = re.search(r"^medvis-pvbatch: scene %s begin$(.*?)^medvis-pvbatch: scene %s end"
                      % (re.escape(name), re.escape(name)), log, re.M | re.S)
    if not match:
        sys.exit("FAILED: the %d-rank run did not draw the scene %s (%s)" % (ranks, name, log_path))
    part = match.group(1)
    print("%s, scene %s:%s" % (log_path, name, part), flush=True)
    if "scene %s FAILED" % name in part:
        sys.exit("FAILED: the %d-rank run failed to draw the scene %s" % (ranks, name))
    if "medvis-pvbatch: wrote %s" % out not in part or not os.path.exists(out):
        sys.exit("FAILED: the %d-rank run left no %s" % (ranks, out))
    return out, part


def render(ranks, whole=False):
    """Runs pvbatch on `ranks` ranks (with --rendered: reads what the fixture drew); returns
    (png path, its output)."""
    if args.rendered:
        return rendered(ranks)
    out = os.path.join(args.outdir, "%s-%s-%dranks%s.png"
                       % (args.source, args.scene, ranks, "-whole" if whole else ""))
    for old in [out] + [pieces_prefix(ranks) + "-rank%d.%s" % (r, e)
                        for r in range(ranks) for e in ("png", "txt", "depth", "piece")]:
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
    environment = paraview_environment(args.paraview_pythonpath)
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

if args.scene == "preset":
    # The preset took the place of ParaView's functions: the error for the unknown name first,
    # then a picture unlike the composite scene's (the same source, ParaView's functions).
    if "no preset named 'NoSuchPreset'" not in reference_log:
        failures.append("no error for the unknown preset name")
    scene = args.scene
    args.scene = "composite"
    other = read(rendered(1)[0])
    args.scene = scene
    if other.shape == reference.shape:
        largest, mean, _ = difference(reference, other, 0)
        print("preset against ParaView's functions (the composite scene): max %.0f/255, mean "
              "%.2f/255" % (largest, mean))
        if not mean > 5.0:
            failures.append("the preset's picture is the composite one's: the preset was not "
                            "applied (mean %.2f/255)" % mean)
    else:
        failures.append("the composite scene's picture has another size: %s" % (other.shape,))
    # Then None: ParaView's functions back, the composite scene's very picture.
    none = os.path.splitext(reference_path)[0] + "-none.png"
    if not os.path.exists(none):
        failures.append("the scene left no %s" % none)
    else:
        back = read(none)
        largest = difference(back, other, 0)[0] if back.shape == other.shape else 255.0
        print("preset None against the composite scene: max %.0f/255 (must be 0)" % largest)
        if largest != 0.0:
            failures.append("MedVisPreset None did not bring ParaView's functions back "
                            "(max %.0f/255)" % largest)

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

def piece_pictures(ranks, log):
    """What the ranks drew (premultiplied RGBA, rows bottom up) in visibility order, nearest
    first: a piece before its face neighbour on the eye's side."""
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
    return visibility_order(eye, pieces)


# Scenes whose ranks are composited by depth, not by "over" (vtkMedVisVolumeRepresentation).
DEPTH_SCENES = ("mip", "minip")
# The ghost levels "MedVis Volume" asks its input for (vtkMedVisVolumeRepresentation's
# GhostLevels).
GHOST_LEVELS = 2


def check_slabs(ranks, log):
    """--source dicom on several ranks: the MedVis DICOM reader cut ParaView's pieces into slabs
    of whole slices (its SlabPieces), so that each rank decoded only its own slices and the
    ghost slices around them, as the reader's own count says (printed per rank by the scene from
    the test hook's .piece files). Neighbouring pieces share one plane of points, so the ranks
    together decode the stack once plus, per cut, that plane and the ghost slices on both sides."""
    match = re.search(r"whole extent (-?\d+) (-?\d+) (-?\d+) (-?\d+) (-?\d+) (-?\d+)", log)
    if not match:
        failures.append("the scene did not say the data's whole extent")
        return
    whole = [int(v) for v in match.groups()]
    slices = whole[5] - whole[4] + 1
    found = re.findall(r"rank (\d+) piece extent ([-\d ]+) own ([-\d ]+) decoded slices (-?\d+)",
                       log)
    if sorted(int(r) for r, _, _, _ in found) != list(range(ranks)):
        failures.append("not every rank said what it decoded: %s" % found)
        return
    owns, total = [], 0
    for r, extent, own, decoded in sorted(found, key=lambda f: int(f[0])):
        extent, own, decoded = ([int(v) for v in extent.split()], [int(v) for v in own.split()],
                                int(decoded))
        total += decoded
        owns.append(own)
        print("rank %s decoded %d slices: piece extent %s, own %s" % (r, decoded, extent, own))
        if extent[:4] != whole[:4] or own[:4] != whole[:4]:
            failures.append("rank %s's piece is not a slab of whole slices: %s (whole %s)"
                            % (r, extent, whole))
        if decoded != extent[5] - extent[4] + 1:
            failures.append("rank %s decoded %d slices for a piece of %d" %
                            (r, decoded, extent[5] - extent[4] + 1))
        if extent[4] < own[4] - GHOST_LEVELS or extent[5] > own[5] + GHOST_LEVELS:
            failures.append("rank %s decoded more than its slab and %d ghost slices on each side: "
                            "%s, own %s" % (r, GHOST_LEVELS, extent, own))
    owns.sort(key=lambda o: o[4])
    tiled = (owns[0][4] == whole[4] and owns[-1][5] == whole[5] and
             all(a[5] == b[4] for a, b in zip(owns, owns[1:])))
    if not tiled:
        failures.append("the ranks' own slabs do not tile the %d slices: %s" % (slices, owns))
    bound = slices + (ranks - 1) * (1 + 2 * GHOST_LEVELS)
    print("%d ranks decoded %d slices together, of %d (bound: %d, the stack once plus per cut "
          "the shared plane and %d ghost slices on each side)"
          % (ranks, total, slices, bound, GHOST_LEVELS))
    if total > bound:
        failures.append("the ranks decoded %d slices together, more than %d" % (total, bound))


def depth_composite(ranks):
    """Each pixel from the rank whose depth there is nearest (as IceT's z-buffer compositing;
    a rank that drew nothing left the cleared depth 1 and colour 0). RGBA, rows bottom up."""
    colours, depths = [], []
    for r in range(ranks):
        base = pieces_prefix(ranks) + "-rank%d" % r
        if not (os.path.exists(base + ".png") and os.path.exists(base + ".depth")):
            sys.exit("FAILED: rank %d saved no picture or depth of its piece" % r)
        colour = read(base + ".png", alpha=True)
        depth = numpy.fromfile(base + ".depth", dtype=numpy.float32)
        if depth.size != colour.shape[0] * colour.shape[1]:
            sys.exit("FAILED: rank %d's depth has %d values for %s pixels"
                     % (r, depth.size, colour.shape[:2]))
        colours.append(colour)
        depths.append(depth.reshape(colour.shape[:2]))
    nearest = numpy.argmin(numpy.stack(depths), axis=0)  # ties: the lower rank
    return numpy.take_along_axis(numpy.stack(colours), nearest[None, :, :, None], axis=0)[0]


def server_checks(client_path, log):
    """--server-dir: the client's picture is pvbatch's on as many ranks, and the client's other
    renders (--client-checks) were drawn by the server's ranks and left the picture unchanged."""
    batch_path, _ = rendered(args.ranks, args.outdir)
    client, batch = read(client_path), read(batch_path)
    if client.shape != batch.shape:
        failures.append("client and pvbatch image sizes differ: %s and %s"
                        % (client.shape, batch.shape))
    else:
        largest, mean, over = difference(client, batch, args.server_max)
        print("pvserver + pvpython client (%d ranks) against pvbatch (%d ranks), %s %s: max "
              "%.0f/255, mean %.4f/255, %d pixels beyond %g (bound: max %g)"
              % (args.ranks, args.ranks, args.source, args.scene, largest, mean, over,
                 args.server_max, args.server_max))
        if largest > args.server_max:
            failures.append("the client's picture differs from pvbatch's by %.0f/255 > %g/255"
                            % (largest, args.server_max))
    base = os.path.splitext(client_path)[0]
    again = base + "-again.png"
    if not os.path.exists(again) or "wrote %s" % again not in log:
        failures.append("the client's checks left no %s" % again)
    else:
        largest, mean, _ = difference(read(again), client)
        print("after interactive renders and a resized screenshot, the scene's picture again: "
              "max %.0f/255, mean %.4f/255 from the first (bound: max 0)" % (largest, mean))
        if largest > 0:
            failures.append("the scene's picture changed after the client's other renders "
                            "(max %.0f/255)" % largest)
    resized = base + "-resized.png"
    if not os.path.exists(resized) or volume_pixels(read(resized)) < 0.05 * client.size / 3:
        failures.append("the resized screenshot %s is missing or shows almost nothing" % resized)
    # Every server rank drew in every render the client asked for (each rank's test-hook
    # picture is deleted before each and written by the rank's draw): none was left out of the
    # representation's all-reduce, and none hung.
    size = "(%d, %d)" % (client.shape[1], client.shape[0])
    for what in (r"interactive render \(LODThreshold 1e\+06\)", r"interactive render "
                 r"\(LODThreshold 0\)", r"resized\.png", r"again\.png"):
        match = re.search(what + r".*server ranks drew[^:]*: (.*)$", log, re.M)
        if not match:
            failures.append("the log does not say what the server's ranks drew in %s" % what)
            continue
        drew = re.findall(r"rank (\d+) (None|\(\d+, \d+\))", match.group(1))
        print("%s: server ranks drew %s" % (what.replace("\\", ""), match.group(1)))
        if len(drew) != args.ranks or any(d == "None" for _, d in drew):
            failures.append("not every server rank drew in %s: %s" % (what, match.group(1)))
        elif "again" in what and any(d != size for _, d in drew):
            failures.append("the scene's picture again was drawn at another size: %s"
                            % match.group(1))
    if not re.search(r"interactive render \(LODThreshold 0\).*used LOD 1", log):
        failures.append("the client's interactive render did not use the level of detail")


if args.ranks > 1:
    path, log = render(args.ranks)
    image = read(path)
    pictures = None
    saved = image
    if args.server_dir and not args.expect_refusal:
        server_checks(path, log)
    if args.source == "dicom" and args.pieces:
        check_slabs(args.ranks, log)
    if args.pieces and not args.expect_refusal and args.scene in DEPTH_SCENES:
        # MIP and MinIP on several ranks: each rank wrote its extreme as depth and IceT keeps
        # the nearest (z-buffer compositing, ICET_COMPOSITE_MODE_Z_BUFFER): done here alike.
        image = depth_composite(args.ranks)[:, :, :3]
        # That ParaView composited by depth indeed (the representation asked for no ordered
        # compositing): its saved picture must be far nearer the depth composite than the
        # "over" composite of the same pictures in visibility order (measured: 2-4 ranks,
        # 0.08-0.18/255 against 0.9-7.8/255).
        by_depth = difference(saved, image)[1]
        by_over = difference(saved, composite(piece_pictures(args.ranks, log), "round")[:, :, :3])[1]
        print("ParaView's saved picture against the depth composite: mean %.4f/255, against "
              "\"over\" in visibility order: %.4f/255" % (by_depth, by_over))
        if not by_depth < 0.25 * by_over:
            failures.append("ParaView's saved picture is not the depth composite of the ranks' "
                            "pictures (mean %.4f/255 from it, %.4f/255 from \"over\")"
                            % (by_depth, by_over))
    elif args.pieces and not args.expect_refusal:
        # What is asserted: an ideal 8-bit compositor ("over", rounded after each step).
        pictures = piece_pictures(args.ranks, log)
        image = composite(pictures, "round")[:, :, :3]
    if args.expect_refusal:
        # With --server-dir `log` is the pvpython client's: the refusal the server's root rank
        # wrote must have reached the client's output (vtkPVProgressHandler forwards it).
        refusals = [line for line in log.splitlines() if "is not drawn with %d ranks" % args.ranks
                    in line]
        for line in refusals:
            print("%s got: %s" % ("the client" if args.server_dir else "pvbatch", line[:300]))
        if not refusals:
            failures.append("no refusal message on %d ranks%s" % (
                args.ranks, " in the client's output" if args.server_dir else ""))
        elif args.server_dir:
            # Forwarded, not the client's own representation's: the object it names is the one
            # on the server's root rank (each process prints its own object's address).
            server_log = os.path.join(args.server_dir, "pvserver-%dranks.log" % args.ranks)
            server_text = open(server_log).read() if os.path.exists(server_log) else ""
            for line in refusals:
                match = re.search(r"vtkMedVisVolumeRepresentation \((0x[0-9a-f]+)\)", line)
                root = match and re.search(r"\[pvserver\.0 .*vtkMedVisVolumeRepresentation \(%s\)"
                                           % match.group(1), server_text)
                print("  names %s: %s" % (match.group(1) if match else "no object",
                                          "the server root's representation" if root else
                                          "no representation of the server's root rank"))
                if not root:
                    failures.append("the client's refusal is not the server root's (%s)"
                                    % server_log)
        if args.scene == "mipsphere":
            # The opaque red sphere stays; the grey MIP must not show (green and blue > 24:
            # the sphere's red gets at most a 20/255 tint, see the sphere scene).
            shown = int(numpy.count_nonzero(image[:, :, 1:3].min(axis=2) > 24))
        else:
            shown = volume_pixels(image)
        print("%d ranks: %d pixels show the volume" % (args.ranks, shown))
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
            if args.pieces and args.scene in DEPTH_SCENES:
                # MIP and MinIP: ParaView's own saved picture (with a pvserver: the client's),
                # IceT's depth composite with FXAA off (medvis_pvbatch_scene.py; ParaView 5.11's
                # default FXAA smooths the composited picture's edges only), is held to the
                # same bounds: the nearest depth picks one rank's 8-bit colour, no arithmetic.
                saved_max, saved_mean, saved_over = difference(saved, reference, args.max)
                print("  ParaView's saved %d-rank picture against 1 rank: max %.0f/255, mean "
                      "%.4f/255, %d pixels beyond %g (bounds: max %g, mean %g)"
                      % (args.ranks, saved_max, saved_mean, saved_over, args.max, args.max,
                         args.mean))
                if saved_max > args.max:
                    failures.append("ParaView's saved picture: max difference %.0f/255 > %g/255"
                                    % (saved_max, args.max))
                if saved_mean > args.mean:
                    failures.append("ParaView's saved picture: mean difference %.4f/255 > "
                                    "%g/255" % (saved_mean, args.mean))
            elif args.pieces:
                # Reported, not asserted: ParaView's own saved picture: IceT's truncating 8-bit
                # "over" (below) puts its mean above the bound (docs/PARAVIEW.md).
                saved_max, saved_mean, saved_over = difference(saved, reference, args.max)
                print("  reported, not tested: ParaView's saved %d-rank picture against 1 rank: "
                      "max %.0f/255, mean %.4f/255, %d pixels beyond %g"
                      % (args.ranks, saved_max, saved_mean, saved_over, args.max))
            if pictures is not None:
                # Reported, not asserted: IceT's own arithmetic (truncating) on the same
                # pictures, and what the 8-bit rounding of each picture alone predicts.
                icet = composite(pictures, "icet")[:, :, :3]
                icet_max, icet_mean, _ = difference(icet, reference, args.max)
                alone, spread = quantisation_alone(pictures, "round")
                print("  reported, not tested: with IceT's truncating 8-bit blend max %.0f/255, "
                      "mean %.4f/255; 8-bit rounding of each picture alone predicts mean "
                      "%.4f/255 (+- %.4f)" % (icet_max, icet_mean, alone, spread))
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
