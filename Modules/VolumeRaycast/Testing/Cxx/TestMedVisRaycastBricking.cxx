// Bricked volumes (issue 16): a volume drawn from the brick atlas (Private/vtkMedVisBrickAtlas.h)
// must give the single texture's picture. With the testing knob SetBrickSizeForTesting(N) the
// same scene is drawn from one texture and from N^3 bricks, and the two captures must agree to
// 1/255 in every channel (the largest difference and the differing channels are printed):
//   -group phantom  the 256^3 head phantom in every blend mode, shading, gradient opacity,
//                   isosurfaces, DRR, slice, clip planes (keep, cut-away), cropping, nearest,
//                   skipping off, bricks that do not divide the volume; windowing costs no upload;
//                   two components (composite, windowed, shaded, MIP, over the budget); only
//                   what can be seen resident (a bone look; windows that reveal and hide);
//                   a level per brick under budgets below the full atlas (near bricks finer,
//                   memory under the budget, counters per level, error printed)
//   -group stress   rays running along brick faces (axis-parallel, pixel rays on the face
//                   planes; composite, MIP; shaded only printed, see RunStress), a camera
//                   inside the volume at a corner of eight bricks, shaded
//   -group ct       the real whole-body CT (../shared/data), composite shaded, MIP, clipped,
//                   a bone look with fewer bricks resident
//   -group limits   no user setting: a volume 4x longer than GL_MAX_3D_TEXTURE_SIZE is bricked
//                   on its own and matches the reference raycaster within the stress suite's
//                   bounds; the counters (uploads, resident bricks, texture bytes); bad input
//                   (an axis beyond 2^16 voxels, a budget below the atlas): one clear error,
//                   nothing drawn, no GL error; two components beyond the GL limit draw.
//   -group beyond   a real volume 4x beyond GL_MAX_3D_TEXTURE_SIZE with no user setting: the
//                   CT reduced in plane (mean of 4x4 voxels: 128x128) and stacked along z to at
//                   least 4x the limit asked at run time (8339 slices, 273 MB of int16 on
//                   llvmpipe), built in memory; bricked on its own (counters, texture bytes);
//                   the whole stack against the reference raycaster (composite, MIP); windowing
//                   uploads nothing; a budget of half the voxels: coarser bricks under it; a
//                   part of the stack (a copy in the middle) drawn from its bricks equals the
//                   same part drawn from one texture within 1/255 (shaded, MIP, oblique)
#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisBrickAtlas.h"
#include "Private/vtkMedVisBrickResidency.h"
#include "Private/vtkMedVisOpenGL.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDICOMImageReader.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <utility>

namespace
{
int& failures = medvistest::Failures();

// The largest channel difference of two captures (printed); the first must show something (a
// blank pair proves nothing).
double PrintDifference(const char* what, vtkImageData* single, vtkImageData* bricked, int brick,
  vtkIdType bricks, vtkIdType resident)
{
  vtkDataArray* a = single->GetPointData()->GetScalars();
  vtkDataArray* b = bricked->GetPointData()->GetScalars();
  double worst = 0.0, brightest = 0.0;
  long long differing = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    const double va = a->GetVariantValue(i).ToDouble();
    const double d = std::abs(va - b->GetVariantValue(i).ToDouble());
    worst = std::max(worst, d);
    brightest = std::max(brightest, va);
    differing += d > 0.0 ? 1 : 0;
  }
  std::printf("%-52s bricks %3d^3 x %4lld (%4lld resident): max difference %.0f/255 (%lld of %lld "
              "channels)\n",
    what, brick, static_cast<long long>(bricks), static_cast<long long>(resident), worst, differing,
    static_cast<long long>(a->GetNumberOfValues()));
  MEDVIS_CHECK_MSG(brightest >= 40.0, what << ": the single-texture picture is (nearly) blank");
  return worst;
}

// Draws the scene from one texture, then from bricks of `brick` voxels; the captures must agree
// to 1/255 (with `assertExact` false the difference is only printed). The single-texture picture
// must show something (a blank pair proves nothing).
void CompareBricked(const char* what, vtkRenderWindow* window, vtkMedVisRaycastMapper* mapper,
  int brick, vtkIdType expectBricks, bool assertExact = true)
{
  mapper->SetBrickSizeForTesting(0);
  window->Render();
  MEDVIS_CHECK_MSG(mapper->GetLastRenderDrew(), what << ": single texture did not draw");
  CHECK(mapper->GetResidentBrickCount() == 0);
  vtkSmartPointer<vtkImageData> single = medvistest::Capture(window);
  const vtkIdType uploads = mapper->GetVolumeUploadCount();
  mapper->SetBrickSizeForTesting(brick);
  window->Render();
  MEDVIS_CHECK_MSG(mapper->GetLastRenderDrew(), what << ": bricked did not draw");
  MEDVIS_CHECK_MSG(mapper->GetVolumeUploadCount() == uploads + 1,
    what << ": " << mapper->GetVolumeUploadCount() - uploads << " uploads for the bricks");
  // Resident: every brick, or (composite and additive of one component) those the table and the
  // window may show (Private/vtkMedVisBrickResidency.h), all uploaded by this frame.
  const vtkIdType resident = mapper->GetResidentBrickCount();
  MEDVIS_CHECK_MSG(resident > 0 && resident <= expectBricks,
    what << ": " << resident << " resident bricks of " << expectBricks);
  MEDVIS_CHECK_MSG(mapper->GetLastUploadedBrickCount() == resident,
    what << ": " << mapper->GetLastUploadedBrickCount() << " bricks uploaded, " << resident
         << " resident");
  CHECK(mapper->GetAtlasBrickSize() == brick);
  vtkSmartPointer<vtkImageData> bricked = medvistest::Capture(window);
  CHECK(glGetError() == GL_NO_ERROR);
  const double worst = PrintDifference(what, single, bricked, brick, expectBricks, resident);
  MEDVIS_CHECK_MSG(
    !assertExact || worst <= 1.0, what << ": bricked differs by " << worst << "/255");
}

vtkIdType BricksFor(vtkImageData* image, int brick)
{
  int d[3];
  image->GetDimensions(d);
  return static_cast<vtkIdType>((d[0] + brick - 1) / brick) * ((d[1] + brick - 1) / brick) *
    ((d[2] + brick - 1) / brick);
}

struct HeadScene
{
  vtkNew<vtkMedVisHeadPhantomSource> Phantom;
  vtkNew<vtkMedVisRaycastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkImageData* Image = nullptr;

  HeadScene(int size, int width, int height)
  {
    this->Phantom->SetDimensions(size, size, size);
    this->Phantom->Update();
    this->Image = this->Phantom->GetOutput();
    this->Mapper->SetInputData(this->Image);
    medvistest::MakeHeadProperty(this->Property);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    medvistest::SetUpWindow(this->Window, width, height);
    this->Window->AddRenderer(this->Renderer);
    medvistest::FrameHead(this->Renderer);
    this->Mapper->AutoAdjustSampleDistancesOff();
    // Not a divisor of the spacing: samples fall at every position within the bricks.
    this->Mapper->SetSampleDistance(0.7 * this->Image->GetSpacing()[0]);
  }
};

void CheckBudget(const char* what, vtkRenderWindow* window, vtkMedVisRaycastMapper* mapper,
  vtkIdType budget, int expectLevel);

