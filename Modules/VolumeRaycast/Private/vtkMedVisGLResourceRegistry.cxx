#include "Private/vtkMedVisGLResourceRegistry.h"

#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

//------------------------------------------------------------------------------
void vtkMedVisGLResourceRegistry::ReleaseAll(vtkWindow* window)
{
  this->Bound.clear();
  for (vtkMedVisGLResource* resource : this->Resources)
  {
    resource->ReleaseGraphicsResources(window);
  }
}

vtkIdType vtkMedVisGLResourceRegistry::GetGPUMemoryBytes() const
{
  vtkIdType bytes = 0;
  for (const vtkMedVisGLResource* resource : this->Resources)
  {
    bytes += resource->GetGPUMemoryBytes();
  }
  return bytes;
}

int vtkMedVisGLResourceRegistry::GetNumberOfGraphicsResources() const
{
  int count = 0;
  for (const vtkMedVisGLResource* resource : this->Resources)
  {
    count += resource->GetNumberOfGraphicsResources();
  }
  return count;
}

//------------------------------------------------------------------------------
void vtkMedVisGLResourceRegistry::Bind(
  vtkShaderProgram* program, const char* name, vtkTextureObject* texture)
{
  texture->Activate();
  program->SetUniformi(name, texture->GetTextureUnit());
  this->Bound.push_back(texture);
}

void vtkMedVisGLResourceRegistry::UnbindAll()
{
  for (vtkTextureObject* texture : this->Bound)
  {
    texture->Deactivate();
  }
  this->Bound.clear();
}
