/**
 * @file   vtkMedVisReferenceOverlays.h
 * @brief  vtkMedVisReferenceRaycaster's rays for several inputs (private).
 *
 * What it does: the continuum limit, in double, of the mapper's several-input modes as
 * Private/vtkMedVisOverlays.h defines them (the same medvis::SetUpOverlays gives both their
 * frames and refusals): each input's exact trilinear (or nearest) field in its own index frame,
 * its own table (65536 entries, linear between them) over its own window; rays from the camera
 * through each pixel in input 0's index frame, over the union of the inputs' box intervals, cut
 * by the clip planes (medvis::ClipSegments), integrated with the midpoint rule at 1/StepsPerVoxel
 * of the finest input's smallest world spacing. Composite: per midpoint the covering inputs'
 * optical depths sigma_i = -ln(1 - a_i) / u_i add, the colour is their sigma-weighted mean, the
 * step's opacity 1 - exp(-sigma d); MIP / MinIP: each input's extreme over its covered midpoints
 * and the segments' end points, classified, combined as the file doc of vtkMedVisOverlays.h says.
 *
 * Shading (composite): each input whose property shades is shaded at each midpoint with its own
 * gradient (medvis::IndexGradient of its own exact field in its own index frame, times its own
 * medvis::IndexGradientToWorld) and material under the scene's lights (medvis::SetUpLighting:
 * the renderer's, or `Lights`), medvis::Shade; with cut faces, within CutFaceThickness voxels of
 * input 0 after a segment's start on a clip plane, every shaded input takes the plane's normal
 * (medvis::CutFaceNormal), as vtkMedVisOverlays.h defines.
 *
 * Gradient opacity (composite): each input's own function at |g_i| times its functions' range
 * over its window width (a table over [0, the function's last node], clamped, as the mapper's),
 * before shading.
 *
 * What it does not: leap over empty space, refine adaptively, write a depth image (the caller
 * fills it with 1), or report (it returns a message).
 *
 * Cost: one double copy of every input; per pixel (ray length / step) samples, each one
 * interpolation and table lookup per covering input, and six more interpolations per visible
 * sample of an input that shades or has a gradient opacity; rows in parallel.
 */
#ifndef vtkMedVisReferenceOverlays_h
#define vtkMedVisReferenceOverlays_h

#include <string>

class vtkImageData;
class vtkLightCollection;
class vtkMedVisRaycastMapper;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;

namespace medvis
{
struct ReferenceOverlaysScene
{
  vtkRenderer* Renderer = nullptr;
  vtkVolume* Volume = nullptr;                // input 0's property and matrix
  vtkVolumeMapper* Mapper = nullptr;          // the volume's (clip planes)
  vtkMedVisRaycastMapper* Settings = nullptr; // overlays, windows, clipping mode
  vtkImageData* Image = nullptr;              // input 0
  int BlendMode = 0;
  int StepsPerVoxel = 16;
  vtkLightCollection* Lights = nullptr; // nullptr: the renderer's (medvis::SetUpLighting)
  bool CutFaces = false;                // cut faces shaded with the plane's normal ...
  double CutFaceThickness = 1.0;        // ... over this many voxels of input 0
  int Width = 0;
  int Height = 0;
};

/** Renders premultiplied RGBA floats (Width x Height x 4); false with `problem` otherwise. */
bool RenderOverlaysReference(
  const ReferenceOverlaysScene& scene, float* rgba, std::string& problem);
}

#endif
