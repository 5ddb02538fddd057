"""Several inputs from Python (issue 19): the overlay API and the reference's definition of it on
constant boxes, where the answers are exact (no window needed; the GPU side is held to the same
reference by TestMedVisRaycastOverlays)."""
import math

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)

from medvis import (vtkMedVisAnalyticPhantomSource, vtkMedVisRaycastMapper,
                    vtkMedVisReferenceRaycaster)


def _box():
    box = vtkMedVisAnalyticPhantomSource()
    box.SetPhantomToConstantBox()
    box.SetDimensions(32, 32, 32)
    box.SetPhysicalSize(31, 31, 31)
    box.SetCenter(15.5, 15.5, 15.5)
    box.Update()
    return box


def _property(r, g, b, alpha, unit):
    color, opacity = vtkColorTransferFunction(), vtkPiecewiseFunction()
    color.AddRGBPoint(0, r, g, b)
    color.AddRGBPoint(1, r, g, b)
    opacity.AddPoint(0, alpha)
    opacity.AddPoint(1, alpha)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(unit)
    return prop


def _scene(mapper, prop):
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(15.5, 15.5, 15.5)
    camera.SetPosition(15.5, 15.5, 215.5)
    camera.SetViewUp(0, 1, 0)
    camera.ParallelProjectionOn()
    camera.SetParallelScale(40)
    camera.SetClippingRange(100, 300)
    return volume, renderer


def _render(volume, renderer):
    reference = vtkMedVisReferenceRaycaster()
    reference.SetRenderer(renderer)
    reference.SetVolume(volume)
    reference.SetSize(41, 41)
    assert reference.Render()
    image = reference.GetOutput()
    return lambda x, y, c: image.GetScalarComponentAsDouble(x, y, 0, c)


def test_overlay_api():
    mapper = vtkMedVisRaycastMapper()
    box = _box()
    assert mapper.GetNumberOfOverlays() == 0
    mapper.SetOverlayInputConnection(1, box.GetOutputPort())
    mapper.SetOverlayProperty(1, _property(0, 0, 1, 0.1, 4.0))
    assert mapper.GetNumberOfOverlays() == 1
    assert mapper.GetOverlayInput(1).GetNumberOfPoints() == 32 ** 3
    assert not mapper.GetOverlayWindowIsSet(1)
    mapper.SetOverlayWindow(1, 0.25, 0.75)
    window = [0.0, 0.0]
    assert mapper.GetOverlayWindow(1, window) and window == [0.25, 0.75]
    errors = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(args))
    mapper.SetOverlayInputData(4, box.GetOutput())  # inputs are 1..3
    assert len(errors) == 1 and mapper.GetNumberOfOverlays() == 1
    mapper.RemoveOverlay(1)
    assert mapper.GetNumberOfOverlays() == 0


def test_identical_overlay_doubles_the_optical_depth():
    # The box twice on the same grid: through 31 mm of both, transmittance 0.9^(2 * 31 / 4).
    box = _box()
    mapper = vtkMedVisRaycastMapper()
    mapper.SetInputData(box.GetOutput())
    mapper.SetOverlayInputData(1, box.GetOutput())
    mapper.SetOverlayProperty(1, _property(1, 1, 1, 0.1, 4.0))
    volume, renderer = _scene(mapper, _property(1, 1, 1, 0.1, 4.0))
    pixel = _render(volume, renderer)
    assert abs(pixel(20, 20, 3) - (1 - 0.9 ** (2 * 31 / 4))) < 1e-6


def _red_box_and_shifted(overlay_property):
    """Input 0 the red box, overlay 1 the same box shifted by 20 mm in x with `overlay_property`,
    rendered: (mapper, pixel, a column through the overlay alone, a column through both)."""
    box = _box()
    mapper = vtkMedVisRaycastMapper()
    mapper.SetInputData(box.GetOutput())
    shift = vtkMatrix4x4()
    shift.SetElement(0, 3, 20.0)
    mapper.SetOverlayInputData(1, box.GetOutput())
    mapper.SetOverlayProperty(1, overlay_property)
    mapper.SetOverlayMatrix(1, shift)
    volume, renderer = _scene(mapper, _property(1, 0, 0, 0.1, 4.0))
    pixel = _render(volume, renderer)

    # Pixel centres across the 80 mm wide parallel view (x to the right).
    def x_of(col):
        return 15.5 - 40.0 + (col + 0.5) * 80.0 / 41.0
    only = next(c for c in range(41) if 33.0 < x_of(c) < 49.0)
    both = next(c for c in range(41) if 22.0 < x_of(c) < 29.0)
    return mapper, pixel, only, both


def test_shifted_overlay_covers_its_own_box():
    # A blue box shifted by 20 mm in x through its registration matrix: a ray through both sees
    # the colours weighted by optical depth, a ray through the overlay alone only blue.
    mapper, pixel, only, both = _red_box_and_shifted(_property(0, 0, 1, 0.2, 4.0))
    bounds = mapper.GetBounds()
    assert abs(bounds[1] - 51.0) < 1e-9  # grown to hold the overlay
    a = 1 - 0.8 ** (31 / 4)
    assert abs(pixel(only, 20, 2) - a) < 1e-6 and pixel(only, 20, 0) < 1e-9
    s_red, s_blue = -math.log(0.9), -math.log(0.8)
    alpha = 1 - (0.9 * 0.8) ** (31 / 4)
    assert abs(pixel(both, 20, 3) - alpha) < 1e-6
    assert abs(pixel(both, 20, 0) - alpha * s_red / (s_red + s_blue)) < 1e-6
    assert abs(pixel(both, 20, 2) - alpha * s_blue / (s_red + s_blue)) < 1e-6


def test_each_input_shades_with_its_own_material():
    # As above, the overlay shaded with ambient 0.5 (no diffuse, no specular), input 0 not: the
    # constant boxes have no gradient, so the shaded colour is exactly ambient * colour
    # (vtkMedVisShading.h) for the overlay alone; opacities are untouched (vtkMedVisOverlays.h).
    blue = _property(0, 0, 1, 0.2, 4.0)
    blue.ShadeOn()
    blue.SetAmbient(0.5)
    blue.SetDiffuse(0.0)
    blue.SetSpecular(0.0)
    mapper, pixel, only, both = _red_box_and_shifted(blue)
    a = 1 - 0.8 ** (31 / 4)
    assert abs(pixel(only, 20, 3) - a) < 1e-6
    assert abs(pixel(only, 20, 2) - 0.5 * a) < 1e-6 and pixel(only, 20, 0) < 1e-9
    s_red, s_blue = -math.log(0.9), -math.log(0.8)
    alpha = 1 - (0.9 * 0.8) ** (31 / 4)
    assert abs(pixel(both, 20, 3) - alpha) < 1e-6
    assert abs(pixel(both, 20, 0) - alpha * s_red / (s_red + s_blue)) < 1e-6  # input 0: flat
    assert abs(pixel(both, 20, 2) - 0.5 * alpha * s_blue / (s_red + s_blue)) < 1e-6
