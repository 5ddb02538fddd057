// Unit test of the empty-space brick grid (vtkMedVisBrickGrid.h) against brute force, with no
// rendering. For volumes whose dimensions no brick size divides (37x23x11 with bricks of 8, 5, 3
// and 2 voxels, and a few more), for every pyramid level (BuildBrickGrid, then CoarsenBrickGrid
// until a single brick is left), every brick's (min, max) code must equal the min/max of exactly
// the voxels its samples can read, computed here from the sampling rule and not from the
// implementation's loop bounds:
//  - a brick of edge E (E = BrickSize * 2^level) at index b holds the samples whose index
//    coordinate along each axis lies in [b E, (b + 1) E], taken a rounding error wider on each
//    side (the shader decides a sample's brick in float) and clamped to the voxel centres
//    [0, dim - 1];
//  - a trilinear sample at x reads voxels floor(x) and floor(x) + 1 (clamped to dim - 1); a
//    nearest sample reads one of them.
// Equality, not just containment: a grid that is too wide skips less, one that is too narrow
// drops visible samples. Then a semantic check that does not use the footprint at all: random
// trilinear and nearest samples inside each brick (faces and corners included) lie within its
// range. Codes follow the texture's encoding (short data: value + 32768 as unsigned short; 8-bit
// data as is; float data as float, NaN voxels ignored, an all-NaN brick min > max).
#include "MedVisTestHelpers.h"
#include "Private/vtkMedVisBrickGrid.h"

#include "vtkFloatArray.h"
#include "vtkShortArray.h"
#include "vtkType.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
int& Failures = medvistest::Failures();

// The voxels [first, last] along one axis that samples of brick b (edge E) can read.
void Footprint(int b, int edge, int dim, int& first, int& last)
{
  const double eps = 1e-3; // a float rounding error of the brick lookup, in voxels
  const double lo = std::min(std::max(b * static_cast<double>(edge) - eps, 0.0), dim - 1.0);
  const double hi = std::min(std::max((b + 1) * static_cast<double>(edge) + eps, 0.0), dim - 1.0);
  first = static_cast<int>(std::floor(lo));
  last = std::min(static_cast<int>(std::floor(hi)) + 1, dim - 1);
}

