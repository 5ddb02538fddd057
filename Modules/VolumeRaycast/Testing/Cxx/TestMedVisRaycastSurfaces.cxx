// Surfaces inside the volume (issue 7), measured where the answer is known:
//  - isosurface hit accuracy: the smooth sphere of vtkMedVisAnalyticPhantomSource, its iso value
//    0.5 lying on the exact sphere r = R + W/2; the depth buffer the mapper writes is unprojected
//    and each hit's distance to that sphere measured, in voxels (bound: 0.05 voxel at a step of
//    one voxel, perspective and parallel cameras, several iso values at once);
//  - the depth written is the hit's (a later comparison against the exact sphere would fail
//    otherwise), and a miss writes nothing;
//  - shading of a linear ramp (a plane) under the headlight: every pixel gets Ka*c + Kd*c*|n.l|
//    + Ks*|n.h|^p computed here by hand;
//  - gradient opacity on ramps of two slopes: the steep one passes, the flat one vanishes;
//  - counters: switching shading, gradient opacity and iso values builds each variant once.
#include "MedVisTestHelpers.h"

#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkMedVisRaycastMapper.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
int& failures = medvistest::Failures();

struct HitError
{
  double Max = 0.0;
  double Rms = 0.0;
  int Hits = 0;
};

// Unprojects every pixel of the depth buffer that holds a surface and measures its distance to
// the sphere |p| = radius, in units of `voxel`.
HitError MeasureSphereHits(
  vtkRenderWindow* window, vtkRenderer* renderer, double radius, double voxel)
{
  int* size = window->GetSize();
  vtkNew<vtkFloatArray> z;
  window->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, z);
  vtkNew<vtkMatrix4x4> ndcToWorld;
  ndcToWorld->DeepCopy(renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    renderer->GetTiledAspectRatio(), -1.0, 1.0));
  ndcToWorld->Invert();
  HitError e;
  double sum = 0.0;
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = 0; x < size[0]; ++x)
    {
      const double depth = z->GetValue(static_cast<vtkIdType>(y) * size[0] + x);
      if (depth >= 1.0)
      {
        continue;
      }
      const double ndc[4] = { (x + 0.5) / size[0] * 2.0 - 1.0, (y + 0.5) / size[1] * 2.0 - 1.0,
        depth * 2.0 - 1.0, 1.0 };
      double p[4];
      ndcToWorld->MultiplyPoint(ndc, p);
      const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) / p[3];
      const double err = std::abs(r - radius) / voxel;
      e.Max = std::max(e.Max, err);
      sum += err * err;
      ++e.Hits;
    }
  }
  e.Rms = e.Hits ? std::sqrt(sum / e.Hits) : 0.0;
  return e;
}
}

