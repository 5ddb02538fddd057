"""Multi-component data from Python (issue 15): the reference's exact answers on constant boxes
(the definitions of Private/vtkMedVisComponents.h), and the per-component window API. No render
window: the mapper's pictures are tested by TestMedVisRaycastComponents."""
import math

from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkRenderer, vtkVolume
import numpy as np

from medvis import vtkMedVisRaycastMapper, vtkMedVisReferenceRaycaster

N = 32  # voxels per axis, spacing 1: every ray along z crosses 31 world units


def _box(values):
    """A 32^3 box whose every voxel holds `values` (one per component)."""
    data = np.tile(np.asarray(values, dtype=np.float32), (N * N * N, 1))
    array = numpy_to_vtk(data, deep=1)
    array.SetName("components")
    image = vtkImageData()
    image.SetDimensions(N, N, N)
    image.GetPointData().SetScalars(array)
    return image


def _constant(value):
    f = vtkPiecewiseFunction()
    f.AddPoint(0.0, value)
    f.AddPoint(1.0, value)
    return f


def _colour(r, g, b):
    c = vtkColorTransferFunction()
    c.AddRGBPoint(0.0, r, g, b)
    c.AddRGBPoint(1.0, r, g, b)
    return c


def _render(image, set_up, blend=0):
    mapper = vtkMedVisRaycastMapper()
    mapper.SetInputData(image)
    mapper.SetBlendMode(blend)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    set_up(volume.GetProperty(), mapper)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    c = 0.5 * (N - 1)
    camera.SetFocalPoint(c, c, c)
    camera.SetPosition(c, c, c + 200.0)
    camera.SetViewUp(0, 1, 0)
    camera.ParallelProjectionOn()
    camera.SetParallelScale(N)
    camera.SetClippingRange(100, 300)
    reference = vtkMedVisReferenceRaycaster()
    reference.SetRenderer(renderer)
    reference.SetVolume(volume)
    reference.SetSize(16, 16)
    reference.SetStepsPerVoxel(4)
    assert reference.Render()
    image = reference.GetOutput()
    return [image.GetScalarComponentAsDouble(8, 8, 0, k) for k in range(4)]


def test_two_independent_components_combine_as_defined():
    a0, a1, u = 0.1, 0.3, 4.0

    def set_up(p, mapper):
        p.SetIndependentComponents(1)
        p.SetColor(0, _colour(1.0, 1.0, 1.0))
        p.SetColor(1, _colour(1.0, 0.0, 0.0))
        p.SetScalarOpacity(0, _constant(a0))
        p.SetScalarOpacity(1, _constant(a1))
        p.SetScalarOpacityUnitDistance(0, u)
        p.SetScalarOpacityUnitDistance(1, u)

    px = _render(_box([0.5, 0.5]), set_up)
    s0, s1 = -math.log(1 - a0), -math.log(1 - a1)
    sigma = (s0 * s0 + s1 * s1) / (s0 + s1)
    alpha = 1 - math.exp(-sigma * (N - 1) / u)
    # The sample's colour is not clamped (VTK's); the pixel is.
    red = min(1.0, (s0 + s1) / sigma * alpha)
    green = min(1.0, s0 / sigma * alpha)
    assert abs(px[3] - alpha) < 1e-6
    assert abs(px[0] - red) < 1e-6
    assert abs(px[1] - green) < 1e-6


def test_component_weight_zero_removes_the_component():
    def set_up(p, mapper):
        p.SetIndependentComponents(1)
        p.SetColor(0, _colour(0.0, 1.0, 0.0))
        p.SetColor(1, _colour(1.0, 0.0, 0.0))
        p.SetScalarOpacity(0, _constant(0.2))
        p.SetScalarOpacity(1, _constant(0.2))
        p.SetComponentWeight(1, 0.0)

    px = _render(_box([0.5, 0.5]), set_up)
    alpha = 1 - 0.8 ** (N - 1)
    assert abs(px[1] - alpha) < 1e-6 and px[0] == 0.0


def test_dependent_rgba_takes_its_colour_from_the_data():
    def set_up(p, mapper):
        p.SetIndependentComponents(0)
        p.SetColor(_colour(1.0, 1.0, 1.0))
        p.SetScalarOpacity(_constant(0.1))
        for c in range(3):
            mapper.SetWindow(c, 0.0, 1.0)

    px = _render(_box([0.2, 0.4, 0.6, 0.5]), set_up)
    alpha = 1 - 0.9 ** (N - 1)
    for k, v in enumerate([0.2, 0.4, 0.6]):
        assert abs(px[k] - v * alpha) < 1e-6
    assert abs(px[3] - alpha) < 1e-6


def test_maximum_intensity_per_component():
    def set_up(p, mapper):
        p.SetIndependentComponents(1)
        for c, rgb in enumerate([(1, 0, 0), (0, 0, 1)]):
            p.SetColor(c, _colour(*rgb))
            p.SetScalarOpacity(c, _constant(0.5))
        p.SetComponentWeight(0, 0.5)

    px = _render(_box([0.5, 0.5]), set_up, blend=1)
    assert abs(px[0] - 0.25) < 1e-9 and abs(px[2] - 0.5) < 1e-9 and abs(px[3] - 0.75) < 1e-9


def test_per_component_window_api():
    m = vtkMedVisRaycastMapper()
    assert not m.GetWindowIsSet(1)
    m.SetWindow(1, 0.0, 10.0)
    m.SetWindow(2.0, 5.0)
    w = [0.0, 0.0]
    m.GetWindow(1, w)
    assert w == [0.0, 10.0] and m.GetWindowIsSet(1)
    m.GetWindow(0, w)
    assert w == [2.0, 5.0] and m.GetWindowIsSet(0)
    m.ResetWindow(1)
    assert not m.GetWindowIsSet(1) and m.GetWindowIsSet()
