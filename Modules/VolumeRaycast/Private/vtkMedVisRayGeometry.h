/**
 * @file   vtkMedVisRayGeometry.h
 * @brief  CPU-side ray and box geometry of the raycaster, in double precision with GLM.
 *
 * The one place where coordinate frames are converted. The frames, named everywhere as here:
 *  - world:   VTK world coordinates, after the vtkVolume's matrix (mm for medical data);
 *  - data:    the vtkImageData's physical frame, origin + Direction * Spacing * index;
 *  - index:   continuous voxel index ijk counted from the extent's minimum, the data box
 *             spanning [0, dim-1] (point samples sit on integer indices);
 *  - texture: OpenGL 3D texture coordinates, (index + 0.5) / dim, the data box spanning
 *             [0.5/dim, 1 - 0.5/dim].
 * Every matrix that reaches the GPU is composed here in double and only then rounded to
 * float, so that a volume 1e6 mm from the world origin (with a camera next to it) gives
 * the shader matrices as well conditioned as a volume at the origin.
 */
#ifndef vtkMedVisRayGeometry_h
#define vtkMedVisRayGeometry_h

#include <glm/glm.hpp>

class vtkImageData;
class vtkMatrix4x4;

namespace medvis
{
/** VTK matrices are row-major and act on column vectors; GLM is column-major. */
glm::dmat4 ToGlm(const vtkMatrix4x4* m);

/** The data box of an image in the frames above. */
struct VolumeFrames
{
  glm::ivec3 Dimensions{ 0 };
  glm::dmat4 TextureToWorld{ 1.0 }; // includes the vtkVolume's matrix
  glm::dmat4 IndexToWorld{ 1.0 };
  glm::dvec3 TextureBoxMin{ 0.0 }; // data box in texture space
  glm::dvec3 TextureBoxMax{ 1.0 };
  glm::dvec3 TextureDataMin{ 0.0 }; // every point of the texture, ghost layers included (where
  glm::dvec3 TextureDataMax{ 1.0 }; // gradients may reach); the data box without ghosts
  glm::dvec3 Spacing{ 1.0 };
};

/**
 * Frames of `image` placed in the world by `volumeMatrix` (nullptr = identity). The data box is
 * the image's own part when it carries ghost cells (vtkMedVisGhostExtent.h): the texture holds
 * every point, the box only the non-ghost extent.
 */
VolumeFrames ComputeVolumeFrames(vtkImageData* image, const vtkMatrix4x4* volumeMatrix);

/**
 * The map from the texture (index) frame of `from` into that of `to`, both placed in one world
 * (several inputs on their own grids, vtkMedVisOverlays.h): inverse(to) * from, in double.
 */
glm::dmat4 TextureToTexture(const VolumeFrames& from, const VolumeFrames& to);
glm::dmat4 IndexToIndex(const VolumeFrames& from, const VolumeFrames& to);

/**
 * The ray parameter s (0 on the near plane, 1 on the far plane, every pixel's ray alike) of the
 * eye: the camera's position for a perspective view (where every ray starts), the foot of the
 * camera's position on the rays for a parallel one. The same for every ray, and independent of
 * the clipping range, so the global sample lattice counts its steps from it: the same world
 * points whatever near plane a view (or ParaView's IceT pass) gives. `eye` is in the frame
 * `ndcToFrame` maps into, as a point (w = 1).
 */
double EyeRayParameter(const glm::dmat4& ndcToFrame, const glm::dvec4& eye);

/**
 * Whether the data box is smaller than the texture (a piece with ghost layers), and on which
 * faces: 1 per axis where ghosts lie beyond the lower (upper) face, a cut between two pieces.
 */
bool HasCutFaces(
  const VolumeFrames& frames, glm::dvec3* lower = nullptr, glm::dvec3* upper = nullptr);

/**
 * Ray/axis-aligned box intersection after Williams et al., "An Efficient and Robust
 * Ray-Box Intersection Algorithm" (2005): the reciprocal of a zero direction component is a
 * signed infinity (IEEE), and the slab order is chosen by the sign of that reciprocal, so
 * rays parallel to a face (components +0 or -0) give correct intervals and never NaN.
 * Returns false when the ray's line misses the box; tNear/tFar are the line parameters of
 * the entry and exit points (tNear may be negative when the origin is inside).
 */
bool IntersectRayBox(const glm::dvec3& origin, const glm::dvec3& direction,
  const glm::dvec3& boxMin, const glm::dvec3& boxMax, double& tNear, double& tFar);

/**
 * How far (per axis, in the ray's frame) double rounding may have moved the pixel ray
 * origin + s * direction, s in [0, 1] from the near to the far plane, off the exact ray:
 * 1e-12 of each coordinate's size on the ray, and at least 1e-12. A ray that moves less than
 * this along an axis, or along a plane's normal, is parallel to it: it lies in the plane, or off
 * it, as a whole, decided at its midpoint within this rounding (ClipSegments, CropSegments). Rays
 * lying exactly in a plane (a camera looking along a clip or crop plane, the eye in it) then
 * get the plane's side that the definitions give in exact arithmetic instead of a cut at an
 * arbitrary s. The shaders' twin, rayRounding (Shaders/medvis_raycast_common.glsl), is the same
 * rule at float precision (2e-6), and also closes the box's faces there.
 */
glm::dvec3 RayRounding(const glm::dvec3& origin, const glm::dvec3& direction);

/**
 * Pixel rectangle (x, y, width, height, relative to the viewport's lower-left corner) that
 * covers the projection of a box given in a frame mapped to NDC by `toNdc`. When a corner
 * lies on or behind the eye plane the whole viewport is returned (the camera may be inside).
 * Returns false when the box is entirely outside the view.
 */
bool ProjectBoxToViewport(const glm::dmat4& toNdc, const glm::dvec3& boxMin,
  const glm::dvec3& boxMax, int viewportWidth, int viewportHeight, int rect[4]);
}

#endif