void RunPhantom()
{
  HeadScene s(256, 160, 160);
  vtkMedVisRaycastMapper* m = s.Mapper;
  vtkVolumeProperty* p = s.Property;
  const int n = 64;
  const vtkIdType bricks = BricksFor(s.Image, n);
  CHECK(bricks == 64);

  CompareBricked("composite, CT property", s.Window, m, n, bricks);
  // The atlas: 4x4x4 slots of 65^3 int16 texels, and a page table of 16 bytes per brick.
  MEDVIS_CHECK_MSG(m->GetVolumeTextureBytes() == 260LL * 260 * 260 * 2 + 64 * 16,
    m->GetVolumeTextureBytes() << " texture bytes");
  // Windowing a bricked volume uploads nothing.
  const vtkIdType uploads = m->GetVolumeUploadCount();
  m->SetWindow(-200.0, 1200.0);
  s.Window->Render();
  CHECK(m->GetLastRenderDrew());
  MEDVIS_CHECK_MSG(m->GetVolumeUploadCount() == uploads, "windowing uploaded the bricks");
  CompareBricked("composite, windowed", s.Window, m, n, bricks);
  m->ResetWindow();

  m->EmptySpaceSkippingOff();
  CompareBricked("composite, no skipping", s.Window, m, n, bricks);
  m->EmptySpaceSkippingOn();

  p->ShadeOn();
  CompareBricked("composite, shaded", s.Window, m, n, bricks);
  CompareBricked(
    "composite, shaded, 48-voxel bricks (partial)", s.Window, m, 48, BricksFor(s.Image, 48));
  vtkNew<vtkPiecewiseFunction> gradient;
  gradient->AddPoint(0.0, 0.0);
  gradient->AddPoint(60.0, 1.0);
  p->SetGradientOpacity(gradient);
  CompareBricked("composite, shaded, gradient opacity", s.Window, m, n, bricks);
  p->DisableGradientOpacityOn();

  // Clip planes through brick faces and off them, keep and cut-away, shaded.
  double center[3];
  s.Image->GetCenter(center);
  vtkNew<vtkPlane> px, py;
  px->SetOrigin(center);
  px->SetNormal(1.0, 0.0, 0.0);
  py->SetOrigin(center[0], center[1] + 11.3, center[2]);
  py->SetNormal(0.3, -1.0, 0.2);
  m->AddClippingPlane(px);
  m->AddClippingPlane(py);
  CompareBricked("composite, shaded, two clip planes (keep)", s.Window, m, n, bricks);
  m->SetClippingModeToCutAway();
  CompareBricked("composite, shaded, cut-away", s.Window, m, n, bricks);
  m->SetClippingModeToKeep();
  m->RemoveAllClippingPlanes();
  p->ShadeOff();

  m->SetCropping(1);
  const double* b = s.Image->GetBounds();
  m->SetCroppingRegionPlanes(b[0] + 0.3 * (b[1] - b[0]), b[0] + 0.7 * (b[1] - b[0]),
    b[2] + 0.25 * (b[3] - b[2]), b[2] + 0.75 * (b[3] - b[2]), b[4] + 0.4 * (b[5] - b[4]),
    b[4] + 0.6 * (b[5] - b[4]));
  m->SetCroppingRegionFlagsToCross();
  CompareBricked("composite, cropping (cross)", s.Window, m, n, bricks);
  m->SetCropping(0);

  p->SetInterpolationTypeToNearest();
  CompareBricked("composite, nearest", s.Window, m, n, bricks);
  p->SetInterpolationTypeToLinear();

  m->SetBlendModeToIsoSurface();
  p->GetIsoSurfaceValues()->SetValue(0, 500.0);
  p->ShadeOn();
  CompareBricked("isosurface 500 HU, shaded", s.Window, m, n, bricks);
  p->ShadeOff();

  vtkNew<vtkVolumeProperty> grey;
  medvistest::MakeGreyProperty(grey, -1000.0, 1200.0, 1.0);
  s.Volume->SetProperty(grey);
  m->SetBlendModeToMaximumIntensity();
  CompareBricked("MIP", s.Window, m, n, bricks);
  // MinIP inside the skull (every ray from outside meets air first): cropped to a central box.
  m->SetBlendModeToMinimumIntensity();
  m->SetWindow(-100.0, 200.0);
  m->SetCropping(1);
  m->SetCroppingRegionPlanes(b[0] + 0.35 * (b[1] - b[0]), b[0] + 0.65 * (b[1] - b[0]),
    b[2] + 0.35 * (b[3] - b[2]), b[2] + 0.65 * (b[3] - b[2]), b[4] + 0.35 * (b[5] - b[4]),
    b[4] + 0.65 * (b[5] - b[4]));
  m->SetCroppingRegionFlagsToSubVolume();
  CompareBricked("MinIP (windowed, inside the skull)", s.Window, m, n, bricks);
  m->SetCropping(0);
  m->ResetWindow();
  m->SetBlendModeToAverageIntensity();
  CompareBricked("average", s.Window, m, n, bricks);
  vtkNew<vtkVolumeProperty> faint;
  medvistest::MakeGreyProperty(faint, -1000.0, 1200.0, 0.002);
  s.Volume->SetProperty(faint);
  m->SetBlendModeToAdditive();
  CompareBricked("additive", s.Window, m, n, bricks);
  s.Volume->SetProperty(grey);
  m->SetBlendMode(vtkMedVisRaycastMapper::DRR_BLEND);
  CompareBricked("DRR", s.Window, m, n, bricks);
  // Budgets below the volume (32 MiB of int16): a coarser level instead of an error.
  m->SetBlendModeToComposite();
  s.Volume->SetProperty(p);
  const vtkIdType voxelBytes = s.Image->GetNumberOfPoints() * 2;
  CheckBudget("phantom composite, budget 1/4", s.Window, m, voxelBytes / 4, 2);
  CheckBudget("phantom composite, budget 1/40", s.Window, m, voxelBytes / 40, 4);
  s.Volume->SetProperty(grey);
  m->SetBlendModeToMaximumIntensity();
  CheckBudget("phantom MIP, budget 1/4", s.Window, m, voxelBytes / 4, 2);
  m->SetBlendModeToSlice();
  vtkNew<vtkPlane> slice;
  slice->SetOrigin(center[0] + 3.1, center[1], center[2]);
  slice->SetNormal(1.0, 0.4, 0.25);
  grey->SetSliceFunction(slice);
  CompareBricked("slice (oblique)", s.Window, m, n, bricks);
}

// Only what can be seen is resident (composite, one component): a bone-only look keeps few of
// the phantom's 64 bricks; a window that reveals soft tissue uploads just the bricks it reveals;
// a window that hides uploads nothing; every picture equals the single texture's (1/255).
void RunResidency()
{
  HeadScene s(256, 160, 160);
  vtkMedVisRaycastMapper* m = s.Mapper;
  vtkNew<vtkVolumeProperty> bone;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000.0, 0.3, 0.2, 0.1);
  color->AddRGBPoint(2000.0, 1.0, 1.0, 0.9);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1000.0, 0.0);
  opacity->AddPoint(400.0, 0.0);
  opacity->AddPoint(1200.0, 0.6);
  opacity->AddPoint(2000.0, 0.8);
  bone->SetColor(color);
  bone->SetScalarOpacity(opacity);
  bone->SetInterpolationTypeToLinear();
  s.Volume->SetProperty(bone);
  const int n = 32;
  const vtkIdType bricks = BricksFor(s.Image, n);
  const vtkIdType fullBytes = 264LL * 264 * 264 * 2 + bricks * 16; // 8^3 slots of 33^3
  // The window at `lo, hi` drawn from the bricks (already resident ones kept), then from one
  // texture: the two must agree. Returns the bricks uploaded by the bricked frame.
  auto windowed = [&](const char* what, double lo, double hi, vtkIdType& resident)
  {
    m->SetWindow(lo, hi);
    s.Window->Render();
    CHECK(m->GetLastRenderDrew());
    const vtkIdType uploaded = m->GetLastUploadedBrickCount();
    resident = m->GetResidentBrickCount();
    vtkSmartPointer<vtkImageData> bricked = medvistest::Capture(s.Window);
    std::printf(
      "%-52s %lld bricks uploaded, %lld resident, %lld texture bytes (all bricks: %lld)\n", what,
      static_cast<long long>(uploaded), static_cast<long long>(resident),
      static_cast<long long>(m->GetVolumeTextureBytes()), static_cast<long long>(fullBytes));
    MEDVIS_CHECK_MSG(m->GetVolumeTextureBytes() <= fullBytes, what << ": more bytes than all");
    return std::make_pair(uploaded, bricked);
  };
  auto single = [&]()
  {
    const int knob = m->GetBrickSizeForTesting();
    m->SetBrickSizeForTesting(0);
    s.Window->Render();
    vtkSmartPointer<vtkImageData> image = medvistest::Capture(s.Window);
    m->SetBrickSizeForTesting(knob);
    return image;
  };
  for (int shade = 0; shade < 2; ++shade)
  {
    bone->SetShade(shade);
    const std::string look = shade ? "bone only, shaded" : "bone only";
    // Bone only: few bricks resident, all uploaded by the first frame.
    m->ResetWindow();
    vtkSmartPointer<vtkImageData> reference = single();
    m->SetBrickSizeForTesting(n);
    vtkIdType boneResident = 0;
    auto first = windowed(look.c_str(), -1000.0, 2000.0, boneResident);
    CHECK(first.first == boneResident);
    // (Shaded, the face neighbours of visible bricks are resident too: gradients read into them.)
    MEDVIS_CHECK_MSG(boneResident > 0 && boneResident < (shade ? bricks : bricks / 2),
      look << ": " << boneResident << " of " << bricks << " bricks resident");
    // (Shaded, the texture keeps every slot: vtkMedVisBrickAtlas.h, Residency.)
    MEDVIS_CHECK_MSG(
      shade ? m->GetVolumeTextureBytes() == fullBytes : m->GetVolumeTextureBytes() < fullBytes,
      look << ": " << m->GetVolumeTextureBytes() << " texture bytes");
    CHECK(PrintDifference(look.c_str(), reference, first.second, n, bricks, boneResident) <= 1.0);
    // A window that reveals soft tissue (400 HU of the table now falls on -67 HU).
    vtkIdType revealed = 0;
    auto reveal =
      windowed((look + ", window revealing soft tissue").c_str(), -1000.0, 1000.0, revealed);
    MEDVIS_CHECK_MSG(revealed > boneResident && reveal.first == revealed - boneResident,
      look << ": revealing uploaded " << reveal.first << " bricks, resident " << boneResident
           << " -> " << revealed);
    // A window that hides (the table's 400 HU falls on 1333 HU): nothing uploaded, nothing evicted.
    vtkIdType hidden = 0;
    auto hide = windowed((look + ", window hiding").c_str(), -1000.0, 2600.0, hidden);
    MEDVIS_CHECK_MSG(hide.first == 0 && hidden == revealed,
      look << ": hiding uploaded " << hide.first << " bricks, resident " << hidden);
    // A window that shows everything, air included (shaded: all but air, whose gradient of 0
    // would leave the picture unlit): the rest goes up, the atlas grows (its resident slots
    // copied on the GPU).
    vtkIdType all = 0;
    auto everything = windowed((look + ", window showing all").c_str(), shade ? -2000.0 : -3000.0,
      shade ? 1000.0 : 0.0, all);
    MEDVIS_CHECK_MSG((shade ? all > hidden : all == bricks) && everything.first == all - hidden,
      look << ": showing all uploaded " << everything.first << " bricks, resident " << all);
    CHECK(shade || m->GetVolumeTextureBytes() == fullBytes);
    // Against one texture at the last three windows.
    CHECK(PrintDifference((look + ", window showing all").c_str(), single(), everything.second, n,
            bricks, all) <= 1.0);
    m->SetWindow(-1000.0, 2600.0);
    CHECK(PrintDifference(
            (look + ", window hiding").c_str(), single(), hide.second, n, bricks, hidden) <= 1.0);
    m->SetWindow(-1000.0, 1000.0);
    CHECK(PrintDifference((look + ", window revealing soft tissue").c_str(), single(),
            reveal.second, n, bricks, revealed) <= 1.0);
    // Every brick for a mode where transparent values count (MIP).
    m->SetBrickSizeForTesting(n);
    m->SetBlendModeToMaximumIntensity();
    s.Window->Render();
    MEDVIS_CHECK_MSG(m->GetResidentBrickCount() == bricks,
      look << ": MIP has " << m->GetResidentBrickCount() << " resident");
    m->SetBlendModeToComposite();
    m->SetBrickSizeForTesting(0);
  }
  m->ResetWindow();
}

