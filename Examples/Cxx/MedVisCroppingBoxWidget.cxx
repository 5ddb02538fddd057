// Interactive cropping: a vtkBoxWidget2 drives the cropping region planes of
// vtkMedVisRaycastMapper (vtkVolumeMapper::SetCroppingRegionPlanes) on the CT-like head phantom.
// Drag the box's faces (or move it) and the volume is cropped where the box is: the region planes
// are six uniforms, no shader is rebuilt and the volume is not uploaded again (the title bar
// shows the counters). Press 'f' to cycle through VTK's region presets (sub-volume, fence,
// inverted fence, cross, inverted cross).
//
//   MedVisCroppingBoxWidget [--phantom-size N] [--snapshot out.png]
//
// With --snapshot the scene is rendered once off screen, written as PNG and the program exits
// (ctest runs it that way and compares the picture with Testing/Baseline/).
#include "vtkBoxRepresentation.h"
#include "vtkBoxWidget2.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkMedVisHeadPhantomSource.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include "vtkMedVisHeadlessFactory.h"
#endif
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
const int Presets[] = { VTK_CROP_SUBVOLUME, VTK_CROP_FENCE, VTK_CROP_INVERTED_FENCE, VTK_CROP_CROSS,
  VTK_CROP_INVERTED_CROSS };
const char* const PresetNames[] = { "sub-volume", "fence", "inverted fence", "cross",
  "inverted cross" };

struct Scene
{
  vtkMedVisRaycastMapper* Mapper = nullptr;
  vtkRenderWindow* Window = nullptr;
  int Preset = 0;
};

void ShowCounters(Scene* scene)
{
  char title[256];
  std::snprintf(title, sizeof(title),
    "MedVis cropping (%s, 'f' cycles): shader builds %lld, volume uploads %lld",
    PresetNames[scene->Preset], static_cast<long long>(scene->Mapper->GetShaderBuildCount()),
    static_cast<long long>(scene->Mapper->GetVolumeUploadCount()));
  scene->Window->SetWindowName(title);
}

// The box's bounds become the region planes. The head phantom has no direction matrix and the
// vtkVolume no matrix, so world coordinates are the data coordinates the planes are given in.
void CopyBox(vtkBoxRepresentation* rep, vtkMedVisRaycastMapper* mapper)
{
  vtkNew<vtkPolyData> box;
  rep->GetPolyData(box);
  mapper->SetCroppingRegionPlanes(box->GetBounds());
}

void OnInteraction(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* widget = static_cast<vtkBoxWidget2*>(caller);
  auto* scene = static_cast<Scene*>(clientData);
  CopyBox(vtkBoxRepresentation::SafeDownCast(widget->GetRepresentation()), scene->Mapper);
  ShowCounters(scene);
}

void OnKey(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
  auto* scene = static_cast<Scene*>(clientData);
  if (interactor->GetKeyCode() == 'f')
  {
    scene->Preset = (scene->Preset + 1) % 5;
    scene->Mapper->SetCroppingRegionFlags(Presets[scene->Preset]);
    ShowCounters(scene);
    scene->Window->Render();
  }
}

int Usage(const char* why)
{
  std::fprintf(stderr,
    "MedVisCroppingBoxWidget: %s\nusage: MedVisCroppingBoxWidget "
    "[--phantom-size N] [--snapshot out.png]\n",
    why);
  return EXIT_FAILURE;
}
}

