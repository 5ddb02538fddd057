/**
 * @class   vtkMedVisRaycastProgram
 * @brief   One compiled variant of the raycasting shader and the proxy quad it draws (private).
 *
 * What it does: turns our GLSL (Shaders/medvis_raycast_vs.glsl, and medvis_raycast_fs.glsl with
 * its parts and the variant's defines joined in by Private/vtkMedVisShaderSource)
 * into a linked vtkShaderProgram that this object owns, binds it through the window's shader
 * cache (so VTK's other programs are unbound and re-bound as usual), and draws the viewport quad
 * (the window's shared 2D quad buffer) with a vertex array of its own.
 *
 * Why not vtkOpenGLQuadHelper: that helper compiles through vtkOpenGLShaderCache's string API,
 * and the cache keeps every program it ever made, with its sources (about 31 KB per variant),
 * until the window is destroyed; it has no way to forget one. A long-running application that
 * visits many feature combinations grew without bound (bench/soak.cxx). Owning the program lets
 * the mapper free a variant completely: GL objects and memory.
 *
 * What it does not do: choose variants or cache them (vtkMedVisRaycastMapper keeps the most
 * recently used ones), or set uniforms.
 *
 * Cost: one shader compile and link on Build() (hundreds of ms on llvmpipe), one
 * glDrawArrays of 4 vertices per Render().
 */
#ifndef vtkMedVisRaycastProgram_h
#define vtkMedVisRaycastProgram_h

#include "vtkNew.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h" // for GetProgram
#include "vtkSmartPointer.h"

#include <string>

class vtkOpenGLRenderWindow;
class vtkWindow;

class vtkMedVisRaycastProgram
{
public:
  vtkMedVisRaycastProgram();
  ~vtkMedVisRaycastProgram();
  vtkMedVisRaycastProgram(const vtkMedVisRaycastProgram&) = delete;
  vtkMedVisRaycastProgram& operator=(const vtkMedVisRaycastProgram&) = delete;

  /**
   * Compiles and links the program from the two sources (VTK's `//VTK::System::Dec` and
   * `//VTK::Output::Dec` tags resolved here), binds it and sets up the quad's vertex array.
   * False when compiling or linking fails (the shader log was reported by VTK).
   */
  bool Build(vtkOpenGLRenderWindow* window, const std::string& vertex, const std::string& fragment);

  /**
   * Binds the program for drawing (through the window's shader cache); false if it is gone.
   */
  bool Use(vtkOpenGLRenderWindow* window);

  /**
   * True while the GL program exists (a window's release can delete it behind our back).
   */
  bool IsReady() const;

  vtkShaderProgram* GetProgram() const { return this->Program; }

  /**
   * Draws the viewport quad with the bound program.
   */
  void Render();

  /**
   * Frees the GL program and vertex array. The program's context must be current; `window` is
   * the window whose shader cache may still have it bound (nullptr: none does).
   */
  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkShaderProgram> Program;
  vtkNew<vtkOpenGLVertexArrayObject> QuadArray;
};

#endif