// Multi-component data in bricks: the 128^3 phantom (HU) as component 0 and a spherical shell
// around the head's centre (0-1000) as component 1 (int16, every component in the atlas in its
// native precision), independent components; 40-voxel bricks (partial at the high faces).
void RunComponents()
{
  HeadScene s(128, 160, 160);
  int d[3];
  s.Image->GetDimensions(d);
  vtkNew<vtkImageData> two;
  two->CopyStructure(s.Image);
  two->AllocateScalars(VTK_SHORT, 2);
  const short* hu = static_cast<const short*>(s.Image->GetScalarPointer());
  short* v = static_cast<short*>(two->GetScalarPointer());
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
      {
        const double r = std::sqrt(std::pow(x - 0.5 * d[0], 2.0) + std::pow(y - 0.45 * d[1], 2.0) +
                           std::pow(z - 0.55 * d[2], 2.0)) /
          d[0];
        *v++ = *hu++;
        *v++ = static_cast<short>(std::lround(1000.0 * std::exp(-std::pow((r - 0.3) / 0.05, 2.0))));
      }
  s.Mapper->SetInputData(two);
  vtkMedVisRaycastMapper* m = s.Mapper;
  vtkNew<vtkVolumeProperty> p;
  p->SetIndependentComponents(1);
  medvistest::MakeHeadProperty(p);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.3, 0.1);
  color->AddRGBPoint(1000.0, 0.2, 1.0, 0.3);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(300.0, 0.0);
  opacity->AddPoint(1000.0, 0.3);
  p->SetColor(1, color);
  p->SetScalarOpacity(1, opacity);
  s.Volume->SetProperty(p);
  const int n = 40;
  const vtkIdType bricks = BricksFor(two, n);
  CHECK(bricks == 64);
  CompareBricked("2 components, composite", s.Window, m, n, bricks);
  // 4x4x4 slots of 41^3 texels of two int16 components, and the page table.
  MEDVIS_CHECK_MSG(m->GetVolumeTextureBytes() == 164LL * 164 * 164 * 4 + 64 * 16,
    m->GetVolumeTextureBytes() << " texture bytes");
  const vtkIdType uploads = m->GetVolumeUploadCount();
  m->SetWindow(1, 200.0, 800.0);
  s.Window->Render();
  MEDVIS_CHECK_MSG(m->GetVolumeUploadCount() == uploads, "windowing uploaded the bricks");
  CompareBricked("2 components, composite, component 1 windowed", s.Window, m, n, bricks);
  m->ResetWindow(1);
  p->ShadeOn();
  CompareBricked("2 components, composite, shaded", s.Window, m, n, bricks);
  p->ShadeOff();
  m->SetBlendModeToMaximumIntensity();
  CompareBricked("2 components, MIP", s.Window, m, n, bricks);
  m->SetBlendModeToComposite();
  // Over the budget: both components at the coarser level.
  CheckBudget("2 components, budget 1/3", s.Window, m, two->GetNumberOfPoints() * 4 / 3, 2);
}

// Over the budget: the coarser level that fits, its memory under the budget, its image error
// against full resolution measured and printed (a level of detail: no bound but "it draws").
void CheckBudget(const char* what, vtkRenderWindow* window, vtkMedVisRaycastMapper* mapper,
  vtkIdType budget, int expectLevel)
{
  mapper->SetMaximumTextureMemory(0);
  window->Render();
  vtkSmartPointer<vtkImageData> full = medvistest::Capture(window);
  const int fullLevel = mapper->GetAtlasLevel();
  mapper->SetMaximumTextureMemory(budget);
  window->Render();
  MEDVIS_CHECK_MSG(mapper->GetLastRenderDrew(), what << ": did not draw");
  MEDVIS_CHECK_MSG(mapper->GetAtlasLevel() == expectLevel,
    what << ": level " << mapper->GetAtlasLevel() << ", " << expectLevel << " expected");
  // (The budget is the volume texture's, MaximumTextureMemory's meaning: tables and the like
  // are not in it.)
  MEDVIS_CHECK_MSG(mapper->GetVolumeTextureBytes() <= budget,
    what << ": " << mapper->GetVolumeTextureBytes() << " texture bytes over the budget " << budget);
  CHECK(glGetError() == GL_NO_ERROR);
  vtkSmartPointer<vtkImageData> coarse = medvistest::Capture(window);
  vtkNew<vtkMedVisImageMetrics> metrics;
  const bool compared = metrics->Compare(coarse, full);
  MEDVIS_CHECK_MSG(compared, what << ": the comparison did not run");
  std::printf("%-40s budget %lld bytes: level 1/%d, %lld texture bytes (full resolution level %d);"
              " against full resolution RMSE %.2f/255, max %.0f/255, footprint %lld px; bricks "
              "drawn at 1/1, 1/2, 1/4, 1/8: %lld, %lld, %lld, %lld\n",
    what, static_cast<long long>(budget), mapper->GetAtlasLevel(),
    static_cast<long long>(mapper->GetVolumeTextureBytes()), fullLevel, 255.0 * metrics->GetRMSE(),
    255.0 * metrics->GetMaximumError(),
    static_cast<long long>(metrics->GetNumberOfFootprintPixels()),
    static_cast<long long>(mapper->GetDrawnBrickCountAtLevel(1)),
    static_cast<long long>(mapper->GetDrawnBrickCountAtLevel(2)),
    static_cast<long long>(mapper->GetDrawnBrickCountAtLevel(4)),
    static_cast<long long>(mapper->GetDrawnBrickCountAtLevel(8)));
  mapper->SetMaximumTextureMemory(0);
  window->Render();
  CHECK(mapper->GetAtlasLevel() == fullLevel); // enough budget again: full resolution
}

