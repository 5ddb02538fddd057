// Interactive clipping: a vtkImplicitPlaneWidget2 moves an oblique clip plane through the
// CT-like head phantom rendered by vtkMedVisRaycastMapper. Drag the plane (or its normal arrow)
// and the volume is cut where it is: moving the plane re-uploads a 16-byte plane texture, no
// shader is rebuilt and the volume is not uploaded again (the title bar shows the counters).
// Press 'c' to switch between keep and cut-away.
//
//   MedVisClipPlaneWidget [--phantom-size N] [--snapshot out.png]
//
// With --snapshot the scene is rendered once off screen, written as PNG and the program exits
// (ctest runs it that way under Xvfb).
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkMedVisHeadPhantomSource.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include "vtkMedVisHeadlessFactory.h"
#endif
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
struct Scene
{
  vtkMedVisRaycastMapper* Mapper = nullptr;
  vtkPlane* Plane = nullptr;
  vtkRenderWindow* Window = nullptr;
};

void ShowCounters(Scene* scene)
{
  char title[256];
  std::snprintf(title, sizeof(title),
    "MedVis clip plane (%s, 'c' toggles): plane uploads %lld, shader builds %lld, volume uploads "
    "%lld",
    scene->Mapper->GetClippingMode() ? "cut-away" : "keep",
    static_cast<long long>(scene->Mapper->GetClippingPlaneUploadCount()),
    static_cast<long long>(scene->Mapper->GetShaderBuildCount()),
    static_cast<long long>(scene->Mapper->GetVolumeUploadCount()));
  scene->Window->SetWindowName(title);
}

// The widget moved: copy its plane into the mapper's clip plane (a Modified() on the plane is
// all the mapper needs).
void OnInteraction(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* widget = static_cast<vtkImplicitPlaneWidget2*>(caller);
  auto* scene = static_cast<Scene*>(clientData);
  vtkImplicitPlaneRepresentation::SafeDownCast(widget->GetRepresentation())->GetPlane(scene->Plane);
  ShowCounters(scene);
}

void OnKey(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
  auto* scene = static_cast<Scene*>(clientData);
  if (interactor->GetKeyCode() == 'c')
  {
    scene->Mapper->SetClippingMode(1 - scene->Mapper->GetClippingMode());
    ShowCounters(scene);
    scene->Window->Render();
  }
}

int Usage(const char* why)
{
  std::fprintf(stderr,
    "MedVisClipPlaneWidget: %s\nusage: MedVisClipPlaneWidget "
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
  double bounds[6];
  head->GetOutput()->GetBounds(bounds);

  // Soft tissue nearly opaque within a few mm: the cut face reads as a slice of the CT.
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

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputConnection(head->GetOutputPort());
  vtkNew<vtkPlane> plane; // the one clip plane, in world coordinates
  plane->SetOrigin(0.0, 0.0, 10.0);
  plane->SetNormal(-0.5, 0.6, -0.62); // kept side away from the eye: the cut face shows
  mapper->AddClippingPlane(plane);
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

  // The widget starts on the clip plane and drives it.
  vtkNew<vtkImplicitPlaneRepresentation> rep;
  rep->SetPlaceFactor(1.0);
  rep->PlaceWidget(bounds);
  rep->SetOrigin(plane->GetOrigin());
  rep->SetNormal(plane->GetNormal());
  rep->OutlineTranslationOff();
  rep->SetDrawPlane(false); // the cut face itself shows where the plane is
  vtkNew<vtkImplicitPlaneWidget2> widget;
  widget->SetInteractor(interactor);
  widget->SetRepresentation(rep);
  Scene scene{ mapper, plane, window };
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
    const bool ok = mapper->GetLastRenderDrew() && mapper->GetLastClippingPlaneCount() == 1;
    std::printf("%s %s (clip planes %d, drew %d)\n", ok ? "wrote" : "FAILED", snapshot.c_str(),
      mapper->GetLastClippingPlaneCount(), mapper->GetLastRenderDrew() ? 1 : 0);
    widget->Off();
    return ok ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  interactor->Start();
  return EXIT_SUCCESS;
}
