// vtkMedVisPresetLibrary without rendering: every built-in preset loads and applies, the
// functions span exactly the default window, points beyond [0, 1] are cut at the window edges,
// a shifted window equals functions rebuilt by hand over it (function level), overrides, the
// search order, and every error case (a clear error naming the file and the field, nothing
// loaded from a bad file, the property and mapper untouched).
#include "MedVisTestHelpers.h"

#include "vtkMedVisPresetLibrary.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkVolumeMapper.h"
#include "vtksys/SystemTools.hxx"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace
{
std::string TempDir;

std::string WriteFile(const std::string& name, const std::string& text)
{
  const std::string path = TempDir + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return path;
}

// A valid single preset file named `name` (W 100, L 50: the window is [0, 100]); the error cases
// are made from it with Replace().
std::string Preset(const std::string& name = "Test")
{
  return "{\n  \"formatVersion\": 1,\n  \"name\": \"" + name +
    "\",\n  \"description\": \"test\",\n  \"modality\": \"CT\",\n"
    "  \"window\": {\"width\": 100, \"level\": 50},\n  \"blendMode\": \"composite\",\n"
    "  \"scalarOpacityUnitDistance\": 2.5,\n"
    "  \"color\": [[0, 0, 0, 0], [0.5, 1, 0, 0], [1, 1, 1, 1]],\n"
    "  \"opacity\": [[0, 0], [0.5, 1], [1, 0.5]]\n}\n";
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const size_t at = text.find(from);
  if (at == std::string::npos)
  {
    std::cerr << "test bug: '" << from << "' not in the template\n";
    ++medvistest::Failures();
    return text;
  }
  return text.replace(at, from.size(), to);
}

// Loading `text` must fail with exactly one error naming the file and containing `field`, and
// must add nothing to the library.
void ExpectLoadError(const std::string& label, const std::string& text, const std::string& field)
{
  vtkNew<vtkMedVisPresetLibrary> library;
  vtkNew<medvistest::ErrorObserver> errors;
  errors->Watch(library);
  const std::string path = WriteFile("bad-" + label + ".json", text);
  const bool ok = library->LoadFile(path.c_str());
  MEDVIS_CHECK_MSG(!ok, label << ": a bad file was accepted");
  MEDVIS_CHECK_MSG(errors->Errors == 1, label << ": " << errors->Errors << " errors");
  MEDVIS_CHECK_MSG(errors->LastError.find(path) != std::string::npos,
    label << ": the message does not name the file: " << errors->LastError);
  MEDVIS_CHECK_MSG(errors->LastError.find(field) != std::string::npos,
    label << ": the message does not name '" << field << "': " << errors->LastError);
  MEDVIS_CHECK_MSG(library->GetNumberOfPresets() == 0, label << ": presets were kept");
  const size_t start = errors->LastError.find("): ");
  std::printf("rejected %-22s %s", label.c_str(),
    start == std::string::npos ? "\n" : errors->LastError.substr(start + 3).c_str());
}

bool Near(double a, double b, double tol = 1e-9)
{
  return std::abs(a - b) <= tol;
}

// The colour the mapper shows for data value v: the functions' own range stretched over the
// mapper's window [lo, hi] (vtkMedVisRaycastMapper's classification rule, clamped at the ends).
void Classify(vtkVolumeProperty* property, const double window[2], double v, double rgba[4])
{
  vtkColorTransferFunction* color = property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  double cr[2], orng[2];
  color->GetRange(cr);
  opacity->GetRange(orng);
  const double r0 = std::min(cr[0], orng[0]), r1 = std::max(cr[1], orng[1]);
  double t = (v - window[0]) / (window[1] - window[0]);
  t = std::min(1.0, std::max(0.0, t));
  const double x = r0 + t * (r1 - r0);
  color->GetColor(x, rgba);
  rgba[3] = opacity->GetValue(x);
}

const char* const Required[] = { "Bone", "Cardiac", "GE", "Grayscale", "Muscle and Bone", "NIH",
  "Red Vessels", "Stern", "CT-Bone", "CT-Soft-Tissue", "CT-Lung", "CT-Cardiac", "CT-MIP",
  "MR-Default", "MR-Angio" };
}