// A level per brick (issue 16, item 2), the rule first (medvis::AssignLevels on a layout of
// 4 x 4 x 4 bricks, the eye beyond one corner): every wanted brick at least at the coarsest
// level, the bricks near the eye finer than the far ones, never more slots than the atlas has,
// and with every slot all at full resolution.
void CheckLevelRule()
{
  medvis::AtlasLayout layout;
  layout.BrickSize = 64;
  const int dims[3] = { 256, 256, 256 };
  for (int a = 0; a < 3; ++a)
  {
    layout.BrickDims[a] = 64;
    layout.Bricks[a] = 4;
  }
  layout.Levels = vtkMedVisBrickAtlas::MaxLevels;
  const double identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  const double eye[3] = { -50.0, -50.0, -50.0 }; // beyond brick (0, 0, 0)
  std::vector<signed char> levels;
  const std::vector<unsigned char> all;
  // 22, 64 and 1 slots.
  const int slots[3][3] = { { 2, 11, 1 }, { 64, 1, 1 }, { 1, 1, 1 } };
  for (const auto& grid : slots)
  {
    std::copy(grid, grid + 3, layout.Slots);
    const long long available = layout.SlotCount();
    const long long used = medvis::AssignLevels(layout, dims, all, identity, eye, nullptr, levels);
    int coarsest = 0, nearest = levels.empty() ? -2 : levels[0],
        farthest = levels.empty() ? -2 : levels[63];
    long long fine = 0;
    for (const signed char l : levels)
    {
      coarsest = std::max<int>(coarsest, l);
      fine += l == 0 ? 1 : 0;
    }
    std::printf("level rule, %lld slots: %lld used, %lld bricks at 1/1, coarsest 1/%d; the brick "
                "nearest the eye at 1/%d, the farthest at 1/%d\n",
      available, used, fine, 1 << coarsest, 1 << nearest, 1 << farthest);
    CHECK(levels.size() == 64 && used > 0 && used <= available);
    if (available == 22)
    {
      // 8 bricks of level 2, then 14 slots for the bricks nearest the eye (a parent whose last
      // brick goes over gives its slot back: at least 14).
      MEDVIS_CHECK_MSG(nearest == 0 && farthest == 1 && coarsest == 1 && fine >= 14 && used == 22,
        "22 slots: nearest " << nearest << ", farthest " << farthest << ", " << fine << " fine");
    }
    else if (available == 64)
    {
      CHECK(used == 64 && fine == 64);
    }
    else
    {
      CHECK(used == 1 && coarsest == 2 && nearest == 2); // one slot: 1/4 covers the volume
    }
  }
  // Only the wanted bricks count: with brick 0 alone wanted, 1 slot draws it at full resolution.
  std::vector<unsigned char> one(64, 0);
  one[0] = 1;
  layout.Slots[0] = layout.Slots[1] = layout.Slots[2] = 1;
  CHECK(medvis::AssignLevels(layout, dims, one, identity, eye, nullptr, levels) == 1);
  CHECK(levels.size() == 64 && levels[0] == 0 && levels[1] == -1);
}

// A level per brick on the GPU: the 256^3 phantom in 64 bricks of 64^3 under budgets of 36 and
// 22 slots, seen from close by one corner (perspective): the texture under the budget, bricks
// drawn at two levels (the counters per level add up to the resident count), a still frame
// uploads nothing and draws the same picture, the camera at the opposite corner uploads the
// bricks that became fine there; the error against full resolution printed; with enough budget
// again every brick at full resolution, the picture equal to one texture's (1/255).
void RunLevels()
{
  CheckLevelRule();
  HeadScene s(256, 160, 160);
  vtkMedVisRaycastMapper* m = s.Mapper;
  const int n = 64;
  const vtkIdType bricks = BricksFor(s.Image, n);
  const vtkIdType slotBytes = 65LL * 65 * 65 * 2, pageBytes = bricks * 16;
  vtkCamera* camera = s.Renderer->GetActiveCamera();
  double center[3];
  s.Image->GetCenter(center);
  const double* b = s.Image->GetBounds();
  const double size = b[1] - b[0];
  auto corner = [&](double sign)
  {
    camera->SetFocalPoint(center);
    camera->SetPosition(
      center[0] + sign * 0.75 * size, center[1] - 0.75 * size, center[2] + sign * 0.45 * size);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(50.0);
    s.Renderer->ResetCameraClippingRange();
  };
  corner(1.0);
  s.Property->ShadeOn();
  m->SetMaximumTextureMemory(0);
  m->SetBrickSizeForTesting(0);
  s.Window->Render();
  vtkSmartPointer<vtkImageData> single = medvistest::Capture(s.Window);
  m->SetBrickSizeForTesting(n);
  s.Window->Render();
  vtkSmartPointer<vtkImageData> full = medvistest::Capture(s.Window);
  CHECK(m->GetAtlasLevel() == 1 && m->GetDrawnBrickCountAtLevel(2) == 0);
  CHECK(m->GetResidentBrickCountAtLevel(1) == m->GetResidentBrickCount());
  double previousRmse = 0.0;
  for (const vtkIdType slots : { 36, 22 })
  {
    const vtkIdType budget = slots * slotBytes + pageBytes;
    m->SetMaximumTextureMemory(budget);
    s.Window->Render();
    const std::string what = "level per brick, budget " + std::to_string(slots) + " slots";
    MEDVIS_CHECK_MSG(m->GetLastRenderDrew(), what << ": did not draw");
    CHECK(glGetError() == GL_NO_ERROR);
    vtkSmartPointer<vtkImageData> mixed = medvistest::Capture(s.Window);
    const vtkIdType drawn1 = m->GetDrawnBrickCountAtLevel(1),
                    drawn2 = m->GetDrawnBrickCountAtLevel(2);
    const vtkIdType resident = m->GetResidentBrickCount();
    vtkIdType perLevel = 0;
    for (const int level : { 1, 2, 4, 8 })
    {
      perLevel += m->GetResidentBrickCountAtLevel(level);
    }
    vtkNew<vtkMedVisImageMetrics> metrics;
    MEDVIS_CHECK_MSG(metrics->Compare(mixed, full), what << ": the comparison did not run");
    const double rmse = 255.0 * metrics->GetRMSE();
    std::printf("%-40s %lld texture bytes (budget %lld): drawn %lld bricks at 1/1, %lld at 1/2 "
                "(%lld resident); against full resolution RMSE %.2f/255, max %.0f/255\n",
      what.c_str(), static_cast<long long>(m->GetVolumeTextureBytes()),
      static_cast<long long>(budget), static_cast<long long>(drawn1),
      static_cast<long long>(drawn2), static_cast<long long>(resident), rmse,
      255.0 * metrics->GetMaximumError());
    MEDVIS_CHECK_MSG(m->GetVolumeTextureBytes() <= budget,
      what << ": " << m->GetVolumeTextureBytes() << " texture bytes over " << budget);
    MEDVIS_CHECK_MSG(drawn1 > 0 && drawn2 > 0 && m->GetAtlasLevel() == 2,
      what << ": drawn " << drawn1 << " at 1/1, " << drawn2 << " at 1/2, level "
           << m->GetAtlasLevel());
    CHECK(perLevel == resident && resident <= slots);
    // Fewer slots, fewer fine bricks, no smaller error.
    CHECK(rmse >= previousRmse);
    previousRmse = rmse;
    // A still frame: nothing uploaded, the same picture.
    s.Window->Render();
    CHECK(m->GetLastUploadedBrickCount() == 0);
    CHECK(PrintDifference((what + ", still frame").c_str(), mixed, medvistest::Capture(s.Window), n,
            bricks, m->GetResidentBrickCount()) == 0.0);
    // The opposite corner: other bricks are near now, they go up at full resolution.
    corner(-1.0);
    s.Window->Render();
    const vtkIdType uploaded = m->GetLastUploadedBrickCount();
    std::printf("%-40s the opposite corner: %lld bricks uploaded, drawn %lld at 1/1, %lld at 1/2, "
                "%lld texture bytes\n",
      what.c_str(), static_cast<long long>(uploaded),
      static_cast<long long>(m->GetDrawnBrickCountAtLevel(1)),
      static_cast<long long>(m->GetDrawnBrickCountAtLevel(2)),
      static_cast<long long>(m->GetVolumeTextureBytes()));
    CHECK(uploaded > 0 && m->GetDrawnBrickCountAtLevel(1) > 0);
    CHECK(m->GetVolumeTextureBytes() <= budget);
    corner(1.0);
  }
  // Enough budget again: every brick at full resolution, as exact as before.
  m->SetMaximumTextureMemory(0);
  s.Window->Render();
  CHECK(m->GetAtlasLevel() == 1 && m->GetDrawnBrickCountAtLevel(2) == 0);
  CHECK(PrintDifference("level per brick, enough budget again", single,
          medvistest::Capture(s.Window), n, bricks, m->GetResidentBrickCount()) <= 1.0);
  s.Property->ShadeOff();
}

