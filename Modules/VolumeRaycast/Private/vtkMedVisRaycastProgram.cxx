#include "Private/vtkMedVisRaycastProgram.h"

#include "Private/vtkMedVisShaderSource.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"

//------------------------------------------------------------------------------
vtkMedVisRaycastProgram::vtkMedVisRaycastProgram() = default;

//------------------------------------------------------------------------------
vtkMedVisRaycastProgram::~vtkMedVisRaycastProgram() = default;

//------------------------------------------------------------------------------
bool vtkMedVisRaycastProgram::Build(
  vtkOpenGLRenderWindow* window, const std::string& vertex, const std::string& fragment)
{
  std::string vs = vertex, fs = fragment;
  const unsigned int outputs = medvis::ResolveVTKTags(vs, fs);
  this->Program = vtkSmartPointer<vtkShaderProgram>::New();
  this->Program->GetVertexShader()->SetSource(vs);
  this->Program->GetFragmentShader()->SetSource(fs);
  this->Program->SetNumberOfOutputs(outputs);
  // Compiles, links and binds without entering the cache's map of programs.
  if (!window->GetShaderCache()->ReadyShaderProgram(this->Program) || !this->Program->GetCompiled())
  {
    return false;
  }
  vtkOpenGLBufferObject* quad = window->GetTQuad2DVBO(); // x, y, s, t per corner, a strip
  this->QuadArray->Bind();
  const bool bound = this->QuadArray->AddAttributeArray(this->Program, quad, "ndCoordIn", 0,
                       4 * sizeof(float), VTK_FLOAT, 2, false) &&
    this->QuadArray->AddAttributeArray(
      this->Program, quad, "texCoordIn", 2 * sizeof(float), 4 * sizeof(float), VTK_FLOAT, 2, false);
  this->QuadArray->Release();
  return bound;
}

//------------------------------------------------------------------------------
bool vtkMedVisRaycastProgram::IsReady() const
{
  return this->Program && this->Program->GetCompiled();
}

//------------------------------------------------------------------------------
bool vtkMedVisRaycastProgram::Use(vtkOpenGLRenderWindow* window)
{
  return this->IsReady() && window->GetShaderCache()->ReadyShaderProgram(this->Program);
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastProgram::Render()
{
  this->QuadArray->Bind();
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  this->QuadArray->Release();
}

//------------------------------------------------------------------------------
void vtkMedVisRaycastProgram::ReleaseGraphicsResources(vtkWindow* window)
{
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window))
  {
    // The cache remembers the last program it bound by pointer: unbind before this one goes.
    gl->GetShaderCache()->ReleaseCurrentShader();
  }
  this->QuadArray->ReleaseGraphicsResources();
  if (this->Program)
  {
    this->Program->ReleaseGraphicsResources(window);
  }
  this->Program = nullptr;
}
