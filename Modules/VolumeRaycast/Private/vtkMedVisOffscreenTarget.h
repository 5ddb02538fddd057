/**
 * @class   vtkMedVisOffscreenTarget
 * @brief   The ray pass's own framebuffer: colour and depth textures on the ray grid, and the
 *          pass that upscales them into the window (private).
 *
 * What it does: holds an FBO with an RGBA8 colour texture (premultiplied, linear filtering) and
 * a 32-bit float depth texture, sized per frame to the ray grid (GridSize: the viewport divided
 * by the image sample distance, as vtkGPUVolumeRayCastMapper sizes its reduced target) and
 * reallocated only when that size changes. Begin() binds it (viewport 0, 0, width, height) and
 * clears it to transparent black and depth 1; End() gives the previous framebuffers and viewport
 * back. Composite() draws the colour over the framebuffer being rendered, stretched over the
 * renderer's viewport (bilinear, premultiplied "over", scissored to the volume's rectangle),
 * and where asked writes the depth: the nearest of the four target texels the bilinear lookup
 * reads (so a surface's silhouette is never pushed behind what it covers). ReadBack() copies
 * colour and depth into vtkImageData (RenderToImage).
 *
 * What it does not: decide the grid (the mapper's level of detail does), draw the rays, or
 * report (failures return the message).
 *
 * Cost: 8 bytes per ray-grid pixel of GPU memory (registered with the mapper's registry: counted
 * in GetGPUMemoryBytes and released with the rest); per frame one clear, and either one
 * full-viewport textured quad (five texture fetches per window pixel of the volume's
 * rectangle) or one read-back of both textures (a pipeline stall, RenderToImage only).
 */
#ifndef vtkMedVisOffscreenTarget_h
#define vtkMedVisOffscreenTarget_h

#include "Private/vtkMedVisGLResourceRegistry.h"

#include "vtkSmartPointer.h"

#include <memory>
#include <string>

class vtkImageData;
class vtkOpenGLFramebufferObject;
class vtkMedVisRaycastProgram;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

class vtkMedVisOffscreenTarget : public vtkMedVisGLResource
{
public:
  vtkMedVisOffscreenTarget();
  ~vtkMedVisOffscreenTarget() override;

  /**
   * The ray grid for a viewport of `width` x `height` pixels at `distance` pixels between rays:
   * floor(width / distance) x floor(height / distance), at least 1 x 1.
   */
  static void GridSize(int width, int height, double distance, int size[2]);

  /** Sizes, binds and clears the target (context current); false with `problem` on failure. */
  bool Begin(vtkOpenGLRenderWindow* window, int width, int height, std::string& problem);
  /** Binds back the framebuffers and the viewport Begin found. */
  void End(vtkOpenGLRenderWindow* window);

  /**
   * Draws the target over the framebuffer bound now, stretched over its viewport `viewport`
   * (x, y, width, height in window pixels), scissored to `scissor` (x, y, width, height),
   * writing the depth where `writeDepth` (isosurfaces).
   */
  bool Composite(vtkOpenGLRenderWindow* window, const int viewport[4], const int scissor[4],
    bool writeDepth, std::string& problem);

  /**
   * Reads the last frame back: `color` 4 x unsigned char (premultiplied RGBA), `depth` one
   * component of `depthType` (VTK_FLOAT: window depth in [0, 1]; VTK_UNSIGNED_SHORT and
   * VTK_UNSIGNED_CHAR: scaled to the type's maximum), both of the grid's size.
   */
  bool ReadBack(vtkImageData* color, vtkImageData* depth, int depthType, std::string& problem);

  int GetWidth() const { return this->Size[0]; }
  int GetHeight() const { return this->Size[1]; }

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override;
  int GetNumberOfGraphicsResources() const override;

private:
  vtkMedVisOffscreenTarget(const vtkMedVisOffscreenTarget&) = delete;
  vtkMedVisOffscreenTarget& operator=(const vtkMedVisOffscreenTarget&) = delete;

  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  std::unique_ptr<vtkMedVisRaycastProgram> Upscale; // the Composite() pass
  int Size[2] = { 0, 0 };
  int SavedViewport[4] = { 0, 0, 0, 0 };
  bool Bound = false;
};

#endif