void RunStress()
{
  // Spacing 1, origin 0: voxel i sits at world i. A parallel camera along z with 256 pixels over
  // 256 world units puts every pixel ray on an integer voxel line: the rays of every 64th column
  // and row run exactly in a brick face.
  HeadScene s(256, 256, 256);
  s.Phantom->SetPhysicalSize(255.0);
  s.Phantom->SetCenter(127.5, 127.5, 127.5);
  s.Phantom->Update();
  s.Image = s.Phantom->GetOutput();
  s.Mapper->SetInputData(s.Image);
  s.Mapper->SetSampleDistance(0.7);
  const vtkIdType bricks = BricksFor(s.Image, 64);
  vtkCamera* camera = s.Renderer->GetActiveCamera();
  const double* origin = s.Image->GetOrigin();
  const double* spacing = s.Image->GetSpacing();
  MEDVIS_CHECK_MSG(std::abs(spacing[0] - 1.0) < 1e-9 && std::abs(origin[0]) < 1e-9,
    "phantom spacing " << spacing[0] << " origin " << origin[0]);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(128.0);
  vtkNew<vtkVolumeProperty> grey;
  medvistest::MakeGreyProperty(grey, -1000.0, 1200.0, 1.0);
  auto lookAlong = [&](int axis, double offset)
  {
    double focal[3] = { 127.5 + offset, 127.5 + offset, 127.5 + offset };
    double position[3] = { focal[0], focal[1], focal[2] };
    position[axis] -= 1000.0;
    camera->SetFocalPoint(focal);
    camera->SetPosition(position);
    camera->SetViewUp(0.0, axis == 2 ? 1.0 : 0.0, axis == 2 ? 0.0 : 1.0);
    s.Renderer->ResetCameraClippingRange();
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    const std::string what = std::string("rays along brick faces, axis ") + "xyz"[axis];
    lookAlong(axis, 0.0);
    s.Property->ShadeOff();
    CompareBricked(what.c_str(), s.Window, s.Mapper, 64, bricks);
    s.Volume->SetProperty(grey);
    s.Mapper->SetBlendModeToMaximumIntensity();
    CompareBricked((what + ", MIP").c_str(), s.Window, s.Mapper, 64, bricks);
    s.Mapper->SetBlendModeToComposite();
    s.Volume->SetProperty(s.Property);
    // Shaded axis-parallel rays are printed, not asserted: where a sample lies exactly on the
    // voxel lattice (every sample here, and every ray's entry on the box face even 0.37 voxel
    // off) and the phantom is flat beside an edge two voxels away, one texture (256 = 2^8 texels:
    // exact positions) gives a gradient of exactly 0, unlit (shading's n = 0), and the atlas,
    // whose positions are off by about 1e-5 voxel (the atlas coordinate's rounding), a tiny one,
    // lit: shading's jump at |g| = 0 turns that into up to ~27/255 on a few hundred pixels.
    // (The oblique shaded views above and the camera in a brick corner below are asserted.)
    s.Property->ShadeOn();
    lookAlong(axis, 0.37);
    CompareBricked(
      (what + ", shaded, 0.37 voxel off (printed)").c_str(), s.Window, s.Mapper, 64, bricks, false);
    lookAlong(axis, 0.0);
    CompareBricked(
      (what + ", shaded, on the lattice (printed)").c_str(), s.Window, s.Mapper, 64, bricks, false);
  }

  // The camera at the corner where eight bricks meet (voxel 128, 128, 128), looking out along a
  // diagonal and back through the head.
  camera->ParallelProjectionOff();
  camera->SetViewAngle(70.0);
  camera->SetPosition(128.0, 128.0, 128.0);
  const double towards[2][3] = { { 200.0, 170.0, 150.0 }, { 30.0, 60.0, 20.0 } };
  for (int t = 0; t < 2; ++t)
  {
    camera->SetFocalPoint(towards[t]);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->OrthogonalizeViewUp();
    camera->SetClippingRange(0.01, 1000.0);
    CompareBricked(
      "camera inside, at a corner of 8 bricks, shaded", s.Window, s.Mapper, 64, bricks);
  }
}

int RunCT(const std::string& data)
{
  const std::string folder = data + "/ct-wholebody-tcga-thca";
  if (data.empty() || !vtksys::SystemTools::FileIsDirectory(folder))
  {
    std::cerr << "SKIPPED: the real CT (-data, MEDVIS_DATA_DIR) was not found at " << folder
              << ": reported as skipped, not passed.\n";
    return 125;
  }
  vtkNew<vtkDICOMImageReader> reader;
  reader->SetDirectoryName(folder.c_str());
  reader->Update();
  vtkImageData* ct = reader->GetOutput();
  int d[3];
  ct->GetDimensions(d);
  std::printf("real CT: %dx%dx%d %s\n", d[0], d[1], d[2], ct->GetScalarTypeAsString());

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(ct);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1024.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(-200.0, 0.6, 0.4, 0.3);
  color->AddRGBPoint(300.0, 0.9, 0.85, 0.8);
  color->AddRGBPoint(1500.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1024.0, 0.0);
  opacity->AddPoint(-300.0, 0.0);
  opacity->AddPoint(0.0, 0.1);
  opacity->AddPoint(300.0, 0.4);
  opacity->AddPoint(1500.0, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(2.0);
  property->ShadeOn();
  medvistest::VolumeScene scene(mapper, property, 200, 200);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0.0, -1.0, 0.3);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  scene.Renderer->ResetCamera();
  camera->Zoom(1.3);
  mapper->AutoAdjustSampleDistancesOff();
  const double* spacing = ct->GetSpacing();
  mapper->SetSampleDistance(0.9 * std::min({ spacing[0], spacing[1], spacing[2] }));

  CompareBricked("real CT, composite, shaded", scene.Window, mapper, 64, BricksFor(ct, 64));
  CompareBricked(
    "real CT, composite, shaded, 100-voxel bricks", scene.Window, mapper, 100, BricksFor(ct, 100));
  double center[3];
  ct->GetCenter(center);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(center);
  plane->SetNormal(0.2, 1.0, -0.1);
  mapper->AddClippingPlane(plane);
  CompareBricked(
    "real CT, composite, shaded, clip plane", scene.Window, mapper, 64, BricksFor(ct, 64));
  mapper->RemoveAllClippingPlanes();
  property->ShadeOff();
  mapper->SetBlendModeToMaximumIntensity();
  CompareBricked("real CT, MIP", scene.Window, mapper, 64, BricksFor(ct, 64));
  // Only what can be seen is resident: a bone look (composite, unshaded) keeps few bricks.
  mapper->SetBlendModeToComposite();
  vtkNew<vtkPiecewiseFunction> bone;
  bone->AddPoint(-1024.0, 0.0);
  bone->AddPoint(250.0, 0.0);
  bone->AddPoint(1000.0, 0.5);
  bone->AddPoint(2000.0, 0.8);
  property->SetScalarOpacity(bone);
  const vtkIdType bricks = BricksFor(ct, 64);
  CompareBricked("real CT, bone only", scene.Window, mapper, 64, bricks);
  std::printf("real CT, bone only: %lld of %lld bricks resident, %lld texture bytes for %lld voxel "
              "bytes\n",
    static_cast<long long>(mapper->GetResidentBrickCount()), static_cast<long long>(bricks),
    static_cast<long long>(mapper->GetVolumeTextureBytes()),
    static_cast<long long>(ct->GetNumberOfPoints() * 2));
  MEDVIS_CHECK_MSG(mapper->GetResidentBrickCount() < bricks / 2,
    "real CT, bone only: " << mapper->GetResidentBrickCount() << " of " << bricks << " resident");
  MEDVIS_CHECK_MSG(mapper->GetVolumeTextureBytes() < ct->GetNumberOfPoints() * 2,
    "real CT, bone only: " << mapper->GetVolumeTextureBytes() << " texture bytes");
  return 0;
}

// A volume `length` voxels long along x, 24 x 20 across, 0.02 x 0.5 x 0.5 world units per
// voxel (164.6 x 12 x 10 for 8229 voxels): a smooth, varied field in HU.
vtkSmartPointer<vtkImageData> MakeRod(int length)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(length, 24, 20);
  image->SetSpacing(0.02, 0.5, 0.5);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* v = static_cast<short*>(image->GetScalarPointer());
  for (int z = 0; z < 20; ++z)
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < length; ++x)
      {
        const double r = std::hypot(y - 11.5, z - 9.5) / 10.0;
        const double wave = std::sin(0.0021 * x) * std::cos(0.0013 * x + 0.15 * y);
        *v++ =
          static_cast<short>(std::lround(r < 1.0 ? 300.0 + 600.0 * wave - 400.0 * r : -1000.0));
      }
  return image;
}

