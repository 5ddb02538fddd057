"""Scenes drawn with the "MedVis Volume" representation, each saved as a PNG (run by pvbatch on any
number of ranks, or by pvpython connected to a pvserver with --connect; the plugin is loaded from
PV_PLUGIN_PATH).

    pvbatch --force-offscreen-rendering medvis_pvbatch_scene.py --scene composite --out a.png
    pvbatch --force-offscreen-rendering medvis_pvbatch_scene.py --outdir DIR \\
        --scenes phantom/composite/200/pieces phantom/average/300 wavelet/minip/200/pieces
    pvpython --force-offscreen-rendering medvis_pvbatch_scene.py --connect localhost:11111 ...

Scenes: composite, shaded, mip, minip, average, clip (two planes, cut away), window (a narrow
window with below/above overrides), sphere (an opaque ParaView sphere half inside the volume),
mipsphere (MIP beside that sphere: refused on several ranks), and for
diagnostics faint (a tenth of the opacity). Sources: phantom (the plugin's head phantom 96^3, made
piece by piece), wavelet (ParaView's Wavelet 81^3), ct (the .vti of --ct-file, read by ParaView's
XML reader piece by piece: the real CT reduced by medvis_ct_to_vti.py). --whole-on-rank0: the phantom on rank 0 only. --representation Volume draws the same scene with
ParaView's own volume representation, for comparison.

--scenes SOURCE/SCENE/SIZE[/pieces] ...: one process draws them all in turn (a pvbatch start, with
MPI, paraview.simple and the plugin, costs about as much as a scene), each into
DIR/SOURCE-SCENE-<ranks>ranks.png ("pieces": each rank also saves what it drew to
DIR/SOURCE-SCENE-<ranks>ranks-piece-rank<r>.png/.txt/.depth). After each scene its
representations, its sphere and every colour and opacity function are deleted; the view and the
sources are kept (no scene changes them; each scene sets all it uses on the view and resets the
camera itself): the nine 1-rank scenes of the tests drawn in reverse order gave the same pictures,
pixel for pixel. What the process prints for a scene lies between the lines
"medvis-pvbatch: scene SOURCE-SCENE begin" and "... end" (the comparison tests read their own
scene's part only). The script's prints go to stderr, where the representation's refusals go
too (vtkErrorMacro on rank 0, during the scene's Render): one stream keeps them in order. A
scene that raises is reported ("scene ... FAILED") and the next one is drawn.
"""

import argparse
import copy
import math
import os
import struct
import sys
import time
import traceback

# pvpython run from the private prefix of python3-paraview (docs/PARAVIEW.md) puts
# "//lib/python3/dist-packages" first on sys.path, where Debian's VTK 9.1 has its vtkmodules:
# importing that one into ParaView's process crashes it. PYTHONPATH's folders go in front.
sys.path[:0] = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]

from paraview import servermanager  # noqa: E402
from paraview.simple import (ColorBy, CreateView,  # noqa: E402
                             GetColorTransferFunction, GetOpacityTransferFunction, Render,
                             SaveScreenshot, Show, Sphere, Wavelet)
import paraview.simple as simple  # noqa: E402

SCENES = ("composite", "faint", "shaded", "mip", "minip", "average", "clip", "window", "sphere",
          "mipsphere", "preset")
SOURCES = ("phantom", "wavelet", "ct", "dicom")

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--scene", choices=SCENES, default="composite")
parser.add_argument("--source", choices=SOURCES, default="phantom")
parser.add_argument("--dimensions", type=int, default=96, help="phantom samples per axis")
parser.add_argument("--ct-file", help="--source ct: the .vti to draw (medvis_ct_to_vti.py writes "
                                      "the real CT reduced, array HU)")
parser.add_argument("--dicom-dir", help="--source dicom: the DICOM series' folder, read by the "
                                        "plugin's MedVis DICOM Series Reader piece by piece")
parser.add_argument("--size", type=int, default=300, help="image width and height in pixels")
parser.add_argument("--out", help="the PNG (one scene)")
parser.add_argument("--whole-on-rank0", action="store_true",
                    help="the phantom made whole on rank 0 (SplitAcrossRanks off): a parallel "
                         "reference that shares ParaView's IceT compositing with the split image")
