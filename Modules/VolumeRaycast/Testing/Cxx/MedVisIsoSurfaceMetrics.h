// Hit-position error of an isosurface picture against an exact sphere, from its depth image and
// the camera: what the isosurface accuracy figure of issue 7 is measured with, for the
// reference (vtkMedVisReferenceRaycaster::GetDepth()) and for a GPU mapper (the window's
// z-buffer, vtkRenderWindow::GetZbufferData, in the same [0, 1] window-depth convention).
//
// Each pixel (x, y) with depth z < 1 is unprojected at its centre (x + 0.5, y + 0.5) and NDC
// z_ndc = 2 z - 1 through the inverse of the camera's composite projection (aspect = width /
// height, NDC z in [-1, 1]) into a world point p. Two errors, in world units and in voxels:
//  - radial: | |p - Center| - Radius |, the distance of the hit from the sphere;
//  - along the ray: |p - q| with q the exact first intersection of the pixel's ray with the
//    sphere (pixels whose exact ray misses the sphere, or grazes it within SilhouetteBand voxels
//    of the rim, are left out of this one: there a tiny radial error is a long way along the ray).
// Coverage: pixels where the exact ray hits the sphere (outside the band) but the depth says
// nothing was hit are "missing", hits where the exact ray misses (outside the band) "extra".
#ifndef MedVisIsoSurfaceMetrics_h
#define MedVisIsoSurfaceMetrics_h

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace medvistest
{
struct SphereHitErrors
{
  int Hits = 0;           // pixels with a depth < 1
  int ScoredAlongRay = 0; // hits scored along the ray (outside the silhouette band)
  int Missing = 0;
  int Extra = 0;
  double MaxRadial = 0.0, RMSRadial = 0.0;     // voxels
  double MaxAlongRay = 0.0, RMSAlongRay = 0.0; // voxels
  double MeanSignedRadial = 0.0;               // voxels, > 0: hits outside the sphere

  void Print(const char* what) const
  {
    std::printf("%s: %d hits, radial error max %.5f rms %.5f mean %+.5f voxel, along-ray max "
                "%.5f rms %.5f voxel (%d scored), %d missing, %d extra\n",
      what, this->Hits, this->MaxRadial, this->RMSRadial, this->MeanSignedRadial, this->MaxAlongRay,
      this->RMSAlongRay, this->ScoredAlongRay, this->Missing, this->Extra);
  }
};

// `depth`: one-component image of the picture's size (float, double or anything
// GetComponent reads), window depth in [0, 1], 1 (or more) = no hit. `center`, `radius`: the
// exact sphere in world coordinates; `voxelSize`: world length of one voxel (for the units).
inline SphereHitErrors MeasureSphereHits(vtkImageData* depth, vtkCamera* camera,
  const double center[3], double radius, double voxelSize, double silhouetteBand = 0.5)
{
  SphereHitErrors e;
  int dims[3];
  depth->GetDimensions(dims);
  vtkDataArray* z = depth->GetPointData()->GetScalars();
  const int width = dims[0], height = dims[1];
  vtkMatrix4x4* worldToNdc =
    camera->GetCompositeProjectionTransformMatrix(static_cast<double>(width) / height, -1.0, 1.0);
  double inverse[16];
  vtkMatrix4x4::Invert(&worldToNdc->Element[0][0], inverse);
  auto unproject = [&](double nx, double ny, double nz, double p[3])
  {
    const double in[4] = { nx, ny, nz, 1.0 };
    double out[4];
    vtkMatrix4x4::MultiplyPoint(inverse, in, out);
    for (int a = 0; a < 3; ++a)
    {
      p[a] = out[a] / out[3];
    }
  };
  const double band = silhouetteBand * voxelSize;
  double sumRadial2 = 0.0, sumRadial = 0.0, sumAlong2 = 0.0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const double nx = (x + 0.5) / width * 2.0 - 1.0, ny = (y + 0.5) / height * 2.0 - 1.0;
      double a[3], b[3];
      unproject(nx, ny, -1.0, a);
      unproject(nx, ny, 1.0, b);
      double d[3], oc[3];
      for (int k = 0; k < 3; ++k)
      {
        d[k] = b[k] - a[k];
        oc[k] = a[k] - center[k];
      }
      const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const double dLength = std::sqrt(dd);
      // Closest approach of the ray's line to the centre, and the exact first intersection.
      const double tc = -(oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2]) / dd;
      double closest2 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const double c = oc[k] + tc * d[k];
        closest2 += c * c;
      }
      const double closest = std::sqrt(closest2);
      const bool exactHit = closest < radius;
      const bool inBand = std::abs(closest - radius) <= band;
      const double zValue = z->GetComponent(static_cast<vtkIdType>(y) * width + x, 0);
      const bool hit = zValue < 1.0;
      if (!hit)
      {
        if (exactHit && !inBand)
        {
          ++e.Missing;
        }
        continue;
      }
      ++e.Hits;
      if (!exactHit && !inBand)
      {
        ++e.Extra;
      }
      double p[3];
      unproject(nx, ny, 2.0 * zValue - 1.0, p);
      const double r = std::sqrt((p[0] - center[0]) * (p[0] - center[0]) +
        (p[1] - center[1]) * (p[1] - center[1]) + (p[2] - center[2]) * (p[2] - center[2]));
      const double radial = (r - radius) / voxelSize;
      e.MaxRadial = std::max(e.MaxRadial, std::abs(radial));
      sumRadial2 += radial * radial;
      sumRadial += radial;
      if (exactHit && !inBand)
      {
        const double t = tc - std::sqrt(radius * radius - closest2) / dLength;
        double along2 = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          const double q = a[k] + t * d[k];
          along2 += (p[k] - q) * (p[k] - q);
        }
        const double along = std::sqrt(along2) / voxelSize;
        e.MaxAlongRay = std::max(e.MaxAlongRay, along);
        sumAlong2 += along * along;
        ++e.ScoredAlongRay;
      }
    }
  }
  if (e.Hits > 0)
  {
    e.RMSRadial = std::sqrt(sumRadial2 / e.Hits);
    e.MeanSignedRadial = sumRadial / e.Hits;
  }
  if (e.ScoredAlongRay > 0)
  {
    e.RMSAlongRay = std::sqrt(sumAlong2 / e.ScoredAlongRay);
  }
  return e;
}

// The window's depth buffer after a render, as a one-component float image of the window's size
// (pixel (0, 0) at the lower left): what MeasureSphereHits reads for a GPU mapper. The renderer
// must cover the whole window (its viewport is what the camera's projection maps to).
inline vtkSmartPointer<vtkImageData> CaptureDepth(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkFloatArray> z;
  window->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, z);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(size[0], size[1], 1);
  image->GetPointData()->SetScalars(z);
  return image;
}

// The radius where the analytic sphere phantom (vtkMedVisAnalyticPhantomSource::SPHERE,
// Value * s(r), cosine shell of width W beyond R) takes the iso value c, 0 < c < Value:
// r = R + W / pi * acos(2 c / Value - 1); exactly R + W/2 for c = Value / 2.
inline double SphereIsoRadius(double isoValue, double value, double radius, double shellWidth)
{
  const double u = std::min(1.0, std::max(-1.0, 2.0 * isoValue / value - 1.0));
  return radius + shellWidth / 3.14159265358979323846 * std::acos(u);
}
}

#endif
