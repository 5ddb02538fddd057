// Unit tests of the CPU-side ray/box geometry (vtkMedVisRayGeometry): the robust slab test,
// the volume frames (texture/index/world), the VTK -> GLM matrix conversion and the
// projection of a box to a viewport rectangle. No rendering: every expectation is computed
// by hand or by VTK itself (vtkImageData::TransformIndexToPhysicalPoint,
// vtkMatrix4x4::MultiplyPoint).
#include "MedVisTestHelpers.h"
#include "Private/vtkMedVisRayGeometry.h"

#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkVolume.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

namespace
{
int& Failures = medvistest::Failures();
int& Checks = medvistest::Checks();
#define GEO_CHECK(cond, what) MEDVIS_CHECK_MSG(cond, what)

std::string Str(const glm::dvec3& v)
{
  std::ostringstream s;
  s.precision(17);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

std::string Ray(const glm::dvec3& o, const glm::dvec3& d)
{
  return "origin " + Str(o) + " direction " + Str(d);
}

bool Near(double a, double b, double tol)
{
  return std::abs(a - b) <= tol;
}

// |a - b| <= rel * max(1, |b|) for every component.
bool NearRel(const glm::dvec3& a, const glm::dvec3& b, double rel)
{
  const double scale = std::max({ 1.0, std::abs(b.x), std::abs(b.y), std::abs(b.z) });
  return std::abs(a.x - b.x) <= rel * scale && std::abs(a.y - b.y) <= rel * scale &&
    std::abs(a.z - b.z) <= rel * scale;
}

bool AnyNaN(double a, double b)
{
  return std::isnan(a) || std::isnan(b);
}

// Runs the slab test and checks the expected hit and interval (when a hit is expected).
void ExpectRay(const char* label, const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo,
  const glm::dvec3& hi, bool expectHit, double expectNear, double expectFar, double tol)
{
  double tNear = 0.0, tFar = 0.0;
  const bool hit = medvis::IntersectRayBox(o, d, lo, hi, tNear, tFar);
  const std::string ray = std::string(label) + ": " + Ray(o, d) + " box " + Str(lo) + "-" +
    Str(hi) + " got hit=" + std::to_string(hit) + " tNear=" + std::to_string(tNear) +
    " tFar=" + std::to_string(tFar);
  GEO_CHECK(!AnyNaN(tNear, tFar), ray);
  GEO_CHECK(hit == expectHit, ray << " expected hit=" << expectHit);
  if (expectHit && hit)
  {
    GEO_CHECK(Near(tNear, expectNear, tol), ray << " expected tNear=" << expectNear);
    GEO_CHECK(Near(tFar, expectFar, tol), ray << " expected tFar=" << expectFar);
  }
}

//------------------------------------------------------------------------------
// Reference slab test, written independently: a zero direction component is handled by an
// explicit in-slab test instead of IEEE infinities, and t uses a division.
bool ReferenceRayBox(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo,
  const glm::dvec3& hi, double& tNear, double& tFar)
{
  tNear = -std::numeric_limits<double>::infinity();
  tFar = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      if (o[a] < lo[a] || o[a] > hi[a])
      {
        return false;
      }
      continue;
    }
    double t0 = (lo[a] - o[a]) / d[a];
    double t1 = (hi[a] - o[a]) / d[a];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    tNear = std::max(tNear, t0);
    tFar = std::min(tFar, t1);
  }
  return tNear <= tFar;
}