parser.add_argument("--background", type=float, nargs=3, default=[0.0, 0.0, 0.0],
                    help="diagnostics: the view's background colour")
parser.add_argument("--transparent", action="store_true",
                    help="diagnostics: save RGBA with a transparent background")
parser.add_argument("--fxaa", action="store_true",
                    help="diagnostics: the view's FXAA on (ParaView's default; off otherwise)")
parser.add_argument("--representation", default="MedVis Volume",
                    help="diagnostics: ParaView's own \"Volume\" for comparison")
parser.add_argument("--piece-images", metavar="PREFIX",
                    help="test hook: each rank saves what it drew to PREFIX-rankN.png")
parser.add_argument("--set", action="append", default=[], metavar="PROPERTY=VALUE",
                    help="diagnostics: a display property set last (a number), e.g. "
                         "MedVisEmptySpaceSkipping=0")
parser.add_argument("--connect", metavar="HOST:PORT",
                    help="pvpython: draw on this pvserver (its ranks render, this client saves)")
parser.add_argument("--scenes", nargs="+", metavar="SOURCE/SCENE/SIZE[/pieces]",
                    help="draw these scenes in turn, into --outdir (see above)")
parser.add_argument("--outdir", help="with --scenes: where the PNGs go")
parser.add_argument("--client-checks", action="store_true",
                    help="after each scene's picture, the other renders a client asks for: "
                         "interactive renders (full data, then level of detail) from a turned "
                         "camera, a screenshot of another size, then the scene's picture again "
                         "(OUT-again.png; see client_checks)")
args = parser.parse_args()
if args.scenes:
    # One stream for the script's lines and the representation's errors (see above).
    sys.stdout = sys.stderr
    if not args.outdir:
        sys.exit("medvis-pvbatch: FAILED: --scenes needs --outdir")
    os.makedirs(args.outdir, exist_ok=True)
elif not args.out:
    sys.exit("medvis-pvbatch: FAILED: --out (or --scenes with --outdir) is required")


if args.connect:
    host, port = args.connect.rsplit(":", 1)
    if not simple.Connect(host, int(port)):
        sys.exit("medvis-pvbatch: FAILED to connect to pvserver at %s" % args.connect)
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    print("medvis-pvbatch: connected to %s" % args.connect)
else:
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()


# What --scenes keeps from one scene to the next: the view and the sources (no scene changes
# them), and what each scene made and leaves behind for clear_scene().
shared = {}
scene_proxies = []



# The CT look of the project's tests (vtkMedVisHeadPhantomSource::ApplyCTProperty), for the
# phantom and the real CT alike (the same HU ranges): colour (x, r, g, b), opacity (x, a,
# midpoint, sharpness), window.
CT_RGB = [-1000, 0.0, 0.0, 0.0, -200, 0.55, 0.25, 0.15, 60, 0.85, 0.45, 0.35,
          300, 0.95, 0.9, 0.8, 1000, 1.0, 1.0, 0.95]
CT_OPACITY = [-1000, 0.0, 0.5, 0.0, -200, 0.0, 0.5, 0.0, 20, 0.004, 0.5, 0.0,
              75, 0.006, 0.5, 0.0, 100, 0.0, 0.5, 0.0, 400, 0.02, 0.5, 0.0,
              1000, 0.15, 0.5, 0.0]
CT_WINDOW = [300.0, 1000.0]

