// The headline feature: a window change costs no texture upload and no shader build, and gives
// the same picture as transfer functions rebuilt over the window by hand. Also the overrides
// below/above the window, and the rejection of bad windows.
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"

#include <cstdio>

namespace
{
int& failures = medvistest::Failures();

// A copy of `src` whose nodes over [r0, r1] are moved to [lo, hi]: the window "by hand".
void RemapColor(vtkColorTransferFunction* src, vtkColorTransferFunction* dst, double r0, double r1,
  double lo, double hi)
{
  dst->RemoveAllPoints();
  double node[6];
  for (int i = 0; i < src->GetSize(); ++i)
  {
    src->GetNodeValue(i, node);
    dst->AddRGBPoint(
      lo + (node[0] - r0) / (r1 - r0) * (hi - lo), node[1], node[2], node[3], node[4], node[5]);
  }
}

void RemapOpacity(
  vtkPiecewiseFunction* src, vtkPiecewiseFunction* dst, double r0, double r1, double lo, double hi)
{
  dst->RemoveAllPoints();
  double node[4];
  for (int i = 0; i < src->GetSize(); ++i)
  {
    src->GetNodeValue(i, node);
    dst->AddPoint(lo + (node[0] - r0) / (r1 - r0) * (hi - lo), node[1], node[2], node[3]);
  }
}
}