//------------------------------------------------------------------------------
void TestIntersectRayBox()
{
  const glm::dvec3 lo(-1.0), hi(1.0);
  const double eps = 1e-14;

  // Axis-aligned rays, hitting and missing, both directions along each axis.
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double sign : { 1.0, -1.0 })
    {
      glm::dvec3 o(0.25, -0.5, 0.75);
      o[axis] = -5.0 * sign;
      glm::dvec3 d(0.0);
      d[axis] = sign;
      ExpectRay("axis hit", o, d, lo, hi, true, 4.0, 6.0, eps);
      glm::dvec3 miss = o;
      miss[(axis + 1) % 3] = 1.5; // outside the slab of the next axis
      ExpectRay("axis miss", miss, d, lo, hi, false, 0, 0, 0);
      ExpectRay("axis miss pointing away", o, -d, lo, hi, true, -6.0, -4.0, eps);
    }
  }
  // Scaled direction: t is a line parameter, not a distance.
  ExpectRay("scaled direction", { -5, 0, 0 }, { 4, 0, 0 }, lo, hi, true, 1.0, 1.5, eps);
  // Asymmetric box.
  ExpectRay(
    "asymmetric box", { 0, 0, 0 }, { 0, 0, 1 }, { -1, -2, 3 }, { 2, 5, 7 }, true, 3.0, 7.0, eps);

  // Direction components exactly +0.0 and -0.0 (ray parallel to faces), inside and outside
  // the slab of that axis.
  for (double zero : { +0.0, -0.0 })
  {
    for (double zero2 : { +0.0, -0.0 })
    {
      const glm::dvec3 d(1.0, zero, zero2);
      ExpectRay("parallel inside", { -3, 0.5, -0.5 }, d, lo, hi, true, 2.0, 4.0, eps);
      ExpectRay("parallel outside +y", { -3, 1.25, 0 }, d, lo, hi, false, 0, 0, 0);
      ExpectRay("parallel outside -y", { -3, -1.25, 0 }, d, lo, hi, false, 0, 0, 0);
      ExpectRay("parallel outside +z", { -3, 0, 1.25 }, d, lo, hi, false, 0, 0, 0);
      ExpectRay("parallel outside -z", { -3, 0, -1.25 }, d, lo, hi, false, 0, 0, 0);
      // Origin inside the box, parallel to two face pairs.
      ExpectRay("parallel from inside", { 0.5, 0, 0 }, d, lo, hi, true, -1.5, 0.5, eps);
      // The same with the moving component negative.
      const glm::dvec3 dn(zero, -2.0, zero2);
      ExpectRay("parallel inside, -y", { 0.5, 3, 0.5 }, dn, lo, hi, true, 1.0, 2.0, eps);
      ExpectRay("parallel outside, -y", { 1.5, 3, 0.5 }, dn, lo, hi, false, 0, 0, 0);
    }
  }

  // Rays starting exactly on a face with a zero component (0 * inf would be NaN): the ray
  // lies in the closed slab, so only the other axes restrict it.
  for (double zero : { +0.0, -0.0 })
  {
    // On the x-min and x-max faces, moving along z.
    ExpectRay("on x-min face", { -1, 0.3, -5 }, { zero, 0.0, 1.0 }, lo, hi, true, 4.0, 6.0, eps);
    ExpectRay("on x-max face", { 1, 0.3, -5 }, { zero, 0.0, 1.0 }, lo, hi, true, 4.0, 6.0, eps);
    // On a face, the origin also inside the box's face: interval around 0.
    ExpectRay("on face, inside", { -1, 0, 0 }, { zero, 0.0, 1.0 }, lo, hi, true, -1.0, 1.0, eps);
    ExpectRay(
      "on face, inside, -z", { 1, 0, 0.5 }, { zero, -0.0, -1.0 }, lo, hi, true, -0.5, 1.5, eps);
    // On an edge (two zero components on faces).
    ExpectRay("on edge", { -1, 1, -5 }, { zero, -zero, 1.0 }, lo, hi, true, 4.0, 6.0, eps);
    ExpectRay("on edge, other", { 1, -1, 5 }, { -zero, zero, -1.0 }, lo, hi, true, 4.0, 6.0, eps);
    // Grazing a face from outside along x: y on the face, y component zero.
    ExpectRay("grazing y-max", { -5, 1, 0 }, { 1.0, zero, 0.0 }, lo, hi, true, 4.0, 6.0, eps);
    ExpectRay("grazing y-min", { 5, -1, 0 }, { -1.0, zero, -0.0 }, lo, hi, true, 4.0, 6.0, eps);
    // On the face plane but beyond the face's extent: miss.
    ExpectRay("face plane, off face", { -1, 2, -5 }, { zero, 0.0, 1.0 }, lo, hi, false, 0, 0, 0);
    // Asymmetric box, the origin on its faces.
    ExpectRay("asym on face", { 2, 5, 0 }, { zero, zero, 1.0 }, { -1, -2, 3 }, { 2, 5, 7 }, true,
      3.0, 7.0, eps);
  }
  // The same with the parallel axis last (z) and first (x), so that no evaluation order of
  // the slabs can hide a NaN.
  for (double zero : { +0.0, -0.0 })
  {
    ExpectRay("on z-min face", { -5, 0.3, -1 }, { 1.0, 0.0, zero }, lo, hi, true, 4.0, 6.0, eps);
    ExpectRay("on z-max face", { 5, 0.3, 1 }, { -1.0, 0.0, zero }, lo, hi, true, 4.0, 6.0, eps);
    ExpectRay("on y-max face", { 0.3, 1, -5 }, { 0.0, zero, 1.0 }, lo, hi, true, 4.0, 6.0, eps);
    ExpectRay("on y/z edge", { -5, -1, 1 }, { 1.0, zero, -zero }, lo, hi, true, 4.0, 6.0, eps);
    ExpectRay(
      "on z face, moving in y", { 0.5, -5, 1 }, { -zero, 2.0, zero }, lo, hi, true, 2.0, 3.0, eps);
  }
  // A ray starting on a face moving perpendicular to it.
  ExpectRay("on face, entering", { -1, 0, 0 }, { 1, 0, 0 }, lo, hi, true, 0.0, 2.0, eps);
  ExpectRay("on face, leaving", { -1, 0, 0 }, { -1, 0, 0 }, lo, hi, true, -2.0, 0.0, eps);

  // Origin inside the box: tNear < 0 < tFar, both points on the surface.
  {
    const glm::dvec3 o(0.2, -0.3, 0.1);
    const glm::dvec3 d = glm::normalize(glm::dvec3(1.0, 2.0, -3.0));
    double tNear = 0, tFar = 0;
    const bool hit = medvis::IntersectRayBox(o, d, lo, hi, tNear, tFar);
    GEO_CHECK(hit, Ray(o, d));
    GEO_CHECK(tNear < 0.0 && tFar > 0.0, "inside: tNear=" << tNear << " tFar=" << tFar);
    // The z slab limits both ends: z = 0.1 - 3t/|.|, exits at z=-1, enters at z=+1.
    const double len = std::sqrt(14.0);
    GEO_CHECK(Near(tFar, 1.1 * len / 3.0, 1e-14), "inside tFar=" << tFar);
    GEO_CHECK(Near(tNear, -0.9 * len / 3.0, 1e-14), "inside tNear=" << tNear);
    const glm::dvec3 pn = o + tNear * d, pf = o + tFar * d;
    GEO_CHECK(Near(pn.z, 1.0, 1e-14), "entry point " << Str(pn));
    GEO_CHECK(Near(pf.z, -1.0, 1e-14), "exit point " << Str(pf));
  }

  // Diagonal rays against hand-computed values.
  ExpectRay("diagonal", { -2, -2, -2 }, { 1, 1, 1 }, lo, hi, true, 1.0, 3.0, eps);
  {
    const double s = std::sqrt(3.0);
    ExpectRay(
      "diagonal unit", { -2, -2, -2 }, glm::dvec3(1.0 / s), lo, hi, true, s, 3.0 * s, 1e-14);
    ExpectRay("diagonal reverse", { 2, -2, 2 }, glm::dvec3(-1.0 / s, 1.0 / s, -1.0 / s), lo, hi,
      true, s, 3.0 * s, 1e-14);
  }
  // x: [1, 2]; y: [0, 2]; z (negative component): [-1, 3] -> [1, 2].
  ExpectRay("oblique", { -3, -1, 0.5 }, { 2, 1, -0.5 }, lo, hi, true, 1.0, 2.0, eps);
  // Touching an edge exactly: x: [2, 4], y: [-2, 2] -> the single point t = 2.
  ExpectRay("touching edge", { -3, 0, 0 }, { 1, 0.5, 0 }, lo, hi, true, 2.0, 2.0, eps);
  // Just missing the same edge.
  ExpectRay("missing edge", { -3, 0, 0 }, { 1, 0.51, 0 }, lo, hi, false, 0, 0, 0);
  // Diagonal that passes beside the box.
  ExpectRay("diagonal miss", { -2, -2, 2.5 }, { 1, 1, 0 }, lo, hi, false, 0, 0, 0);

  // A huge box far from the origin (1e6 mm): relative precision must stay at 1e-12 or so.
  {
    const glm::dvec3 c(1.0e6, -2.0e6, 1.5e6);
    const glm::dvec3 blo = c - 100.0, bhi = c + 100.0;
    ExpectRay("far, axis", c + glm::dvec3(-1000, 10, -20), { 1, 0, 0 }, blo, bhi, true, 900.0,
      1100.0, 1e-9);
    ExpectRay(
      "far, axis miss", c + glm::dvec3(-1000, 150, -20), { 1, 0, 0 }, blo, bhi, false, 0, 0, 0);
    ExpectRay("far, parallel on face", c + glm::dvec3(100, 100, -1000), { -0.0, 0.0, 1 }, blo, bhi,
      true, 900.0, 1100.0, 1e-9);
    const double s = std::sqrt(3.0);
    // From a camera 300 mm off each axis: enters at 200*sqrt3, leaves at 400*sqrt3.
    ExpectRay(
      "far, diagonal", c - 300.0, glm::dvec3(1.0 / s), blo, bhi, true, 200.0 * s, 400.0 * s, 1e-9);
    // A huge box (1e6 mm half-size) seen from the world origin.
    const glm::dvec3 hlo(-1.0e6), hhi(1.0e6);
    ExpectRay("huge box, inside", { 0, 0, 0 }, { 0, 0, 1 }, hlo, hhi, true, -1.0e6, 1.0e6, 1e-6);
    ExpectRay("huge box, far origin", { 3.0e6, 0.5, -0.25 }, { -1, 0, 0 }, hlo, hhi, true, 2.0e6,
      4.0e6, 1e-6);
    // Oblique ray from far away to the far box: the entry/exit points must lie on the box.
    const glm::dvec3 o = c + glm::dvec3(-5000.0, -3000.0, 4000.0);
    const glm::dvec3 target = c + glm::dvec3(10.0, -20.0, 30.0);
    const glm::dvec3 d = glm::normalize(target - o);
    double tNear = 0, tFar = 0;
    const bool hit = medvis::IntersectRayBox(o, d, blo, bhi, tNear, tFar);
    GEO_CHECK(hit && !AnyNaN(tNear, tFar), Ray(o, d));
    double rNear = 0, rFar = 0;
    // The same in box-local coordinates (c subtracted exactly) must agree.
    ReferenceRayBox(o - c, d, blo - c, bhi - c, rNear, rFar);
    GEO_CHECK(Near(tNear, rNear, 1e-9 * rFar), "far oblique tNear " << tNear << " vs " << rNear);
    GEO_CHECK(Near(tFar, rFar, 1e-9 * rFar), "far oblique tFar " << tFar << " vs " << rFar);
    const glm::dvec3 pn = o + tNear * d - c, pf = o + tFar * d - c;
    const double onFaceN =
      std::max({ std::abs(pn.x), std::abs(pn.y), std::abs(pn.z) }); // 100 when on the surface
    const double onFaceF = std::max({ std::abs(pf.x), std::abs(pf.y), std::abs(pf.z) });
    GEO_CHECK(Near(onFaceN, 100.0, 1e-6), "far entry point (box-local) " << Str(pn));
    GEO_CHECK(Near(onFaceF, 100.0, 1e-6), "far exit point (box-local) " << Str(pf));
  }

  // A sweep of random rays (fixed seed): never NaN, and the same answer as the reference.
  {
    std::mt19937_64 rng(20240517u);
    std::uniform_real_distribution<double> coord(-3.0, 3.0);
    std::uniform_real_distribution<double> comp(-1.0, 1.0);
    std::uniform_int_distribution<int> pick(0, 7);
    const glm::dvec3 boxes[2][2] = { { glm::dvec3(-1.0), glm::dvec3(1.0) },
      { glm::dvec3(-0.5, 2.0, -7.0), glm::dvec3(1.5, 2.25, 3.0) } };
    int nanCount = 0, mismatches = 0, hits = 0, reported = 0;
    const int rays = 200000;
    for (int n = 0; n < rays; ++n)
    {
      const glm::dvec3 blo = boxes[n & 1][0], bhi = boxes[n & 1][1];
      glm::dvec3 o(coord(rng), coord(rng), coord(rng));
      glm::dvec3 d(comp(rng), comp(rng), comp(rng));
      for (int a = 0; a < 3; ++a)
      {
        // Independent choices, so that a zero component often meets an origin on that face.
        switch (pick(rng))
        {
          case 0:
          case 1:
            d[a] = +0.0;
            break;
          case 2:
          case 3:
            d[a] = -0.0;
            break;
          default:
            break;
        }
        switch (pick(rng))
        {
          case 0:
          case 1:
            o[a] = blo[a];
            break; // on a face plane
          case 2:
          case 3:
            o[a] = bhi[a];
            break;
          case 4:
            o[a] = 0.5 * (blo[a] + bhi[a]);
            break;
          default:
            break;
        }
      }
      if (d.x == 0.0 && d.y == 0.0 && d.z == 0.0)
      {
        d.z = (n & 2) ? 1.0 : -1.0;
      }
      if (n % 97 == 0)
      {
        d *= 1.0e-300; // tiny components: huge reciprocals and line parameters
      }
      else if (n % 89 == 0)
      {
        d *= 1.0e300;
      }
      double tNear = 0, tFar = 0, rNear = 0, rFar = 0;
      const bool hit = medvis::IntersectRayBox(o, d, blo, bhi, tNear, tFar);
      const bool ref = ReferenceRayBox(o, d, blo, bhi, rNear, rFar);
      if (AnyNaN(tNear, tFar))
      {
        ++nanCount;
        if (reported++ < 10)
        {
          std::cerr << "NaN interval for " << Ray(o, d) << ": " << tNear << " " << tFar << "\n";
        }
        continue;
      }
      hits += hit ? 1 : 0;
      // The reference's interval is finite whenever it got past the parallel-slab tests.
      const bool refFinite = std::isfinite(rNear) && std::isfinite(rFar);
      const double scale = refFinite
        ? std::max({ std::abs(rNear), std::abs(rFar), std::numeric_limits<double>::min() })
        : 0.0;
      bool ok = true;
      if (hit != ref)
      {
        // Only tolerable for grazing rays whose interval is degenerate up to rounding.
        ok = refFinite && std::abs(rFar - rNear) <= 1e-12 * scale;
      }
      else if (hit)
      {
        ok = std::abs(tNear - rNear) <= 1e-12 * scale && std::abs(tFar - rFar) <= 1e-12 * scale;
        // Points inside the interval lie in the (closed) box.
        if (ok && std::isfinite(tNear) && std::isfinite(tFar))
        {
          const glm::dvec3 mid = o + 0.5 * (tNear + tFar) * d;
          for (int a = 0; a < 3; ++a)
          {
            ok = ok && mid[a] >= blo[a] - 1e-12 && mid[a] <= bhi[a] + 1e-12;
          }
        }
      }
      if (!ok)
      {
        ++mismatches;
        if (reported++ < 10)
        {
          std::cerr.precision(17);
          std::cerr << "mismatch for " << Ray(o, d) << " box " << Str(blo) << "-" << Str(bhi)
                    << ": got " << hit << " [" << tNear << ", " << tFar << "], reference " << ref
                    << " [" << rNear << ", " << rFar << "]\n";
        }
      }
    }
    std::cout << "random sweep: " << rays << " rays, " << hits << " hits, " << nanCount << " NaN, "
              << mismatches << " mismatches\n";
    GEO_CHECK(nanCount == 0, nanCount << " rays gave a NaN interval");
    GEO_CHECK(mismatches == 0, mismatches << " rays disagree with the reference slab test");
    GEO_CHECK(hits > rays / 20, "suspiciously few hits: " << hits);
  }
}

