"""Headless Python: `import medvis` with DISPLAY unset or empty is enough for vtkRenderWindow() to
be the EGL window, and it renders vtkMedVisRaycastMapper like the X test's baseline.

Run by ctest (MedVis.Headless.Python) with DISPLAY empty, PYTHONPATH at the build tree's
dist-packages folder and MEDVIS_BASELINE_DIR / MEDVIS_TEMP_DIR set.
"""
import os
from pathlib import Path

import pytest

# Before anything renders: this process has no X display (ctest sets DISPLAY empty; unset too).
os.environ.pop("DISPLAY", None)

from vtkmodules.vtkCommonCore import vtkCommand, vtkUnsignedCharArray  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow,  # noqa: E402
                                         vtkRenderWindowInteractor, vtkVolume,
                                         vtkVolumeProperty)
from vtkmodules.vtkTestingRendering import vtkTesting  # noqa: E402
# Registers VTK's X interactor override: the headless factory must replace it.
import vtkmodules.vtkRenderingUI  # noqa: E402,F401

import medvis  # noqa: E402

BASELINES = Path(os.environ.get("MEDVIS_BASELINE_DIR", Path(__file__).resolve().parents[4] /
                                "Testing" / "Baseline"))
TEMP = Path(os.environ.get("MEDVIS_TEMP_DIR", "/tmp"))
# The X test's threshold (TestMedVisRaycastScenes: CompareWithBaseline(..., 0.05)).
THRESHOLD = 0.05


class Errors:
    def __init__(self, obj):
        self.count = 0
        obj.AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, obj, event):
        self.count += 1


def composite_scene(window):
    """The `composite` scene of TestMedVisRaycastScenes: 128^3 head, CT property, 300x300."""
    phantom = medvis.vtkMedVisHeadPhantomSource()
    phantom.SetDimensions(128, 128, 128)
    phantom.SetSupersampling(2)
    mapper = medvis.vtkMedVisRaycastMapper()
    mapper.SetInputConnection(phantom.GetOutputPort())
    prop = vtkVolumeProperty()
    medvis.vtkMedVisHeadPhantomSource.ApplyCTProperty(prop)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.SetBackground(0.0, 0.0, 0.0)
    renderer.AddVolume(volume)
    window.SetMultiSamples(0)
    window.SetSize(300, 300)
    window.AddRenderer(renderer)
    # medvistest::FrameHead
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(0.0, -1.0, 0.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.Azimuth(-35.0)
    camera.Elevation(20.0)
    renderer.ResetCamera()
    camera.Zoom(1.5)
    return mapper, renderer


def compare(window, baseline, threshold=THRESHOLD):
    assert baseline.is_file(), f"missing baseline {baseline}"
    testing = vtkTesting()
    for arg in ("-V", str(baseline), "-T", str(TEMP)):
        testing.AddArgument(arg)
    testing.SetRenderWindow(window)
    return testing.RegressionTest(threshold)


def test_headless_is_detected():
    assert medvis.is_headless()
    assert medvis.vtkMedVisHeadlessFactory.IsInstalled()


def test_render_window_is_the_egl_window():
    window = vtkRenderWindow()
    assert window.GetClassName() == "vtkMedVisEGLRenderWindow"
    assert isinstance(window, medvis.vtkMedVisEGLRenderWindow)
    interactor = vtkRenderWindowInteractor()
    assert interactor.GetClassName() == "vtkGenericRenderWindowInteractor"
    # Without a window system there is no event loop: Start() returns at once.
    interactor.SetRenderWindow(window)
    interactor.Initialize()
    interactor.Start()


def test_composite_matches_the_x_baseline():
    TEMP.mkdir(parents=True, exist_ok=True)
    window = vtkRenderWindow()
    errors = Errors(window)
    mapper, _ = composite_scene(window)
    window.Render()
    assert mapper.GetLastRenderDrew()
    assert errors.count == 0
    assert window.HasContext()
    print(window.GetEGLPlatform(), window.GetOpenGLRendererString())
    assert "OpenGL version string" in window.ReportCapabilities()
    assert compare(window, BASELINES / "TestMedVisComposite.png") == vtkTesting.PASSED
    # The comparison can fail: the same picture is not the MIP baseline.
    assert compare(window, BASELINES / "TestMedVisMaximumIntensity.png") == vtkTesting.FAILED
    window.Finalize()
    assert mapper.GetNumberOfGraphicsResources() == 0


def test_new_render_window_helper():
    window = medvis.new_render_window(offscreen=True, size=(32, 24))
    assert window.GetClassName() == "vtkMedVisEGLRenderWindow"
    assert tuple(window.GetSize()) == (32, 24)
    # A visible window cannot exist here: the request is ignored, the window stays offscreen.
    shown = medvis.new_render_window(offscreen=False)
    assert shown.GetOffScreenRendering() == 1
    renderer = vtkRenderer()
    renderer.SetBackground(1.0, 0.0, 0.0)
    window.AddRenderer(renderer)
    window.Render()
    pixels = vtkUnsignedCharArray()
    assert window.GetPixelData(0, 0, 31, 23, 1, pixels, 0) == 1  # VTK_OK
    assert pixels.GetNumberOfValues() == 32 * 24 * 3
    assert pixels.GetValue(0) == 255 and pixels.GetValue(1) == 0
    forced = medvis.new_render_window(egl=True)
    assert forced.GetClassName() == "vtkMedVisEGLRenderWindow"


def test_no_device_is_a_clean_error(monkeypatch):
    monkeypatch.setenv("MEDVIS_EGL_DEVICE_INDEX", "99")
    window = vtkRenderWindow()
    errors = Errors(window)
    window.AddRenderer(vtkRenderer())
    window.Render()
    assert errors.count == 1
    assert not window.HasContext()
    assert window.SupportsOpenGL() == 0
