#include "Private/vtkMedVisBrickGrid.h"

#include "Private/vtkMedVisParallelFor.h"
#include "vtkDataArray.h"
#include "vtkType.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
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

// Source type T, code type C: code = C(value - offset) for integer codes, float(value) else.
// Interleaved components: component c of brick b is stored at pair (b * Components + c).
template <typename T, typename C>
void Build(const T* voxels, const int dims[3], int brickSize, double offset, medvis::BrickGrid& g)
{
  const int nx = g.Dims[0], ny = g.Dims[1], nz = g.Dims[2];
  const int nc = g.Components;
  C* codes = reinterpret_cast<C*>(g.Codes.data());
  const long long lineValues = static_cast<long long>(dims[0]) * nc;
  const long long sliceValues = lineValues * dims[1];
  // One task per row of bricks along x: each reads its own voxels and writes its own codes.
  medvis::ParallelFor(0, static_cast<vtkIdType>(ny) * nz,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType row = begin; row < end; ++row)
      {
        const int by = static_cast<int>(row % ny);
        const int bz = static_cast<int>(row / ny);
        const int j0 = std::max(0, by * brickSize - 1);
        const int j1 = std::min(dims[1] - 1, (by + 1) * brickSize + 1);
        const int k0 = std::max(0, bz * brickSize - 1);
        const int k1 = std::min(dims[2] - 1, (bz + 1) * brickSize + 1);
        for (int bx = 0; bx < nx; ++bx)
        {
          const int i0 = std::max(0, bx * brickSize - 1);
          const int i1 = std::min(dims[0] - 1, (bx + 1) * brickSize + 1);
          for (int c = 0; c < nc; ++c)
          {
            bool any = false;
            T lo = T(), hi = T();
            for (int k = k0; k <= k1; ++k)
            {
              for (int j = j0; j <= j1; ++j)
              {
                const T* line = voxels + k * sliceValues + static_cast<long long>(j) * lineValues;
                for (int i = i0; i <= i1; ++i)
                {
                  const T v = line[static_cast<long long>(i) * nc + c];
                  if (IsNaN(v))
                  {
                    continue;
                  }
                  if (!any)
                  {
                    lo = hi = v;
                    any = true;
                  }
                  else
                  {
                    lo = v < lo ? v : lo;
                    hi = v > hi ? v : hi;
                  }
                }
              }
            }
            C* out = codes + 2 * ((static_cast<long long>(row) * nx + bx) * nc + c);
            if (std::is_floating_point<C>::value)
            {
              // Empty (all NaN): min > max, which the shader reads as "nothing here".
              out[0] =
                any ? static_cast<C>(lo) : static_cast<C>(std::numeric_limits<float>::infinity());
              out[1] =
                any ? static_cast<C>(hi) : static_cast<C>(-std::numeric_limits<float>::infinity());
            }
            else
            {
              out[0] = static_cast<C>(static_cast<double>(lo) - offset);
              out[1] = static_cast<C>(static_cast<double>(hi) - offset);
            }
          }
        }
      }
    });
}

template <typename T, typename C>
void BuildTyped(
  void* raw, const int dims[3], int brickSize, double offset, medvis::BrickGrid& g, C*)
{
  Build<T, C>(static_cast<const T*>(raw), dims, brickSize, offset, g);
}

template <typename C>
bool BuildForCode(
  vtkDataArray* scalars, const int dims[3], int brickSize, double offset, medvis::BrickGrid& g)
{
  void* raw = scalars->GetVoidPointer(0);
  switch (scalars->GetDataType())
  {
    // (The template arguments are in a typedef: the macro cannot take a comma.)
    vtkTemplateMacro(BuildTyped<VTK_TT>(raw, dims, brickSize, offset, g, static_cast<C*>(nullptr)));
    default:
      return false;
  }
  return true;
}
}

