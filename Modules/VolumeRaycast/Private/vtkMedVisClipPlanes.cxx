#include "Private/vtkMedVisClipPlanes.h"

#include "Private/vtkMedVisRayGeometry.h"

#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace medvis
{
//------------------------------------------------------------------------------
void TransformClipPlanes(
  vtkPlaneCollection* planes, const glm::dmat4& frameToWorld, ClipPlaneSet& out)
{
  out.Planes.clear();
  out.Ignored = 0;
  out.Problem.clear();
  if (!planes)
  {
    return;
  }
  std::ostringstream problem;
  const glm::dmat4 transposed = glm::transpose(frameToWorld);
  const int count = planes->GetNumberOfItems();
  for (int i = 0; i < count; ++i)
  {
    vtkPlane* plane = planes->GetItem(i);
    if (!plane)
    {
      continue;
    }
    double n[3], o[3];
    plane->GetNormal(n);
    plane->GetOrigin(o);
    bool finite = true;
    for (int k = 0; k < 3; ++k)
    {
      finite = finite && std::isfinite(n[k]) && std::isfinite(o[k]);
    }
    const double length = finite ? std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) : 0.0;
    // Tiny but non-zero normals are fine: only the direction matters, normalised below.
    if (!finite || !(length > 0.0) || !std::isfinite(length))
    {
      if (out.Ignored++ == 0)
      {
        problem << "clip plane " << i << " has "
                << (finite ? "a zero normal" : "a NaN or Inf component") << " (normal " << n[0]
                << " " << n[1] << " " << n[2] << ", origin " << o[0] << " " << o[1] << " " << o[2]
                << ")";
      }
      continue;
    }
    const glm::dvec4 world(n[0], n[1], n[2], -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]));
    glm::dvec4 p = transposed * world;
    const double len = glm::length(glm::dvec3(p));
    if (!(len > 0.0) || !std::isfinite(len) || !std::isfinite(p.w))
    {
      if (out.Ignored++ == 0)
      {
        problem << "clip plane " << i << " is degenerate in the volume's frame";
      }
      continue;
    }
    // Unit normals keep the float copies on the GPU well scaled whatever the world units.
    out.Planes.push_back(p / len);
  }
  if (out.Ignored)
  {
    problem << (out.Ignored > 1 ? " (and " + std::to_string(out.Ignored - 1) + " more)" : "")
            << ": ignored.";
    out.Problem = problem.str();
  }
}

//------------------------------------------------------------------------------
void CullClipPlanes(ClipPlaneSet& set, const glm::dvec3& boxMin, const glm::dvec3& boxMax, int mode)
{
  std::vector<glm::dvec4> useful;
  bool regionMissesBox = false;
  for (const glm::dvec4& p : set.Planes)
  {
    int inside = 0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec3 c((corner & 1) ? boxMax.x : boxMin.x, (corner & 2) ? boxMax.y : boxMin.y,
        (corner & 4) ? boxMax.z : boxMin.z);
      inside += glm::dot(glm::dvec3(p), c) + p.w >= 0.0 ? 1 : 0;
    }
    regionMissesBox = regionMissesBox || inside == 0;
    if (inside < 8)
    {
      useful.push_back(p);
    }
  }
  if (mode == 1)
  {
    if (regionMissesBox)
    {
      useful.clear();
    }
    else if (useful.empty() && !set.Planes.empty())
    {
      useful.push_back(set.Planes.front()); // the region holds the whole box
    }
  }
  set.Planes.swap(useful);
}

//------------------------------------------------------------------------------
void PrepareClipPlanes(vtkPlaneCollection* planes, const glm::dmat4& frameToWorld,
  const glm::dvec3& boxMin, const glm::dvec3& boxMax, int mode, ClipPlaneSet& out)
{
  TransformClipPlanes(planes, frameToWorld, out);
  CullClipPlanes(out, boxMin, boxMax, mode);
}

//------------------------------------------------------------------------------
void PackClipPlanes(const std::vector<glm::dvec4>& planes, int rowLength, int& width, int& height,
  std::vector<float>& texels)
{
  const int count = static_cast<int>(planes.size());
  width = std::min(count, rowLength);
  height = (count + rowLength - 1) / rowLength;
  texels.assign(static_cast<size_t>(width) * height * 4, 0.f);
  for (size_t i = 3; i < texels.size(); i += 4)
  {
    texels[i] = 1.f;
  }
  for (int i = 0; i < count; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      texels[4 * static_cast<size_t>(i) + c] = static_cast<float>(planes[i][c]);
    }
  }
}

//------------------------------------------------------------------------------
int ClipSegments(const std::vector<glm::dvec4>& planes, int mode, const glm::dvec3& origin,
  const glm::dvec3& dir, double s0, double s1, double segments[4])
{
  if (planes.empty())
  {
    segments[0] = s0;
    segments[1] = s1;
    return s1 > s0 ? 1 : 0;
  }
  // [a, b]: where the line lies on every plane's side (the convex region).
  const double inf = std::numeric_limits<double>::infinity();
  double a = -inf, b = inf;
  const glm::dvec3 rounding = RayRounding(origin, dir);
  for (const glm::dvec4& p : planes)
  {
    const double num = glm::dot(glm::dvec3(p), origin) + p.w;
    double den = glm::dot(glm::dvec3(p), dir);
    // Parallel within rounding (RayRounding): the side of the ray's midpoint, a ray lying in the
    // plane on its side.
    const double tolerance = glm::dot(glm::abs(glm::dvec3(p)), rounding);
    if (std::abs(den) <= tolerance)
    {
      den = 0.0;
      if (num + 0.5 * glm::dot(glm::dvec3(p), dir) >= -tolerance)
      {
        continue;
      }
    }
    if (den > 0.0)
    {
      a = std::max(a, -num / den);
    }
    else if (den < 0.0)
    {
      b = std::min(b, -num / den);
    }
    else if (num < 0.0)
    {
      a = inf; // parallel and outside: the line misses the region
      b = -inf;
    }
  }
  int n = 0;
  auto push = [&](double begin, double end)
  {
    if (end > begin)
    {
      segments[2 * n] = begin;
      segments[2 * n + 1] = end;
      ++n;
    }
  };
  if (mode == 0)
  {
    push(std::max(s0, a), std::min(s1, b));
  }
  else if (!(a < b) || b <= s0 || a >= s1)
  {
    push(s0, s1); // the removed region does not touch this ray's interval
  }
  else
  {
    push(s0, std::min(s1, a));
    push(std::max(s0, b), s1);
  }
  return n;
}

//------------------------------------------------------------------------------
bool CutFaceNormal(const std::vector<glm::dvec4>& planes, const glm::dvec3& p0,
  const glm::dmat3& gradientToWorld, const glm::dvec3& toEye, glm::dvec3& normal)
{
  bool onPlane = false;
  double best = 1e-6;
  for (const glm::dvec4& plane : planes)
  {
    const double distance = std::abs(glm::dot(glm::dvec3(plane), p0) + plane.w);
    if (distance < best)
    {
      best = distance;
      normal = glm::normalize(gradientToWorld * glm::dvec3(plane));
      onPlane = true;
    }
  }
  if (onPlane && glm::dot(normal, toEye) < 0.0)
  {
    normal = -normal;
  }
  return onPlane;
}
}
