"""A DICOM folder to a PNG: vtkMedVisDICOMSeriesReader -> vtkMedVisRaycastMapper with a preset.

    dicom_to_png.py FOLDER [-o out.png] [--preset NAME] [--size N] [--azimuth DEG] [--raw-geometry]

The reader groups the folder's files into series and reads the longest one, slices sorted by
position, in patient coordinates (LPS), in its true geometry: a gantry tilt is corrected and
uneven slice spacing resampled (CorrectGantryTiltOn, ResampleToUniformSpacingOn), and one line
says what was done; --raw-geometry shows the slices as stored instead. --azimuth turns the camera
about the head-feet axis (90: from the patient's side, where a tilt's shear shows). The picture is written atomically: into a temporary file
beside the output, renamed over it only once it is complete, so a failed or interrupted run never
leaves half a PNG under the output's name.
"""
import argparse
import math
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)
# Importing medvis also makes vtkRenderWindow() an EGL window when DISPLAY is unset or empty.
from medvis import vtkMedVisDICOMSeriesReader, vtkMedVisPresetLibrary, vtkMedVisRaycastMapper

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("folder")
parser.add_argument("-o", dest="output", default="dicom.png")
parser.add_argument("--preset", default="CT-Bone")
parser.add_argument("--size", type=int, default=512)
parser.add_argument("--azimuth", type=float, default=0.0)
parser.add_argument("--raw-geometry", action="store_true",
                    help="the slices as stored: no gantry-tilt correction, no resampling")
args = parser.parse_args()
if not 16 <= args.size <= 4096:
    sys.exit("dicom_to_png.py: --size must lie in [16, 4096]")
if not math.isfinite(args.azimuth):
    sys.exit("dicom_to_png.py: --azimuth must be a finite angle in degrees")

reader = vtkMedVisDICOMSeriesReader()
reader.SetDirectoryName(args.folder)
# True geometry unless asked for the raw stack (the reader's defaults are off).
reader.SetCorrectGantryTilt(not args.raw_geometry)
reader.SetResampleToUniformSpacing(not args.raw_geometry)
reader.Update()
image = reader.GetOutput()
if reader.GetNumberOfSeries() == 0 or image.GetNumberOfPoints() == 0:
    sys.exit(f"dicom_to_png.py: no readable DICOM series in {args.folder}")
dims = image.GetDimensions()
print(f"series {reader.GetSelectedSeries() + 1} of {reader.GetNumberOfSeries()}: "
      f"{dims[0]}x{dims[1]}x{dims[2]}, modality "
      f"{reader.GetSeriesModality(reader.GetSelectedSeries())}")
if reader.GetGeometrySummary():
    raw = "raw slice stack (--raw-geometry): " if args.raw_geometry else ""
    print(f"geometry: {raw}{reader.GetGeometrySummary()}")

mapper = vtkMedVisRaycastMapper()
mapper.SetInputConnection(reader.GetOutputPort())
prop = vtkVolumeProperty()
presets = vtkMedVisPresetLibrary()
if not presets.LoadBuiltInPresets() or not presets.Apply(args.preset, prop, mapper):
    sys.exit(f'dicom_to_png.py: cannot apply preset "{args.preset}"')
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
renderer = vtkRenderer()
renderer.AddVolume(volume)
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
window.SetSize(args.size, args.size)
window.AddRenderer(renderer)

# Front view in LPS: the camera stands on the patient's anterior side (-y), head (+z) up.
c = volume.GetCenter()
camera = renderer.GetActiveCamera()
camera.SetFocalPoint(c)
camera.SetPosition(c[0], c[1] - 1.0, c[2])
camera.SetViewUp(0.0, 0.0, 1.0)
camera.Azimuth(args.azimuth)
renderer.ResetCamera()
camera.Zoom(1.4)
window.Render()
if not mapper.GetLastRenderDrew():
    sys.exit("dicom_to_png.py: the mapper drew nothing")

# Atomic write: a temporary name in the output's folder, then os.replace() (atomic on POSIX).
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.ReadFrontBufferOff()
temporary = f"{args.output}.tmp-{os.getpid()}.png"
writer = vtkPNGWriter()
writer.SetInputConnection(grab.GetOutputPort())
writer.SetFileName(temporary)
writer.Write()
try:
    if writer.GetErrorCode() != 0:
        raise OSError("the PNG writer failed")
    os.replace(temporary, args.output)
except OSError as error:
    if os.path.exists(temporary):
        os.remove(temporary)
    sys.exit(f"dicom_to_png.py: cannot write {args.output}: {error}")
print(f"preset {args.preset}: wrote {args.output}")