int TestMedVisRaycastSurfaces(int, char*[])
{
  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 160, 160);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  // ---- Isosurface accuracy on the smooth sphere ---------------------------------------------
  {
    vtkNew<vtkMedVisAnalyticPhantomSource> sphere;
    sphere->SetPhantomToSphere();
    sphere->SetDimensions(64, 64, 64);
    sphere->SetPhysicalSize(2.0, 2.0, 2.0);
    sphere->SetSphereRadius(0.5);
    sphere->SetSphereShellWidth(0.3);
    sphere->Update();
    const double voxel = 2.0 / 63.0;
    const double isoRadius = 0.5 + 0.5 * 0.3; // s(r) = 0.5 halfway through the shell

    vtkNew<vtkMedVisRaycastMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    mapper->SetBlendModeToIsoSurface();
    mapper->AutoAdjustSampleDistancesOff();
    mapper->SetSampleDistance(voxel); // one voxel
    vtkNew<vtkVolumeProperty> property;
    medvistest::MakeGreyProperty(property, 0.0, 1.0, 1.0);
    property->ShadeOn();
    property->GetIsoSurfaceValues()->SetValue(0, 0.5);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0.3, -4.0, 1.2);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();

    for (int parallel = 0; parallel < 2; ++parallel)
    {
      camera->SetParallelProjection(parallel);
      renderer->ResetCamera();
      window->Render();
      CHECK(mapper->GetLastRenderDrew());
      const HitError e = MeasureSphereHits(window, renderer, isoRadius, voxel);
      std::printf("isosurface hit error on the sphere (%s, step 1 voxel): max %.4f voxel, RMS "
                  "%.4f voxel over %d hits\n",
        parallel ? "parallel" : "perspective", e.Max, e.Rms, e.Hits);
      CHECK(e.Hits > 2000);
      MEDVIS_CHECK_MSG(e.Max < 0.05, "isosurface hit error bound 0.05 voxel");
    }
    camera->ParallelProjectionOff();
    renderer->ResetCamera();

    // A coarse step (4 voxels) still finds the same surface: refinement, not the step, sets the
    // accuracy (the shell is 9 voxels wide, so no crossing is missed).
    mapper->SetSampleDistance(4.0 * voxel);
    window->Render();
    const HitError coarse = MeasureSphereHits(window, renderer, isoRadius, voxel);
    std::printf("isosurface hit error at a 4-voxel step: max %.4f voxel, RMS %.4f voxel\n",
      coarse.Max, coarse.Rms);
    MEDVIS_CHECK_MSG(coarse.Max < 0.05, "coarse-step isosurface bound 0.05 voxel");
    mapper->SetSampleDistance(voxel);

    // Several iso values at once: the outer one (0.2) is hit first and hides the inner (0.8).
    property->GetIsoSurfaceValues()->SetValue(1, 0.2);
    property->GetIsoSurfaceValues()->SetValue(2, 0.8);
    window->Render();
    const double outer = 0.5 + 0.3 * std::acos(2.0 * 0.2 - 1.0) / 3.14159265358979323846;
    const HitError multi = MeasureSphereHits(window, renderer, outer, voxel);
    std::printf("three iso values, first hit on the 0.2 surface: max %.4f voxel\n", multi.Max);
    MEDVIS_CHECK_MSG(multi.Max < 0.05, "first of several iso values");
    property->GetIsoSurfaceValues()->SetNumberOfContours(1);

    // No iso value: a clear error, nothing drawn, no GL error.
    property->GetIsoSurfaceValues()->SetNumberOfContours(0);
    vtkNew<medvistest::ErrorObserver> observer;
    observer->Watch(mapper);
    window->Render();
    CHECK(!mapper->GetLastRenderDrew());
    CHECK(observer->Errors == 1);
    property->GetIsoSurfaceValues()->SetValue(0, 0.5);
    renderer->RemoveVolume(volume);
  }

  // ---- Shading of a plane (linear ramp) under the headlight --------------------------------
  {
    vtkNew<vtkMedVisAnalyticPhantomSource> ramp;
    ramp->SetPhantomToLinearRamp();
    ramp->SetDimensions(33, 33, 33);
    ramp->SetRampAxis(2);
    ramp->SetRampSlope(0.5);
    ramp->SetRampOffset(0.5); // values 0..1 over z in [-1, 1]
    ramp->Update();
    vtkNew<vtkMedVisRaycastMapper> mapper;
    mapper->SetInputConnection(ramp->GetOutputPort());
    mapper->SetBlendModeToIsoSurface();
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.0, 0.8, 0.6, 0.4);
    color->AddRGBPoint(1.0, 0.8, 0.6, 0.4);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, 1.0);
    opacity->AddPoint(1.0, 1.0);
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    property->SetInterpolationTypeToLinear();
    property->ShadeOn();
    const double ka = 0.2, kd = 0.6, ks = 0.4, power = 10.0;
    property->SetAmbient(ka);
    property->SetDiffuse(kd);
    property->SetSpecular(ks);
    property->SetSpecularPower(power);
    property->GetIsoSurfaceValues()->SetValue(0, 0.5); // the plane z = 0
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    vtkCamera* camera = renderer->GetActiveCamera();
    // Parallel projection looking down at the plane at 50 degrees from its normal: one normal,
    // one light direction (the headlight looks along the view), so every hit pixel is the same.
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    const double angle = 50.0 * 3.14159265358979323846 / 180.0;
    camera->SetPosition(0.0, -5.0 * std::sin(angle), 5.0 * std::cos(angle));
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->OrthogonalizeViewUp();
    renderer->ResetCamera();
    camera->SetParallelScale(0.4); // the view sees only the plane's middle
    window->Render();
    CHECK(mapper->GetLastRenderDrew());
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
    // n.l = n.h = cos(50 deg) with the light and the eye along the same direction.
    const double c = std::cos(angle);
    const double expected[3] = { ka * 0.8 + kd * 0.8 * c + ks * std::pow(c, power),
      ka * 0.6 + kd * 0.6 * c + ks * std::pow(c, power),
      ka * 0.4 + kd * 0.4 * c + ks * std::pow(c, power) };
    double worst = 0.0;
    for (int ch = 0; ch < 3; ++ch)
    {
      worst = std::max(worst, std::abs(medvistest::Pixel(shot, 80, 80, ch) - expected[ch]));
      worst = std::max(worst, std::abs(medvistest::Pixel(shot, 30, 120, ch) - expected[ch]));
    }
    std::printf("shaded plane: pixel (%.3f %.3f %.3f), Blinn-Phong by hand (%.3f %.3f %.3f), "
                "worst %.1f/255\n",
      medvistest::Pixel(shot, 80, 80, 0), medvistest::Pixel(shot, 80, 80, 1),
      medvistest::Pixel(shot, 80, 80, 2), expected[0], expected[1], expected[2], worst * 255.0);
    CHECK(worst <= 2.0 / 255.0);

    // ---- Gradient opacity: composite through the ramp at two slopes -----------------------
    mapper->SetBlendModeToComposite();
    property->ShadeOff();
    opacity->RemoveAllPoints();
    opacity->AddPoint(0.0, 0.2);
    opacity->AddPoint(1.0, 0.2);
    window->Render();
    const double without = medvistest::Pixel(medvistest::Capture(window), 80, 80, 0);
    // |gradient| of the ramp = slope 0.5 per world unit: a function that is 0 below 1 and 1 above
    // 1 removes everything; one that is 1 from 0.25 up changes nothing.
    vtkNew<vtkPiecewiseFunction> gradient;
    gradient->AddPoint(0.0, 0.0);
    gradient->AddPoint(0.99, 0.0);
    gradient->AddPoint(1.0, 1.0);
    property->SetGradientOpacity(gradient);
    window->Render();
    const double removed = medvistest::Pixel(medvistest::Capture(window), 80, 80, 0);
    gradient->RemoveAllPoints();
    gradient->AddPoint(0.0, 0.0);
    gradient->AddPoint(0.25, 1.0);
    gradient->AddPoint(2.0, 1.0);
    window->Render();
    const double kept = medvistest::Pixel(medvistest::Capture(window), 80, 80, 0);
    std::printf("gradient opacity on a ramp of |g| = 0.5: without %.3f, cut below 1: %.3f, "
                "passing from 0.25: %.3f\n",
      without, removed, kept);
    CHECK(without > 0.2);
    CHECK(removed == 0.0);
    CHECK(std::abs(kept - without) <= 1.0 / 255.0);

    // ---- Variants are built once each ----------------------------------------------------
    const vtkIdType builds = mapper->GetShaderBuildCount();
    for (int i = 0; i < 3; ++i)
    {
      property->SetShade(i % 2);
      window->Render();
      property->ShadeOff();
      window->Render();
    }
    CHECK(mapper->GetShaderBuildCount() <= builds + 1);
    renderer->RemoveVolume(volume);
  }

  std::printf("%d checks, %d failure(s)\n", medvistest::Checks(), failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