//------------------------------------------------------------------------------
void TestToGlm()
{
  vtkNew<vtkMatrix4x4> m;
  // Every element distinct, and a projective last row, so any transposition shows.
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      m->SetElement(r, c, 1.0 + r * 4 + c + 0.125 * r * c);
    }
  }
  const glm::dmat4 g = medvis::ToGlm(m);
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      GEO_CHECK(g[c][r] == m->GetElement(r, c),
        "ToGlm element (row " << r << ", col " << c << "): " << g[c][r] << " vs "
                              << m->GetElement(r, c));
    }
  }
  const double points[3][4] = { { 1, 0, 0, 0 }, { 0.5, -2, 3, 1 }, { -7.25, 1e3, 0.125, 2 } };
  for (const auto& p : points)
  {
    double ref[4];
    m->MultiplyPoint(p, ref);
    const glm::dvec4 got = g * glm::dvec4(p[0], p[1], p[2], p[3]);
    for (int i = 0; i < 4; ++i)
    {
      GEO_CHECK(Near(got[i], ref[i], 1e-12 * std::max(1.0, std::abs(ref[i]))),
        "ToGlm * p component " << i << ": " << got[i] << " vs MultiplyPoint " << ref[i]);
    }
  }
  // Translation sits in the last column of the VTK matrix and in g[3] in GLM.
  vtkNew<vtkMatrix4x4> t;
  t->SetElement(0, 3, 10.0);
  t->SetElement(1, 3, -20.0);
  t->SetElement(2, 3, 30.0);
  const glm::dmat4 gt = medvis::ToGlm(t);
  GEO_CHECK(gt[3] == glm::dvec4(10.0, -20.0, 30.0, 1.0), "translation column of ToGlm");
  GEO_CHECK(medvis::ToGlm(nullptr) == glm::dmat4(1.0), "ToGlm(nullptr) is not the identity");
}

