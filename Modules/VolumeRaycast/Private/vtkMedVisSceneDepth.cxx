#include "Private/vtkMedVisSceneDepth.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"

#include <sstream>

//------------------------------------------------------------------------------
bool vtkMedVisSceneDepth::SceneHasOpaqueGeometry(vtkRenderer* renderer)
{
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator pit;
  props->InitTraversal(pit);
  while (vtkProp* prop = props->GetNextProp(pit))
  {
    if (prop->GetVisibility() && !prop->IsA("vtkVolume") && !prop->IsA("vtkActor2D") &&
      prop->HasOpaqueGeometry())
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkMedVisSceneDepth::Copy(vtkOpenGLRenderWindow* window, int x, int y, int width, int height,
  int targetWidth, int targetHeight, std::string& problem)
{
  // The depth of the framebuffer being rendered (VTK 9.1 renders into its own, multisampled
  // when the window asks for it). A multisampled buffer cannot be copied into a texture, but
  // it can be blitted (resolved) into one of the very same depth format: find that format.
  GLint readFramebuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
  const GLenum attachment = readFramebuffer ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint objectType = GL_NONE, depthBits = 0, stencilBits = 0, componentType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  if (objectType != GL_NONE)
  {
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  }
  // A blit copies depth only between identical formats, so the copy takes the framebuffer's.
  // -2: packed 24-bit depth + 8-bit stencil (ParaView's framebuffer, VTK's window when it is
  // stencil capable); the stencil is copied along but never read, and sampling the texture
  // returns its depth (GL_DEPTH_STENCIL_TEXTURE_MODE is GL_DEPTH_COMPONENT by default).
  const int depthStencil24 = -2;
  int format = -1;
  if (stencilBits == 8 && depthBits == 24 && componentType != GL_FLOAT)
  {
    format = depthStencil24;
  }
  else if (stencilBits == 0)
  {
    if (depthBits == 32)
    {
      format = componentType == GL_FLOAT ? vtkTextureObject::Float32 : vtkTextureObject::Fixed32;
    }
    else if (depthBits == 24)
    {
      format = vtkTextureObject::Fixed24;
    }
    else if (depthBits == 16)
    {
      format = vtkTextureObject::Fixed16;
    }
  }
  auto unsupported = [&]()
  {
    std::ostringstream msg;
    msg << "Cannot read the scene's depth buffer (" << depthBits << " depth bits, " << stencilBits
        << " stencil bits): the volume is drawn without occlusion by opaque geometry.";
    problem = msg.str();
    vtkOpenGLClearErrorMacro();
    return false;
  };
  if (format == -1)
  {
    return unsupported();
  }
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(window);
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
  }
  vtkOpenGLState* state = window->GetState();
  state->PushDrawFramebufferBinding();
  this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  if (!this->Texture->GetHandle() || this->Size[0] != targetWidth ||
    this->Size[1] != targetHeight || this->Format != format)
  {
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    if (format == depthStencil24)
    {
      this->Texture->AllocateDepthStencil(targetWidth, targetHeight);
    }
    else
    {
      this->Texture->AllocateDepth(targetWidth, targetHeight, format);
    }
    this->Framebuffer->AddDepthAttachment(this->Texture);
    glDrawBuffer(GL_NONE); // depth only
    this->Size[0] = targetWidth;
    this->Size[1] = targetHeight;
    this->Format = format;
  }
  glBlitFramebuffer(
    x, y, x + width, y + height, 0, 0, targetWidth, targetHeight, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  const GLenum error = glGetError();
  state->PopDrawFramebufferBinding();
  if (error != GL_NO_ERROR)
  {
    return unsupported();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisSceneDepth::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
  }
  this->Texture = nullptr;
  this->Framebuffer = nullptr;
  this->Size[0] = this->Size[1] = 0;
  this->Format = -1;
}

vtkIdType vtkMedVisSceneDepth::GetGPUMemoryBytes() const
{
  return this->Texture && this->Texture->GetHandle()
    ? static_cast<vtkIdType>(this->Size[0]) * this->Size[1] * 4
    : 0;
}

int vtkMedVisSceneDepth::GetNumberOfGraphicsResources() const
{
  return (this->Texture && this->Texture->GetHandle() ? 1 : 0) +
    (this->Framebuffer && this->Framebuffer->GetFBOIndex() ? 1 : 0);
}
