"""vtkMedVisGradientHistogram on volumes with a known answer."""
import math

import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

from medvis import vtkMedVisAnalyticPhantomSource, vtkMedVisGradientHistogram


def _ramp(slope=0.5, dims=(21, 11, 6), spacing=(0.5, 1.0, 2.0)):
    """A linear ramp along world x with a rotated direction matrix: one |g| everywhere."""
    image = vtkImageData()
    image.SetDimensions(*dims)
    image.SetSpacing(*spacing)
    angle = math.radians(30.0)
    rotation = np.array([[math.cos(angle), -math.sin(angle), 0.0],
                         [math.sin(angle), math.cos(angle), 0.0],
                         [0.0, 0.0, 1.0]])
    image.SetDirectionMatrix(*rotation.flatten())
    k, j, i = np.meshgrid(np.arange(dims[2]), np.arange(dims[1]), np.arange(dims[0]),
                          indexing="ij")
    index = np.stack([i, j, k], axis=-1) * np.array(spacing)
    world = index @ rotation.T
    values = (3.0 + slope * world[..., 0]).astype(np.float64).ravel()
    image.GetPointData().SetScalars(numpy_to_vtk(values, deep=True))
    return image, values


def _histogram(image, **kwargs):
    hist = vtkMedVisGradientHistogram()
    hist.SetInputData(image)
    for name, value in kwargs.items():
        getattr(hist, "Set" + name)(*value if isinstance(value, tuple) else (value,))
    hist.Update()
    out = hist.GetOutput()
    nx, ny, _ = out.GetDimensions()
    counts = np.expm1(vtk_to_numpy(out.GetPointData().GetScalars()).reshape(ny, nx))
    return hist, out, counts


def test_ramp_has_one_gradient_magnitude():
    image, values = _ramp(slope=0.5)
    # 17 value bins: no voxel value falls on a bin edge (where rounding would pick a side).
    hist, out, counts = _histogram(image, ValueBins=17, GradientBins=10)
    n = values.size
    assert hist.GetLastCountedVoxels() == n
    assert counts.sum() == pytest.approx(n, rel=1e-6)
    # Default gradient axis [0, max |g|]: every voxel (faces included) in the last row.
    g0, g1 = hist.GetLastGradientMagnitudeRange()
    assert g0 == 0.0 and g1 == pytest.approx(0.5, rel=1e-12)
    assert counts[-1].sum() == pytest.approx(n, rel=1e-6)
    assert counts[:-1].sum() == 0.0
    # Value axis: the data range, and each column counts the voxels in its value bin.
    v0, v1 = hist.GetLastValueRange()
    assert (v0, v1) == pytest.approx((values.min(), values.max()))
    bins = np.minimum(16, ((values - v0) / (v1 - v0) * 17).astype(int))
    expected = np.bincount(bins, minlength=17)
    np.testing.assert_allclose(counts[-1], expected, rtol=1e-5, atol=1e-3)


def test_explicit_ranges_geometry_and_field_data():
    image, values = _ramp(slope=0.5)
    hist, out, counts = _histogram(image, ValueBins=8, GradientBins=4,
                                   ValueRange=(0.0, 16.0), GradientMagnitudeRange=(0.0, 0.9))
    assert out.GetDimensions() == (8, 4, 1)
    # Pixel centres at bin centres: origin (bw/2, bh/2), spacing (bw, bh).
    assert out.GetOrigin()[:2] == pytest.approx((1.0, 0.1125))
    assert out.GetSpacing()[:2] == pytest.approx((2.0, 0.225))
    fd = out.GetFieldData()
    assert tuple(vtk_to_numpy(fd.GetArray("ValueRange"))) == (0.0, 16.0)
    assert tuple(vtk_to_numpy(fd.GetArray("GradientMagnitudeRange"))) == (0.0, 0.9)
    # |g| = 0.5 lands in row 2 of [0, 0.9] / 4.
    assert counts[2].sum() == pytest.approx(hist.GetLastCountedVoxels(), rel=1e-6)
    # Log scaling: stored log(1 + count).
    raw = vtk_to_numpy(out.GetPointData().GetScalars())
    assert raw.max() == pytest.approx(math.log1p(counts.max()), rel=1e-5)