struct Volume
{
  int Dims[3];
  std::vector<double> Values; // x fastest; NaN allowed
  double At(int i, int j, int k) const
  {
    return this->Values[(static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i];
  }
  // Trilinear interpolation in double at index position p (clamped like the texture), or NaN
  // when a voxel of non-zero weight is NaN; `nearest` reads the nearest voxel.
  double Sample(const double p[3], bool nearest) const
  {
    int i0[3];
    double f[3];
    for (int a = 0; a < 3; ++a)
    {
      const double x = std::min(std::max(p[a], 0.0), this->Dims[a] - 1.0);
      i0[a] = std::min(static_cast<int>(std::floor(x)), this->Dims[a] - 1);
      f[a] = x - i0[a];
      if (nearest)
      {
        i0[a] = std::min(static_cast<int>(std::floor(x + 0.5)), this->Dims[a] - 1);
        f[a] = 0.0;
      }
    }
    double sum = 0.0;
    for (int c = 0; c < 8; ++c)
    {
      double w = 1.0;
      int idx[3];
      for (int a = 0; a < 3; ++a)
      {
        const int up = (c >> a) & 1;
        w *= up ? f[a] : 1.0 - f[a];
        idx[a] = std::min(i0[a] + up, this->Dims[a] - 1);
      }
      if (w == 0.0)
      {
        continue;
      }
      sum += w * this->At(idx[0], idx[1], idx[2]);
    }
    return sum;
  }
};

// Code of a value in the grid's encoding.
double Code(double value, int codeType, double offset)
{
  return codeType == VTK_FLOAT ? static_cast<double>(static_cast<float>(value)) : value - offset;
}

double ReadCode(const medvis::BrickGrid& g, size_t index)
{
  switch (g.CodeType)
  {
    case VTK_UNSIGNED_CHAR:
      return g.Codes[index];
    case VTK_UNSIGNED_SHORT:
      return reinterpret_cast<const unsigned short*>(g.Codes.data())[index];
    default:
      return reinterpret_cast<const float*>(g.Codes.data())[index];
  }
}

// A check whose message is printed for the first four failures of a level only; every failure
// counts.
#define Expect(cond, reported, what)                                                               \
  do                                                                                               \
  {                                                                                                \
    if ((cond) || reported >= 4)                                                                   \
    {                                                                                              \
      ++medvistest::Checks();                                                                      \
      medvistest::Failures() += (cond) ? 0 : 1;                                                    \
    }                                                                                              \
    else                                                                                           \
    {                                                                                              \
      ++reported;                                                                                  \
      MEDVIS_CHECK_MSG(false, what);                                                               \
    }                                                                                              \
  } while (false)

struct Stats
{
  long long Bricks = 0, Samples = 0, Levels = 0;
};

// Checks one level of edge `edge` against brute force and random samples.
void CheckLevel(const std::string& label, const Volume& v, const medvis::BrickGrid& g, int edge,
  double offset, std::mt19937& rng, Stats& stats)
{
  ++stats.Levels;
  MEDVIS_CHECK_MSG(
    g.BrickSize == edge, label << ": brick size " << g.BrickSize << ", expected " << edge);
  int expectDims[3];
  for (int a = 0; a < 3; ++a)
  {
    // Enough bricks of edge E for the voxel centres 0..dim-1, at least one.
    expectDims[a] = std::max(1, static_cast<int>(std::ceil((v.Dims[a] - 1) / double(edge))));
    MEDVIS_CHECK_MSG(g.Dims[a] == expectDims[a],
      label << ": " << g.Dims[a] << " bricks along axis " << a << ", expected " << expectDims[a]);
  }
  if (g.Dims[0] != expectDims[0] || g.Dims[1] != expectDims[1] || g.Dims[2] != expectDims[2])
  {
    return;
  }
  const size_t codeBytes =
    g.CodeType == VTK_UNSIGNED_CHAR ? 1 : (g.CodeType == VTK_UNSIGNED_SHORT ? 2 : 4);
  const size_t bricks = static_cast<size_t>(g.Dims[0]) * g.Dims[1] * g.Dims[2];
  MEDVIS_CHECK_MSG(g.Codes.size() == bricks * 2 * codeBytes, label << ": code bytes");
  if (g.Codes.size() != bricks * 2 * codeBytes)
  {
    return;
  }
  int reported = 0;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int bz = 0; bz < g.Dims[2]; ++bz)
  {
    for (int by = 0; by < g.Dims[1]; ++by)
    {
      for (int bx = 0; bx < g.Dims[0]; ++bx)
      {
        ++stats.Bricks;
        const int b[3] = { bx, by, bz };
        int first[3], last[3];
        for (int a = 0; a < 3; ++a)
        {
          Footprint(b[a], edge, v.Dims[a], first[a], last[a]);
        }
        bool any = false;
        double lo = 0.0, hi = 0.0;
        for (int k = first[2]; k <= last[2]; ++k)
          for (int j = first[1]; j <= last[1]; ++j)
            for (int i = first[0]; i <= last[0]; ++i)
            {
              const double x = v.At(i, j, k);
              if (std::isnan(x))
                continue;
              lo = any ? std::min(lo, x) : x;
              hi = any ? std::max(hi, x) : x;
              any = true;
            }
        const size_t index = 2 * ((static_cast<size_t>(bz) * g.Dims[1] + by) * g.Dims[0] + bx);
        const double gotLo = ReadCode(g, index), gotHi = ReadCode(g, index + 1);
        bool ok;
        if (any)
        {
          ok = gotLo == Code(lo, g.CodeType, offset) && gotHi == Code(hi, g.CodeType, offset);
        }
        else
        {
          ok = !(gotLo <= gotHi); // empty (all NaN): min > max
        }
        Expect(ok, reported,
          label << ": brick (" << bx << "," << by << "," << bz << ") voxels [" << first[0] << ","
                << last[0] << "]x[" << first[1] << "," << last[1] << "]x[" << first[2] << ","
                << last[2] << "] code (" << gotLo << ", " << gotHi << "), brute force ("
                << (any ? Code(lo, g.CodeType, offset) : NAN) << ", "
                << (any ? Code(hi, g.CodeType, offset) : NAN) << ")");

        // Samples in the brick, with no footprint: 24 random positions plus the 8 corners.
        for (int s = 0; s < 32; ++s)
        {
          double p[3];
          for (int a = 0; a < 3; ++a)
          {
            const double u = s < 8 ? ((s >> a) & 1) : unit(rng);
            p[a] = (b[a] + u) * edge;
          }
          for (bool nearest : { false, true })
          {
            const double x = v.Sample(p, nearest);
            if (std::isnan(x))
            {
              continue;
            }
            ++stats.Samples;
            const double c = Code(x, g.CodeType, offset);
            // Float codes round the value: allow that rounding, nothing more.
            const double slack = g.CodeType == VTK_FLOAT ? 1e-6 * (1.0 + std::abs(x)) : 1e-9;
            const bool inside = gotLo - slack <= c && c <= gotHi + slack;
            Expect(inside, reported,
              label << ": " << (nearest ? "nearest" : "trilinear") << " sample at (" << p[0] << ","
                    << p[1] << "," << p[2] << ") = code " << c << " outside brick (" << bx << ","
                    << by << "," << bz << ") range (" << gotLo << ", " << gotHi << ")");
          }
        }
      }
    }
  }
}

