/**
 * @class   vtkMedVisShaderVariantCache
 * @brief   The compiled shader variants: variant -> defines -> program, the 16 most recently
 *          used kept (private).
 *
 * What it does: turns a vtkMedVisShaderVariant (the features one frame compiles in) into the
 * variant's `#define MEDVIS_...` lines, finds the program built for them or builds it from
 * medvis::RaycastVertexShader() / medvis::RaycastFragmentShader(defines), binds it, and keeps
 * at most MaxVariants programs: the least recently used one beyond that is released entirely
 * (GL program, vertex array and sources; a program holds megabytes of driver memory, about
 * 2.3 MiB each with llvmpipe, measured by bench/soak).
 *
 * What it does not: decide the features (vtkMedVisRenderRequest does), set uniforms, or report
 * (a failed build returns nullptr; VTK has printed the shader log).
 *
 * Cost: one string build and one map lookup per frame; a compile and link (hundreds of ms on
 * llvmpipe) per new variant.
 */
#ifndef vtkMedVisShaderVariantCache_h
#define vtkMedVisShaderVariantCache_h

#include "Private/vtkMedVisGLResourceRegistry.h"
#include "Private/vtkMedVisRaycastProgram.h"

#include <map>
#include <memory>
#include <string>

class vtkOpenGLRenderWindow;

/** The features compiled into one variant of the raycasting shader. */
struct vtkMedVisShaderVariant
{
  const char* BlendName = "Composite";   // MEDVIS_BLEND_<name>
  bool SceneDepth = false;               // MEDVIS_SCENE_DEPTH
  bool WindowOverrides = false;          // MEDVIS_WINDOW_OVERRIDES
  bool CheckNaN = false;                 // MEDVIS_CHECK_NAN (float textures only)
  bool ClipKeep = false;                 // MEDVIS_CLIP_KEEP
  bool ClipCutAway = false;              // MEDVIS_CLIP_CUTAWAY
  bool Bricks = false;                   // MEDVIS_BRICKS (the brick uniforms)
  bool Leap = false;                     // MEDVIS_LEAP (leaps inside the ray loop)
  bool Jitter = false;                   // MEDVIS_JITTER
  bool GlobalLattice = false;            // MEDVIS_GLOBAL_LATTICE
  bool GhostFaces = false;               // MEDVIS_GHOST_FACES (a piece's cut faces, lattice on)
  int Lights = 0;                        // MEDVIS_SHADE and MEDVIS_LIGHTS when > 0
  bool GradientOpacity = false;          // MEDVIS_GRADIENT_OPACITY
  int IsoCount = 0;                      // MEDVIS_ISO_COUNT when > 0
  bool TransferFunction2D = false;       // MEDVIS_TF2D
  bool CutFaces = false;                 // MEDVIS_CUT_FACES
  bool Crop = false;                     // MEDVIS_CROP (vtkMedVisCropping.h)
  bool CountWork = false;                // MEDVIS_COUNT_WORK (vtkMedVisWorkCounters)
  bool Proxy = false;                    // MEDVIS_PROXY (vtkMedVisBrickProxy)
  int Mask = 0;                          // MEDVIS_MASK: 1 binary, 2 label map (_LABELS)
  bool MaskSmooth = false;               // MEDVIS_MASK_SMOOTH (sub-voxel label boundaries)
  bool MaskBricks = false;               // MEDVIS_MASK_BRICKS (label-aware leaping)
  bool LabelOutside = false;             // MEDVIS_LABEL_OUTSIDE (label rows' window overrides)
  bool LabelGradientOpacity = false;     // MEDVIS_LABEL_GO (label gradient opacity)
  bool LabelMix = false;                 // MEDVIS_LABEL_MIX (label map, MaskBlendFactor < 1)
  bool DepthOut = false;                 // MEDVIS_DEPTH_OUT (RenderToImage)
  bool ExtremeDepth = false;             // MEDVIS_EXTREME_DEPTH (MIP/MinIP, ExtremeInDepth)
  int Components = 1;                    // MEDVIS_COMPONENTS when > 1 (vtkMedVisComponents.h)
  bool Independent = true;               // MEDVIS_DEPENDENT when false
  bool ComponentGradientOpacity = false; // MEDVIS_COMPONENT_GO (per-component tables)
  bool Atlas = false;                    // MEDVIS_ATLAS (vtkMedVisBrickAtlas)
  int Overlays = 0;                      // MEDVIS_OVERLAYS when > 0 (vtkMedVisOverlays.h)
  int OverlayShade = 0;                  // MEDVIS_OVERLAY_SHADE (bit k: overlay k shades)
  int OverlayGradientOpacity = 0;        // MEDVIS_OVERLAY_GO (bit k: overlay k's applies)
  bool MainUnshaded = false;             // MEDVIS_MAIN_UNSHADED (lights for overlays only)

  /** The variant's `#define` lines (also its key in the cache). */
  std::string Defines() const;
};

class vtkMedVisShaderVariantCache : public vtkMedVisGLResource
{
public:
  static constexpr size_t MaxVariants = 16;

  /**
   * The bound program of `defines`, built if needed (`built` then true); nullptr when the build
   * failed.
   */
  vtkMedVisRaycastProgram* Use(
    vtkOpenGLRenderWindow* window, const std::string& defines, bool& built);

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override { return 0; }
  int GetNumberOfGraphicsResources() const override;

private:
  using ProgramMap = std::map<std::string, std::unique_ptr<vtkMedVisRaycastProgram>>;
  void Release(ProgramMap::iterator it, vtkWindow* window);

  ProgramMap Programs;
  std::map<std::string, vtkIdType> LastUse; // use count of each variant's last frame
  vtkIdType Uses = 0;
};

#endif