void RunLimits()
{
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 400, 120);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  // A first frame, for a context to ask the limit of.
  vtkNew<vtkMedVisRaycastMapper> mapper;
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(mapper);
  mapper->SetInputData(MakeRod(16));
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(0.0, 0.2, 0.5, 0.9);
  color->AddRGBPoint(900.0, 1.0, 0.9, 0.6);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1000.0, 0.0);
  opacity->AddPoint(-200.0, 0.0);
  opacity->AddPoint(900.0, 0.6);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(4.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  renderer->ResetCamera();
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  GLint max3D = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
  std::printf("GL_MAX_3D_TEXTURE_SIZE = %d\n", max3D);

  // ---- 4x the GL limit, no user setting ----
  const int length = 4 * max3D + 37;
  vtkSmartPointer<vtkImageData> rod = MakeRod(length);
  mapper->SetInputData(rod);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.05);
  vtkCamera* camera = renderer->GetActiveCamera();
  const double middle = 0.01 * (length - 1);
  camera->SetFocalPoint(middle, 5.75, 4.75);
  camera->SetPosition(middle, -400.0, 150.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.55 * 0.02 * length * 120.0 / 400.0);
  renderer->ResetCameraClippingRange();
  const vtkIdType uploads = mapper->GetVolumeUploadCount();
  window->Render();
  MEDVIS_CHECK_MSG(mapper->GetLastRenderDrew() && observer->Errors == 0,
    "the long volume did not draw: " << observer->LastError);
  CHECK(mapper->GetVolumeUploadCount() == uploads + 1);
  const vtkIdType expect = BricksFor(rod, 256);
  std::printf("%dx24x20 (%.2fx GL_MAX_3D_TEXTURE_SIZE): %lld bricks of %d^3 resident, %lld "
              "texture bytes for %lld voxel bytes\n",
    length, static_cast<double>(length) / max3D,
    static_cast<long long>(mapper->GetResidentBrickCount()), mapper->GetAtlasBrickSize(),
    static_cast<long long>(mapper->GetVolumeTextureBytes()),
    static_cast<long long>(rod->GetNumberOfPoints() * 2));
  MEDVIS_CHECK_MSG(mapper->GetResidentBrickCount() == expect,
    mapper->GetResidentBrickCount() << " bricks, " << expect << " expected");
  CHECK(mapper->GetAtlasBrickSize() == 256);
  CHECK(glGetError() == GL_NO_ERROR);
  vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(renderer);
  reference->SetVolume(volume);
  reference->SetStepsPerVoxel(1); // 0.02 world units, the x spacing
  reference->SetSize(400, 120);
  const bool referenced = reference->Render();
  vtkNew<vtkMedVisImageMetrics> metrics;
  const bool compared = referenced && metrics->Compare(shot, reference->GetOutput());
  const double rmse = metrics->GetRMSE() * 255.0, maxError = metrics->GetMaximumError() * 255.0;
  std::printf("  against the reference: RMSE %.2f/255 (bound 1.5), max %.1f/255 (bound 12), "
              "footprint %lld px, garbage %lld\n",
    rmse, maxError, static_cast<long long>(metrics->GetNumberOfFootprintPixels()),
    static_cast<long long>(
      metrics->GetNumberOfGarbagePixels() + metrics->GetNumberOfReferenceGarbagePixels()));
  MEDVIS_CHECK_MSG(compared, "the comparison with the reference did not run");
  CHECK(metrics->GetNumberOfFootprintPixels() > 1000);
  CHECK(metrics->GetNumberOfGarbagePixels() + metrics->GetNumberOfReferenceGarbagePixels() == 0);
  CHECK(rmse <= 1.5);
  CHECK(maxError <= 12.0);
  CheckBudget(
    "4x the GL limit, budget = voxel bytes", window, mapper, rod->GetNumberOfPoints() * 2, 2);
  const vtkIdType uploadsBefore = mapper->GetVolumeUploadCount();
  window->Render();
  CHECK(mapper->GetVolumeUploadCount() == uploadsBefore);
  // Windowing the automatic atlas: no upload.
  mapper->SetWindow(-500.0, 800.0);
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  CHECK(mapper->GetVolumeUploadCount() == uploadsBefore);
  mapper->ResetWindow();

  // ---- Bad input: one clear error, nothing drawn, no GL error ----
  auto expectError = [&](const char* what, const char* needle, const std::function<void()>& setUp)
  {
    setUp();
    observer->Reset();
    window->Render();
    const bool drew = mapper->GetLastRenderDrew();
    const std::string& e = observer->LastError;
    const size_t colon = e.find("): ");
    std::printf("%-40s says: %s", what, colon == std::string::npos ? "" : e.c_str() + colon + 3);
    MEDVIS_CHECK_MSG(!drew, what << ": drew");
    MEDVIS_CHECK_MSG(observer->Errors == 1, what << ": " << observer->Errors << " errors");
    MEDVIS_CHECK_MSG(observer->LastError.find(needle) != std::string::npos,
      what << ": the error does not say '" << needle << "': " << observer->LastError);
    CHECK(glGetError() == GL_NO_ERROR);
    window->Render(); // reported once per cause
    MEDVIS_CHECK_MSG(observer->Errors == 1, what << ": reported again");
    CHECK(mapper->GetResidentBrickCount() == 0);
  };
  expectError("budget below the 1/8 level", "coarsest level",
    [&]() { mapper->SetMaximumTextureMemory(4096); });
  mapper->SetMaximumTextureMemory(0);
  expectError("an axis beyond 2^16 voxels", "cannot be addressed",
    [&]()
    {
      vtkNew<vtkImageData> tooLong;
      tooLong->SetDimensions((1 << 16) + 1, 2, 2);
      tooLong->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
      std::memset(tooLong->GetScalarPointer(), 0, ((1 << 16) + 1) * 4);
      mapper->SetInputData(tooLong);
    });
  // Two components beyond the GL limit: bricked like one (each slot holds both).
  {
    vtkNew<vtkImageData> wide;
    wide->SetDimensions(max3D + 1, 2, 2);
    wide->AllocateScalars(VTK_UNSIGNED_CHAR, 2);
    std::memset(wide->GetScalarPointer(), 0, (max3D + 1) * 8);
    mapper->SetInputData(wide);
    property->SetIndependentComponents(1);
    observer->Reset();
    window->Render();
    MEDVIS_CHECK_MSG(mapper->GetLastRenderDrew() && observer->Errors == 0,
      "two components beyond the GL limit did not draw: " << observer->LastError);
    CHECK(mapper->GetResidentBrickCount() == BricksFor(wide, 256));
    CHECK(glGetError() == GL_NO_ERROR);
  }
  // And it recovers: a good volume draws again.
  mapper->SetInputData(rod);
  observer->Reset();
  window->Render();
  CHECK(mapper->GetLastRenderDrew() && observer->Errors == 0);
  mapper->ReleaseGraphicsResources(window);
  CHECK(mapper->GetNumberOfGraphicsResources() == 0);
}

// ---- A real volume 4x beyond GL_MAX_3D_TEXTURE_SIZE, no user setting (-group beyond) ----

// Slices [z0, z0 + length) of `image` repeated along z without end (slice z of the result is
// slice (z0 + z) mod d of the image): the stack for z0 = 0, a part of the stack elsewhere, placed
// where that part of the stack lies (same origin, spacing; the image's direction is the identity).
vtkSmartPointer<vtkImageData> Repeat(vtkImageData* image, int z0, int length)
{
  int d[3];
  image->GetDimensions(d);
  auto out = vtkSmartPointer<vtkImageData>::New();
  const double* o = image->GetOrigin();
  const double* s = image->GetSpacing();
  out->SetSpacing(s[0], s[1], s[2]);
  out->SetOrigin(o[0], o[1], o[2] + z0 * s[2]);
  out->SetDimensions(d[0], d[1], length);
  out->AllocateScalars(VTK_SHORT, 1);
  const size_t slice = static_cast<size_t>(d[0]) * d[1];
  const auto* in = static_cast<const short*>(image->GetScalarPointer());
  auto* v = static_cast<short*>(out->GetScalarPointer());
  for (int z = 0; z < length; ++z)
  {
    std::memcpy(v + z * slice, in + ((z0 + z) % d[2]) * slice, slice * sizeof(short));
  }
  return out;
}

