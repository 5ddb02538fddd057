"""Python tests of the `medvis` package: wrapping, the head phantom and vtkMedVisRaycastMapper.

Run by ctest (MedVis.Python) as `/usr/bin/python3 -m pytest` with PYTHONPATH set to the build
tree's dist-packages folder, under xvfb-run. All rendering tests share ONE vtkRenderWindow
(the `window` session fixture): creating several X windows in one process is flaky under Xvfb.
Each test gets its own renderer, which is removed from the window again afterwards.
"""
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingVolume import vtkVolumeMapper

import medvis
from medvis import vtkMedVisHeadPhantomSource, vtkMedVisRaycastMapper

SOURCE_ROOT = Path(__file__).resolve().parents[4]
EXAMPLE = SOURCE_ROOT / "Examples" / "Python" / "render_phantom.py"
SIZE = 200


# --------------------------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------------------------
class ErrorRecorder:
    """Records the ErrorEvent / WarningEvent messages of VTK objects (and keeps them quiet)."""

    def __init__(self, *objects):
        self.errors = []
        self.warnings = []
        for obj in objects:
            self.watch(obj)

    def watch(self, obj):
        obj.AddObserver(vtkCommand.ErrorEvent, self._on_error)
        obj.AddObserver(vtkCommand.WarningEvent, self._on_warning)

    @calldata_type(VTK_STRING)
    def _on_error(self, obj, event, message):
        self.errors.append(message)

    @calldata_type(VTK_STRING)
    def _on_warning(self, obj, event, message):
        self.warnings.append(message)

    def clear(self):
        self.errors.clear()
        self.warnings.clear()


def make_phantom(dimensions=64, supersampling=1):
    phantom = vtkMedVisHeadPhantomSource()
    phantom.SetDimensions(dimensions, dimensions, dimensions)
    phantom.SetSupersampling(supersampling)
    phantom.Update()
    return phantom.GetOutput()


def voxels(image):
    """The scalars of a vtkImageData as a numpy array indexed [z, y, x]."""
    nx, ny, nz = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)


def head_property(prop):
    """The CT look of the C++ tests: skin translucent beige, bone opaque ivory."""
    color = vtkColorTransferFunction()
    for hu, r, g, b in [(-1000, 0, 0, 0), (-200, .55, .25, .15), (40, .88, .60, .50),
                        (80, .95, .35, .30), (400, 1, .90, .75), (1000, 1, 1, .95)]:
        color.AddRGBPoint(hu, r, g, b)
    opacity = vtkPiecewiseFunction()
    for hu, a in [(-1000, 0), (-100, 0), (40, .006), (55, .006), (65, .15), (75, .006),
                  (100, 0), (400, .02), (1000, .15)]:
        opacity.AddPoint(hu, a)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacityUnitDistance(2.0)


def grey_property(prop, lo, hi, alpha=1.0):
    """Black-to-white ramp over [lo, hi] with constant opacity, for the projections."""
    color = vtkColorTransferFunction()
    color.AddRGBPoint(lo, 0, 0, 0)
    color.AddRGBPoint(hi, 1, 1, 1)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(lo, alpha)
    opacity.AddPoint(hi, alpha)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()


def frame_head(renderer):
    """The C++ tests' standard view: from the front-left, a little above, head up (+z)."""
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0, -1, 0)
    camera.SetViewUp(0, 0, 1)
    camera.Azimuth(-35)
    camera.Elevation(20)
    renderer.ResetCamera()
    camera.Zoom(1.5)


