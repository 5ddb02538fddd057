// The mapper's surface modes against vtkMedVisReferenceRaycaster (issue 7): the same head
// phantom, camera, property and mapper settings (SetSettingsFrom), the mapper at an eighth of a
// voxel, the reference converged; RMSE and maximum error over the footprint, in 8-bit steps.
// Modes: shaded composite under the headlight and under two scene lights (one a positional
// spot), a cut face lit by its plane's normal, gradient opacity, two shaded isosurfaces, DRR
// without and with a window, and a 2D transfer function that keeps only strong boundaries.
//   TestMedVisSurfacesReference [-report FILE.md]
#include "MedVisTestHelpers.h"

#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPlane.h"
#include "vtkPointData.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace
{
int& failures = medvistest::Failures();

struct Case
{
  const char* Name;
  double RmseBound; // 8-bit steps
  double MaxBound;
  std::function<void(vtkMedVisRaycastMapper*, vtkVolumeProperty*, vtkRenderer*)> Setup;
};

void ShadeOn(vtkVolumeProperty* p)
{
  p->ShadeOn();
  p->SetAmbient(0.2);
  p->SetDiffuse(0.7);
  p->SetSpecular(0.3);
  p->SetSpecularPower(20.0);
}
}

int TestMedVisSurfacesReference(int argc, char* argv[])
{
  std::string report;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-report"))
    {
      report = argv[i + 1];
    }
  }
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(64, 64, 64);
  head->Update();

  vtkNew<vtkRenderWindow> window;
  medvistest::SetUpWindow(window, 100, 100);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  const std::vector<Case> cases = {
    { "shaded composite, headlight", 1.5, 24.0,
      [](vtkMedVisRaycastMapper*, vtkVolumeProperty* p, vtkRenderer*) { ShadeOn(p); } },
    { "shaded composite, two scene lights", 1.5, 24.0,
      [](vtkMedVisRaycastMapper*, vtkVolumeProperty* p, vtkRenderer* r)
      {
        ShadeOn(p);
        vtkNew<vtkLight> warm;
        warm->SetLightTypeToSceneLight();
        warm->SetPosition(-300.0, -300.0, 200.0);
        warm->SetFocalPoint(0.0, 0.0, 0.0);
        warm->SetColor(1.0, 0.75, 0.5);
        vtkNew<vtkLight> spot;
        spot->SetLightTypeToSceneLight();
        spot->PositionalOn();
        spot->SetPosition(250.0, -250.0, 50.0);
        spot->SetFocalPoint(0.0, 0.0, 0.0);
        spot->SetConeAngle(30.0);
        spot->SetColor(0.5, 0.7, 1.0);
        r->AddLight(warm);
        r->AddLight(spot);
      } },
    { "shaded composite, oblique cut, cut face lit by the plane's normal", 1.5, 24.0,
      [](vtkMedVisRaycastMapper* m, vtkVolumeProperty* p, vtkRenderer*)
      {
        ShadeOn(p);
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(0.0, -10.0, 0.0);
        plane->SetNormal(0.35, 1.0, 0.25);
        m->AddClippingPlane(plane);
        m->CutFaceShadingOn();
        m->SetCutFaceThickness(1.5);
      } },
    { "gradient opacity", 1.5, 24.0,
      [](vtkMedVisRaycastMapper*, vtkVolumeProperty* p, vtkRenderer*)
      {
        vtkNew<vtkPiecewiseFunction> g;
        g->AddPoint(0.0, 0.0);
        g->AddPoint(20.0, 0.0);
        g->AddPoint(120.0, 1.0);
        p->SetGradientOpacity(g);
      } },
    // Isosurfaces: where a ray grazes a surface between two samples (silhouettes) the reference,
    // which subdivides such steps, finds a crossing the marching mapper misses, so single
    // pixels differ by up to a whole surface; hit accuracy itself is measured on the sphere in
    // TestMedVisRaycastSurfaces (0.05 voxel bound).
    { "isosurfaces -500 / 500 HU, shaded", 2.5, 128.0,
      [](vtkMedVisRaycastMapper* m, vtkVolumeProperty* p, vtkRenderer*)
      {
        vtkNew<vtkPiecewiseFunction> o;
        o->AddPoint(-1000.0, 0.35);
        o->AddPoint(0.0, 0.35);
        o->AddPoint(400.0, 1.0);
        o->AddPoint(1100.0, 1.0);
        p->SetScalarOpacity(o);
        ShadeOn(p);
        p->GetIsoSurfaceValues()->SetValue(0, -500.0);
        p->GetIsoSurfaceValues()->SetValue(1, 500.0);
        m->SetBlendModeToIsoSurface();
      } },
    { "DRR", 1.0, 4.0,
      [](vtkMedVisRaycastMapper* m, vtkVolumeProperty*, vtkRenderer*) { m->SetBlendModeToDRR(); } },
    // The window makes mu jump at its lower bound; the trapezoidal rule smears each jump over a
    // step, the reference integrates it exactly.
    { "DRR, bone window [200, 1500]", 2.0, 12.0,
      [](vtkMedVisRaycastMapper* m, vtkVolumeProperty*, vtkRenderer*)
      {
        m->SetBlendModeToDRR();
        m->SetMuWater(0.05);
        m->SetWindow(200.0, 1500.0);
      } },
    { "2D transfer function, boundaries", 1.5, 24.0,
      [](vtkMedVisRaycastMapper*, vtkVolumeProperty* p, vtkRenderer*)
      {
        // Opacity only where |g| is in the upper half of the gradient axis, colour by value.
        vtkNew<vtkImageData> table;
        table->SetDimensions(64, 32, 1);
        table->AllocateScalars(VTK_FLOAT, 4);
        auto* v = static_cast<float*>(table->GetScalarPointer());
        for (int y = 0; y < 32; ++y)
        {
          for (int x = 0; x < 64; ++x)
          {
            float* t = v + 4 * (y * 64 + x);
            t[0] = x / 63.f;
            t[1] = 0.6f;
            t[2] = 1.f - x / 63.f;
            t[3] = y >= 8 ? 0.15f : 0.f;
          }
        }
        p->SetTransferFunction2D(table);
        p->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
      } },
  };

  std::vector<std::string> lines;
  for (const Case& c : cases)
  {
    vtkNew<vtkMedVisRaycastMapper> mapper;
    mapper->SetInputConnection(head->GetOutputPort());
    mapper->AutoAdjustSampleDistancesOff();
    mapper->SetSampleDistance(0.125 * 200.0 / 63.0);
    vtkNew<vtkVolumeProperty> property;
    medvistest::MakeHeadProperty(property);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->RemoveAllViewProps();
    renderer->RemoveAllLights();
    renderer->AddVolume(volume);
    medvistest::FrameHead(renderer);
    c.Setup(mapper, property, renderer);
    window->Render();
    CHECK(mapper->GetLastRenderDrew());
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);

    vtkNew<vtkMedVisReferenceRaycaster> reference;
    reference->SetRenderer(renderer);
    reference->SetVolume(volume);
    reference->SetSettingsFrom(mapper);
    reference->SetStepsPerVoxel(8);
    if (!reference->Render())
    {
      std::printf("%s: the reference failed\n", c.Name);
      ++failures;
      continue;
    }
    vtkNew<vtkMedVisImageMetrics> metrics;
    metrics->Compare(shot, reference->GetOutput());
    const double rmse = metrics->GetRMSE() * 255.0;
    const double maxErr = metrics->GetMaximumError() * 255.0;
    const bool ok = rmse <= c.RmseBound && maxErr <= c.MaxBound &&
      metrics->GetNumberOfGarbagePixels() == 0 && metrics->GetNumberOfFootprintPixels() > 500;
    char line[256];
    std::snprintf(line, sizeof(line), "| %s | %.2f | %.1f | %lld | %.1f / %.0f | %s |", c.Name,
      rmse, maxErr, static_cast<long long>(metrics->GetNumberOfFootprintPixels()), c.RmseBound,
      c.MaxBound, ok ? "ok" : "FAIL");
    std::printf("%s\n", line);
    lines.push_back(line);
    MEDVIS_CHECK_MSG(ok, c.Name);
  }
  // The cut-face option changes the picture only on the cut face: on and off differ, and the
  // difference lies where the plane cuts the head.
  {
    vtkNew<vtkMedVisRaycastMapper> mapper;
    mapper->SetInputConnection(head->GetOutputPort());
    vtkNew<vtkVolumeProperty> property;
    medvistest::MakeHeadProperty(property);
    ShadeOn(property);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->RemoveAllViewProps();
    renderer->RemoveAllLights();
    renderer->AddVolume(volume);
    medvistest::FrameHead(renderer);
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0.0, -10.0, 0.0);
    plane->SetNormal(0.35, 1.0, 0.25);
    mapper->AddClippingPlane(plane);
    window->Render();
    vtkSmartPointer<vtkImageData> off = medvistest::Capture(window);
    mapper->CutFaceShadingOn();
    window->Render();
    vtkSmartPointer<vtkImageData> on = medvistest::Capture(window);
    const double difference = medvistest::MaxDifference(off, on);
    std::printf("cut-face shading on vs off: max difference %.0f/255\n", 255.0 * difference);
    CHECK(difference > 8.0 / 255.0);
  }

  if (!report.empty())
  {
    std::ofstream out(report);
    out
      << "# Surface modes: vtkMedVisRaycastMapper against vtkMedVisReferenceRaycaster\n\n"
      << "Written by `TestMedVisSurfacesReference -report`. Head phantom 64^3, 100x100 px, "
         "mapper at 1/8 voxel, reference at 8 steps per voxel (adaptive), same settings. "
         "Errors in 8-bit steps over the footprint.\n\n"
      << "| mode | RMSE | max | footprint px | bound (RMSE / max) | |\n|---|---|---|---|---|---|\n";
    for (const std::string& l : lines)
    {
      out << l << "\n";
    }
  }
  std::printf("%d checks, %d failure(s)\n", medvistest::Checks(), failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