int RunBeyond(const std::string& data)
{
  const std::string folder = data + "/ct-wholebody-tcga-thca";
  if (data.empty() || !vtksys::SystemTools::FileIsDirectory(folder))
  {
    std::cerr << "SKIPPED: the real CT (-data, MEDVIS_DATA_DIR) was not found at " << folder
              << ": reported as skipped, not passed.\n";
    return 125;
  }
  vtkNew<vtkDICOMImageReader> reader;
  reader->SetDirectoryName(folder.c_str());
  reader->Update();
  vtkImageData* ct = reader->GetOutput();
  int d[3];
  ct->GetDimensions(d);
  MEDVIS_CHECK_MSG(ct->GetScalarType() == VTK_SHORT && d[2] > 1,
    "the CT is " << ct->GetScalarTypeAsString() << ", " << d[2] << " slices");
  if (ct->GetScalarType() != VTK_SHORT || d[2] < 2)
  {
    return 0;
  }

  // One window for every view (a suite that must never flake reuses its window).
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 200, 200);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkMedVisRaycastMapper> stackMapper, partMapper;
  vtkNew<medvistest::ErrorObserver> observer;
  observer->Watch(stackMapper);
  observer->Watch(partMapper);
  vtkNew<vtkVolumeProperty> tissue, grey;
  {
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(-1024.0, 0.0, 0.0, 0.0);
    color->AddRGBPoint(-200.0, 0.6, 0.4, 0.3);
    color->AddRGBPoint(300.0, 0.9, 0.85, 0.8);
    color->AddRGBPoint(1500.0, 1.0, 1.0, 1.0);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(-1024.0, 0.0);
    opacity->AddPoint(-300.0, 0.0);
    opacity->AddPoint(0.0, 0.1);
    opacity->AddPoint(300.0, 0.4);
    opacity->AddPoint(1500.0, 0.8);
    tissue->SetColor(color);
    tissue->SetScalarOpacity(opacity);
    tissue->SetInterpolationTypeToLinear();
    tissue->SetScalarOpacityUnitDistance(2.0);
  }
  medvistest::MakeGreyProperty(grey, -1000.0, 1500.0, 1.0);
  vtkNew<vtkVolume> stackVolume, partVolume;
  stackVolume->SetMapper(stackMapper);
  partVolume->SetMapper(partMapper);
  stackVolume->SetProperty(tissue);
  partVolume->SetProperty(tissue);
  renderer->AddVolume(stackVolume);
  renderer->AddVolume(partVolume);
  for (vtkMedVisRaycastMapper* m : { stackMapper.GetPointer(), partMapper.GetPointer() })
  {
    m->AutoAdjustSampleDistancesOff();
  }

  // A first frame (the CT reduced 4x, one texture) for a context to ask the limit of.
  int shrink = 4;
  vtkSmartPointer<vtkImageData> reduced = medvistest::ShrinkStack(ct, shrink, 1);
  partMapper->SetInputData(reduced);
  stackVolume->VisibilityOff();
  renderer->ResetCamera();
  window->Render();
  MEDVIS_CHECK_MSG(partMapper->GetLastRenderDrew() && observer->Errors == 0,
    "the reduced CT did not draw: " << observer->LastError);
  GLint max3D = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
  // At least 4x the limit along z: whole copies of the CT, or (where they would pass the 2^16
  // voxels an axis may have) exactly 4x the limit. Where that is more than 2^16 the mapper
  // refuses it by design (vtkMedVisRenderRequest::CheckLimits): reported as skipped.
  const int target = 4 * max3D;
  const int copies = (target + d[2] - 1) / d[2];
  const int length = copies * d[2] <= (1 << 16) ? copies * d[2] : target;
  if (length > (1 << 16))
  {
    std::cerr << "SKIPPED: GL_MAX_3D_TEXTURE_SIZE = " << max3D << ": 4x that exceeds the 2^16 "
              << "voxels per axis the atlas addresses: reported as skipped, not passed.\n";
    return 125;
  }
  // About 270 MB: reduced further in plane where the limit is larger than llvmpipe's 2048.
  const long long maxVoxelBytes = 400LL << 20;
  while (
    2LL * ((d[0] + shrink - 1) / shrink) * ((d[1] + shrink - 1) / shrink) * length > maxVoxelBytes)
  {
    shrink *= 2;
  }
  if (shrink != 4)
  {
    reduced = medvistest::ShrinkStack(ct, shrink, 1);
  }
  int r[3];
  reduced->GetDimensions(r);
  vtkSmartPointer<vtkImageData> stack = Repeat(reduced, 0, length);
  const long long voxelBytes = 2LL * stack->GetNumberOfPoints();
  std::printf("GL_MAX_3D_TEXTURE_SIZE = %d; the CT %dx%dx%d reduced %dx in plane (mean of %dx%d "
              "voxels) to %dx%dx%d and stacked along z: %dx%dx%d short (%.2fx the limit), %lld "
              "voxel bytes\n",
    max3D, d[0], d[1], d[2], shrink, shrink, shrink, r[0], r[1], r[2], r[0], r[1], length,
    static_cast<double>(length) / max3D, voxelBytes);
  CHECK(length >= 4 * max3D);
  stackMapper->SetInputData(stack);
  const double* spacing = stack->GetSpacing();
  double bounds[6], centre[3];
  stack->GetBounds(bounds);
  stack->GetCenter(centre);
  vtkCamera* camera = renderer->GetActiveCamera();

  // ---- The whole stack from the front (parallel, along +y), against the reference ----
  // The window has the stack's aspect: about 16 x 512 pixels on llvmpipe (each pixel 16 slices
  // high, the mapper and the reference sample the same rays), with the stress suite's steps
  // (MedVisReferenceCase.h): the mapper at 1/4 of the smallest spacing, the reference at 16
  // samples per voxel.
  const int height = 512;
  const double halfHeight = 0.51 * (bounds[5] - bounds[4]);
  const double pixel = 2.0 * halfHeight / height;
  const int width =
    std::max(16, 2 * static_cast<int>(std::ceil(0.55 * (bounds[1] - bounds[0]) / pixel)));
  auto front = [&](double zCentre, double half)
  {
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(centre[0], centre[1], zCentre);
    camera->SetPosition(centre[0], centre[1] - 4000.0, zCentre);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetParallelScale(half);
    camera->SetClippingRange(3000.0, 5000.0);
  };
  stackVolume->VisibilityOn();
  partVolume->VisibilityOff();
  window->SetSize(width, height);
  front(centre[2], halfHeight);
  stackMapper->SetSampleDistance(0.25 * std::min({ spacing[0], spacing[1], spacing[2] }));
  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(renderer);
  reference->SetVolume(stackVolume);
  reference->SetStepsPerVoxel(16);
  const vtkIdType expect = BricksFor(stack, std::min(256, max3D - 1));
  const vtkIdType slotBytes =
    2LL * (std::min(256, r[0]) + 1) * (std::min(256, r[1]) + 1) * (std::min(256, max3D - 1) + 1);
  const vtkIdType fullBytes = expect * (slotBytes + 16);
  auto againstReference = [&](const char* what, vtkVolumeProperty* property, int blend)
  {
    stackVolume->SetProperty(property);
    stackMapper->SetBlendMode(blend);
    observer->Reset();
    const vtkIdType uploads = stackMapper->GetVolumeUploadCount();
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    MEDVIS_CHECK_MSG(stackMapper->GetLastRenderDrew() && observer->Errors == 0,
      what << ": the stack did not draw: " << observer->LastError);
    CHECK(glGetError() == GL_NO_ERROR);
    const vtkIdType resident = stackMapper->GetResidentBrickCount();
    std::printf("%-44s %dx%d px: %lld of %lld bricks of %d^3 resident at level 1/%d, %lld "
                "uploaded, %lld texture bytes for %lld voxel bytes (%.3f; all slots %lld), "
                "frame %.1f s (%lld volume uploads; printed, not asserted)\n",
      what, width, height, static_cast<long long>(resident), static_cast<long long>(expect),
      stackMapper->GetAtlasBrickSize(), stackMapper->GetAtlasLevel(),
      static_cast<long long>(stackMapper->GetLastUploadedBrickCount()),
      static_cast<long long>(stackMapper->GetVolumeTextureBytes()), voxelBytes,
      static_cast<double>(stackMapper->GetVolumeTextureBytes()) / voxelBytes,
      static_cast<long long>(fullBytes), seconds,
      static_cast<long long>(stackMapper->GetVolumeUploadCount() - uploads));
    // Bricked on its own (no BrickSizeForTesting, no budget), at full resolution; MIP keeps
    // every brick, composite those its table may show (all of them here: every brick holds
    // tissue).
    MEDVIS_CHECK_MSG(stackMapper->GetAtlasBrickSize() == std::min(256, max3D - 1) &&
        stackMapper->GetAtlasLevel() == 1,
      what << ": bricks of " << stackMapper->GetAtlasBrickSize() << ", level "
           << stackMapper->GetAtlasLevel());
    MEDVIS_CHECK_MSG(resident > 0 && resident <= expect &&
        (blend != vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND || resident == expect),
      what << ": " << resident << " of " << expect << " bricks resident");
    MEDVIS_CHECK_MSG(
      stackMapper->GetVolumeTextureBytes() > 0 && stackMapper->GetVolumeTextureBytes() <= fullBytes,
      what << ": " << stackMapper->GetVolumeTextureBytes() << " texture bytes, at most "
           << fullBytes);
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
    reference->SetSize(width, height);
    const bool referenced = reference->Render();
    vtkNew<vtkMedVisImageMetrics> metrics;
    const bool compared = referenced && metrics->Compare(shot, reference->GetOutput());
    const double rmse = metrics->GetRMSE() * 255.0, maxError = metrics->GetMaximumError() * 255.0;
    std::printf("  against the reference raycaster: RMSE %.2f/255 (bound 1.5), max %.1f/255 "
                "(bound 12), footprint %lld px, garbage %lld (reference %.1f s)\n",
      rmse, maxError, static_cast<long long>(metrics->GetNumberOfFootprintPixels()),
      static_cast<long long>(
        metrics->GetNumberOfGarbagePixels() + metrics->GetNumberOfReferenceGarbagePixels()),
      reference->GetRenderTime());
    MEDVIS_CHECK_MSG(compared, what << ": the comparison with the reference did not run");
    // The body covers most of the stack's box: the picture is not blank.
    MEDVIS_CHECK_MSG(metrics->GetNumberOfFootprintPixels() > width * height / 4,
      what << ": footprint " << metrics->GetNumberOfFootprintPixels() << " px");
    CHECK(metrics->GetNumberOfGarbagePixels() + metrics->GetNumberOfReferenceGarbagePixels() == 0);
    MEDVIS_CHECK_MSG(rmse <= 1.5 && maxError <= 12.0,
      what << ": RMSE " << rmse << ", max " << maxError << " against the reference");
  };
  againstReference("whole stack, composite", tissue, vtkVolumeMapper::COMPOSITE_BLEND);
  CHECK(stackMapper->GetVolumeUploadCount() == 1);
  againstReference("whole stack, MIP", grey, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  // Windowing the automatic atlas uploads nothing.
  {
    const vtkIdType uploads = stackMapper->GetVolumeUploadCount();
    stackMapper->SetWindow(-200.0, 1200.0);
    window->Render();
    CHECK(stackMapper->GetLastRenderDrew() && observer->Errors == 0);
    CHECK(stackMapper->GetVolumeUploadCount() == uploads);
    CHECK(stackMapper->GetLastUploadedBrickCount() == 0);
    stackMapper->ResetWindow();
  }

  // ---- Over a budget (half the voxel bytes): coarser bricks, memory under the budget ----
  {
    stackVolume->SetProperty(tissue);
    stackMapper->SetBlendModeToComposite();
    window->Render();
    vtkSmartPointer<vtkImageData> full = medvistest::Capture(window);
    const vtkIdType budget = voxelBytes / 2;
    stackMapper->SetMaximumTextureMemory(budget);
    window->Render();
    MEDVIS_CHECK_MSG(stackMapper->GetLastRenderDrew() && observer->Errors == 0,
      "budget: did not draw: " << observer->LastError);
    CHECK(glGetError() == GL_NO_ERROR);
    vtkNew<vtkMedVisImageMetrics> metrics;
    MEDVIS_CHECK_MSG(
      metrics->Compare(medvistest::Capture(window), full), "budget: the comparison did not run");
    std::printf("whole stack, composite, budget %lld bytes (1/2 of the voxels): coarsest level "
                "1/%d, %lld texture bytes; bricks drawn at 1/1, 1/2, 1/4, 1/8: %lld, %lld, %lld, "
                "%lld; against full resolution RMSE %.2f/255, max %.0f/255\n",
      static_cast<long long>(budget), stackMapper->GetAtlasLevel(),
      static_cast<long long>(stackMapper->GetVolumeTextureBytes()),
      static_cast<long long>(stackMapper->GetDrawnBrickCountAtLevel(1)),
      static_cast<long long>(stackMapper->GetDrawnBrickCountAtLevel(2)),
      static_cast<long long>(stackMapper->GetDrawnBrickCountAtLevel(4)),
      static_cast<long long>(stackMapper->GetDrawnBrickCountAtLevel(8)), 255.0 * metrics->GetRMSE(),
      255.0 * metrics->GetMaximumError());
    CHECK(stackMapper->GetAtlasLevel() >= 2);
    MEDVIS_CHECK_MSG(
      stackMapper->GetVolumeTextureBytes() > 0 && stackMapper->GetVolumeTextureBytes() <= budget,
      "budget: " << stackMapper->GetVolumeTextureBytes() << " texture bytes over " << budget);
    stackMapper->SetMaximumTextureMemory(0);
    window->Render();
    CHECK(stackMapper->GetAtlasLevel() == 1); // enough budget again: full resolution
  }

  // ---- A part of the stack: bricked equals one texture of that part (1/255) ----
  // The middle copy and 256 slices on either side (1.1 times the box's width in z: every ray of
  // the views below, oblique ones too, stays inside the part where it meets the copy), drawn
  // from one texture, against the same view of the stack drawn from its bricks.
  const int copy = std::min(copies, length / d[2]) / 2;
  const int margin = 256, z0 = copy * d[2] - margin, partLength = d[2] + 2 * margin;
  vtkSmartPointer<vtkImageData> part = Repeat(reduced, z0 % d[2], partLength);
  {
    double o[3];
    part->GetOrigin(o);
    part->SetOrigin(o[0], o[1], stack->GetOrigin()[2] + z0 * spacing[2]);
  }
  partMapper->SetInputData(part);
  partVolume->SetProperty(tissue);
  window->SetSize(200, 200);
  const double copyMiddle = stack->GetOrigin()[2] + (copy * d[2] + 0.5 * (d[2] - 1)) * spacing[2];
  const double copyHalf = 0.45 * (d[2] - 1) * spacing[2];
  auto compareParts = [&](const char* what)
  {
    stackVolume->VisibilityOff();
    partVolume->VisibilityOn();
    window->Render();
    MEDVIS_CHECK_MSG(partMapper->GetLastRenderDrew() && observer->Errors == 0,
      what << ": the part did not draw: " << observer->LastError);
    CHECK(partMapper->GetResidentBrickCount() == 0); // one texture
    vtkSmartPointer<vtkImageData> single = medvistest::Capture(window);
    stackVolume->VisibilityOn();
    partVolume->VisibilityOff();
    window->Render();
    MEDVIS_CHECK_MSG(stackMapper->GetLastRenderDrew() && observer->Errors == 0,
      what << ": the stack did not draw: " << observer->LastError);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(stackMapper->GetAtlasLevel() == 1);
    const double worst = PrintDifference(what, single, medvistest::Capture(window),
      stackMapper->GetAtlasBrickSize(), expect, stackMapper->GetResidentBrickCount());
    MEDVIS_CHECK_MSG(
      worst <= 1.0, what << ": the stack differs from its part by " << worst << "/255");
  };
  const double step = 0.9 * std::min({ spacing[0], spacing[1], spacing[2] });
  stackMapper->SetSampleDistance(step);
  partMapper->SetSampleDistance(step);
  front(copyMiddle, copyHalf);
  tissue->ShadeOn();
  compareParts("copy in the middle of the stack, composite, shaded");
  stackVolume->SetProperty(grey);
  partVolume->SetProperty(grey);
  stackMapper->SetBlendModeToMaximumIntensity();
  partMapper->SetBlendModeToMaximumIntensity();
  compareParts("copy in the middle of the stack, MIP");
  // Oblique (30 degrees azimuth, 20 elevation), perspective: rays cross z slices and bricks.
  stackVolume->SetProperty(tissue);
  partVolume->SetProperty(tissue);
  stackMapper->SetBlendModeToComposite();
  partMapper->SetBlendModeToComposite();
  camera->ParallelProjectionOff();
  camera->SetViewAngle(30.0);
  camera->SetFocalPoint(centre[0], centre[1], copyMiddle);
  camera->SetPosition(centre[0], centre[1] - 1500.0, copyMiddle);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(30.0);
  camera->Elevation(20.0);
  camera->OrthogonalizeViewUp();
  camera->SetClippingRange(500.0, 3000.0);
  compareParts("copy in the middle, oblique perspective, shaded");
  tissue->ShadeOff();

  stackMapper->ReleaseGraphicsResources(window);
  partMapper->ReleaseGraphicsResources(window);
  CHECK(stackMapper->GetNumberOfGraphicsResources() == 0);
  return 0;
}
}

int TestMedVisRaycastBricking(int argc, char* argv[])
{
  std::string group, data;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-group"))
      group = argv[i + 1];
    else if (!std::strcmp(argv[i], "-data"))
      data = argv[i + 1];
  }
  if (group == "phantom")
  {
    RunPhantom();
    RunComponents();
    RunResidency();
    RunLevels();
  }
  else if (group == "stress")
    RunStress();
  else if (group == "ct")
  {
    const int skipped = RunCT(data);
    if (skipped)
      return skipped;
  }
  else if (group == "limits")
    RunLimits();
  else if (group == "beyond")
  {
    const int skipped = RunBeyond(data);
    if (skipped)
      return skipped;
  }
  else
  {
    std::cerr << "ERROR: -group phantom|stress|ct|limits|beyond is required\n";
    return EXIT_FAILURE;
  }
  std::printf("%d checks, %d failed\n", medvistest::Checks(), failures);
  return failures == 0 && medvistest::Checks() > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
