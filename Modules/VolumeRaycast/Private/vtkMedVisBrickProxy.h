/**
 * @class   vtkMedVisBrickProxy
 * @brief   Where each pixel's ray meets the visible bricks: a pass over the proxy geometry of
 *          the union of visible bricks before the ray pass (private).
 *
 * What it does: decides on the CPU which bricks of the frame's pyramid level can show anything
 * under the table and the window (the shader's own test, brickVisible in
 * Shaders/medvis_raycast_bricks.glsl, widened by one more table entry on each side so that it
 * never says less than the shader would; multi-component data: visible where one of the
 * Visibility's parts is, the CPU side of medvis_raycast_components.glsl's blendSkipsBrick), and
 * keeps the faces on the boundary of their union:
 * a face between two visible bricks is left out, so each pixel sees only the crossings of that
 * boundary. Those faces are drawn (Shaders/medvis_proxy_*.glsl) into an RGBA32F target of the
 * viewport's size with MIN blending, which leaves per pixel the ray parameter of the first entry,
 * first exit, last exit and last entry. The ray pass then starts each ray one voxel before its
 * first visible brick and stops it one voxel after its last, and a pixel whose ray meets no
 * visible brick costs one texel fetch. Outside the union every sample is transparent (its brick
 * says so), so the picture is the very one of a full march.
 *
 * For MIP and MinIP a brick is "visible" when some value in it reaches past the table's flat end
 * beyond the window (below it for MIP, above for MinIP): every value outside such bricks
 * classifies as that flat end does, so the ray pass counts the samples outside the span as one
 * such value (RuleFor, Rule).
 *
 * What it does not: leap over empty bricks between visible ones (the ray loop does, with the
 * same level), serve the modes where every sample or the ray's shape counts (average, DRR,
 * isosurfaces) or the 2D transfer function, or handle rays that start inside the union without
 * crossing any face (camera inside the data box): the ray pass marches those in full
 * (in_proxyFallback).
 *
 * Where more than MaxVisibleFraction of the bricks are visible the pass saves less than it
 * costs (a clear of the viewport-sized target and a fetch per pixel), and the mapper does
 * without it (Pays()).
 *
 * Cost: when the level, the table or the window changes, one pass over the level's bricks (CPU)
 * and, when next drawn, a vertex upload of 6 vertices per boundary face; per frame one draw of
 * those faces (no depth test, MIN blending) into 16 bytes per viewport pixel.
 */
#ifndef vtkMedVisBrickProxy_h
#define vtkMedVisBrickProxy_h

#include "Private/vtkMedVisBrickGrid.h"
#include "Private/vtkMedVisGLResourceRegistry.h"

#include "vtkSmartPointer.h"
#include "vtkTextureObject.h" // for the getters
#include "vtkType.h"

#include <glm/mat4x4.hpp>

#include <array>
#include <string>
#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;

class vtkMedVisBrickProxy : public vtkMedVisGLResource
{
public:
  /** What decides which bricks are visible: the level, and how its codes become table entries. */
  /** What makes a brick visible. */
  enum Rule
  {
    Opacity = 0,      // some value has a non-zero opacity (composite, additive)
    ReachesAbove = 1, // some value lies at or above the window's bottom (MIP)
    ReachesBelow = 2  // some value lies at or below the window's top (MinIP)
  };

  struct Visibility
  {
    int Rule = Opacity;
    const medvis::BrickGrid* Level = nullptr;
    vtkIdType LevelBuild = -1; // changes whenever the pyramid is rebuilt
    int VolumeDims[3] = { 0, 0, 0 };
    double CodeScale = 1.0; // data value = code * CodeScale + CodeOffset
    double CodeOffset = 0.0;
    double Window[2] = { 0.0, 1.0 };
    const std::vector<float>* Prefix = nullptr; // the table's visibility prefix
    vtkIdType PrefixVersion = -1; // changes whenever the prefix does (the only thing compared)
    double BelowOpacity = 0.0;    // override opacity for t < 0 (0 when none)
    double AboveOpacity = 0.0;    // ... and for t > 1
    // MIP and MinIP: t up to which (MIP), or from which (MinIP), every value classifies as the
    // values beyond the window on that side do: the table's flat ends, or 0 and 1 where an
    // override makes the values beyond the window classify otherwise.
    double FlatBelow = 0.0;
    double FlatAbove = 1.0;
    // Prefix rows: the row starts at PrefixOffset and has PrefixSize entries (0: all of Prefix).
    size_t PrefixOffset = 0;
    int PrefixSize = 0;
    // Multi-component data (Level->Components > 1; composite and additive): a brick is visible
    // where one part is (component Component's codes over its own window, prefix row and
    // overrides: the fields above, per part); no part, nothing is visible.
    struct Part
    {
      int Component = 0;
      double Window[2] = { 0.0, 1.0 };
      size_t PrefixOffset = 0;
      double BelowOpacity = 0.0;
      double AboveOpacity = 0.0;
    };
    std::vector<Part> Parts;
    // Several inputs (composite, vtkMedVisOverlays.h): per brick of Level, 1 where an overlay
    // may show anything (vtkMedVisOverlayTextures::VisibleBricks); such a brick is visible
    // whatever input 0 shows there. Null: input 0 alone. With it every brick spans its full box
    // on the brick lattice (the overlays' ranges cover it), the last brick along an axis at least
    // to the data box's face: what the overlays show beyond that cover is not the proxy's (the
    // mapper does without it where they may show anything there).
    const std::vector<unsigned char>* AlsoVisible = nullptr;
  };

