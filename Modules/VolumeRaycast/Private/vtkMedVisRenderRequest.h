/**
 * @class   vtkMedVisRenderRequest
 * @brief   Everything one frame of vtkMedVisRaycastMapper draws with, decided once (private).
 *
 * What it does: checks the input and the property (CheckInput, CheckLimits: the mapper reports
 * their messages once per cause), places the volume for the camera (ComputeGeometry: frames,
 * clip planes, screen rectangle), and then, once the GPU stages have said what they could
 * provide (bricks, visibility prefix, scene depth), resolves every feature flag of the frame
 * into one value: Resolve(). The shader variant (Variant()), the uniforms
 * (vtkMedVisRaycastUniforms) and the texture bindings all read that one const request, so the
 * three cannot disagree about a feature.
 *
 * What it does not: touch OpenGL (except CheckLimits' one glGet of the 3D texture size), own
 * resources, or report (it returns messages).
 *
 * Cost: per frame a walk over the input's properties, the lights and the clip planes; no
 * allocation beyond small vectors.
 */
#ifndef vtkMedVisRenderRequest_h
#define vtkMedVisRenderRequest_h

#include "Private/vtkMedVisBrickAtlas.h"
#include "Private/vtkMedVisClassification.h"
#include "Private/vtkMedVisClipPlanes.h"
#include "Private/vtkMedVisComponents.h"
#include "Private/vtkMedVisCropping.h"
#include "Private/vtkMedVisMask.h"
#include "Private/vtkMedVisOverlays.h"
#include "Private/vtkMedVisRayGeometry.h"
#include "Private/vtkMedVisShaderVariantCache.h"
#include "Private/vtkMedVisShading.h"
#include "Private/vtkMedVisVolumeTexture.h"

#include "vtkType.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkMedVisRaycastMapper;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

class vtkMedVisRenderRequest
{
public:
  /** The validated input of a frame (before any GL work). */
  struct Input
  {
    vtkImageData* Image = nullptr;
    vtkDataArray* Scalars = nullptr;
    int Extent[6] = { 0, -1, 0, -1, 0, -1 };
    int Dims[3] = { 0, 0, 0 };
    vtkIdType Voxels = 0;
    medvis::TextureEncoding Encoding; // how the scalars go to the GPU
    vtkVolumeProperty* Property = nullptr;
    int BlendMode = 0;
    std::vector<double> IsoValues; // finite iso values (isosurface blending)
    bool TwoD = false;             // composite with a 2D transfer function
    vtkImageData* Table2D = nullptr;
    bool Shade = false;            // shading applies (composite, isosurface)
    bool GradientOpacity = false;  // a non-constant gradient-opacity function applies
    bool WantSkipping = false;     // EmptySpaceSkipping, and not 2D or slice
    medvis::MaskSetUp Mask;        // the mask input (Mask.Enabled: one applies)
    int Components = 1;            // of the scalars (1-4)
    medvis::Components Comp;       // Components > 1: functions, windows, weights per component
    medvis::AtlasLayout Atlas;     // CheckLimits: Atlas.Bricked when the volume goes in bricks
    medvis::OverlaySetUp Overlays; // inputs 1..3 (vtkMedVisOverlays.h); none: Enabled() false
  };

  /** Where the volume is this frame. */
  struct Geometry
  {
    medvis::VolumeFrames Frames;
    glm::dmat4 TextureToNdc{ 1.0 };
    glm::dmat4 NdcToTexture{ 1.0 };
    medvis::ClipPlaneSet Clip;        // texture space, culled for the data box
    medvis::CropRegions Crop;         // texture space (vtkMedVisCropping.h)
    glm::dvec4 SlicePlane{ 0.0 };     // texture space, slice blending (vtkMedVisSlicePlane.h)
    int Viewport[4] = { 0, 0, 0, 0 }; // width, height, x, y (tiled)
    int Rect[4] = { 0, 0, 0, 0 };     // the volume's screen rectangle in the viewport
    double MinSpacing = 1.0;          // smallest voxel step in world units
    double EyeS = 0.0;                // ray parameter of the eye (the global lattice's origin)
  };

