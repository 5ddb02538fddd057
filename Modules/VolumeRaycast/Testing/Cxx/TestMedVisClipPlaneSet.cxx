// Unit test of the mapper's clip-plane set on the CPU (Private/vtkMedVisClipPlanes.h), with no
// rendering: what vtkMedVisRaycastMapper does with its planes before the shader sees them.
//  - TransformClipPlanes: a world plane moved into a frame by frameToWorld keeps the same side
//    for every point (sign of n.x + d in both frames), comes out with a unit normal, and its value
//    is the world value divided by the transformed normal's length;
//  - degenerate planes (zero normal, NaN or Inf components) are left out, counted, and described
//    in one Problem string (the mapper warns with it once per cause: its text is checked here);
//  - CullClipPlanes: planes whose side holds the whole box are left out, except the one cut-away
//    keeps when all of them hold it; a plane missing the box empties the cut-away set. The
//    semantic check does not use the rule: for random rays through the box (their box interval
//    from medvis::IntersectRayBox, tested in TestMedVisRayGeometry), ClipSegments gives
//    the same segments with the culled set as with the full one, in both modes;
//  - PackClipPlanes: the texture layout (rows of PlaneRow texels, padding that every point
//    satisfies).
#include "MedVisTestHelpers.h"
#include "Private/vtkMedVisClipPlanes.h"
#include "Private/vtkMedVisRayGeometry.h"
#include "Private/vtkMedVisShaderSource.h"

#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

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

void AddPlane(
  vtkPlaneCollection* planes, double nx, double ny, double nz, double ox, double oy, double oz)
{
  vtkNew<vtkPlane> plane;
  plane->SetNormal(nx, ny, nz);
  plane->SetOrigin(ox, oy, oz);
  planes->AddItem(plane);
}

// Culling must not change any ray's visible segments.
void CheckCullingKeepsRays(const std::string& what, const std::vector<glm::dvec4>& planes,
  const glm::dvec3& lo, const glm::dvec3& hi, std::mt19937& rng)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int mode = 0; mode < 2; ++mode)
  {
    medvis::ClipPlaneSet culled;
    culled.Planes = planes;
    medvis::CullClipPlanes(culled, lo, hi, mode);
    CHECK(culled.Planes.size() <= planes.size());
    for (int ray = 0; ray < 2000; ++ray)
    {
      const glm::dvec3 target = lo + (hi - lo) * glm::dvec3(unit(rng), unit(rng), unit(rng));
      const glm::dvec3 origin =
        target + 5.0 * glm::dvec3(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
      const glm::dvec3 dir = target - origin;
      double s0, s1;
      if (glm::length(dir) == 0.0 || !medvis::IntersectRayBox(origin, dir, lo, hi, s0, s1) ||
        !(s1 > s0))
      {
        continue;
      }
      double full[4], fewer[4];
      const int n = medvis::ClipSegments(planes, mode, origin, dir, s0, s1, full);
      const int m = medvis::ClipSegments(culled.Planes, mode, origin, dir, s0, s1, fewer);
      bool same = n == m;
      for (int i = 0; same && i < 2 * n; ++i)
      {
        same = std::abs(full[i] - fewer[i]) <= 1e-12 * (1.0 + std::abs(full[i]));
      }
      MEDVIS_CHECK_MSG(same,
        what << " mode " << mode << " ray " << ray << ": " << n << " segments with all planes, "
             << m << " with the " << culled.Planes.size() << " culled ones");
      if (!same)
      {
        break;
      }
    }
  }
}
}

