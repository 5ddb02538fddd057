// A surface mesh inside the volume: an "instrument" (a needle-like cylinder with a ball tip)
// pushed into the CT-like head phantom. The mesh is an ordinary opaque vtkActor in the same
// renderer as the vtkVolume: vtkMedVisRaycastMapper reads the depth buffer, so rays stop where
// they reach the mesh, and the mesh is hidden where tissue in front of it is opaque.
//
//   MedVisMeshInVolume [--phantom-size N] [--mesh file.stl|.ply|.obj] [--iso] [--snapshot out.png]
//
// --mesh loads your own surface (in the phantom's millimetre frame, centred on 0) in place of
// the generated instrument. --iso renders the skull as an isosurface at 500 HU instead of the
// composite rendering (a clip plane opens the skull). With --snapshot the scene is rendered once
// off screen, written as PNG and the program exits; without it the window is interactive.
#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkCylinderSource.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkMedVisHeadPhantomSource.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include "vtkMedVisHeadlessFactory.h"
#endif
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
// A reader for the file's extension, or nullptr.
vtkSmartPointer<vtkPolyDataAlgorithm> MeshReader(const std::string& path)
{
  const std::string ext = path.size() > 4 ? path.substr(path.size() - 4) : "";
  if (ext == ".stl" || ext == ".STL")
  {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (ext == ".ply" || ext == ".PLY")
  {
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (ext == ".obj" || ext == ".OBJ")
  {
    auto reader = vtkSmartPointer<vtkOBJReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  return nullptr;
}
}

int main(int argc, char* argv[])
{
  int phantomSize = 160;
  std::string meshFile, snapshot;
  bool iso = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--phantom-size") && i + 1 < argc)
    {
      phantomSize = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--mesh") && i + 1 < argc)
    {
      meshFile = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--iso"))
    {
      iso = true;
    }
    else if (!std::strcmp(argv[i], "--snapshot") && i + 1 < argc)
    {
      snapshot = argv[++i];
    }
    else
    {
      std::fprintf(stderr,
        "usage: MedVisMeshInVolume [--phantom-size N] [--mesh file.stl] "
        "[--iso] [--snapshot out.png]\n");
      return EXIT_FAILURE;
    }
  }
  if (phantomSize < 2 || phantomSize > 1024)
  {
    std::fprintf(stderr, "MedVisMeshInVolume: --phantom-size must lie in [2, 1024]\n");
    return EXIT_FAILURE;
  }
#if __has_include("vtkMedVisHeadlessFactory.h")
  vtkMedVisHeadlessFactory::Install(); // no DISPLAY: render through EGL
#endif

  // The instrument: a shaft along its own y axis and a ball at the tip, in millimetres.
  vtkSmartPointer<vtkPolyDataAlgorithm> mesh;
  if (meshFile.empty())
  {
    vtkNew<vtkCylinderSource> shaft;
    shaft->SetRadius(4.0);
    shaft->SetHeight(160.0);
    shaft->SetCenter(0.0, 80.0, 0.0); // from the tip centre up to y = 160
    shaft->SetResolution(32);
    vtkNew<vtkSphereSource> tip;
    tip->SetRadius(9.0);
    tip->SetThetaResolution(32);
    tip->SetPhiResolution(16);
    auto both = vtkSmartPointer<vtkAppendPolyData>::New();
    both->AddInputConnection(shaft->GetOutputPort());
    both->AddInputConnection(tip->GetOutputPort());
    mesh = both;
  }
  else if (!(mesh = MeshReader(meshFile)))
  {
    std::fprintf(stderr, "MedVisMeshInVolume: %s: not .stl, .ply or .obj\n", meshFile.c_str());
    return EXIT_FAILURE;
  }
  mesh->Update();
  if (mesh->GetOutput()->GetNumberOfCells() == 0)
  {
    std::fprintf(stderr, "MedVisMeshInVolume: no surface read from %s\n", meshFile.c_str());
    return EXIT_FAILURE;
  }
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputConnection(mesh->GetOutputPort());
  vtkNew<vtkActor> instrument;
  instrument->SetMapper(meshMapper);
  instrument->GetProperty()->SetColor(0.2, 0.6, 1.0);
  if (meshFile.empty())
  {
    // Tip in the brain, the shaft leaving the head through the upper right of the skull.
    instrument->SetPosition(10.0, 0.0, 20.0);
    instrument->RotateX(20.0);
    instrument->RotateZ(-50.0);
  }

  vtkNew<vtkMedVisHeadPhantomSource> head; // CT-like head in HU
  head->SetDimensions(phantomSize, phantomSize, phantomSize);
  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputConnection(head->GetOutputPort());
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(0.0, 0.55, 0.25, 0.15);
  color->AddRGBPoint(40.0, 0.9, 0.6, 0.5);
  color->AddRGBPoint(1000.0, 1.0, 1.0, 0.9);
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
  if (iso)
  {
    // Isosurface: the first crossing of 500 HU (the skull), shaded, opaque. A clip plane opens
    // the skull (kept side away from the eye) so that the tip inside shows.
    opacity->AddPoint(-1000.0, 1.0);
    opacity->AddPoint(1000.0, 1.0);
    property->ShadeOn();
    property->GetIsoSurfaceValues()->SetValue(0, 500.0);
    mapper->SetBlendModeToIsoSurface();
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0.0, 0.0, 10.0);
    plane->SetNormal(-0.5, 0.6, -0.62);
    mapper->AddClippingPlane(plane);
  }
  else
  {
    // Composite: soft tissue transparent, bone a translucent shell. The skull in front dims the
    // instrument; where the instrument is in front, it hides the bone behind it.
    opacity->AddPoint(-1000.0, 0.0);
    opacity->AddPoint(150.0, 0.0);
    opacity->AddPoint(400.0, 0.05);
    opacity->AddPoint(1000.0, 0.2);
  }
  property->SetScalarOpacity(opacity);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.12);
  renderer->AddVolume(volume);
  renderer->AddActor(instrument);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  if (!snapshot.empty())
  {
    window->SetOffScreenRendering(1);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, -1.0, 0.0); // in front of the face, head up
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(-35.0);
  camera->Elevation(20.0);
  renderer->ResetCamera(volume->GetBounds());
  camera->Zoom(1.3);
  window->Render();

  if (snapshot.empty())
  {
    vtkNew<vtkRenderWindowInteractor> interactor;
    interactor->SetRenderWindow(window);
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    interactor->SetInteractorStyle(style);
    interactor->Start();
    return EXIT_SUCCESS;
  }
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(snapshot.c_str());
  writer->Write();
  const bool ok = mapper->GetLastRenderDrew() && writer->GetErrorCode() == 0;
  std::printf("%s %s (%s, %s)\n", ok ? "wrote" : "FAILED", snapshot.c_str(),
    iso ? "isosurface 500 HU" : "composite", window->GetClassName());
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
