#include "vtkMedVisReferenceRaycaster.h"

#include "Private/vtkMedVisClassification.h"
#include "Private/vtkMedVisClipPlanes.h"
#include "Private/vtkMedVisCropping.h"
#include "Private/vtkMedVisMask.h"
#include "Private/vtkMedVisRayGeometry.h"
#include "Private/vtkMedVisReferenceComponents.h"
#include "Private/vtkMedVisReferenceOverlays.h"
#include "Private/vtkMedVisShading.h"
#include "Private/vtkMedVisSlicePlane.h"
#include "vtkMedVisRaycastMapper.h"

#include "Private/vtkMedVisParallelFor.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMedVisReferenceRaycaster);
vtkCxxSetObjectMacro(vtkMedVisReferenceRaycaster, Renderer, vtkRenderer);
vtkCxxSetObjectMacro(vtkMedVisReferenceRaycaster, Volume, vtkVolume);
vtkCxxSetObjectMacro(vtkMedVisReferenceRaycaster, SettingsFrom, vtkMedVisRaycastMapper);
vtkCxxSetObjectMacro(vtkMedVisReferenceRaycaster, Lights, vtkLightCollection);

namespace
{
constexpr int TableSize = medvis::ReferenceTableSize;
constexpr int BrickCells = 8;
// Adaptive refinement of composite rays: a base step is halved (at most MaxRefinement times)
// while its estimated contribution error exceeds SegmentTolerance.
constexpr double SegmentTolerance = 1e-5;
constexpr int MaxRefinement = 12;
constexpr double Inf = std::numeric_limits<double>::infinity();

// The classification of a window-normalised value t, in double, and a fast "largest opacity over
// a range of t" for exact empty-space leaping.
class Classifier
{
public:
  explicit Classifier(const medvis::Classification& c)
    : C(c)
    , Table(static_cast<size_t>(TableSize) * 4)
  {
    medvis::SampleFunctions(c, TableSize, this->Table.data());
    const int blocks = TableSize / BlockSize;
    this->BlockMax.resize(blocks);
    for (int b = 0; b < blocks; ++b)
    {
      double m = 0.0;
      for (int i = b * BlockSize; i < (b + 1) * BlockSize; ++i)
      {
        m = std::max(m, this->Table[4 * i + 3]);
      }
      this->BlockMax[b] = m;
    }
    // Sparse table over coarse cells: level L holds min/max over 2^L cells from each start.
    // A cell spans its entries and the next one, since lookups interpolate between them.
    this->Sparse.assign(static_cast<size_t>(Levels) * Cells * 8, 0.f);
    for (int c = 0; c < Cells; ++c)
    {
      float* e = &this->Sparse[static_cast<size_t>(c) * 8];
      for (int k = 0; k < 4; ++k)
      {
        e[k] = std::numeric_limits<float>::max();
        e[4 + k] = -std::numeric_limits<float>::max();
      }
      for (int i = c * CellSize; i <= std::min(TableSize - 1, (c + 1) * CellSize); ++i)
      {
        for (int k = 0; k < 4; ++k)
        {
          e[k] = std::min(e[k], static_cast<float>(this->Table[4 * i + k]));
          e[4 + k] = std::max(e[4 + k], static_cast<float>(this->Table[4 * i + k]));
        }
      }
    }
    for (int level = 1; level < Levels; ++level)
    {
      for (int c = 0; c + (1 << level) <= Cells; ++c)
      {
        const float* a = &this->Sparse[(static_cast<size_t>(level - 1) * Cells + c) * 8];
        const float* b =
          &this->Sparse[(static_cast<size_t>(level - 1) * Cells + c + (1 << (level - 1))) * 8];
        float* e = &this->Sparse[(static_cast<size_t>(level) * Cells + c) * 8];
        for (int k = 0; k < 4; ++k)
        {
          e[k] = std::min(a[k], b[k]);
          e[4 + k] = std::max(a[4 + k], b[4 + k]);
        }
      }
    }
  }

  // Colour (not premultiplied) and opacity per unit distance of t; t must not be NaN.
  void Classify(double t, double rgba[4]) const
  {
    medvis::ClassifyReference(this->Table.data(), this->C, t, rgba);
  }

  // Smallest and largest value of each channel over t in [t0, t1] (conservative: whole coarse
  // cells of 16 entries), in O(1) with a sparse table.
  void Range(double t0, double t1, double mn[4], double mx[4]) const
  {
    for (int k = 0; k < 4; ++k)
    {
      mn[k] = Inf;
      mx[k] = -Inf;
    }
    double rgba[4];
    auto include = [&](const double* v)
    {
      for (int k = 0; k < 4; ++k)
      {
        mn[k] = std::min(mn[k], v[k]);
        mx[k] = std::max(mx[k], v[k]);
      }
    };
    if (t0 < 0.0)
    {
      this->Classify(-1.0, rgba);
      include(rgba);
    }
    if (t1 > 1.0)
    {
      this->Classify(2.0, rgba);
      include(rgba);
    }
    if (t1 < 0.0 || t0 > 1.0)
    {
      return;
    }
    const int last = Cells - 1;
    const int c0 = std::min(last, static_cast<int>(std::max(0.0, t0) * (TableSize - 1)) / CellSize);
    const int c1 = std::min(last, static_cast<int>(std::min(1.0, t1) * (TableSize - 1)) / CellSize);
    int level = 0;
    while ((2 << level) <= c1 - c0 + 1)
    {
      ++level;
    }
    const float* a = &this->Sparse[(static_cast<size_t>(level) * Cells + c0) * 8];
    const float* b =
      &this->Sparse[(static_cast<size_t>(level) * Cells + c1 - (1 << level) + 1) * 8];
    for (int k = 0; k < 4; ++k)
    {
      mn[k] = std::min(mn[k], static_cast<double>(std::min(a[k], b[k])));
      mx[k] = std::max(mx[k], static_cast<double>(std::max(a[4 + k], b[4 + k])));
    }
  }

  // Largest opacity any t in [t0, t1] can have (linear interpolation stays within entries).
  double MaxOpacity(double t0, double t1) const
  {
    double m = 0.0;
    double rgba[4];
    if (t0 < 0.0)
    {
      this->Classify(-1.0, rgba);
      m = std::max(m, rgba[3]);
    }
    if (t1 > 1.0)
    {
      this->Classify(2.0, rgba);
      m = std::max(m, rgba[3]);
    }
    const double lo = std::min(1.0, std::max(0.0, t0)), hi = std::min(1.0, std::max(0.0, t1));
    if (hi < 0.0 || lo > 1.0 || t1 < 0.0 || t0 > 1.0)
    {
      return m;
    }
    int i0 = static_cast<int>(lo * (TableSize - 1));
    int i1 = std::min(TableSize - 1, static_cast<int>(hi * (TableSize - 1)) + 1);
    int i = i0;
    while (i <= i1)
    {
      if (i % BlockSize == 0 && i + BlockSize - 1 <= i1)
      {
        m = std::max(m, this->BlockMax[i / BlockSize]);
        i += BlockSize;
      }
      else
      {
        m = std::max(m, this->Table[4 * i + 3]);
        ++i;
      }
    }
    return m;
  }

private:
  static constexpr int BlockSize = 256;
  static constexpr int CellSize = 16;
  static constexpr int Cells = TableSize / CellSize;
  static constexpr int Levels = 13; // 2^12 = Cells
  std::vector<float> Sparse;        // [level][cell] -> min rgba, max rgba
  const medvis::Classification& C;
  std::vector<double> Table;
  std::vector<double> BlockMax;
};

// The scalars as an exact double field with trilinear / nearest interpolation.
struct Field
{
  std::vector<double> Values;
  int Dims[3] = { 0, 0, 0 };
  bool Nearest = false;

