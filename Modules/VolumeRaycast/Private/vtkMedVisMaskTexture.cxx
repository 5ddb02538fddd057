#include "Private/vtkMedVisMaskTexture.h"

#include "Private/vtkMedVisShaderSource.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <sstream>

using medvis::raycast::TableSize;

namespace
{
// Bytes of one mask texel: the label's own (1 or 2), twice that with z pairs.
vtkIdType MaskTexelBytes(bool sixteen, bool pairs)
{
  return (sixteen ? 2 : 1) * (pairs ? 2 : 1);
}

// Layer k of the bound 2D array texture (allocated): slice k | slice min(k + 1, last) << shift.
template <typename In, typename Out>
void UploadPairs(vtkDataArray* values, const int dims[3], int shift, unsigned int type)
{
  const In* in = static_cast<const In*>(values->GetVoidPointer(0));
  const size_t slice = static_cast<size_t>(dims[0]) * dims[1];
  std::vector<Out> layer(slice);
  for (int k = 0; k < dims[2]; ++k)
  {
    const In* low = in + static_cast<size_t>(k) * slice;
    const In* high = in + static_cast<size_t>(std::min(k + 1, dims[2] - 1)) * slice;
    for (size_t s = 0; s < slice; ++s)
    {
      layer[s] = static_cast<Out>(static_cast<Out>(low[s]) | (static_cast<Out>(high[s]) << shift));
    }
    glTexSubImage3D(
      GL_TEXTURE_2D_ARRAY, 0, 0, 0, k, dims[0], dims[1], 1, GL_RED_INTEGER, type, layer.data());
  }
}
}

//------------------------------------------------------------------------------
vtkMedVisMaskTexture::vtkMedVisMaskTexture()
  : Table(GL_RGBA32F, true, true)
  , Outside(GL_RGBA32F, false, true)
  , Gradient(GL_R32F, true, true)
{
}

