/**
 * @file   vtkMedVisOverlays.h
 * @brief  Several inputs in one picture: what they mean, their checks and frames (private,
 *         shared by vtkMedVisRaycastMapper and vtkMedVisReferenceRaycaster).
 *
 * One definition for the mapper (GLSL: Shaders/medvis_raycast_overlays.glsl) and the reference
 * raycaster (double: Private/vtkMedVisReferenceOverlays.h):
 *  - Inputs: the mapper's input (input 0, with the vtkVolume's property and matrix) and up to 3
 *    overlays (inputs 1..3: vtkMedVisRaycastMapper::SetOverlayInputData / Connection, each with
 *    its own vtkVolumeProperty, registration matrix and window). Each overlay is a vtkImageData
 *    with its own origin, spacing, direction matrix and extent, one point-scalar component of any
 *    type the mapper takes (the types may differ between inputs: each has its own texture and
 *    its own exact way back to data values).
 *  - Frames: overlay data -> first input's data frame by its registration matrix (affine,
 *    non-singular), then to world by the vtkVolume's matrix: moving the vtkVolume moves the
 *    fused scene as a whole. Samples are taken along each ray at the same positions for every
 *    input (one step, the first input's sample lattice), each input read in its own texture
 *    frame through one matrix per overlay (FromMainTexture, composed here in double).
 *  - Coverage: an input contributes at a sample only inside its own closed data box; the ray's
 *    interval is the union of the inputs' box intervals (then the near plane, the opaque scene
 *    and the clip planes, which are world planes and cut every input alike).
 *  - Composite: per sample each covering input i gives its colour c_i and opacity a_i per its own
 *    unit distance u_i (its property's functions over its own window); optical depths add:
 *    sigma = sum_i -ln(1 - a_i) / u_i per world unit, the sample's colour is the optical-depth
 *    weighted mean sum_i sigma_i c_i / sigma, and over a step of length d the sample's opacity is
 *    1 - exp(-sigma d) (an input of opacity 1 makes the sample opaque, the colour the mean of
 *    the opaque inputs'). Thus two inputs that are the same data on the same grid with the same
 *    functions and unit distance u draw exactly what one input draws with unit distance u / 2.
 *    VTK 9.1's vtkMultiVolume also samples every input at one position per step and combines
 *    them per sample, but adds opacity-weighted colours of the already step-corrected opacities
 *    (the picture depends on the step); ours stays the step's continuum limit, as the
 *    multi-component composite does (vtkMedVisComponents.h).
 *  - Shading and gradient opacity (composite; issue 19): each input's sample is classified and,
 *    where its own property shades (GetShade(0)), shaded with its own gradient and its own
 *    material (its property's Ambient, Diffuse, Specular, SpecularPower of component 0) under the
 *    same lights for all: the renderer's (or the reference's own), as the single-input path uses
 *    (vtkMedVisShading.h, medvis::Shade). Input i's gradient is vtkMedVisShading.h's central
 *    difference in its own texture, in its own index frame (+-1 of its voxels, one-sided at its
 *    own box faces), turned into a world gradient g_i by its own G_i = (L_i^-1)^T, L_i the linear
 *    part of its index -> world map (for an overlay: vtkVolume matrix * registration * direction *
 *    spacing), exactly as input 0's is; the view vector and the lights' positions are the world
 *    ray's, shared by all inputs. With CutFaceShading, every shaded input takes the clip plane's
 *    normal within CutFaceThickness voxels of input 0 after a segment's start on a plane, as input
 *    0 alone does. An input whose property does not shade stays unshaded. Gradient opacity
 *    likewise: where an input's property has a (non-constant) gradient-opacity function, its
 *    opacity a_i is multiplied by that function at |g_i| in its functions' units (|g_i| times its
 *    functions' range over its window width, as for one input), before shading and before the
 *    combination. The colours c_i then combine as above (optical-depth weights; shading changes
 *    colour, never opacity). Thus two shaded inputs that are the same data on the same grid with
 *    the same property draw what one shaded input draws with half the unit distance. VTK 9.1's
 *    vtkMultiVolume (the multi-volume computeLighting of vtkVolumeShaderComposer.h, read in the
 *    strings of Debian's libvtkRenderingVolumeOpenGL2-9.1.so and in Kitware/VTK's sources) also
 *    takes each input's gradient in its own texture (central differences divided by that input's
 *    spacing), lights it with a light direction per input and applies each input's
 *    gradient-opacity table (looked up as VTK does for one input: vtkMedVisShading.h's difference
 *    (4)), but: one set of material uniforms serves every input
 *    (in_ambient/diffuse/specular/shininess are indexed by component, and each input uses
 *    component 0), so the inputs cannot differ in material; one light only (the first light's
 *    colours: no sum over the renderer's lights, no positional lights); its normal is +g/|g|, so
 *    one-sided lighting lights the other faces (vtkMedVisShading.h's difference (2)); direction
 *    matrices play no part in its gradients (9.1 ignores them); and the shaded colours are then
 *    added step-corrected (see above). MIP and MinIP ignore shading and gradient opacity, as for a
 *    single input.
 *  - MIP / MinIP: each input's extreme (of its window-normalised value) over the ray's samples
 *    it covers and its own box entry and exit on each visible segment (so that a ray crossing an
 *    input's box at all samples it, as a single input's ray samples its entry and exit),
 *    classified by its own functions: (c_i, a_i). The pixel: opacity
 *    1 - prod_i (1 - a_i), colour the opacity-weighted mean sum_i a_i c_i / sum_i a_i
 *    (premultiplied), independent of the inputs' order; an input that covers none of the ray's
 *    samples takes no part. (VTK 9.1's multi-volume has composite only.)
 *  - Refused with several inputs (an error, nothing drawn): other blend modes, multi-component
 *    data, masks and label maps, cropping, 2D transfer functions, bricked volumes (atlas); a
 *    missing overlay property or function, an overlay that is not image data or has no point
 *    scalars of one component, an empty extent, a singular or non-affine registration matrix.
 *    Empty-space skipping: composite leaps over a brick of the first input only where every
 *    overlay's value range over it is invisible too (vtkMedVisOverlayBricks.h; gradient opacity
 *    only lowers opacity, so this stays exact); the brick proxy (composite, MIP, MinIP) keeps the
 *    first input's bricks where some input can show anything (vtkMedVisOverlayTextures::
 *    VisibleBricks), and is left out where an overlay may show anything beyond the first input's
 *    bricks (MIP/MinIP: also where an input may hold NaN).
 *  - The mapper's Below/Above window overrides apply to the first input; overlays take their
 *    functions' end values (0 opacity outside a function's range where its Clamping is off).
 */
