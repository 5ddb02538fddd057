// A DICOM folder to a PNG: vtkMedVisDICOMSeriesReader -> vtkMedVisRaycastMapper with a preset.
//
//   MedVisDICOMToPNG FOLDER [-o out.png] [--preset NAME] [--size N] [--azimuth DEG]
//   [--raw-geometry]
//
// The reader groups the folder's files into series and reads the longest one, slices sorted by
// position, in patient coordinates (LPS), in its true geometry: a gantry tilt is corrected and
// uneven slice spacing resampled (CorrectGantryTiltOn, ResampleToUniformSpacingOn), and one line
// says what was done; --raw-geometry shows the slices as stored instead. --azimuth turns the
// camera about the head-feet axis (90: from the patient's side, where a tilt's shear shows). The
// picture is written atomically: into a temporary file beside the output, renamed over it only once
// it is complete, so a failed or interrupted run never leaves half a PNG under the output's name.
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMedVisDICOMSeriesReader.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include "vtkMedVisHeadlessFactory.h"
#endif
#include "vtkMedVisPresetLibrary.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h> // getpid

int main(int argc, char* argv[])
{
  std::string folder, output = "dicom.png", presetName = "CT-Bone";
  int size = 512;
  double azimuth = 0.0;
  bool rawGeometry = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-o") && i + 1 < argc)
    {
      output = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--preset") && i + 1 < argc)
    {
      presetName = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      size = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--azimuth") && i + 1 < argc)
    {
      char* end = nullptr;
      azimuth = std::strtod(argv[++i], &end);
      if (*end != '\0' || !std::isfinite(azimuth))
      {
        folder.clear();
        break;
      }
    }
    else if (!std::strcmp(argv[i], "--raw-geometry"))
    {
      rawGeometry = true;
    }
    else if (argv[i][0] != '-' && folder.empty())
    {
      folder = argv[i];
    }
    else
    {
      folder.clear();
      break;
    }
  }
  if (folder.empty() || size < 16 || size > 4096)
  {
    std::fprintf(stderr,
      "usage: MedVisDICOMToPNG FOLDER [-o out.png] [--preset NAME] [--size 16..4096]\n"
      "                        [--azimuth DEG] [--raw-geometry]\n");
    return EXIT_FAILURE;
  }
#if __has_include("vtkMedVisHeadlessFactory.h")
  vtkMedVisHeadlessFactory::Install(); // no DISPLAY: render through EGL
#endif

  vtkNew<vtkMedVisDICOMSeriesReader> reader;
  reader->SetDirectoryName(folder.c_str());
  // True geometry unless asked for the raw stack (the reader's defaults are off).
  reader->SetCorrectGantryTilt(!rawGeometry);
  reader->SetResampleToUniformSpacing(!rawGeometry);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (reader->GetNumberOfSeries() == 0 || image->GetNumberOfPoints() == 0)
  {
    std::fprintf(stderr, "MedVisDICOMToPNG: no readable DICOM series in %s\n", folder.c_str());
    return EXIT_FAILURE;
  }
  int dims[3];
  image->GetDimensions(dims);
  std::printf("series %d of %d: %dx%dx%d, modality %s\n", reader->GetSelectedSeries() + 1,
    reader->GetNumberOfSeries(), dims[0], dims[1], dims[2],
    reader->GetSeriesModality(reader->GetSelectedSeries()));
  if (*reader->GetGeometrySummary())
  {
    std::printf("geometry: %s%s\n", rawGeometry ? "raw slice stack (--raw-geometry): " : "",
      reader->GetGeometrySummary());
  }

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkMedVisPresetLibrary> presets;
  if (!presets->LoadBuiltInPresets() || !presets->Apply(presetName.c_str(), property, mapper))
  {
    std::fprintf(stderr, "MedVisDICOMToPNG: cannot apply preset \"%s\"\n", presetName.c_str());
    return EXIT_FAILURE;
  }
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(size, size);
  window->AddRenderer(renderer);

  // Front view in LPS: the camera stands on the patient's anterior side (-y), head (+z) up.
  const double* c = volume->GetCenter();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0], c[1] - 1.0, c[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(azimuth);
  renderer->ResetCamera();
  camera->Zoom(1.4);
  window->Render();
  if (!mapper->GetLastRenderDrew())
  {
    std::fprintf(stderr, "MedVisDICOMToPNG: the mapper drew nothing\n");
    return EXIT_FAILURE;
  }

  // Atomic write: a temporary name in the output's folder, then rename() (atomic on POSIX).
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  const std::string temporary = output + ".tmp-" + std::to_string(getpid()) + ".png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(temporary.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0 || std::rename(temporary.c_str(), output.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    std::fprintf(stderr, "MedVisDICOMToPNG: cannot write %s\n", output.c_str());
    return EXIT_FAILURE;
  }
  std::printf("preset %s: wrote %s\n", presetName.c_str(), output.c_str());
  return EXIT_SUCCESS;
}