  /** What the GPU stages provide this frame. */
  struct Resources
  {
    bool Bricks = false;       // the brick pyramid is on the GPU
    bool Prefix = false;       // the visibility prefix matches the table
    bool SceneDepth = false;   // the scene's depth was copied
    bool WorkCounters = false; // the work counters are bound (WorkCounting)
    bool Proxy = false;        // the brick proxy may be drawn (ProxyGeometry)
    bool LabelBricks = false;  // the bricks' label sets match the mask (vtkMedVisLabelBricks)
    bool DepthOut = false;     // every mode writes its depth (RenderToImage's depth image)
    size_t BrickLevel = 0;     // the pyramid level to leap with
    double ProxyBoxMin[3] = { 1.0, 1.0, 1.0 }; // texture-space box of the proxy's faces (with
    double ProxyBoxMax[3] = { 0.0, 0.0, 0.0 }; // Proxy; overlays: beyond the data box)
    double Step = 1.0;                         // world sample distance (level of detail included)
  };

  /** Input and property checks, in the order the mapper has always made them. */
  static bool CheckInput(
    vtkMedVisRaycastMapper* mapper, vtkVolume* volume, Input& out, std::string& problem);
  /**
   * GL_MAX_3D_TEXTURE_SIZE and the mapper's texture budget (context current). A volume beyond
   * either or beyond 2^31 - 1 bytes (or any volume, when `testingBrickSize` > 0) goes into a
   * brick atlas: input.Atlas says how (vtkMedVisBrickAtlas.h); false when even the atlas cannot
   * hold it, or when the atlas exceeds 2^31 - 1 bytes (32-bit texel offsets).
   */
  static bool CheckLimits(
    Input& input, vtkIdType budget, int testingBrickSize, std::string& problem);
  /**
   * The frames, clip planes and screen rectangle; false when nothing of the volume is in view
   * (out.Clip is computed either way).
   */
  static bool ComputeGeometry(vtkMedVisRaycastMapper* mapper, vtkRenderer* renderer,
    vtkVolume* volume, const Input& input, Geometry& out);
  /** The frame's flags and values from all of the above. */
  static vtkMedVisRenderRequest Resolve(vtkMedVisRaycastMapper* mapper, vtkRenderer* renderer,
    Input input, const medvis::Classification& classification, Geometry geometry,
    const Resources& resources);

  static const char* BlendModeName(int mode);

  /** The shader variant these flags need. */
  vtkMedVisShaderVariant Variant() const;

  Input In;
  medvis::Classification Classification;
  Geometry Geo;
  Resources Res;

  // Feature flags (each read by the variant, the uniforms and the bindings alike).
  bool Skipping = false;      // leap with the brick pyramid
  bool UsePrefix = false;     // ... deciding visibility with the table's prefix
  bool UseDepth = false;      // rays stop at the opaque scene's depth
  bool Clipping = false;      // at least one useful clip plane
  bool CutAway = false;       // cut-away clipping mode (else keep)
  bool Lit = false;           // the lights apply: In.Shade, or an overlay shades
  int OverlayShade = 0;       // bit k: overlay k shades (In.Overlays.ShadeMask())
  bool CutFaces = false;      // cut faces shaded with the plane's normal
  bool Cropping = false;      // the cropping regions cut the rays (vtkMedVisCropping.h)
  bool Slice = false;         // slice blending: one point per ray on the slice plane
  bool NeedGradient = false;  // shading, gradient opacity, 2D table or isosurfaces
  bool Iso = false;           // isosurface blending
  bool DRR = false;           // DRR blending
  bool Average = false;       // average-intensity blending
  bool CheckNaN = false;      // float texture: NaN samples are skipped
  bool Jitter = false;        // jittered ray starts
  bool GlobalLattice = false; // samples at whole steps from the near plane
  bool GhostFaces = false;    // ... and the box has cut faces (ghosts beyond them)
  bool ExtremeDepth = false;  // MIP/MinIP write their extreme as depth (ExtremeInDepth)
  bool CountWork = false;     // the instrumented variant counts the frame's work
  bool Leap = false;          // ... and leaps over bricks inside the ray loop
  bool Proxy = false;         // rays span only the visible bricks (vtkMedVisBrickProxy)
  bool ProxyFallback = false; // ... but the near plane cuts the box: rays the proxy misses march
  bool Masked = false;        // a mask or label map classifies the samples (vtkMedVisMask.h)
  bool MaskBricks = false;    // ... and leaping reads the bricks' label sets
  bool DepthOut = false;      // the first visible sample's depth is written (RenderToImage)

  medvis::Lighting Lighting; // when Lit: input 0's material and the lights (SetUpLighting)
  int MaxSteps = 0;
  double Window[2] = { 0.0, 1.0 }; // the value window, data units
  double Width = 1.0;              // Window[1] - Window[0]
};

#endif
