/**
 * @file   vtkMedVisSlicePlane.h
 * @brief  The plane of the slice blend mode (vtkVolumeMapper::SLICE_BLEND with
 *         vtkVolumeProperty::SetSliceFunction), moved into a volume frame, and its crossing
 *         with a ray, in double. Shared by vtkMedVisRaycastMapper (which uploads the plane and
 *         repeats SliceCrossing in Shaders/medvis_raycast_slice.glsl) and
 *         vtkMedVisReferenceRaycaster.
 *
 * VTK 9.1's meaning (vtkOpenGLGPUVolumeRayCastMapper): the slice function must be a vtkPlane,
 * given in world coordinates (its origin and normal; the implicit function's own Transform is
 * not applied, as VTK's GPU mapper does not apply it); it is moved into the volume's frame with
 * the full frame-to-world matrix, so the plane stays put in the world when the vtkVolume moves.
 * Each ray shows the one point where it crosses the plane, if that point is visible (the
 * definition of the pixel: medvis_raycast_slice.glsl's header).
 *
 * Cost: one 4x4 product per frame, one dot product per ray. No OpenGL.
 */
#ifndef vtkMedVisSlicePlane_h
#define vtkMedVisSlicePlane_h

#include <glm/glm.hpp>

#include <string>

class vtkImplicitFunction;

namespace medvis
{
/**
 * The slice plane (n, d), n.p + d = 0 with |n| = 1, in the frame mapped to world by
 * `frameToWorld`. False, with `problem` set, when `function` is missing, is not a vtkPlane, or
 * has a zero or non-finite normal or origin.
 */
bool SlicePlaneIn(vtkImplicitFunction* function, const glm::dmat4& frameToWorld, glm::dvec4& plane,
  std::string& problem);

/** The ray parameter s where origin + s*dir crosses `plane`; false when the ray is parallel. */
bool SliceCrossing(
  const glm::dvec4& plane, const glm::dvec3& origin, const glm::dvec3& dir, double& s);
}

#endif