//------------------------------------------------------------------------------
// World point of the local sample (i, j, k) (counted from the extent minimum) per VTK.
glm::dvec3 VtkWorldPoint(
  vtkImageData* image, const vtkMatrix4x4* volumeMatrix, double i, double j, double k)
{
  int extent[6];
  image->GetExtent(extent);
  double p[3];
  image->TransformContinuousIndexToPhysicalPoint(i + extent[0], j + extent[2], k + extent[4], p);
  if (!volumeMatrix)
  {
    return { p[0], p[1], p[2] };
  }
  const double in[4] = { p[0], p[1], p[2], 1.0 };
  double out[4];
  const_cast<vtkMatrix4x4*>(volumeMatrix)->MultiplyPoint(in, out);
  return { out[0] / out[3], out[1] / out[3], out[2] / out[3] };
}

glm::dvec3 Apply(const glm::dmat4& m, const glm::dvec3& p)
{
  const glm::dvec4 h = m * glm::dvec4(p, 1.0);
  return glm::dvec3(h) / h.w;
}

void CheckFrames(const char* label, vtkImageData* image, const vtkMatrix4x4* volumeMatrix)
{
  const medvis::VolumeFrames frames = medvis::ComputeVolumeFrames(image, volumeMatrix);
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3];
  image->GetSpacing(spacing);
  GEO_CHECK(frames.Dimensions == glm::ivec3(dims[0], dims[1], dims[2]),
    label << ": Dimensions " << frames.Dimensions.x << "x" << frames.Dimensions.y << "x"
          << frames.Dimensions.z);
  GEO_CHECK(frames.Spacing == glm::dvec3(spacing[0], spacing[1], spacing[2]),
    label << ": Spacing " << Str(frames.Spacing));
  const glm::dvec3 d(dims[0], dims[1], dims[2]);
  GEO_CHECK(NearRel(frames.TextureBoxMin, 0.5 / d, 1e-15),
    label << ": TextureBoxMin " << Str(frames.TextureBoxMin));
  GEO_CHECK(NearRel(frames.TextureBoxMax, 1.0 - 0.5 / d, 1e-15),
    label << ": TextureBoxMax " << Str(frames.TextureBoxMax));

  int bad = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const glm::dvec3 expected = VtkWorldPoint(image, volumeMatrix, i, j, k);
        const glm::dvec3 tex((i + 0.5) / dims[0], (j + 0.5) / dims[1], (k + 0.5) / dims[2]);
        const glm::dvec3 fromTex = Apply(frames.TextureToWorld, tex);
        const glm::dvec3 fromIndex = Apply(frames.IndexToWorld, glm::dvec3(i, j, k));
        const bool ok = NearRel(fromTex, expected, 1e-9) && NearRel(fromIndex, expected, 1e-9);
        if (!ok && bad++ < 5)
        {
          GEO_CHECK(NearRel(fromTex, expected, 1e-9),
            label << ": TextureToWorld of sample (" << i << "," << j << "," << k << ") texture "
                  << Str(tex) << " gives " << Str(fromTex) << ", VTK gives " << Str(expected));
          GEO_CHECK(NearRel(fromIndex, expected, 1e-9),
            label << ": IndexToWorld of sample (" << i << "," << j << "," << k << ") gives "
                  << Str(fromIndex) << ", VTK gives " << Str(expected));
        }
      }
    }
  }
  GEO_CHECK(bad == 0, label << ": " << bad << " samples map to the wrong world point");

  // The texture box corners are the first and last samples.
  const glm::dvec3 first = VtkWorldPoint(image, volumeMatrix, 0, 0, 0);
  const glm::dvec3 last = VtkWorldPoint(image, volumeMatrix, dims[0] - 1, dims[1] - 1, dims[2] - 1);
  GEO_CHECK(NearRel(Apply(frames.TextureToWorld, frames.TextureBoxMin), first, 1e-9),
    label << ": TextureBoxMin maps to " << Str(Apply(frames.TextureToWorld, frames.TextureBoxMin))
          << ", first sample is at " << Str(first));
  GEO_CHECK(NearRel(Apply(frames.TextureToWorld, frames.TextureBoxMax), last, 1e-9),
    label << ": TextureBoxMax maps to " << Str(Apply(frames.TextureToWorld, frames.TextureBoxMax))
          << ", last sample is at " << Str(last));
  // Texture 0 and 1 are the outer voxel faces, half a voxel beyond the samples.
  const glm::dvec3 outer0 = VtkWorldPoint(image, volumeMatrix, -0.5, -0.5, -0.5);
  const glm::dvec3 outer1 =
    VtkWorldPoint(image, volumeMatrix, dims[0] - 0.5, dims[1] - 0.5, dims[2] - 0.5);
  GEO_CHECK(NearRel(Apply(frames.TextureToWorld, glm::dvec3(0.0)), outer0, 1e-9),
    label << ": texture (0,0,0) maps to " << Str(Apply(frames.TextureToWorld, glm::dvec3(0.0)))
          << ", expected " << Str(outer0));
  GEO_CHECK(NearRel(Apply(frames.TextureToWorld, glm::dvec3(1.0)), outer1, 1e-9),
    label << ": texture (1,1,1) maps to " << Str(Apply(frames.TextureToWorld, glm::dvec3(1.0)))
          << ", expected " << Str(outer1));
  // Affine frames: the last row stays (0, 0, 0, 1).
  GEO_CHECK(frames.TextureToWorld[0][3] == 0.0 && frames.TextureToWorld[1][3] == 0.0 &&
      frames.TextureToWorld[2][3] == 0.0 && frames.TextureToWorld[3][3] == 1.0,
    label << ": TextureToWorld is not affine");
}

