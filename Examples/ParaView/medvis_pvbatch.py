"""Renders a volume with the "MedVis Volume" representation in pvbatch and saves a PNG.

    PV_PLUGIN_PATH=<plugin build>/lib/paraview-5.11/plugins/MedVisVolume \\
    PYTHONPATH=/opt/medvis-paraview/usr/lib/python3/dist-packages \\
    xvfb-run -a mpiexec -np 4 pvbatch --force-offscreen-rendering medvis_pvbatch.py \\
        [--file volume.vti] [--window 300 1000] [--mode composite|isosurface|mip] --out head.png

Without --file it draws the project's head phantom (made piece by piece: each rank computes only
its own part). With --file, any image file ParaView reads (.vti, .mha, .nrrd, ...) and its first
point array. docs/PARAVIEW.md explains the set-up; with more than one rank composite and
isosurface blending are composited with "over", MIP and MinIP by depth (alone in the view), and
average, additive and DRR are refused.
"""

import argparse

from paraview import servermanager
import paraview.simple as pv

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--file", help="an image file ParaView reads; default: the head phantom")
parser.add_argument("--window", type=float, nargs=2, metavar=("LO", "HI"),
                    help="the window in data values (default: the colour map's range)")
parser.add_argument("--mode", default="composite",
                    choices=("composite", "isosurface", "mip", "minip", "drr"))
parser.add_argument("--shade", action="store_true")
parser.add_argument("--size", type=int, default=512)
parser.add_argument("--out", default="medvis-paraview.png")
args = parser.parse_args()

if args.file:
    source = pv.OpenDataFile(args.file)
    source.UpdatePipeline()
    array = source.PointData.keys()[0]
else:
    if not hasattr(servermanager.sources, "MedVisHeadPhantom"):
        raise SystemExit("the MedVisVolume plugin is not loaded: set PV_PLUGIN_PATH")
    source = servermanager.sources.MedVisHeadPhantom(Dimensions=[128, 128, 128])
    pv.SetActiveSource(source)
    array = "HU"

view = pv.GetActiveViewOrCreate("RenderView")
view.ViewSize = [args.size, args.size]
view.OrientationAxesVisibility = 0
# ParaView 5.11 turns FXAA on by default and applies it where IceT composites the ranks'
# pictures (not on one rank): it smooths the volume's edges and fine detail, up to 55/255 here.
view.UseFXAA = 0
display = pv.Show(source, view)
display.SetRepresentationType("MedVis Volume")
pv.ColorBy(display, ("POINTS", array))
lut = pv.GetColorTransferFunction(array)
pwf = pv.GetOpacityTransferFunction(array)
if not args.file:
    # A CT look over [-1000, 1000] HU: translucent soft tissue, opaque bone.
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = [-1000, 0, 0, 0, -200, 0.55, 0.25, 0.15, 60, 0.85, 0.45, 0.35,
                     300, 0.95, 0.9, 0.8, 1000, 1, 1, 0.95]
    pwf.Points = [-1000, 0, 0.5, 0, 20, 0.004, 0.5, 0, 100, 0, 0.5, 0, 400, 0.02, 0.5, 0,
                  1000, 0.15, 0.5, 0]
    display.ScalarOpacityUnitDistance = 2.0

if args.window:
    display.MedVisWindow = args.window
display.MedVisBlendMode = {"composite": "Composite", "isosurface": "Isosurface",
                           "mip": "Maximum Intensity", "minip": "Minimum Intensity",
                           "drr": "DRR"}[args.mode]
if args.mode == "isosurface":
    # Bone for the phantom; the middle of the data's range for a file.
    lo, hi = source.PointData[array].GetRange()
    display.IsosurfaceValues = [300.0 if not args.file else 0.5 * (lo + hi)]
display.Shade = 1 if args.shade else 0

view.ResetCamera()
camera = view.GetActiveCamera()
camera.Azimuth(-35.0)
camera.Elevation(20.0)
pv.Render(view)
pv.SaveScreenshot(args.out, view, ImageResolution=[args.size, args.size])
print("wrote", args.out)