def draw(args):
    """Draws one scene (args: the options above for it) and saves args.out."""
    print("medvis-pvbatch: ranks %d, scene %s, source %s" % (ranks, args.scene, args.source))
    # With --scenes one view serves every scene (its window and GL context cost seconds per
    # rank to make and to take down); what a scene sets on it, it sets in full.
    view = shared.get("view")
    if view is None:
        view = shared["view"] = CreateView("RenderView")
    view.ViewSize = [args.size, args.size]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = args.background
    # ParaView 5.11's render view has FXAA on by default (UseFXAA 1), and applies it only where
    # IceT composites (more than one rank, or a pvserver): it smooths every high-contrast edge
    # of the composited picture. Off unless asked for, so that N ranks are compared with 1.
    view.UseFXAA = 1 if args.fxaa else 0

    if args.source == "phantom":
        if not hasattr(servermanager.sources, "MedVisHeadPhantom"):
            sys.exit("medvis-pvbatch: the MedVisVolume plugin is not loaded (set PV_PLUGIN_PATH)")
        source = shared.get("phantom")
        if source is None:
            source = shared["phantom"] = servermanager.sources.MedVisHeadPhantom(
                Dimensions=[args.dimensions] * 3, PhysicalSize=200.0,
                SplitAcrossRanks=0 if args.whole_on_rank0 else 1)
        simple.SetActiveSource(source)
        array = "HU"
        rgb, opacity, window = list(CT_RGB), list(CT_OPACITY), list(CT_WINDOW)
        centre = [0.0, 0.0, 0.0]
        extent_half = 100.0
        voxel = 200.0 / (args.dimensions - 1)
    elif args.source in ("ct", "dicom"):
        if args.source == "ct":
            # The real CT (HU), reduced, through ParaView's own XML reader: each rank reads its
            # piece.
            if not args.ct_file or not os.path.exists(args.ct_file):
                raise RuntimeError("--source ct needs --ct-file (no %s)" % args.ct_file)
            source = shared.get("ct")
            if source is None:
                source = shared["ct"] = simple.XMLImageDataReader(FileName=[args.ct_file])
            array = "HU"
        else:
            # The real CT at full resolution, read from its DICOM files by the plugin's reader
            # (vtkMedVisDICOMSeriesReader): each rank decodes only its piece's slices (its
            # SlabPieces, on in the proxy: a slab of whole slices, ghost slices included).
            if not args.dicom_dir or not os.path.isdir(args.dicom_dir):
                raise RuntimeError("--source dicom needs --dicom-dir (no %s)" % args.dicom_dir)
            if not hasattr(servermanager.sources, "MedVisDICOMSeriesReader"):
                raise RuntimeError("the plugin has no MedVis DICOM Series Reader")
            source = shared.get("dicom")
            if source is None:
                source = shared["dicom"] = servermanager.sources.MedVisDICOMSeriesReader(
                    DirectoryName=args.dicom_dir)
            array = "DICOMImage"
        source.UpdatePipeline()
        # The phantom's CT look (the same HU ranges).
        rgb, opacity, window = list(CT_RGB), list(CT_OPACITY), list(CT_WINDOW)
        information = source.GetDataInformation().DataInformation
        bounds, extent = information.GetBounds(), information.GetExtent()
        print("medvis-pvbatch: whole extent %s" % " ".join("%d" % e for e in extent))
        centre = [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]
        extent_half = 0.5 * max(bounds[2 * i + 1] - bounds[2 * i] for i in range(3))
        voxel = min((bounds[2 * i + 1] - bounds[2 * i]) / (extent[2 * i + 1] - extent[2 * i])
                    for i in range(3))
    else:
        source = shared.get("wavelet")
        if source is None:
            source = shared["wavelet"] = Wavelet(WholeExtent=[-40, 40, -40, 40, -40, 40])
        array = "RTData"
        rgb = [37, 0.0, 0.0, 0.3, 150, 0.9, 0.5, 0.1, 277, 1.0, 1.0, 0.9]
        opacity = [37, 0.0, 0.5, 0.0, 150, 0.02, 0.5, 0.0, 277, 0.2, 0.5, 0.0]
        window = [150.0, 230.0]
        centre = [0.0, 0.0, 0.0]
        extent_half = 40.0
        voxel = 1.0

    if args.scene in ("mip", "minip", "average", "mipsphere"):
        # Projections: a grey ramp over the data's range at full opacity (the tests' MakeGreyProperty).
        lo, hi = (37.0, 277.0) if args.source == "wavelet" else (-1000.0, 1000.0)
        rgb = [lo, 0.0, 0.0, 0.0, hi, 1.0, 1.0, 1.0]
        opacity = [lo, 1.0, 0.5, 0.0, hi, 1.0, 0.5, 0.0]

    display = Show(source, view)
    display.SetRepresentationType(args.representation)
    ColorBy(display, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = rgb
    pwf = GetOpacityTransferFunction(array)
    pwf.Points = opacity
    lut.ScalarRangeInitialized = 1
    pwf.ScalarRangeInitialized = 1
    display.ScalarOpacityUnitDistance = 1.0 if args.source == "wavelet" else 2.0
    # A quarter of a voxel, as the standalone image tests (the default, one voxel, shows wood grain).
    if args.representation == "MedVis Volume":
        display.MedVisSampleDistance = 0.25 * voxel

    if args.scene == "faint":
        # Diagnostic: a tenth of the opacity, so that every rank's piece shows through the others.
        pwf.Points = [v * 0.1 if i % 4 == 1 else v for i, v in enumerate(opacity)]
    if args.scene == "shaded":
        display.Shade = 1
    elif args.scene in ("mip", "mipsphere"):
        display.MedVisBlendMode = "Maximum Intensity"
    elif args.scene == "average":
        display.MedVisBlendMode = "Average Intensity"
    elif args.scene == "minip":
        display.MedVisBlendMode = "Minimum Intensity"
    elif args.scene == "clip":
        # Two planes through the centre, the quadrant they bound cut away (world coordinates).
        display.MedVisClipPlanes = centre + [1.0, 0.0, 0.0] + centre + [0.0, -1.0, 0.0]
        display.MedVisClippingMode = "Cut Away"
    elif args.scene == "preset":
        # The project's CT-Bone preset in place of ParaView's functions, its default window (the
        # phantom and the CT are in HU). First a name that is no preset: an error, ParaView's
        # functions kept (the test looks for the message in this scene's log).
        display.UpdatePropertyInformation()
        names = list(display.GetProperty("MedVisPresetNames"))
        print("medvis-pvbatch: presets %s" % ", ".join(names))
        if "CT-Bone" not in names or names[0] != "None":
            raise RuntimeError("MedVisPresetNames lacks None or CT-Bone: %s" % names)
        display.MedVisPreset = "NoSuchPreset"
        Render(view)
        display.MedVisPreset = "CT-Bone"
    elif args.scene == "window":
        display.MedVisWindow = window
        display.MedVisBelowWindowOpacity = 0.0
        display.MedVisAboveWindowColor = [1.0, 1.0, 1.0]
    scene_proxies.append(display)
    if args.scene in ("sphere", "mipsphere"):
        sphere = Sphere(Center=[centre[0], centre[1] - 0.6 * extent_half, centre[2]],
                        Radius=0.35 * extent_half, ThetaResolution=48, PhiResolution=48)
        sphere_display = Show(sphere, view)
        scene_proxies[:0] = [sphere_display, sphere]
        sphere_display.AmbientColor = [1.0, 0.0, 0.0]
        sphere_display.DiffuseColor = [1.0, 0.0, 0.0]
        sphere_display.Ambient = 1.0
        sphere_display.Diffuse = 0.0
        sphere_display.Specular = 0.0
        sphere_display.ColorArrayName = ["POINTS", ""]  # solid colour

    if args.piece_images:
        display.MedVisPieceImagePrefix = args.piece_images
    for assignment in args.set:
        name, value = assignment.split("=", 1)
        setattr(display, name, int(value) if value.lstrip("-").isdigit() else float(value))

    # A fixed camera: from the front (-y), a little to the left and above, head up (+z).
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] - 2.2 * extent_half, centre[1] - 3.6 * extent_half,
                           centre[2] + 1.4 * extent_half]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    print("medvis-pvbatch: eye %r %r %r" % tuple(view.CameraPosition))
    # paraview.simple resets the camera (same direction, distance to fit the bounds) after the
    # first Render of a session only, and once per process, not per session: each scene does it
    # itself, as that first Render does, so that it draws the same whether it comes first or not.
    simple._DisableFirstRenderCameraReset()  # (as the first line of ParaView's Python traces)
    Render(view)
    view.ResetCamera()
    Render(view)
    if args.scene == "sphere":
        # The pixel of the sphere's centre: its nearest point lies in front of the volume.
        renderer = view.GetRenderer()
        renderer.SetWorldPoint(*sphere.Center, 1.0)
        renderer.WorldToDisplay()
        x, y, _ = renderer.GetDisplayPoint()
        print("medvis-pvbatch: sphere centre pixel %d %d" % (int(x), int(y)))
    SaveScreenshot(args.out, view, ImageResolution=[args.size, args.size],
                   TransparentBackground=1 if args.transparent else 0)
    if not os.path.exists(args.out):
        raise RuntimeError("SaveScreenshot wrote no %s" % args.out)
    print("medvis-pvbatch: wrote %s" % args.out)
    if args.scene == "preset":
        # None brings ParaView's functions back: the picture of the composite scene (the test
        # compares OUT-none.png with it).
        display.MedVisPreset = "None"
        Render(view)
        none = os.path.splitext(args.out)[0] + "-none.png"
        SaveScreenshot(none, view, ImageResolution=[args.size, args.size],
                       TransparentBackground=1 if args.transparent else 0)
        print("medvis-pvbatch: wrote %s" % none)
        display.MedVisPreset = "CT-Bone"
        Render(view)
    if args.piece_images:
        # What each rank's piece is and what its reader decoded for it (the test hook's
        # .piece files; the MedVis DICOM reader reports its count): the test asserts slabs.
        for r in range(ranks):
            path = args.piece_images + "-rank%d.piece" % r
            if not os.path.exists(path):
                print("medvis-pvbatch: rank %d piece: none saved" % r)
                continue
            fields = dict(line.split(" ", 1) for line in open(path).read().splitlines()
                          if " " in line)
            print("medvis-pvbatch: rank %d piece extent %s own %s decoded slices %s"
                  % (r, fields.get("extent"), fields.get("own"), fields.get("decoded-slices")))
    if args.client_checks:
        client_checks(view, args)