void TestComputeVolumeFrames()
{
  // Non-zero extent start, origin, anisotropic spacing and a rotated direction matrix.
  vtkNew<vtkImageData> image;
  image->SetExtent(3, 14, -2, 6, 5, 11);
  image->SetOrigin(12.5, -30.25, 104.0);
  image->SetSpacing(0.7, 1.3, 2.9);
  {
    // A proper rotation: 30 deg about z, then 50 deg about x, then -20 deg about y.
    vtkNew<vtkMatrix4x4> r;
    vtkNew<vtkVolume> helper;
    helper->RotateZ(30.0);
    helper->RotateX(50.0);
    helper->RotateY(-20.0);
    helper->GetMatrix(r);
    vtkNew<vtkMatrix3x3> direction;
    for (int row = 0; row < 3; ++row)
    {
      for (int col = 0; col < 3; ++col)
      {
        direction->SetElement(row, col, r->GetElement(row, col));
      }
    }
    GEO_CHECK(std::abs(direction->Determinant() - 1.0) < 1e-12, "test direction not a rotation");
    image->SetDirectionMatrix(direction);
  }
  CheckFrames("rotated image, no volume matrix", image, nullptr);

  // A vtkVolume-like matrix: rotation + translation, as vtkVolume::GetMatrix gives it.
  vtkNew<vtkVolume> volume;
  volume->SetOrientation(15.0, -40.0, 70.0);
  volume->SetPosition(250.0, -125.5, 60.25);
  volume->SetOrigin(5.0, 6.0, 7.0);
  vtkNew<vtkMatrix4x4> volumeMatrix;
  volume->GetMatrix(volumeMatrix);
  CheckFrames("rotated image, vtkVolume matrix", image, volumeMatrix);

  // The same 1e6 mm from the world origin (image origin and volume translation).
  image->SetOrigin(1.0e6 + 0.25, -2.0e6, 1.5e6);
  vtkNew<vtkMatrix4x4> farMatrix;
  farMatrix->DeepCopy(volumeMatrix);
  farMatrix->SetElement(0, 3, 1.0e6);
  farMatrix->SetElement(2, 3, -3.0e6);
  CheckFrames("far image, far volume matrix", image, farMatrix);

  // Identity direction, extent starting at 0: the plain case.
  vtkNew<vtkImageData> plain;
  plain->SetDimensions(4, 5, 6);
  plain->SetSpacing(1.0, 2.0, 0.5);
  plain->SetOrigin(-1.0, 0.0, 2.0);
  CheckFrames("plain image", plain, nullptr);
  {
    const medvis::VolumeFrames f = medvis::ComputeVolumeFrames(plain, nullptr);
    // Hand check: index (3, 4, 5) -> (-1 + 3, 0 + 8, 2 + 2.5).
    const glm::dvec3 p = Apply(f.IndexToWorld, glm::dvec3(3, 4, 5));
    GEO_CHECK(NearRel(p, glm::dvec3(2.0, 8.0, 4.5), 1e-15), "plain IndexToWorld " << Str(p));
    const glm::dvec3 q = Apply(f.TextureToWorld, glm::dvec3(3.5 / 4, 4.5 / 5, 5.5 / 6));
    GEO_CHECK(NearRel(q, glm::dvec3(2.0, 8.0, 4.5), 1e-15), "plain TextureToWorld " << Str(q));
  }
}

