#include "Private/vtkMedVisWorkCounters.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"

#include <cstdint>
#include <vector>

//------------------------------------------------------------------------------
bool vtkMedVisWorkCounters::IsSupported(vtkOpenGLRenderWindow* window)
{
  if (!window)
  {
    return false;
  }
  int major = 0, minor = 0;
  window->GetOpenGLVersion(major, minor);
  // The loader resolves the entry points when either the version or the extension offers them.
  return (major > 4 || (major == 4 && minor >= 3)) ||
    (MEDVIS_GL_HAS_ARB_shader_storage_buffer_object && glBindBufferBase && glGetBufferSubData);
}

//------------------------------------------------------------------------------
bool vtkMedVisWorkCounters::Begin(int count, std::string& problem)
{
  vtkOpenGLClearErrorMacro();
  if (!this->Buffer)
  {
    glGenBuffers(1, &this->Buffer);
  }
  this->Count = count;
  // Two 32-bit words per counter, low then high: the shader carries into the high word, so a
  // frame may take more than 2^32 samples.
  const std::vector<std::uint32_t> zeros(2 * static_cast<size_t>(count), 0u);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Buffer);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(zeros.size() * 4), zeros.data(),
    GL_DYNAMIC_READ);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->Buffer);
  if (glGetError() != GL_NO_ERROR)
  {
    problem = "Work counting: the counter buffer could not be created.";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisWorkCounters::End(vtkIdType* counts, std::string& problem)
{
  std::vector<std::uint32_t> values(2 * static_cast<size_t>(this->Count), 0u);
  // The shader's atomic writes must be visible to the read below.
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Buffer);
  glGetBufferSubData(
    GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(values.size() * 4), values.data());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  if (glGetError() != GL_NO_ERROR)
  {
    problem = "Work counting: reading the counter buffer failed.";
    return false;
  }
  for (int i = 0; i < this->Count; ++i)
  {
    const size_t at = 2 * static_cast<size_t>(i);
    counts[i] = static_cast<vtkIdType>((std::uint64_t(values[at + 1]) << 32) | values[at]);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisWorkCounters::ReleaseGraphicsResources(vtkWindow*)
{
  if (this->Buffer)
  {
    glDeleteBuffers(1, &this->Buffer);
    this->Buffer = 0;
  }
  this->Count = 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkMedVisWorkCounters::GetGPUMemoryBytes() const
{
  return this->Buffer ? static_cast<vtkIdType>(this->Count) * 8 : 0;
}