int TestMedVisClipPlaneSet(int, char*[])
{
  std::mt19937 rng(13);

  // ---- Transform: a scaled, rotated, translated frame ----
  {
    // frame -> world: scale (2, 0.5, 3), a rotation about z by 30 degrees, translation.
    const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(2.0 * c, 2.0 * s, 0.0, 0.0);
    m[1] = glm::dvec4(-0.5 * s, 0.5 * c, 0.0, 0.0);
    m[2] = glm::dvec4(0.0, 0.0, 3.0, 0.0);
    m[3] = glm::dvec4(100.0, -40.0, 7.0, 1.0);
    vtkNew<vtkPlaneCollection> planes;
    AddPlane(planes, 1, 0, 0, 101, 0, 0);
    AddPlane(planes, 0.3, -0.7, 0.2, 100, -40, 8);
    AddPlane(planes, 0, 0, -1e-30, 0, 0, 9); // tiny but fine: only the direction matters
    medvis::ClipPlaneSet set;
    medvis::TransformClipPlanes(planes, m, set);
    CHECK(set.Planes.size() == 3);
    CHECK(set.Ignored == 0);
    CHECK(set.Problem.empty());
    std::uniform_real_distribution<double> coord(-3.0, 3.0);
    for (size_t i = 0; i < set.Planes.size() && i < 3; ++i)
    {
      const glm::dvec4& p = set.Planes[i];
      MEDVIS_CHECK_MSG(std::abs(glm::length(glm::dvec3(p)) - 1.0) < 1e-12, "plane " << i);
      vtkPlane* world = planes->GetItem(static_cast<int>(i));
      double n[3], o[3];
      world->GetNormal(n);
      world->GetOrigin(o);
      const glm::dvec4 w(n[0], n[1], n[2], -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]));
      const double scale = glm::length(glm::dvec3(glm::transpose(m) * w));
      for (int k = 0; k < 200; ++k)
      {
        const glm::dvec4 u(coord(rng), coord(rng), coord(rng), 1.0);
        const double inFrame = glm::dot(p, u);
        const double inWorld = glm::dot(w, m * u) / scale;
        MEDVIS_CHECK_MSG(std::abs(inFrame - inWorld) <= 1e-9 * (1.0 + std::abs(inWorld)),
          "plane " << i << ": " << inFrame << " in the frame, " << inWorld << " in world");
      }
    }
  }

  // ---- Degenerate planes: dropped, counted, described once ----
  {
    vtkNew<vtkPlaneCollection> planes;
    AddPlane(planes, 0, 0, 0, 1, 2, 3);
    AddPlane(planes, 1, 0, 0, 0, 0, 0);
    AddPlane(planes, std::nan(""), 0, 1, 0, 0, 0);
    AddPlane(planes, 0, 1, 0, std::numeric_limits<double>::infinity(), 0, 0);
    medvis::ClipPlaneSet set;
    medvis::TransformClipPlanes(planes, glm::dmat4(1.0), set);
    CHECK(set.Planes.size() == 1);
    CHECK(set.Ignored == 3);
    MEDVIS_CHECK_MSG(set.Problem ==
        "clip plane 0 has a zero normal (normal 0 0 0, origin 1 2 3) (and 2 more): ignored.",
      "problem: '" << set.Problem << "'");
    CHECK(set.Planes.size() == 1 && set.Planes[0] == glm::dvec4(1, 0, 0, 0));
    medvis::ClipPlaneSet none;
    medvis::TransformClipPlanes(nullptr, glm::dmat4(1.0), none);
    CHECK(none.Planes.empty() && none.Ignored == 0 && none.Problem.empty());
  }

  // ---- Culling for the box [0, 1] x [0, 2] x [0, 3] ----
  const glm::dvec3 lo(0.0), hi(1.0, 2.0, 3.0);
  const glm::dvec4 holdsBox(1, 0, 0, 1);        // x >= -1: the whole box
  const glm::dvec4 cutsBox(1, 0, 0, -0.5);      // x >= 0.5
  const glm::dvec4 cutsBox2(0, 0.6, 0.8, -1.0); // oblique
  const glm::dvec4 missesBox(1, 0, 0, -2);      // x >= 2: none of the box
  {
    medvis::ClipPlaneSet set;
    set.Planes = { holdsBox, cutsBox, cutsBox2 };
    set.Ignored = 2;
    set.Problem = "kept";
    medvis::CullClipPlanes(set, lo, hi, 0);
    CHECK(set.Planes == std::vector<glm::dvec4>({ cutsBox, cutsBox2 }));
    CHECK(set.Ignored == 2 && set.Problem == "kept");
    set.Planes = { holdsBox, cutsBox };
    medvis::CullClipPlanes(set, lo, hi, 1);
    CHECK(set.Planes == std::vector<glm::dvec4>({ cutsBox }));
    // All hold the box: keep clips nothing (no plane), cut-away removes everything (one plane).
    set.Planes = { holdsBox, glm::dvec4(0, 1, 0, 5) };
    medvis::CullClipPlanes(set, lo, hi, 0);
    CHECK(set.Planes.empty());
    set.Planes = { holdsBox, glm::dvec4(0, 1, 0, 5) };
    medvis::CullClipPlanes(set, lo, hi, 1);
    CHECK(set.Planes == std::vector<glm::dvec4>({ holdsBox }));
    // A plane missing the box: keep keeps it (everything is removed per ray), cut-away has no
    // region left inside the box (no plane).
    set.Planes = { missesBox, cutsBox };
    medvis::CullClipPlanes(set, lo, hi, 0);
    CHECK(set.Planes.size() == 2);
    set.Planes = { missesBox, cutsBox };
    medvis::CullClipPlanes(set, lo, hi, 1);
    CHECK(set.Planes.empty());
    set.Planes.clear();
    medvis::CullClipPlanes(set, lo, hi, 1);
    CHECK(set.Planes.empty());
  }
  {
    // PrepareClipPlanes = transform, then cull.
    vtkNew<vtkPlaneCollection> planes;
    AddPlane(planes, 1, 0, 0, -1, 0, 0); // holds the box
    AddPlane(planes, 0, 1, 0, 0, 1, 0);  // y >= 1
    AddPlane(planes, 0, 0, 0, 0, 0, 0);  // degenerate
    medvis::ClipPlaneSet set;
    medvis::PrepareClipPlanes(planes, glm::dmat4(1.0), lo, hi, 0, set);
    CHECK(set.Planes == std::vector<glm::dvec4>({ glm::dvec4(0, 1, 0, -1) }));
    CHECK(set.Ignored == 1 && !set.Problem.empty());
  }
  // Semantic: culling changes no ray, in either mode, for random sets.
  CheckCullingKeepsRays("fixed", { holdsBox, cutsBox, cutsBox2 }, lo, hi, rng);
  CheckCullingKeepsRays("all hold", { holdsBox, glm::dvec4(0, 1, 0, 5) }, lo, hi, rng);
  CheckCullingKeepsRays("one misses", { missesBox, cutsBox }, lo, hi, rng);
  {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 40; ++trial)
    {
      std::vector<glm::dvec4> planes;
      const int count = 1 + trial % 5;
      for (int i = 0; i < count; ++i)
      {
        glm::dvec3 n(unit(rng), unit(rng), unit(rng));
        n = glm::length(n) > 1e-3 ? glm::normalize(n) : glm::dvec3(1, 0, 0);
        const glm::dvec3 point =
          glm::dvec3(0.5, 1.0, 1.5) + 2.5 * glm::dvec3(unit(rng), unit(rng), unit(rng));
        planes.emplace_back(n, -glm::dot(n, point));
      }
      CheckCullingKeepsRays("random " + std::to_string(trial), planes, lo, hi, rng);
    }
  }

  // ---- Texture layout ----
  {
    int width = 0, height = 0;
    std::vector<float> texels;
    const std::vector<glm::dvec4> three = { glm::dvec4(1, 0, 0, -0.25), glm::dvec4(0, 1, 0, 0.5),
      glm::dvec4(0, 0, 1, 1e-9) };
    medvis::PackClipPlanes(three, 2, width, height, texels);
    CHECK(width == 2 && height == 2 && texels.size() == 16);
    const std::vector<float> expected = { 1, 0, 0, -0.25f, 0, 1, 0, 0.5f, 0, 0, 1,
      static_cast<float>(1e-9), 0, 0, 0, 1 };
    CHECK(texels == expected);
    const int row = medvis::raycast::PlaneRow;
    std::vector<glm::dvec4> many(row + 5, glm::dvec4(0, 0, 1, 0));
    medvis::PackClipPlanes(many, row, width, height, texels);
    CHECK(width == row && height == 2 && texels.size() == static_cast<size_t>(row) * 2 * 4);
    CHECK(texels[4 * (row + 4) + 2] == 1.f && texels[4 * (row + 5) + 3] == 1.f &&
      texels[4 * (row + 5) + 2] == 0.f);
    medvis::PackClipPlanes({ glm::dvec4(0, 0, 1, 0) }, row, width, height, texels);
    CHECK(width == 1 && height == 1 && texels.size() == 4);
  }

  std::printf("TestMedVisClipPlaneSet: %d checks, %d failed\n", medvistest::Checks(), Failures);
  return Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