//------------------------------------------------------------------------------
glm::dvec3 ToPixels(const glm::dmat4& toNdc, const glm::dvec3& p, int w, int h)
{
  const glm::dvec4 c = toNdc * glm::dvec4(p, 1.0);
  return { (c.x / c.w + 1.0) * 0.5 * w, (c.y / c.w + 1.0) * 0.5 * h, c.z / c.w };
}

void CheckRectInViewport(const char* label, const int rect[4], int w, int h)
{
  GEO_CHECK(rect[0] >= 0 && rect[1] >= 0 && rect[2] > 0 && rect[3] > 0 && rect[0] + rect[2] <= w &&
      rect[1] + rect[3] <= h,
    label << ": rect " << rect[0] << " " << rect[1] << " " << rect[2] << " " << rect[3]
          << " not within the " << w << "x" << h << " viewport");
}

void TestProjectBoxToViewport()
{
  const int w = 800, h = 600;
  const glm::dmat4 proj = glm::perspective(glm::radians(40.0), double(w) / double(h), 0.5, 100.0);
  const glm::dmat4 view =
    glm::lookAt(glm::dvec3(1.0, 2.0, 10.0), glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0));
  const glm::dmat4 toNdc = proj * view;

  // Fully in view: the rect lies in the viewport and covers every projected corner.
  {
    const glm::dvec3 lo(-1.0, -0.5, -2.0), hi(1.5, 1.0, 0.5);
    int rect[4] = { -1, -1, -1, -1 };
    const bool visible = medvis::ProjectBoxToViewport(toNdc, lo, hi, w, h, rect);
    GEO_CHECK(visible, "box in view reported invisible");
    CheckRectInViewport("in view", rect, w, h);
    double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec3 p(
        (corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
      const glm::dvec3 px = ToPixels(toNdc, p, w, h);
      GEO_CHECK(px.x >= 0 && px.x <= w && px.y >= 0 && px.y <= h && px.z > -1 && px.z < 1,
        "test setup: corner " << corner << " not in view: " << Str(px));
      minX = std::min(minX, px.x);
      maxX = std::max(maxX, px.x);
      minY = std::min(minY, px.y);
      maxY = std::max(maxY, px.y);
      GEO_CHECK(rect[0] <= px.x && px.x <= rect[0] + rect[2] && rect[1] <= px.y &&
          px.y <= rect[1] + rect[3],
        "in view: corner " << corner << " at pixel " << Str(px) << " outside rect " << rect[0]
                           << " " << rect[1] << " " << rect[2] << " " << rect[3]);
    }
    // ... and is tight: at most a couple of pixels of margin, not the whole viewport.
    GEO_CHECK(rect[0] >= std::floor(minX) - 2 && rect[1] >= std::floor(minY) - 2 &&
        rect[0] + rect[2] <= std::ceil(maxX) + 2 && rect[1] + rect[3] <= std::ceil(maxY) + 2,
      "in view: rect " << rect[0] << " " << rect[1] << " " << rect[2] << " " << rect[3]
                       << " not tight around [" << minX << ", " << maxX << "] x [" << minY << ", "
                       << maxY << "]");
    GEO_CHECK(rect[2] < w && rect[3] < h, "in view: the rect is the whole viewport");
  }

  // Partly in view (beyond the left edge): clamped to the viewport.
  {
    const glm::dvec3 lo(-30.0, -0.5, -1.0), hi(0.0, 0.5, 1.0);
    int rect[4] = { -1, -1, -1, -1 };
    const bool visible = medvis::ProjectBoxToViewport(toNdc, lo, hi, w, h, rect);
    GEO_CHECK(visible, "box partly in view reported invisible");
    CheckRectInViewport("partly in view", rect, w, h);
    GEO_CHECK(rect[0] == 0, "partly in view: rect should start at the left edge, got " << rect[0]);
    GEO_CHECK(rect[2] < w, "partly in view: rect spans the whole width");
  }

  // A corner behind the camera (w <= 0): the whole viewport, conservatively.
  {
    // The eye (1, 2, 10) lies inside this box.
    const glm::dvec3 lo(-2.0, -2.0, -2.0), hi(3.0, 3.0, 12.0);
    int rect[4] = { -1, -1, -1, -1 };
    const bool visible = medvis::ProjectBoxToViewport(toNdc, lo, hi, w, h, rect);
    GEO_CHECK(visible, "camera inside the box: reported invisible");
    GEO_CHECK(rect[0] == 0 && rect[1] == 0 && rect[2] == w && rect[3] == h,
      "camera inside the box: rect " << rect[0] << " " << rect[1] << " " << rect[2] << " "
                                     << rect[3] << ", expected the whole viewport");
    // A box straddling the eye plane beside the eye.
    const glm::dvec3 lo2(0.5, 1.5, 9.0), hi2(1.5, 2.5, 11.0);
    const glm::dvec4 behind = toNdc * glm::dvec4(hi2, 1.0);
    GEO_CHECK(behind.w <= 0.0, "test setup: corner not behind the eye, w=" << behind.w);
    int rect2[4] = { -1, -1, -1, -1 };
    const bool visible2 = medvis::ProjectBoxToViewport(toNdc, lo2, hi2, w, h, rect2);
    GEO_CHECK(visible2 && rect2[0] == 0 && rect2[1] == 0 && rect2[2] == w && rect2[3] == h,
      "box across the eye plane: rect " << rect2[0] << " " << rect2[1] << " " << rect2[2] << " "
                                        << rect2[3] << ", expected the whole viewport");
    // A corner exactly on the eye plane (w == 0) counts as behind.
    const glm::dmat4 simple = glm::perspective(glm::radians(60.0), 1.0, 0.1, 10.0); // eye at 0
    int rect3[4] = { -1, -1, -1, -1 };
    const bool visible3 = medvis::ProjectBoxToViewport(
      simple, glm::dvec3(-1.0, -1.0, -3.0), glm::dvec3(1.0, 1.0, 0.0), 64, 32, rect3);
    GEO_CHECK(visible3 && rect3[0] == 0 && rect3[1] == 0 && rect3[2] == 64 && rect3[3] == 32,
      "corner on the eye plane: rect " << rect3[0] << " " << rect3[1] << " " << rect3[2] << " "
                                       << rect3[3] << ", expected the whole viewport");
    // ... also when that corner projects to 0/0 (x = y = 0 on the eye plane).
    int rect4[4] = { -1, -1, -1, -1 };
    const bool visible4 = medvis::ProjectBoxToViewport(
      simple, glm::dvec3(-1.0, -1.0, -3.0), glm::dvec3(0.0, 0.0, 0.0), 64, 32, rect4);
    GEO_CHECK(visible4 && rect4[0] == 0 && rect4[1] == 0 && rect4[2] == 64 && rect4[3] == 32,
      "corner at the eye: rect " << rect4[0] << " " << rect4[1] << " " << rect4[2] << " "
                                 << rect4[3] << ", expected the whole viewport");
  }

  // Entirely outside the view: false.
  {
    int rect[4] = { -1, -1, -1, -1 };
    GEO_CHECK(!medvis::ProjectBoxToViewport(
                toNdc, glm::dvec3(40.0, -1.0, -1.0), glm::dvec3(42.0, 1.0, 1.0), w, h, rect),
      "box far right of the view reported visible");
    GEO_CHECK(!medvis::ProjectBoxToViewport(
                toNdc, glm::dvec3(-1.0, 30.0, -1.0), glm::dvec3(1.0, 32.0, 1.0), w, h, rect),
      "box far above the view reported visible");
    GEO_CHECK(!medvis::ProjectBoxToViewport(
                toNdc, glm::dvec3(-1.0, -32.0, -1.0), glm::dvec3(1.0, -30.0, 1.0), w, h, rect),
      "box far below the view reported visible");
    // Beyond the far plane (100 from the eye along -z).
    GEO_CHECK(!medvis::ProjectBoxToViewport(
                toNdc, glm::dvec3(-1.0, -1.0, -200.0), glm::dvec3(1.0, 1.0, -150.0), w, h, rect),
      "box beyond the far plane reported visible");
  }

  // Orthographic projection (w = 1 everywhere): exact pixel bounds plus the 1-pixel margin.
  {
    const glm::dmat4 ortho = glm::ortho(-4.0, 4.0, -2.0, 2.0, -10.0, 10.0);
    int rect[4] = { -1, -1, -1, -1 };
    // x in [-1, 1] -> pixels [300, 500] of 800; y in [0, 1] -> pixels [300, 450] of 600.
    const bool visible = medvis::ProjectBoxToViewport(
      ortho, glm::dvec3(-1.0, 0.0, -1.0), glm::dvec3(1.0, 1.0, 1.0), w, h, rect);
    GEO_CHECK(visible, "orthographic box reported invisible");
    GEO_CHECK(rect[0] <= 300 && rect[0] >= 298 && rect[1] <= 300 && rect[1] >= 298 &&
        rect[0] + rect[2] >= 500 && rect[0] + rect[2] <= 502 && rect[1] + rect[3] >= 450 &&
        rect[1] + rect[3] <= 452,
      "orthographic rect " << rect[0] << " " << rect[1] << " " << rect[2] << " " << rect[3]
                           << ", expected about 299 299 202 152");
  }
}
}

int TestMedVisRayGeometry(int, char*[])
{
  TestIntersectRayBox();
  TestToGlm();
  TestComputeVolumeFrames();
  TestProjectBoxToViewport();
  std::cout << "TestMedVisRayGeometry: " << Checks << " checks, " << Failures << " failed\n";
  return Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