int TestMedVisRaycastWindowing(int, char*[])
{
  vtkNew<vtkMedVisHeadPhantomSource> phantom;
  phantom->SetDimensions(96, 96, 96);
  phantom->Update();

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputConnection(phantom->GetOutputPort());
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 160, 160);
  window->AddRenderer(renderer);
  medvistest::FrameHead(renderer);
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(mapper);

  // ---- The effective window, known before any render: the functions' shared range ----------
  double effective[2] = { 0.0, 0.0 };
  CHECK(mapper->GetEffectiveWindow(property, effective));
  CHECK(effective[0] == -1000.0 && effective[1] == 1000.0);
  double untouched[2] = { 7.0, 8.0 };
  CHECK(!mapper->GetEffectiveWindow(nullptr, untouched));
  CHECK(untouched[0] == 7.0 && untouched[1] == 8.0);

  // ---- Default window = the functions' range = no window at all --------------------------
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  vtkSmartPointer<vtkImageData> noWindow = medvistest::Capture(window);
  double range[2];
  mapper->GetWindow(range);
  CHECK(!mapper->GetWindowIsSet());
  CHECK(range[0] == -1000.0 && range[1] == 1000.0);
  mapper->SetWindow(range[0], range[1]);
  mapper->SetWindowLevel(400.0, 40.0);
  CHECK(mapper->GetEffectiveWindow(property, effective));
  CHECK(effective[0] == -160.0 && effective[1] == 240.0);
  mapper->SetWindow(range[0], range[1]);
  window->Render();
  const double sameDiff = medvistest::MaxDifference(noWindow, medvistest::Capture(window));
  std::printf("window = functions' range vs no window: max difference %.5f\n", sameDiff);
  CHECK(sameDiff == 0.0);

  // ---- 100 window changes: no upload, no shader build ----------------------------------------
  const vtkIdType uploads = mapper->GetVolumeUploadCount();
  const vtkIdType tables = mapper->GetTransferFunctionUploadCount();
  const vtkIdType builds = mapper->GetShaderBuildCount();
  CHECK(uploads == 1 && tables == 1 && builds == 1);
  for (int i = 0; i < 100; ++i)
  {
    const double level = -400.0 + 13.0 * i;
    const double width = 50.0 + 37.0 * i;
    if (i % 2)
    {
      mapper->SetWindowLevel(width, level);
    }
    else
    {
      mapper->SetWindow(level - 0.5 * width, level + 0.5 * width);
    }
    window->Render();
    CHECK(mapper->GetLastRenderDrew());
  }
  std::printf("after 100 window changes: uploads %lld (was %lld), tables %lld (was %lld), "
              "shader builds %lld (was %lld)\n",
    static_cast<long long>(mapper->GetVolumeUploadCount()), static_cast<long long>(uploads),
    static_cast<long long>(mapper->GetTransferFunctionUploadCount()),
    static_cast<long long>(tables), static_cast<long long>(mapper->GetShaderBuildCount()),
    static_cast<long long>(builds));
  CHECK(mapper->GetVolumeUploadCount() == uploads);
  CHECK(mapper->GetTransferFunctionUploadCount() == tables);
  CHECK(mapper->GetShaderBuildCount() == builds);

  // ---- The windowed picture equals functions rebuilt over the window by hand ------------------
  const double lo = -280.0, hi = 120.0;
  mapper->SetWindow(lo, hi);
  window->Render();
  vtkSmartPointer<vtkImageData> windowed = medvistest::Capture(window);
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  RemapColor(property->GetRGBTransferFunction(), color, -1000.0, 1000.0, lo, hi);
  RemapOpacity(property->GetScalarOpacity(), opacity, -1000.0, 1000.0, lo, hi);
  vtkNew<vtkVolumeProperty> byHand;
  byHand->DeepCopy(property);
  byHand->SetColor(color);
  byHand->SetScalarOpacity(opacity);
  volume->SetProperty(byHand);
  mapper->ResetWindow();
  window->Render();
  vtkSmartPointer<vtkImageData> rebuilt = medvistest::Capture(window);
  const double handDiff = medvistest::MaxDifference(windowed, rebuilt);
  std::printf("SetWindow(%g, %g) vs functions rebuilt over it: max difference %.5f (%.2f/255)\n",
    lo, hi, handDiff, handDiff * 255.0);
  CHECK(handDiff <= 1.0 / 255.0 + 1e-9);
  CHECK(mapper->GetTransferFunctionUploadCount() == tables + 1); // the by-hand functions
  volume->SetProperty(property);

  // ---- Overrides: one shader variant more, then windows are free again -------------------------
  mapper->SetBelowWindowOpacity(0.0);
  mapper->SetAboveWindowColor(1.0, 0.0, 0.0);
  mapper->SetAboveWindowOpacity(0.05);
  window->Render();
  const vtkIdType buildsWithOverrides = mapper->GetShaderBuildCount();
  CHECK(buildsWithOverrides == builds + 1);
  const vtkIdType tablesNow = mapper->GetTransferFunctionUploadCount();
  for (int i = 0; i < 100; ++i)
  {
    mapper->SetWindowLevel(100.0 + 10.0 * i, 40.0 + 5.0 * i);
    window->Render();
  }
  CHECK(mapper->GetShaderBuildCount() == buildsWithOverrides);
  CHECK(mapper->GetVolumeUploadCount() == uploads);
  CHECK(mapper->GetTransferFunctionUploadCount() == tablesNow);
  mapper->ClearBelowWindowOpacity();
  mapper->ClearAboveWindowColor();
  mapper->ClearAboveWindowOpacity();
  window->Render();
  CHECK(mapper->GetShaderBuildCount() == buildsWithOverrides); // back to the cached variant

  // ---- What does cost an upload: new scalars, or changed functions (and nothing else) ----------
  {
    const vtkIdType u0 = mapper->GetVolumeUploadCount();
    const vtkIdType t0 = mapper->GetTransferFunctionUploadCount();
    phantom->SetCenter(1.0, 0.0, 0.0); // re-executes: new scalars
    window->Render();
    CHECK(mapper->GetVolumeUploadCount() == u0 + 1);
    CHECK(mapper->GetTransferFunctionUploadCount() == t0);
    property->GetScalarOpacity()->AddPoint(500.0, 0.05);
    window->Render();
    CHECK(mapper->GetVolumeUploadCount() == u0 + 1);
    CHECK(mapper->GetTransferFunctionUploadCount() == t0 + 1);
    property->SetInterpolationTypeToNearest();   // sampler state only
    property->SetScalarOpacityUnitDistance(3.0); // a uniform
    mapper->SetSampleDistance(0.7);
    window->Render();
    property->SetInterpolationTypeToLinear();
    window->Render();
    CHECK(mapper->GetVolumeUploadCount() == u0 + 1);
    CHECK(mapper->GetTransferFunctionUploadCount() == t0 + 1);
    CHECK(mapper->GetShaderBuildCount() == buildsWithOverrides);
  }

  // ---- Bad windows are rejected, the previous one kept -----------------------------------------
  mapper->SetWindow(-100.0, 300.0);
  observer->Reset();
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  mapper->SetWindow(5.0, 5.0);
  mapper->SetWindow(6.0, 2.0);
  mapper->SetWindow(nan, 1.0);
  mapper->SetWindow(0.0, inf);
  mapper->SetWindowLevel(0.0, 10.0);
  mapper->SetWindowLevel(-5.0, 0.0);
  mapper->SetWindowLevel(nan, 0.0);
  CHECK(observer->Errors == 7);
  double kept[2];
  mapper->GetWindow(kept);
  CHECK(kept[0] == -100.0 && kept[1] == 300.0);
  observer->Reset();
  mapper->SetBelowWindowOpacity(1.5);
  mapper->SetAboveWindowOpacity(nan);
  mapper->SetAboveWindowColor(0.0, 2.0, 0.0);
  CHECK(observer->Errors == 3);
  CHECK(!mapper->GetUseBelowWindowOpacity() && !mapper->GetUseAboveWindowOpacity() &&
    !mapper->GetUseAboveWindowColor());
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  mapper->ResetWindow();
  CHECK(!mapper->GetWindowIsSet());

  // ---- Overrides numerically: a ramp, MIP above the window and MinIP below it ---------------
  {
    vtkNew<vtkImageData> ramp;
    ramp->SetDimensions(32, 8, 8);
    ramp->AllocateScalars(VTK_FLOAT, 1);
    float* v = static_cast<float*>(ramp->GetScalarPointer());
    for (int k = 0; k < 8; ++k)
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 32; ++i)
          *v++ = static_cast<float>(i);
    mapper->SetInputData(ramp);
    medvistest::MakeGreyProperty(property, 0.0, 1.0, 1.0);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(15.5, 3.5, 3.5);
    camera->SetPosition(215.5, 3.5, 3.5);
    camera->SetViewUp(0, 1, 0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(40);
    camera->SetClippingRange(100, 300);
    mapper->SetWindow(0.0, 10.0);
    mapper->SetAboveWindowColor(1.0, 0.0, 0.0);
    mapper->SetAboveWindowOpacity(0.25);
    mapper->SetBlendModeToMaximumIntensity();
    window->Render();
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
    const double r = medvistest::Pixel(shot, 80, 80, 0), g = medvistest::Pixel(shot, 80, 80, 1);
    std::printf("MIP above the window with override: rgb (%.4f, %.4f) expected (0.25, 0)\n", r, g);
    CHECK(std::abs(r - 0.25) <= 1.5 / 255 && g <= 1.0 / 255);
    mapper->SetWindow(5.0, 20.0);
    mapper->SetBelowWindowColor(0.0, 1.0, 0.0);
    mapper->SetBelowWindowOpacity(0.5);
    mapper->SetBlendModeToMinimumIntensity();
    window->Render();
    shot = medvistest::Capture(window);
    const double r2 = medvistest::Pixel(shot, 80, 80, 0), g2 = medvistest::Pixel(shot, 80, 80, 1);
    std::printf(
      "MinIP below the window with override: rgb (%.4f, %.4f) expected (0, 0.5)\n", r2, g2);
    CHECK(r2 <= 1.0 / 255 && std::abs(g2 - 0.5) <= 1.5 / 255);
    // Without overrides: the functions' end entries (grey 1 above, black 0 below).
    mapper->ClearBelowWindowColor();
    mapper->ClearBelowWindowOpacity();
    mapper->ClearAboveWindowColor();
    mapper->ClearAboveWindowOpacity();
    mapper->SetWindow(0.0, 10.0);
    mapper->SetBlendModeToMaximumIntensity();
    window->Render();
    CHECK(std::abs(medvistest::Pixel(medvistest::Capture(window), 80, 80, 1) - 1.0) <= 1.0 / 255);
  }

  CHECK(glGetError() == GL_NO_ERROR);
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