  double At(int i, int j, int k) const
  {
    return this->Values[(static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i];
  }

  // Smallest and largest voxel of the cell holding index point p (non-finite voxels ignored;
  // an empty range when all are): the values the trilinear field takes in that cell.
  void CellRange(const glm::dvec3& p, double& mn, double& mx) const
  {
    int i0[3], i1[3];
    for (int a = 0; a < 3; ++a)
    {
      const double x = std::min<double>(this->Dims[a] - 1, std::max(0.0, p[a]));
      i0[a] = std::min(std::max(0, this->Dims[a] - 2), static_cast<int>(std::floor(x)));
      i1[a] = std::min(this->Dims[a] - 1, i0[a] + 1);
    }
    mn = Inf;
    mx = -Inf;
    for (int c = 0; c < 8; ++c)
    {
      const double v =
        this->At((c & 1) ? i1[0] : i0[0], (c & 2) ? i1[1] : i0[1], (c & 4) ? i1[2] : i0[2]);
      if (std::isfinite(v))
      {
        mn = std::min(mn, v);
        mx = std::max(mx, v);
      }
    }
  }

  // Value at continuous index p (inside [0, dim-1]^3). Interpolated as a*(1-w) + b*w, the form
  // of GPU texture filtering, so that non-finite voxels spread the same way.
  double Sample(const glm::dvec3& p) const
  {
    if (this->Nearest)
    {
      int idx[3];
      for (int a = 0; a < 3; ++a)
      {
        idx[a] = std::min(this->Dims[a] - 1, std::max(0, static_cast<int>(std::floor(p[a] + 0.5))));
      }
      return this->At(idx[0], idx[1], idx[2]);
    }
    int i0[3], i1[3];
    double w[3];
    for (int a = 0; a < 3; ++a)
    {
      const double x = std::min<double>(this->Dims[a] - 1, std::max(0.0, p[a]));
      i0[a] = std::min(this->Dims[a] - 1, static_cast<int>(std::floor(x)));
      i1[a] = std::min(this->Dims[a] - 1, i0[a] + 1);
      w[a] = x - i0[a];
    }
    auto lerp = [](double a, double b, double t) { return a * (1.0 - t) + b * t; };
    const double c00 = lerp(this->At(i0[0], i0[1], i0[2]), this->At(i1[0], i0[1], i0[2]), w[0]);
    const double c10 = lerp(this->At(i0[0], i1[1], i0[2]), this->At(i1[0], i1[1], i0[2]), w[0]);
    const double c01 = lerp(this->At(i0[0], i0[1], i1[2]), this->At(i1[0], i0[1], i1[2]), w[0]);
    const double c11 = lerp(this->At(i0[0], i1[1], i1[2]), this->At(i1[0], i1[1], i1[2]), w[0]);
    return lerp(lerp(c00, c10, w[1]), lerp(c01, c11, w[1]), w[2]);
  }
};

// Per brick of BrickCells^3 cells: the range of t its (interpolated) values can take.
struct Bricks
{
  int Count[3] = { 0, 0, 0 };
  std::vector<unsigned char> Transparent; // 1: no value in the brick has any opacity

  void Build(const Field& field, double lo, double invWidth, const Classifier& classifier)
  {
    this->Build(field,
      [&](double vmin, double vmax)
      { return classifier.MaxOpacity((vmin - lo) * invWidth, (vmax - lo) * invWidth) <= 0.0; });
  }

  // `transparent(vmin, vmax)`: whether a brick whose finite values span [vmin, vmax] can be
  // leapt over (it is never asked for bricks holding non-finite voxels).
  template <typename Predicate>
  void Build(const Field& field, const Predicate& transparent)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Count[a] = std::max(1, (field.Dims[a] - 1 + BrickCells - 1) / BrickCells);
    }
    const int n = this->Count[0] * this->Count[1] * this->Count[2];
    this->Transparent.assign(n, 0);
    medvis::ParallelFor(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType b = begin; b < end; ++b)
        {
          const int bi = static_cast<int>(b % this->Count[0]);
          const int bj = static_cast<int>((b / this->Count[0]) % this->Count[1]);
          const int bk = static_cast<int>(b / (this->Count[0] * this->Count[1]));
          double vmin = Inf, vmax = -Inf;
          bool nonFinite = false;
          for (int k = bk * BrickCells; k <= std::min(field.Dims[2] - 1, (bk + 1) * BrickCells);
               ++k)
            for (int j = bj * BrickCells; j <= std::min(field.Dims[1] - 1, (bj + 1) * BrickCells);
                 ++j)
              for (int i = bi * BrickCells; i <= std::min(field.Dims[0] - 1, (bi + 1) * BrickCells);
                   ++i)
              {
                const double v = field.At(i, j, k);
                if (!std::isfinite(v))
                {
                  nonFinite = true;
                }
                else
                {
                  vmin = std::min(vmin, v);
                  vmax = std::max(vmax, v);
                }
              }
          // Bricks holding non-finite voxels are never leapt: interpolation may produce Inf.
          if (nonFinite || vmin > vmax)
          {
            this->Transparent[b] = nonFinite ? 0 : 1;
            continue;
          }
          this->Transparent[b] = transparent(vmin, vmax) ? 1 : 0;
        }
      });
  }

  // If the brick holding index point p is transparent, the parameter where the ray leaves it.
  bool Leap(
    const glm::dvec3& p, const glm::dvec3& origin, const glm::dvec3& dir, double& sExit) const
  {
    int b[3];
    for (int a = 0; a < 3; ++a)
    {
      b[a] =
        std::min(this->Count[a] - 1, std::max(0, static_cast<int>(std::floor(p[a] / BrickCells))));
    }
    if (!this->Transparent[(static_cast<size_t>(b[2]) * this->Count[1] + b[1]) * this->Count[0] +
          b[0]])
    {
      return false;
    }
    const glm::dvec3 lo(b[0] * BrickCells, b[1] * BrickCells, b[2] * BrickCells);
    double tNear, tFar;
    if (!medvis::IntersectRayBox(origin, dir, lo, lo + double(BrickCells), tNear, tFar))
    {
      return false;
    }
    sExit = tFar;
    return true;
  }
};

// A vtkPiecewiseFunction read through a fine double table (thread-safe lookups), with VTK's
// behaviour outside its range: the end values when Clamping is on, 0 when it is off.
class FunctionTable
{
public:
  explicit FunctionTable(vtkPiecewiseFunction* f)
  {
    double range[2];
    f->GetRange(range);
    this->X0 = range[0];
    this->X1 = range[1] > range[0] ? range[1] : range[0] + 1.0;
    this->Clamped = f->GetClamping() != 0;
    this->Values.resize(TableSize);
    f->GetTable(this->X0, this->X1, TableSize, this->Values.data());
  }

  double At(double x) const
  {
    if (std::isnan(x))
    {
      return 0.0;
    }
    if (x < this->X0 || x > this->X1)
    {
      if (!this->Clamped)
      {
        return 0.0;
      }
      return x < this->X0 ? this->Values.front() : this->Values.back();
    }
    const double u = (x - this->X0) / (this->X1 - this->X0) * (TableSize - 1);
    const int i = std::min(TableSize - 2, static_cast<int>(u));
    const double f = u - i;
    const double v = this->Values[i] + f * (this->Values[i + 1] - this->Values[i]);
    return std::min(1.0, std::max(0.0, v));
  }

private:
  double X0 = 0.0, X1 = 1.0;
  bool Clamped = true;
  std::vector<double> Values;
};

