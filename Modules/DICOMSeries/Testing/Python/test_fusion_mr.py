"""MR + MR fusion from Python (issue 19): the scene of TestMedVisDICOMFusionMR.cxx through the
`medvis` package, smaller (120 x 120 pixels).

The MR brain series (vtkMedVisDICOMSeriesReader, oblique) is fused with a copy of itself moved by
a known rigid motion A (8 degrees about (0.3, -0.5, 0.8) through its centre, then (7, -5, 4) mm)
and resampled by vtkImageReslice onto an axis-aligned 0.9 x 1.1 x 2.2 mm grid (the base handed to
vtkImageReslice with an identity direction matrix and origin 0, the reslice axes M^-1 A^-1, M the
base's index-aligned frame -> its data frame). The copy's overlay matrix A^-1 puts it back:
 - the copy alone (input 0 transparent) draws what the base alone draws, both cut 4 mm inside the
   base's box faces; 5 mm off along x the error grows at least 5x;
 - the fused scene (clip plane, overlay window changed without an upload) against
   vtkMedVisReferenceRaycaster within the overlay suite's bounds (RMSE 1.5, max 12 of 255).
Rendered headless through the EGL window when DISPLAY is empty (ctest), else in an X window.
"""
import os
from pathlib import Path

import numpy as np
import pytest

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction, vtkPlane
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkImagingCore import vtkImageReslice
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)

from medvis import (vtkMedVisDICOMSeriesReader, vtkMedVisImageMetrics, vtkMedVisRaycastMapper,
                    vtkMedVisReferenceRaycaster)

DATA = Path(os.environ.get("MEDVIS_DICOM_DATA", Path(__file__).resolve().parents[5] / "shared" / "data"))
SIZE = 120


class Errors:
    def __init__(self, obj):
        self.errors = []
        obj.AddObserver(vtkCommand.ErrorEvent, self.on_error)

    @calldata_type(VTK_STRING)
    def on_error(self, obj, event, text):
        self.errors.append(text)


@pytest.fixture(scope="module")
def base():
    folder = DATA / "mr-brain-t1post-btp"
    if not folder.is_dir():
        pytest.skip(f"real DICOM data missing at {DATA} (set MEDVIS_DATA_DIR)")
    reader = vtkMedVisDICOMSeriesReader()
    reader.SetDirectoryName(str(folder))
    reader.Update()
    image = vtkImageData()
    image.DeepCopy(reader.GetOutput())
    assert image.GetDimensions() == (260, 320, 24)
    return image


@pytest.fixture(scope="module")
def window():
    win = vtkRenderWindow()
    win.SetMultiSamples(0)
    win.SetOffScreenRendering(1)
    win.SetSize(SIZE, SIZE)
    yield win
    win.Finalize()


def index_aligned_to_data(image):
    """The base's index-aligned frame (origin 0, identity direction) -> its data frame."""
    m = vtkMatrix4x4()
    d = image.GetDirectionMatrix()
    for r in range(3):
        for c in range(3):
            m.SetElement(r, c, d.GetElement(r, c))
        m.SetElement(r, 3, image.GetOrigin()[r])
    return m


def motion_of(image):
    centre = image.GetCenter()
    t = vtkTransform()
    t.PostMultiply()
    t.Translate(-centre[0], -centre[1], -centre[2])
    t.RotateWXYZ(8.0, 0.3, -0.5, 0.8)
    t.Translate(centre[0] + 7.0, centre[1] - 5.0, centre[2] + 4.0)
    m = vtkMatrix4x4()
    m.DeepCopy(t.GetMatrix())
    return m