bool medvis::BuildBrickGrid(vtkDataArray* scalars, const int dims[3], int brickSize, int codeType,
  double codeOffset, BrickGrid& out)
{
  if (!scalars || scalars->GetNumberOfComponents() < 1 || scalars->GetNumberOfComponents() > 4 ||
    brickSize < 1)
  {
    return false;
  }
  out.Components = scalars->GetNumberOfComponents();
  const auto start = std::chrono::steady_clock::now();
  out.BrickSize = brickSize;
  out.CodeType = codeType;
  for (int a = 0; a < 3; ++a)
  {
    // Voxel centres 0..dim-1: enough bricks to reach dim-1, at least one.
    out.Dims[a] = std::max(1, (dims[a] - 1 + brickSize - 1) / brickSize);
  }
  const size_t bricks =
    static_cast<size_t>(out.Dims[0]) * out.Dims[1] * out.Dims[2] * out.Components;
  bool ok = false;
  switch (codeType)
  {
    case VTK_UNSIGNED_CHAR:
      out.Codes.assign(bricks * 2 * sizeof(unsigned char), 0);
      ok = BuildForCode<unsigned char>(scalars, dims, brickSize, codeOffset, out);
      break;
    case VTK_UNSIGNED_SHORT:
      out.Codes.assign(bricks * 2 * sizeof(unsigned short), 0);
      ok = BuildForCode<unsigned short>(scalars, dims, brickSize, codeOffset, out);
      break;
    case VTK_FLOAT:
      out.Codes.assign(bricks * 2 * sizeof(float), 0);
      ok = BuildForCode<float>(scalars, dims, brickSize, 0.0, out);
      break;
    default:
      ok = false;
  }
  out.BuildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!ok)
  {
    out.Codes.clear();
  }
  out.Bytes = static_cast<long long>(out.Codes.size());
  return ok;
}

namespace
{
template <typename C>
void Coarsen(const medvis::BrickGrid& fine, medvis::BrickGrid& coarse)
{
  const C* in = reinterpret_cast<const C*>(fine.Codes.data());
  C* out = reinterpret_cast<C*>(coarse.Codes.data());
  const int nc = fine.Components;
  for (int z = 0; z < coarse.Dims[2]; ++z)
  {
    for (int y = 0; y < coarse.Dims[1]; ++y)
    {
      for (int x = 0; x < coarse.Dims[0] * nc; ++x)
      {
        const int bx = x / nc, comp = x % nc; // x: brick bx's component comp
        bool any = false;
        C lo = C(), hi = C();
        for (int dz = 0; dz < 2; ++dz)
        {
          for (int dy = 0; dy < 2; ++dy)
          {
            for (int dx = 0; dx < 2; ++dx)
            {
              const int fx = 2 * bx + dx, fy = 2 * y + dy, fz = 2 * z + dz;
              if (fx >= fine.Dims[0] || fy >= fine.Dims[1] || fz >= fine.Dims[2])
              {
                continue;
              }
              const C* c = in +
                2 *
                  (((static_cast<long long>(fz) * fine.Dims[1] + fy) * fine.Dims[0] + fx) * nc +
                    comp);
              if (!(c[0] <= c[1]))
              {
                continue; // an empty (all-NaN) child adds nothing
              }
              lo = any ? std::min(lo, c[0]) : c[0];
              hi = any ? std::max(hi, c[1]) : c[1];
              any = true;
            }
          }
        }
        C* o =
          out + 2 * ((static_cast<long long>(z) * coarse.Dims[1] + y) * coarse.Dims[0] * nc + x);
        if (any)
        {
          o[0] = lo;
          o[1] = hi;
        }
        else
        {
          // Empty: min > max (only float codes can be empty).
          o[0] = static_cast<C>(std::numeric_limits<float>::infinity());
          o[1] = static_cast<C>(-std::numeric_limits<float>::infinity());
        }
      }
    }
  }
}
}

void medvis::CoarsenBrickGrid(const BrickGrid& fine, BrickGrid& coarse)
{
  const auto start = std::chrono::steady_clock::now();
  coarse.BrickSize = 2 * fine.BrickSize;
  coarse.CodeType = fine.CodeType;
  coarse.Components = fine.Components;
  for (int a = 0; a < 3; ++a)
  {
    coarse.Dims[a] = (fine.Dims[a] + 1) / 2;
  }
  const size_t codeBytes =
    fine.CodeType == VTK_UNSIGNED_CHAR ? 1 : (fine.CodeType == VTK_UNSIGNED_SHORT ? 2 : 4);
  coarse.Codes.assign(static_cast<size_t>(coarse.Dims[0]) * coarse.Dims[1] * coarse.Dims[2] *
      coarse.Components * 2 * codeBytes,
    0);
  switch (fine.CodeType)
  {
    case VTK_UNSIGNED_CHAR:
      Coarsen<unsigned char>(fine, coarse);
      break;
    case VTK_UNSIGNED_SHORT:
      Coarsen<unsigned short>(fine, coarse);
      break;
    default:
      Coarsen<float>(fine, coarse);
  }
  coarse.Bytes = static_cast<long long>(coarse.Codes.size());
  coarse.BuildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
