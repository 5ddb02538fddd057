// Two volumes in one picture: a synthetic "PET" fused over the CT-like head phantom, the C++ twin
// of Examples/Python/fusion.py (the same scene, held to the same baseline).
//
// vtkMedVisRaycastMapper's overlays (inputs 1..3): SetOverlayInputData(1, image),
// SetOverlayProperty(1, property), SetOverlayMatrix(1, registration) (overlay data frame -> the
// CT's data frame) and SetOverlayWindow(1, lo, hi). The "PET": the phantom's HU on a grid of twice
// the spacing; 0..100 HU uptake 1, 55..100 HU (the lesions) 6, else 0.1; placed rotated 5 degrees
// about z through the head's centre and shifted 3 mm along x; the CT in the phantom's own CT look,
// both opened by a clip plane.
//   MedVisFusion [--phantom-size N] [--overlay-window LO,HI] [--snapshot out.png]
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMedVisHeadPhantomSource.h>
#if __has_include("vtkMedVisHeadlessFactory.h") // MedVis::RenderingEGL: VTK < 9.4 only
#include <vtkMedVisHeadlessFactory.h>
#endif
#include <vtkMedVisRaycastMapper.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char* argv[])
{
  int size = 128;
  double lo = 0.0, hi = 6.0;
  std::string snapshot;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--phantom-size"))
      size = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--overlay-window"))
    {
      if (std::sscanf(argv[i + 1], "%lf,%lf", &lo, &hi) != 2)
      {
        std::fprintf(stderr, "MedVisFusion: --overlay-window needs LO,HI\n");
        return 1;
      }
    }
    else if (!std::strcmp(argv[i], "--snapshot"))
      snapshot = argv[i + 1];
    else
    {
      std::fprintf(stderr, "MedVisFusion: unknown option %s\n", argv[i]);
      return 1;
    }
  }
  if (size < 8 || size > 1024)
  {
    std::fprintf(stderr, "MedVisFusion: --phantom-size must lie in [8, 1024]\n");
    return 1;
  }
#if __has_include("vtkMedVisHeadlessFactory.h")
  vtkMedVisHeadlessFactory::Install(); // no DISPLAY: an EGL window
#endif

  vtkNew<vtkMedVisHeadPhantomSource> head; // a CT-like head in Hounsfield units
  head->SetDimensions(size, size, size);
  head->Update();
  vtkImageData* ct = head->GetOutput();

  // The "PET": every second CT sample along each axis (twice the spacing), uptake by tissue.
  const int n = size, m = (size + 1) / 2;
  vtkNew<vtkImageData> pet;
  pet->SetDimensions(m, m, m);
  const double* spacing = ct->GetSpacing();
  pet->SetSpacing(2.0 * spacing[0], 2.0 * spacing[1], 2.0 * spacing[2]);
  pet->SetOrigin(ct->GetOrigin());
  vtkNew<vtkFloatArray> uptake;
  uptake->SetName("uptake");
  uptake->SetNumberOfTuples(static_cast<vtkIdType>(m) * m * m);
  vtkDataArray* hu = ct->GetPointData()->GetScalars();
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
      {
        const double v =
          hu->GetComponent((static_cast<vtkIdType>(2 * k) * n + 2 * j) * n + 2 * i, 0);
        const float u = v > 55.0 && v <= 100.0 ? 6.f : (v >= 0.0 && v <= 100.0 ? 1.f : 0.1f);
        uptake->SetValue((static_cast<vtkIdType>(k) * m + j) * m + i, u);
      }
  pet->GetPointData()->SetScalars(uptake);

  // Its registration: 5 degrees about z through the head's centre, then 3 mm along x.
  double centre[3];
  ct->GetCenter(centre);
  vtkNew<vtkTransform> registration;
  registration->PostMultiply();
  registration->Translate(-centre[0], -centre[1], -centre[2]);
  registration->RotateZ(5.0);
  registration->Translate(centre[0] + 3.0, centre[1], centre[2]);

  // The CT: the phantom's own CT look.
  vtkNew<vtkVolumeProperty> ctProperty;
  vtkMedVisHeadPhantomSource::ApplyCTProperty(ctProperty);
  ctProperty->ShadeOff(); // (flat here; ShadeOn() on either property shades that input)
  // The PET: hot iron over its window, transparent below a third of it.
  vtkNew<vtkColorTransferFunction> iron;
  iron->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  iron->AddRGBPoint(2.0, 0.8, 0.0, 0.0);
  iron->AddRGBPoint(4.0, 1.0, 0.6, 0.0);
  iron->AddRGBPoint(6.0, 1.0, 1.0, 0.8);
  vtkNew<vtkPiecewiseFunction> petOpacity;
  petOpacity->AddPoint(0.0, 0.0);
  petOpacity->AddPoint(2.0, 0.0);
  petOpacity->AddPoint(3.0, 0.3);
  petOpacity->AddPoint(6.0, 0.8);
  vtkNew<vtkVolumeProperty> petProperty;
  petProperty->SetColor(iron);
  petProperty->SetScalarOpacity(petOpacity);
  petProperty->SetInterpolationTypeToLinear();
  petProperty->SetScalarOpacityUnitDistance(2.0);

  vtkNew<vtkMedVisRaycastMapper> mapper;
  mapper->SetInputData(ct);
  mapper->SetOverlayInputData(1, pet);
  mapper->SetOverlayProperty(1, petProperty);
  mapper->SetOverlayMatrix(1, registration->GetMatrix());
  mapper->SetOverlayWindow(1, lo, hi); // uniforms only: no upload, no shader build
  vtkNew<vtkPlane> plane;              // open the head: a world plane cuts both inputs
  plane->SetOrigin(0.0, 0.0, 0.0);
  plane->SetNormal(-0.5, 0.6, -0.3);
  mapper->AddClippingPlane(plane);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(ctProperty);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.12);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  if (!snapshot.empty())
  {
    window->SetOffScreenRendering(1);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.0, 0.0); // in front of the face, head up
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(-35.0);
  camera->Elevation(20.0);
  renderer->ResetCamera();
  camera->Zoom(1.3);
  window->Render();
  std::printf("inputs: CT (%d, %d, %d), PET (%d, %d, %d), overlays %d, PET window %g..%g\n", n, n,
    n, m, m, m, mapper->GetNumberOfOverlays(), lo, hi);
  if (!snapshot.empty())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(snapshot.c_str());
    writer->Write();
    const bool ok = mapper->GetLastRenderDrew() && writer->GetErrorCode() == 0;
    std::printf("%s %s (drew %d, volume uploads %lld)\n", ok ? "wrote" : "FAILED", snapshot.c_str(),
      mapper->GetLastRenderDrew() ? 1 : 0, static_cast<long long>(mapper->GetVolumeUploadCount()));
    return ok ? 0 : 1;
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  interactor->Start();
  return 0;
}
