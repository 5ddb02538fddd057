"""Windowing: one preset, three CT windows, nothing rebuilt.

A preset from vtkMedVisPresetLibrary gives the volume property its colour and opacity functions;
they are defined relative to the window, so mapper.SetWindowLevel(W, L) slides the whole preset
over another range of values. The mapper does that with two shader uniforms: the volume and the
transfer-function table are uploaded once, for the first frame, and the counters printed at the
end show that the three windows changed neither.

    windowing.py [--phantom-size N] [--preset NAME] [-o out.png]

Writes one PNG with the three windows side by side (soft tissue | bone | lung).
"""
import argparse
import sys

from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane
from vtkmodules.vtkFiltersCore import vtkImageAppend
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)
# Importing medvis also makes vtkRenderWindow() an EGL window when DISPLAY is unset or empty.
from medvis import vtkMedVisHeadPhantomSource, vtkMedVisPresetLibrary, vtkMedVisRaycastMapper

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--phantom-size", type=int, default=128)
parser.add_argument("--preset", default="CT-Soft-Tissue")
parser.add_argument("-o", "--snapshot", dest="output", default="windowing.png")
args = parser.parse_args()
if not 2 <= args.phantom_size <= 1024:
    sys.exit("windowing.py: --phantom-size must lie in [2, 1024]")

head = vtkMedVisHeadPhantomSource()  # a CT-like head in Hounsfield units
head.SetDimensions(args.phantom_size, args.phantom_size, args.phantom_size)

mapper = vtkMedVisRaycastMapper()
mapper.SetInputConnection(head.GetOutputPort())
prop = vtkVolumeProperty()
presets = vtkMedVisPresetLibrary()
# Apply() sets the property's functions, the preset's blend mode and its default window.
if not presets.LoadBuiltInPresets() or not presets.Apply(args.preset, prop, mapper):
    sys.exit(f'windowing.py: cannot apply preset "{args.preset}"')
# Cut the head open with one oblique clip plane (kept side away from the eye), so the windows
# show on a cut face through the brain, like on a CT slice.
plane = vtkPlane()
plane.SetOrigin(0.0, 0.0, 10.0)
plane.SetNormal(-0.5, 0.6, -0.62)
mapper.AddClippingPlane(plane)
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)

renderer = vtkRenderer()
renderer.SetBackground(0.1, 0.1, 0.12)
renderer.AddVolume(volume)
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
window.SetSize(240, 240)
window.AddRenderer(renderer)
camera = renderer.GetActiveCamera()
camera.SetPosition(0.0, -1.0, 0.0)  # in front of the face, head up
camera.SetViewUp(0.0, 0.0, 1.0)
camera.Azimuth(-35.0)
camera.Elevation(20.0)
renderer.ResetCamera()
camera.Zoom(1.3)

# The first frame uploads the volume and the table once.
window.Render()
volume_uploads = mapper.GetVolumeUploadCount()
table_uploads = mapper.GetTransferFunctionUploadCount()

panels = vtkImageAppend()  # the three frames side by side
panels.SetAppendAxis(0)
for name, width, level in [("soft tissue", 400, 40), ("bone", 1800, 400), ("lung", 1500, -600)]:
    mapper.SetWindowLevel(width, level)  # a uniform change: no upload, no rebuild
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    frame = vtkImageData()
    frame.DeepCopy(grab.GetOutput())
    panels.AddInputData(frame)
    print(f"{name:<11} W {width:5g} L {level:5g}: drew {int(mapper.GetLastRenderDrew())}")

writer = vtkPNGWriter()
writer.SetInputConnection(panels.GetOutputPort())
writer.SetFileName(args.output)
writer.Write()
unchanged = (mapper.GetVolumeUploadCount() == volume_uploads
             and mapper.GetTransferFunctionUploadCount() == table_uploads)
print(f"preset {args.preset}; volume uploads {volume_uploads} -> {mapper.GetVolumeUploadCount()}, "
      f"transfer function uploads {table_uploads} -> {mapper.GetTransferFunctionUploadCount()}: "
      f"{'unchanged' if unchanged else 'CHANGED'}")
if writer.GetErrorCode() != 0 or not unchanged:
    sys.exit("windowing.py: failed")
print(f"wrote {args.output} ({window.GetClassName()})")
