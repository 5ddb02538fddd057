#include "Private/vtkMedVisOffscreenTarget.h"

#include "Private/vtkMedVisRaycastProgram.h"
#include "Private/vtkMedVisShaderSource.h"

#include "medvis_upscale_fs.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <vector>

//------------------------------------------------------------------------------
vtkMedVisOffscreenTarget::vtkMedVisOffscreenTarget() = default;
vtkMedVisOffscreenTarget::~vtkMedVisOffscreenTarget() = default;

//------------------------------------------------------------------------------
void vtkMedVisOffscreenTarget::GridSize(int width, int height, double distance, int size[2])
{
  const double d = distance > 0.0 ? distance : 1.0;
  size[0] = std::max(1, static_cast<int>(std::floor(width / d)));
  size[1] = std::max(1, static_cast<int>(std::floor(height / d)));
}

//------------------------------------------------------------------------------
bool vtkMedVisOffscreenTarget::Begin(
  vtkOpenGLRenderWindow* window, int width, int height, std::string& problem)
{
  vtkOpenGLState* state = window->GetState();
  if (!this->Framebuffer)
  {
    this->Color = vtkSmartPointer<vtkTextureObject>::New();
    this->Color->SetContext(window);
    this->Depth = vtkSmartPointer<vtkTextureObject>::New();
    this->Depth->SetContext(window);
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
  }
  state->PushFramebufferBindings();
  this->Bound = true;
  state->vtkglGetIntegerv(GL_VIEWPORT, this->SavedViewport);
  this->Framebuffer->Bind(GL_FRAMEBUFFER);
  if (!this->Color->GetHandle() || this->Size[0] != width || this->Size[1] != height)
  {
    this->Color->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Color->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Color->SetMinificationFilter(vtkTextureObject::Linear);
    this->Color->SetMagnificationFilter(vtkTextureObject::Linear);
    this->Depth->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Depth->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    if (!this->Color->Allocate2D(width, height, 4, VTK_UNSIGNED_CHAR) ||
      !this->Depth->AllocateDepth(width, height, vtkTextureObject::Float32))
    {
      problem = "Offscreen target: allocating its textures failed.";
      this->End(window);
      vtkOpenGLClearErrorMacro();
      return false;
    }
    this->Framebuffer->AddColorAttachment(0, this->Color);
    this->Framebuffer->AddDepthAttachment(this->Depth);
    this->Size[0] = width;
    this->Size[1] = height;
  }
  this->Framebuffer->ActivateDrawBuffers(1);
  this->Framebuffer->ActivateReadBuffer(0);
  const char* status = nullptr;
  if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, status))
  {
    problem = std::string("Offscreen target: the framebuffer is incomplete (") +
      (status ? status : "?") + ").";
    this->End(window);
    return false;
  }
  state->vtkglViewport(0, 0, width, height);
  {
    vtkOpenGLState::ScopedglClearColor clearColor(state);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    state->vtkglClearDepth(1.0);
    state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisOffscreenTarget::End(vtkOpenGLRenderWindow* window)
{
  if (!this->Bound)
  {
    return;
  }
  vtkOpenGLState* state = window->GetState();
  state->PopFramebufferBindings();
  state->vtkglViewport(
    this->SavedViewport[0], this->SavedViewport[1], this->SavedViewport[2], this->SavedViewport[3]);
  this->Bound = false;
}

//------------------------------------------------------------------------------
bool vtkMedVisOffscreenTarget::Composite(vtkOpenGLRenderWindow* window, const int viewport[4],
  const int scissor[4], bool writeDepth, std::string& problem)
{
  if (!this->Color || !this->Color->GetHandle())
  {
    problem = "Offscreen target: nothing to composite.";
    return false;
  }
  if (!this->Upscale)
  {
    this->Upscale = std::make_unique<vtkMedVisRaycastProgram>();
  }
  if (!this->Upscale->IsReady() &&
    !this->Upscale->Build(window, medvis::RaycastVertexShader(), medvis_upscale_fs))
  {
    problem = "Offscreen target: the upscaling shader failed to compile or link.";
    return false;
  }
  if (!this->Upscale->Use(window))
  {
    problem = "Offscreen target: the upscaling shader is not available.";
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  vtkOpenGLState::ScopedglScissor scissorBox(state);
  state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  state->vtkglDisable(GL_CULL_FACE);
  if (writeDepth)
  {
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
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(scissor[0], scissor[1], scissor[2], scissor[3]);
  vtkShaderProgram* program = this->Upscale->GetProgram();
  this->Color->Activate();
  this->Depth->Activate();
  program->SetUniformi("in_color", this->Color->GetTextureUnit());
  program->SetUniformi("in_depth", this->Depth->GetTextureUnit());
  this->Upscale->Render();
  this->Depth->Deactivate();
  this->Color->Deactivate();
  if (glGetError() != GL_NO_ERROR)
  {
    problem = "Offscreen target: drawing it into the window failed.";
    vtkOpenGLClearErrorMacro();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisOffscreenTarget::ReadBack(
  vtkImageData* color, vtkImageData* depth, int depthType, std::string& problem)
{
  if (!this->Framebuffer || !this->Color->GetHandle())
  {
    problem = "Offscreen target: nothing to read back.";
    return false;
  }
  const int w = this->Size[0], h = this->Size[1];
  const vtkIdType n = static_cast<vtkIdType>(w) * h;
  vtkOpenGLState* state = this->Color->GetContext()->GetState();
  // Wait for the ray pass first. glReadPixels should do that itself, but on Mesa's llvmpipe it
  // returned a depth attachment still being rasterised: about 1 read in 15 on a busy machine gave
  // a partial isosurface depth image (TestMedVisImageSampleDistance). One glFinish per
  // RenderToImage frame; the window path never reads back.
  glFinish();
  state->PushReadFramebufferBinding();
  this->Framebuffer->Bind(GL_READ_FRAMEBUFFER);
  this->Framebuffer->ActivateReadBuffer(0);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(n);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba->GetPointer(0));
  std::vector<float> z(static_cast<size_t>(n));
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, z.data());
  state->PopReadFramebufferBinding();
  if (glGetError() != GL_NO_ERROR)
  {
    problem = "Offscreen target: reading the images back failed.";
    vtkOpenGLClearErrorMacro();
    return false;
  }
  color->Initialize();
  color->SetDimensions(w, h, 1);
  color->GetPointData()->SetScalars(rgba);
  vtkSmartPointer<vtkDataArray> values;
  if (depthType == VTK_UNSIGNED_CHAR || depthType == VTK_UNSIGNED_SHORT)
  {
    const double top = depthType == VTK_UNSIGNED_CHAR ? 255.0 : 65535.0;
    values = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(depthType));
    values->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      values->SetTuple1(i, std::floor(std::min(1.0f, std::max(0.0f, z[i])) * top + 0.5));
    }
  }
  else
  {
    auto f = vtkSmartPointer<vtkFloatArray>::New();
    f->SetNumberOfTuples(n);
    std::copy(z.begin(), z.end(), f->GetPointer(0));
    values = f;
  }
  values->SetName("Depth");
  depth->Initialize();
  depth->SetDimensions(w, h, 1);
  depth->GetPointData()->SetScalars(values);
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisOffscreenTarget::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Upscale)
  {
    this->Upscale->ReleaseGraphicsResources(window);
    this->Upscale.reset();
  }
  for (vtkTextureObject* texture : { this->Color.Get(), this->Depth.Get() })
  {
    if (texture)
    {
      texture->ReleaseGraphicsResources(window);
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
  }
  this->Color = nullptr;
  this->Depth = nullptr;
  this->Framebuffer = nullptr;
  this->Size[0] = this->Size[1] = 0;
  this->Bound = false;
}

vtkIdType vtkMedVisOffscreenTarget::GetGPUMemoryBytes() const
{
  return this->Color && this->Color->GetHandle()
    ? static_cast<vtkIdType>(this->Size[0]) * this->Size[1] * 8
    : 0;
}

int vtkMedVisOffscreenTarget::GetNumberOfGraphicsResources() const
{
  return (this->Color && this->Color->GetHandle() ? 1 : 0) +
    (this->Depth && this->Depth->GetHandle() ? 1 : 0) +
    (this->Framebuffer && this->Framebuffer->GetFBOIndex() ? 1 : 0) +
    (this->Upscale && this->Upscale->IsReady() ? 1 : 0);
}
