/**
 * @class   vtkMedVisGLResourceRegistry
 * @brief   The one list of the mapper's GL resources, and the textures bound for one draw
 *          (private).
 *
 * What it does: every stage that owns GL objects (vtkMedVisGLResource) is added once, at
 * construction of the mapper's internals; releasing, counting GPU bytes and counting GL objects
 * iterate that list, so a new resource is written down in one place. For a draw, Bind()
 * activates a texture and points its sampler uniform at the unit, and UnbindAll() deactivates
 * exactly what was bound (the same list: activation and deactivation cannot drift apart).
 *
 * What it does not: own the resources (the stages do), decide which textures a frame needs
 * (the request's flags do), or make a context current (vtkMedVisGLResourceGuard does).
 *
 * Cost: a loop over about ten entries per query; per draw one Activate and one uniform per
 * bound texture, as before.
 */
#ifndef vtkMedVisGLResourceRegistry_h
#define vtkMedVisGLResourceRegistry_h

#include "vtkType.h"

#include <vector>

class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

/** A stage holding GL objects: released, and counted, through the registry. */
class vtkMedVisGLResource
{
public:
  virtual ~vtkMedVisGLResource() = default;
  /** Frees the GL objects (context current) and forgets what they were built from. */
  virtual void ReleaseGraphicsResources(vtkWindow* window) = 0;
  /** Bytes of GPU memory held now. */
  virtual vtkIdType GetGPUMemoryBytes() const = 0;
  /** GL objects (textures, framebuffers, queries, programs, vertex arrays) held now. */
  virtual int GetNumberOfGraphicsResources() const = 0;
};

class vtkMedVisGLResourceRegistry
{
public:
  /** Registers a resource (not owned; it must outlive the registry's use). */
  void Add(vtkMedVisGLResource* resource) { this->Resources.push_back(resource); }

  void ReleaseAll(vtkWindow* window);
  vtkIdType GetGPUMemoryBytes() const;
  int GetNumberOfGraphicsResources() const;

  /** Activates `texture` and sets the sampler uniform `name` of `program` to its unit. */
  void Bind(vtkShaderProgram* program, const char* name, vtkTextureObject* texture);
  /** Deactivates every texture bound since the last call. */
  void UnbindAll();

private:
  std::vector<vtkMedVisGLResource*> Resources;
  std::vector<vtkTextureObject*> Bound;
};

#endif
