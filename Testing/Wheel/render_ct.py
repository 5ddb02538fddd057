"""MedVis.Wheel.EGL / MedVis.Wheel.OSMesa (issue 18): the installed wheel renders the real CT.

    <venv>/bin/python render_ct.py --data DATA_DIR --baseline TestMedVisDICOMWholeBodyBone.png
        --temp DIR --window vtkEGLRenderWindow|vtkOSOpenGLRenderWindow [--out PNG]
        [--same-as PNG]

Run by ctest with the venv of MedVis.Wheel.Install (wheel_venv.py), DISPLAY unset and no
PYTHONPATH: `import medvis` must come from that venv, with pip's VTK 9.5.0 and none of Debian's
VTK 9.1 loaded. Then, as TestMedVisDICOMSeriesRender.cxx does in C++ (the same scene, 200x400,
bone preset, front view): reads ../shared/data's whole-body CT with
medvis.vtkMedVisDICOMSeriesReader, renders it with medvis.vtkMedVisRaycastMapper in the window
VTK gives (its EGL window, or its OSMesa one with VTK_DEFAULT_OPENGL_WINDOW), compares with the
baseline made with VTK 9.1 (vtkTesting, threshold 0.05, as the C++ test), windows it twice (0
volume, transfer-function or shader uploads: the mapper's counters) and resets the window (the
first picture again, exactly). --out writes the first frame; --same-as compares it with another
run's (OSMesa against EGL: the same picture). Exit 125 when the data is missing (Skipped).
"""
import argparse
import os
import sys
from pathlib import Path


def fail(message):
    sys.exit(f"ERROR: {message}")