def moved_copy(image, motion, spacing=(0.9, 1.1, 2.2)):
    dims, sp = image.GetDimensions(), image.GetSpacing()
    to_data = index_aligned_to_data(image)
    corners = []
    for c in range(8):
        aligned = [(dims[a] - 1) * sp[a] if c & (1 << a) else 0.0 for a in range(3)] + [1.0]
        corners.append(motion.MultiplyPoint(to_data.MultiplyPoint(aligned))[:3])
    lo, hi = np.min(corners, axis=0), np.max(corners, axis=0)
    extent = [0, 0, 0, 0, 0, 0]
    for a in range(3):
        extent[2 * a + 1] = int(np.ceil((hi[a] - lo[a]) / spacing[a]))
    back, from_data, axes = vtkMatrix4x4(), vtkMatrix4x4(), vtkMatrix4x4()
    vtkMatrix4x4.Invert(motion, back)
    vtkMatrix4x4.Invert(to_data, from_data)
    vtkMatrix4x4.Multiply4x4(from_data, back, axes)
    aligned = vtkImageData()
    aligned.ShallowCopy(image)
    aligned.SetOrigin(0.0, 0.0, 0.0)
    aligned.SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1)
    reslice = vtkImageReslice()
    reslice.SetInputData(aligned)
    reslice.SetResliceAxes(axes)
    reslice.SetInterpolationModeToLinear()
    reslice.SetBackgroundLevel(0.0)
    reslice.SetOutputSpacing(*spacing)
    reslice.SetOutputOrigin(*lo)
    reslice.SetOutputExtent(extent)
    reslice.Update()
    copy = vtkImageData()
    copy.DeepCopy(reslice.GetOutput())
    copy.SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1)
    return copy


def inset_box(image, inset, mapper):
    """World clip planes `inset` mm inside each face of the image's box."""
    dims, sp, o = image.GetDimensions(), image.GetSpacing(), image.GetOrigin()
    d = image.GetDirectionMatrix()
    for a in range(3):
        axis = np.array([d.GetElement(r, a) for r in range(3)])
        length = (dims[a] - 1) * sp[a]
        for along, sign in ((inset, 1.0), (length - inset, -1.0)):
            plane = vtkPlane()
            plane.SetOrigin(*(np.array(o) + along * axis))
            plane.SetNormal(*(sign * axis))
            mapper.AddClippingPlane(plane)


def grey(prop, alpha_scale):
    color, opacity = vtkColorTransferFunction(), vtkPiecewiseFunction()
    for x, r, g, b in ((0, 0, 0, 0), (400, 0.35, 0.35, 0.38), (1200, 0.75, 0.75, 0.75),
                       (2505, 1, 1, 1)):
        color.AddRGBPoint(x, r, g, b)
    for x, a in ((0, 0), (250, 0), (700, 0.04), (1400, 0.12), (2505, 0.4)):
        opacity.AddPoint(x, a * alpha_scale)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacityUnitDistance(2.0)


def hot(prop):
    color, opacity = vtkColorTransferFunction(), vtkPiecewiseFunction()
    for x, r, g, b in ((0, 0, 0, 0), (1000, 0.7, 0, 0), (1800, 1, 0.6, 0), (2505, 1, 1, 0.7)):
        color.AddRGBPoint(x, r, g, b)
    for x, a in ((0, 0), (1100, 0), (1500, 0.25), (2505, 0.6)):
        opacity.AddPoint(x, a)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacityUnitDistance(2.0)


class Scene:
    def __init__(self, window, image):
        self.window = window
        self.mapper = vtkMedVisRaycastMapper()
        self.mapper.SetInputData(image)
        self.mapper.AutoAdjustSampleDistancesOff()
        self.mapper.SetSampleDistance(0.5)
        self.property = vtkVolumeProperty()
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(self.property)
        self.renderer = vtkRenderer()
        self.renderer.AddVolume(self.volume)
        camera = self.renderer.GetActiveCamera()
        camera.SetFocalPoint(0, 0, 0)
        camera.SetPosition(0.5, -1.0, 0.6)
        camera.SetViewUp(0, 0, 1)
        bounds = image.GetBounds()
        self.renderer.ResetCamera(bounds)
        camera.Zoom(1.3)
        self.renderer.ResetCameraClippingRange(bounds)
        self.errors = Errors(self.mapper)
        window.AddRenderer(self.renderer)

    def render(self):
        self.window.Render()
        assert self.mapper.GetLastRenderDrew() and not self.errors.errors, self.errors.errors
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        shot = vtkImageData()
        shot.DeepCopy(grab.GetOutput())
        return shot

    def close(self):
        self.window.RemoveRenderer(self.renderer)
        self.mapper.ReleaseGraphicsResources(self.window)


