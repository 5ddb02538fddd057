#include "Private/vtkMedVisRaycastProgram.h"

#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

namespace
{
// Our shaders' system header: desktop GLSL 1.50 (OpenGL 3.2 core, the least the EGL and the X
// windows create). The shaders use `texture()`, `in`/`out` and no precision qualifiers, so the
// version line is all they need of what VTK's cache would insert.
const char* const SystemHeader = "#version 150\n";

// VTK binds fragment output N of a program with N outputs to the name fragOutputN
// (vtkShaderProgram::Link); our fragment shader writes gl_FragData[0] only.
void ResolveTags(std::string& vertex, std::string& fragment, unsigned int& outputs)
{
  vtkShaderProgram::Substitute(vertex, "//VTK::System::Dec", SystemHeader);
  vtkShaderProgram::Substitute(fragment, "//VTK::System::Dec", SystemHeader);
  vtkShaderProgram::Substitute(fragment, "gl_FragData[0]", "fragOutput0");
  vtkShaderProgram::Substitute(fragment, "//VTK::Output::Dec", "out vec4 fragOutput0;\n");
  outputs = 1;
}
}

//------------------------------------------------------------------------------
vtkMedVisRaycastProgram::vtkMedVisRaycastProgram() = default;

//------------------------------------------------------------------------------
vtkMedVisRaycastProgram::~vtkMedVisRaycastProgram() = default;

//------------------------------------------------------------------------------
bool vtkMedVisRaycastProgram::Build(
  vtkOpenGLRenderWindow* window, const std::string& vertex, const std::string& fragment)
{
  std::string vs = vertex, fs = fragment;
  unsigned int outputs = 0;
  ResolveTags(vs, fs, outputs);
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
