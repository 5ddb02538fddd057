/**
 * @file   vtkMedVisClipPlanes.h
 * @brief  Clip planes of a vtkVolumeMapper, moved into a volume frame and cut into per-ray
 *         visible segments, in double. Shared by vtkMedVisRaycastMapper (which uploads the
 *         transformed planes and repeats ClipSegments in GLSL) and vtkMedVisReferenceRaycaster.
 *
 * A plane is (n, d) with the half-space n.x + d >= 0 being "its side" (VTK's vtkPlane: normal
 * side of the origin). World planes follow the vtkVolume's matrix because they are transformed
 * with the full frame-to-world matrix M: x = M u turns n.x + d >= 0 into (M^T (n, d)).u >= 0.
 *
 * Modes (vtkMedVisRaycastMapper::ClippingModes):
 *  - keep:    visible where every plane's side holds (VTK's meaning);
 *  - cut-away: the convex region where every plane's side holds is removed; a ray crossing it
 *             keeps up to two segments, before and after it.
 * Both are exact per ray: one interval [a, b] of the convex region is computed from the planes
 * and subtracted from or intersected with the ray's box interval, never tested per sample.
 *
 * For the mapper, the set of one frame is prepared on the CPU (PrepareClipPlanes: transform,
 * drop degenerate planes, leave out the planes that cannot change a ray) and packed into the
 * texels of its plane texture (PackClipPlanes). None of this needs OpenGL
 * (Testing/Cxx/TestMedVisClipPlaneSet.cxx). Cost: 8 dot products per plane per frame.
 */
#ifndef vtkMedVisClipPlanes_h
#define vtkMedVisClipPlanes_h

#include <glm/glm.hpp>

#include <string>
#include <vector>

class vtkPlaneCollection;

namespace medvis
{
struct ClipPlaneSet
{
  std::vector<glm::dvec4> Planes; // (n, d) in the target frame, |n| = 1
  int Ignored = 0;                // degenerate planes left out
  std::string Problem;            // why they were left out (empty when none was)
};

/**
 * Transforms the usable planes of `planes` (nullptr: none) into the frame mapped to world by
 * `frameToWorld`. A plane with a zero normal or a non-finite normal/origin is ignored and
 * described in Problem (the caller decides how loudly to say it).
 */
void TransformClipPlanes(
  vtkPlaneCollection* planes, const glm::dmat4& frameToWorld, ClipPlaneSet& out);

/**
 * Leaves out of `set` the planes that change nothing for the box [boxMin, boxMax] (same frame)
 * in `mode` (0 keep, 1 cut-away): planes whose side holds the whole box, as long as another
 * plane remains (the box bounds every ray). If all of them hold the box, keep removes nothing,
 * but cut-away removes everything: one plane is kept for the shader to say so per ray. A plane
 * whose side misses the box entirely makes the planes' region miss it: cut-away then removes
 * nothing at all and every plane is left out (keep removes everything, which the per-ray
 * intervals already give). Ignored and Problem are kept.
 */
void CullClipPlanes(
  ClipPlaneSet& set, const glm::dvec3& boxMin, const glm::dvec3& boxMax, int mode);

/**
 * The clip planes of one frame: TransformClipPlanes into the frame, then CullClipPlanes for the
 * box.
 */
void PrepareClipPlanes(vtkPlaneCollection* planes, const glm::dmat4& frameToWorld,
  const glm::dvec3& boxMin, const glm::dvec3& boxMax, int mode, ClipPlaneSet& out);

/**
 * The RGBA float texels of a plane texture holding `planes` in rows of `rowLength` texels:
 * width min(count, rowLength), height ceil(count / rowLength); padding texels hold (0, 0, 0, 1),
 * a plane every point satisfies.
 */
void PackClipPlanes(const std::vector<glm::dvec4>& planes, int rowLength, int& width, int& height,
  std::vector<float>& texels);

/**
 * Visible segments of the ray origin + s*dir within [s0, s1] for the given planes and mode
 * (0 keep, 1 cut-away). Writes up to two [begin, end] pairs into `segments` (begin < end) and
 * returns how many. No planes: [s0, s1] itself. A ray parallel to a plane within its rounding
 * (RayRounding, vtkMedVisRayGeometry.h; s in [0, 1] from the near to the far plane) is on the
 * plane's side as a whole where its midpoint is: a ray lying in the plane is on its side.
 */
int ClipSegments(const std::vector<glm::dvec4>& planes, int mode, const glm::dvec3& origin,
  const glm::dvec3& dir, double s0, double s1, double segments[4]);

/**
 * Cut faces (the reference raycasters'): whether p0 (a segment's start, in the planes' frame)
 * lies on one of `planes` (within 1e-6); if so `normal` is the nearest plane's, to world by
 * `gradientToWorld`, normalised and facing `toEye` (the shader's cutFaceAt is the same).
 */
bool CutFaceNormal(const std::vector<glm::dvec4>& planes, const glm::dvec3& p0,
  const glm::dmat3& gradientToWorld, const glm::dvec3& toEye, glm::dvec3& normal);
}

#endif
