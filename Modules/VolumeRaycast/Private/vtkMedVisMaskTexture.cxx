#include "Private/vtkMedVisMaskTexture.h"

#include "Private/vtkMedVisShaderSource.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <sstream>

using medvis::raycast::TableSize;

//------------------------------------------------------------------------------
vtkMedVisMaskTexture::vtkMedVisMaskTexture()
  : Table(GL_RGBA32F, true, true)
{
}

//------------------------------------------------------------------------------
bool vtkMedVisMaskTexture::Update(vtkOpenGLRenderWindow* window, const medvis::MaskSetUp& mask,
  vtkVolumeProperty* property, const medvis::Classification& main, vtkIdType& maskUploads,
  vtkIdType& tableUploads, std::string& problem)
{
  vtkDataArray* values = mask.Values;
  const bool sixteen = values->GetDataTypeSize() == 2;
  if (!this->Texture || !this->Texture->GetHandle() || this->Values != values ||
    values->GetMTime() > this->BuildTime.GetMTime() || this->Dims[0] != mask.Dims[0] ||
    this->Dims[1] != mask.Dims[1] || this->Dims[2] != mask.Dims[2] ||
    this->Bytes !=
      static_cast<vtkIdType>(mask.Dims[0]) * mask.Dims[1] * mask.Dims[2] * (sixteen ? 2 : 1))
  {
    this->ReleaseMaskTexture(window);
    // A 2D array texture (one layer per z slice) of integer texels: labels are read exactly,
    // never filtered (values >= 0 checked before, so signed 8/16-bit labels upload as the same
    // bits unsigned). An array rather than a 3D texture for textureGather: the smooth label vote
    // reads its 8 corners with two gathers (one per slice) instead of 8 texel fetches, which on
    // llvmpipe is most of what the vote costs. vtkTextureObject (VTK 9.1) creates no array
    // textures: the handle is ours, the texture object only binds it.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLuint handle = 0;
    glGenTextures(1, &handle);
    glBindTexture(GL_TEXTURE_2D_ARRAY, handle);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, sixteen ? GL_R16UI : GL_R8UI, mask.Dims[0], mask.Dims[1],
      mask.Dims[2], 0, GL_RED_INTEGER, sixteen ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE,
      values->GetVoidPointer(0));
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    this->Handle = handle;
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(window);
    this->Texture->AssignToExistingTexture(handle, GL_TEXTURE_2D_ARRAY);
    const bool ok = handle != 0;
    const GLenum error = glGetError();
    if (!ok || error != GL_NO_ERROR)
    {
      std::ostringstream msg;
      msg << "Uploading the " << mask.Dims[0] << "x" << mask.Dims[1] << "x" << mask.Dims[2]
          << " mask texture failed" << (error == GL_OUT_OF_MEMORY ? ": out of GPU memory." : ".");
      problem = msg.str();
      this->ReleaseGraphicsResources(window);
      vtkOpenGLClearErrorMacro();
      return false;
    }
    this->Values = values;
    std::copy(mask.Dims, mask.Dims + 3, this->Dims);
    this->Bytes =
      static_cast<vtkIdType>(mask.Dims[0]) * mask.Dims[1] * mask.Dims[2] * (sixteen ? 2 : 1);
    this->BuildTime.Modified();
    ++maskUploads;
  }
  if (!mask.Labels)
  {
    if (this->UnionFromLabels || !this->Union.empty())
    {
      this->Rows.clear();
      this->Union.clear();
      this->UnionFromLabels = false;
      ++this->UnionVersion;
    }
    return true;
  }
  // The label table: rebuilt when a label's function, the property's functions, or the rows
  // change; never for a window (rows span t in [0, 1] like the property's table).
  vtkMedVisLookupTexture::Key key;
  key.Sources = { main.ColorFunction, main.OpacityFunction };
  for (int label = 1; label < mask.Rows; ++label)
  {
    key.Sources.push_back(property->GetLabelColor(label));
    key.Sources.push_back(property->GetLabelScalarOpacity(label));
  }
  key.Variant = mask.Rows;
  key.Values = { main.FunctionRange[0], main.FunctionRange[1] };
  std::vector<float> rgba;
  const vtkMedVisLookupTexture::Result result = this->Table.Update(
    window, key,
    [&](vtkMedVisLookupTexture::Texels& t)
    {
      rgba.resize(static_cast<size_t>(mask.Rows) * TableSize * 4);
      medvis::SampleLabelTable(property, main, mask.Rows, TableSize, rgba.data());
      t = { TableSize, mask.Rows, 4, {}, rgba.data() };
    },
    !this->UnionFromLabels);
  if (result == vtkMedVisLookupTexture::Failed)
  {
    problem = "Uploading the label table failed.";
    return false;
  }
  if (result == vtkMedVisLookupTexture::Uploaded)
  {
    ++tableUploads;
    this->Union.assign(TableSize, 0.f);
    for (int row = 1; row < mask.Rows; ++row)
    {
      for (int k = 0; k < TableSize; ++k)
      {
        this->Union[k] =
          std::max(this->Union[k], rgba[(static_cast<size_t>(row) * TableSize + k) * 4 + 3]);
      }
    }
    this->UnionFromLabels = true;
    this->Rows = rgba;
    ++this->UnionVersion;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisMaskTexture::Disable()
{
  if (this->UnionFromLabels || !this->Union.empty())
  {
    this->Rows.clear();
    this->Union.clear();
    this->UnionFromLabels = false;
    ++this->UnionVersion;
  }
}

//------------------------------------------------------------------------------
void vtkMedVisMaskTexture::ReleaseMaskTexture(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window); // does not delete a handle it was given
  }
  this->Texture = nullptr;
  if (this->Handle != 0)
  {
    auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(window);
    if (renWin)
    {
      renWin->MakeCurrent();
      GLuint handle = this->Handle;
      glDeleteTextures(1, &handle);
    }
    this->Handle = 0;
  }
}

//------------------------------------------------------------------------------
void vtkMedVisMaskTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  this->ReleaseMaskTexture(window);
  this->Values = nullptr;
  this->Bytes = 0;
  this->Table.ReleaseGraphicsResources(window);
  this->Disable();
}

vtkIdType vtkMedVisMaskTexture::GetGPUMemoryBytes() const
{
  return this->Bytes + this->Table.GetGPUMemoryBytes();
}

int vtkMedVisMaskTexture::GetNumberOfGraphicsResources() const
{
  return (this->Texture && this->Texture->GetHandle() ? 1 : 0) +
    this->Table.GetNumberOfGraphicsResources();
}
