// Sub-voxel label boundaries (issue 15 item 2, "beyond VTK"): a sphere voxelised into a label
// map (label 1 where a voxel centre lies inside the exact sphere), drawn opaque over a volume the
// property's own functions leave transparent, under a parallel camera from an oblique direction.
// The silhouette's radius is measured along 720 directions around the projected centre (the 0.5
// crossing of the grey image, bilinear, 1/8-pixel steps) and compared with the exact sphere's
// radius: RMS and largest error in voxels, for ours with SmoothLabelBoundaries (the default),
// ours with nearest labels, and VTK's vtkGPUVolumeRayCastMapper with the same label map (nearest,
// its staircase). Ours must beat VTK's, and stay within a stated bound.
#include "MedVisTestHelpers.h"

#include "vtkColorTransferFunction.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>

namespace
{
constexpr int N = 32;
constexpr int Size = 256;
constexpr double Radius = 9.3;                     // voxels (spacing 1)
const double Centre[3] = { 15.3, 15.6, 15.2 };     // off the voxel centres
const double ViewDirection[3] = { 1.0, 0.7, 0.4 }; // oblique: no axis-aligned luck
constexpr double ParallelScale = 16.0;             // world units, half the view height

struct Errors
{
  double RMS = 0.0, Max = 0.0, Mean = 0.0;
  bool Valid = false;
};

// Bilinear grey value of the capture at (x, y) pixels (pixel centres at integers).
double Grey(vtkImageData* image, double x, double y)
{
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= Size || y0 + 1 >= Size)
  {
    return 0.0;
  }
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int i, int j) { return medvistest::Pixel(image, i, j, 0); };
  return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) +
    (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
}

Errors Silhouette(vtkRenderer* renderer, vtkImageData* image)
{
  Errors e;
  double display[3];
  renderer->SetWorldPoint(Centre[0], Centre[1], Centre[2], 1.0);
  renderer->WorldToDisplay();
  renderer->GetDisplayPoint(display);
  const double pixelsPerVoxel = Size / (2.0 * ParallelScale);
  const int directions = 720;
  double sum2 = 0.0, sum = 0.0;
  for (int d = 0; d < directions; ++d)
  {
    const double a = 2.0 * 3.14159265358979323846 * d / directions;
    const double ux = std::cos(a), uy = std::sin(a);
    if (Grey(image, display[0], display[1]) < 0.5)
    {
      return e; // the sphere was not drawn
    }
    // Outward in 1/8-pixel steps to the first crossing of 0.5, then linear between the two.
    double prev = 1.0, r = -1.0;
    for (int k = 1; k < 8 * Size / 2; ++k)
    {
      const double g = Grey(image, display[0] + ux * k / 8.0, display[1] + uy * k / 8.0);
      if (g < 0.5)
      {
        r = (k - 1 + (prev - 0.5) / (prev - g)) / 8.0;
        break;
      }
      prev = g;
    }
    if (r < 0.0)
    {
      return e;
    }
    const double error = r / pixelsPerVoxel - Radius;
    sum += error;
    sum2 += error * error;
    e.Max = std::max(e.Max, std::abs(error));
  }
  e.Mean = sum / directions;
  e.RMS = std::sqrt(sum2 / directions);
  e.Valid = true;
  return e;
}
}

int TestMedVisLabelBoundaryVTK(int, char*[])
{
  vtkNew<vtkImageData> volume; // constant 100: only the label shows
  volume->SetDimensions(N, N, N);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::fill_n(static_cast<unsigned char*>(volume->GetScalarPointer()), N * N * N, 100);
  vtkNew<vtkImageData> labels;
  labels->SetDimensions(N, N, N);
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* l = static_cast<unsigned char*>(labels->GetScalarPointer());
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
      {
        const double dx = i - Centre[0], dy = j - Centre[1], dz = k - Centre[2];
        l[(k * N + j) * N + i] = dx * dx + dy * dy + dz * dz < Radius * Radius ? 1 : 0;
      }

  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> gray;
  gray->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  gray->AddRGBPoint(255.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> none;
  none->AddPoint(0.0, 0.0);
  none->AddPoint(255.0, 0.0);
  property->SetColor(gray);
  property->SetScalarOpacity(none);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkColorTransferFunction> white;
  white->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  white->AddRGBPoint(255.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opaque;
  opaque->AddPoint(0.0, 1.0);
  opaque->AddPoint(255.0, 1.0);
  property->SetLabelColor(1, white);
  property->SetLabelScalarOpacity(1, opaque);

  vtkNew<vtkMedVisRaycastMapper> ours;
  vtkNew<vtkGPUVolumeRayCastMapper> theirs;
  for (vtkVolumeMapper* m :
    { static_cast<vtkVolumeMapper*>(ours), static_cast<vtkVolumeMapper*>(theirs) })
  {
    m->SetInputData(volume);
  }
  ours->SetMaskInput(labels);
  ours->SetMaskTypeToLabelMap();
  ours->AutoAdjustSampleDistancesOff();
  ours->SetSampleDistance(0.1);
  theirs->SetMaskInput(labels);
  theirs->SetMaskTypeToLabelMap();
  theirs->AutoAdjustSampleDistancesOff();
  theirs->SetSampleDistance(0.1f);

  medvistest::VolumeScene scene(ours, property, Size, Size);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(Centre);
  camera->SetPosition(Centre[0] + 100 * ViewDirection[0], Centre[1] + 100 * ViewDirection[1],
    Centre[2] + 100 * ViewDirection[2]);
  camera->SetViewUp(0, 0, 1);
  camera->SetParallelScale(ParallelScale);
  camera->SetClippingRange(1.0, 300.0);

  scene.Window->Render();
  const Errors smooth = Silhouette(scene.Renderer, medvistest::Capture(scene.Window));
  CHECK(ours->GetLastRenderDrew());
  ours->SmoothLabelBoundariesOff();
  scene.Window->Render();
  const Errors nearest = Silhouette(scene.Renderer, medvistest::Capture(scene.Window));
  scene.Volume->SetMapper(theirs);
  scene.Window->Render();
  const Errors vtk = Silhouette(scene.Renderer, medvistest::Capture(scene.Window));

  std::printf(
    "silhouette radius error of a voxelised sphere (R = %.1f voxels), in voxels:\n", Radius);
  std::printf("  ours, sub-voxel labels : rms %.3f  max %.3f  mean %+.3f\n", smooth.RMS, smooth.Max,
    smooth.Mean);
  std::printf("  ours, nearest labels   : rms %.3f  max %.3f  mean %+.3f\n", nearest.RMS,
    nearest.Max, nearest.Mean);
  std::printf(
    "  VTK GPU mapper         : rms %.3f  max %.3f  mean %+.3f\n", vtk.RMS, vtk.Max, vtk.Mean);
  CHECK(smooth.Valid && nearest.Valid && vtk.Valid);
  CHECK(smooth.RMS < vtk.RMS);
  CHECK(smooth.Max < vtk.Max);
  CHECK(smooth.RMS <= 0.25);
  return medvistest::Failures() == 0 ? 0 : 1;
}