// vtkVolumeProperty's 2D transfer function (VTK 9.1: float RGBA image, x = scalar value,
// y = gradient magnitude) read as an OpenGL texture is: texel (i, j) centred at
// ((i + 0.5) / nx, (j + 0.5) / ny), bilinear, clamped to the edge texels.
struct Table2D
{
  int Nx = 0, Ny = 0;
  std::vector<double> RGBA;

  bool SetUp(vtkImageData* image)
  {
    if (!image || !image->GetPointData()->GetScalars())
    {
      return false;
    }
    vtkDataArray* a = image->GetPointData()->GetScalars();
    int dims[3];
    image->GetDimensions(dims);
    if (a->GetDataType() != VTK_FLOAT || a->GetNumberOfComponents() != 4 || dims[2] != 1 ||
      dims[0] < 1 || dims[1] < 1)
    {
      return false;
    }
    this->Nx = dims[0];
    this->Ny = dims[1];
    this->RGBA.resize(static_cast<size_t>(this->Nx) * this->Ny * 4);
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(this->Nx) * this->Ny; ++i)
    {
      for (int k = 0; k < 4; ++k)
      {
        this->RGBA[4 * i + k] = std::min(1.0, std::max(0.0, a->GetComponent(i, k)));
      }
    }
    return true;
  }

  // x, y normalised to [0, 1] over the axes.
  void Lookup(double x, double y, double out[4]) const
  {
    auto axis = [](double u, int n, int& i0, int& i1, double& w)
    {
      const double c = std::min(n - 1.0, std::max(0.0, u * n - 0.5));
      i0 = std::min(n - 1, static_cast<int>(std::floor(c)));
      i1 = std::min(n - 1, i0 + 1);
      w = c - i0;
    };
    int x0, x1, y0, y1;
    double wx, wy;
    axis(x, this->Nx, x0, x1, wx);
    axis(y, this->Ny, y0, y1, wy);
    for (int k = 0; k < 4; ++k)
    {
      auto at = [&](int i, int j)
      { return this->RGBA[4 * (static_cast<size_t>(j) * this->Nx + i) + k]; };
      const double b = at(x0, y0) * (1.0 - wx) + at(x1, y0) * wx;
      const double t = at(x0, y1) * (1.0 - wx) + at(x1, y1) * wx;
      out[k] = b * (1.0 - wy) + t * wy;
    }
  }
};

template <typename ArrayT>
void CopyScalars(vtkDataArray* array, std::vector<double>& out)
{
  const vtkIdType n = array->GetNumberOfTuples();
  out.resize(static_cast<size_t>(n));
  medvis::ParallelFor(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        out[i] = array->GetComponent(i, 0);
      }
    });
}
}

//------------------------------------------------------------------------------
vtkMedVisReferenceRaycaster::vtkMedVisReferenceRaycaster()
  : Renderer(nullptr)
  , Volume(nullptr)
  , SettingsFrom(nullptr)
  , Lights(nullptr)
  , StepsPerVoxel(16)
  , PixelStride(1)
  , Size{ 0, 0 }
  , MuWater(0.02)
  , CutFaceShading(false)
  , CutFaceThickness(1.0)
  , RenderTime(0.0)
{
}

//------------------------------------------------------------------------------
vtkMedVisReferenceRaycaster::~vtkMedVisReferenceRaycaster()
{
  this->SetRenderer(nullptr);
  this->SetVolume(nullptr);
  this->SetSettingsFrom(nullptr);
  this->SetLights(nullptr);
}

//------------------------------------------------------------------------------
vtkImageData* vtkMedVisReferenceRaycaster::GetOutput()
{
  return this->Output;
}

//------------------------------------------------------------------------------
vtkImageData* vtkMedVisReferenceRaycaster::GetDepth()
{
  return this->Depth;
}

//------------------------------------------------------------------------------
vtkImageData* vtkMedVisReferenceRaycaster::GetTracedPixels()
{
  return this->TracedPixels;
}

namespace
{
// PixelStride's lattice: every stride-th row and every stride-th column.
bool IsTraced(vtkIdType x, vtkIdType y, int stride)
{
  return stride <= 1 || x % stride == 0 || y % stride == 0;
}
}

//------------------------------------------------------------------------------
void vtkMedVisReferenceRaycaster::SetTracedPixels(int width, int height, int stride)
{
  vtkNew<vtkUnsignedCharArray> traced;
  traced->SetName("Traced");
  traced->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  unsigned char* t = traced->GetPointer(0);
  for (vtkIdType y = 0; y < height; ++y)
  {
    for (vtkIdType x = 0; x < width; ++x)
    {
      *t++ = IsTraced(x, y, stride) ? 1 : 0;
    }
  }
  this->TracedPixels = vtkSmartPointer<vtkImageData>::New();
  this->TracedPixels->SetDimensions(width, height, 1);
  this->TracedPixels->GetPointData()->SetScalars(traced);
}