//------------------------------------------------------------------------------
bool vtkMedVisMaskTexture::Update(vtkOpenGLRenderWindow* window, const medvis::MaskSetUp& mask,
  vtkVolumeProperty* property, const medvis::Classification& main, vtkIdType& maskUploads,
  vtkIdType& tableUploads, std::string& problem)
{
  vtkDataArray* values = mask.Values;
  const bool sixteen = values->GetDataTypeSize() == 2;
  // Smooth boundaries: each texel holds a z pair (MaskTexelBytes).
  const vtkIdType bytes = static_cast<vtkIdType>(mask.Dims[0]) * mask.Dims[1] * mask.Dims[2] *
    MaskTexelBytes(sixteen, mask.Smooth);
  if (!this->Texture || !this->Texture->GetHandle() || this->Values != values ||
    values->GetMTime() > this->BuildTime.GetMTime() || this->Dims[0] != mask.Dims[0] ||
    this->Dims[1] != mask.Dims[1] || this->Dims[2] != mask.Dims[2] || this->Bytes != bytes ||
    this->Pairs != mask.Smooth)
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
    if (mask.Smooth)
    {
      // Texel (i, j, k) holds the labels of (i, j, k) in its low half and of (i, j, k + 1) in
      // its high half (the last slice twice, as the vote clamps): one gather then reads all 8
      // corners of a sample (medvis_raycast_mask.glsl). GL_R16UI / GL_R32UI for 8 / 16-bit
      // labels, exact. Packed and uploaded one layer at a time (a CPU copy of one slice).
      glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, sixteen ? GL_R32UI : GL_R16UI, mask.Dims[0],
        mask.Dims[1], mask.Dims[2], 0, GL_RED_INTEGER,
        sixteen ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT, nullptr);
      if (sixteen)
      {
        UploadPairs<unsigned short, GLuint>(values, mask.Dims, 16, GL_UNSIGNED_INT);
      }
      else
      {
        UploadPairs<unsigned char, GLushort>(values, mask.Dims, 8, GL_UNSIGNED_SHORT);
      }
    }
    else
    {
      glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, sixteen ? GL_R16UI : GL_R8UI, mask.Dims[0], mask.Dims[1],
        mask.Dims[2], 0, GL_RED_INTEGER, sixteen ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE,
        values->GetVoidPointer(0));
    }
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
    this->Bytes = bytes;
    this->Pairs = mask.Smooth;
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
  // Row 0 is the property's table: what its key holds (the colour channels) is in this one too.
  key.Variant = mask.Rows * 8 + main.ColorChannels;
  key.Values = { main.FunctionRange[0], main.FunctionRange[1] };
  std::vector<float> rgba;
  const vtkMedVisLookupTexture::Result result = this->Table.Update(
    window, key,
    [&](vtkMedVisLookupTexture::Texels& t)
    {
      rgba.resize(static_cast<size_t>(mask.Rows) * TableSize * 4);
      medvis::SampleLabelTable(property, main, mask, TableSize, rgba.data());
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
  return this->UpdateOutside(window, mask, property, main, result, tableUploads, problem) &&
    this->UpdateGradient(window, mask, property, tableUploads, problem);
}

//------------------------------------------------------------------------------
bool vtkMedVisMaskTexture::UpdateOutside(vtkOpenGLRenderWindow* window,
  const medvis::MaskSetUp& mask, vtkVolumeProperty* property, const medvis::Classification& main,
  int tableResult, vtkIdType& tableUploads, std::string& problem)
{
  if (!mask.Outside)
  {
    // Not kept up to date meanwhile: rebuilt when next needed.
    this->Outside.Invalidate();
    this->OutsideOpacity[0] = this->OutsideOpacity[1] = 0.f;
    return true;
  }
  // The rows' end entries and the mapper's overrides: rebuilt with the table, or when an
  // override changes (a window alone changes neither).
  vtkMedVisRaycastMapper* m = mask.Mapper;
  vtkMedVisLookupTexture::Key key;
  key.Variant = mask.Rows;
  key.Values = { m->GetUseBelowWindowColor() ? 1.0 : 0.0, m->GetUseAboveWindowColor() ? 1.0 : 0.0,
    m->GetUseBelowWindowOpacity() ? 1.0 : 0.0, m->GetUseAboveWindowOpacity() ? 1.0 : 0.0,
    m->GetBelowWindowOpacity(), m->GetAboveWindowOpacity() };
  for (int k = 0; k < 3; ++k)
  {
    key.Values.push_back(m->GetBelowWindowColor()[k]);
    key.Values.push_back(m->GetAboveWindowColor()[k]);
  }
  std::vector<float> outside;
  const vtkMedVisLookupTexture::Result result = this->Outside.Update(
    window, key,
    [&](vtkMedVisLookupTexture::Texels& t)
    {
      outside.resize(static_cast<size_t>(mask.Rows) * 8);
      medvis::SampleLabelOutside(
        property, main, mask, this->Rows.data(), TableSize, outside.data());
      t = { 2, mask.Rows, 4, {}, outside.data() };
    },
    tableResult == vtkMedVisLookupTexture::Uploaded);
  if (result == vtkMedVisLookupTexture::Failed)
  {
    problem = "Uploading the label rows' values outside the window failed.";
    return false;
  }
  if (result == vtkMedVisLookupTexture::Uploaded)
  {
    ++tableUploads;
    this->OutsideOpacity[0] = this->OutsideOpacity[1] = 0.f;
    for (int row = 1; row < mask.Rows; ++row)
    {
      this->OutsideOpacity[0] = std::max(this->OutsideOpacity[0], outside[row * 8 + 3]);
      this->OutsideOpacity[1] = std::max(this->OutsideOpacity[1], outside[row * 8 + 7]);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisMaskTexture::UpdateGradient(vtkOpenGLRenderWindow* window,
  const medvis::MaskSetUp& mask, vtkVolumeProperty* property, vtkIdType& tableUploads,
  std::string& problem)
{
  if (!mask.GradientOpacity)
  {
    return true;
  }
  // Rebuilt when a label's or the property's gradient-opacity function changes; the window
  // only changes the uniform that scales |g| (zero uploads).
  vtkMedVisLookupTexture::Key key;
  key.Variant = mask.Rows;
  key.Values = { mask.PropertyGradientOpacity ? 1.0 : 0.0 };
  for (int label = 0; label < mask.Rows; ++label)
  {
    key.Sources.push_back(medvis::LabelGradientOpacity(property, mask, label));
  }
  std::vector<float> values;
  const vtkMedVisLookupTexture::Result result = this->Gradient.Update(window, key,
    [&](vtkMedVisLookupTexture::Texels& t)
    {
      const int width = medvis::raycast::GradientTableSize;
      const double domain = medvis::LabelGradientDomain(property, mask);
      values.resize(static_cast<size_t>(mask.Rows) * width);
      medvis::SampleLabelGradientTable(property, mask, width, domain, values.data());
      this->Gradient.Domain[1] = domain;
      t = { width, mask.Rows, 1, {}, values.data() };
    });
  if (result == vtkMedVisLookupTexture::Failed)
  {
    problem = "Uploading the label gradient-opacity table failed.";
    return false;
  }
  tableUploads += result == vtkMedVisLookupTexture::Uploaded ? 1 : 0;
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
  this->Outside.ReleaseGraphicsResources(window);
  this->Gradient.ReleaseGraphicsResources(window);
  this->Disable();
}

vtkIdType vtkMedVisMaskTexture::GetGPUMemoryBytes() const
{
  return this->Bytes + this->Table.GetGPUMemoryBytes() + this->Outside.GetGPUMemoryBytes() +
    this->Gradient.GetGPUMemoryBytes();
}

int vtkMedVisMaskTexture::GetNumberOfGraphicsResources() const
{
  return (this->Texture && this->Texture->GetHandle() ? 1 : 0) +
    this->Table.GetNumberOfGraphicsResources() + this->Outside.GetNumberOfGraphicsResources() +
    this->Gradient.GetNumberOfGraphicsResources();
}