int TestMedVisPresetLibrary(int argc, char* argv[])
{
  TempDir = "presets-test";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      TempDir = std::string(argv[i + 1]) + "/presets-test";
    }
  }
  vtksys::SystemTools::RemoveADirectory(TempDir);
  vtksys::SystemTools::MakeDirectory(TempDir);

  // ---- Every built-in preset loads and applies ----------------------------------------------
  vtkNew<vtkMedVisPresetLibrary> library;
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(library);
  CHECK(library->LoadBuiltInPresets());
  CHECK(observer->Errors == 0);
  std::printf("%d built-in presets from %s\n", library->GetNumberOfPresets(),
    library->GetBuiltInPresetDirectory());
  for (const char* name : Required)
  {
    MEDVIS_CHECK_MSG(library->FindPreset(name) >= 0, "missing preset " << name);
  }
  for (int i = 0; i < library->GetNumberOfPresets(); ++i)
  {
    const std::string name = library->GetPresetName(i);
    double w = 0, l = 0;
    CHECK(library->GetPresetWindowLevel(name.c_str(), w, l) && w > 0);
    const std::string modality = library->GetPresetModality(i);
    CHECK(modality == "CT" || modality == "MR" || modality == "any");
    CHECK(std::string(library->GetPresetDescription(i)).size() > 5);
    const int blend = library->GetPresetBlendMode(name.c_str());
    CHECK(vtkMedVisPresetLibrary::BlendModeToString(blend) != nullptr);
    CHECK(library->FindPreset(name.c_str()) == i);

    vtkNew<vtkVolumeProperty> property;
    MEDVIS_CHECK_MSG(library->ApplyToProperty(name.c_str(), property), name);
    double cr[2], orng[2];
    property->GetRGBTransferFunction(0)->GetRange(cr);
    property->GetScalarOpacity(0)->GetRange(orng);
    // The functions span exactly the default window: what SetWindowLevel stretches later.
    MEDVIS_CHECK_MSG(Near(cr[0], l - w / 2, 1e-9 * w) && Near(cr[1], l + w / 2, 1e-9 * w) &&
        Near(orng[0], cr[0], 1e-9 * w) && Near(orng[1], cr[1], 1e-9 * w),
      name << ": function range " << cr[0] << ".." << cr[1] << " / " << orng[0] << ".." << orng[1]
           << ", window " << l - w / 2 << ".." << l + w / 2);
    CHECK(property->GetScalarOpacityUnitDistance(0) > 0);

    vtkNew<vtkMedVisRaycastMapper> mapper;
    vtkNew<vtkVolumeProperty> applied;
    CHECK(library->Apply(name.c_str(), applied, mapper));
    double window[2];
    mapper->GetWindow(window);
    CHECK(mapper->GetWindowIsSet() && Near(window[0], l - w / 2, 1e-9 * w) &&
      Near(window[1], l + w / 2, 1e-9 * w));
    CHECK(mapper->GetBlendMode() == blend);

    // Function level: the preset applied with a shifted and widened window classifies every
    // value like functions rebuilt by hand over that window (nodes moved from the default one).
    const double w2 = 1.5 * w, l2 = l + 0.3 * w;
    CHECK(library->Apply(name.c_str(), applied, mapper, w2, l2));
    mapper->GetWindow(window);
    CHECK(Near(window[0], l2 - w2 / 2, 1e-9 * w) && Near(window[1], l2 + w2 / 2, 1e-9 * w));
    vtkNew<vtkVolumeProperty> byHand;
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    double node[6];
    auto move = [&](double x) { return (l2 - w2 / 2) + (x - (l - w / 2)) / w * w2; };
    for (int k = 0; k < property->GetRGBTransferFunction(0)->GetSize(); ++k)
    {
      property->GetRGBTransferFunction(0)->GetNodeValue(k, node);
      color->AddRGBPoint(move(node[0]), node[1], node[2], node[3], node[4], node[5]);
    }
    color->SetColorSpace(property->GetRGBTransferFunction(0)->GetColorSpace());
    for (int k = 0; k < property->GetScalarOpacity(0)->GetSize(); ++k)
    {
      property->GetScalarOpacity(0)->GetNodeValue(k, node);
      opacity->AddPoint(move(node[0]), node[1], node[2], node[3]);
    }
    byHand->SetColor(color);
    byHand->SetScalarOpacity(opacity);
    double handRange[2];
    color->GetRange(handRange);
    double worst = 0.0;
    for (int s = 0; s <= 400; ++s)
    {
      const double v = (l2 - w2) + s * (2.0 * w2) / 400; // beyond the window on both sides
      double a[4], b[4];
      Classify(applied, window, v, a);
      Classify(byHand, handRange, v, b);
      for (int c = 0; c < 4; ++c)
      {
        worst = std::max(worst, std::abs(a[c] - b[c]));
      }
    }
    MEDVIS_CHECK_MSG(worst < 1e-6,
      name << ": shifted window differs from the hand-built "
              "functions by "
           << worst);
    // ... and the window really moved the preset: the default-window picture differs.
    double at[4], atDefault[4];
    const double defaultWindow[2] = { l - w / 2, l + w / 2 };
    double maxMove = 0.0;
    for (int s = 0; s <= 100; ++s)
    {
      const double v = (l - w / 2) + s * w / 100;
      Classify(applied, window, v, at);
      Classify(applied, defaultWindow, v, atDefault);
      for (int c = 0; c < 4; ++c)
      {
        maxMove = std::max(maxMove, std::abs(at[c] - atDefault[c]));
      }
    }
    MEDVIS_CHECK_MSG(maxMove > 0.05, name << ": moving the window changed nothing");
  }
  CHECK(observer->Errors == 0);

  // ---- Lookups -------------------------------------------------------------------------------
  CHECK(library->FindPreset("ct-BONE") == library->FindPreset("CT-Bone"));
  CHECK(library->FindPreset("no such preset") == -1);
  CHECK(library->FindPreset(nullptr) == -1);
  double w = -1, l = -1;
  CHECK(!library->GetPresetWindowLevel("no such preset", w, l) && w == -1 && l == -1);
  CHECK(library->GetPresetBlendMode("no such preset") == -1);
  CHECK(library->GetPresetName(-1) == nullptr);
  CHECK(library->GetPresetName(library->GetNumberOfPresets()) == nullptr);
  CHECK(library->GetPresetBlendMode("CT-MIP") == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  CHECK(library->GetPresetBlendMode("CT-Bone") == vtkVolumeMapper::COMPOSITE_BLEND);
  CHECK(library->GetPresetWindowLevel("ct-bone", w, l) && w > 0);
  const char* ctComposite = library->GetDefaultPresetName("ct", vtkVolumeMapper::COMPOSITE_BLEND);
  CHECK(ctComposite &&
    library->GetPresetModality(library->FindPreset(ctComposite)) == std::string("CT"));
  const char* mrMip = library->GetDefaultPresetName("MR", vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  CHECK(mrMip && library->GetPresetBlendMode(mrMip) == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  CHECK(vtkMedVisPresetLibrary::BlendModeFromString("MinIP") ==
    vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
  CHECK(vtkMedVisPresetLibrary::BlendModeFromString("isosurface") == -1);

  // ---- Exact construction: edges, points beyond [0, 1], colour and opacity values ------------
  {
    vtkNew<vtkMedVisPresetLibrary> lib;
    const std::string file = WriteFile("exact.json",
      Replace(
        Replace(Preset("Exact"), "[[0, 0], [0.5, 1], [1, 0.5]]", "[[-0.5, 0], [0.5, 1], [1.5, 0]]"),
        "[[0, 0, 0, 0], [0.5, 1, 0, 0], [1, 1, 1, 1]]", "[[0.25, 0, 0, 1], [0.75, 1, 0, 0]]"));
    CHECK(lib->LoadFile(file.c_str()));
    vtkNew<vtkVolumeProperty> property;
    CHECK(lib->ApplyToProperty("exact", property));
    vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
    vtkColorTransferFunction* color = property->GetRGBTransferFunction(0);
    double r[2];
    opacity->GetRange(r);
    CHECK(r[0] == 0.0 && r[1] == 100.0); // W 100, L 50: [0, 100], although points reach beyond
    color->GetRange(r);
    CHECK(r[0] == 0.0 && r[1] == 100.0);
    // Opacity: the line from t=-0.5 (0) to 0.5 (1) is at 0.5 at t=0; 1 -> 0 over [0.5, 1.5]
    // gives 0.5 at t=1.
    CHECK(Near(opacity->GetValue(0.0), 0.5, 1e-12));
    CHECK(Near(opacity->GetValue(25.0), 0.75, 1e-12));
    CHECK(Near(opacity->GetValue(50.0), 1.0, 1e-12));
    CHECK(Near(opacity->GetValue(100.0), 0.5, 1e-12));
    // Colour: constant before the first point (t=0.25) and after the last (t=0.75).
    double rgb[3];
    color->GetColor(0.0, rgb);
    CHECK(Near(rgb[0], 0) && Near(rgb[1], 0) && Near(rgb[2], 1));
    color->GetColor(50.0, rgb);
    CHECK(Near(rgb[0], 0.5) && Near(rgb[2], 0.5));
    color->GetColor(100.0, rgb);
    CHECK(Near(rgb[0], 1) && Near(rgb[1], 0) && Near(rgb[2], 0));
    CHECK(property->GetScalarOpacityUnitDistance(0) == 2.5);
    CHECK(property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION);
    CHECK(opacity->GetClamping() && color->GetClamping());
  }

  // ---- Overrides, nearest interpolation, collections, replacing by name ----------------------
  {
    vtkNew<vtkMedVisPresetLibrary> lib;
    const std::string overrides = Replace(Preset("Over"), "\"blendMode\": \"composite\",",
      "\"blendMode\": \"mip\", \"interpolation\": \"nearest\", \"colorSpace\": \"lab\","
      " \"belowWindow\": {\"opacity\": 0}, \"aboveWindow\": {\"color\": [0, 1, 0],"
      " \"opacity\": 0.25},");
    const std::string collection = "{\"formatVersion\": 1, \"presets\": [" +
      Replace(Preset("Plain"), "\"formatVersion\": 1,", "") + "," +
      Replace(overrides, "\"formatVersion\": 1,", "") + "]}";
    CHECK(lib->LoadFile(WriteFile("collection.json", collection).c_str()));
    CHECK(lib->GetNumberOfPresets() == 2);
    vtkNew<vtkMedVisRaycastMapper> mapper;
    vtkNew<vtkVolumeProperty> property;
    CHECK(lib->Apply("Over", property, mapper));
    CHECK(mapper->GetBlendMode() == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
    CHECK(property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION);
    CHECK(property->GetRGBTransferFunction(0)->GetColorSpace() == VTK_CTF_LAB);
    CHECK(mapper->GetUseBelowWindowOpacity() && mapper->GetBelowWindowOpacity() == 0.0);
    CHECK(!mapper->GetUseBelowWindowColor());
    CHECK(mapper->GetUseAboveWindowOpacity() && mapper->GetAboveWindowOpacity() == 0.25);
    CHECK(mapper->GetUseAboveWindowColor() && mapper->GetAboveWindowColor()[1] == 1.0);
    // A preset without overrides clears them.
    CHECK(lib->Apply("plain", property, mapper));
    CHECK(!mapper->GetUseBelowWindowOpacity() && !mapper->GetUseAboveWindowOpacity() &&
      !mapper->GetUseAboveWindowColor());
    CHECK(mapper->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND);
    // A later file with the same name (any case) replaces the preset.
    CHECK(lib->LoadFile(
      WriteFile("replace.json", Replace(Preset("PLAIN"), "\"width\": 100", "\"width\": 300"))
        .c_str()));
    CHECK(lib->GetNumberOfPresets() == 2);
    CHECK(lib->GetPresetWindowLevel("Plain", w, l) && w == 300);
    lib->RemoveAllPresets();
    CHECK(lib->GetNumberOfPresets() == 0);
  }

  // ---- Search order: MEDVIS_PRESET_DIR wins when set -----------------------------------------
  {
    const std::string dir = TempDir + "/env";
    vtksys::SystemTools::MakeDirectory(dir);
    std::ofstream(dir + "/only.json") << Preset("Only From Env");
    setenv("MEDVIS_PRESET_DIR", dir.c_str(), 1);
    vtkNew<vtkMedVisPresetLibrary> lib;
    CHECK(lib->LoadBuiltInPresets());
    CHECK(lib->GetNumberOfPresets() == 1 && lib->FindPreset("only from env") == 0);
    unsetenv("MEDVIS_PRESET_DIR");
    vtkNew<vtkMedVisPresetLibrary> lib2;
    CHECK(lib2->LoadBuiltInPresets() && lib2->GetNumberOfPresets() > 10);
  }

  // ---- Bad files: each one error naming the file and the field, nothing loaded ---------------
  const std::string good = Preset();
  ExpectLoadError("malformed", Replace(good, "}\n", ""), "malformed JSON");
  ExpectLoadError("trailing-comma", Replace(good, "[1, 0.5]]", "[1, 0.5],]"), "malformed JSON");
  ExpectLoadError("duplicate-key",
    Replace(good, "\"modality\": \"CT\",", "\"modality\": \"CT\", \"modality\": \"MR\","),
    "malformed JSON");
  ExpectLoadError("empty-file", "", "malformed JSON");
  ExpectLoadError("not-object", "[1, 2]", "top level");
  ExpectLoadError("no-version", Replace(good, "\"formatVersion\": 1,", ""), "formatVersion");
  ExpectLoadError(
    "version-2", Replace(good, "\"formatVersion\": 1", "\"formatVersion\": 2"), "formatVersion");
  ExpectLoadError("missing-opacity",
    Replace(good, ",\n  \"opacity\": [[0, 0], [0.5, 1], [1, 0.5]]", ""),
    "field opacity: is missing");
  ExpectLoadError("missing-window",
    Replace(good, "  \"window\": {\"width\": 100, \"level\": 50},\n", ""),
    "field window: is missing");
  ExpectLoadError("missing-level", Replace(good, ", \"level\": 50", ""), "window.level");
  ExpectLoadError("missing-unit", Replace(good, "  \"scalarOpacityUnitDistance\": 2.5,\n", ""),
    "scalarOpacityUnitDistance");
  ExpectLoadError("unknown-key", Replace(good, "\"opacity\"", "\"opactiy\""), "opactiy");
  ExpectLoadError("name-type", Replace(good, "\"name\": \"Test\"", "\"name\": 5"), "name");
  ExpectLoadError("empty-name", Replace(good, "\"name\": \"Test\"", "\"name\": \"\""), "name");
  ExpectLoadError("modality", Replace(good, "\"CT\"", "\"PET\""), "modality");
  ExpectLoadError("blend", Replace(good, "\"composite\"", "\"isosurface\""), "blendMode");
  ExpectLoadError("interpolation",
    Replace(good, "\"blendMode\"", "\"interpolation\": \"cubic\", \"blendMode\""), "interpolation");
  ExpectLoadError("color-space",
    Replace(good, "\"blendMode\"", "\"colorSpace\": \"diverging\", \"blendMode\""), "colorSpace");
  ExpectLoadError("width-zero", Replace(good, "\"width\": 100", "\"width\": 0"), "window.width");
  ExpectLoadError(
    "width-negative", Replace(good, "\"width\": 100", "\"width\": -10"), "window.width");
  ExpectLoadError(
    "width-string", Replace(good, "\"width\": 100", "\"width\": \"100\""), "window.width");
  ExpectLoadError("unit-zero", Replace(good, "2.5", "0"), "scalarOpacityUnitDistance");
  ExpectLoadError("non-increasing", Replace(good, "[0.5, 1, 0, 0]", "[0, 1, 0, 0]"), "color[1][0]");
  ExpectLoadError("decreasing", Replace(good, "[0.5, 1]", "[-0.5, 1]"), "opacity[1][0]");
  ExpectLoadError("opacity-range", Replace(good, "[0.5, 1]", "[0.5, 1.5]"), "opacity[1][1]");
  ExpectLoadError(
    "color-range", Replace(good, "[0.5, 1, 0, 0]", "[0.5, 1, -0.1, 0]"), "color[1][2]");
  ExpectLoadError("point-size", Replace(good, "[0.5, 1, 0, 0]", "[0.5, 1, 0]"), "color[1]");
  ExpectLoadError("empty-points", Replace(good, "[[0, 0], [0.5, 1], [1, 0.5]]", "[]"), "opacity");
  ExpectLoadError("bool-number", Replace(good, "[0.5, 1]", "[0.5, true]"), "opacity[1][1]");
  ExpectLoadError("override-empty",
    Replace(good, "\"blendMode\"", "\"belowWindow\": {}, \"blendMode\""), "belowWindow");
  ExpectLoadError("override-range",
    Replace(good, "\"blendMode\"", "\"aboveWindow\": {\"opacity\": 2}, \"blendMode\""),
    "aboveWindow.opacity");
  ExpectLoadError("default-for",
    Replace(good, "\"blendMode\"", "\"defaultFor\": [\"mip\", \"slice\"], \"blendMode\""),
    "defaultFor[1]");
  // One bad preset in a collection rejects the whole file; so do two presets of one name.
  ExpectLoadError("collection-bad-second",
    "{\"formatVersion\": 1, \"presets\": [" + Replace(Preset("A"), "\"formatVersion\": 1,", "") +
      "," + Replace(Replace(Preset("B"), "\"formatVersion\": 1,", ""), "[0.5, 1]", "[0.5, 9]") +
      "]}",
    "presets[1].opacity[1][1]");
  ExpectLoadError("collection-duplicate",
    "{\"formatVersion\": 1, \"presets\": [" + Replace(Preset("A"), "\"formatVersion\": 1,", "") +
      "," + Replace(Preset("a"), "\"formatVersion\": 1,", "") + "]}",
    "appears twice");

  // Files and folders that cannot be read.
  {
    vtkNew<vtkMedVisPresetLibrary> lib;
    vtkNew<medvistest::ErrorObserver> errors;
    errors->Watch(lib);
    CHECK(!lib->LoadFile((TempDir + "/does-not-exist.json").c_str()) && errors->Errors == 1);
    CHECK(!lib->LoadFile(nullptr) && errors->Errors == 2);
    CHECK(!lib->LoadFile(TempDir.c_str()) && errors->Errors == 3); // a folder
    CHECK(!lib->LoadDirectory((TempDir + "/nope").c_str()) && errors->Errors == 4);
    const std::string empty = TempDir + "/empty";
    vtksys::SystemTools::MakeDirectory(empty);
    CHECK(!lib->LoadDirectory(empty.c_str()) && errors->Errors == 5);
    // A folder with one good and one bad file: the good one is loaded, the call reports false.
    const std::string mixed = TempDir + "/mixed";
    vtksys::SystemTools::MakeDirectory(mixed);
    std::ofstream(mixed + "/a-good.json") << Preset("Good");
    std::ofstream(mixed + "/b-bad.json") << "{ nope";
    CHECK(!lib->LoadDirectory(mixed.c_str()) && errors->Errors == 6);
    CHECK(lib->GetNumberOfPresets() == 1 && lib->FindPreset("good") == 0);
    CHECK(lib->GetPresetFileName(0) == mixed + "/a-good.json");

    // Apply errors leave the property and the mapper untouched.
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    color->AddRGBPoint(0, 1, 1, 1);
    opacity->AddPoint(0, 0.5);
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    property->SetScalarOpacityUnitDistance(7.0);
    vtkNew<vtkMedVisRaycastMapper> mapper;
    mapper->SetBlendModeToMinimumIntensity();
    const vtkMTimeType propertyTime = property->GetMTime(), mapperTime = mapper->GetMTime();
    errors->Reset();
    CHECK(!lib->ApplyToProperty("unknown", property) && errors->Errors == 1);
    CHECK(errors->LastError.find("unknown") != std::string::npos);
    CHECK(!lib->ApplyToProperty(nullptr, property) && errors->Errors == 2);
    CHECK(!lib->ApplyToProperty("good", nullptr) && errors->Errors == 3);
    CHECK(!lib->Apply("unknown", property, mapper) && errors->Errors == 4);
    CHECK(!lib->Apply("good", property, nullptr) && errors->Errors == 5);
    CHECK(!lib->Apply("good", property, mapper, -100, 0) && errors->Errors == 6);
    CHECK(!lib->Apply("good", property, mapper, 100, std::nan("")) && errors->Errors == 7);
    CHECK(!lib->Apply("good", property, mapper, INFINITY, 0) && errors->Errors == 8);
    CHECK(property->GetMTime() == propertyTime && mapper->GetMTime() == mapperTime);
    CHECK(property->GetRGBTransferFunction(0) == color.Get());
    CHECK(property->GetScalarOpacity(0) == opacity.Get());
    CHECK(property->GetScalarOpacityUnitDistance(0) == 7.0);
    CHECK(!mapper->GetWindowIsSet());
    CHECK(mapper->GetBlendMode() == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
  }

  std::printf("%d checks, %d failed\n", medvistest::Checks(), medvistest::Failures());
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
