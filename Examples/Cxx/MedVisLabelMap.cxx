// A label map over a volume: vtkMedVisRaycastMapper's label-map mask (VTK 9.1's API:
// SetMaskInput, SetMaskTypeToLabelMap, vtkVolumeProperty::SetLabelColor/SetLabelScalarOpacity).
//
// The CT-like head phantom is labelled by thresholds on its Hounsfield units (1 bone > 300 HU,
// 2 ventricles (CSF) 0..20 HU, 3 lesions 50..300 HU; the rest, label 0, keeps the volume's grey
// look) or a label file is read (--labels, .nii/.nii.gz/.nrrd/.nhdr/.vti/.mha on the phantom's
// box). Labels get the palette colours medvis-render and medvis-viewer use
// (vtkMedVisLabelPalette); bone keeps the volume's opacity, the small structures get an opacity
// of their own, --hide L makes a label invisible. A clip plane opens the head.
//
//   MedVisLabelMap [--phantom-size N] [--labels FILE] [--hide L]... [--snapshot out.png]
//
// With --snapshot the scene is rendered once off screen, written as PNG and the program exits
// (ctest compares it, and the Python twin Examples/Python/label_map.py, with
// Testing/Baseline/ExampleLabelMap.png).
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMedVisHeadPhantomSource.h"
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include "vtkMedVisHeadlessFactory.h"
#endif
#include "vtkMedVisLabelPalette.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisVolumeFileReader.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
int Usage(const char* why)
{
  std::fprintf(stderr,
    "MedVisLabelMap: %s\nusage: MedVisLabelMap [--phantom-size N] [--labels FILE] [--hide L]... "
    "[--snapshot out.png]\n",
    why);
  return EXIT_FAILURE;
}

// The thresholds of the built-in label map (HU): bone, ventricles, lesions.
unsigned char LabelOf(double hu)
{
  if (hu > 300.0)
  {
    return 1;
  }
  if (hu > 0.0 && hu <= 20.0)
  {
    return 2;
  }
  if (hu > 50.0 && hu <= 300.0)
  {
    return 3;
  }
  return 0;
}
}

int main(int argc, char* argv[])
{
  int phantomSize = 128;
  std::string snapshot, labelFile;
  std::vector<int> hidden;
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
    else if (!std::strcmp(argv[i], "--labels") && i + 1 < argc)
    {
      labelFile = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--hide") && i + 1 < argc)
    {
      hidden.push_back(std::atoi(argv[++i]));
      if (hidden.back() < 1 || hidden.back() > 255)
      {
        return Usage("--hide takes a label in [1, 255]");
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
  head->SetSupersampling(1); // point samples: exact tissue values, no partial-volume rims
  head->Update();
  vtkImageData* image = head->GetOutput();

  // The label map: on the volume's grid here (a file may have its own grid on the same box).
  vtkSmartPointer<vtkImageData> labels;
  if (labelFile.empty())
  {
    labels = vtkSmartPointer<vtkImageData>::New();
    labels->CopyStructure(image);
    labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    vtkDataArray* hu = image->GetPointData()->GetScalars();
    auto* out = static_cast<unsigned char*>(labels->GetScalarPointer());
    for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
    {
      out[i] = LabelOf(hu->GetComponent(i, 0));
    }
  }
  else
  {
    vtkNew<vtkMedVisVolumeFileReader> reader; // header checked against the file first
    reader->SetFileName(labelFile.c_str());
    reader->Update();
    if (*reader->GetErrorMessage())
    {
      std::fprintf(stderr, "MedVisLabelMap: %s\n", reader->GetErrorMessage());
      return EXIT_FAILURE;
    }
    labels = reader->GetOutput();
  }

  // The volume's own look (label 0): grey soft tissue, faint, bone brighter.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(0.0, 0.45, 0.45, 0.45);
  color->AddRGBPoint(1000.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1000.0, 0.0);
  opacity->AddPoint(-200.0, 0.0);
  opacity->AddPoint(0.0, 0.04);
  opacity->AddPoint(300.0, 0.3);
  opacity->AddPoint(1000.0, 0.9);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(2.0);

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetMaskInput(labels);
  mapper->SetMaskTypeToLabelMap();
  // Open the head: keep the back left, behind an oblique plane.
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.0, 0.0, 0.0);
  plane->SetNormal(-0.5, 0.6, -0.3);
  mapper->AddClippingPlane(plane);

  // Each label present gets its palette colour over the window the mapper applies. The small
  // structures (2, 3) would be nearly transparent with the volume's opacity at their values:
  // they get an opacity of their own; bone keeps the volume's. Hidden labels: opacity 0.
  double window[2];
  mapper->GetEffectiveWindow(property, window);
  vtkNew<vtkIntArray> present;
  vtkMedVisLabelPalette::SetColors(
    property, labels->GetPointData()->GetScalars(), window[0], window[1], present);
  for (int label : { 2, 3 })
  {
    vtkNew<vtkPiecewiseFunction> own;
    own->AddPoint(window[0], 0.5);
    own->AddPoint(window[1], 0.5);
    property->SetLabelScalarOpacity(label, own);
  }
  for (int label : hidden)
  {
    vtkMedVisLabelPalette::SetOpacity(property, label, 0.0);
  }
  std::string list;
  for (vtkIdType i = 0; i < present->GetNumberOfValues(); ++i)
  {
    list += (i ? ", " : "") + std::to_string(present->GetValue(i));
  }
  std::printf("labels: %s (%d)\n", list.c_str(), static_cast<int>(present->GetNumberOfValues()));

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.12);
  renderer->AddVolume(volume);
#if __has_include("vtkMedVisHeadlessFactory.h")
  vtkMedVisHeadlessFactory::Install(); // no DISPLAY: render through EGL
#endif
  vtkNew<vtkRenderWindow> renderWindow;
  renderWindow->SetSize(300, 300);
  renderWindow->SetMultiSamples(0);
  renderWindow->AddRenderer(renderer);
  if (!snapshot.empty())
  {
    renderWindow->SetOffScreenRendering(1);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.0, 0.0); // in front of the face, head up
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(-35.0);
  camera->Elevation(20.0);
  renderer->ResetCamera();
  camera->Zoom(1.3);
  renderWindow->Render();

  if (!snapshot.empty())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(renderWindow);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(snapshot.c_str());
    writer->Write();
    const bool ok = mapper->GetLastRenderDrew() && writer->GetErrorCode() == 0;
    std::printf("%s %s (drew %d, mask uploads %lld)\n", ok ? "wrote" : "FAILED", snapshot.c_str(),
      mapper->GetLastRenderDrew() ? 1 : 0, static_cast<long long>(mapper->GetMaskUploadCount()));
    return ok ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(renderWindow);
  interactor->Initialize();
  interactor->Start();
  return EXIT_SUCCESS;
}