int main(int argc, char* argv[])
{
  int phantomSize = 160;
  std::string snapshot;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--phantom-size") && i + 1 < argc)
    {
      phantomSize = std::atoi(argv[++i]);
      if (phantomSize < 2 || phantomSize > 1024)
      {
        return Usage("--phantom-size must lie in [2, 1024]");
      }
    }
    else if (!std::strcmp(argv[i], "--snapshot") && i + 1 < argc)
    {
      snapshot = argv[++i];
    }
    else
    {
      return Usage((std::string("unknown argument ") + argv[i]).c_str());
    }
  }

  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(phantomSize, phantomSize, phantomSize);
  head->Update();
  double b[6];
  head->GetOutput()->GetBounds(b);

  // Soft tissue nearly opaque within a few mm: the crop faces read as slices of the CT.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(0.0, 0.15, 0.2, 0.35);
  color->AddRGBPoint(20.0, 0.3, 0.35, 0.55);
  color->AddRGBPoint(40.0, 0.85, 0.65, 0.55);
  color->AddRGBPoint(65.0, 0.95, 0.25, 0.2);
  color->AddRGBPoint(300.0, 1.0, 0.9, 0.75);
  color->AddRGBPoint(1000.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1000.0, 0.0);
  opacity->AddPoint(-300.0, 0.0);
  opacity->AddPoint(0.0, 0.3);
  opacity->AddPoint(40.0, 0.4);
  opacity->AddPoint(1000.0, 0.8);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(2.0);

  // The box starts on the back right of the head: the sub-volume shows its front faces cut.
  const double box[6] = { b[0] + 0.45 * (b[1] - b[0]), b[1], b[2] + 0.35 * (b[3] - b[2]), b[3],
    b[4] + 0.1 * (b[5] - b[4]), b[4] + 0.75 * (b[5] - b[4]) };
  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputConnection(head->GetOutputPort());
  mapper->CroppingOn();
  mapper->SetCroppingRegionFlagsToSubVolume();
  mapper->SetCroppingRegionPlanes(box);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.12);
  renderer->AddVolume(volume);
#if __has_include("vtkMedVisHeadlessFactory.h")
  vtkMedVisHeadlessFactory::Install(); // no DISPLAY: render through EGL (the snapshot)
#endif
  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 600);
  window->AddRenderer(renderer);
  if (!snapshot.empty())
  {
    window->SetOffScreenRendering(1);
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);

  // The widget starts on the cropping box and drives it; no rotation (the region planes are
  // axis-aligned in the data frame).
  vtkNew<vtkBoxRepresentation> rep;
  rep->SetPlaceFactor(1.0);
  double placed[6];
  std::copy(box, box + 6, placed);
  rep->PlaceWidget(placed);
  vtkNew<vtkBoxWidget2> widget;
  widget->SetInteractor(interactor);
  widget->SetRepresentation(rep);
  widget->RotationEnabledOff();
  Scene scene{ mapper, window, 0 };
  vtkNew<vtkCallbackCommand> onInteraction;
  onInteraction->SetCallback(OnInteraction);
  onInteraction->SetClientData(&scene);
  widget->AddObserver(vtkCommand::InteractionEvent, onInteraction);
  vtkNew<vtkCallbackCommand> onKey;
  onKey->SetCallback(OnKey);
  onKey->SetClientData(&scene);
  interactor->AddObserver(vtkCommand::KeyPressEvent, onKey);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(-35.0);
  camera->Elevation(20.0);
  renderer->ResetCamera();
  camera->Zoom(1.3);

  interactor->Initialize();
  widget->On();
  CopyBox(rep, mapper); // the widget's box is the crop from the first frame on
  ShowCounters(&scene);
  window->Render();
  if (!snapshot.empty())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(snapshot.c_str());
    writer->Write();
    const double* planes = mapper->GetCroppingRegionPlanes();
    bool same = true;
    for (int i = 0; i < 6; ++i)
    {
      same = same && std::abs(planes[i] - box[i]) <= 1e-9 * (b[1] - b[0]);
    }
    const bool ok = mapper->GetLastRenderDrew() && same;
    std::printf("%s %s (cropping %s, region planes %s the box, drew %d)\n", ok ? "wrote" : "FAILED",
      snapshot.c_str(), PresetNames[scene.Preset], same ? "equal to" : "DIFFERENT from",
      mapper->GetLastRenderDrew() ? 1 : 0);
    widget->Off();
    return ok ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  interactor->Start();
  return EXIT_SUCCESS;
}