// Builds the grid and its whole pyramid for one volume and checks every level.
void CheckVolume(const std::string& name, vtkDataArray* scalars, const Volume& v, int brickSize,
  int codeType, double offset, Stats& stats)
{
  std::mt19937 rng(1234u + static_cast<unsigned>(brickSize));
  std::ostringstream label;
  label << name << " " << v.Dims[0] << "x" << v.Dims[1] << "x" << v.Dims[2] << " brick "
        << brickSize;
  medvis::BrickGrid level;
  const bool built = medvis::BuildBrickGrid(scalars, v.Dims, brickSize, codeType, offset, level);
  MEDVIS_CHECK_MSG(built, label.str() << ": BuildBrickGrid failed");
  if (!built)
  {
    return;
  }
  int edge = brickSize;
  for (int l = 0; l < 16; ++l)
  {
    CheckLevel(label.str() + " level " + std::to_string(l), v, level, edge, offset, rng, stats);
    if (level.Dims[0] == 1 && level.Dims[1] == 1 && level.Dims[2] == 1)
    {
      return;
    }
    medvis::BrickGrid coarse;
    medvis::CoarsenBrickGrid(level, coarse);
    level = std::move(coarse);
    edge *= 2;
  }
  MEDVIS_CHECK_MSG(false, label.str() << ": the pyramid never reached one brick");
}

Volume RandomVolume(int nx, int ny, int nz, double lo, double hi, bool integer, unsigned seed)
{
  Volume v{ { nx, ny, nz }, {} };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(lo, hi);
  v.Values.resize(static_cast<size_t>(nx) * ny * nz);
  for (double& x : v.Values)
  {
    x = integer ? std::floor(value(rng)) : value(rng);
  }
  return v;
}
}

