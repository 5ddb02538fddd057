#include "Private/vtkMedVisOverlayBricks.h"

#include "Private/vtkMedVisParallelFor.h"
#include "vtkDataArray.h"
#include "vtkType.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>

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
          bool any = false;
          T vlo = T(), vhi = T();
          if (reached)
          {
            for (int kk = i0[2]; kk <= i1[2]; ++kk)
            {
              for (int jj = i0[1]; jj <= i1[1]; ++jj)
              {
                const T* line = voxels + (static_cast<vtkIdType>(kk) * d[1] + jj) * d[0];
                for (int ii = i0[0]; ii <= i1[0]; ++ii)
                {
                  const T v = line[ii];
                  if (IsNaN(v))
                  {
                    continue;
                  }
                  if (!any)
                  {
                    vlo = vhi = v;
                    any = true;
                  }
                  else
                  {
                    vlo = std::min(vlo, v);
                    vhi = std::max(vhi, v);
                  }
                }
              }
            }
          }
          float* pair = codes + 2 * ((static_cast<vtkIdType>(bz * ny + by) * nx + bx) * nc + k);
          if (!any)
          {
            pair[0] = 1.0f; // empty: min > max
            pair[1] = 0.0f;
            continue;
          }
          // Data -> the sampler's value, widened by a float step either way.
          const double a = (static_cast<double>(vlo) - enc.Offset) / enc.Scale;
          const double z = (static_cast<double>(vhi) - enc.Offset) / enc.Scale;
          const float fa = static_cast<float>(std::min(a, z)),
                      fz = static_cast<float>(std::max(a, z));
          pair[0] = std::nextafter(fa, -std::numeric_limits<float>::infinity());
          pair[1] = std::nextafter(fz, std::numeric_limits<float>::infinity());
        }
      }
    });
}
}

bool medvis::BuildOverlayBricks(const OverlaySetUp& overlays, const TextureEncoding* encodings,
  const BrickGrid& mainLevel, BrickGrid& out)
{
  const auto start = std::chrono::steady_clock::now();
  out.BrickSize = mainLevel.BrickSize;
  for (int a = 0; a < 3; ++a)
  {
    out.Dims[a] = mainLevel.Dims[a];
  }
  out.CodeType = VTK_FLOAT;
  out.Components = static_cast<int>(overlays.Inputs.size());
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
      vtkTemplateMacro(Ranges(static_cast<const VTK_TT*>(voxels), o, encodings[k], k, out));
      default:
        return false;
    }
  }
  out.Bytes = static_cast<long long>(out.Codes.size());
  out.BuildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}
