/**
 * @class   vtkMedVisOverlayTextures
 * @brief   The overlays' GPU side: one volume texture and one colour/opacity table per overlay,
 *          their bindings and uniforms (private).
 *
 * What it does: for the frame's overlays (medvis::OverlaySetUp, Private/vtkMedVisOverlays.h)
 * uploads each overlay's scalars into its own 3D texture (native precision, its own encoding;
 * again only when they change) and its functions into its own 4096-entry RGBA table (again only
 * when they change, never for a window), one slot per input number so that an overlay keeps its
 * textures while another comes or goes; binds them to the overlay samplers of
 * Shaders/medvis_raycast_overlays.glsl and sets their uniforms: the map from input 0's texture
 * frame into the overlay's, its box, its value window, its unit distance ratio, its outside values.
 *
 * What it does not: validate the overlays (medvis::SetUpOverlays does), decide the variant, or
 * report (it returns messages).
 *
 * For empty-space skipping with overlays (composite) it also holds each overlay's visibility
 * prefix (built with its table: prefix[i] = entries 0..i of nonzero opacity) and the overlays'
 * value ranges over input 0's bricks at the frame's level (Private/vtkMedVisOverlayBricks.h: one
 * RG32F texel per brick and overlay, overlays side by side along x, and a range per overlay for
 * the samples beyond input 0's bricks), built and uploaded when an overlay's data or
 * registration, or input 0's brick level, changes; never for a window.
 *
 * Where an overlay shades or has a gradient opacity it also sets its gradient uniforms (voxel
 * size, index gradient -> world, material) and holds its gradient-opacity table (1024 factors
 * over |g|, built when the function changes, never for a window).
 *
 * Cost: per overlay its voxel bytes in the texture's precision plus a 64 KiB table (and a 4 KiB
 * gradient-opacity table where one applies); per frame a dozen uniforms per overlay; per sample
 * of a covering overlay one 3D and one 1D fetch (six more 3D fetches where it shades or has a
 * gradient opacity and is visible).
 */
#ifndef vtkMedVisOverlayTextures_h
#define vtkMedVisOverlayTextures_h

#include "Private/vtkMedVisBrickGrid.h"
#include "Private/vtkMedVisGLResourceRegistry.h"
#include "Private/vtkMedVisLookupTexture.h"
#include "Private/vtkMedVisOverlays.h"
#include "Private/vtkMedVisVolumeTexture.h"

#include <memory>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;

class vtkMedVisOverlayTextures : public vtkMedVisGLResource
{
public:
  vtkMedVisOverlayTextures();

  /**
   * Uploads what changed for the frame's overlays (context current) and frees the slots of
   * absent ones; counts uploads into the mapper's counters; `prefixes`: the frame may leap, so
   * each overlay's visibility prefix is kept too (released otherwise). False with `problem`
   * (e.g. an overlay beyond GL_MAX_3D_TEXTURE_SIZE).
   */
  bool Update(vtkOpenGLRenderWindow* window, const medvis::OverlaySetUp& overlays, bool prefixes,
    vtkIdType& volumeUploads, vtkIdType& tableUploads, std::string& problem);

  /**
   * The overlays' ranges over the bricks of input 0's grid `mainLevel` (level `level` of its
   * pyramid), uploaded when they change. False when they cannot be built (an array without the
   * standard memory layout: the frame then does not leap) or uploaded (`problem` set).
   */
  bool UpdateBricks(vtkOpenGLRenderWindow* window, const medvis::OverlaySetUp& overlays,
    const medvis::BrickGrid& mainLevel, size_t level, std::string& problem);

  /**
   * Which of input 0's bricks an overlay may show anything in, for the brick proxy under `rule`
   * (vtkMedVisBrickProxy::Rule): `visible[b]` = 1 where some overlay may in brick b of the last
   * UpdateBricks' grid under its table, window and outside values now; `beyondCover` = some
   * overlay may beyond that cover. Composite (Opacity): the CPU side of the shader's overlay brick
   * test (overlayBrickVisible; beyond the cover overlayRangeVisible over in_overlayOutside), one
   * table entry wider on each side and with margins for its float rounding, so it never says less.
   * MIP (ReachesAbove) / MinIP (ReachesBelow): where a value reaches past the overlay's flat end
   * (its table's, as vtkMedVisBrickProxy's rule for input 0; the window's end where an outside
   * value is set). False when the ranges or a prefix are not held (UpdateBricks or Update with
   * prefixes did not run for these overlays), or for MIP and MinIP when an overlay holds NaN.
   */
  bool VisibleBricks(const medvis::OverlaySetUp& overlays, int rule,
    std::vector<unsigned char>& visible, bool& beyondCover) const;

  /**
   * Binds overlay k's textures to in_overlayVolume<k> / in_overlayTable<k> (k in order), and
   * where the frame leaps its prefix to in_overlayPrefix<k>, the ranges to in_overlayBricks and
   * sets the ranges beyond input 0's bricks (in_overlayOutside, with them).
   */
  void Bind(vtkMedVisGLResourceRegistry& registry, vtkShaderProgram* program,
    const medvis::OverlaySetUp& overlays, bool leap);

  /** Sets the overlay uniforms; `mainUnitDistance` is input 0's ScalarOpacityUnitDistance. */
  void SetUniforms(
    vtkShaderProgram* program, const medvis::OverlaySetUp& overlays, double mainUnitDistance);

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override;
  int GetNumberOfGraphicsResources() const override;

private:
  struct Slot
  {
    Slot(); // the table: RGBA32F, linear, 1D
    vtkMedVisVolumeTexture Volume;
    vtkMedVisLookupTexture Table;
    vtkMedVisLookupTexture Prefix;          // R32F, nearest: the table's visibility prefix
    vtkMedVisLookupTexture GradientOpacity; // R32F, linear: over |g| in [0, its Domain[1]]
    std::vector<float> PrefixValues;        // Prefix's texels, kept for VisibleBricks
    int FlatBelow = 0;                      // the table's flat ends (medvis::TableFlatEnds),
    int FlatAbove = 0;                      // with the prefix
  };
  std::unique_ptr<Slot> Slots[medvis::MaxOverlays];
  vtkSmartPointer<vtkTextureObject> Bricks; // RG32F 3D, the overlays' ranges per brick
  medvis::BrickGrid Ranges;                 // ... as built (CPU), for VisibleBricks
  std::vector<double> BricksKey;            // what Bricks was built from
  std::vector<float> Outside; // per overlay, its (min, max) beyond input 0's bricks (with Bricks)
  std::vector<unsigned char> HoldsNaN; // per overlay, some voxel is NaN (with Bricks)
};

#endif
