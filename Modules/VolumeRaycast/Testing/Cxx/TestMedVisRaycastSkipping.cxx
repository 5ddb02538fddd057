// Skipping work must not change the picture (issue 5). Every blend mode, with windows that make
// most of the head transparent, float data with NaN, clip planes and jitter, is rendered with
// empty-space skipping on and off and with several brick sizes: the images must be identical.
// Also: window and transfer-function changes never rebuild the brick grid, jitter changes the
// picture only by noise, and the interactive level of detail coarsens the step while the window
// asks for interactive frames and restores it for a still render.
#include "MedVisTestHelpers.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPlane.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
int& failures = medvistest::Failures();

struct Scene
{
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
};

// Root-mean-square difference of two captures, in 8-bit steps.
double RmsDifference(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* sa = a->GetPointData()->GetScalars();
  vtkDataArray* sb = b->GetPointData()->GetScalars();
  double sum = 0.0;
  for (vtkIdType i = 0; i < sa->GetNumberOfValues(); ++i)
  {
    const double d = sa->GetVariantValue(i).ToDouble() - sb->GetVariantValue(i).ToDouble();
    sum += d * d;
  }
  return std::sqrt(sum / std::max<vtkIdType>(1, sa->GetNumberOfValues()));
}

// Renders with skipping off, then on with each brick size; all must give the very same image.
void CheckSkippingExact(const char* what, vtkRenderWindow* window, vtkMedVisRaycastMapper* mapper)
{
  mapper->EmptySpaceSkippingOff();
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  vtkSmartPointer<vtkImageData> full = medvistest::Capture(window);
  double worst = 0.0;
  for (int brick : { 8, 4, 16, 32 })
  {
    mapper->EmptySpaceSkippingOn();
    mapper->SetBrickSize(brick);
    window->Render();
    CHECK(mapper->GetLastRenderDrew());
    vtkSmartPointer<vtkImageData> skipped = medvistest::Capture(window);
    worst = std::max(worst, medvistest::MaxDifference(full, skipped));
  }
  mapper->SetBrickSize(8);
  std::printf("%-34s max difference skipping on/off: %.0f/255\n", what, worst * 255.0);
  MEDVIS_CHECK_MSG(worst == 0.0, what);
}
}