  /**
   * The rule for `blendMode` (a vtkVolumeMapper or vtkMedVisRaycastMapper blend mode) on a
   * texture that holds NaN or not; false for the modes the proxy does not serve (average, DRR,
   * isosurfaces: every sample or the ray's shape counts) and for MIP and MinIP of float data
   * (NaN samples must not count as values beyond the window).
   */
  static bool RuleFor(int blendMode, bool mayHoldNaN, int& rule);

  /** Above this fraction of visible bricks the proxy saves less than its pass costs. */
  static constexpr double MaxVisibleFraction = 0.9;

  /**
   * Rebuilds the boundary faces (on the CPU; Draw uploads them) when `visibility` differs from
   * the last call's; false (with `problem`) when the brick codes or the prefix are missing.
   */
  bool Update(const Visibility& visibility, std::string& problem);

  /**
   * Draws the faces into the target of `width` x `height` pixels (the viewport) for the camera
   * of `textureToNdc` / `ndcToTexture`; the caller's framebuffer, viewport and blending are
   * restored. False (with `problem`) on a GL failure.
   */
  bool Draw(vtkOpenGLRenderWindow* window, const glm::dmat4& textureToNdc,
    const glm::dmat4& ndcToTexture, int width, int height, std::string& problem);

  /** The per-pixel crossings of the last Draw (RGBA32F, nearest). */
  vtkTextureObject* GetTexture() const { return this->Texture; }

  /** Bytes of the per-pixel target (16 per pixel once drawn). */
  vtkIdType GetTargetBytes() const;

  /** Whether the last Update left few enough visible bricks to be worth a pass. */
  bool Pays() const;

  /**
   * The texture-space box the faces of the last Update span (empty, lo > hi, without faces):
   * a near plane that cuts it may start rays inside the union without crossing a face.
   */
  void GetFacesBox(double lo[3], double hi[3]) const;

  /** Boundary faces of the last Update, and visible bricks among the level's. */
  vtkIdType GetFaceCount() const { return this->FaceCount; }
  vtkIdType GetVisibleBrickCount() const { return this->VisibleBricks; }

  /**
   * Whether bricks of (code) range [lo, hi] may show anything: the CPU side of the shader's
   * brickVisible, one table entry wider on each side (also for each overlay, with its own
   * encoding, window and prefix: vtkMedVisOverlayTextures::VisibleBricks). Public for the tests.
   */
  static bool BrickMayBeVisible(const Visibility& v, double lo, double hi);

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override;
  int GetNumberOfGraphicsResources() const override;

private:
  bool SameAs(const Visibility& v) const;
  void BuildFaces(const Visibility& v, std::vector<float>& vertices);
  bool PrepareTarget(vtkOpenGLRenderWindow* window, int width, int height, std::string& problem);
  bool PrepareProgram(vtkOpenGLRenderWindow* window, std::string& problem);

  Visibility Last;
  std::vector<unsigned char> LastAlsoVisible; // *Last.AlsoVisible as it was (not the pointer)
  bool LastHadAlso = false;
  double FacesMin[3] = { 1.0, 1.0, 1.0 };
  double FacesMax[3] = { 0.0, 0.0, 0.0 };
  bool Built = false;
  vtkIdType FaceCount = 0;
  vtkIdType VisibleBricks = 0;
  vtkIdType Bricks = 0;
  vtkSmartPointer<vtkOpenGLBufferObject> Vertices;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> Array;
  vtkSmartPointer<vtkShaderProgram> Program;
  bool ArrayBound = false;
  std::vector<float> PendingVertices; // the faces as built, 4 floats per vertex
  bool Uploaded = false;              // ... and on the GPU
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  int Size[2] = { 0, 0 };
};

#endif
