#include "Private/vtkMedVisCropping.h"

#include "Private/vtkMedVisRayGeometry.h"

#include "vtkImageData.h"
#include "vtkVolumeMapper.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace medvis
{
//------------------------------------------------------------------------------
int CropRegionAt(const CropRegions& crop, const glm::dvec3& p)
{
  int region = 0;
  int weight = 1;
  for (int a = 0; a < 3; ++a)
  {
    // VTK's test: below the first plane, between, at or beyond the second.
    const int cell = p[a] < crop.Lo[a] ? 0 : (p[a] < crop.Hi[a] ? 1 : 2);
    region += weight * cell;
    weight *= 3;
  }
  return region;
}

//------------------------------------------------------------------------------
CropRegions CropRegionsInIndex(vtkVolumeMapper* mapper, vtkImageData* image)
{
  CropRegions crop;
  if (!mapper || !image || !mapper->GetCropping())
  {
    return crop;
  }
  crop.Enabled = true;
  double planes[6];
  mapper->GetCroppingRegionPlanes(planes);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  int extent[6];
  image->GetExtent(extent);
  const int flags = mapper->GetCroppingRegionFlags();
  bool reversed[3] = { false, false, false };
  for (int a = 0; a < 3; ++a)
  {
    // Data coordinate x = origin + spacing * (extent min + index).
    const double p0 = planes[2 * a];
    const double p1 = std::max(planes[2 * a], planes[2 * a + 1]);
    const double sp = spacing[a] != 0.0 ? spacing[a] : 1.0;
    const double i0 = (p0 - origin[a]) / sp - extent[2 * a];
    const double i1 = (p1 - origin[a]) / sp - extent[2 * a];
    reversed[a] = sp < 0.0;
    crop.Lo[a] = std::min(i0, i1);
    crop.Hi[a] = std::max(i0, i1);
  }
  // Reorder the flags so that cell 0 is the lowest index along a reversed axis.
  crop.Flags = 0;
  for (int z = 0; z < 3; ++z)
  {
    for (int y = 0; y < 3; ++y)
    {
      for (int x = 0; x < 3; ++x)
      {
        const int vx = reversed[0] ? 2 - x : x;
        const int vy = reversed[1] ? 2 - y : y;
        const int vz = reversed[2] ? 2 - z : z;
        if (flags & (1 << (vx + 3 * vy + 9 * vz)))
        {
          crop.Flags |= 1 << (x + 3 * y + 9 * z);
        }
      }
    }
  }
  return crop;
}

//------------------------------------------------------------------------------
CropRegions CropRegionsInTexture(const CropRegions& index, const glm::ivec3& dims)
{
  CropRegions crop = index;
  for (int a = 0; a < 3; ++a)
  {
    const double n = dims[a] > 0 ? dims[a] : 1;
    crop.Lo[a] = (index.Lo[a] + 0.5) / n;
    crop.Hi[a] = (index.Hi[a] + 0.5) / n;
  }
  return crop;
}

//------------------------------------------------------------------------------
int CropSegments(const CropRegions& crop, const glm::dvec3& origin, const glm::dvec3& dir,
  double s0, double s1, double segments[2 * CropMaxSegments])
{
  if (!(s1 > s0))
  {
    return 0;
  }
  if (!crop.Enabled)
  {
    segments[0] = s0;
    segments[1] = s1;
    return 1;
  }
  // The ray's crossings with the six planes, inside [s0, s1] (a ray parallel to a plane never
  // crosses it: its piece is classified as a whole).
  // Along an axis where the ray moves less than its rounding (RayRounding) it is parallel to the
  // planes: no crossing, and a ray lying in a plane takes the cell above it (the >= test).
  const glm::dvec3 rounding = RayRounding(origin, dir);
  glm::dvec3 snap(0.0);
  double cuts[8];
  cuts[0] = s0;
  int n = 1;
  for (int a = 0; a < 3; ++a)
  {
    const bool parallel = std::abs(dir[a]) <= rounding[a];
    snap[a] = parallel ? rounding[a] : 0.0;
    for (double plane : { crop.Lo[a], crop.Hi[a] })
    {
      double s = s0;
      if (!parallel)
      {
        s = (plane - origin[a]) / dir[a];
      }
      cuts[n++] = std::min(s1, std::max(s0, s));
    }
  }
  std::sort(cuts + 1, cuts + 7);
  cuts[7] = s1;
  int count = 0;
  bool previousVisible = false;
  for (int k = 0; k < 7; ++k)
  {
    const double a = cuts[k], b = cuts[k + 1];
    if (!(b > a))
    {
      continue; // an empty piece neither adds nor separates
    }
    const bool visible =
      (crop.Flags >> CropRegionAt(crop, origin + (0.5 * (a + b)) * dir + snap)) & 1;
    if (visible && previousVisible)
    {
      segments[2 * count - 1] = b; // adjacent visible cells: one segment
    }
    else if (visible)
    {
      segments[2 * count] = a;
      segments[2 * count + 1] = b;
      ++count;
    }
    previousVisible = visible;
  }
  return count;
}

//------------------------------------------------------------------------------
int CropAllSegments(const CropRegions& crop, const glm::dvec3& origin, const glm::dvec3& dir,
  double* segments, int count)
{
  if (!crop.Enabled)
  {
    return count;
  }
  double input[2 * 2 * CropMaxSegments];
  const int inputs = std::min(count, 2 * CropMaxSegments);
  std::copy(segments, segments + 2 * inputs, input);
  int out = 0;
  for (int k = 0; k < inputs; ++k)
  {
    out += CropSegments(crop, origin, dir, input[2 * k], input[2 * k + 1], segments + 2 * out);
  }
  return out;
}
}