int TestMedVisRaycastSkipping(int, char*[])
{
  vtkNew<vtkMedVisHeadPhantomSource> phantom;
  phantom->SetDimensions(80, 88, 72); // not a multiple of any brick size
  phantom->Update();

  Scene scene;
  scene.Mapper->SetInputConnection(phantom->GetOutputPort());
  medvistest::MakeHeadProperty(scene.Property);
  scene.Volume->SetMapper(scene.Mapper);
  scene.Volume->SetProperty(scene.Property);
  scene.Renderer->AddVolume(scene.Volume);
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 150, 150);
  window->AddRenderer(scene.Renderer);
  medvistest::FrameHead(scene.Renderer);
  vtkMedVisRaycastMapper* mapper = scene.Mapper;
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.7); // not a divisor of the spacing: samples cross brick faces

  // ---- Composite: the CT look, a bone window (most bricks transparent), overrides ----------
  CheckSkippingExact("composite, CT property", window, mapper);
  CHECK(mapper->GetBrickGridBuildCount() >= 1);
  std::printf("brick grid build: %.2f ms for %d^3-voxel bricks\n",
    1e3 * mapper->GetLastBrickGridBuildTime(), mapper->GetBrickSize());
  mapper->SetWindow(300.0, 1500.0);
  CheckSkippingExact("composite, bone window", window, mapper);
  mapper->SetBelowWindowOpacity(0.002);
  CheckSkippingExact("composite, below-window opacity", window, mapper);
  mapper->ClearBelowWindowOpacity();
  mapper->SetAboveWindowOpacity(0.0);
  CheckSkippingExact("composite, above-window opacity 0", window, mapper);
  mapper->ClearAboveWindowOpacity();

  // A window or transfer-function change rebuilds no brick grid and uploads no volume.
  window->Render();
  const vtkIdType grids = mapper->GetBrickGridBuildCount();
  const vtkIdType uploads = mapper->GetVolumeUploadCount();
  for (int i = 0; i < 20; ++i)
  {
    mapper->SetWindow(-200.0 + 30.0 * i, 800.0 + 40.0 * i);
    window->Render();
  }
  scene.Property->GetScalarOpacity()->AddPoint(50.0, 0.3);
  window->Render();
  CHECK(mapper->GetBrickGridBuildCount() == grids);
  CHECK(mapper->GetVolumeUploadCount() == uploads);
  mapper->ResetWindow();

  // ---- Clip planes (cut-away: two segments per ray), jitter ----------------------------------
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.0, 0.0, 0.0);
  plane->SetNormal(0.3, -1.0, 0.2);
  mapper->AddClippingPlane(plane);
  mapper->SetClippingModeToCutAway();
  CheckSkippingExact("composite, cut-away plane", window, mapper);
  mapper->RemoveAllClippingPlanes();
  mapper->SetClippingModeToKeep();

  // ---- Projections ------------------------------------------------------------------------
  struct Mode
  {
    int Blend;
    const char* Name;
    double Window[2];
  };
  const Mode modes[] = {
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, "MIP, wide window", { -1000.0, 1100.0 } },
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, "MIP, soft-tissue window", { 0.0, 80.0 } },
    { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, "MinIP, wide window", { -1000.0, 1100.0 } },
    { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, "MinIP, brain window", { 0.0, 80.0 } },
    { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, "average", { -1000.0, 1100.0 } },
    { vtkVolumeMapper::ADDITIVE_BLEND, "additive", { -1000.0, 1100.0 } },
  };
  vtkNew<vtkVolumeProperty> grey;
  medvistest::MakeGreyProperty(grey, -1000.0, 1100.0, 0.05);
  scene.Volume->SetProperty(grey);
  for (const Mode& mode : modes)
  {
    mapper->SetBlendMode(mode.Blend);
    mapper->SetWindow(mode.Window[0], mode.Window[1]);
    if (mode.Blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)
    {
      mapper->SetAverageIPScalarRange(20.0, 2000.0); // skull and brain only, not air
    }
    CheckSkippingExact(mode.Name, window, mapper);
  }
  // Additive with an opacity that is zero over air and soft tissue: bricks are skipped.
  {
    vtkNew<vtkPiecewiseFunction> bone;
    bone->AddPoint(-1000.0, 0.0);
    bone->AddPoint(300.0, 0.0);
    bone->AddPoint(1100.0, 0.05);
    grey->SetScalarOpacity(bone);
    mapper->SetBlendMode(vtkVolumeMapper::ADDITIVE_BLEND);
    CheckSkippingExact("additive, bone-only opacity", window, mapper);
  }
  mapper->ResetWindow();

  // ---- Float data with NaN holes ----------------------------------------------------------
  {
    vtkNew<vtkImageData> floats;
    floats->DeepCopy(phantom->GetOutput());
    vtkNew<vtkFloatArray> values;
    vtkDataArray* source = phantom->GetOutput()->GetPointData()->GetScalars();
    values->SetNumberOfValues(source->GetNumberOfTuples());
    for (vtkIdType i = 0; i < source->GetNumberOfTuples(); ++i)
    {
      // A NaN slab through the middle and NaN specks: transparent, ignored by projections.
      const vtkIdType z = i / (80 * 88);
      const bool hole = (z >= 30 && z < 38) || (i % 997) == 0;
      values->SetValue(i, hole ? std::nanf("") : static_cast<float>(source->GetComponent(i, 0)));
    }
    floats->GetPointData()->SetScalars(values);
    scene.Mapper->SetInputData(floats);
    scene.Volume->SetProperty(scene.Property);
    mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    CheckSkippingExact("composite, float with NaN", window, mapper);
    scene.Volume->SetProperty(grey);
    medvistest::MakeGreyProperty(grey, -1000.0, 1100.0, 0.05);
    mapper->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
    CheckSkippingExact("MIP, float with NaN", window, mapper);
    mapper->SetBlendMode(vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
    CheckSkippingExact("MinIP, float with NaN", window, mapper);
    scene.Mapper->SetInputConnection(phantom->GetOutputPort());
  }

  // ---- Jitter: noise instead of banding, about as far from a fine step; no flicker --------
  scene.Volume->SetProperty(scene.Property);
  mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  mapper->SetSampleDistance(0.25);
  window->Render();
  vtkSmartPointer<vtkImageData> fine = medvistest::Capture(window);
  mapper->SetSampleDistance(2.0);
  window->Render();
  vtkSmartPointer<vtkImageData> plain = medvistest::Capture(window);
  mapper->UseJitteringOn();
  window->Render();
  vtkSmartPointer<vtkImageData> jittered = medvistest::Capture(window);
  window->Render();
  vtkSmartPointer<vtkImageData> jitteredAgain = medvistest::Capture(window);
  const double plainRms = RmsDifference(fine, plain);
  const double jitterRms = RmsDifference(fine, jittered);
  std::printf("step 2 voxels vs 0.25: RMS %.2f/255 plain, %.2f/255 jittered\n", plainRms,
    jitterRms);
  CHECK(RmsDifference(plain, jittered) > 0.0);             // it does something...
  CHECK(jitterRms < 1.5 * plainRms + 1.0);                  // ...that costs little accuracy
  CHECK(medvistest::MaxDifference(jittered, jitteredAgain) == 0.0); // and does not flicker
  mapper->SetBrickSize(4);
  CheckSkippingExact("composite, jittered", window, mapper);
  mapper->UseJitteringOff();

  // ---- Interactive level of detail --------------------------------------------------------
  mapper->AutoAdjustSampleDistancesOn();
  window->SetDesiredUpdateRate(0.0001); // still
  window->Render();
  const double still = mapper->GetActualSampleDistance();
  CHECK(mapper->GetLastSampleDistanceFactor() == 1.0);
  window->SetDesiredUpdateRate(1e5); // 10 us per frame: no renderer can, the step must grow
  for (int i = 0; i < 8; ++i)
  {
    window->Render();
  }
  std::printf("LOD: GPU draw time %.3f ms, interactive factor %.2f (still step %.3f)\n",
    1e3 * mapper->GetLastDrawTime(), mapper->GetLastSampleDistanceFactor(), still);
  CHECK(mapper->GetLastDrawTime() > 0.0);
  CHECK(mapper->GetLastSampleDistanceFactor() > 1.0);
  CHECK(mapper->GetLastSampleDistanceFactor() <= mapper->GetMaximumInteractiveSampleDistanceFactor());
  CHECK(mapper->GetActualSampleDistance() > still);
  window->SetDesiredUpdateRate(0.0001);
  window->Render();
  CHECK(mapper->GetActualSampleDistance() == still);
  CHECK(mapper->GetLastSampleDistanceFactor() == 1.0);
  mapper->SetMaximumInteractiveSampleDistanceFactor(1.0); // disabled
  window->SetDesiredUpdateRate(1e5);
  window->Render();
  window->Render();
  CHECK(mapper->GetActualSampleDistance() == still);

  std::printf("%d checks, %d failure(s)\n", medvistest::Checks(), failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