//------------------------------------------------------------------------------
bool vtkMedVisReferenceRaycaster::Render()
{
  const auto start = std::chrono::steady_clock::now();
  if (!this->Renderer || !this->Volume || !this->Volume->GetMapper() ||
    !this->Volume->GetProperty())
  {
    vtkErrorMacro("Render needs a renderer and a volume with a mapper and a property.");
    return false;
  }
  vtkVolumeMapper* volumeMapper = vtkVolumeMapper::SafeDownCast(this->Volume->GetMapper());
  vtkMedVisRaycastMapper* settings = this->SettingsFrom
    ? this->SettingsFrom
    : vtkMedVisRaycastMapper::SafeDownCast(this->Volume->GetMapper());
  if (!volumeMapper)
  {
    vtkErrorMacro("The volume's mapper is not a vtkVolumeMapper.");
    return false;
  }
  if (volumeMapper->GetNumberOfInputConnections(0) > 0)
  {
    volumeMapper->GetInputAlgorithm()->Update();
  }
  vtkImageData* image = vtkImageData::SafeDownCast(volumeMapper->GetInput());
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() < 1 || scalars->GetNumberOfComponents() > 4)
  {
    vtkErrorMacro("The reference needs point scalars of 1 to 4 components on vtkImageData.");
    return false;
  }
  const int blend = settings ? settings->GetBlendMode() : volumeMapper->GetBlendMode();
  if (blend != vtkVolumeMapper::COMPOSITE_BLEND &&
    blend != vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND &&
    blend != vtkVolumeMapper::MINIMUM_INTENSITY_BLEND &&
    blend != vtkVolumeMapper::AVERAGE_INTENSITY_BLEND && blend != vtkVolumeMapper::ADDITIVE_BLEND &&
    blend != vtkVolumeMapper::ISOSURFACE_BLEND && blend != vtkVolumeMapper::SLICE_BLEND &&
    blend != DRR_BLEND)
  {
    vtkErrorMacro("Blend mode " << blend << " is not modelled by the reference.");
    return false;
  }
  if (settings && settings->GetNumberOfOverlays() > 0)
  {
    // Several inputs (Private/vtkMedVisReferenceOverlays.h).
    const bool rendered = this->RenderOverlays(volumeMapper, settings, image, blend);
    this->RenderTime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return rendered;
  }
  if (scalars->GetNumberOfComponents() > 1)
  {
    const bool rendered = this->RenderComponents(volumeMapper, settings, image, scalars, blend);
    this->RenderTime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return rendered;
  }
  const bool composite = blend == vtkVolumeMapper::COMPOSITE_BLEND;
  const bool iso = blend == vtkVolumeMapper::ISOSURFACE_BLEND;
  const bool drr = blend == DRR_BLEND;
  const bool slice = blend == vtkVolumeMapper::SLICE_BLEND;
  vtkVolumeProperty* property = this->Volume->GetProperty();
  medvis::Classification classification;
  if (!medvis::SetUpClassification(property, settings, classification))
  {
    vtkErrorMacro("The volume property has no colour or scalar opacity function.");
    return false;
  }
  const bool windowSet = settings && settings->GetWindowIsSet();

  // 2D transfer function (composite only): x spans the window, or the data's finite range when
  // no window is set (VTK's axis); y spans gradient magnitudes [0, GradientAxisMax].
  const bool twoD = composite && property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  Table2D table2D;
  double gradientAxisMax = 1.0;
  double spacing[3];
  image->GetSpacing(spacing);
  const double avgSpacing =
    (std::abs(spacing[0]) + std::abs(spacing[1]) + std::abs(spacing[2])) / 3.0;
  if (twoD)
  {
    if (!table2D.SetUp(property->GetTransferFunction2D(0)))
    {
      vtkErrorMacro("The 2D transfer function must be a float RGBA vtkImageData of nx x ny x 1.");
      return false;
    }
    if (!windowSet)
    {
      double range[2];
      scalars->GetFiniteRange(range, 0);
      classification.Window[0] = range[0];
      classification.Window[1] = range[1] > range[0] ? range[1] : range[0] + 1.0;
    }
    gradientAxisMax = TransferFunction2DGradientMax(
      classification.Window[1] - classification.Window[0], avgSpacing);
  }

  const Classifier classifier(classification);
  // The mask (vtkMedVisMask.h: the same checks, label rule and classification as the mapper's).
  medvis::MaskSetUp mask;
  std::string maskProblem;
  if (!medvis::SetUpMask(settings, image, property, blend, mask, maskProblem))
  {
    vtkErrorMacro(<< maskProblem);
    return false;
  }
  std::vector<medvis::Classification> labelClassifications;
  std::vector<std::unique_ptr<Classifier>> labelClassifiers;
  if (mask.Enabled && mask.Labels)
  {
    labelClassifications.reserve(mask.Rows); // Classifier keeps a reference: no reallocation
    for (int label = 0; label < mask.Rows; ++label)
    {
      labelClassifications.push_back(
        medvis::LabelClassification(property, classification, mask, std::max(1, label)));
      labelClassifiers.emplace_back(new Classifier(labelClassifications.back()));
    }
  }
  const double maskBlend = mask.BlendFactor;
  // A binary mask in the modes that sum or take samples whole (vtkMedVisMask.h).
  auto labelAtS = [&](const glm::dvec3& origin, const glm::dvec3& dir, double s)
  { return mask.Enabled ? medvis::LabelAt(mask, (origin + s * dir) * mask.IndexScale) : 0; };
  const double lo = classification.Window[0];
  const double invWidth = 1.0 / (classification.Window[1] - classification.Window[0]);
  const double invUnit = 1.0 / std::max(1e-12, property->GetScalarOpacityUnitDistance(0));
  double averageRange[2] = { -Inf, Inf };
  if (blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)
  {
    const double* r = (settings ? static_cast<vtkVolumeMapper*>(settings) : volumeMapper)
                        ->GetAverageIPScalarRange();
    averageRange[0] = (std::min(r[0], r[1]) - lo) * invWidth;
    averageRange[1] = (std::max(r[0], r[1]) - lo) * invWidth;
  }

  // Gradient opacity (1D mode, composite and isosurface): looked up at |g| in the functions'
  // units, i.e. |g_world| stretched by the window as the values are.
  const bool gradientOpacity = (composite || iso) && !twoD && property->HasGradientOpacity(0) &&
    !property->GetDisableGradientOpacity(0);
  std::unique_ptr<FunctionTable> gradientTable;
  if (gradientOpacity)
  {
    gradientTable.reset(new FunctionTable(property->GetGradientOpacity(0)));
  }
  const double gradientScale = (classification.FunctionRange[1] - classification.FunctionRange[0]) /
    (classification.Window[1] - classification.Window[0]);
  // Label gradient opacity (vtkMedVisMask.h): each label row's own function, or the property's.
  const bool labelGradientOpacity = mask.Enabled && mask.GradientOpacity;
  std::vector<std::unique_ptr<FunctionTable>> labelGradientTables(mask.Rows);
  for (int label = 0; labelGradientOpacity && label < mask.Rows; ++label)
  {
    if (vtkPiecewiseFunction* f = medvis::LabelGradientOpacity(property, mask, label))
    {
      labelGradientTables[label].reset(new FunctionTable(f));
    }
  }

  medvis::Lighting lighting;
  medvis::SetUpLighting(property, this->Renderer, this->Lights, lighting);
  const bool shade = lighting.Shade && (composite || iso);
  const bool needGradient = shade || gradientOpacity || twoD || labelGradientOpacity;

  // Isosurface values, in data units (the window only changes their colour and opacity).
  std::vector<double> isoValues;
  if (iso)
  {
    vtkContourValues* values = property->GetIsoSurfaceValues();
    for (int i = 0; i < values->GetNumberOfContours(); ++i)
    {
      if (std::isfinite(values->GetValue(i)))
      {
        isoValues.push_back(values->GetValue(i));
      }
    }
    std::sort(isoValues.begin(), isoValues.end());
  }
  // DRR: attenuation from HU; with a window set only values >= lo attenuate, values above hi
  // attenuate as hi.
  const double drrLo = windowSet ? classification.Window[0] : -Inf;
  const double drrHi = windowSet ? classification.Window[1] : Inf;
  // The mapper's setting when the settings come from one (the reference's own otherwise).
  const double muWater = settings ? settings->GetMuWater() : this->MuWater;
  auto muOf = [&](double v)
  {
    if (std::isnan(v) || v < drrLo)
    {
      return 0.0;
    }
    return muWater * std::max(0.0, 1.0 + std::min(v, drrHi) / 1000.0);
  };

  // ---- The field ------------------------------------------------------------------------------
  Field field;
  const medvis::VolumeFrames frames = medvis::ComputeVolumeFrames(image, this->Volume->GetMatrix());
  for (int a = 0; a < 3; ++a)
  {
    field.Dims[a] = frames.Dimensions[a];
  }
  field.Nearest = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
  CopyScalars<vtkDataArray>(scalars, field.Values);
  const glm::ivec3 dims(field.Dims[0], field.Dims[1], field.Dims[2]);
  const glm::dmat3 gradientToWorld = medvis::IndexGradientToWorld(frames.IndexToWorld);
  auto sampleAt = [&](const glm::dvec3& q) { return field.Sample(q); };
  auto gradientAt = [&](const glm::dvec3& p)
  { return gradientToWorld * medvis::IndexGradient(sampleAt, p, dims); };
  Bricks bricks;
  const bool leap =
    ((composite && !twoD) || blend == vtkVolumeMapper::ADDITIVE_BLEND || iso) && !mask.Enabled;
  if (iso)
  {
    bricks.Build(field,
      [&](double vmin, double vmax)
      {
        for (double c : isoValues)
        {
          if (c >= vmin && c <= vmax)
          {
            return false;
          }
        }
        return true;
      });
  }
  else if (leap)
  {
    bricks.Build(field, lo, invWidth, classifier);
  }

  // ---- The camera -----------------------------------------------------------------------------
  int width = this->Size[0], height = this->Size[1];
  if (width <= 0 || height <= 0)
  {
    int x, y;
    this->Renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  }
  if (width <= 0 || height <= 0)
  {
    vtkErrorMacro("The output size is empty.");
    return false;
  }
  const double aspect = static_cast<double>(width) / height;
  const glm::dmat4 worldToNdc = medvis::ToGlm(
    this->Renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0));
  const glm::dmat4 indexToNdc = worldToNdc * frames.IndexToWorld;
  const glm::dmat4 ndcToIndex = glm::inverse(indexToNdc);
  const glm::dmat3 indexToWorldLinear(frames.IndexToWorld);
  const glm::dvec3 boxMax(field.Dims[0] - 1, field.Dims[1] - 1, field.Dims[2] - 1);
  const double stepIndex = 1.0 / this->StepsPerVoxel;

  // Clip planes in index space, where the rays are built; the mode comes from our mapper (VTK's
  // own mappers only keep). Degenerate planes are left out as the mapper does (it warns).
  medvis::ClipPlaneSet clip;
  medvis::TransformClipPlanes(volumeMapper->GetClippingPlanes(), frames.IndexToWorld, clip);
  vtkMedVisRaycastMapper* clipSettings = vtkMedVisRaycastMapper::SafeDownCast(volumeMapper);
  const int clipMode = clipSettings ? clipSettings->GetClippingMode() : 0;
  // Cut faces: the reference's own switch, or the mapper's (SettingsFrom or the volume's mapper)
  // with its thickness.
  const bool ownCutFaces = this->CutFaceShading;
  const bool mapperCutFaces = settings && settings->GetCutFaceShading();
  const bool cutFaces =
    shade && composite && (ownCutFaces || mapperCutFaces) && !clip.Planes.empty();
  const double cutThickness =
    ownCutFaces || !settings ? this->CutFaceThickness : settings->GetCutFaceThickness();

  // Cropping (the volume's mapper's) and the slice plane, in index space: the definitions of
  // vtkMedVisCropping.h and vtkMedVisSlicePlane.h, as the mapper uses them.
  const medvis::CropRegions crop = medvis::CropRegionsInIndex(volumeMapper, image);
  glm::dvec4 slicePlane(0.0);
  if (slice)
  {
    std::string problem;
    if (!medvis::SlicePlaneIn(
          property->GetSliceFunction(), frames.IndexToWorld, slicePlane, problem))
    {
      vtkErrorMacro(<< problem);
      return false;
    }
  }

  vtkNew<vtkFloatArray> pixels;
  pixels->SetNumberOfComponents(4);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  pixels->SetName("RGBA");
  float* out = pixels->GetPointer(0);
  vtkNew<vtkFloatArray> depthValues;
  depthValues->SetNumberOfComponents(1);
  depthValues->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  depthValues->SetName("Depth");
  float* depthOut = depthValues->GetPointer(0);

  const int stride = this->PixelStride;
  medvis::ParallelFor(0, height,
    [&](vtkIdType yBegin, vtkIdType yEnd)
    {
      for (vtkIdType y = yBegin; y < yEnd; ++y)
      {
        for (int x = 0; x < width; ++x)
        {
          const vtkIdType pixel = y * static_cast<vtkIdType>(width) + x;
          float* px = out + 4 * pixel;
          px[0] = px[1] = px[2] = px[3] = 0.f;
          depthOut[pixel] = 1.f;
          if (!IsTraced(x, y, stride))
          {
            continue;
          }
          const double nx = (x + 0.5) / width * 2.0 - 1.0, ny = (y + 0.5) / height * 2.0 - 1.0;
          glm::dvec4 n = ndcToIndex * glm::dvec4(nx, ny, -1.0, 1.0);
          glm::dvec4 f = ndcToIndex * glm::dvec4(nx, ny, 1.0, 1.0);
          const glm::dvec3 origin = glm::dvec3(n) / n.w;
          const glm::dvec3 dir = glm::dvec3(f) / f.w - origin;
          double sNear, sFar;
          if (!medvis::IntersectRayBox(origin, dir, glm::dvec3(0.0), boxMax, sNear, sFar))
          {
            continue;
          }
          double segments[2 * medvis::MaxRaySegments];
          int segmentCount = medvis::ClipSegments(clip.Planes, clipMode, origin, dir,
            std::max(0.0, sNear), std::min(1.0, sFar), segments);
          segmentCount = medvis::CropAllSegments(crop, origin, dir, segments, segmentCount);
          if (segmentCount == 0)
          {
            continue;
          }
          if (slice)
          {
            // The ray's crossing with the slice plane, if visible: its value, classified (the
            // opacity not corrected for any distance), premultiplied; NaN is transparent.
            double sCross;
            if (!medvis::SliceCrossing(slicePlane, origin, dir, sCross))
            {
              continue;
            }
            for (int k = 0; k < segmentCount; ++k)
            {
              if (sCross >= segments[2 * k] && sCross <= segments[2 * k + 1])
              {
                const double t = (field.Sample(origin + sCross * dir) - lo) * invWidth;
                if (!std::isnan(t) && medvis::SampleKept(mask, labelAtS(origin, dir, sCross)))
                {
                  double c[4];
                  classifier.Classify(t, c);
                  for (int ch = 0; ch < 3; ++ch)
                  {
                    px[ch] = static_cast<float>(c[ch] * c[3]);
                  }
                  px[3] = static_cast<float>(c[3]);
                  if (c[3] > 0.0)
                  {
                    const glm::dvec4 ndc = indexToNdc * glm::dvec4(origin + sCross * dir, 1.0);
                    depthOut[pixel] = static_cast<float>(0.5 * ndc.z / ndc.w + 0.5);
                  }
                }
                break;
              }
            }
            continue;
          }
          const double indexPerS = glm::length(dir);
          const double worldPerS = glm::length(indexToWorldLinear * dir);
          const double ds = stepIndex / indexPerS;
          const glm::dvec3 toEye = -glm::normalize(indexToWorldLinear * dir);
          auto worldAt = [&](double s)
          { return glm::dvec3(frames.IndexToWorld * glm::dvec4(origin + s * dir, 1.0)); };
          auto tAt = [&](double s) { return (field.Sample(origin + s * dir) - lo) * invWidth; };
          // The window depth of ray parameter s (GetDepth(): one definition for every mode).
          auto setDepth = [&](double s)
          {
            const glm::dvec4 ndc = indexToNdc * glm::dvec4(origin + s * dir, 1.0);
            depthOut[pixel] = static_cast<float>(0.5 * ndc.z / ndc.w + 0.5);
          };
          // The shading normal of the cut face a segment starts on, if it does.
          bool onCutFace = false;
          double cutStart = 0.0;
          glm::dvec3 cutNormal(0.0);

          // Shaded colour and opacity (per unit distance in composite) of the sample at s whose
          // window-normalised value is t; false when it is transparent.
          auto sampleColor = [&](double s, double t, double c[4]) -> bool
          {
            glm::dvec3 g(0.0);
            if (twoD)
            {
              g = gradientAt(origin + s * dir);
              table2D.Lookup(t, glm::length(g) / gradientAxisMax, c);
              const int label = mask.Enabled ? labelAtS(origin, dir, s) : 0;
              c[3] *= medvis::SampleWeight(mask, label);
              if (mask.Enabled && mask.Labels && label > 0 && label < mask.Rows)
              {
                // A label with a row: its own colour and opacity where it has them, else the
                // table's, mixed in by the blend factor (vtkMedVisMask.h).
                double l[4];
                labelClassifiers[label]->Classify(t, l);
                const bool ownColor = (mask.OwnColor[label >> 5] >> (label & 31) & 1u) != 0u;
                const bool ownOpacity = (mask.OwnOpacity[label >> 5] >> (label & 31) & 1u) != 0u;
                for (int k = 0; k < 3; ++k)
                {
                  l[k] = ownColor ? l[k] : c[k];
                }
                l[3] = ownOpacity ? l[3] : c[3];
                for (int k = 0; k < 4; ++k)
                {
                  c[k] = (1.0 - maskBlend) * c[k] + maskBlend * l[k];
                }
                if (labelGradientOpacity && c[3] > 0.0)
                {
                  // The label's share with its own gradient opacity, the table's part with none.
                  const double share = maskBlend * l[3];
                  const double own = labelGradientTables[label]
                    ? labelGradientTables[label]->At(glm::length(g) * gradientScale)
                    : 1.0;
                  c[3] = std::max(0.0, c[3] - share) + share * own;
                }
              }
            }
            else
            {
              classifier.Classify(t, c);
              int label = 0;
              double labelShare = 0.0; // the label row's part of the opacity
              if (mask.Enabled)
              {
                // Index point -> mask index in the mask's own frame, then its label.
                label = medvis::LabelAt(mask, (origin + s * dir) * mask.IndexScale);
                if (!mask.Labels && label == 0)
                {
                  c[3] *= 1.0 - maskBlend;
                }
                else if (mask.Labels && label > 0 && label < mask.Rows)
                {
                  double l[4];
                  labelClassifiers[label]->Classify(t, l);
                  for (int k = 0; k < 4; ++k)
                  {
                    c[k] = (1.0 - maskBlend) * c[k] + maskBlend * l[k];
                  }
                  labelShare = maskBlend * l[3];
                }
              }
              if (c[3] <= 0.0)
              {
                return false;
              }
              if (needGradient)
              {
                g = gradientAt(origin + s * dir);
              }
              if (labelGradientOpacity)
              {
                // Each part of the mix with its own gradient opacity (vtkMedVisMask.h).
                const double x = glm::length(g) * gradientScale;
                const double property =
                  labelGradientTables[0] ? labelGradientTables[0]->At(x) : 1.0;
                const double own = labelShare > 0.0 && labelGradientTables[label]
                  ? labelGradientTables[label]->At(x)
                  : 1.0;
                c[3] = std::max(0.0, c[3] - labelShare) * property + labelShare * own;
              }
              else if (gradientOpacity)
              {
                c[3] *= gradientTable->At(glm::length(g) * gradientScale);
              }
            }
            if (c[3] <= 0.0)
            {
              return false;
            }
            if (shade)
            {
              glm::dvec3 normal(0.0);
              if (onCutFace && (s - cutStart) * indexPerS < cutThickness)
              {
                normal = cutNormal;
              }
              else if (glm::length(g) > 0.0)
              {
                normal = -glm::normalize(g);
              }
              const glm::dvec3 shaded =
                medvis::Shade(lighting, glm::dvec3(c[0], c[1], c[2]), normal, worldAt(s), toEye);
              c[0] = shaded.x;
              c[1] = shaded.y;
              c[2] = shaded.z;
            }
            return true;
          };

          if (composite || blend == vtkVolumeMapper::ADDITIVE_BLEND ||
            blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)
          {
            // Front to back over segments [s, s+len] at the base step, each refined where the
            // value changes fast (see AdaptiveSegments). `leaf` gets every final segment.
            double rgb[3] = { 0, 0, 0 }, alpha = 0.0, sum = 0.0, weighted = 0.0, length = 0.0;
            bool done = false;
            auto leaf = [&](double len, double t, double sMid)
            {
              if (std::isnan(t))
              {
                return; // NaN is transparent
              }
              if (blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)
              {
                if (t >= averageRange[0] && t <= averageRange[1])
                {
                  double c[4];
                  classifier.Classify(t, c);
                  const double w = medvis::SampleWeight(mask, labelAtS(origin, dir, sMid));
                  weighted += w * len * c[3] * std::min(1.0, std::max(0.0, t));
                  length += w * len;
                }
                return;
              }
              double c[4];
              if (blend == vtkVolumeMapper::ADDITIVE_BLEND)
              {
                classifier.Classify(t, c);
                if (c[3] <= 0.0)
                {
                  return;
                }
                sum += medvis::SampleWeight(mask, labelAtS(origin, dir, sMid)) * c[3] * len *
                  worldPerS * invUnit * std::min(1.0, std::max(0.0, t));
                done = sum >= 1.0;
                return;
              }
              if (!sampleColor(sMid, t, c))
              {
                return;
              }
              if (alpha == 0.0 && depthOut[pixel] == 1.f)
              {
                setDepth(sMid); // the first visible sample
              }
              const double distance = len * worldPerS * invUnit;
              const double a = c[3] >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - c[3], distance);
              for (int k = 0; k < 3; ++k)
              {
                rgb[k] += (1.0 - alpha) * a * c[k];
              }
              alpha += (1.0 - alpha) * a;
              done = alpha > 1.0 - 1e-9;
            };
            // Composite segments are halved while the transfer functions vary enough over the
            // values the segment spans to move the pixel by more than SegmentTolerance (narrow
            // features crossed by steep edges); elsewhere the midpoint rule is already exact.
            auto refine = [&](auto& self, double sa, double sb, double ta, double tb,
                            int depth) -> void
            {
              if (done)
              {
                return;
              }
              const double sm = 0.5 * (sa + sb);
              const double tm = tAt(sm);
              bool split = composite && !twoD && depth < MaxRefinement && !std::isnan(ta) &&
                !std::isnan(tb) && std::abs(tb - ta) > 1e-7;
              if (split)
              {
                double mn[4], mx[4];
                classifier.Range(std::min(ta, tb), std::max(ta, tb), mn, mx);
                const double d = (sb - sa) * worldPerS * invUnit;
                const double alphaMax = mx[3] >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - mx[3], d);
                const double dc = std::max(mx[0] - mn[0], std::max(mx[1] - mn[1], mx[2] - mn[2]));
                const double estimate =
                  (1.0 - alpha) * (dc * alphaMax + (mx[3] - mn[3]) * std::min(1.0, d));
                split = estimate > SegmentTolerance;
              }
              if (!split)
              {
                leaf(sb - sa, tm, sm);
                return;
              }
              self(self, sa, sm, ta, tm, depth + 1);
              self(self, sm, sb, tm, tb, depth + 1);
            };
            for (int k = 0; k < segmentCount && !done; ++k)
            {
              const double s0 = segments[2 * k], s1 = segments[2 * k + 1];
              onCutFace = false;
              if (cutFaces && s0 > std::max(0.0, sNear) + 1e-12)
              {
                // The plane the segment starts on: its normal, facing the eye, in world space.
                onCutFace = medvis::CutFaceNormal(
                  clip.Planes, origin + s0 * dir, gradientToWorld, toEye, cutNormal);
                cutStart = s0;
              }
              double s = s0;
              double ts = composite ? tAt(s) : 0.0;
              while (s < s1 && !done)
              {
                double sExit;
                if (leap && bricks.Leap(origin + (s + 1e-9 * ds) * dir, origin, dir, sExit) &&
                  sExit > s)
                {
                  s = std::min(sExit, s1);
                  ts = composite ? tAt(s) : 0.0;
                  continue;
                }
                const double next = std::min(s + ds, s1);
                if (!composite)
                {
                  const double mid = 0.5 * (s + next);
                  leaf(next - s, tAt(mid), mid); // midpoint rule, no refinement needed
                  s = next;
                  continue;
                }
                const double tn = tAt(next);
                refine(refine, s, next, ts, tn, 0);
                s = next;
                ts = tn;
              }
            }
            if (blend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)
            {
              if (length > 0.0)
              {
                const float g = static_cast<float>(std::min(1.0, weighted / length));
                px[0] = px[1] = px[2] = g;
                px[3] = 1.f;
                setDepth(segments[0]); // the first visible segment's entry
              }
            }
            else if (blend == vtkVolumeMapper::ADDITIVE_BLEND)
            {
              const float g = static_cast<float>(std::min(1.0, sum));
              px[0] = px[1] = px[2] = g;
              px[3] = 1.f;
              setDepth(segments[0]); // the first visible segment's entry
            }
            else
            {
              for (int k = 0; k < 3; ++k)
              {
                px[k] = static_cast<float>(rgb[k]);
              }
              px[3] = static_cast<float>(alpha);
            }
          }
          else if (drr)
          {
            // Midpoint rule for the line integral of mu over the visible segments.
            double integral = 0.0;
            for (int k = 0; k < segmentCount; ++k)
            {
              const double s0 = segments[2 * k], s1 = segments[2 * k + 1];
              for (double s = s0; s < s1;)
              {
                const double next = std::min(s + ds, s1);
                const double mu = muOf(field.Sample(origin + 0.5 * (s + next) * dir)) *
                  medvis::SampleWeight(mask, labelAtS(origin, dir, 0.5 * (s + next)));
                integral += mu * (next - s) * worldPerS;
                s = next;
              }
            }
            const float g = static_cast<float>(1.0 - std::exp(-integral));
            px[0] = px[1] = px[2] = px[3] = g;
            setDepth(segments[0]); // the first visible segment's entry
          }
          else if (iso)
          {
            // Every crossing of an iso value, front to back, each an opaque-or-translucent
            // surface with the functions' colour and opacity at that value (VTK 9.1's iso mode).
            double rgb[3] = { 0, 0, 0 }, alpha = 0.0;
            bool done = false, hit = false;
            auto valueAt = [&](double s) { return field.Sample(origin + s * dir); };
            auto surface = [&](double s, double value)
            {
              if (!medvis::SampleKept(mask, labelAtS(origin, dir, s)))
              {
                return; // a crossing outside a binary mask is no surface
              }
              double c[4];
              if (!sampleColor(s, (value - lo) * invWidth, c))
              {
                return;
              }
              const double a = std::min(1.0, c[3]);
              for (int k = 0; k < 3; ++k)
              {
                rgb[k] += (1.0 - alpha) * a * c[k];
              }
              alpha += (1.0 - alpha) * a;
              done = alpha > 1.0 - 1e-9;
              if (!hit)
              {
                hit = true;
                const glm::dvec4 ndc = indexToNdc * glm::dvec4(origin + s * dir, 1.0);
                depthOut[pixel] = static_cast<float>(0.5 * ndc.z / ndc.w + 0.5);
              }
            };
            const double bisectionLength = 1e-7 / indexPerS; // 1e-7 voxel
            for (int k = 0; k < segmentCount && !done; ++k)
            {
              const double s0 = segments[2 * k], s1 = segments[2 * k + 1];
              double sa = s0, fa = valueAt(sa);
              while (sa < s1 && !done)
              {
                double sExit;
                if (bricks.Leap(origin + (sa + 1e-9 * ds) * dir, origin, dir, sExit) && sExit > sa)
                {
                  sa = std::min(sExit, s1);
                  fa = valueAt(sa);
                  continue;
                }
                const double sb = std::min(sa + ds, s1);
                const double fb = valueAt(sb);
                if (!std::isnan(fa) && !std::isnan(fb))
                {
                  std::pair<double, double> hits[128];
                  int count = 0;
                  // Bisection on the exact field along the ray, in a bracket [l, r] where the
                  // field crosses c (f(l) on the side `rising` says).
                  auto bisect = [&](double l, double r, double c, bool rising)
                  {
                    while (r - l > bisectionLength)
                    {
                      const double m = 0.5 * (l + r);
                      if ((valueAt(m) < c) == rising)
                      {
                        l = m;
                      }
                      else
                      {
                        r = m;
                      }
                    }
                    if (count < 128)
                    {
                      hits[count++] = std::make_pair(0.5 * (l + r), c);
                    }
                  };
                  // Both ends on one side of c: the surface may still be grazed twice within
                  // the step. Where c lies within the values of the cells the step touches,
                  // the step is halved (down to 1/512 of the base step) and scanned again.
                  auto scan = [&](auto& self, double c, double l, double fl, double r, double fr,
                                int depth) -> void
                  {
                    if (std::isnan(fl) || std::isnan(fr))
                    {
                      return;
                    }
                    if ((fl < c && fr >= c) || (fl > c && fr <= c))
                    {
                      bisect(l, r, c, fl < c);
                      return;
                    }
                    if (depth >= 9)
                    {
                      return;
                    }
                    double lo = Inf, hi = -Inf;
                    for (double sp : { l, 0.5 * (l + r), r })
                    {
                      double cmin, cmax;
                      field.CellRange(origin + sp * dir, cmin, cmax);
                      lo = std::min(lo, cmin);
                      hi = std::max(hi, cmax);
                    }
                    if (!(c >= lo && c <= hi))
                    {
                      return;
                    }
                    // Every point of [l, r] is within half its length of an end, and the
                    // trilinear field's slope in a cell is at most sqrt(3) (max - min) per
                    // voxel: when both ends are farther from c than that, nothing crosses.
                    const double reach = 0.5 * (r - l) * indexPerS * std::sqrt(3.0) * (hi - lo);
                    if (std::min(std::abs(fl - c), std::abs(fr - c)) > reach)
                    {
                      return;
                    }
                    const double m = 0.5 * (l + r), fm = valueAt(m);
                    self(self, c, l, fl, m, fm, depth + 1);
                    self(self, c, m, fm, r, fr, depth + 1);
                  };
                  for (double c : isoValues)
                  {
                    scan(scan, c, sa, fa, sb, fb, 0);
                  }
                  std::sort(hits, hits + count);
                  for (int h = 0; h < count && !done; ++h)
                  {
                    surface(hits[h].first, hits[h].second);
                  }
                }
                sa = sb;
                fa = fb;
              }
            }
            for (int k = 0; k < 3; ++k)
            {
              px[k] = static_cast<float>(rgb[k]);
            }
            px[3] = static_cast<float>(alpha);
          }
          else
          {
            const bool maximum = blend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
            double extreme = maximum ? -Inf : Inf;
            double extremeS = 0.0; // the first sample (in ray order) of the extreme
            bool any = false;
            auto take = [&](double t, double s)
            {
              if (!std::isnan(t) && medvis::SampleKept(mask, labelAtS(origin, dir, s)))
              {
                if (maximum ? t > extreme : t < extreme)
                {
                  extreme = t;
                  extremeS = s;
                }
                any = true;
              }
            };
            for (int k = 0; k < segmentCount; ++k)
            {
              const double s0 = segments[2 * k], s1 = segments[2 * k + 1];
              take(tAt(s0), s0);
              for (double s = s0; s < s1;)
              {
                const double len = std::min(ds, s1 - s);
                take(tAt(s + 0.5 * len), s + 0.5 * len);
                s += len;
              }
              take(tAt(s1), s1);
            }
            if (any)
            {
              double c[4];
              classifier.Classify(extreme, c);
              for (int k = 0; k < 3; ++k)
              {
                px[k] = static_cast<float>(c[k] * c[3]);
              }
              px[3] = static_cast<float>(c[3]);
              if (c[3] > 0.0)
              {
                setDepth(extremeS);
              }
            }
          }
        }
      }
    });

  this->Output = vtkSmartPointer<vtkImageData>::New();
  this->Output->SetDimensions(width, height, 1);
  this->Output->GetPointData()->SetScalars(pixels);
  this->Depth = vtkSmartPointer<vtkImageData>::New();
  this->Depth->SetDimensions(width, height, 1);
  this->Depth->GetPointData()->SetScalars(depthValues);
  this->SetTracedPixels(width, height, stride);
  this->RenderTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

