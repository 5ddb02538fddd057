/**
 * @class   vtkMedVisGLStateGuard
 * @brief   Sets the GL state of the ray-casting pass and restores it when it goes out of scope
 *          (private).
 *
 * What it does: for the lifetime of the object, no face culling, premultiplied "over" blending,
 * the scissor test on the volume's screen rectangle, and either depth testing and writing
 * (isosurfaces write their depth) or neither; at destruction every one of these (enable bits,
 * depth mask and function, blend function, scissor box) is put back as it was, through
 * vtkOpenGLState's scoped values (its cache: no glGet per frame).
 *
 * What it does not: bind textures or programs (the registry's Bind/UnbindAll and the shader
 * variant cache do; the texture units are given back by UnbindAll), or touch the viewport.
 *
 * Cost: a handful of cached state changes per frame, as before.
 */
#ifndef vtkMedVisGLStateGuard_h
#define vtkMedVisGLStateGuard_h

#include "vtkOpenGLState.h"

class vtkMedVisGLStateGuard
{
public:
  /** `scissor` = x, y, width, height in window pixels; `writeDepth` for isosurfaces. */
  vtkMedVisGLStateGuard(vtkOpenGLState* state, bool writeDepth, const int scissor[4]);
  vtkMedVisGLStateGuard(const vtkMedVisGLStateGuard&) = delete;
  vtkMedVisGLStateGuard& operator=(const vtkMedVisGLStateGuard&) = delete;

private:
  vtkOpenGLState::ScopedglEnableDisable DepthTest;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable Cull;
  vtkOpenGLState::ScopedglEnableDisable ScissorTest;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglDepthFunc DepthFunc;
  vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunc;
  vtkOpenGLState::ScopedglScissor Scissor;
};

#endif
