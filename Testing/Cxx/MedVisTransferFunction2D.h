// A 2D transfer function (value x gradient magnitude) for the image tests, built from a box in
// data units (HU and HU per mm) so that a test reads as what it selects. The table's axes are
// the mapper's (vtkMedVisRaycastMapper.h, vtkMedVisReferenceRaycaster.h): texel i of nx sits at
// x = i / (nx - 1) over the value axis [lo, hi] (the window, or the data's finite range), texel j
// of ny at y = j / (ny - 1) over 0 .. 0.25 (hi - lo) / mean spacing.
#ifndef MedVisTransferFunction2D_h
#define MedVisTransferFunction2D_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>

namespace medvistest
{
// The y axis top of the 2D table in scalar units per world unit, as the mapper computes it.
inline double TransferFunction2DGradientTop(vtkImageData* data, double lo, double hi)
{
  double s[3];
  data->GetSpacing(s);
  const double mean = (std::abs(s[0]) + std::abs(s[1]) + std::abs(s[2])) / 3.0;
  return 0.25 * (hi - lo) / (mean > 0.0 ? mean : 1.0);
}

// Ramp from 0 (at a - ramp) to 1 (at a), flat to b, back to 0 at b + ramp.
inline double BoxRamp(double x, double a, double b, double ramp)
{
  if (x < a)
  {
    return ramp > 0.0 ? std::max(0.0, 1.0 - (a - x) / ramp) : 0.0;
  }
  if (x > b)
  {
    return ramp > 0.0 ? std::max(0.0, 1.0 - (x - b) / ramp) : 0.0;
  }
  return 1.0;
}

// An nx x ny RGBA float table: colour `rgb` and opacity `alpha` inside the box
// [v0, v1] x [g0, g1] (values, |g|), falling off linearly over vRamp / gRamp, zero elsewhere.
inline vtkSmartPointer<vtkImageData> MakeBoxTransferFunction2D(int nx, int ny, double lo, double hi,
  double gradientTop, double v0, double v1, double vRamp, double g0, double g1, double gRamp,
  const double rgb[3], double alpha)
{
  auto table = vtkSmartPointer<vtkImageData>::New();
  table->SetDimensions(nx, ny, 1);
  table->AllocateScalars(VTK_FLOAT, 4);
  float* p = static_cast<float*>(table->GetScalarPointer());
  for (int j = 0; j < ny; ++j)
  {
    const double g = gradientTop * j / (ny - 1.0);
    for (int i = 0; i < nx; ++i, p += 4)
    {
      const double v = lo + (hi - lo) * i / (nx - 1.0);
      p[0] = static_cast<float>(rgb[0]);
      p[1] = static_cast<float>(rgb[1]);
      p[2] = static_cast<float>(rgb[2]);
      p[3] = static_cast<float>(alpha * BoxRamp(v, v0, v1, vRamp) * BoxRamp(g, g0, g1, gRamp));
    }
  }
  return table;
}
}

#endif
