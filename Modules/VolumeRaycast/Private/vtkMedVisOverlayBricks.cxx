#include "Private/vtkMedVisOverlayBricks.h"

#include "Private/vtkMedVisParallelFor.h"
#include "vtkDataArray.h"
#include "vtkType.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace
{
template <typename T>
bool IsNaN(T v)
{
  if constexpr (std::is_floating_point<T>::value)
  {
    return std::isnan(v);
  }
  else
  {
    (void)v;
    return false;
  }
}

// Data range [vlo, vhi] -> the sampler's values, widened by a float step either way.
template <typename T>
void SamplerRange(T vlo, T vhi, const medvis::TextureEncoding& enc, float* pair)
{
  const double a = (static_cast<double>(vlo) - enc.Offset) / enc.Scale;
  const double z = (static_cast<double>(vhi) - enc.Offset) / enc.Scale;
  const float fa = static_cast<float>(std::min(a, z)), fz = static_cast<float>(std::max(a, z));
  pair[0] = std::nextafter(fa, -std::numeric_limits<float>::infinity());
  pair[1] = std::nextafter(fz, std::numeric_limits<float>::infinity());
}

// The range of the non-NaN values seen; written as a sampler-value pair, or "none" (min > max).
template <typename T>
struct ValueRange
{
  bool Any = false;
  T Lo = T(), Hi = T();

  void Add(T v)
  {
    if (IsNaN(v))
    {
      return;
    }
    this->Lo = this->Any ? std::min(this->Lo, v) : v;
    this->Hi = this->Any ? std::max(this->Hi, v) : v;
    this->Any = true;
  }
  void Write(const medvis::TextureEncoding& enc, float* pair) const
  {
    if (!this->Any)
    {
      pair[0] = 1.0f; // none: min > max
      pair[1] = 0.0f;
      return;
    }
    SamplerRange(this->Lo, this->Hi, enc, pair);
  }
};

// Overlay k (voxels of type T) over every brick of the grid `g` (component k of each pair).
template <typename T>
void Ranges(const T* voxels, const medvis::OverlayInput& o, const medvis::TextureEncoding& enc,
  int k, medvis::BrickGrid& g)
{
  const int nx = g.Dims[0], ny = g.Dims[1], nz = g.Dims[2], nc = g.Components;
  const int size = g.BrickSize;
  const int* d = o.Dims;
  const glm::dmat4& m = o.FromMainIndex;
  float* codes = reinterpret_cast<float*>(g.Codes.data());
  medvis::ParallelFor(0, static_cast<vtkIdType>(ny) * nz,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType row = begin; row < end; ++row)
      {
        const int by = static_cast<int>(row % ny), bz = static_cast<int>(row / ny);
        for (int bx = 0; bx < nx; ++bx)
        {
          // The brick's index box, one voxel wider, into the overlay's index frame.
          const int b[3] = { bx, by, bz };
          glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-lo);
          for (int corner = 0; corner < 8; ++corner)
          {
            glm::dvec4 p(0.0, 0.0, 0.0, 1.0);
            for (int a = 0; a < 3; ++a)
            {
              p[a] = (corner >> a & 1) ? (b[a] + 1) * size + 1.0 : b[a] * size - 1.0;
            }
            const glm::dvec3 q(m * p);
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
          }
          int i0[3], i1[3];
          bool reached = true;
          for (int a = 0; a < 3; ++a)
          {
            i0[a] = static_cast<int>(std::max(0.0, std::floor(lo[a]) - 1.0));
            i1[a] = static_cast<int>(std::min(d[a] - 1.0, std::ceil(hi[a]) + 1.0));
            reached = reached && i0[a] <= i1[a] && hi[a] >= -2.0 && lo[a] <= d[a] + 1.0;
          }
          ValueRange<T> range;
          if (reached)
          {
            for (int kk = i0[2]; kk <= i1[2]; ++kk)
            {
              for (int jj = i0[1]; jj <= i1[1]; ++jj)
              {
                const T* line = voxels + (static_cast<vtkIdType>(kk) * d[1] + jj) * d[0];
                for (int ii = i0[0]; ii <= i1[0]; ++ii)
                {
                  range.Add(line[ii]);
                }
              }
            }
          }
          range.Write(enc, codes + 2 * ((static_cast<vtkIdType>(bz * ny + by) * nx + bx) * nc + k));
        }
      }
    });
}

