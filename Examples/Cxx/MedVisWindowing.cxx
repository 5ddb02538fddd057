// Windowing: one preset, three CT windows, nothing rebuilt.
//
// A preset from vtkMedVisPresetLibrary gives the volume property its colour and opacity
// functions; they are defined relative to the window, so mapper->SetWindowLevel(W, L) slides
// the whole preset over another range of values. The mapper does that with two shader uniforms:
// the volume and the transfer-function table are uploaded once, for the first frame, and the
// counters printed at the end show that the three windows changed neither.
//
//   MedVisWindowing [--phantom-size N] [--preset NAME] [-o out.png]
//
// Writes one PNG with the three windows side by side (soft tissue | bone | lung).
#include "vtkCamera.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkMedVisHeadPhantomSource.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include "vtkMedVisHeadlessFactory.h"
#endif
#include "vtkMedVisPresetLibrary.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlane.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char* argv[])
{
  int phantomSize = 128;
  std::string presetName = "CT-Soft-Tissue";
  std::string output = "windowing.png";
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--phantom-size") && i + 1 < argc)
    {
      phantomSize = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--preset") && i + 1 < argc)
    {
      presetName = argv[++i];
    }
    else if ((!std::strcmp(argv[i], "-o") || !std::strcmp(argv[i], "--snapshot")) && i + 1 < argc)
    {
      output = argv[++i];
    }
    else
    {
      std::fprintf(
        stderr, "usage: MedVisWindowing [--phantom-size N] [--preset NAME] [-o out.png]\n");
      return EXIT_FAILURE;
    }
  }
  if (phantomSize < 2 || phantomSize > 1024)
  {
    std::fprintf(stderr, "MedVisWindowing: --phantom-size must lie in [2, 1024]\n");
    return EXIT_FAILURE;
  }
  // With DISPLAY unset or empty, vtkRenderWindow::New() below then returns an EGL window
  // (linking MedVis::RenderingEGL already does this; the call makes it explicit).
#if __has_include("vtkMedVisHeadlessFactory.h")
  vtkMedVisHeadlessFactory::Install();
#endif

  vtkNew<vtkMedVisHeadPhantomSource> head; // a CT-like head in Hounsfield units
  head->SetDimensions(phantomSize, phantomSize, phantomSize);

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputConnection(head->GetOutputPort());
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkMedVisPresetLibrary> presets;
  // Apply() sets the property's functions, the preset's blend mode and its default window.
  if (!presets->LoadBuiltInPresets() || !presets->Apply(presetName.c_str(), property, mapper))
  {
    std::fprintf(stderr, "MedVisWindowing: cannot apply preset \"%s\"\n", presetName.c_str());
    return EXIT_FAILURE;
  }
  // Cut the head open with one oblique clip plane (kept side away from the eye), so the windows
  // show on a cut face through the brain, like on a CT slice.
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.0, 0.0, 10.0);
  plane->SetNormal(-0.5, 0.6, -0.62);
  mapper->AddClippingPlane(plane);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.12);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(240, 240);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, -1.0, 0.0); // in front of the face, head up
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(-35.0);
  camera->Elevation(20.0);
  renderer->ResetCamera();
  camera->Zoom(1.3);

  // The first frame uploads the volume and the table once.
  window->Render();
  const vtkIdType volumeUploads = mapper->GetVolumeUploadCount();
  const vtkIdType tableUploads = mapper->GetTransferFunctionUploadCount();

  struct Window
  {
    const char* Name;
    double Width, Level; // HU
  };
  const Window windows[] = { { "soft tissue", 400, 40 }, { "bone", 1800, 400 },
    { "lung", 1500, -600 } };
  vtkNew<vtkImageAppend> panels; // the three frames side by side
  panels->SetAppendAxis(0);
  for (const Window& w : windows)
  {
    mapper->SetWindowLevel(w.Width, w.Level); // a uniform change: no upload, no rebuild
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkNew<vtkImageData> frame;
    frame->DeepCopy(grab->GetOutput());
    panels->AddInputData(frame);
    std::printf("%-11s W %5g L %5g: drew %d\n", w.Name, w.Width, w.Level,
      mapper->GetLastRenderDrew() ? 1 : 0);
  }

  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(panels->GetOutputPort());
  writer->SetFileName(output.c_str());
  writer->Write();
  const bool unchanged = mapper->GetVolumeUploadCount() == volumeUploads &&
    mapper->GetTransferFunctionUploadCount() == tableUploads;
  std::printf(
    "preset %s; volume uploads %lld -> %lld, transfer function uploads %lld -> %lld: %s\n",
    presetName.c_str(), static_cast<long long>(volumeUploads),
    static_cast<long long>(mapper->GetVolumeUploadCount()), static_cast<long long>(tableUploads),
    static_cast<long long>(mapper->GetTransferFunctionUploadCount()),
    unchanged ? "unchanged" : "CHANGED");
  if (writer->GetErrorCode() != 0 || !unchanged)
  {
    std::fprintf(stderr, "MedVisWindowing: failed\n");
    return EXIT_FAILURE;
  }
  std::printf("wrote %s (%s)\n", output.c_str(), window->GetClassName());
  return EXIT_SUCCESS;
}