def capture(window):
    """The back buffer after the last render, as a float array [row, column, rgb] in [0, 1]
    (row 0 is the bottom of the window)."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    image = grab.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, 3)
    return pixels.astype(np.float64) / 255.0


def centre(pixels, half=2):
    """Mean grey value of a small block at the centre of a capture."""
    h, w, _ = pixels.shape
    return pixels[h // 2 - half:h // 2 + half + 1, w // 2 - half:w // 2 + half + 1].mean()


def counters(mapper):
    return (mapper.GetVolumeUploadCount(), mapper.GetTransferFunctionUploadCount(),
            mapper.GetShaderBuildCount())


def get_window(mapper):
    window = [0.0, 0.0]
    mapper.GetWindow(window)
    return window


# --------------------------------------------------------------------------------------------
# Fixtures
# --------------------------------------------------------------------------------------------
@pytest.fixture(scope="session")
def window():
    """The one render window of the session (see the module docstring)."""
    win = vtkRenderWindow()
    win.SetMultiSamples(0)
    win.SetSize(SIZE, SIZE)
    yield win
    win.Finalize()


@pytest.fixture(scope="module")
def head_image():
    return make_phantom(64, 1)


class Scene:
    """A renderer with one phantom volume in the shared window."""

    def __init__(self, window, image):
        self.window = window
        self.mapper = vtkMedVisRaycastMapper()
        self.mapper.SetInputData(image)
        self.property = vtkVolumeProperty()
        head_property(self.property)
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(self.property)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        self.renderer.AddVolume(self.volume)
        frame_head(self.renderer)
        self.errors = ErrorRecorder(self.mapper)
        window.AddRenderer(self.renderer)

    def render(self):
        self.window.Render()
        return capture(self.window)

    def close(self):
        if self.window.HasRenderer(self.renderer):
            self.window.RemoveRenderer(self.renderer)  # releases the mapper's GL objects
        self.mapper.ReleaseGraphicsResources(self.window)


@pytest.fixture
def scene(window, head_image):
    s = Scene(window, head_image)
    yield s
    s.close()


# --------------------------------------------------------------------------------------------
# Wrapping
# --------------------------------------------------------------------------------------------
def test_package_exports_the_classes():
    assert "vtkMedVisRaycastMapper" in medvis.__all__
    assert "vtkMedVisHeadPhantomSource" in medvis.__all__
    assert issubclass(vtkMedVisRaycastMapper, vtkVolumeMapper)
    mapper = vtkMedVisRaycastMapper()
    assert mapper.IsA("vtkVolumeMapper")
    assert mapper.GetClassName() == "vtkMedVisRaycastMapper"
    source = vtkMedVisHeadPhantomSource()
    assert source.IsA("vtkImageAlgorithm")


def test_mapper_defaults():
    mapper = vtkMedVisRaycastMapper()
    assert mapper.GetSampleDistance() == pytest.approx(1.0)
    assert mapper.GetAutoAdjustSampleDistances() == 1
    assert mapper.GetLockSampleDistanceToInputSpacing() == 0
    assert mapper.GetEarlyRayTerminationThreshold() == pytest.approx(0.998)
    assert mapper.GetMaximumTextureMemory() == 0
    assert not mapper.GetWindowIsSet()
    assert counters(mapper) == (0, 0, 0)
    assert mapper.GetNumberOfGraphicsResources() == 0
    assert mapper.GetGPUMemoryBytes() == 0
    assert mapper.GetLastRenderDrew() is False


def test_print_self_mentions_window():
    mapper = vtkMedVisRaycastMapper()
    mapper.SetWindow(-160.0, 240.0)
    text = str(mapper)
    assert "vtkMedVisRaycastMapper" in text
    lines = [line for line in text.splitlines() if re.match(r"\s*Window\b", line)]
    assert lines, text
    assert "-160" in lines[0] and "240" in lines[0], lines[0]


# --------------------------------------------------------------------------------------------
# Head phantom
# --------------------------------------------------------------------------------------------
def test_phantom_defaults():
    source = vtkMedVisHeadPhantomSource()
    assert source.GetDimensions() == (128, 128, 128)
    assert source.GetPhysicalSize() == pytest.approx(200.0)
    assert source.GetCenter() == (0.0, 0.0, 0.0)
    assert source.GetSupersampling() == 2


def test_phantom_hounsfield_values():
    # 129 points over 200 mm: an odd count puts a sample on the centre, and a spacing of
    # 1.56 mm cannot step over the skull, which is about 2.8 mm thick along x.
    n = 129
    image = make_phantom(n, 1)
    assert image.GetScalarTypeAsString() == "short"
    assert image.GetNumberOfScalarComponents() == 1
    assert image.GetDimensions() == (n, n, n)
    a = voxels(image)
    assert a.dtype == np.int16
    c = n // 2
    assert a[0, 0, 0] == -1000  # air at a corner
    assert a[-1, -1, -1] == -1000
    assert a[c, c, c] == 40  # brain at the centre
    assert a.min() == -1000
    row = a[c, c, :]  # the x axis through the centre
    outer = np.concatenate([row[: n // 4], row[-(n // 4):]])
    assert outer.max() == 1000, row  # the skull, near both ends of the axis
    assert row[: n // 4].max() == 1000 and row[-(n // 4):].max() == 1000
    # Every documented tissue occurs (the model is additive, so overlaps add other values).
    values = set(np.unique(a).tolist())
    assert {-1000, 5, 40, 60, 70, 640, 1000} <= values, values
    assert a.max() == 1000


def test_phantom_geometry_follows_size_and_center():
    source = vtkMedVisHeadPhantomSource()
    source.SetDimensions(33, 33, 33)
    source.SetPhysicalSize(160.0)
    source.SetCenter(10.0, -20.0, 30.0)
    source.SetSupersampling(1)
    source.Update()
    image = source.GetOutput()
    bounds = image.GetBounds()
    assert bounds == pytest.approx((-70.0, 90.0, -100.0, 60.0, -50.0, 110.0))
    assert image.GetSpacing() == pytest.approx((5.0, 5.0, 5.0))
    assert image.GetScalarComponentAsDouble(16, 16, 16, 0) == 40.0


def test_phantom_supersampling_averages_the_edges():
    point = voxels(make_phantom(64, 1))
    averaged = voxels(make_phantom(64, 2))
    assert averaged.dtype == np.int16
    assert averaged[0, 0, 0] == -1000 and averaged[32, 32, 32] == 40
    assert averaged.min() >= -1000 and averaged.max() <= 1000
    # Partial volume: values between the tissue classes appear only with supersampling.
    assert len(np.unique(averaged)) > len(np.unique(point))


def test_evaluate_normalized():
    evaluate = vtkMedVisHeadPhantomSource.EvaluateNormalized
    assert evaluate(0.0, 0.0, 0.0) == pytest.approx(40.0)
    assert evaluate(0.99, 0.99, 0.99) == pytest.approx(-1000.0)
    assert max(evaluate(x / 100.0, 0.0, 0.0) for x in range(60, 80)) == pytest.approx(1000.0)


# --------------------------------------------------------------------------------------------
# Rendering
# --------------------------------------------------------------------------------------------
def test_composite_renders_the_head(scene):
    pixels = scene.render()
    assert scene.mapper.GetLastRenderDrew() is True
    assert scene.errors.errors == []
    assert pixels.shape == (SIZE, SIZE, 3)
    assert centre(pixels) > 0.05, "nothing drawn at the centre"
    assert pixels[0, 0].max() == 0.0 and pixels[-1, -1].max() == 0.0, "the corners must stay black"
    vol, table, shaders = counters(scene.mapper)
    assert vol >= 1 and table >= 1 and shaders >= 1
    assert scene.mapper.GetNumberOfGraphicsResources() > 0
    # int16 scalars are uploaded in their native precision: at least 2 bytes per voxel.
    assert scene.mapper.GetGPUMemoryBytes() >= 2 * 64 ** 3
    assert scene.mapper.GetActualSampleDistance() > 0.0


def test_maximum_brighter_than_minimum(scene):
    grey_property(scene.property, -1000.0, 1000.0)
    scene.mapper.SetBlendModeToMaximumIntensity()
    mip = centre(scene.render())
    assert scene.mapper.GetLastRenderDrew() is True
    scene.mapper.SetBlendModeToMinimumIntensity()
    minip = centre(scene.render())
    assert scene.mapper.GetLastRenderDrew() is True
    assert scene.errors.errors == []
    # The centre ray crosses the skull (+1000 HU, white) and, inside the bounding box, the
    # air around the head (-1000 HU, black).
    assert mip > 0.9
    assert minip < 0.1
    assert mip > minip + 0.5


def test_minimum_inside_the_brain_is_grey(window, head_image):
    # As the C++ minip scene: a block inside the brain, whose darkest value along each ray is
    # brain (40 HU) or CSF (5 HU), never air. On a ramp over [-20, 60] that is mid-grey.
    voi = vtkExtractVOI()
    voi.SetInputData(head_image)
    voi.SetVOI(19, 44, 19, 44, 19, 44)
    voi.Update()
    s = Scene(window, voi.GetOutput())
    try:
        grey_property(s.property, -20.0, 60.0)
        s.mapper.SetBlendModeToMinimumIntensity()
        value = centre(s.render())
        assert s.mapper.GetLastRenderDrew() is True
        assert s.errors.errors == []
        assert (5 + 20) / 80 - 0.05 <= value <= (40 + 20) / 80 + 0.05, value
    finally:
        s.close()


def test_window_changes_do_no_rebuild_work(scene):
    first = scene.render()
    assert scene.mapper.GetLastRenderDrew() is True
    before = counters(scene.mapper)
    assert all(count >= 1 for count in before), before
    images = []
    for i in range(20):
        lo = -1000.0 + 40.0 * i
        scene.mapper.SetWindow(lo, lo + 600.0 + 20.0 * i)
        images.append(scene.render())
        assert scene.mapper.GetLastRenderDrew() is True
    assert counters(scene.mapper) == before
    assert scene.errors.errors == []
    assert get_window(scene.mapper) == pytest.approx([-240.0, 740.0])
    # The window is applied, not ignored: the picture changed.
    assert np.abs(images[-1] - first).max() > 0.05


def test_window_level_and_reset(scene):
    scene.mapper.SetWindowLevel(400.0, 40.0)
    assert scene.mapper.GetWindowIsSet()
    assert get_window(scene.mapper) == pytest.approx([-160.0, 240.0])
    scene.render()
    assert scene.mapper.GetLastRenderDrew() is True
    scene.mapper.ResetWindow()
    assert not scene.mapper.GetWindowIsSet()
    scene.render()
    # With no window set, the window is the functions' range used by the last render.
    assert get_window(scene.mapper) == pytest.approx([-1000.0, 1000.0])
    assert scene.errors.errors == []


@pytest.mark.parametrize("lo, hi", [(5.0, 5.0), (10.0, -10.0), (math.nan, 100.0),
                                    (0.0, math.inf)])
def test_bad_window_is_rejected(lo, hi):
    mapper = vtkMedVisRaycastMapper()
    recorder = ErrorRecorder(mapper)
    mapper.SetWindow(-100.0, 100.0)
    assert recorder.errors == []
    mapper.SetWindow(lo, hi)
    assert len(recorder.errors) == 1, recorder.errors
    assert get_window(mapper) == [-100.0, 100.0]
    assert mapper.GetWindowIsSet()


def test_slice_without_slice_function_draws_nothing(scene):
    scene.mapper.SetBlendModeToSlice()
    pixels = scene.render()
    assert scene.errors.errors, "slice blending without a slice function must be reported"
    assert scene.mapper.GetLastRenderDrew() is False
    assert pixels.max() == 0.0


def test_release_graphics_resources_keeps_counters(scene):
    scene.render()
    assert scene.mapper.GetNumberOfGraphicsResources() > 0
    before = counters(scene.mapper)
    scene.window.RemoveRenderer(scene.renderer)
    scene.mapper.ReleaseGraphicsResources(scene.window)
    assert scene.mapper.GetNumberOfGraphicsResources() == 0
    assert scene.mapper.GetGPUMemoryBytes() == 0
    assert counters(scene.mapper) == before
    # Rendering again uploads again.
    scene.window.AddRenderer(scene.renderer)
    scene.render()
    assert scene.mapper.GetLastRenderDrew() is True
    assert scene.mapper.GetVolumeUploadCount() == before[0] + 1
    assert scene.errors.errors == []


# --------------------------------------------------------------------------------------------
# The example
# --------------------------------------------------------------------------------------------
def test_example_is_importable_without_side_effects():
    import importlib.util

    spec = importlib.util.spec_from_file_location("render_phantom", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert set(module.MODES) == {"composite", "mip", "minip"}
    assert callable(module.render) and callable(module.main)


@pytest.mark.parametrize("mode", ["composite", "mip", "minip"])
def test_example_writes_a_png(mode, tmp_path):
    output = tmp_path / f"phantom_{mode}.png"
    result = subprocess.run(
        [sys.executable, str(EXAMPLE), "--mode", mode, "--size", "120", "-o", str(output)],
        env=os.environ.copy(), capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr
    assert output.is_file() and output.stat().st_size > 0
    assert output.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    reader = vtkPNGReader()
    reader.SetFileName(str(output))
    reader.Update()
    image = reader.GetOutput()
    assert image.GetDimensions()[:2] == (120, 120)
    assert vtk_to_numpy(image.GetPointData().GetScalars()).max() > 0, "the picture is black"


def test_example_rejects_an_unknown_mode(tmp_path):
    result = subprocess.run(
        [sys.executable, str(EXAMPLE), "--mode", "isosurface", "-o", str(tmp_path / "x.png")],
        capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert "invalid choice" in result.stderr


# --------------------------------------------------------------------------------------------
# Skipping, surfaces, DRR (issues 5 and 7) from Python
# --------------------------------------------------------------------------------------------
def test_skipping_defaults_and_exactness(scene):
    mapper = scene.mapper
    assert mapper.GetEmptySpaceSkipping() == 1
    assert mapper.GetBrickSize() == 8
    assert mapper.GetUseJittering() == 0
    assert mapper.GetMaximumInteractiveSampleDistanceFactor() == pytest.approx(4.0)
    skipped = scene.render()
    assert mapper.GetBrickGridBuildCount() == 1
    assert mapper.GetLastBrickSize() >= 8
    mapper.EmptySpaceSkippingOff()
    full = scene.render()
    assert np.array_equal(skipped, full), "skipping must not change the picture"


def test_isosurface_renders_shaded_and_writes_depth(scene):
    scene.mapper.SetBlendModeToIsoSurface()
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(-1000.0, 1.0)
    opacity.AddPoint(1100.0, 1.0)
    scene.property.SetScalarOpacity(opacity)
    scene.property.ShadeOn()
    scene.property.GetIsoSurfaceValues().SetValue(0, 500.0)
    pixels = scene.render()
    assert not scene.errors.errors
    assert scene.mapper.GetLastRenderDrew()
    assert centre(pixels).max() > 0.3
    depth = scene.window.GetZbufferDataAtPoint(SIZE // 2, SIZE // 2)
    assert 0.0 < depth < 1.0, "the surface writes its depth"


def test_drr_is_brighter_through_bone(scene):
    scene.mapper.SetBlendModeToDRR()
    assert scene.mapper.GetBlendMode() == vtkMedVisRaycastMapper.DRR_BLEND == 32
    scene.mapper.SetMuWater(0.02)
    soft = scene.render()
    scene.mapper.SetMuWater(0.04)
    dense = scene.render()
    assert not scene.errors.errors
    assert dense.max() > soft.max() > 0.0
    # grey: the channels are equal
    assert np.allclose(dense[..., 0], dense[..., 1])
