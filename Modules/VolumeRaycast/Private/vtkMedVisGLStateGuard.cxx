#include "Private/vtkMedVisGLStateGuard.h"

#include "Private/vtkMedVisOpenGL.h"

//------------------------------------------------------------------------------
vtkMedVisGLStateGuard::vtkMedVisGLStateGuard(
  vtkOpenGLState* state, bool writeDepth, const int scissor[4])
  : DepthTest(state, GL_DEPTH_TEST)
  , Blend(state, GL_BLEND)
  , Cull(state, GL_CULL_FACE)
  , ScissorTest(state, GL_SCISSOR_TEST)
  , DepthMask(state)
  , DepthFunc(state)
  , BlendFunc(state)
  , Scissor(state)
{
  state->vtkglDisable(GL_CULL_FACE);
  if (writeDepth)
  {
    // Surfaces write their depth (geometry drawn later intersects them); the rays already end
    // at the opaque scene's depth, so every hit passes the test.
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LESS);
    state->vtkglDepthMask(GL_TRUE);
  }
  else
  {
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_FALSE);
  }
  state->vtkglEnable(GL_BLEND);
  // The shader writes premultiplied colour: composite "over" what is already drawn.
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(scissor[0], scissor[1], scissor[2], scissor[3]);
}
