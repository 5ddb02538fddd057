"""The preset library from Python: built-in presets, applying, windowing, errors."""
import json

import pytest
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, reference, vtkCommand
from vtkmodules.vtkRenderingCore import vtkVolumeProperty

import medvis

REQUIRED = ["Bone", "Cardiac", "GE", "Grayscale", "Muscle and Bone", "NIH", "Red Vessels",
            "Stern", "CT-Bone", "CT-Soft-Tissue", "CT-Lung", "CT-Cardiac", "CT-MIP",
            "MR-Default", "MR-Angio"]


class Errors:
    """Collects the error messages an object emits (and keeps them off the console)."""

    def __init__(self, obj):
        self.messages = []

        @calldata_type(VTK_STRING)
        def on_error(caller, event, text):
            self.messages.append(text)

        self._observer = on_error
        obj.AddObserver(vtkCommand.ErrorEvent, on_error)


@pytest.fixture()
def library():
    lib = medvis.vtkMedVisPresetLibrary()
    assert lib.LoadBuiltInPresets()
    return lib


def test_builtin_presets_load(library):
    names = [library.GetPresetName(i) for i in range(library.GetNumberOfPresets())]
    for name in REQUIRED:
        assert name in names
    assert library.FindPreset("ct-bone") == names.index("CT-Bone")
    assert library.FindPreset("nope") == -1


def test_every_preset_applies_over_its_window(library):
    for i in range(library.GetNumberOfPresets()):
        name = library.GetPresetName(i)
        w, l = reference(0.0), reference(0.0)
        assert library.GetPresetWindowLevel(name, w, l)
        prop = vtkVolumeProperty()
        mapper = medvis.vtkMedVisRaycastMapper()
        assert library.Apply(name, prop, mapper)
        lo, hi = mapper.GetWindow()
        assert lo == pytest.approx(float(l) - float(w) / 2)
        assert hi == pytest.approx(float(l) + float(w) / 2)
        assert prop.GetRGBTransferFunction(0).GetRange() == pytest.approx((lo, hi))
        assert prop.GetScalarOpacity(0).GetRange() == pytest.approx((lo, hi))
        assert mapper.GetBlendMode() == library.GetPresetBlendMode(name)


def test_window_moves_the_preset(library):
    prop = vtkVolumeProperty()
    mapper = medvis.vtkMedVisRaycastMapper()
    assert library.Apply("CT-Bone", prop, mapper, 1000, 900)
    assert mapper.GetWindow() == pytest.approx((400, 1400))
    # The functions stay over the default window: the mapper stretches them at render time.
    w, l = reference(0.0), reference(0.0)
    library.GetPresetWindowLevel("CT-Bone", w, l)
    assert prop.GetScalarOpacity(0).GetRange() == pytest.approx(
        (float(l) - float(w) / 2, float(l) + float(w) / 2))


def test_bad_file_is_rejected(tmp_path):
    lib = medvis.vtkMedVisPresetLibrary()
    errors = Errors(lib)
    preset = {"formatVersion": 1, "name": "X", "description": "x", "modality": "CT",
              "window": {"width": 100, "level": 0}, "blendMode": "composite",
              "scalarOpacityUnitDistance": 1, "color": [[0, 0, 0, 0], [1, 1, 1, 1]],
              "opacity": [[0, 0], [0.5, 0.2], [0.4, 1]]}
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(preset))
    assert not lib.LoadFile(str(path))
    assert lib.GetNumberOfPresets() == 0
    assert len(errors.messages) == 1
    assert str(path) in errors.messages[0] and "opacity[2][0]" in errors.messages[0]
    preset["opacity"][2][0] = 1.0
    path.write_text(json.dumps(preset))
    assert lib.LoadFile(str(path))
    assert lib.GetNumberOfPresets() == 1


def test_unknown_preset_leaves_property_untouched(library):
    errors = Errors(library)
    prop = vtkVolumeProperty()
    before = prop.GetMTime()
    assert not library.ApplyToProperty("no such preset", prop)
    assert prop.GetMTime() == before
    assert len(errors.messages) == 1 and "no such preset" in errors.messages[0]
