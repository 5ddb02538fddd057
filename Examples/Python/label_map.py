"""A label map over a volume: vtkMedVisRaycastMapper's label-map mask.

VTK 9.1's API: mapper.SetMaskInput(labels), mapper.SetMaskTypeToLabelMap(), and per label
vtkVolumeProperty.SetLabelColor / SetLabelScalarOpacity. The CT-like head phantom is labelled by
thresholds on its Hounsfield units (1 bone > 300 HU, 2 ventricles (CSF) 0..20 HU, 3 lesions
50..300 HU; label 0 keeps the volume's grey look), or a label file is read (--labels: .nii,
.nii.gz, .nrrd, .nhdr, .vti, .mha on the phantom's box). Labels get the palette colours of
medvis-render and medvis-viewer (vtkMedVisLabelPalette); bone keeps the volume's opacity, the small
structures get their own; --hide L makes a label invisible. A clip plane opens the head. The same
scene as Examples/Cxx/MedVisLabelMap.cxx, held to the same baseline.

    label_map.py [--phantom-size N] [--labels FILE] [--hide L]... [--snapshot out.png]
"""
import argparse
import sys

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction, vtkPlane
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)
# Importing medvis also makes vtkRenderWindow() an EGL window when DISPLAY is unset or empty.
from medvis import (vtkMedVisHeadPhantomSource, vtkMedVisLabelPalette, vtkMedVisRaycastMapper,
                    vtkMedVisVolumeFileReader)
import numpy

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--phantom-size", type=int, default=128)
parser.add_argument("--labels", help="a label file on the phantom's box (default: thresholds)")
parser.add_argument("--hide", type=int, action="append", default=[], metavar="L")
parser.add_argument("--snapshot", help="render once off screen, write this PNG and exit")
args = parser.parse_args()
if not 2 <= args.phantom_size <= 1024:
    sys.exit("label_map.py: --phantom-size must lie in [2, 1024]")
if any(not 1 <= label <= 255 for label in args.hide):
    sys.exit("label_map.py: --hide takes a label in [1, 255]")

head = vtkMedVisHeadPhantomSource()  # a CT-like head in Hounsfield units
head.SetDimensions(args.phantom_size, args.phantom_size, args.phantom_size)
head.SetSupersampling(1)  # point samples: exact tissue values, no partial-volume rims
head.Update()
image = head.GetOutput()

# The label map: on the volume's grid here (a file may have its own grid on the same box).
if args.labels is None:
    hu = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float)
    values = numpy.zeros(hu.shape, dtype=numpy.uint8)
    values[(hu > 50.0) & (hu <= 300.0)] = 3
    values[(hu > 0.0) & (hu <= 20.0)] = 2
    values[hu > 300.0] = 1
    labels = vtkImageData()
    labels.CopyStructure(image)
    array = numpy_to_vtk(values, deep=True)
    array.SetName("labels")
    labels.GetPointData().SetScalars(array)
else:
    reader = vtkMedVisVolumeFileReader()  # header checked against the file first
    reader.SetFileName(args.labels)
    reader.Update()
    if reader.GetErrorMessage():
        sys.exit(f"label_map.py: {reader.GetErrorMessage()}")
    labels = reader.GetOutput()

# The volume's own look (label 0): grey soft tissue, faint, bone brighter.
color = vtkColorTransferFunction()
color.AddRGBPoint(-1000.0, 0.0, 0.0, 0.0)
color.AddRGBPoint(0.0, 0.45, 0.45, 0.45)
color.AddRGBPoint(1000.0, 1.0, 1.0, 1.0)
opacity = vtkPiecewiseFunction()
for x, y in [(-1000.0, 0.0), (-200.0, 0.0), (0.0, 0.04), (300.0, 0.3), (1000.0, 0.9)]:
    opacity.AddPoint(x, y)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.SetInterpolationTypeToLinear()
prop.SetScalarOpacityUnitDistance(2.0)

mapper = vtkMedVisRaycastMapper()
mapper.SetInputData(image)
mapper.SetMaskInput(labels)
mapper.SetMaskTypeToLabelMap()
plane = vtkPlane()  # open the head: keep the back left, behind an oblique plane
plane.SetOrigin(0.0, 0.0, 0.0)
plane.SetNormal(-0.5, 0.6, -0.3)
mapper.AddClippingPlane(plane)

# Each label present gets its palette colour over the window the mapper applies; the small
# structures (2, 3) get an opacity of their own, bone keeps the volume's; hidden labels: 0.
window = [0.0, 0.0]
mapper.GetEffectiveWindow(prop, window)
present = vtkIntArray()
vtkMedVisLabelPalette.SetColors(prop, labels.GetPointData().GetScalars(), window[0], window[1],
                                present)
for label in (2, 3):
    own = vtkPiecewiseFunction()
    own.AddPoint(window[0], 0.5)
    own.AddPoint(window[1], 0.5)
    prop.SetLabelScalarOpacity(label, own)
for label in args.hide:
    vtkMedVisLabelPalette.SetOpacity(prop, label, 0.0)
found = [present.GetValue(i) for i in range(present.GetNumberOfValues())]
print(f"labels: {', '.join(str(v) for v in found)} ({len(found)})")

volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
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
          f"mask uploads {mapper.GetMaskUploadCount()})")
    sys.exit(0 if ok else 1)
interactor = vtkRenderWindowInteractor()
interactor.SetRenderWindow(render_window)
interactor.Initialize()
interactor.Start()