// Overlay k's range over the voxels a sample outside input 0's brick cover can read (see the
// header): voxel x (overlay index) lies at FromMainIndex^-1 x in input 0's index frame; a sample
// reading it lies within r_a = sum_c |inverse[c][a]| of there along input 0's axis a (one
// overlay voxel along each of its axes), so it can be outside the cover only where x_a - r_a - 1
// < 0 or x_a + r_a + 1 > cover_a on some axis.
template <typename T>
void OutsideRange(const T* voxels, const medvis::OverlayInput& o,
  const medvis::TextureEncoding& enc, const medvis::BrickGrid& g, float pair[2], bool& holdsNaN)
{
  holdsNaN = false;
  const glm::dmat4 toMain = glm::inverse(o.FromMainIndex);
  glm::dvec3 lo, hi;
  for (int a = 0; a < 3; ++a)
  {
    const double r = std::abs(toMain[0][a]) + std::abs(toMain[1][a]) + std::abs(toMain[2][a]);
    lo[a] = r + 1.0;
    hi[a] = static_cast<double>(g.Dims[a]) * g.BrickSize - r - 1.0;
  }
  const int* d = o.Dims;
  ValueRange<T> range;
  for (int kk = 0; kk < d[2]; ++kk)
  {
    for (int jj = 0; jj < d[1]; ++jj)
    {
      const T* line = voxels + (static_cast<vtkIdType>(kk) * d[1] + jj) * d[0];
      const glm::dvec3 rowStart(toMain * glm::dvec4(0.0, jj, kk, 1.0));
      const glm::dvec3 step(toMain[0]);
      for (int ii = 0; ii < d[0]; ++ii)
      {
        holdsNaN = holdsNaN || IsNaN(line[ii]);
        const glm::dvec3 x = rowStart + static_cast<double>(ii) * step;
        const bool inner =
          x.x >= lo.x && x.y >= lo.y && x.z >= lo.z && x.x <= hi.x && x.y <= hi.y && x.z <= hi.z;
        if (!inner)
        {
          range.Add(line[ii]);
        }
      }
    }
  }
  range.Write(enc, pair);
}
}

bool medvis::BuildOverlayBricks(const OverlaySetUp& overlays, const TextureEncoding* encodings,
  const BrickGrid& mainLevel, BrickGrid& out, std::vector<float>& outside,
  std::vector<unsigned char>& holdsNaN)
{
  const auto start = std::chrono::steady_clock::now();
  out.BrickSize = mainLevel.BrickSize;
  for (int a = 0; a < 3; ++a)
  {
    out.Dims[a] = mainLevel.Dims[a];
  }
  out.CodeType = VTK_FLOAT;
  out.Components = static_cast<int>(overlays.Inputs.size());
  outside.assign(2 * out.Components, 0.0f);
  holdsNaN.assign(out.Components, 0);
  out.Codes.assign(static_cast<size_t>(out.Dims[0]) * out.Dims[1] * out.Dims[2] * out.Components *
      2 * sizeof(float),
    0);
  for (int k = 0; k < out.Components; ++k)
  {
    const OverlayInput& o = overlays.Inputs[k];
    if (!o.Scalars->HasStandardMemoryLayout())
    {
      return false; // (the mapper then draws without skipping: exact)
    }
    void* voxels = o.Scalars->GetVoidPointer(0);
    switch (o.Scalars->GetDataType())
    {
      vtkTemplateMacro(bool nan = false;
                       Ranges(static_cast<const VTK_TT*>(voxels), o, encodings[k], k, out);
                       OutsideRange(static_cast<const VTK_TT*>(voxels), o, encodings[k], out,
                         &outside[2 * k], nan);
                       holdsNaN[k] = nan ? 1 : 0;);
      default:
        return false;
    }
  }
  out.Bytes = static_cast<long long>(out.Codes.size());
  out.BuildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}
