#include "Private/vtkMedVisLookupTexture.h"

#include "vtkObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <utility>

//------------------------------------------------------------------------------
vtkMedVisLookupTexture::vtkMedVisLookupTexture(unsigned int internalFormat, bool linear, bool twoD)
  : InternalFormat(internalFormat)
  , Linear(linear)
  , TwoD(twoD)
{
}

//------------------------------------------------------------------------------
bool vtkMedVisLookupTexture::NeedsUpload(const Key& key) const
{
  if (!this->IsValid() || key.Sources != this->BuiltKey.Sources ||
    key.Variant != this->BuiltKey.Variant || key.Values != this->BuiltKey.Values)
  {
    return true;
  }
  for (vtkObject* source : key.Sources)
  {
    if (source && source->GetMTime() > this->BuildTime.GetMTime())
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkMedVisLookupTexture::Upload(vtkOpenGLRenderWindow* window, int width, int height,
  int components, const float* texels, Key key)
{
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(window);
  }
  const int filter = this->Linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  if (this->TwoD)
  {
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  }
  this->Texture->SetMinificationFilter(filter);
  this->Texture->SetMagnificationFilter(filter);
  this->Texture->SetInternalFormat(this->InternalFormat);
  float* data = const_cast<float*>(texels);
  const bool ok = this->TwoD
    ? this->Texture->Create2DFromRaw(width, height, components, VTK_FLOAT, data)
    : this->Texture->Create1DFromRaw(width, components, VTK_FLOAT, data);
  this->Valid = ok;
  if (!ok)
  {
    this->BuiltKey = Key();
    return false;
  }
  this->BuiltKey = std::move(key);
  this->BuildTime.Modified();
  this->Bytes = static_cast<vtkIdType>(width) * height * components * sizeof(float);
  return true;
}

//------------------------------------------------------------------------------
vtkMedVisLookupTexture::Result vtkMedVisLookupTexture::Update(
  vtkOpenGLRenderWindow* window, Key key, const std::function<void(Texels&)>& fill, bool force)
{
  if (!force && !this->NeedsUpload(key))
  {
    return Unchanged;
  }
  Texels texels;
  fill(texels);
  const float* data = texels.Data ? texels.Data : texels.Values.data();
  return this->Upload(window, texels.Width, texels.Height, texels.Components, data, std::move(key))
    ? Uploaded
    : Failed;
}

//------------------------------------------------------------------------------
void vtkMedVisLookupTexture::Invalidate()
{
  this->Valid = false;
}

bool vtkMedVisLookupTexture::IsValid() const
{
  return this->Valid && this->Texture && this->Texture->GetHandle();
}

//------------------------------------------------------------------------------
void vtkMedVisLookupTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->Texture = nullptr;
  this->BuiltKey = Key();
  this->Valid = false;
  this->Bytes = 0;
}

vtkIdType vtkMedVisLookupTexture::GetGPUMemoryBytes() const
{
  return this->Texture && this->Texture->GetHandle() ? this->Bytes : 0;
}

int vtkMedVisLookupTexture::GetNumberOfGraphicsResources() const
{
  return this->Texture && this->Texture->GetHandle() ? 1 : 0;
}
