#include "Private/vtkMedVisVolumeTexture.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkDataArray.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <sstream>
#include <vector>

namespace medvis
{
bool TextureEncoding::IsFloat() const
{
  return this->InternalFormat == GL_R32F;
}

// Signed integers go in as unsigned normalised textures shifted by 2^(bits-1): exact for
// every value, including -32768 (an SNORM texture would clamp it to -32767), and linear
// filtering stays linear in the data value.
bool ChooseEncoding(int scalarType, TextureEncoding& enc)
{
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
      enc = { VTK_UNSIGNED_CHAR, GL_R8, 255.0, 0.0, 1, false, false };
      return true;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      enc = { VTK_UNSIGNED_CHAR, GL_R8, 255.0, -128.0, 1, true, false };
      return true;
    case VTK_UNSIGNED_SHORT:
      enc = { VTK_UNSIGNED_SHORT, GL_R16, 65535.0, 0.0, 2, false, false };
      return true;
    case VTK_SHORT:
      enc = { VTK_UNSIGNED_SHORT, GL_R16, 65535.0, -32768.0, 2, true, false };
      return true;
    case VTK_FLOAT:
      enc = { VTK_FLOAT, GL_R32F, 1.0, 0.0, 4, false, false };
      return true;
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
    case VTK_DOUBLE:
      enc = { VTK_FLOAT, GL_R32F, 1.0, 0.0, 4, true, true };
      return true;
    default:
      return false;
  }
}

// The internal format of `components` channels of the one-channel format `red` (the encoding is
// per channel: multi-component data keeps every component in the scalar's native precision).
unsigned int ChannelsFormat(unsigned int red, int components)
{
  static const GLenum r8[4] = { GL_R8, GL_RG8, GL_RGB8, GL_RGBA8 };
  static const GLenum r16[4] = { GL_R16, GL_RG16, GL_RGB16, GL_RGBA16 };
  static const GLenum r32f[4] = { GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F };
  const int c = std::min(4, std::max(1, components)) - 1;
  return red == GL_R8 ? r8[c] : (red == GL_R16 ? r16[c] : r32f[c]);
}

unsigned int ChannelsPixelFormat(int components)
{
  static const GLenum formats[4] = { GL_RED, GL_RG, GL_RGB, GL_RGBA };
  return formats[std::min(4, std::max(1, components)) - 1];
}
}

namespace
{
using medvis::ChannelsFormat;
using medvis::ChannelsPixelFormat;

// Converts voxels [begin, end) of `array` into `out` following `enc` (all components,
// interleaved as the array holds them).
void ConvertVoxels(vtkDataArray* array, const medvis::TextureEncoding& enc, vtkIdType begin,
  vtkIdType end, std::vector<unsigned char>& out)
{
  const vtkIdType count = (end - begin) * array->GetNumberOfComponents();
  out.resize(static_cast<size_t>(count * enc.BytesPerVoxel));
  medvis::ConvertVoxels(array, enc, begin, end, out.data());
}
}

namespace medvis
{
void ConvertVoxels(vtkDataArray* array, const TextureEncoding& enc, vtkIdType begin, vtkIdType end,
  unsigned char* out)
{
  const int components = array->GetNumberOfComponents();
  begin *= components;
  end *= components;
  const vtkIdType count = end - begin;
  const int type = array->GetDataType();
  if (type == VTK_SHORT)
  {
    const short* src = static_cast<const short*>(array->GetVoidPointer(0)) + begin;
    unsigned short* dst = reinterpret_cast<unsigned short*>(out);
    for (vtkIdType i = 0; i < count; ++i)
    {
      dst[i] = static_cast<unsigned short>(static_cast<int>(src[i]) + 32768);
    }
  }
  else if (type == VTK_CHAR || type == VTK_SIGNED_CHAR)
  {
    const signed char* src = static_cast<const signed char*>(array->GetVoidPointer(0)) + begin;
    unsigned char* dst = out;
    for (vtkIdType i = 0; i < count; ++i)
    {
      dst[i] = static_cast<unsigned char>(static_cast<int>(src[i]) + 128);
    }
  }
  else
  {
    float* dst = reinterpret_cast<float*>(out);
    for (vtkIdType i = 0; i < count; ++i)
    {
      const vtkIdType v = begin + i;
      dst[i] =
        static_cast<float>(array->GetComponent(v / components, static_cast<int>(v % components)));
    }
  }
}
}

