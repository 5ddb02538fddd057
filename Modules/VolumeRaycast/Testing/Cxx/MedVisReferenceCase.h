// One case of a mapper-against-reference suite (TestMedVisStress, TestMedVisRaycastCropping):
// what a case may change (ReferenceScene), the phantoms, property and views the suites share,
// and the driver (RenderAgainstReference) that renders a case with vtkMedVisRaycastMapper and
// with vtkMedVisReferenceRaycaster and scores the pair. Each suite keeps its own pass rule.
#ifndef MedVisReferenceCase_h
#define MedVisReferenceCase_h

#include "MedVisTestHelpers.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkMedVisAnalyticPhantomSource.h"
#include "vtkMedVisHeadPhantomSource.h"
#include "vtkMedVisImageMetrics.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkMedVisReferenceRaycaster.h"
#include "vtkPlane.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <string>

namespace medvistest
{
// What a case may change; defaults give a 64x64 view of a smooth sphere, composite.
struct ReferenceScene
{
  vtkSmartPointer<vtkImageData> Image; // unset: the sphere (SphereVolume)
  vtkVolumeProperty* Property = nullptr;
  vtkMedVisRaycastMapper* Mapper = nullptr;
  vtkVolume* Volume = nullptr;
  vtkRenderer* Renderer = nullptr;
  vtkCamera* Camera = nullptr;
  int Width = 64, Height = 64;
  bool ResetCamera = true;  // frame the volume from the default direction
  double StepVoxels = 0.25; // mapper sample distance in units of the smallest spacing
  int ReferenceSteps = 16;  // reference samples per voxel
  // > 1: the reference traces every n-th row and column only and the comparison scores those
  // pixels (vtkMedVisReferenceRaycaster::SetPixelStride): for very large viewports.
  int ReferencePixelStride = 1;
  double MaxRMSE = 1.5; // bounds, in 8-bit steps (1/255)
  double MaxError = 12.0;
  // A case's own near/far planes (near > 0); otherwise the driver resets the clipping range to
  // the data once the mapper has its input (before, the range was fitted to no bounds at all).
  double NearFar[2] = { 0.0, 0.0 };
};

// A phantom on n^3 points over the box [0, size]^3; the sphere's radius and shell width are
// fractions of the size (defaults: a soft ball filling most of the box).
inline vtkSmartPointer<vtkImageData> Analytic(int phantom, int n, double size = 2.0,
  int type = VTK_FLOAT, double radius = 0.3, double shell = 0.15)
{
  vtkNew<vtkMedVisAnalyticPhantomSource> source;
  source->SetPhantom(phantom);
  source->SetDimensions(n, n, n);
  source->SetPhysicalSize(size, size, size);
  source->SetCenter(0.5 * size, 0.5 * size, 0.5 * size); // the box spans [0, size]^3
  source->SetOutputScalarType(type);
  source->SetSphereRadius(radius * size);
  source->SetSphereShellWidth(shell * size);
  source->Update();
  return source->GetOutput();
}

// The sphere on the box [0, 2 (n - 1)]^3 (spacing 2), empty at the box faces.
inline vtkSmartPointer<vtkImageData> Sphere(int n = 32)
{
  return Analytic(vtkMedVisAnalyticPhantomSource::SPHERE, n, 2.0 * (n - 1));
}

inline vtkSmartPointer<vtkImageData> Head(int n = 64)
{
  vtkNew<vtkMedVisHeadPhantomSource> head;
  head->SetDimensions(n, n, n);
  head->Update();
  return head->GetOutput();
}

// Translucent orange-to-white over [lo, hi]: every value visible, nothing saturating.
inline void SmoothProperty(vtkVolumeProperty* p, double lo = 0.0, double hi = 1.0)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.9, 0.4, 0.1);
  color->AddRGBPoint(hi, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.3 * (hi - lo), 0.02);
  opacity->AddPoint(hi, 0.25);
  p->SetColor(color);
  p->SetScalarOpacity(opacity);
  p->SetInterpolationTypeToLinear();
  p->SetScalarOpacityUnitDistance(2.0);
}

inline void View(ReferenceScene& s, const double position[3], const double focal[3],
  const double up[3], bool parallel, double scaleOrAngle)
{
  s.Camera->SetPosition(position[0], position[1], position[2]);
  s.Camera->SetFocalPoint(focal[0], focal[1], focal[2]);
  s.Camera->SetViewUp(up[0], up[1], up[2]);
  s.Camera->SetParallelProjection(parallel);
  if (parallel)
  {
    s.Camera->SetParallelScale(scaleOrAngle);
  }
  else
  {
    s.Camera->SetViewAngle(scaleOrAngle);
  }
  s.ResetCamera = false; // the driver fits the clipping range once the input is set
}

inline void ClippingRange(ReferenceScene& s, double nearPlane, double farPlane)
{
  s.NearFar[0] = nearPlane;
  s.NearFar[1] = farPlane;
}

