"""A surface mesh inside the volume: an "instrument" (a needle-like cylinder with a ball tip)
pushed into the CT-like head phantom. The mesh is an ordinary opaque vtkActor in the same renderer
as the vtkVolume: vtkMedVisRaycastMapper reads the depth buffer, so rays stop where they reach the
mesh, and the mesh is hidden where tissue in front of it is opaque.

    mesh_in_volume.py [--phantom-size N] [--mesh file.stl|.ply|.obj] [--iso] [--snapshot out.png]

--mesh loads your own surface (in the phantom's millimetre frame, centred on 0) in place of the
generated instrument. --iso renders the skull as an isosurface at 500 HU instead of the composite
rendering. With --snapshot the scene is rendered once off screen, written as PNG and the script
exits; without it the window is interactive.
"""
import argparse
import sys

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction, vtkPlane
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersSources import vtkCylinderSource, vtkSphereSource
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow, vtkRenderWindowInteractor,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
# Importing medvis also makes vtkRenderWindow() an EGL window when DISPLAY is unset or empty.
from medvis import vtkMedVisHeadPhantomSource, vtkMedVisRaycastMapper

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--phantom-size", type=int, default=160)
parser.add_argument("--mesh", help="an .stl, .ply or .obj surface instead of the instrument")
parser.add_argument("--iso", action="store_true", help="skull isosurface at 500 HU")
parser.add_argument("--snapshot", help="render once off screen into this PNG and exit")
args = parser.parse_args()
if not 2 <= args.phantom_size <= 1024:
    sys.exit("mesh_in_volume.py: --phantom-size must lie in [2, 1024]")

# The instrument: a shaft along its own y axis and a ball at the tip, in millimetres.
if args.mesh is None:
    shaft = vtkCylinderSource()
    shaft.SetRadius(4.0)
    shaft.SetHeight(160.0)
    shaft.SetCenter(0.0, 80.0, 0.0)  # from the tip centre up to y = 160
    shaft.SetResolution(32)
    tip = vtkSphereSource()
    tip.SetRadius(9.0)
    tip.SetThetaResolution(32)
    tip.SetPhiResolution(16)
    mesh = vtkAppendPolyData()
    mesh.AddInputConnection(shaft.GetOutputPort())
    mesh.AddInputConnection(tip.GetOutputPort())
else:
    readers = {".stl": vtkSTLReader, ".ply": vtkPLYReader, ".obj": vtkOBJReader}
    reader_class = readers.get(args.mesh[-4:].lower())
    if reader_class is None:
        sys.exit(f"mesh_in_volume.py: {args.mesh}: not .stl, .ply or .obj")
    mesh = reader_class()
    mesh.SetFileName(args.mesh)
mesh.Update()
if mesh.GetOutput().GetNumberOfCells() == 0:
    sys.exit(f"mesh_in_volume.py: no surface read from {args.mesh}")
mesh_mapper = vtkPolyDataMapper()
mesh_mapper.SetInputConnection(mesh.GetOutputPort())
instrument = vtkActor()
instrument.SetMapper(mesh_mapper)
instrument.GetProperty().SetColor(0.2, 0.6, 1.0)
if args.mesh is None:
    # Tip in the brain, the shaft leaving the head through the upper right of the skull.
    instrument.SetPosition(10.0, 0.0, 20.0)
    instrument.RotateX(20.0)
    instrument.RotateZ(-50.0)

head = vtkMedVisHeadPhantomSource()  # CT-like head in HU
head.SetDimensions(args.phantom_size, args.phantom_size, args.phantom_size)
mapper = vtkMedVisRaycastMapper()
mapper.SetInputConnection(head.GetOutputPort())
color = vtkColorTransferFunction()
for hu, r, g, b in [(-1000, 0, 0, 0), (0, 0.55, 0.25, 0.15), (40, 0.9, 0.6, 0.5),
                    (1000, 1, 1, 0.9)]:
    color.AddRGBPoint(hu, r, g, b)
opacity = vtkPiecewiseFunction()
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetInterpolationTypeToLinear()
if args.iso:
    # Isosurface: the first crossing of 500 HU (the skull), shaded, opaque. A clip plane opens
    # the skull (kept side away from the eye) so that the tip inside shows.
    opacity.AddPoint(-1000, 1.0)
    opacity.AddPoint(1000, 1.0)
    prop.ShadeOn()
    prop.GetIsoSurfaceValues().SetValue(0, 500.0)
    mapper.SetBlendModeToIsoSurface()
    plane = vtkPlane()
    plane.SetOrigin(0.0, 0.0, 10.0)
    plane.SetNormal(-0.5, 0.6, -0.62)
    mapper.AddClippingPlane(plane)
else:
    # Composite: soft tissue transparent, bone a translucent shell. The skull in front dims the
    # instrument; where the instrument is in front, it hides the bone behind it.
    for hu, a in [(-1000, 0), (150, 0), (400, 0.05), (1000, 0.2)]:
        opacity.AddPoint(hu, a)
prop.SetScalarOpacity(opacity)
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)

renderer = vtkRenderer()
renderer.SetBackground(0.1, 0.1, 0.12)
renderer.AddVolume(volume)
renderer.AddActor(instrument)
window = vtkRenderWindow()
window.SetSize(400, 400)
window.SetMultiSamples(0)
window.AddRenderer(renderer)
if args.snapshot:
    window.SetOffScreenRendering(1)
camera = renderer.GetActiveCamera()
camera.SetPosition(0.0, -1.0, 0.0)  # in front of the face, head up
camera.SetViewUp(0.0, 0.0, 1.0)
camera.Azimuth(-35.0)
camera.Elevation(20.0)
renderer.ResetCamera(volume.GetBounds())
camera.Zoom(1.3)
window.Render()

if not args.snapshot:
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    interactor.SetInteractorStyle(vtkInteractorStyleTrackballCamera())
    interactor.Start()
    sys.exit(0)
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.ReadFrontBufferOff()
writer = vtkPNGWriter()
writer.SetInputConnection(grab.GetOutputPort())
writer.SetFileName(args.snapshot)
writer.Write()
ok = mapper.GetLastRenderDrew() and writer.GetErrorCode() == 0
print(f"{'wrote' if ok else 'FAILED'} {args.snapshot} "
      f"({'isosurface 500 HU' if args.iso else 'composite'}, {window.GetClassName()})")
sys.exit(0 if ok else 1)
