#include "Private/vtkMedVisDICOMStackCorrection.h"

#include "vtkMath.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace medvis
{
namespace dicom
{
namespace
{
// Linear interpolation between the two input slices around each output position (along the
// normal), from `in` (inPos.size() slices of `plane` values) into `out`.
template <typename T>
void ResampleSlices(const T* in, T* out, vtkIdType plane, const std::vector<double>& inPos,
  const std::vector<double>& outPos)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(outPos.size()),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType m = b; m < e; ++m)
      {
        const double z = outPos[m];
        size_t k = std::upper_bound(inPos.begin(), inPos.end(), z) - inPos.begin();
        k = std::min(std::max<size_t>(k, 1), inPos.size() - 1);
        const double t =
          std::min(1.0, std::max(0.0, (z - inPos[k - 1]) / (inPos[k] - inPos[k - 1])));
        const T* a = in + (k - 1) * plane;
        const T* c = in + k * plane;
        T* o = out + m * plane;
        for (vtkIdType p = 0; p < plane; ++p)
        {
          const double v = (1.0 - t) * a[p] + t * c[p];
          o[p] = std::is_floating_point<T>::value ? static_cast<T>(v)
                                                  : static_cast<T>(std::floor(v + 0.5));
        }
      }
    });
}

// Bilinear in-plane shift of each slice by (dx[k], dy[k]) pixels: out(i, j) = in(i - dx, j - dy).
template <typename T>
void ShiftSlices(const T* in, T* out, int nx, int ny, int nz, const std::vector<double>& dx,
  const std::vector<double>& dy, T fill)
{
  vtkSMPTools::For(0, nz,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType k = b; k < e; ++k)
      {
        const T* s = in + k * vtkIdType(nx) * ny;
        T* o = out + k * vtkIdType(nx) * ny;
        for (int j = 0; j < ny; ++j)
        {
          const double y = j - dy[k];
          const int y0 = static_cast<int>(std::floor(y));
          const double ty = y - y0;
          for (int i = 0; i < nx; ++i)
          {
            const double x = i - dx[k];
            const int x0 = static_cast<int>(std::floor(x));
            const double tx = x - x0;
            if (x0 < 0 || y0 < 0 || x0 + 1 > nx - 1 || y0 + 1 > ny - 1)
            {
              // Exactly on the last row/column is still inside.
              if (x0 >= 0 && y0 >= 0 && x0 <= nx - 1 && y0 <= ny - 1 && tx == 0 && ty == 0)
              {
                o[vtkIdType(j) * nx + i] = s[vtkIdType(y0) * nx + x0];
              }
              else
              {
                o[vtkIdType(j) * nx + i] = fill;
              }
              continue;
            }
            const T* p = s + vtkIdType(y0) * nx + x0;
            const double v =
              (1 - ty) * ((1 - tx) * p[0] + tx * p[1]) + ty * ((1 - tx) * p[nx] + tx * p[nx + 1]);
            o[vtkIdType(j) * nx + i] = std::is_floating_point<T>::value
              ? static_cast<T>(v)
              : static_cast<T>(std::floor(v + 0.5));
          }
        }
      }
    });
}
}

void StackCorrection::TiltShifts(std::vector<double>& dx, std::vector<double>& dy) const
{
  const size_t count = this->Positions.size();
  dx.assign(count, 0.0);
  dy.assign(count, 0.0);
  for (size_t k = 0; k < count; ++k)
  {
    double d[3];
    vtkMath::Subtract(this->Positions[k].data(), this->Positions[0].data(), d);
    dx[k] = vtkMath::Dot(d, this->Row) / this->Spacing[0];
    dy[k] = vtkMath::Dot(d, this->Column) / this->Spacing[1];
  }
}

std::vector<double> StackCorrection::Heights() const
{
  std::vector<double> heights;
  for (const auto& p : this->Positions)
  {
    heights.push_back(
      vtkMath::Dot(p.data(), this->Normal) - vtkMath::Dot(this->Positions[0].data(), this->Normal));
  }
  return heights;
}

vtkSmartPointer<vtkDataArray> StackCorrection::operator()(vtkDataArray* slices) const
{
  vtkSmartPointer<vtkDataArray> scalars = slices;
  const int count = static_cast<int>(this->Positions.size());
  const vtkIdType plane = vtkIdType(this->Columns) * this->Rows;
  if (this->CorrectTilt)
  {
    double range[2];
    scalars->GetRange(range);
    std::vector<double> dx, dy;
    this->TiltShifts(dx, dy);
    vtkSmartPointer<vtkDataArray> shifted;
    shifted.TakeReference(scalars->NewInstance());
    shifted->SetNumberOfTuples(plane * count);
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(ShiftSlices(static_cast<VTK_TT*>(scalars->GetVoidPointer(0)),
        static_cast<VTK_TT*>(shifted->GetVoidPointer(0)), this->Columns, this->Rows, count, dx, dy,
        static_cast<VTK_TT>(range[0])));
    }
    scalars = shifted;
  }
  if (!this->OutputPositions.empty())
  {
    vtkSmartPointer<vtkDataArray> resampled;
    resampled.TakeReference(scalars->NewInstance());
    resampled->SetNumberOfTuples(plane * static_cast<vtkIdType>(this->OutputPositions.size()));
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(ResampleSlices(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
        static_cast<VTK_TT*>(resampled->GetVoidPointer(0)), plane, this->Heights(),
        this->OutputPositions));
    }
    scalars = resampled;
  }
  return scalars;
}
}
}