int TestMedVisBrickGrid(int, char*[])
{
  Stats stats;
  const int sizes[][3] = { { 37, 23, 11 }, { 17, 9, 33 }, { 2, 2, 2 }, { 41, 3, 2 } };
  for (const auto& d : sizes)
  {
    for (int brick : { 8, 5, 3, 2 })
    {
      // Signed 16-bit CT-like values, uploaded as value + 32768 in unsigned short.
      {
        Volume v = RandomVolume(d[0], d[1], d[2], -1024.0, 3072.0, true, 7u * brick + d[0]);
        vtkNew<vtkShortArray> a;
        a->SetNumberOfValues(static_cast<vtkIdType>(v.Values.size()));
        for (size_t i = 0; i < v.Values.size(); ++i)
          a->SetValue(static_cast<vtkIdType>(i), static_cast<short>(v.Values[i]));
        CheckVolume("short", a, v, brick, VTK_UNSIGNED_SHORT, -32768.0, stats);
      }
      // 8-bit data as is.
      {
        Volume v = RandomVolume(d[0], d[1], d[2], 0.0, 256.0, true, 11u * brick + d[1]);
        vtkNew<vtkUnsignedCharArray> a;
        a->SetNumberOfValues(static_cast<vtkIdType>(v.Values.size()));
        for (size_t i = 0; i < v.Values.size(); ++i)
          a->SetValue(static_cast<vtkIdType>(i), static_cast<unsigned char>(v.Values[i]));
        CheckVolume("uchar", a, v, brick, VTK_UNSIGNED_CHAR, 0.0, stats);
      }
      // Float with NaN voxels (one in seven) and, in the first volume, an all-NaN slab x < 9:
      // bricks there are empty.
      {
        Volume v = RandomVolume(d[0], d[1], d[2], -5.0, 5.0, false, 13u * brick + d[2]);
        std::mt19937 rng(99u + brick);
        for (size_t i = 0; i < v.Values.size(); ++i)
        {
          const int x = static_cast<int>(i % d[0]);
          if (rng() % 7 == 0 || (d[0] == 37 && x < 9))
            v.Values[i] = std::numeric_limits<double>::quiet_NaN();
        }
        vtkNew<vtkFloatArray> a;
        a->SetNumberOfValues(static_cast<vtkIdType>(v.Values.size()));
        for (size_t i = 0; i < v.Values.size(); ++i)
        {
          a->SetValue(static_cast<vtkIdType>(i), static_cast<float>(v.Values[i]));
          v.Values[i] = static_cast<float>(v.Values[i]); // what the grid sees
        }
        CheckVolume("float+NaN", a, v, brick, VTK_FLOAT, 0.0, stats);
      }
    }
  }
  // A lone extreme voxel at every position of a small volume: each must raise exactly the
  // bricks whose footprint holds it (catches an off-by-one at any face, which random data could
  // mask where a neighbour holds the same extreme).
  {
    const int d[3] = { 13, 7, 6 };
    for (int brick : { 4, 5 })
    {
      for (int pos = 0; pos < d[0] * d[1] * d[2]; pos += 1)
      {
        Volume v{ { d[0], d[1], d[2] }, std::vector<double>(d[0] * d[1] * d[2], 10.0) };
        v.Values[pos] = 200.0;
        vtkNew<vtkUnsignedCharArray> a;
        a->SetNumberOfValues(static_cast<vtkIdType>(v.Values.size()));
        for (size_t i = 0; i < v.Values.size(); ++i)
          a->SetValue(static_cast<vtkIdType>(i), static_cast<unsigned char>(v.Values[i]));
        const int before = Failures;
        CheckVolume("spike " + std::to_string(pos), a, v, brick, VTK_UNSIGNED_CHAR, 0.0, stats);
        if (Failures > before + 8)
        {
          break; // one broken face floods the log: enough said
        }
      }
    }
  }
  std::printf("TestMedVisBrickGrid: %lld levels, %lld bricks, %lld samples; %d checks, %d "
              "failed\n",
    stats.Levels, stats.Bricks, stats.Samples, medvistest::Checks(), Failures);
  return Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
