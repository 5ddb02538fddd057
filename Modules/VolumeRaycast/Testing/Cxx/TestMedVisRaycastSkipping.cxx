// Skipping work must not change the picture (issue 5). Every blend mode, with windows that make
// most of the head transparent, float data with NaN, clip planes and jitter, is rendered with
// empty-space skipping on and off and with several brick sizes: the images must be identical.
// Also: window and transfer-function changes never rebuild the brick grid, jitter changes the
// picture only by noise, and the interactive level of detail coarsens the step while the window
// asks for interactive frames and restores it for a still render.
#include "MedVisTestHelpers.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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
// With `factor` > 0 every frame must also have used that interactive sample-distance factor
// (the level of detail must not change between the frames compared).
// `coarse`: brick sizes 8 and 32 only; at steps of several voxels the pyramid picks 16- or
// 32-voxel bricks from any brick size (about 8 samples per brick), so 4 and 16 add nothing.
void CheckSkippingExact(const char* what, vtkRenderWindow* window, vtkMedVisRaycastMapper* mapper,
  double factor = 0.0, bool coarse = false)
{
  mapper->EmptySpaceSkippingOff();
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  MEDVIS_CHECK_MSG(factor <= 0.0 || mapper->GetLastSampleDistanceFactor() == factor,
    what << ": factor " << mapper->GetLastSampleDistanceFactor() << " expected " << factor);
  const double step = mapper->GetActualSampleDistance();
  vtkSmartPointer<vtkImageData> full = medvistest::Capture(window);
  double worst = 0.0;
  long long differing = 0;
  std::string levels; // brick edge the pyramid picked for each brick size
  const std::vector<int> bricks =
    coarse ? std::vector<int>{ 8, 32 } : std::vector<int>{ 8, 4, 16, 32 };
  for (int brick : bricks)
  {
    mapper->EmptySpaceSkippingOn();
    mapper->SetBrickSize(brick);
    window->Render();
    CHECK(mapper->GetLastRenderDrew());
    MEDVIS_CHECK_MSG(mapper->GetActualSampleDistance() == step,
      what << ": step " << mapper->GetActualSampleDistance() << " with skipping, " << step
           << " without");
    levels += (levels.empty() ? "" : ",") + std::to_string(mapper->GetLastBrickSize());
    vtkSmartPointer<vtkImageData> skipped = medvistest::Capture(window);
    worst = std::max(worst, medvistest::MaxDifference(full, skipped));
    vtkDataArray* a = full->GetPointData()->GetScalars();
    vtkDataArray* b = skipped->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      differing += a->GetVariantValue(i).ToDouble() != b->GetVariantValue(i).ToDouble() ? 1 : 0;
    }
  }
  mapper->SetBrickSize(8);
  std::printf("%-44s step %.3f (bricks %s): max difference skipping on/off %.0f/255 (%lld "
              "channels)\n",
    what, step, levels.c_str(), worst * 255.0, differing);
  MEDVIS_CHECK_MSG(worst == 0.0, what);
}

// The smallest voxel spacing of the mapper's input (world units per voxel step).
double MinSpacing(vtkMedVisRaycastMapper* mapper)
{
  double spacing[3];
  vtkImageData::SafeDownCast(mapper->GetInputDataObject(0, 0))->GetSpacing(spacing);
  return std::min({ spacing[0], spacing[1], spacing[2] });
}

// Blocks aligned with the coarse bricks: a checkerboard of 32-voxel cells, the "on" cells filled
// with a textured, visible value inset by 2 voxels from every cell face, the rest (and the
// insets) zero and transparent. Every "off" cell is an empty brick at the 16- and 32-voxel
// levels the pyramid picks for steps of 1.5-4 voxels, and visible data starts 2 voxels past its
// face: the first sample after a leapt brick is visible on about half of the rays, so a loop
// that re-enters one sample late changes the picture (the head, at these steps, leaps only
// coarse bricks of air whose next sample is air again).
vtkSmartPointer<vtkImageData> MakeBlocks()
{
  const int dims[3] = { 100, 90, 75 }; // no multiple of 32
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* v = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x)
      {
        const int c[3] = { x, y, z };
        bool on = ((x / 32 + y / 32 + z / 32) % 2) == 0;
        for (int a = 0; a < 3; ++a)
        {
          on = on && c[a] % 32 >= 2 && c[a] % 32 <= 29;
        }
        const double texture =
          0.5 + 0.5 * std::sin(0.37 * x + 0.21 * y) * std::cos(0.29 * z + 0.11 * x);
        *v++ = on ? static_cast<unsigned char>(80.0 + 170.0 * texture) : 0;
      }
  return image;
}

