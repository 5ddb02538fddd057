"""Two volumes in one picture: a synthetic "PET" fused over the CT-like head phantom.

vtkMedVisRaycastMapper's overlays (inputs 1..3): mapper.SetOverlayInputData(1, image),
SetOverlayProperty(1, property), SetOverlayMatrix(1, registration) (overlay data frame -> the
CT's data frame) and SetOverlayWindow(1, lo, hi). The "PET" is derived from the phantom here: its
Hounsfield units sampled on a grid of twice the spacing, soft tissue (0..100 HU) takes an uptake
of 1, the lesions (55..100 HU; the phantom's are 60..70) 6, everything else 0.1; it is placed rotated 5 degrees and
shifted 3 mm by its registration matrix, as a second scan would be; a clip plane opens both.
Composite: the inputs' optical depths add per sample (Private/vtkMedVisOverlays.h).

    fusion.py [--phantom-size N] [--overlay-window LO,HI] [--snapshot out.png]
"""
import argparse
import sys

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction, vtkPlane
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)
# Importing medvis also makes vtkRenderWindow() an EGL window when DISPLAY is unset or empty.
from medvis import vtkMedVisHeadPhantomSource, vtkMedVisRaycastMapper
import numpy

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--phantom-size", type=int, default=128)
parser.add_argument("--overlay-window", default="0,6", help="the PET's window LO,HI")
parser.add_argument("--snapshot", help="render once off screen, write this PNG and exit")
args = parser.parse_args()
if not 8 <= args.phantom_size <= 1024:
    sys.exit("fusion.py: --phantom-size must lie in [8, 1024]")
try:
    lo, hi = (float(v) for v in args.overlay_window.split(","))
except ValueError:
    sys.exit("fusion.py: --overlay-window needs LO,HI")

head = vtkMedVisHeadPhantomSource()  # a CT-like head in Hounsfield units
head.SetDimensions(args.phantom_size, args.phantom_size, args.phantom_size)
head.Update()
ct = head.GetOutput()

# The "PET": every second CT sample along each axis (twice the spacing), uptake by tissue.
n = args.phantom_size
hu = vtk_to_numpy(ct.GetPointData().GetScalars()).astype(float).reshape(n, n, n)[::2, ::2, ::2]
uptake = numpy.full(hu.shape, 0.1, dtype=numpy.float32)
uptake[(hu >= 0.0) & (hu <= 100.0)] = 1.0
uptake[(hu > 55.0) & (hu <= 100.0)] = 6.0
pet = vtkImageData()
pet.SetDimensions(hu.shape[2], hu.shape[1], hu.shape[0])
pet.SetSpacing(*(2.0 * s for s in ct.GetSpacing()))
pet.SetOrigin(ct.GetOrigin())
values = numpy_to_vtk(uptake.ravel(), deep=True)
values.SetName("uptake")
pet.GetPointData().SetScalars(values)

# Its registration: 5 degrees about z through the head's centre, then 3 mm along x.
centre = ct.GetCenter()
registration = vtkTransform()
registration.PostMultiply()
registration.Translate(-centre[0], -centre[1], -centre[2])
registration.RotateZ(5.0)
registration.Translate(centre[0] + 3.0, centre[1], centre[2])

# The CT: the phantom's own CT look (vtkMedVisHeadPhantomSource.ApplyCTProperty).
ct_property = vtkVolumeProperty()
vtkMedVisHeadPhantomSource.ApplyCTProperty(ct_property)
ct_property.ShadeOff()  # (flat here; ShadeOn() on either property shades that input)
# The PET: hot iron over its window, transparent below a third of it.
iron = vtkColorTransferFunction()
iron.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
iron.AddRGBPoint(2.0, 0.8, 0.0, 0.0)
iron.AddRGBPoint(4.0, 1.0, 0.6, 0.0)
iron.AddRGBPoint(6.0, 1.0, 1.0, 0.8)
pet_opacity = vtkPiecewiseFunction()
for x, y in [(0.0, 0.0), (2.0, 0.0), (3.0, 0.3), (6.0, 0.8)]:
    pet_opacity.AddPoint(x, y)
pet_property = vtkVolumeProperty()
pet_property.SetColor(iron)
pet_property.SetScalarOpacity(pet_opacity)
pet_property.SetInterpolationTypeToLinear()
pet_property.SetScalarOpacityUnitDistance(2.0)

mapper = vtkMedVisRaycastMapper()
mapper.SetInputData(ct)
mapper.SetOverlayInputData(1, pet)
mapper.SetOverlayProperty(1, pet_property)
mapper.SetOverlayMatrix(1, registration.GetMatrix())
mapper.SetOverlayWindow(1, lo, hi)  # uniforms only: no upload, no shader build
plane = vtkPlane()  # open the head: a world plane cuts both inputs
plane.SetOrigin(0.0, 0.0, 0.0)
plane.SetNormal(-0.5, 0.6, -0.3)
mapper.AddClippingPlane(plane)

volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(ct_property)
renderer = vtkRenderer()
renderer.SetBackground(0.1, 0.1, 0.12)
renderer.AddVolume(volume)
render_window = vtkRenderWindow()
render_window.SetSize(300, 300)
render_window.SetMultiSamples(0)
render_window.AddRenderer(renderer)
if args.snapshot:
    render_window.SetOffScreenRendering(1)
camera = renderer.GetActiveCamera()
camera.SetFocalPoint(0.0, 0.0, 0.0)
camera.SetPosition(0.0, -1.0, 0.0)  # in front of the face, head up
camera.SetViewUp(0.0, 0.0, 1.0)
camera.Azimuth(-35.0)
camera.Elevation(20.0)
renderer.ResetCamera()
camera.Zoom(1.3)
render_window.Render()
print(f"inputs: CT {ct.GetDimensions()}, PET {pet.GetDimensions()}, overlays "
      f"{mapper.GetNumberOfOverlays()}, PET window {lo:g}..{hi:g}")

if args.snapshot:
    grab = vtkWindowToImageFilter()
    grab.SetInput(render_window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(args.snapshot)
    writer.Write()
    ok = mapper.GetLastRenderDrew() and writer.GetErrorCode() == 0
    print(f"{'wrote' if ok else 'FAILED'} {args.snapshot} (drew {int(mapper.GetLastRenderDrew())}, "
          f"volume uploads {mapper.GetVolumeUploadCount()})")
    sys.exit(0 if ok else 1)
interactor = vtkRenderWindowInteractor()
interactor.SetRenderWindow(render_window)
interactor.Start()