def loaded_libraries():
    """Paths of the shared objects this process has mapped (/proc/self/maps)."""
    paths = set()
    with open("/proc/self/maps") as maps:
        for line in maps:
            parts = line.split()
            if len(parts) >= 6 and ".so" in parts[5]:
                paths.add(parts[5])
    return paths


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", required=True)
    parser.add_argument("--baseline", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--window", required=True)
    parser.add_argument("--out")
    parser.add_argument("--same-as")
    args = parser.parse_args()
    folder = Path(args.data) / "ct-wholebody-tcga-thca"
    if not folder.is_dir():
        print(f"SKIPPED: the real DICOM data was not found at {folder}")
        return 125
    if os.environ.get("DISPLAY") or os.environ.get("PYTHONPATH"):
        fail("run with DISPLAY and PYTHONPATH unset (a fresh venv, no X server)")

    import medvis
    from vtkmodules.vtkCommonCore import vtkVersion
    from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
    from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
    from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                             vtkRenderWindow, vtkVolume, vtkVolumeProperty,
                                             vtkWindowToImageFilter)
    from vtkmodules.vtkTestingRendering import vtkTesting

    # Where everything came from: the venv, pip's VTK 9.5.0, no Debian VTK.
    prefix = os.path.realpath(sys.prefix)
    if not os.path.realpath(medvis.__file__).startswith(prefix + os.sep):
        fail(f"medvis imported from {medvis.__file__}, not from the venv {prefix}")
    if vtkVersion.GetVTKVersion() != "9.5.0":
        fail(f"VTK {vtkVersion.GetVTKVersion()} loaded, not pip's 9.5.0")
    print(f"medvis from {os.path.dirname(medvis.__file__)}, VTK {vtkVersion.GetVTKVersion()}")

    reader = medvis.vtkMedVisDICOMSeriesReader()
    reader.SetDirectoryName(str(folder))
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() != 512 * 512 * 269:
        fail(f"the whole-body CT was not read ({image.GetDimensions()})")

    # The scene of TestMedVisDICOMSeriesRender.cxx (its baseline): bone preset in HU.
    color = vtkColorTransferFunction()
    for x, r, g, b in ((-1024.0, 0.0, 0.0, 0.0), (100.0, 0.6, 0.3, 0.2),
                       (250.0, 0.9, 0.75, 0.6), (1200.0, 1.0, 1.0, 0.95)):
        color.AddRGBPoint(x, r, g, b)
    opacity = vtkPiecewiseFunction()
    for x, a in ((-1024.0, 0.0), (120.0, 0.0), (250.0, 0.3), (1200.0, 0.9), (3071.0, 0.9)):
        opacity.AddPoint(x, a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacityUnitDistance(2.0)
    mapper = medvis.vtkMedVisRaycastMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.SetBackground(0.0, 0.0, 0.0)
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    if window.GetClassName() != args.window:
        fail(f"vtkRenderWindow() gave {window.GetClassName()}, not {args.window}")
    window.SetMultiSamples(0)
    window.SetSize(200, 400)
    window.AddRenderer(renderer)
    center = image.GetCenter()
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(center)
    camera.SetPosition(center[0], center[1] - 1000.0, center[2])  # anterior: -y in LPS
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCamera()
    camera.Zoom(1.6)

    def render():
        window.Render()
        if not mapper.GetLastRenderDrew():
            fail("the mapper drew nothing")
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.ReadFrontBufferOff()
        grab.ShouldRerenderOff()
        grab.Update()
        out = vtkImageData()
        out.DeepCopy(grab.GetOutput())
        return out

    def counters():
        return (mapper.GetVolumeUploadCount(), mapper.GetTransferFunctionUploadCount(),
                mapper.GetShaderBuildCount())

    def compare(a, b):
        metrics = medvis.vtkMedVisImageMetrics()
        if not metrics.Compare(a, b):
            fail("the images cannot be compared (size or type)")
        return metrics.GetRMSE() * 255.0, metrics.GetMaximumError() * 255.0

    def regression(label):
        testing = vtkTesting()
        for arg in ("-V", args.baseline, "-T", args.temp):
            testing.AddArgument(arg)
        if not testing.IsValidImageSpecified():
            fail(f"no baseline at {args.baseline}: the comparison did not run")
        testing.SetRenderWindow(window)
        result = testing.RegressionTest(0.05)
        print(f"{label}: vtkTesting against {os.path.basename(args.baseline)} returned {result} "
              "(1 = passed, threshold 0.05)")
        if result != vtkTesting.PASSED:
            fail(f"{label}: the picture differs from the VTK 9.1 baseline {args.baseline}")

    first = render()
    start = counters()
    if min(start) < 1:
        fail(f"the first frame uploaded nothing? counters {start}")
    regression("first frame")
    png = vtkPNGReader()
    png.SetFileName(args.baseline)
    png.Update()
    rmse, worst = compare(first, png.GetOutput())
    print(f"first frame against the baseline: RMSE {rmse:.3f}/255, max {worst:.0f}/255")

    # Windowing twice (soft tissue, then bone): different pictures, no upload, no rebuild.
    frames = []
    for width, level in ((400.0, 40.0), (1800.0, 400.0)):
        mapper.SetWindowLevel(width, level)
        frames.append(render())
        now = counters()
        if now != start:
            fail(f"window W {width} L {level}: counters (volume, transfer function, shaders) "
                 f"went from {start} to {now}")
    for frame, label in zip(frames, ("W 400 L 40", "W 1800 L 400")):
        rmse, worst = compare(frame, first)
        print(f"window {label}: 0 uploads, RMSE {rmse:.2f}/255 against the first frame")
        if worst == 0.0:
            fail(f"window {label}: the picture did not change (the window was not applied)")
    mapper.ResetWindow()
    again = render()
    rmse, worst = compare(again, first)
    print(f"window reset: 0 uploads, RMSE {rmse:.3f}/255, max {worst:.0f}/255 against the first")
    if counters() != start or worst != 0.0:
        fail("after ResetWindow the picture or the counters are not the first frame's")
    regression("after two windows and a reset")

    if args.out:
        writer = vtkPNGWriter()
        writer.SetFileName(args.out)
        writer.SetInputData(first)
        writer.Write()
        print(f"wrote {args.out}")
    if args.same_as:
        other = vtkPNGReader()
        if not os.path.isfile(args.same_as):
            fail(f"{args.same_as} does not exist: the comparison did not run")
        other.SetFileName(args.same_as)
        other.Update()
        rmse, worst = compare(first, other.GetOutput())
        print(f"against {args.same_as}: RMSE {rmse:.3f}/255, max {worst:.0f}/255")
        if worst != 0.0:
            fail(f"the picture differs from {args.same_as}")

    # Which libraries drew it: pip's VTK from the venv only, and the window's GL library.
    libs = loaded_libraries()
    vtk_libs = [p for p in libs if os.path.basename(p).startswith("libvtk")]
    foreign = [p for p in vtk_libs if not os.path.realpath(p).startswith(prefix + os.sep)]
    if foreign:
        fail(f"VTK libraries from outside the venv are loaded: {sorted(foreign)[:3]}")
    gl = sorted(os.path.basename(p) for p in libs
                if any(k in os.path.basename(p) for k in ("OSMesa", "EGL", "GLX")))
    print(f"{len(vtk_libs)} VTK libraries, all from the venv; GL libraries: {gl}")
    if args.window == "vtkOSOpenGLRenderWindow" and not any("OSMesa" in g for g in gl):
        fail("the OSMesa window rendered without libOSMesa loaded")
    if args.window == "vtkEGLRenderWindow" and not any(g.startswith("libEGL") for g in gl):
        fail("the EGL window rendered without libEGL loaded")
    print(f"passed: {window.GetClassName()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
