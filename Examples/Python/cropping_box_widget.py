"""Interactive cropping: a vtkBoxWidget2 drives the cropping region planes of
vtkMedVisRaycastMapper (SetCroppingRegionPlanes) on the CT-like head phantom. Moving the box sets six
uniforms: no shader build, no volume upload (the title bar shows the counters). 'f' cycles through
VTK's region presets.

    cropping_box_widget.py [--phantom-size N] [--snapshot out.png]

With --snapshot the scene is rendered once off screen, written as PNG and the script exits.
"""
import argparse
import sys

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction, vtkPolyData
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera
from vtkmodules.vtkInteractionWidgets import vtkBoxRepresentation, vtkBoxWidget2
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
from medvis import vtkMedVisHeadPhantomSource, vtkMedVisRaycastMapper

PRESETS = [("sub-volume", "SetCroppingRegionFlagsToSubVolume"),
           ("fence", "SetCroppingRegionFlagsToFence"),
           ("inverted fence", "SetCroppingRegionFlagsToInvertedFence"),
           ("cross", "SetCroppingRegionFlagsToCross"),
           ("inverted cross", "SetCroppingRegionFlagsToInvertedCross")]

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--phantom-size", type=int, default=160)
parser.add_argument("--snapshot", help="render once off screen into this PNG and exit")
args = parser.parse_args()

head = vtkMedVisHeadPhantomSource()
head.SetDimensions(args.phantom_size, args.phantom_size, args.phantom_size)
head.Update()
b = head.GetOutput().GetBounds()

# Soft tissue nearly opaque within a few mm: the crop faces read as slices of the CT.
color = vtkColorTransferFunction()
for hu, r, g, bl in [(-1000, 0, 0, 0), (0, 0.15, 0.2, 0.35), (20, 0.3, 0.35, 0.55),
                     (40, 0.85, 0.65, 0.55), (65, 0.95, 0.25, 0.2), (300, 1, 0.9, 0.75),
                     (1000, 1, 1, 1)]:
    color.AddRGBPoint(hu, r, g, bl)
opacity = vtkPiecewiseFunction()
for hu, a in [(-1000, 0), (-300, 0), (0, 0.3), (40, 0.4), (1000, 0.8)]:
    opacity.AddPoint(hu, a)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.SetInterpolationTypeToLinear()
prop.SetScalarOpacityUnitDistance(2.0)

# The box starts on the back right of the head: the sub-volume shows its front faces cut.
box = [b[0] + 0.45 * (b[1] - b[0]), b[1], b[2] + 0.35 * (b[3] - b[2]), b[3],
       b[4] + 0.1 * (b[5] - b[4]), b[4] + 0.75 * (b[5] - b[4])]
mapper = vtkMedVisRaycastMapper()
mapper.SetInputConnection(head.GetOutputPort())
mapper.CroppingOn()
mapper.SetCroppingRegionFlagsToSubVolume()
mapper.SetCroppingRegionPlanes(box)
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)

renderer = vtkRenderer()
renderer.SetBackground(0.1, 0.1, 0.12)
renderer.AddVolume(volume)
window = vtkRenderWindow()
window.SetSize(600, 600)
window.AddRenderer(renderer)
if args.snapshot:
    window.SetOffScreenRendering(1)
interactor = vtkRenderWindowInteractor()
interactor.SetRenderWindow(window)
interactor.SetInteractorStyle(vtkInteractorStyleTrackballCamera())

# The widget starts on the cropping box and drives it; no rotation (the region planes are
# axis-aligned in the data frame).
rep = vtkBoxRepresentation()
rep.SetPlaceFactor(1.0)
rep.PlaceWidget(box)
widget = vtkBoxWidget2()
widget.SetInteractor(interactor)
widget.SetRepresentation(rep)
widget.RotationEnabledOff()
state = {"preset": 0}


def show_counters():
    window.SetWindowName("MedVis cropping (%s, 'f' cycles): shader builds %d, volume uploads %d"
                         % (PRESETS[state["preset"]][0], mapper.GetShaderBuildCount(),
                            mapper.GetVolumeUploadCount()))


def copy_box():
    # The head phantom has no direction matrix and the volume no matrix: world coordinates are
    # the data coordinates the region planes are given in.
    poly = vtkPolyData()
    rep.GetPolyData(poly)
    mapper.SetCroppingRegionPlanes(poly.GetBounds())


def on_interaction(_caller, _event):
    copy_box()
    show_counters()


def on_key(caller, _event):
    if caller.GetKeyCode() == "f":
        state["preset"] = (state["preset"] + 1) % len(PRESETS)
        getattr(mapper, PRESETS[state["preset"]][1])()
        show_counters()
        window.Render()


widget.AddObserver("InteractionEvent", on_interaction)
interactor.AddObserver("KeyPressEvent", on_key)

camera = renderer.GetActiveCamera()
camera.SetFocalPoint(0.0, 0.0, 0.0)
camera.SetPosition(0.0, -1.0, 0.0)
camera.SetViewUp(0.0, 0.0, 1.0)
camera.Azimuth(-35.0)
camera.Elevation(20.0)
renderer.ResetCamera()
camera.Zoom(1.3)

interactor.Initialize()
widget.On()
copy_box()  # the widget's box is the crop from the first frame on
show_counters()
window.Render()
if args.snapshot:
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(args.snapshot)
    writer.Write()
    planes = mapper.GetCroppingRegionPlanes()
    same = all(abs(p - q) <= 1e-9 * (b[1] - b[0]) for p, q in zip(planes, box))
    ok = mapper.GetLastRenderDrew() and same
    print("%s %s (cropping %s, region planes %s the box)"
          % ("wrote" if ok else "FAILED", args.snapshot, PRESETS[state["preset"]][0],
             "equal to" if same else "DIFFERENT from"))
    widget.Off()
    sys.exit(0 if ok else 1)
interactor.Start()
