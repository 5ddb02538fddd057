// Comparisons of the render-to-image and image-space level-of-detail tests: colour images
// (8-bit captures or RenderToImage colour images, premultiplied over black) against each other
// and against the reference raycaster's float pictures, window depth against the reference's
// depth (in window depth and in world units along the ray), and a bilinear upscale on the CPU
// with the mapper's own mapping (texel centres on the rays' NDC positions).
#ifndef MedVisOffscreenCompare_h
#define MedVisOffscreenCompare_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace medvistest
{
// RMSE, largest error (both in 8-bit steps, over the RGB channels) and the pixels compared.
struct ColorError
{
  double Rmse = 0.0;
  double Max = 0.0;
  long long Pixels = 0;
  long long Lit = 0; // pixels where either image is not black
};

// One channel in [0, 1] of an image of unsigned char (scaled) or float (as is) values.
inline double Channel(vtkImageData* image, vtkIdType pixel, int c)
{
  vtkDataArray* s = image->GetPointData()->GetScalars();
  const double v = s->GetComponent(pixel, c);
  return s->GetDataType() == VTK_UNSIGNED_CHAR ? v / 255.0 : v;
}

// RGB of `a` against `b` (same size, else Pixels stays 0).
inline ColorError CompareColor(vtkImageData* a, vtkImageData* b)
{
  ColorError e;
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
  {
    return e;
  }
  const vtkIdType n = static_cast<vtkIdType>(da[0]) * da[1];
  double sum = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    bool lit = false;
    for (int c = 0; c < 3; ++c)
    {
      const double x = Channel(a, i, c), y = Channel(b, i, c);
      lit = lit || x > 0.0 || y > 0.0;
      const double d = 255.0 * std::abs(x - y);
      e.Max = std::max(e.Max, d);
      sum += d * d;
    }
    e.Lit += lit ? 1 : 0;
  }
  e.Pixels = n;
  e.Rmse = std::sqrt(sum / (3.0 * std::max<vtkIdType>(1, n)));
  return e;
}

// Bilinear upscale of `grid` (RGBA or RGB, any type) to width x height with the mapper's mapping:
// window pixel centre (x + 0.5) / width lands at grid coordinate that times the grid width,
// texel centres at i + 0.5, clamped at the edges (the target's ClampToEdge). Float RGB out.
inline vtkSmartPointer<vtkImageData> Upscale(vtkImageData* grid, int width, int height)
{
  int g[3];
  grid->GetDimensions(g);
  vtkNew<vtkFloatArray> out;
  out->SetNumberOfComponents(3);
  out->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const double gx = (x + 0.5) / width * g[0] - 0.5, gy = (y + 0.5) / height * g[1] - 0.5;
      const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
      const double fx = gx - x0, fy = gy - y0;
      for (int c = 0; c < 3; ++c)
      {
        double v = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          const int xi = std::min(g[0] - 1, std::max(0, x0 + (k & 1)));
          const int yi = std::min(g[1] - 1, std::max(0, y0 + (k >> 1)));
          const double w = ((k & 1) ? fx : 1.0 - fx) * ((k >> 1) ? fy : 1.0 - fy);
          v += w * Channel(grid, static_cast<vtkIdType>(yi) * g[0] + xi, c);
        }
        out->SetComponent(static_cast<vtkIdType>(y) * width + x, c, v);
      }
    }
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(out);
  return image;
}

// Depth against the reference's: over the pixels where both hit (< 1), the largest and the mean
// difference in window depth and in world units along the pixel's ray; `OnlyOne` counts the
// pixels where exactly one of the two hits.
struct DepthError
{
  double MaxWindow = 0.0;
  double MeanWindow = 0.0;
  double MaxWorld = 0.0;
  double MeanWorld = 0.0;
  double MedianWorld = 0.0;
  double P95World = 0.0; // 95th percentile
  long long Both = 0;
  long long OnlyOne = 0;
};

// World point of pixel (x, y) of a width x height view at window depth z.
inline void Unproject(
  vtkRenderer* renderer, int width, int height, int x, int y, double z, double world[3])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> m;
  m->DeepCopy(camera->GetCompositeProjectionTransformMatrix(width / double(height), -1.0, 1.0));
  m->Invert();
  const double ndc[4] = { (x + 0.5) / width * 2.0 - 1.0, (y + 0.5) / height * 2.0 - 1.0,
    2.0 * z - 1.0, 1.0 };
  double p[4];
  m->MultiplyPoint(ndc, p);
  for (int k = 0; k < 3; ++k)
  {
    world[k] = p[k] / p[3];
  }
}

inline DepthError CompareDepth(vtkRenderer* renderer, vtkImageData* test, vtkImageData* reference)
{
  DepthError e;
  int d[3];
  test->GetDimensions(d);
  vtkDataArray* a = test->GetPointData()->GetScalars();
  vtkDataArray* b = reference->GetPointData()->GetScalars();
  if (a->GetNumberOfTuples() != b->GetNumberOfTuples())
  {
    e.OnlyOne = -1;
    return e;
  }
  std::vector<double> worlds;
  for (int y = 0; y < d[1]; ++y)
  {
    for (int x = 0; x < d[0]; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(y) * d[0] + x;
      const double za = a->GetComponent(i, 0), zb = b->GetComponent(i, 0);
      if ((za < 1.0) != (zb < 1.0))
      {
        ++e.OnlyOne;
      }
      if (!(za < 1.0 && zb < 1.0))
      {
        continue;
      }
      double pa[3], pb[3];
      Unproject(renderer, d[0], d[1], x, y, za, pa);
      Unproject(renderer, d[0], d[1], x, y, zb, pb);
      const double world = std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb));
      e.MaxWindow = std::max(e.MaxWindow, std::abs(za - zb));
      e.MeanWindow += std::abs(za - zb);
      e.MaxWorld = std::max(e.MaxWorld, world);
      e.MeanWorld += world;
      worlds.push_back(world);
      ++e.Both;
    }
  }
  e.MeanWindow /= std::max<long long>(1, e.Both);
  e.MeanWorld /= std::max<long long>(1, e.Both);
  if (!worlds.empty())
  {
    std::sort(worlds.begin(), worlds.end());
    e.MedianWorld = worlds[worlds.size() / 2];
    e.P95World = worlds[std::min(worlds.size() - 1, worlds.size() * 95 / 100)];
  }
  return e;
}

// An opaque green box of 40 mm, 45% of the way from the focal point to the camera: the occluder
// both offscreen tests hide part of the head behind. Added to `renderer`; returned to remove it.
inline vtkSmartPointer<vtkActor> AddOccluderBox(vtkRenderer* renderer)
{
  double focal[3], position[3], between[3];
  renderer->GetActiveCamera()->GetFocalPoint(focal);
  renderer->GetActiveCamera()->GetPosition(position);
  for (int k = 0; k < 3; ++k)
  {
    between[k] = focal[k] + 0.45 * (position[k] - focal[k]);
  }
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(between);
  cube->SetXLength(40.0);
  cube->SetYLength(40.0);
  cube->SetZLength(40.0);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(cubeMapper);
  actor->GetProperty()->SetColor(0.2, 0.8, 0.3);
  renderer->AddActor(actor);
  return actor;
}
}

#endif