#ifndef vtkMedVisOverlays_h
#define vtkMedVisOverlays_h

#include "Private/vtkMedVisClassification.h"
#include "Private/vtkMedVisRayGeometry.h"
#include "Private/vtkMedVisVolumeTexture.h"

#include "vtkType.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkMedVisRaycastMapper;
class vtkPiecewiseFunction;
class vtkVolume;
class vtkVolumeProperty;

namespace medvis
{
/** Inputs beside the first. */
constexpr int MaxOverlays = 3;

/** One overlay as a frame uses it. */
struct OverlayInput
{
  int Input = 1; // the mapper's input number, 1..MaxOverlays
  vtkImageData* Image = nullptr;
  vtkDataArray* Scalars = nullptr;
  int Dims[3] = { 0, 0, 0 };
  TextureEncoding Encoding;
  vtkVolumeProperty* Property = nullptr;
  Classification Classes;            // its functions over its own window, no overrides
  double UnitDistance = 1.0;         // its ScalarOpacityUnitDistance (world units)
  VolumeFrames Frames;               // placed by the vtkVolume's matrix times the registration
  glm::dmat4 FromMainTexture{ 1.0 }; // first input's texture frame -> this input's
  glm::dmat4 FromMainIndex{ 1.0 };   // first input's index frame -> this input's
  bool Shade = false;                // composite and its property shades (file doc)
  double Material[4] = { 0.1, 0.7, 0.2, 10.0 };     // ambient, diffuse, specular, specular power
  glm::dmat3 GradientToWorld{ 1.0 };                // its index gradient -> world gradient
  bool GradientOpacity = false;                     // composite and a non-constant function applies
  vtkPiecewiseFunction* GradientFunction = nullptr; // ... its property's, component 0
  double GradientScale = 1.0; // functions' range / window width: |g| in the function's units
};

/** What the first input is, for the checks (see the file doc for what is refused). */
struct OverlayMainInput
{
  vtkImageData* Image = nullptr;
  int Components = 1;
  int BlendMode = 0;
  bool Mask = false;
  bool TwoD = false;
  bool Shade = false;
  bool GradientOpacity = false;
  bool Cropping = false;
};

struct OverlaySetUp
{
  std::vector<OverlayInput> Inputs; // empty: one input (the mapper's single-input path)
  VolumeFrames MainFrames;          // the first input's
  glm::dvec3 BoxMin{ 0.0 };         // bounding box of every input's box, first input's
  glm::dvec3 BoxMax{ 1.0 };         // texture frame
  bool Enabled() const { return !this->Inputs.empty(); }
  /** Bit k set: overlay k (Inputs[k]) is shaded; 0 when none is. */
  int ShadeMask() const
  {
    int mask = 0;
    for (size_t k = 0; k < this->Inputs.size(); ++k)
    {
      mask |= this->Inputs[k].Shade ? 1 << k : 0;
    }
    return mask;
  }
  /** Bit k set: overlay k's gradient opacity applies; 0 when none does. */
  int GradientOpacityMask() const
  {
    int mask = 0;
    for (size_t k = 0; k < this->Inputs.size(); ++k)
    {
      mask |= this->Inputs[k].GradientOpacity ? 1 << k : 0;
    }
    return mask;
  }
};

/**
 * Validates the mapper's overlays against the first input `main` (placed by `volume`) and sets
 * `out` (no overlay: out.Inputs empty, true). False with `problem` for what is refused. Updates
 * the overlays' pipelines. No OpenGL.
 */
bool SetUpOverlays(vtkMedVisRaycastMapper* mapper, vtkVolume* volume, const OverlayMainInput& main,
  OverlaySetUp& out, std::string& problem);

/**
 * Whether a registration matrix is usable: finite, affine (last row 0 0 0 1) and of a
 * determinant whose magnitude is above 1e-12 of the product of its columns' lengths.
 */
bool RegistrationUsable(const glm::dmat4& m, std::string& why);
}

#endif
