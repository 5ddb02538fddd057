// Parity with VTK: the same scene rendered by vtkMedVisRaycastMapper and by VTK's
// vtkGPUVolumeRayCastMapper and vtkFixedPointVolumeRayCastMapper (all at a fine step, windowing
// off), each scored against
// vtkMedVisReferenceRaycaster, on the phantoms and on the real whole-body CT (read with VTK's
// vtkDICOMImageReader). Our mapper must meet the stated bound; VTK's numbers are printed (and
// written with -report) so the docs can quote the tolerance each reaches.
//
//   TestMedVisParityVTK -data <folder of shared/data> [-report FILE.md]
#include "MedVisTestHelpers.h"

#include "vtkDICOMImageReader.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace
{
struct Row
{
  std::string Scene, Mode;
  double OursRMSE, OursMax, VTKRMSE, VTKMax, CPURMSE, CPUMax; // CPU: NaN when not supported
  bool Passed;
};
}

int TestMedVisParityVTK(int argc, char* argv[])
{
  std::string data, report;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-data"))
      data = argv[i + 1];
    else if (!std::strcmp(argv[i], "-report"))
      report = argv[i + 1];
  }
  const std::string ctFolder = data + "/ct-wholebody-tcga-thca";
  if (data.empty() || !vtksys::SystemTools::FileIsDirectory(ctFolder))
  {
    std::cerr << "SKIPPED: the real CT (-data, MEDVIS_DATA_DIR) was not found at " << ctFolder
              << ": reported as skipped, not passed.\n";
    return 125;
  }

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(128, 128);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  // The data sets: the head phantom, Marschner-Lobb, and the real CT in HU.
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(96, 96, 96);
  head->Update();
  vtkNew<vtkMedVisAnalyticPhantomSource> ml;
  ml->SetPhantomToMarschnerLobb();
  ml->SetPhysicalSize(80, 80, 80);
  ml->Update();
  vtkNew<vtkDICOMImageReader> ct;
  ct->SetDirectoryName(ctFolder.c_str());
  ct->Update();
  if (!ct->GetOutput() || ct->GetOutput()->GetNumberOfPoints() < 512 * 512 * 200)
  {
    std::cerr << "ERROR: vtkDICOMImageReader did not read the whole-body CT\n";
    return EXIT_FAILURE;
  }

  struct Scene
  {
    const char* Name;
    vtkImageData* Image;
  };
  const Scene scenes[] = { { "head phantom 96^3", head->GetOutput() },
    { "Marschner-Lobb 41^3", ml->GetOutput() }, { "whole-body CT 512x512x269", ct->GetOutput() } };
  const int modes[] = { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
    vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND,
    vtkVolumeMapper::MINIMUM_INTENSITY_BLEND };
  const char* modeNames[] = { "composite", "MIP", "MinIP", "average", "additive" };

  std::vector<Row> rows;
  int failures = 0;
  for (const Scene& scene : scenes)
  {
    double range[2];
    scene.Image->GetScalarRange(range);
    double spacing[3];
    scene.Image->GetSpacing(spacing);
    const double step = 0.125 * std::min(spacing[0], std::min(spacing[1], spacing[2]));
    for (int mode : modes)
    {
      // The functions span the data range exactly, where VTK's tables and ours coincide.
      vtkNew<vtkVolumeProperty> property;
      vtkNew<vtkColorTransferFunction> color;
      vtkNew<vtkPiecewiseFunction> opacity;
      const double w = range[1] - range[0];
      if (mode == vtkVolumeMapper::COMPOSITE_BLEND)
      {
        color->AddRGBPoint(range[0], 0, 0, 0);
        color->AddRGBPoint(range[0] + 0.5 * w, 0.9, 0.5, 0.3);
        color->AddRGBPoint(range[1], 1, 1, 0.9);
        opacity->AddPoint(range[0], 0);
        opacity->AddPoint(range[0] + 0.45 * w, 0);
        opacity->AddPoint(range[0] + 0.6 * w, 0.05);
        opacity->AddPoint(range[1], 0.3);
      }
      else
      {
        color->AddRGBPoint(range[0], 0, 0, 0);
        color->AddRGBPoint(range[1], 1, 1, 1);
        opacity->AddPoint(range[0], 1);
        opacity->AddPoint(range[1], 1);
      }
      property->SetColor(color);
      property->SetScalarOpacity(opacity);
      property->SetInterpolationTypeToLinear();
      property->SetScalarOpacityUnitDistance(
        mode == vtkVolumeMapper::ADDITIVE_BLEND ? 80.0 * step / 0.125 : 4.0 * step / 0.125);

      vtkNew<vtkMedVisRaycastMapper> ours;
      vtkNew<vtkGPUVolumeRayCastMapper> theirs;
      vtkNew<vtkFixedPointVolumeRayCastMapper> cpu;
      vtkVolumeMapper* mappers[3] = { ours, theirs, cpu };
      double rmse[3] = { 0, 0, 0 }, maxErr[3] = { 0, 0, 0 };
      const double nan = std::numeric_limits<double>::quiet_NaN();
      vtkNew<vtkImageData> referenceImage;
      for (int m = 0; m < 3; ++m)
      {
        if (m == 2 && mode == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)
        {
          rmse[m] = maxErr[m] = nan; // vtkFixedPointVolumeRayCastMapper has no average mode
          continue;
        }
        vtkNew<vtkVolume> volume;
        volume->SetMapper(mappers[m]);
        volume->SetProperty(property);
        mappers[m]->SetInputData(scene.Image);
        mappers[m]->SetBlendMode(mode);
        ours->AutoAdjustSampleDistancesOff();
        ours->SetSampleDistance(step);
        theirs->AutoAdjustSampleDistancesOff();
        theirs->SetSampleDistance(static_cast<float>(step));
        cpu->AutoAdjustSampleDistancesOff();
        cpu->SetSampleDistance(static_cast<float>(step));
        cpu->SetImageSampleDistance(1.0f); // full resolution, as the others
        cpu->SetInteractiveSampleDistance(static_cast<float>(step));
        renderer->RemoveAllViewProps();
        renderer->AddVolume(volume);
        vtkCamera* camera = renderer->GetActiveCamera();
        camera->SetFocalPoint(0, 0, 0);
        camera->SetPosition(0.5, -1, 0.3);
        camera->SetViewUp(0, 0, 1);
        renderer->ResetCamera();
        window->Render();
        vtkSmartPointer<vtkImageData> shot = medvistest::Capture(window);
        if (m == 0)
        {
          vtkNew<vtkMedVisReferenceRaycaster> reference;
          reference->SetRenderer(renderer);
          reference->SetVolume(volume);
          reference->SetStepsPerVoxel(8);
          if (!reference->Render())
          {
            std::cerr << "ERROR: the reference failed\n";
            return EXIT_FAILURE;
          }
          referenceImage->DeepCopy(reference->GetOutput());
        }
        vtkNew<vtkMedVisImageMetrics> metrics;
        metrics->Compare(shot, referenceImage);
        rmse[m] = metrics->GetRMSE() * 255.0;
        maxErr[m] = metrics->GetMaximumError() * 255.0;
        renderer->RemoveAllViewProps();
      }
      // Our bound: the mapper at 1/8 voxel against the converged reference.
      const bool passed = rmse[0] <= 1.5 && maxErr[0] <= 16.0;
      if (!passed)
      {
        ++failures;
        std::cerr << "ERROR: parity " << scene.Name << " " << modeNames[mode] << ": ours rmse "
                  << rmse[0] << " max " << maxErr[0] << " (bound 1.5 / 16)\n";
      }
      std::printf("%-28s %-10s ours rmse %5.2f max %5.1f | VTK GPU rmse %5.2f max %5.1f | VTK "
                  "fixed-point rmse %5.2f max %5.1f %s\n",
        scene.Name, modeNames[mode], rmse[0], maxErr[0], rmse[1], maxErr[1], rmse[2], maxErr[2],
        passed ? "ok" : "FAIL");
      std::fflush(stdout);
      rows.push_back({ scene.Name, modeNames[mode], rmse[0], maxErr[0], rmse[1], maxErr[1], rmse[2],
        maxErr[2], passed });
    }
  }
  window->Finalize();

  if (!report.empty())
  {
    std::ofstream md(report);
    md << "# Parity with VTK: error against vtkMedVisReferenceRaycaster\n\n"
       << "Written by `TestMedVisParityVTK -report` (see `bench/accuracy.sh`). 128x128 views, all "
          "mappers at a sample distance of 1/8 of the smallest voxel spacing, transfer functions "
          "over the data range, windowing off; errors in 8-bit steps (1/255) over the footprint; "
          "Mesa llvmpipe. vtkFixedPointVolumeRayCastMapper runs with ImageSampleDistance 1; its "
          "large additive errors reflect a different additive model (not investigated further), "
          "and it has no average mode.\n\n"
       << "| data | mode | ours RMSE | ours max | VTK GPU RMSE | VTK GPU max | VTK fixed-point "
          "RMSE | VTK fixed-point max |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const Row& r : rows)
    {
      char line[256];
      std::snprintf(line, sizeof(line), "| %s | %s | %.2f | %.1f | %.2f | %.1f |", r.Scene.c_str(),
        r.Mode.c_str(), r.OursRMSE, r.OursMax, r.VTKRMSE, r.VTKMax);
      md << line;
      if (std::isnan(r.CPURMSE))
      {
        md << " n/a (no such mode) | n/a |\n";
      }
      else
      {
        std::snprintf(line, sizeof(line), " %.2f | %.1f |\n", r.CPURMSE, r.CPUMax);
        md << line;
      }
    }
  }
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