def test_values_outside_the_range_are_not_counted():
    image, values = _ramp(slope=0.5)
    hist, out, counts = _histogram(image, ValueBins=4, GradientBins=4, ValueRange=(3.0, 5.0))
    inside = np.count_nonzero((values >= 3.0) & (values <= 5.0))
    assert hist.GetLastCountedVoxels() == inside
    assert counts.sum() == pytest.approx(inside, rel=1e-6)


def test_sphere_boundary_has_the_largest_gradients():
    # Cosine shell of width W on 1 mm voxels: |g| <= pi / (2 W); interior and air have |g| = 0.
    source = vtkMedVisAnalyticPhantomSource()
    source.SetPhantomToSphere()
    source.SetDimensions(41, 41, 41)
    source.SetPhysicalSize(40, 40, 40)
    source.SetCenter(20, 20, 20)
    source.SetSphereRadius(10)
    source.SetSphereShellWidth(8)
    hist = vtkMedVisGradientHistogram()
    hist.SetInputConnection(source.GetOutputPort())
    hist.SetValueBins(16)
    hist.SetGradientBins(16)
    hist.Update()
    g1 = hist.GetLastGradientMagnitudeRange()[1]
    assert g1 <= math.pi / 16 * 1.01 and g1 >= math.pi / 16 * 0.95
    counts = np.expm1(vtk_to_numpy(hist.GetOutput().GetPointData().GetScalars()).reshape(16, 16))
    # Values 0 and 1 (air, interior) sit in the zero-gradient row.
    assert counts[0, 0] > 1000 and counts[0, -1] > 1000
    assert counts.sum() == pytest.approx(41 ** 3, rel=1e-6)


def test_bad_input_is_an_error():
    image = vtkImageData()
    image.SetDimensions(3, 3, 3)
    image.AllocateScalars(11, 2)  # two components
    hist = vtkMedVisGradientHistogram()
    hist.SetInputData(image)
    errors = []
    hist.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    hist.GetExecutive().AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    hist.Update()
    assert errors


def test_reference_drr_and_iso_from_python():
    """The reference's new modes are reachable from Python: DRR_BLEND, MuWater, GetDepth."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkRenderer, vtkVolume

    from medvis import vtkMedVisRaycastMapper, vtkMedVisReferenceRaycaster

    box = vtkMedVisAnalyticPhantomSource()
    box.SetPhantomToConstantBox()
    box.SetDimensions(32, 32, 32)
    box.SetPhysicalSize(31, 31, 31)
    box.SetCenter(15.5, 15.5, 15.5)
    box.SetValue(0.0)  # water
    mapper = vtkMedVisRaycastMapper()
    mapper.SetInputConnection(box.GetOutputPort())
    mapper.SetBlendMode(vtkMedVisReferenceRaycaster.DRR_BLEND)
    color, opacity = vtkColorTransferFunction(), vtkPiecewiseFunction()
    color.AddRGBPoint(-1000, 0, 0, 0)
    color.AddRGBPoint(1000, 1, 1, 1)
    opacity.AddPoint(-1000, 1)
    opacity.AddPoint(1000, 1)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.GetProperty().SetColor(color)
    volume.GetProperty().SetScalarOpacity(opacity)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(15.5, 15.5, 15.5)
    camera.SetPosition(15.5, 15.5, 215.5)
    camera.SetViewUp(0, 1, 0)
    camera.ParallelProjectionOn()
    camera.SetParallelScale(30)
    camera.SetClippingRange(100, 300)
    reference = vtkMedVisReferenceRaycaster()
    reference.SetRenderer(renderer)
    reference.SetVolume(volume)
    reference.SetSize(41, 41)
    reference.SetMuWater(0.02)
    assert reference.Render()
    rgba = vtk_to_numpy(reference.GetOutput().GetPointData().GetScalars()).reshape(41, 41, 4)
    assert rgba[20, 20, 0] == pytest.approx(1.0 - math.exp(-0.02 * 31.0), abs=1e-6)
    # Isosurface of the box's face value is never crossed inside: no depth anywhere.
    mapper.SetBlendModeToIsoSurface()
    volume.GetProperty().GetIsoSurfaceValues().SetValue(0, 0.5)
    assert reference.Render()
    depth = vtk_to_numpy(reference.GetDepth().GetPointData().GetScalars())
    assert depth.shape == (41 * 41,) and (depth == 1.0).all()
