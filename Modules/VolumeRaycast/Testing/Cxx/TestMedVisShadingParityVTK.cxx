// VTK's vtkGPUVolumeRayCastMapper with shading on beside vtkMedVisReferenceRaycaster on the head
// phantom: validates that the reference follows VTK 9.1's lighting model (its default headlight).
// The RMSE is informational (VTK's own sampling and 8-bit tables set a floor, shown by the same
// scene unshaded); what is asserted is only that the comparison ran on a non-empty picture and
// that shading moved VTK's picture and the reference the same way (the shaded RMSE stays within
// 1.5 8-bit steps of the unshaded one on VTK 9.1, 2.5 on VTK 9.4+: VTK 9.5's GPU mapper shades
// differently, see the bound below).
//
//   TestMedVisShadingParityVTK [-report FILE.md]
#include "MedVisIsoSurfaceMetrics.h"
#include "MedVisTestHelpers.h"

#include "vtkActor.h"
#include "vtkContourValues.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPolyDataMapper.h"
#include "vtkSphereSource.h"
#include "vtkVersionMacros.h"

#include <cstdio>
#include <cstring>
#include <fstream>

int TestMedVisShadingParityVTK(int argc, char* argv[])
{
  std::string reportFile;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-report"))
      reportFile = argv[i + 1];
  }
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(100, 100);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(64, 64, 64);
  head->Update();
  double spacing[3];
  head->GetOutput()->GetSpacing(spacing);
  const double step = 0.125 * std::min(spacing[0], std::min(spacing[1], spacing[2]));

  vtkNew<vtkVolumeProperty> property;
  medvistest::MakeHeadProperty(property);
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(head->GetOutput());
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(static_cast<float>(step));
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  medvistest::FrameHead(renderer);

  struct Row
  {
    std::string Name;
    double RMSE, Max;
    int Pixels;
  };
  std::vector<Row> rows;
  std::string isoLines;
  struct Case
  {
    const char* Name;
    int Blend;
    bool Shade;
    double Ambient, Diffuse, Specular, Power;
  };
  const Case cases[] = { { "composite, unshaded", vtkVolumeMapper::COMPOSITE_BLEND, false, 0, 0, 0,
                           1 },
    { "composite, shaded (VTK defaults Ka .1 Kd .7 Ks .2 p 10)", vtkVolumeMapper::COMPOSITE_BLEND,
      true, 0.1, 0.7, 0.2, 10 },
    { "composite, shaded (Ka .3 Kd .6 Ks .5 p 20)", vtkVolumeMapper::COMPOSITE_BLEND, true, 0.3,
      0.6, 0.5, 20 },
    { "isosurface skin -300 + bone 500, shaded", vtkVolumeMapper::ISOSURFACE_BLEND, true, 0.1, 0.7,
      0.2, 10 } };
  property->GetIsoSurfaceValues()->SetNumberOfContours(2);
  property->GetIsoSurfaceValues()->SetValue(0, -300);
  property->GetIsoSurfaceValues()->SetValue(1, 500);
  for (const Case& c : cases)
  {
    mapper->SetBlendMode(c.Blend);
    property->SetShade(c.Shade);
    property->SetAmbient(c.Ambient);
    property->SetDiffuse(c.Diffuse);
    property->SetSpecular(c.Specular);
    property->SetSpecularPower(c.Power);
    window->Render();
    vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
    vtkNew<vtkMedVisReferenceRaycaster> reference;
    reference->SetRenderer(renderer); // its lights now hold VTK's automatic headlight
    reference->SetVolume(volume);
    reference->SetStepsPerVoxel(8);
    if (!reference->Render())
    {
      std::cerr << "ERROR: the reference failed\n";
      return EXIT_FAILURE;
    }
    vtkNew<vtkMedVisImageMetrics> metrics;
    metrics->Compare(shot, reference->GetOutput());
    rows.push_back({ c.Name, metrics->GetRMSE() * 255.0, metrics->GetMaximumError() * 255.0,
      static_cast<int>(metrics->GetNumberOfFootprintPixels()) });
    std::printf("VTK GPU vs reference, head 64^3, %-55s rmse %6.2f max %6.1f (8-bit steps), %d "
                "footprint pixels, reference %.2f s\n",
      c.Name, rows.back().RMSE, rows.back().Max, rows.back().Pixels, reference->GetRenderTime());
    std::fflush(stdout);
    MEDVIS_CHECK_MSG(rows.back().Pixels > 2000, c.Name << ": the picture is nearly empty");
  }
  // VTK's isosurface on the analytic sphere: what its depth buffer says about the hit positions
  // (informational; the same measurement the isosurface accuracy figure uses).
  {
    vtkNew<vtkMedVisAnalyticPhantomSource> sphere;
    sphere->SetPhantomToSphere();
    sphere->SetDimensions(41, 41, 41);
    sphere->SetPhysicalSize(40, 40, 40);
    sphere->SetCenter(20, 20, 20);
    sphere->SetSphereRadius(10);
    sphere->SetSphereShellWidth(8);
    sphere->Update();
    vtkNew<vtkGPUVolumeRayCastMapper> isoMapper;
    isoMapper->SetInputData(sphere->GetOutput());
    isoMapper->SetBlendModeToIsoSurface();
    vtkNew<vtkVolumeProperty> isoProperty;
    vtkNew<vtkColorTransferFunction> white;
    white->AddRGBPoint(0, 1, 1, 1);
    white->AddRGBPoint(1, 1, 1, 1);
    vtkNew<vtkPiecewiseFunction> opaque;
    opaque->AddPoint(0, 1);
    opaque->AddPoint(1, 1);
    isoProperty->SetColor(white);
    isoProperty->SetScalarOpacity(opaque);
    isoProperty->SetInterpolationTypeToLinear();
    isoProperty->GetIsoSurfaceValues()->SetValue(0, 0.5);
    vtkNew<vtkVolume> isoVolume;
    isoVolume->SetMapper(isoMapper);
    isoVolume->SetProperty(isoProperty);
    renderer->RemoveAllViewProps();
    renderer->AddVolume(isoVolume);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(20, 20, 20);
    camera->SetPosition(20 + 150 * 0.3 / 1.118, 20 + 150 * 0.4 / 1.118, 20 + 150 * 1.0 / 1.118);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(18);
    camera->SetClippingRange(70, 230);
    for (double step : { 1.0, 0.25 })
    {
      isoMapper->AutoAdjustSampleDistancesOff();
      isoMapper->SetSampleDistance(static_cast<float>(step));
      window->Render();
      vtkSmartPointer<vtkImageData> depth = medvistest::CaptureDepth(window);
      const double center[3] = { 20, 20, 20 };
      const medvistest::SphereHitErrors e = medvistest::MeasureSphereHits(
        depth, camera, center, medvistest::SphereIsoRadius(0.5, 1.0, 10.0, 8.0), 1.0);
      char what[128];
      std::snprintf(what, sizeof(what),
        "VTK GPU iso 0.5 on the sphere, step %.2f voxel (its depth buffer)", step);
      if (e.Hits == 0)
      {
        // VTK 9.1 keeps the isosurface depth to itself: nothing reaches the window's z-buffer.
        std::printf(
          "%s: no isosurface depth in the z-buffer (%d pixels would hit)\n", what, e.Missing);
      }
      else
      {
        e.Print(what);
      }
      if (!reportFile.empty())
      {
        char line[256];
        if (e.Hits == 0)
          std::snprintf(line, sizeof(line),
            "- %s: VTK 9.1 writes no isosurface depth into the z-buffer (%d pixels would hit)\n",
            what, e.Missing);
        else
          std::snprintf(line, sizeof(line),
            "- %s: %d hits, radial error max %.4f rms %.4f voxel, %d missing, %d extra\n", what,
            e.Hits, e.MaxRadial, e.RMSRadial, e.Missing, e.Extra);
        isoLines += line;
      }
    }
    // The measuring chain itself (CaptureDepth + MeasureSphereHits) on a real z-buffer: a finely
    // tessellated opaque sphere of the same radius must measure as the sphere.
    vtkNew<vtkSphereSource> ball;
    ball->SetCenter(20, 20, 20);
    ball->SetRadius(medvistest::SphereIsoRadius(0.5, 1.0, 10.0, 8.0));
    ball->SetThetaResolution(512);
    ball->SetPhiResolution(512);
    vtkNew<vtkPolyDataMapper> ballMapper;
    ballMapper->SetInputConnection(ball->GetOutputPort());
    vtkNew<vtkActor> ballActor;
    ballActor->SetMapper(ballMapper);
    renderer->RemoveAllViewProps();
    renderer->AddActor(ballActor);
    window->Render();
    const double center[3] = { 20, 20, 20 };
    const medvistest::SphereHitErrors mesh = medvistest::MeasureSphereHits(
      medvistest::CaptureDepth(window), camera, center, ball->GetRadius(), 1.0);
    mesh.Print("tessellated sphere through the z-buffer (checks the measuring chain)");
    MEDVIS_CHECK_MSG(
      mesh.Hits > 2000 && mesh.MaxRadial < 0.01 && mesh.Missing == 0 && mesh.Extra == 0,
      "the depth measuring chain is off: " << mesh.Hits << " hits, max radial " << mesh.MaxRadial);
    if (!reportFile.empty())
    {
      char line[256];
      std::snprintf(line, sizeof(line),
        "- the measuring chain on a real z-buffer (polygonal sphere, 512x512 facets): %d hits, "
        "radial max %.4f rms %.4f voxel\n",
        mesh.Hits, mesh.MaxRadial, mesh.RMSRadial);
      isoLines += line;
    }
    renderer->RemoveAllViewProps();
  }
  window->Finalize();
  // Shading must not open a gap between VTK and the reference much beyond VTK's own floor. The
  // gap is VTK's to open: VTK 9.5's GPU mapper shades differently from 9.1's, while our
  // reference (and our mapper) draw these scenes identically on both (bench/results/
  // shading-vtk-versions.md, bench/shading_vtk_versions.py: VTK's shaded pictures moved by RMSE
  // 2.1 / 2.6 between the versions, its unshaded one, the reference's and ours by 0). This
  // test's rows: unshaded 1.00 on both, shaded 0.92 / 0.98 on 9.1 and 2.42 / 2.83 on 9.5, i.e.
  // gaps of -0.08 / -0.02 and 1.42 / 1.83 steps; the bounds sit above them.
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  const double shadingGap = 2.5;
#else
  const double shadingGap = 1.5;
#endif
  MEDVIS_CHECK_MSG(
    rows[1].RMSE <= rows[0].RMSE + shadingGap && rows[2].RMSE <= rows[0].RMSE + shadingGap,
    "shaded RMSE " << rows[1].RMSE << " / " << rows[2].RMSE << " against unshaded " << rows[0].RMSE
                   << " (bound: unshaded + " << shadingGap << ")");
  if (!reportFile.empty())
  {
    std::ofstream md(reportFile);
    md << "# VTK's GPU mapper with shading against the reference\n\n"
       << "Head phantom 64^3, 100x100, VTK at 1/8 voxel, reference at 8 steps/voxel, VTK's "
          "automatic headlight; errors in 8-bit steps over the footprint (Mesa llvmpipe).\n\n"
       << "| scene | RMSE | max | pixels |\n|---|---|---|---|\n";
    for (const Row& r : rows)
    {
      char line[256];
      std::snprintf(
        line, sizeof(line), "| %s | %.2f | %.1f | %d |\n", r.Name.c_str(), r.RMSE, r.Max, r.Pixels);
      md << line;
    }
    md << "\n" << isoLines;
  }
  std::printf("%d of %d check(s) failed\n", medvistest::Failures(), medvistest::Checks());
  return medvistest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