def score(test, reference):
    metrics = vtkMedVisImageMetrics()
    assert metrics.Compare(test, reference)
    return (255.0 * metrics.GetRMSE(), 255.0 * metrics.GetMaximumError(),
            metrics.GetFractionAbove4(), metrics.GetNumberOfFootprintPixels())


def test_registered_copy_lands_on_the_base(base, window):
    motion = motion_of(base)
    copy = moved_copy(base, motion)
    registration = vtkMatrix4x4()
    vtkMatrix4x4.Invert(motion, registration)
    wrong = vtkMatrix4x4()
    wrong.DeepCopy(registration)
    wrong.SetElement(0, 3, wrong.GetElement(0, 3) + 5.0)
    s = Scene(window, base)
    try:
        inset_box(base, 4.0, s.mapper)
        grey(s.property, 1.0)
        alone = s.render()
        same = vtkVolumeProperty()
        grey(same, 1.0)
        grey(s.property, 0.0)  # input 0 transparent: the picture is the copy's
        s.mapper.SetOverlayInputData(1, copy)
        s.mapper.SetOverlayProperty(1, same)
        s.mapper.SetOverlayMatrix(1, registration)
        good = score(s.render(), alone)
        s.mapper.SetOverlayMatrix(1, wrong)
        bad = score(s.render(), alone)
    finally:
        s.close()
    print(f"registered copy against the base: RMSE {good[0]:.2f}/255, "
          f"{100 * good[2]:.1f}% off by > 4/255, footprint {good[3]}; 5 mm off: RMSE {bad[0]:.2f}")
    assert good[3] > 2000
    assert good[0] <= 2.5 and good[2] <= 0.03
    assert bad[0] >= 5.0 * good[0]


def test_fused_scene_against_the_reference(base, window):
    motion = motion_of(base)
    copy = moved_copy(base, motion)
    registration = vtkMatrix4x4()
    vtkMatrix4x4.Invert(motion, registration)
    s = Scene(window, base)
    try:
        grey(s.property, 1.0)
        overlay = vtkVolumeProperty()
        hot(overlay)
        s.mapper.SetOverlayInputData(1, copy)
        s.mapper.SetOverlayProperty(1, overlay)
        s.mapper.SetOverlayMatrix(1, registration)
        s.mapper.SetOverlayWindow(1, 300.0, 2200.0)
        plane = vtkPlane()
        plane.SetOrigin(*base.GetCenter())
        plane.SetNormal(0.0, 1.0, 0.0)
        s.mapper.AddClippingPlane(plane)
        before = s.render()
        uploads = s.mapper.GetVolumeUploadCount()
        s.mapper.SetOverlayWindow(1, 100.0, 2000.0)
        fused = s.render()
        assert s.mapper.GetVolumeUploadCount() == uploads
        changed = np.abs(vtk_to_numpy(before.GetPointData().GetScalars()).astype(int) -
                         vtk_to_numpy(fused.GetPointData().GetScalars()).astype(int)).max()
        assert changed >= 8
        reference = vtkMedVisReferenceRaycaster()
        reference.SetRenderer(s.renderer)
        reference.SetVolume(s.volume)
        reference.SetStepsPerVoxel(4)
        reference.SetSize(SIZE, SIZE)
        assert reference.Render()
        rmse, worst, _, footprint = score(fused, reference.GetOutput())
    finally:
        s.close()
    print(f"fused against the reference: RMSE {rmse:.2f}/255, max {worst:.1f}/255, "
          f"footprint {footprint}; the overlay window changed the picture by {changed}/255")
    assert footprint > 2000
    assert rmse <= 1.5 and worst <= 12.0
