/**
 * @class   vtkMedVisSceneDepth
 * @brief   A copy of the opaque scene's depth buffer for the rays to stop at (private).
 *
 * What it does: says whether the renderer holds visible opaque geometry (only then is a copy
 * needed), and resolves the depth of the framebuffer being rendered (multisampled or not) into
 * a depth texture of the very same format by a blit, reallocating only when the viewport size
 * or the format changes. Formats: 16, 24, 32-bit fixed and 32-bit float depth, and packed 24-bit
 * depth + 8-bit stencil (ParaView's framebuffer; VTK's with SetStencilCapable(1)).
 *
 * What it does not: bind itself for the draw (the registry does) or report (a failure returns
 * the message; the volume is then drawn without occlusion).
 *
 * Cost: per frame with opaque geometry a few framebuffer queries and one depth blit of the
 * viewport; 4 bytes per pixel of GPU memory (also for depth + stencil).
 */
#ifndef vtkMedVisSceneDepth_h
#define vtkMedVisSceneDepth_h

#include "Private/vtkMedVisGLResourceRegistry.h"

#include "vtkSmartPointer.h"
#include "vtkTextureObject.h" // for the getters

#include <string>

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkRenderer;

class vtkMedVisSceneDepth : public vtkMedVisGLResource
{
public:
  /** True when a visible prop other than volumes and 2D actors has opaque geometry. */
  static bool SceneHasOpaqueGeometry(vtkRenderer* renderer);

  /**
   * Copies the depth of the viewport (x, y, width, height) of the framebuffer being rendered;
   * false when that is impossible, with `problem` saying why.
   */
  bool Copy(
    vtkOpenGLRenderWindow* window, int x, int y, int width, int height, std::string& problem)
  {
    return this->Copy(window, x, y, width, height, width, height, problem);
  }
  /**
   * The same into a texture of `targetWidth` x `targetHeight` (the ray grid of an offscreen
   * target): each texel takes the depth of the viewport pixel nearest its centre.
   */
  bool Copy(vtkOpenGLRenderWindow* window, int x, int y, int width, int height, int targetWidth,
    int targetHeight, std::string& problem);

  vtkTextureObject* GetTexture() const { return this->Texture; }

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override;
  int GetNumberOfGraphicsResources() const override;

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer; // blit target for the depth
  int Size[2] = { 0, 0 };
  int Format = -1;
};

#endif