void MakeBlocksProperty(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(80.0, 0.9, 0.3, 0.1);
  color->AddRGBPoint(165.0, 0.2, 0.8, 0.3);
  color->AddRGBPoint(250.0, 0.3, 0.4, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(40.0, 0.0);
  opacity->AddPoint(80.0, 0.25);
  opacity->AddPoint(250.0, 0.4);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(4.0);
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

  // ---- The brick proxy (composite): camera inside the head, rays along brick faces ----------
  {
    CHECK(mapper->GetLastProxyFaceCount() > 0);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    vtkNew<vtkCamera> saved;
    saved->DeepCopy(camera);
    // The near plane inside the box: rays may start inside the visible bricks, and with the far
    // plane inside too, some cross no face of them at all (they must still be marched).
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(2.0, -10.0, 5.0);
    camera->SetClippingRange(0.5, 400.0);
    CheckSkippingExact("composite, camera inside the head", window, mapper);
    camera->SetClippingRange(0.5, 6.0);
    CheckSkippingExact("composite, near and far planes inside", window, mapper);
    // Parallel rays straight down an axis: pixel centres on brick faces and on the box's faces.
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(0.0, 0.0, 500.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(48.0);
    scene.Renderer->ResetCameraClippingRange();
    CheckSkippingExact("composite, parallel rays along an axis", window, mapper);
    camera->DeepCopy(saved);
  }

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

  // ---- Coarse steps (1.5 to 4 voxels) on the head ------------------------------------------
  // At 0.7 mm (0.3 voxel) the first sample after a leapt brick lies within one voxel of its
  // face, where the brick's one-voxel margin still covers it: a loop that re-entered one sample
  // late would drop only transparent samples. Steps of several voxels are checked here on the
  // head, every mode; at these steps the pyramid leaps 16-32 voxel bricks of air whose next
  // sample is mostly air again, so the blocks below are what makes a late re-entry visible.
  {
    const double voxel = MinSpacing(mapper);
    vtkNew<vtkVolumeProperty> greyCoarse;
    medvistest::MakeGreyProperty(greyCoarse, -1000.0, 1100.0, 0.05);
    for (double stepVoxels : { 1.5, 4.0 })
    {
      mapper->SetSampleDistance(stepVoxels * voxel);
      const std::string at = " at " + std::to_string(stepVoxels).substr(0, 3) + " voxels";
      scene.Volume->SetProperty(scene.Property);
      mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
      CheckSkippingExact(("composite, CT property" + at).c_str(), window, mapper, 0.0, true);
      mapper->SetWindow(300.0, 1500.0);
      CheckSkippingExact(("composite, bone window" + at).c_str(), window, mapper, 0.0, true);
      mapper->ResetWindow();
    }
    scene.Volume->SetProperty(greyCoarse);
    const Mode coarseModes[] = {
      { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, "MIP, soft-tissue window", { 0.0, 80.0 } },
      { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, "MinIP, brain window", { 0.0, 80.0 } },
      { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, "average", { -1000.0, 1100.0 } },
      { vtkVolumeMapper::ADDITIVE_BLEND, "additive", { -1000.0, 1100.0 } },
    };
    mapper->SetSampleDistance(2.5 * voxel);
    for (const Mode& mode : coarseModes)
    {
      mapper->SetBlendMode(mode.Blend);
      mapper->SetWindow(mode.Window[0], mode.Window[1]);
      mapper->SetAverageIPScalarRange(20.0, 2000.0);
      CheckSkippingExact(
        (std::string(mode.Name) + " at 2.5 voxels").c_str(), window, mapper, 0.0, true);
    }
    mapper->ResetWindow();
    mapper->SetAverageIPScalarRange(VTK_DOUBLE_MIN, VTK_DOUBLE_MAX);
    // A cut-away plane (two segments per ray) at a coarse step.
    scene.Volume->SetProperty(scene.Property);
    mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    mapper->SetSampleDistance(3.0 * voxel);
    vtkNew<vtkPlane> cut;
    cut->SetOrigin(0.0, 0.0, 0.0);
    cut->SetNormal(0.3, -1.0, 0.2);
    mapper->AddClippingPlane(cut);
    mapper->SetClippingModeToCutAway();
    CheckSkippingExact("composite, cut-away plane at 3 voxels", window, mapper, 0.0, true);
    mapper->RemoveAllClippingPlanes();
    mapper->SetClippingModeToKeep();
  }

  // ---- Blocks at coarse steps: the first sample after every leapt brick matters -------------
  {
    Scene blocks;
    vtkSmartPointer<vtkImageData> cells = MakeBlocks();
    blocks.Mapper->SetInputData(cells);
    MakeBlocksProperty(blocks.Property);
    blocks.Volume->SetMapper(blocks.Mapper);
    blocks.Volume->SetProperty(blocks.Property);
    blocks.Renderer->AddVolume(blocks.Volume);
    window->RemoveRenderer(scene.Renderer);
    window->AddRenderer(blocks.Renderer);
    vtkCamera* camera = blocks.Renderer->GetActiveCamera();
    camera->SetFocalPoint(50.0, 45.0, 37.0);
    camera->SetPosition(50.0 - 300.0, 45.0 - 160.0, 37.0 + 120.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    blocks.Renderer->ResetCamera();
    vtkMedVisRaycastMapper* m = blocks.Mapper;
    m->AutoAdjustSampleDistancesOff();
    // Transparent between the cells (or additive would leap nothing) and faint enough inside
    // them that additive sums stay below 1 (a saturated ray would hide a lost sample).
    vtkNew<vtkVolumeProperty> greyBlocks;
    medvistest::MakeGreyProperty(greyBlocks, 0.0, 255.0, 0.005);
    {
      vtkNew<vtkPiecewiseFunction> cellsOnly;
      cellsOnly->AddPoint(0.0, 0.0);
      cellsOnly->AddPoint(40.0, 0.0);
      cellsOnly->AddPoint(80.0, 0.005);
      cellsOnly->AddPoint(255.0, 0.005);
      greyBlocks->SetScalarOpacity(cellsOnly);
    }
    for (double stepVoxels : { 1.5, 2.5, 4.0 })
    {
      m->SetSampleDistance(stepVoxels);
      const std::string at = " at " + std::to_string(stepVoxels).substr(0, 3) + " voxels";
      blocks.Volume->SetProperty(blocks.Property);
      m->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
      CheckSkippingExact(("blocks, composite" + at).c_str(), window, m, 0.0, true);
      blocks.Volume->SetProperty(greyBlocks);
      for (int blend : { vtkVolumeMapper::ADDITIVE_BLEND, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND,
             vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND })
      {
        m->SetBlendMode(blend);
        m->SetAverageIPScalarRange(40.0, 255.0); // the cells, not the zeros between them
        const char* name = blend == vtkVolumeMapper::ADDITIVE_BLEND
          ? "blocks, additive"
          : (blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND ? "blocks, average" : "blocks, MIP");
        CheckSkippingExact((name + at).c_str(), window, m, 0.0, true);
      }
    }
    // Jittered (re-entry lands on the jittered grid) and at the interactive level of detail.
    blocks.Volume->SetProperty(blocks.Property);
    m->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    m->SetSampleDistance(3.0);
    m->UseJitteringOn();
    CheckSkippingExact("blocks, composite, jittered at 3 voxels", window, m, 0.0, true);
    m->UseJitteringOff();
    m->AutoAdjustSampleDistancesOn();
    m->SetMaximumInteractiveSampleDistanceFactor(3.0);
    window->SetDesiredUpdateRate(1e9); // see the LOD section below
    for (int i = 0; i < 12 && m->GetLastSampleDistanceFactor() != 3.0; ++i)
    {
      window->Render();
    }
    CheckSkippingExact("blocks, composite, LOD factor 3", window, m, 3.0, true);
    window->SetDesiredUpdateRate(0.0001);
    window->RemoveRenderer(blocks.Renderer);
    window->AddRenderer(scene.Renderer);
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
  std::printf(
    "step 2 voxels vs 0.25: RMS %.2f/255 plain, %.2f/255 jittered\n", plainRms, jitterRms);
  CHECK(RmsDifference(plain, jittered) > 0.0);                      // it does something...
  CHECK(jitterRms < 1.5 * plainRms + 1.0);                          // ...that costs little accuracy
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
  CHECK(
    mapper->GetLastSampleDistanceFactor() <= mapper->GetMaximumInteractiveSampleDistanceFactor());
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

  // ---- Skipping is exact at the interactive level of detail too ---------------------------
  // An update rate no renderer meets keeps the factor at its maximum, so that the frames with
  // and without skipping use the same (coarse) step: 2.5 and 4 (the default) voxel spacings.
  // 1 ns per frame: the factor only shrinks when a measured draw takes under 9 ns (1e5, 10 us,
  // let a quick frame on llvmpipe pull it back to 1 between the frames compared).
  for (double maxFactor : { 4.0, 2.5 })
  {
    mapper->SetMaximumInteractiveSampleDistanceFactor(maxFactor);
    window->SetDesiredUpdateRate(1e9);
    for (int i = 0; i < 12 && mapper->GetLastSampleDistanceFactor() != maxFactor; ++i)
    {
      window->Render();
    }
    MEDVIS_CHECK_MSG(mapper->GetLastSampleDistanceFactor() == maxFactor,
      "interactive factor " << mapper->GetLastSampleDistanceFactor() << " never reached "
                            << maxFactor);
    const std::string lod = "LOD factor " + std::to_string(maxFactor).substr(0, 3) + ", ";
    scene.Volume->SetProperty(scene.Property);
    mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    CheckSkippingExact((lod + "composite, CT property").c_str(), window, mapper, maxFactor, true);
    if (maxFactor == 4.0)
    {
      scene.Volume->SetProperty(grey);
      medvistest::MakeGreyProperty(grey, -1000.0, 1100.0, 0.05);
      mapper->SetBlendMode(vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
      mapper->SetWindow(0.0, 80.0);
      CheckSkippingExact((lod + "MinIP, brain window").c_str(), window, mapper, maxFactor, true);
      mapper->SetBlendMode(vtkVolumeMapper::ADDITIVE_BLEND);
      mapper->SetWindow(-1000.0, 1100.0);
      CheckSkippingExact((lod + "additive").c_str(), window, mapper, maxFactor, true);
      mapper->ResetWindow();
      mapper->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
      scene.Volume->SetProperty(scene.Property);
    }
  }
  window->SetDesiredUpdateRate(0.0001);

  std::printf("%d checks, %d failure(s)\n", medvistest::Checks(), failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
