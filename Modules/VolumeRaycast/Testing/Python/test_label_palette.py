"""vtkMedVisLabelPalette: the palette, the labels found, the colour and opacity it sets."""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkVolumeProperty

from medvis import vtkMedVisLabelPalette


def test_palette_repeats_every_eight_labels():
    n = vtkMedVisLabelPalette.GetNumberOfColors()
    assert n == 8
    first, ninth, second = [0.0] * 3, [0.0] * 3, [0.0] * 3
    vtkMedVisLabelPalette.GetColor(1, first)
    vtkMedVisLabelPalette.GetColor(1 + n, ninth)
    vtkMedVisLabelPalette.GetColor(2, second)
    assert first == ninth and first != second


def test_find_labels_lists_1_to_255_present_ascending():
    values = numpy_to_vtk(np.array([0, 7, 3, 3, 255, 0, 7], dtype=np.uint16), deep=True)
    labels = vtkIntArray()
    assert vtkMedVisLabelPalette.FindLabels(values, labels) == 3
    assert [labels.GetValue(i) for i in range(labels.GetNumberOfValues())] == [3, 7, 255]
    # Above 255 (no label table row) and 0 are not labels.
    values = numpy_to_vtk(np.array([0, 300, 256], dtype=np.uint16), deep=True)
    assert vtkMedVisLabelPalette.FindLabels(values, labels) == 0
    assert labels.GetNumberOfValues() == 0


def test_colours_and_opacity_go_to_the_label_functions_only():
    prop = vtkVolumeProperty()
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(-100.0, 0.0)
    opacity.AddPoint(100.0, 0.8)
    prop.SetScalarOpacity(opacity)
    values = numpy_to_vtk(np.array([0, 2, 5], dtype=np.uint8), deep=True)
    found = vtkIntArray()
    assert vtkMedVisLabelPalette.SetColors(prop, values, -100.0, 100.0, found) == 2
    rgb, want = [0.0] * 3, [0.0] * 3
    vtkMedVisLabelPalette.GetColor(5, want)
    prop.GetLabelColor(5).GetColor(0.0, rgb)
    assert np.allclose(rgb, want)
    assert prop.GetLabelColor(1) is None  # not present: untouched
    vtkMedVisLabelPalette.SetOpacity(prop, 2, 0.5)
    scaled = prop.GetLabelScalarOpacity(2)
    assert abs(scaled.GetValue(100.0) - 0.4) < 1e-12 and scaled.GetValue(-100.0) == 0.0
    vtkMedVisLabelPalette.SetOpacity(prop, 2, 0.0)  # hidden
    assert prop.GetLabelScalarOpacity(2).GetValue(100.0) == 0.0
    vtkMedVisLabelPalette.SetOpacity(prop, 2, 7.0)  # clamped to 1: the property's opacity
    assert abs(prop.GetLabelScalarOpacity(2).GetValue(100.0) - 0.8) < 1e-12
    # The property's own functions are not changed.
    assert prop.GetScalarOpacity().GetValue(100.0) == 0.8
