#!/usr/bin/env python3
"""Multi-component parity (issue 15): vtkMedVisRaycastMapper and VTK 9.1's
vtkGPUVolumeRayCastMapper, each against vtkMedVisReferenceRaycaster (Private/vtkMedVisComponents.h
defines what the reference computes), on 2-4 independent components and RGBA data, composite and
MIP, at several sample distances. Writes a markdown table (stdout, or -o FILE).

Run from the build tree with DISPLAY unset (EGL):
  env -u DISPLAY PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
      bench/components_parity.py -o bench/results/components-parity.md
"""
import argparse
import math
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factory)

from medvis import vtkMedVisImageMetrics, vtkMedVisRaycastMapper, vtkMedVisReferenceRaycaster

N = 40
SIZE = 128
STEPS = (1.0, 0.5, 0.25, 0.1)


def fields(count):
    """The TestMedVisRaycastComponents fields on [-1, 1]^3: ball, x ramp, shell, z ramp."""
    ax = np.linspace(-1.0, 1.0, N)
    z, y, x = np.meshgrid(ax, ax, ax, indexing="ij")
    r = np.sqrt(x * x + y * y + z * z)
    f = [np.clip(1.0 - r / 0.95, 0.0, 1.0), 0.5 + 0.5 * x, np.exp(-((r - 0.6) / 0.2) ** 2),
         0.5 + 0.45 * z]
    data = np.stack([f[c].ravel() for c in range(count)], axis=1).astype(np.float32)
    array = numpy_to_vtk(data, deep=1)
    image = vtkImageData()
    image.SetDimensions(N, N, N)
    image.SetSpacing(2.0 / (N - 1), 2.0 / (N - 1), 2.0 / (N - 1))
    image.GetPointData().SetScalars(array)
    return image


def make_property(volume, count, independent, every_unit=False):
    """every_unit: the unit distance on every index, not only on those of the functions read
    (VTK's GPU mapper corrects dependent components' opacity with the opacity component's)."""
    p = volume.GetProperty()
    p.SetIndependentComponents(1 if independent else 0)
    p.SetInterpolationTypeToLinear()
    colours = [(1, 0.1, 0.1), (0.1, 1, 0.2), (0.3, 0.4, 1.0), (1, 0.9, 0.1)]
    for c in range(count if independent else 1):
        ct = vtkColorTransferFunction()
        ct.AddRGBPoint(0.0, *[0.3 * v for v in colours[c]])
        ct.AddRGBPoint(1.0, *colours[c])
        op = vtkPiecewiseFunction()
        op.AddPoint(0.0, 0.0)
        op.AddPoint(0.3, 0.0)
        op.AddPoint(1.0, 0.3)
        p.SetScalarOpacityUnitDistance(c, 0.1)
        p.SetColor(c, ct)
        p.SetScalarOpacity(c, op)
    if every_unit:
        for c in range(4):
            p.SetScalarOpacityUnitDistance(c, 0.1)


def capture(window):
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(window)
    w2i.SetInputBufferTypeToRGB()
    w2i.ReadFrontBufferOff()
    w2i.Update()
    out = vtkImageData()
    out.DeepCopy(w2i.GetOutput())
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("-o", "--output")
    parser.add_argument("--scenes", nargs="+", default=["1i", "2i", "3i", "4i", "4d", "4du"],
                        help="component count and i(ndependent) or d(ependent), e.g. 2i 4d; "
                        "a trailing u sets the unit distance on every property index")
    args = parser.parse_args()
    window = vtkRenderWindow()
    window.SetSize(SIZE, SIZE)
    window.SetMultiSamples(0)
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    rows = []
    scenes = [(int(c[0]), c[1] == "i", c.endswith("u")) for c in args.scenes]
    for count, independent, every_unit in scenes:
        image = fields(count)
        for blend, blend_name in [(0, "composite"), (1, "MIP")]:
            if not independent and blend != 0:
                continue
            settings = vtkMedVisRaycastMapper()
            settings.SetBlendMode(blend)
            if not independent:
                for c in range(3):
                    settings.SetWindow(c, 0.0, 1.0)
            reference_image = None
            for step in STEPS:
                errors = []
                for which in ("ours", "vtk"):
                    mapper = vtkMedVisRaycastMapper() if which == "ours" else \
                        vtkOpenGLGPUVolumeRayCastMapper()
                    mapper.SetInputData(image)
                    mapper.SetBlendMode(blend)
                    mapper.SetAutoAdjustSampleDistances(0)
                    mapper.SetSampleDistance(step * 2.0 / (N - 1))
                    if which == "ours" and not independent:
                        for c in range(3):
                            mapper.SetWindow(c, 0.0, 1.0)
                    volume = vtkVolume()
                    volume.SetMapper(mapper)
                    make_property(volume, count, independent, every_unit)
                    renderer.RemoveAllViewProps()
                    renderer.AddVolume(volume)
                    camera = renderer.GetActiveCamera()
                    camera.SetFocalPoint(1, 1, 1)
                    camera.SetPosition(1 + 4.0, 1 - 2.5, 1 + 5.0)
                    camera.SetViewUp(0, 0, 1)
                    camera.SetViewAngle(30)
                    renderer.ResetCameraClippingRange()
                    window.Render()
                    shot = capture(window)
                    if reference_image is None:
                        reference = vtkMedVisReferenceRaycaster()
                        reference.SetRenderer(renderer)
                        reference.SetVolume(volume)
                        reference.SetSettingsFrom(settings)
                        reference.SetStepsPerVoxel(16)
                        if not reference.Render():
                            sys.exit("the reference refused the scene")
                        reference_image = vtkImageData()
                        reference_image.DeepCopy(reference.GetOutput())
                    metrics = vtkMedVisImageMetrics()
                    metrics.Compare(shot, reference_image)
                    errors += [255 * metrics.GetRMSE(), 255 * metrics.GetMaximumError()]
                kind = "single" if count == 1 else \
                    ("independent" if independent else "dependent (RGBA)")
                if every_unit:
                    kind += ", unit distance on every index"
                rows.append((f"{count} {kind}",
                             blend_name, step, *errors))
    lines = ["# Multi-component parity: ours and VTK's GPU mapper against the reference", "",
             "Written by `bench/components_parity.py` (float data, 40^3, 128x128 px, EGL, Mesa "
             "llvmpipe). Errors in 8-bit steps over the footprint, against "
             "vtkMedVisReferenceRaycaster (16 samples per voxel), whose multi-component "
             "definitions (Private/vtkMedVisComponents.h) are VTK's per-sample combination in the "
             "limit of small steps: VTK's error should shrink with its step where that is all "
             "that differs. `step` in voxels.", "",
             "| data | mode | step | ours RMSE | ours max | VTK RMSE | VTK max |",
             "|---|---|---|---|---|---|---|"]
    for data, mode, step, orms, omax, vrms, vmax in rows:
        lines.append(f"| {data} | {mode} | {step:g} | {orms:.2f} | {omax:.1f} | {vrms:.2f} | "
                     f"{vmax:.1f} |")
    text = "\n".join(lines) + "\n"
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)
    print(text)


if __name__ == "__main__":
    main()