// Looks along `axis` (+-x/y/z) in parallel projection at the sphere [0, 62]^3 with pixel
// centres on integer coordinates: some rays run exactly inside the box's face planes (and in
// region or clip planes placed on integers).
inline void AxisView(ReferenceScene& s, int axis, double sign)
{
  s.Image = Sphere(32);
  const double c = 31.0;
  double position[3] = { c, c, c }, focal[3] = { c, c, c }, up[3] = { 0, 0, 0 };
  position[axis] = c + sign * 500.0;
  up[(axis + 1) % 3] = 1.0;
  // 64 pixels over 2 * 32 world units: pixel centres at c +- (k + 0.5), shifted half a pixel
  // across the view so that centres land on integers.
  for (int a = 0; a < 3; ++a)
  {
    if (a != axis)
    {
      position[a] += 0.5;
      focal[a] += 0.5;
    }
  }
  s.Width = s.Height = 64;
  View(s, position, focal, up, true, 32.0);
}

// Clip plane through `o` keeping the side `n` points to.
inline void Plane(
  ReferenceScene& s, double ox, double oy, double oz, double nx, double ny, double nz)
{
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(ox, oy, oz);
  plane->SetNormal(nx, ny, nz);
  s.Mapper->AddClippingPlane(plane);
}

// What RenderAgainstReference measured. Errors in 8-bit steps over the footprint.
struct ReferenceResult
{
  bool Compared = false, Drew = false, GLError = false;
  int Errors = 0; // errors the mapper reported
  std::string LastError;
  double RMSE = 0, MaxError = 0;
  long long Garbage = 0, Footprint = 0;
  int Worst[2] = { 0, 0 }; // pixel of the largest error
  double MapperSeconds = 0, ReferenceSeconds = 0;
  vtkSmartPointer<vtkImageData> Shot, Reference; // the mapper's RGB, the reference's RGBA
};

// Sets up a fresh mapper, property (SmoothProperty), volume and camera in `renderer`, lets
// `setUp` change the scene `s`, renders it with the mapper into `window`, then with the
// reference, and compares the two. `s` keeps the case's bounds afterwards; its pointers are
// cleared (the objects live only for the call).
inline ReferenceResult RenderAgainstReference(const std::function<void(ReferenceScene&)>& setUp,
  vtkRenderWindow* window, vtkRenderer* renderer, ReferenceScene& s)
{
  vtkNew<vtkMedVisRaycastMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  SmoothProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkCamera> camera;
  renderer->RemoveAllViewProps();
  renderer->SetActiveCamera(camera);
  renderer->AddVolume(volume);
  vtkNew<ErrorObserver> observer;
  observer->Watch(mapper);

  s = ReferenceScene();
  s.Property = property;
  s.Mapper = mapper;
  s.Volume = volume;
  s.Renderer = renderer;
  s.Camera = camera;
  setUp(s);
  if (!s.Image)
  {
    s.Image = Sphere();
  }
  mapper->SetInputData(s.Image);
  window->SetSize(s.Width, s.Height);
  if (s.ResetCamera)
  {
    camera->SetPosition(0.6, -0.5, 0.4);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    renderer->ResetCamera();
  }
  else if (s.NearFar[0] > 0.0)
  {
    camera->SetClippingRange(s.NearFar);
  }
  else
  {
    renderer->ResetCameraClippingRange(); // now that the mapper has its input's bounds
  }
  double spacing[3];
  s.Image->GetSpacing(spacing);
  double minSpacing = std::min(spacing[0], std::min(spacing[1], spacing[2]));
  const double* scale = volume->GetScale();
  minSpacing *= std::min(scale[0], std::min(scale[1], scale[2]));
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(s.StepVoxels * minSpacing);

  ReferenceResult r;
  auto t0 = std::chrono::steady_clock::now();
  window->Render();
  r.MapperSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.Drew = mapper->GetLastRenderDrew();
  r.GLError = glGetError() != GL_NO_ERROR;
  r.Shot = Capture(window);

  vtkNew<vtkMedVisReferenceRaycaster> reference;
  reference->SetRenderer(renderer);
  reference->SetVolume(volume);
  reference->SetStepsPerVoxel(s.ReferenceSteps);
  reference->SetSize(s.Width, s.Height);
  reference->SetPixelStride(s.ReferencePixelStride);
  const bool referenced = reference->Render();
  r.ReferenceSeconds = reference->GetRenderTime();
  r.Reference = reference->GetOutput();

  vtkNew<vtkMedVisImageMetrics> metrics;
  if (s.ReferencePixelStride > 1)
  {
    metrics->SetScoredPixels(reference->GetTracedPixels());
  }
  r.Compared = referenced && metrics->Compare(r.Shot, r.Reference);
  if (r.Compared)
  {
    r.RMSE = metrics->GetRMSE() * 255.0;
    r.MaxError = metrics->GetMaximumError() * 255.0;
    r.Garbage = metrics->GetNumberOfGarbagePixels() + metrics->GetNumberOfReferenceGarbagePixels();
    r.Footprint = metrics->GetNumberOfFootprintPixels();
    const int* at = metrics->GetMaximumErrorPosition();
    r.Worst[0] = at[0];
    r.Worst[1] = at[1];
  }
  r.Errors = observer->Errors;
  r.LastError = observer->LastError;
  renderer->RemoveAllViewProps();
  s.Property = nullptr;
  s.Mapper = nullptr;
  s.Volume = nullptr;
  s.Renderer = nullptr;
  s.Camera = nullptr;
  return r;
}
}

#endif
