// Pixel level: a preset applied with a shifted window renders like the preset's functions rebuilt
// by hand over that window (no mapper window), the shift really changes the picture, and moving
// the window afterwards with SetWindowLevel costs no transfer-function upload and lands on the
// same picture. Run for every built-in composite preset and one MIP preset on the head phantom.
#include "MedVisTestHelpers.h"

#include "vtkMedVisPresetLibrary.h"
#include "vtkMedVisRaycastMapper.h"

#include <cstdio>

namespace
{
// A copy of the property's functions with their nodes moved from [r0, r1] to [lo, hi].
void Rebuild(
  vtkVolumeProperty* from, vtkVolumeProperty* to, double r0, double r1, double lo, double hi)
{
  auto move = [&](double x) { return lo + (x - r0) / (r1 - r0) * (hi - lo); };
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpace(from->GetRGBTransferFunction(0)->GetColorSpace());
  double node[6];
  for (int k = 0; k < from->GetRGBTransferFunction(0)->GetSize(); ++k)
  {
    from->GetRGBTransferFunction(0)->GetNodeValue(k, node);
    color->AddRGBPoint(move(node[0]), node[1], node[2], node[3], node[4], node[5]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (int k = 0; k < from->GetScalarOpacity(0)->GetSize(); ++k)
  {
    from->GetScalarOpacity(0)->GetNodeValue(k, node);
    opacity->AddPoint(move(node[0]), node[1], node[2], node[3]);
  }
  to->SetColor(color);
  to->SetScalarOpacity(opacity);
  to->SetInterpolationType(from->GetInterpolationType());
  to->SetScalarOpacityUnitDistance(from->GetScalarOpacityUnitDistance());
}
}

int TestMedVisPresetWindowing(int, char*[])
{
  vtkNew<vtkMedVisPresetLibrary> library;
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(library);
  CHECK(library->LoadBuiltInPresets());

  vtkNew<vtkMedVisHeadPhantomSource> phantom;
  phantom->SetDimensions(64, 64, 64);
  phantom->Update();

  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 128, 128);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  int tested = 0;
  for (int i = 0; i < library->GetNumberOfPresets(); ++i)
  {
    const std::string name = library->GetPresetName(i);
    const std::string modality = library->GetPresetModality(i);
    const int blend = library->GetPresetBlendMode(name.c_str());
    // The phantom is in HU: the CT presets (composite and MIP; MinIP needs a slab).
    if (modality != "CT" || blend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
    {
      continue;
    }
    ++tested;
    double w, l;
    library->GetPresetWindowLevel(name.c_str(), w, l);
    // Level moved by a fifth of the width, width narrowed: soft tissue and bone both move.
    const double w2 = 0.8 * w, l2 = l - 0.2 * w;

    vtkNew<vtkMedVisRaycastMapper> mapper;
    mapper->SetInputConnection(phantom->GetOutputPort());
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    observer->Watch(mapper);
    renderer->RemoveAllViewProps();
    renderer->AddVolume(volume);
    medvistest::FrameHead(renderer);

    CHECK(library->Apply(name.c_str(), property, mapper, w2, l2));
    window->Render();
    CHECK(mapper->GetLastRenderDrew());
    vtkSmartPointer<vtkImageData> shifted = medvistest::Capture(window);

    // The same preset at its default window: the shift must show.
    CHECK(library->Apply(name.c_str(), property, mapper));
    window->Render();
    vtkSmartPointer<vtkImageData> atDefault = medvistest::Capture(window);
    const double moved = medvistest::MaxDifference(shifted, atDefault);

    // Moving the window after Apply: no table upload, the shifted picture again.
    const vtkIdType tables = mapper->GetTransferFunctionUploadCount();
    mapper->SetWindowLevel(w2, l2);
    window->Render();
    const double viaMapper = medvistest::MaxDifference(shifted, medvistest::Capture(window));
    CHECK(mapper->GetTransferFunctionUploadCount() == tables);

    // Hand-built: the default-window functions moved onto the shifted window, no mapper window.
    vtkNew<vtkMedVisRaycastMapper> handMapper;
    handMapper->SetInputConnection(phantom->GetOutputPort());
    handMapper->SetBlendMode(blend);
    vtkNew<vtkVolumeProperty> handProperty;
    Rebuild(property, handProperty, l - w / 2, l + w / 2, l2 - w2 / 2, l2 + w2 / 2);
    volume->SetMapper(handMapper);
    volume->SetProperty(handProperty);
    window->Render();
    CHECK(handMapper->GetLastRenderDrew() && !handMapper->GetWindowIsSet());
    const double byHand = medvistest::MaxDifference(shifted, medvistest::Capture(window));

    std::printf("%-16s shifted vs hand-built %.4f, vs SetWindowLevel %.4f, vs default window "
                "%.3f\n",
      name.c_str(), byHand, viaMapper, moved);
    // 4096-entry tables over different ranges sample the same t grid; allow one 8-bit step.
    MEDVIS_CHECK_MSG(byHand <= 1.0 / 255 + 1e-9, name << ": " << byHand);
    MEDVIS_CHECK_MSG(viaMapper == 0.0, name << ": " << viaMapper);
    MEDVIS_CHECK_MSG(moved > 0.1, name << ": the window shift changed the picture by " << moved);
    volume->SetMapper(mapper);
  }
  CHECK(tested >= 10);
  CHECK(observer->Errors == 0 && observer->Warnings == 0);
  std::printf("%d presets rendered, %d checks, %d failed\n", tested, medvistest::Checks(),
    medvistest::Failures());
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
