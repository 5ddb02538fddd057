/**
 * @file   vtkMedVisReferenceComponents.h
 * @brief  vtkMedVisReferenceRaycaster's rays for multi-component data (private).
 *
 * What it does: the continuum limit, in double, of the mapper's multi-component modes as
 * vtkMedVisComponents.h defines them: every component's exact trilinear (or nearest) field,
 * its own table (65536 entries per row, linear between them) and window; rays from the camera
 * through each pixel, cut to the data box, to the clip planes (medvis::ClipSegments) and by the
 * cropping regions (medvis::CropAllSegments), and
 * integrated with the midpoint rule at 1/StepsPerVoxel voxel (projections also take the entry
 * and exit points). Composite: front to back, opacity 1 - exp(-sigma * d / u0) per segment of
 * world length d, the pixel's colour clamped to 1 at the end (the samples' are not); MIP / MinIP:
 * per-component extremes, combined once; average: per-component length-weighted mean of a_i t_i
 * inside AverageIPScalarRange; additive: per-component integral of a_i / u_i t_i.
 *
 * Surfaces (composite): each component's gradient (medvis::IndexGradient of its own field),
 * gradient opacity (its function read through a 65536-entry table over [0, last node], as the
 * mapper's 1024-entry one) and shading (medvis::Shade with the component's material).
 *
 * What it does not: leap over empty space, refine segments adaptively (the single-component
 * reference does), or report (it returns a message).
 *
 * Cost: one double copy of all components; per pixel one ray of (length in voxels) x
 * StepsPerVoxel samples, each N interpolations and table lookups; rows in parallel.
 */
#ifndef vtkMedVisReferenceComponents_h
#define vtkMedVisReferenceComponents_h

#include "vtkSmartPointer.h"

#include <string>

class vtkDataArray;
class vtkImageData;
class vtkLightCollection;
class vtkMedVisRaycastMapper;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;

namespace medvis
{
struct ReferenceComponentsScene
{
  vtkRenderer* Renderer = nullptr;
  vtkVolume* Volume = nullptr;
  vtkVolumeMapper* Mapper = nullptr;          // the volume's (clip planes and mode)
  vtkMedVisRaycastMapper* Settings = nullptr; // windows, AverageIPScalarRange (may be nullptr)
  vtkImageData* Image = nullptr;
  vtkDataArray* Scalars = nullptr;      // 2-4 components
  vtkLightCollection* Lights = nullptr; // nullptr: the renderer's (vtkMedVisShading.h)
  int BlendMode = 0;
  int StepsPerVoxel = 16;
  int Width = 0;
  int Height = 0;
};

/** Renders premultiplied RGBA floats (Width x Height x 4); false with `problem` otherwise. */
bool RenderComponentsReference(
  const ReferenceComponentsScene& scene, float* rgba, std::string& problem);

/**
 * Isosurface blending of independent components (vtkMedVisComponents.h): by definition the
 * one-component isosurface of the surface's component, so it is rendered as that: a nested
 * vtkMedVisReferenceRaycaster on a one-component copy of that component, with a property whose
 * index 0 holds its functions, material, gradient opacity and unit distance, and a mapper with
 * the scene's clip planes, cropping, its window and the window overrides. Sets `rgba` and
 * `depth` (the first visible crossing's, as for one component); false with `problem` otherwise.
 * Cost: one copy of one component, and the single-component reference's iso rays.
 */
bool RenderComponentsIsoSurface(const ReferenceComponentsScene& scene,
  vtkSmartPointer<vtkImageData>& rgba, vtkSmartPointer<vtkImageData>& depth, std::string& problem);
}

#endif