def png_size(path):
    """(width, height) of a PNG from its header, or None when there is none."""
    if not path or not os.path.exists(path):
        return None
    with open(path, "rb") as f:
        header = f.read(24)
    return struct.unpack(">II", header[16:24]) if len(header) == 24 else None


def client_checks(view, args):
    """The renders a client asks for besides the still render of the scene (--client-checks).
    The representation all-reduces over the ranks in each render (vtkMedVisVolumeRepresentation::
    UpdateMapperParameters, MIP and MinIP on several ranks), which holds only if every server
    rank renders every frame the client asks for: a rank left out would hang the others, a
    decision taken apart would draw a wrong picture. So: two interactive renders from a turned
    camera (the full data at ParaView's interactive image reduction, then the level of detail
    with LODThreshold 0), a screenshot of another size (the server resizes its windows), and
    the scene's picture again from the scene's camera (OUT-again.png, which the test holds to
    OUT). Each of them prints what the client's view decided and the size of the picture each
    server rank drew in it (the test hook's files, deleted before each render, when the scene
    saves pieces): a rank that did not render leaves None."""
    camera = {name: list(getattr(view, name)) if name != "CameraViewAngle" else view.CameraViewAngle
              for name in ("CameraPosition", "CameraFocalPoint", "CameraViewUp", "CameraViewAngle")}
    client = view.GetClientSideObject()
    threshold = view.LODThreshold
    pieces = ([args.piece_images + "-rank%d.png" % r for r in range(ranks)]
              if args.piece_images else [])

    def forget_pieces():
        for path in pieces:
            if os.path.exists(path):
                os.remove(path)

    def drawn():
        return ", ".join("rank %d %s" % (r, png_size(path)) for r, path in enumerate(pieces))
    focal, position = camera["CameraFocalPoint"], camera["CameraPosition"]
    angle = math.radians(20.0)
    dx, dy = position[0] - focal[0], position[1] - focal[1]
    for lod in (0, 1):
        # LODThreshold in MB of geometry: above the data's size no level of detail, 0 always.
        view.LODThreshold = 0.0 if lod else 1.0e6
        view.CameraPosition = [focal[0] + dx * math.cos(angle) - dy * math.sin(angle),
                               focal[1] + dx * math.sin(angle) + dy * math.cos(angle), position[2]]
        forget_pieces()
        began = time.time()
        view.SMProxy.InteractiveRender()
        print("medvis-pvbatch: interactive render (LODThreshold %g): %.2f s, client view used LOD "
              "%d, distributed rendering %d; server ranks drew: %s"
              % (view.LODThreshold, time.time() - began, client.GetUsedLODForLastRender(),
                 client.GetUseDistributedRenderingForLODRender(), drawn()))
        angle = -angle
    view.LODThreshold = threshold
    for name, value in camera.items():
        setattr(view, name, value)
    base = os.path.splitext(args.out)[0]
    resized = [args.size + args.size // 2, args.size]
    forget_pieces()
    SaveScreenshot(base + "-resized.png", view, ImageResolution=resized)
    print("medvis-pvbatch: wrote %s-resized.png (%d x %d): server ranks drew (last): %s"
          % (base, resized[0], resized[1], drawn()))
    Render(view)
    forget_pieces()
    SaveScreenshot(base + "-again.png", view, ImageResolution=[args.size, args.size])
    print("medvis-pvbatch: wrote %s-again.png: server ranks drew: %s" % (base, drawn()))


def parse_scene(spec):
    """SOURCE/SCENE/SIZE[/pieces] -> the options of that scene (the others from the command)."""
    parts = spec.split("/")
    if not (3 <= len(parts) <= 4 and parts[0] in SOURCES and parts[1] in SCENES and
            parts[2].isdigit() and parts[3:] in ([], ["pieces"])):
        sys.exit("medvis-pvbatch: FAILED: bad scene %r (SOURCE/SCENE/SIZE[/pieces], sources %s, "
                 "scenes %s)" % (spec, ", ".join(SOURCES), ", ".join(SCENES)))
    scene = copy.copy(args)
    scene.source, scene.scene, scene.size = parts[0], parts[1], int(parts[2])
    base = os.path.join(args.outdir, "%s-%s-%dranks" % (scene.source, scene.scene, ranks))
    scene.out = base + ".png"
    scene.piece_images = base + "-piece" if parts[3:] == ["pieces"] else None
    return scene


def clear_scene():
    """Deletes what the scene made (its representations, the sphere) and every colour and
    opacity function, so that the next scene starts from ParaView's defaults but for the view and
    the sources. (ResetSession, which unregisters everything, cost 2.5-5.6 s a scene here.)"""
    for proxy in scene_proxies:
        simple.Delete(proxy)
    scene_proxies.clear()
    manager = servermanager.ProxyManager()
    for group in ("lookup_tables", "piecewise_functions", "scalar_bars"):
        for (name, _), proxy in list(manager.GetProxiesInGroup(group).items()):
            manager.UnRegisterProxy(group, name, proxy)


def run_scenes(scenes):
    """Draws the scenes in turn, each in a session of its own, between its log markers."""
    failed = []
    started = time.time()
    for scene in scenes:
        name = "%s-%s" % (scene.source, scene.scene)
        print("medvis-pvbatch: scene %s begin" % name, flush=True)
        begun = time.time()
        try:
            draw(scene)
        except Exception:
            failed.append(name)
            print("medvis-pvbatch: scene %s FAILED: %s"
                  % (name, traceback.format_exc().replace("\n", " | ")))
        clear_scene()
        print("medvis-pvbatch: scene %s end (%.1f s)" % (name, time.time() - begun), flush=True)
    print("medvis-pvbatch: %d scenes drawn in %.1f s, %d failed%s"
          % (len(scenes), time.time() - started, len(failed),
             (": " + ", ".join(failed)) if failed else ""), flush=True)


if args.scenes:
    run_scenes([parse_scene(spec) for spec in args.scenes])  # all checked before the first
else:
    draw(args)
