/**
 * @class   vtkMedVisWorkCounters
 * @brief   The GPU buffer the instrumented shader variant counts its work into (private).
 *
 * What it does: holds a small shader storage buffer of 64-bit counters (two 32-bit words each)
 * (vtkMedVisRaycastMapper::WorkCounters), zeroes it before a counted pass, binds it to the
 * shader's storage block (binding 0), and reads it back after the pass. Whether counting is
 * possible at all (GL_ARB_shader_storage_buffer_object, core in OpenGL 4.3) is asked once per
 * context.
 *
 * What it does not: count (the shader does, medvis_raycast_common.glsl, MEDVIS_COUNT_WORK),
 * decide whether a frame is counted (the mapper's WorkCounting does), or time anything: the
 * read-back waits for the pass to finish, so a counted frame is never a timed frame.
 *
 * Cost: nothing unless WorkCounting is on; then a 48-byte upload, one or two atomic adds per
 * counter and ray in the shader, and one synchronous 48-byte read per frame.
 */
#ifndef vtkMedVisWorkCounters_h
#define vtkMedVisWorkCounters_h

#include "Private/vtkMedVisGLResourceRegistry.h"

#include "vtkType.h"

#include <string>

class vtkOpenGLRenderWindow;

class vtkMedVisWorkCounters : public vtkMedVisGLResource
{
public:
  /** Whether the context of `window` (current) can run the counting variant. */
  static bool IsSupported(vtkOpenGLRenderWindow* window);

  /**
   * Creates the buffer if needed, zeroes `count` counters and binds the buffer for the pass;
   * false (with `problem`) when that failed.
   */
  bool Begin(int count, std::string& problem);
  /** Unbinds the buffer and reads the counters of the pass into `counts`; false on failure. */
  bool End(vtkIdType* counts, std::string& problem);

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override;
  int GetNumberOfGraphicsResources() const override { return this->Buffer ? 1 : 0; }

private:
  unsigned int Buffer = 0;
  int Count = 0;
};

#endif
