#include "Private/vtkMedVisRayGeometry.h"

#include "Private/vtkMedVisGhostExtent.h"

#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace medvis
{
//------------------------------------------------------------------------------
glm::dmat4 ToGlm(const vtkMatrix4x4* m)
{
  glm::dmat4 out(1.0);
  if (m)
  {
    for (int row = 0; row < 4; ++row)
    {
      for (int col = 0; col < 4; ++col)
      {
        out[col][row] = m->GetElement(row, col);
      }
    }
  }
  return out;
}

//------------------------------------------------------------------------------
VolumeFrames ComputeVolumeFrames(vtkImageData* image, const vtkMatrix4x4* volumeMatrix)
{
  VolumeFrames frames;
  int extent[6];
  image->GetExtent(extent);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  const vtkMatrix3x3* direction = image->GetDirectionMatrix();

  frames.Dimensions =
    glm::ivec3(extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1);
  frames.Spacing = glm::dvec3(spacing[0], spacing[1], spacing[2]);

  // data = origin + Direction * diag(spacing) * (index + extentMin)
  glm::dmat4 indexToData(1.0);
  for (int row = 0; row < 3; ++row)
  {
    for (int col = 0; col < 3; ++col)
    {
      indexToData[col][row] = direction->GetElement(row, col) * spacing[col];
    }
  }
  const glm::dvec3 extentMin(extent[0], extent[2], extent[4]);
  const glm::dvec3 shifted = glm::dmat3(indexToData) * extentMin;
  indexToData[3] =
    glm::dvec4(origin[0] + shifted.x, origin[1] + shifted.y, origin[2] + shifted.z, 1.0);

  // index = texture * dim - 0.5
  const glm::dvec3 dims(frames.Dimensions);
  glm::dmat4 textureToIndex(1.0);
  textureToIndex[0][0] = dims.x;
  textureToIndex[1][1] = dims.y;
  textureToIndex[2][2] = dims.z;
  textureToIndex[3] = glm::dvec4(-0.5, -0.5, -0.5, 1.0);

  const glm::dmat4 dataToWorld = ToGlm(volumeMatrix);
  frames.IndexToWorld = dataToWorld * indexToData;
  frames.TextureToWorld = frames.IndexToWorld * textureToIndex;
  frames.TextureBoxMin = frames.TextureDataMin = 0.5 / dims;
  frames.TextureBoxMax = frames.TextureDataMax = 1.0 - 0.5 / dims;
  // A piece with ghost layers: the box spans its own cells only (the rays' limits); the ghosts
  // stay in the texture for gradients and interpolation. Index -> texture as above.
  int own[6];
  if (NonGhostExtent(image, own))
  {
    frames.TextureBoxMin = (glm::dvec3(own[0], own[2], own[4]) - extentMin + 0.5) / dims;
    frames.TextureBoxMax = (glm::dvec3(own[1], own[3], own[5]) - extentMin + 0.5) / dims;
  }
  return frames;
}

//------------------------------------------------------------------------------
double EyeRayParameter(const glm::dmat4& ndcToFrame, const glm::dvec4& eye)
{
  // The centre ray: every ray has the eye at the same s (the near and far planes are parallel).
  const glm::dvec4 nearH = ndcToFrame * glm::dvec4(0.0, 0.0, -1.0, 1.0);
  const glm::dvec4 farH = ndcToFrame * glm::dvec4(0.0, 0.0, 1.0, 1.0);
  const glm::dvec3 nearP = glm::dvec3(nearH) / nearH.w;
  const glm::dvec3 dir = glm::dvec3(farH) / farH.w - nearP;
  const double length2 = glm::dot(dir, dir);
  return length2 > 0.0 ? glm::dot(glm::dvec3(eye) / eye.w - nearP, dir) / length2 : 0.0;
}

//------------------------------------------------------------------------------
bool HasCutFaces(const VolumeFrames& frames, glm::dvec3* lower, glm::dvec3* upper)
{
  // Both boxes come from the same index -> texture expression: equal where no ghosts lie.
  const glm::dvec3 lo(glm::greaterThan(frames.TextureBoxMin, frames.TextureDataMin));
  const glm::dvec3 hi(glm::lessThan(frames.TextureBoxMax, frames.TextureDataMax));
  if (lower)
  {
    *lower = lo;
  }
  if (upper)
  {
    *upper = hi;
  }
  return lo != glm::dvec3(0.0) || hi != glm::dvec3(0.0);
}

//------------------------------------------------------------------------------
bool IntersectRayBox(const glm::dvec3& origin, const glm::dvec3& direction,
  const glm::dvec3& boxMin, const glm::dvec3& boxMax, double& tNear, double& tFar)
{
  const glm::dvec3 bounds[2] = { boxMin, boxMax };
  tNear = -std::numeric_limits<double>::infinity();
  tFar = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis)
  {
    // 1/(+0) = +inf, 1/(-0) = -inf: the sign picks the slab order even for parallel rays.
    const double inv = 1.0 / direction[axis];
    const int nearSide = std::signbit(inv) ? 1 : 0;
    double t0 = (bounds[nearSide][axis] - origin[axis]) * inv;
    double t1 = (bounds[1 - nearSide][axis] - origin[axis]) * inv;
    // A parallel ray starting exactly on a face gives 0 * inf = NaN: it lies in the slab's
    // closed boundary, so the slab does not restrict it.
    if (std::isnan(t0))
    {
      t0 = -std::numeric_limits<double>::infinity();
    }
    if (std::isnan(t1))
    {
      t1 = std::numeric_limits<double>::infinity();
    }
    tNear = std::max(tNear, t0);
    tFar = std::min(tFar, t1);
  }
  return tNear <= tFar;
}