//------------------------------------------------------------------------------
bool vtkMedVisVolumeTexture::NeedsUpload(
  vtkDataArray* scalars, const int dims[3], const medvis::TextureEncoding& encoding) const
{
  return !this->Texture || !this->Texture->GetHandle() || this->Scalars != scalars ||
    scalars->GetMTime() > this->BuildTime.GetMTime() || this->Dims[0] != dims[0] ||
    this->Dims[1] != dims[1] || this->Dims[2] != dims[2] ||
    this->Encoding.InternalFormat != encoding.InternalFormat ||
    this->Encoding.Offset != encoding.Offset ||
    this->Components != scalars->GetNumberOfComponents();
}

//------------------------------------------------------------------------------
vtkMedVisVolumeTexture::Result vtkMedVisVolumeTexture::Update(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const int dims[3], const medvis::TextureEncoding& encoding,
  int interpolation, std::string& error)
{
  Result result = Unchanged;
  if (this->NeedsUpload(scalars, dims, encoding))
  {
    if (this->Texture)
    {
      this->Texture->ReleaseGraphicsResources(window);
    }
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(window);
    const int components = scalars->GetNumberOfComponents();
    this->Texture->SetInternalFormat(ChannelsFormat(encoding.InternalFormat, components));
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
    bool ok = false;
    if (!encoding.Converted)
    {
      ok = this->Texture->Create3DFromRaw(
        dims[0], dims[1], dims[2], components, encoding.UploadType, scalars->GetVoidPointer(0));
    }
    else
    {
      // Allocate, then convert and upload slab by slab: the CPU copy never exceeds a slab.
      ok = this->Texture->Create3DFromRaw(
        dims[0], dims[1], dims[2], components, encoding.UploadType, nullptr);
      if (ok)
      {
        this->Texture->Bind();
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        const vtkIdType sliceVoxels = static_cast<vtkIdType>(dims[0]) * dims[1];
        const int slabSlices = static_cast<int>(std::max<vtkIdType>(1, (1 << 22) / sliceVoxels));
        std::vector<unsigned char> buffer;
        const GLenum glType = encoding.UploadType == VTK_UNSIGNED_CHAR
          ? GL_UNSIGNED_BYTE
          : (encoding.UploadType == VTK_UNSIGNED_SHORT ? GL_UNSIGNED_SHORT : GL_FLOAT);
        for (int z = 0; z < dims[2]; z += slabSlices)
        {
          const int n = std::min(slabSlices, dims[2] - z);
          ConvertVoxels(scalars, encoding, z * sliceVoxels, (z + n) * sliceVoxels, buffer);
          glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, dims[0], dims[1], n,
            ChannelsPixelFormat(components), glType, buffer.data());
        }
        this->Texture->Deactivate();
      }
    }
    const vtkIdType bytes =
      static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2] * encoding.BytesPerVoxel * components;
    const GLenum uploadError = glGetError();
    if (!ok || uploadError != GL_NO_ERROR)
    {
      std::ostringstream msg;
      msg << "Uploading the " << dims[0] << "x" << dims[1] << "x" << dims[2] << " volume texture ("
          << bytes << " bytes) failed"
          << (uploadError == GL_OUT_OF_MEMORY ? ": out of GPU memory." : ".");
      error = msg.str();
      this->Texture->ReleaseGraphicsResources(window);
      this->Texture = nullptr;
      this->Bytes = 0;
      vtkOpenGLClearErrorMacro();
      return Failed;
    }
    this->Encoding = encoding;
    this->Scalars = scalars;
    this->Components = components;
    this->BuildTime.Modified();
    std::copy(dims, dims + 3, this->Dims);
    this->Interpolation = -1;
    this->Bytes = bytes;
    result = Uploaded;
  }
  // Interpolation is sampler state: switching it costs no upload.
  if (interpolation != this->Interpolation)
  {
    const int filter = interpolation == VTK_NEAREST_INTERPOLATION ? vtkTextureObject::Nearest
                                                                  : vtkTextureObject::Linear;
    this->Texture->SetMinificationFilter(filter);
    this->Texture->SetMagnificationFilter(filter);
    this->Interpolation = interpolation;
  }
  return result;
}

//------------------------------------------------------------------------------
void vtkMedVisVolumeTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->Texture = nullptr;
  this->Scalars = nullptr;
  this->Interpolation = -1;
  this->Bytes = 0;
}

int vtkMedVisVolumeTexture::GetNumberOfGraphicsResources() const
{
  return this->Texture && this->Texture->GetHandle() ? 1 : 0;
}