//------------------------------------------------------------------------------
// Multi-component data: Private/vtkMedVisReferenceComponents.h.
bool vtkMedVisReferenceRaycaster::RenderComponents(vtkVolumeMapper* mapper,
  vtkMedVisRaycastMapper* settings, vtkImageData* image, vtkDataArray* scalars, int blend)
{
  medvis::ReferenceComponentsScene scene;
  scene.Renderer = this->Renderer;
  scene.Volume = this->Volume;
  scene.Mapper = mapper;
  scene.Settings = settings;
  scene.Image = image;
  scene.Scalars = scalars;
  scene.BlendMode = blend;
  scene.StepsPerVoxel = this->StepsPerVoxel;
  scene.Lights = this->Lights;
  // Cut faces: the reference's own switch, or the mapper's with its thickness (as for one).
  scene.CutFaces = this->CutFaceShading || (settings && settings->GetCutFaceShading());
  scene.CutFaceThickness =
    this->CutFaceShading || !settings ? this->CutFaceThickness : settings->GetCutFaceThickness();
  scene.Width = this->Size[0];
  scene.Height = this->Size[1];
  if (scene.Width <= 0 || scene.Height <= 0)
  {
    int x, y;
    this->Renderer->GetTiledSizeAndOrigin(&scene.Width, &scene.Height, &x, &y);
  }
  if (scene.Width <= 0 || scene.Height <= 0)
  {
    vtkErrorMacro("The output size is empty.");
    return false;
  }
  if (blend == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    // One component's surface: that component's one-component isosurface.
    std::string problem;
    if (!medvis::RenderComponentsIsoSurface(scene, this->Output, this->Depth, problem))
    {
      vtkErrorMacro(<< problem);
      return false;
    }
    this->SetTracedPixels(scene.Width, scene.Height, 1);
    return true;
  }
  const vtkIdType pixelCount = static_cast<vtkIdType>(scene.Width) * scene.Height;
  vtkNew<vtkFloatArray> pixels;
  pixels->SetNumberOfComponents(4);
  pixels->SetNumberOfTuples(pixelCount);
  pixels->SetName("RGBA");
  std::string problem;
  if (!medvis::RenderComponentsReference(scene, pixels->GetPointer(0), problem))
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  vtkNew<vtkFloatArray> depthValues;
  depthValues->SetNumberOfComponents(1);
  depthValues->SetNumberOfTuples(pixelCount);
  depthValues->SetName("Depth");
  depthValues->FillValue(1.f);
  this->Output = vtkSmartPointer<vtkImageData>::New();
  this->Output->SetDimensions(scene.Width, scene.Height, 1);
  this->Output->GetPointData()->SetScalars(pixels);
  this->Depth = vtkSmartPointer<vtkImageData>::New();
  this->Depth->SetDimensions(scene.Width, scene.Height, 1);
  this->Depth->GetPointData()->SetScalars(depthValues);
  this->SetTracedPixels(scene.Width, scene.Height, 1);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisReferenceRaycaster::RenderOverlays(
  vtkVolumeMapper* mapper, vtkMedVisRaycastMapper* settings, vtkImageData* image, int blend)
{
  medvis::ReferenceOverlaysScene scene;
  scene.Renderer = this->Renderer;
  scene.Volume = this->Volume;
  scene.Mapper = mapper;
  scene.Settings = settings;
  scene.Image = image;
  scene.BlendMode = blend;
  scene.StepsPerVoxel = this->StepsPerVoxel;
  scene.Lights = this->Lights;
  // Cut faces as for one input: the reference's own setting, or the mapper's.
  scene.CutFaces = this->CutFaceShading || (settings && settings->GetCutFaceShading());
  scene.CutFaceThickness =
    this->CutFaceShading || !settings ? this->CutFaceThickness : settings->GetCutFaceThickness();
  scene.Width = this->Size[0];
  scene.Height = this->Size[1];
  if (scene.Width <= 0 || scene.Height <= 0)
  {
    int x, y;
    this->Renderer->GetTiledSizeAndOrigin(&scene.Width, &scene.Height, &x, &y);
  }
  if (scene.Width <= 0 || scene.Height <= 0)
  {
    vtkErrorMacro("The output size is empty.");
    return false;
  }
  const vtkIdType pixelCount = static_cast<vtkIdType>(scene.Width) * scene.Height;
  vtkNew<vtkFloatArray> pixels;
  pixels->SetNumberOfComponents(4);
  pixels->SetNumberOfTuples(pixelCount);
  pixels->SetName("RGBA");
  std::string problem;
  if (!medvis::RenderOverlaysReference(scene, pixels->GetPointer(0), problem))
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  vtkNew<vtkFloatArray> depthValues; // not modelled with several inputs
  depthValues->SetNumberOfComponents(1);
  depthValues->SetNumberOfTuples(pixelCount);
  depthValues->SetName("Depth");
  depthValues->FillValue(1.f);
  this->Output = vtkSmartPointer<vtkImageData>::New();
  this->Output->SetDimensions(scene.Width, scene.Height, 1);
  this->Output->GetPointData()->SetScalars(pixels);
  this->Depth = vtkSmartPointer<vtkImageData>::New();
  this->Depth->SetDimensions(scene.Width, scene.Height, 1);
  this->Depth->GetPointData()->SetScalars(depthValues);
  this->SetTracedPixels(scene.Width, scene.Height, 1);
  return true;
}

//------------------------------------------------------------------------------
double vtkMedVisReferenceRaycaster::TransferFunction2DGradientMax(
  double valueAxisWidth, double averageSpacing)
{
  return 0.25 * std::abs(valueAxisWidth) / (averageSpacing > 0.0 ? averageSpacing : 1.0);
}

//------------------------------------------------------------------------------
void vtkMedVisReferenceRaycaster::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Renderer: " << this->Renderer << "\n";
  os << indent << "Volume: " << this->Volume << "\n";
  os << indent << "SettingsFrom: " << this->SettingsFrom << "\n";
  os << indent << "Lights: " << this->Lights << "\n";
  os << indent << "StepsPerVoxel: " << this->StepsPerVoxel << "\n";
  os << indent << "Size: " << this->Size[0] << " " << this->Size[1] << "\n";
  os << indent << "PixelStride: " << this->PixelStride << "\n";
  os << indent << "MuWater: " << this->MuWater << "\n";
  os << indent << "CutFaceShading: " << this->CutFaceShading << "\n";
  os << indent << "CutFaceThickness: " << this->CutFaceThickness << "\n";
  os << indent << "RenderTime: " << this->RenderTime << "\n";
}