//------------------------------------------------------------------------------
glm::dvec3 RayRounding(const glm::dvec3& origin, const glm::dvec3& direction)
{
  return 1e-12 * (1.0 + glm::max(glm::abs(origin), glm::abs(origin + direction)));
}

//------------------------------------------------------------------------------
bool ProjectBoxToViewport(const glm::dmat4& toNdc, const glm::dvec3& boxMin,
  const glm::dvec3& boxMax, int viewportWidth, int viewportHeight, int rect[4])
{
  double lo[3] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  bool behindEye = false;
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec4 p((corner & 1) ? boxMax.x : boxMin.x, (corner & 2) ? boxMax.y : boxMin.y,
      (corner & 4) ? boxMax.z : boxMin.z, 1.0);
    const glm::dvec4 clip = toNdc * p;
    if (clip.w <= 0.0)
    {
      behindEye = true;
      break;
    }
    for (int i = 0; i < 3; ++i)
    {
      lo[i] = std::min(lo[i], clip[i] / clip.w);
      hi[i] = std::max(hi[i], clip[i] / clip.w);
    }
  }
  if (behindEye)
  {
    rect[0] = 0;
    rect[1] = 0;
    rect[2] = viewportWidth;
    rect[3] = viewportHeight;
    return true;
  }
  if (hi[0] < -1.0 || lo[0] > 1.0 || hi[1] < -1.0 || lo[1] > 1.0 || hi[2] < -1.0 || lo[2] > 1.0)
  {
    return false;
  }
  // NDC -> pixels, widened by one pixel against rounding and clamped to the viewport.
  const double x0 = (std::max(lo[0], -1.0) + 1.0) * 0.5 * viewportWidth;
  const double x1 = (std::min(hi[0], 1.0) + 1.0) * 0.5 * viewportWidth;
  const double y0 = (std::max(lo[1], -1.0) + 1.0) * 0.5 * viewportHeight;
  const double y1 = (std::min(hi[1], 1.0) + 1.0) * 0.5 * viewportHeight;
  const int ix0 = std::max(0, static_cast<int>(std::floor(x0)) - 1);
  const int iy0 = std::max(0, static_cast<int>(std::floor(y0)) - 1);
  const int ix1 = std::min(viewportWidth, static_cast<int>(std::ceil(x1)) + 1);
  const int iy1 = std::min(viewportHeight, static_cast<int>(std::ceil(y1)) + 1);
  rect[0] = ix0;
  rect[1] = iy0;
  rect[2] = std::max(0, ix1 - ix0);
  rect[3] = std::max(0, iy1 - iy0);
  return rect[2] > 0 && rect[3] > 0;
}

//------------------------------------------------------------------------------
glm::dmat4 TextureToTexture(const VolumeFrames& from, const VolumeFrames& to)
{
  return glm::inverse(to.TextureToWorld) * from.TextureToWorld;
}

glm::dmat4 IndexToIndex(const VolumeFrames& from, const VolumeFrames& to)
{
  return glm::inverse(to.IndexToWorld) * from.IndexToWorld;
}
}
