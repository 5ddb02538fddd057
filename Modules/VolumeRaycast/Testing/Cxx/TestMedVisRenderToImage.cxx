// RenderToImage (issue 15, item 6): the volume is drawn into the mapper's own target, the window
// is left untouched, and the colour and depth images hold what the window path would show and the
// depth of the first visible sample, checked against the reference raycaster in every blend mode
// (colour in 8-bit steps, depth in window depth and in world units), with opaque geometry still
// occluding, and with the depth image's three scalar types.
#include "MedVisOffscreenCompare.h"
#include "MedVisTestHelpers.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkCubeSource.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <functional>
#include <vector>

namespace
{
int& failures = medvistest::Failures();
using Mapper = vtkMedVisRaycastMapper;

struct Case
{
  const char* Name;
  std::function<void(Mapper*, vtkVolumeProperty*)> Setup;
  double RmseBound; // colour image against the reference, 8-bit steps
  double MaxBound;
  double DepthP95;     // depth against the reference: 95th percentile, in steps along the ray
  double DepthMax;     // ... and the largest difference (composite: within one step)
  double DepthOnlyOne; // fraction of the hit pixels where only one of the two hits
};
}

int TestMedVisRenderToImage(int, char*[])
{
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(64, 64, 64);
  head->Update();
  const double voxel = head->GetPhysicalSize() / 63.0;

  vtkNew<Mapper> mapper;
  mapper->SetInputConnection(head->GetOutputPort());
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.25 * voxel);
  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  medvistest::VolumeScene scene(mapper, property, 100, 100);
  vtkRenderer* renderer = scene.Renderer;
  vtkRenderWindow* window = scene.Window;
  renderer->SetBackground(0.0, 0.0, 0.0);
  medvistest::FrameHead(renderer);

  // Bounds: the measured errors (llvmpipe, step 1/4 voxel; see the class doc of the mapper)
  // and a quarter more, rounded up. Composite: the first visible sample lies within one step
  // of the reference's first visible point, everywhere. MIP and isosurfaces: a few pixels
  // (rays grazing a surface, plateaus of the maximum) find their hit on another layer.
  const double none = 1e9;
  const std::vector<Case> cases = {
    { "composite", [](Mapper* m, vtkVolumeProperty*) { m->SetBlendModeToComposite(); }, 1.5, 21.0,
      1.0, 1.0 + 1e-3, 0.0 },
    { "maximum intensity",
      [](Mapper* m, vtkVolumeProperty* p)
      {
        m->SetBlendModeToMaximumIntensity();
        medvistest::MakeGreyProperty(p, -1000.0, 2000.0, 1.0);
      },
      1.0, 7.0, 0.5, none, 0.0 },
    { "minimum intensity",
      [](Mapper* m, vtkVolumeProperty* p)
      {
        m->SetBlendModeToMinimumIntensity();
        medvistest::MakeGreyProperty(p, -1000.0, 2000.0, 1.0);
        vtkColorTransferFunction* color = p->GetRGBTransferFunction();
        color->RemoveAllPoints(); // white air: the minimum shows
        color->AddRGBPoint(-1000.0, 1.0, 1.0, 1.0);
        color->AddRGBPoint(2000.0, 0.0, 0.0, 0.0);
      },
      0.5, 2.0, 0.01, 0.01, 0.0 },
    { "additive",
      [](Mapper* m, vtkVolumeProperty* p)
      {
        m->SetBlendModeToAdditive();
        medvistest::MakeGreyProperty(p, -1000.0, 2000.0, 0.01);
      },
      0.5, 2.0, 0.01, 0.01, 0.0 },
    { "isosurface",
      [](Mapper* m, vtkVolumeProperty* p)
      {
        m->SetBlendModeToIsoSurface();
        medvistest::MakeHeadProperty(p);
        p->GetIsoSurfaceValues()->SetNumberOfContours(1);
        p->GetIsoSurfaceValues()->SetValue(0, 500.0);
      },
      2.5, 46.0, 0.1, none, 0.002 },
    { "slice",
      [&head](Mapper* m, vtkVolumeProperty* p)
      {
        m->SetBlendModeToSlice();
        medvistest::MakeGreyProperty(p, -1000.0, 2000.0, 1.0);
        vtkNew<vtkPlane> plane; // oblique, through the head's centre
        plane->SetOrigin(head->GetOutput()->GetCenter());
        plane->SetNormal(0.3, 1.0, 0.2); // facing the camera, obliquely
        p->SetSliceFunction(plane);
      },
      1.0, 12.0, 0.01, 0.01, 0.002 },
  };

  std::printf("| mode | colour RMSE / max (8-bit) | depth max / mean (window) | depth "
              "max / mean / median / 95%% (mm) | pixels both hit | only one hits |\n");
  for (const Case& c : cases)
  {
    medvistest::MakeHeadProperty(property);
    c.Setup(mapper, property);
    // The window path, for the colour image to match.
    mapper->RenderToImageOff();
    window->Render();
    vtkSmartPointer<vtkImageData> windowShot = medvistest::Capture(window);
    mapper->RenderToImageOn();
    window->Render();
    CHECK(mapper->GetLastRenderDrew());
    vtkNew<vtkImageData> color, depth;
    mapper->GetColorImage(color);
    mapper->GetDepthImage(depth);
    int dims[3];
    color->GetDimensions(dims);
    MEDVIS_CHECK_MSG(dims[0] == 100 && dims[1] == 100 && color->GetPointData()->GetScalars() &&
        color->GetPointData()->GetScalars()->GetNumberOfComponents() == 4 &&
        color->GetPointData()->GetScalars()->GetDataType() == VTK_UNSIGNED_CHAR,
      c.Name << ": colour image " << dims[0] << " x " << dims[1]);
    depth->GetDimensions(dims);
    MEDVIS_CHECK_MSG(dims[0] == 100 && dims[1] == 100 && depth->GetPointData()->GetScalars() &&
        depth->GetPointData()->GetScalars()->GetDataType() == VTK_FLOAT,
      c.Name << ": depth image " << dims[0] << " x " << dims[1]);
    if (!depth->GetPointData()->GetScalars() || !color->GetPointData()->GetScalars())
    {
      continue;
    }
    // Premultiplied over transparent black is the window's picture over a black background.
    const medvistest::ColorError same = medvistest::CompareColor(color, windowShot);
    MEDVIS_CHECK_MSG(same.Pixels == 100 * 100 && same.Max <= 1.0 && same.Lit > 1000,
      c.Name << ": colour image vs window, max " << same.Max << "/255, lit " << same.Lit);

    vtkNew<vtkMedVisReferenceRaycaster> reference;
    reference->SetRenderer(renderer);
    reference->SetVolume(scene.Volume);
    reference->SetSettingsFrom(mapper);
    reference->SetStepsPerVoxel(8);
    if (!reference->Render())
    {
      MEDVIS_CHECK_MSG(false, c.Name << ": the reference did not render");
      continue;
    }
    const medvistest::ColorError e = medvistest::CompareColor(color, reference->GetOutput());
    const medvistest::DepthError d =
      medvistest::CompareDepth(renderer, depth, reference->GetDepth());
    std::printf("| %s | %.2f / %.1f | %.2e / %.2e | %.3f / %.3f / %.3f / %.3f | %lld | %lld |\n",
      c.Name, e.Rmse, e.Max, d.MaxWindow, d.MeanWindow, d.MaxWorld, d.MeanWorld, d.MedianWorld,
      d.P95World, d.Both, d.OnlyOne);
    MEDVIS_CHECK_MSG(e.Pixels == 100 * 100 && e.Rmse <= c.RmseBound && e.Max <= c.MaxBound,
      c.Name << ": colour vs reference RMSE " << e.Rmse << " max " << e.Max);
    const double step = mapper->GetSampleDistance();
    MEDVIS_CHECK_MSG(d.Both > 1000 && d.P95World <= c.DepthP95 * step &&
        d.MaxWorld <= c.DepthMax * step && d.OnlyOne <= c.DepthOnlyOne * d.Both,
      c.Name << ": depth vs reference, mean " << d.MeanWorld << " mm over " << d.Both
             << " pixels, 95% within " << d.P95World << ", " << d.OnlyOne << " hit by one only");
  }

  // ClampDepthToBackface: rays that meet the box but show nothing get the depth of the box's far
  // face (computed here on the CPU from the image's bounds), the others keep theirs.
  {
    medvistest::MakeHeadProperty(property);
    mapper->SetBlendModeToComposite();
    mapper->RenderToImageOn();
    window->Render();
    vtkNew<vtkImageData> plain, clamped;
    mapper->GetDepthImage(plain);
    mapper->ClampDepthToBackfaceOn();
    window->Render();
    mapper->GetDepthImage(clamped);
    mapper->ClampDepthToBackfaceOff();
    double bounds[6];
    head->GetOutput()->GetBounds(bounds);
    vtkNew<vtkMatrix4x4> toNdc;
    toNdc->DeepCopy(
      renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0));
    long long kept = 0, clampedCount = 0, wrong = 0;
    double worst = 0.0;
    vtkDataArray* zp = plain->GetPointData()->GetScalars();
    vtkDataArray* zc = clamped->GetPointData()->GetScalars();
    for (int y = 0; y < 100 && zp && zc; ++y)
    {
      for (int x = 0; x < 100; ++x)
      {
        const vtkIdType i = y * 100 + x;
        double p0[3], p1[3];
        medvistest::Unproject(renderer, 100, 100, x, y, 0.0, p0);
        medvistest::Unproject(renderer, 100, 100, x, y, 1.0, p1);
        // Slab test for the far face of the bounds along p0 -> p1 (s in [0, 1]).
        double sNear = 0.0, sFar = 1.0;
        for (int a = 0; a < 3; ++a)
        {
          const double d = p1[a] - p0[a];
          double s0 = (bounds[2 * a] - p0[a]) / d, s1 = (bounds[2 * a + 1] - p0[a]) / d;
          if (s0 > s1)
          {
            std::swap(s0, s1);
          }
          sNear = std::max(sNear, s0);
          sFar = std::min(sFar, s1);
        }
        const double zPlain = zp->GetComponent(i, 0), zClamped = zc->GetComponent(i, 0);
        if (zPlain < 1.0)
        {
          kept += zClamped == zPlain ? 1 : 0;
          wrong += zClamped == zPlain ? 0 : 1;
          continue;
        }
        if (!(sFar > sNear + 1e-3)) // misses the box (or grazes it): 1 stays
        {
          wrong += zClamped == 1.0 || sFar > sNear - 1e-3 ? 0 : 1;
          continue;
        }
        double exit[4] = { p0[0] + sFar * (p1[0] - p0[0]), p0[1] + sFar * (p1[1] - p0[1]),
          p0[2] + sFar * (p1[2] - p0[2]), 1.0 };
        double ndc[4];
        toNdc->MultiplyPoint(exit, ndc);
        const double expected = 0.5 * ndc[2] / ndc[3] + 0.5;
        worst = std::max(worst, std::abs(zClamped - expected));
        ++clampedCount;
      }
    }
    std::printf("ClampDepthToBackface: %lld depths kept, %lld clamped to the far face (worst "
                "%.2e), %lld wrong\n",
      kept, clampedCount, worst, wrong);
    CHECK(kept > 1000 && clampedCount > 500 && wrong == 0 && worst < 1e-4);
    mapper->RenderToImageOff();
  }

  // The window is untouched while RenderToImage is on: its picture is the scene without the
  // volume, to the bit; an opaque box in front of the head still occludes the images.
  medvistest::MakeHeadProperty(property);
  mapper->SetBlendModeToComposite();
  vtkSmartPointer<vtkActor> actor = medvistest::AddOccluderBox(renderer);
  renderer->SetBackground(0.1, 0.2, 0.4);
  renderer->ResetCameraClippingRange();
  scene.Volume->VisibilityOff();
  window->Render();
  vtkSmartPointer<vtkImageData> withoutVolume = medvistest::Capture(window);
  scene.Volume->VisibilityOn();
  mapper->RenderToImageOn();
  window->Render();
  vtkSmartPointer<vtkImageData> untouched = medvistest::Capture(window);
  MEDVIS_CHECK_MSG(medvistest::MaxDifference(withoutVolume, untouched) == 0.0,
    "RenderToImage changed the window's picture by "
      << 255.0 * medvistest::MaxDifference(withoutVolume, untouched) << "/255");
  vtkNew<vtkImageData> color, depth;
  mapper->GetColorImage(color);
  mapper->GetDepthImage(depth);
  mapper->RenderToImageOff();
  window->Render();
  vtkSmartPointer<vtkImageData> drawn = medvistest::Capture(window);
  CHECK(medvistest::MaxDifference(withoutVolume, drawn) > 0.0); // the volume shows without it
  // Where the box covers the view (its colour in the picture without the volume), the images
  // show nothing; elsewhere the head still shows.
  long long boxPixels = 0, leaked = 0, headPixels = 0;
  vtkDataArray* rgba = color->GetPointData()->GetScalars();
  vtkDataArray* z = depth->GetPointData()->GetScalars();
  for (int y = 0; y < 100 && rgba && z; ++y)
  {
    for (int x = 0; x < 100; ++x)
    {
      const vtkIdType i = y * 100 + x;
      const bool box = medvistest::Pixel(withoutVolume, x, y, 1) > 0.5;
      const bool shows = rgba->GetComponent(i, 3) > 0.0 || z->GetComponent(i, 0) < 1.0;
      boxPixels += box ? 1 : 0;
      leaked += box && shows ? 1 : 0;
      headPixels += !box && shows ? 1 : 0;
    }
  }
  std::printf("occlusion: %lld box pixels, %lld of them show the volume; %lld head pixels\n",
    boxPixels, leaked, headPixels);
  CHECK(boxPixels > 200 && leaked == 0 && headPixels > 1000);

  // The depth image's scalar types: the same depth, scaled and rounded.
  renderer->RemoveActor(actor);
  mapper->RenderToImageOn();
  vtkNew<vtkImageData> asFloat, asShort, asChar;
  window->Render();
  mapper->GetDepthImage(asFloat);
  mapper->SetDepthImageScalarTypeToUnsignedShort();
  window->Render();
  mapper->GetDepthImage(asShort);
  mapper->SetDepthImageScalarTypeToUnsignedChar();
  window->Render();
  mapper->GetDepthImage(asChar);
  mapper->SetDepthImageScalarTypeToFloat();
  vtkDataArray* f = asFloat->GetPointData()->GetScalars();
  vtkDataArray* s = asShort->GetPointData()->GetScalars();
  vtkDataArray* u = asChar->GetPointData()->GetScalars();
  CHECK(
    f && s && u && s->GetDataType() == VTK_UNSIGNED_SHORT && u->GetDataType() == VTK_UNSIGNED_CHAR);
  double worstShort = 0.0, worstChar = 0.0;
  for (vtkIdType i = 0; f && s && u && i < f->GetNumberOfTuples(); ++i)
  {
    worstShort =
      std::max(worstShort, std::abs(s->GetComponent(i, 0) / 65535.0 - f->GetComponent(i, 0)));
    worstChar =
      std::max(worstChar, std::abs(u->GetComponent(i, 0) / 255.0 - f->GetComponent(i, 0)));
  }
  MEDVIS_CHECK_MSG(worstShort <= 0.5 / 65535.0 + 1e-7 && worstChar <= 0.5 / 255.0 + 1e-7,
    "depth types: " << worstShort * 65535.0 << " / " << worstChar * 255.0 << " steps off");
  // The target is the mapper's: counted and released with the rest.
  CHECK(mapper->GetViewportBufferBytes() >= 100 * 100 * 8);
  window->Render();
  mapper->ReleaseGraphicsResources(window);
  CHECK(mapper->GetNumberOfGraphicsResources() == 0 && mapper->GetGPUMemoryBytes() == 0);
  mapper->RenderToImageOff();
  window->Render();
  CHECK(mapper->GetLastRenderDrew());
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
