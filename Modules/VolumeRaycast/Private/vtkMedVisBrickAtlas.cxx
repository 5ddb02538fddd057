#include "Private/vtkMedVisBrickAtlas.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkDataArray.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

namespace medvis
{
bool PlanAtlas(const int dims[3], int brickSize, int maxTexture, int bytesPerVoxel,
  AtlasLayout& out, std::string& problem)
{
  out = AtlasLayout();
  out.BrickSize = brickSize;
  int slot[3];
  for (int a = 0; a < 3; ++a)
  {
    out.BrickDims[a] = std::min(brickSize, dims[a]);
    slot[a] = out.BrickDims[a] + 1; // the core and its high neighbour
  }
  if (brickSize < 1 || std::max({ slot[0], slot[1], slot[2] }) > maxTexture)
  {
    std::ostringstream msg;
    msg << "A brick of " << brickSize << " voxels per axis (" << brickSize + 1
        << " texels with its overlap) does not fit GL_MAX_3D_TEXTURE_SIZE = " << maxTexture << ".";
    problem = msg.str();
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    out.Bricks[a] = (dims[a] + out.BrickDims[a] - 1) / out.BrickDims[a];
  }
  const vtkIdType count = out.BrickCount();
  const vtkIdType perAxis[3] = { maxTexture / slot[0], maxTexture / slot[1], maxTexture / slot[2] };
  // The slot grid of fewest slots that holds every brick, each side within the GL limit (the
  // most cubic of equals: the smallest largest side).
  vtkIdType best = std::numeric_limits<vtkIdType>::max();
  vtkIdType bestSide = best;
  for (vtkIdType sx = 1; sx <= std::min(perAxis[0], count); ++sx)
  {
    for (vtkIdType sy = 1; sy <= std::min(perAxis[1], (count + sx - 1) / sx); ++sy)
    {
      const vtkIdType sz = (count + sx * sy - 1) / (sx * sy);
      const vtkIdType slots = sx * sy * sz;
      const vtkIdType side = std::max({ sx * slot[0], sy * slot[1], sz * slot[2] });
      if (sz <= perAxis[2] && (slots < best || (slots == best && side < bestSide)))
      {
        best = slots;
        bestSide = side;
        out.Slots[0] = static_cast<int>(sx);
        out.Slots[1] = static_cast<int>(sy);
        out.Slots[2] = static_cast<int>(sz);
      }
    }
  }
  if (best == std::numeric_limits<vtkIdType>::max())
  {
    std::ostringstream msg;
    msg << "The volume (" << dims[0] << "x" << dims[1] << "x" << dims[2] << ") needs " << count
        << " bricks of " << brickSize << "^3 voxels, more than the "
        << perAxis[0] * perAxis[1] * perAxis[2]
        << " slots of one atlas within GL_MAX_3D_TEXTURE_SIZE = " << maxTexture << ".";
    problem = msg.str();
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    out.AtlasDims[a] = out.Slots[a] * slot[a];
  }
  out.Bytes = best * slot[0] * slot[1] * slot[2] * bytesPerVoxel;
  return true;
}
}

//------------------------------------------------------------------------------
namespace
{
// Level `s` of the scalars (vtkMedVisBrickAtlas.h, AtlasLayout::Level): per block of s^3 fine
// voxels (fewer at the high faces) the min or the max, whichever lies further from the mean.
template <typename T>
void DownsampleMinMax(const T* in, const int d[3], int s, const int c[3], T* out)
{
  for (int z = 0; z < c[2]; ++z)
    for (int y = 0; y < c[1]; ++y)
      for (int x = 0; x < c[0]; ++x)
      {
        T lo = T(), hi = T();
        double sum = 0.0;
        int count = 0;
        for (int k = z * s; k < std::min(z * s + s, d[2]); ++k)
          for (int j = y * s; j < std::min(y * s + s, d[1]); ++j)
          {
            const T* row = in + (static_cast<vtkIdType>(k) * d[1] + j) * d[0];
            for (int i = x * s; i < std::min(x * s + s, d[0]); ++i)
            {
              const T v = row[i];
              lo = count == 0 || v < lo ? v : lo;
              hi = count == 0 || v > hi ? v : hi;
              sum += static_cast<double>(v);
              ++count;
            }
          }
        const double mean = sum / count;
        *out++ = static_cast<double>(hi) - mean > mean - static_cast<double>(lo) ? hi : lo;
      }
}
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickAtlas::NeedsUpload(vtkDataArray* scalars, const int dims[3],
  const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout) const
{
  return !this->Atlas || !this->Atlas->GetHandle() || !this->PageTable ||
    this->Scalars != scalars || scalars->GetMTime() > this->BuildTime.GetMTime() ||
    this->Dims[0] != dims[0] || this->Dims[1] != dims[1] || this->Dims[2] != dims[2] ||
    this->Encoding.InternalFormat != encoding.InternalFormat ||
    this->Encoding.Offset != encoding.Offset || this->Layout.BrickSize != layout.BrickSize ||
    !std::equal(layout.Slots, layout.Slots + 3, this->Layout.Slots) ||
    !std::equal(layout.BrickDims, layout.BrickDims + 3, this->Layout.BrickDims) ||
    layout.Level != this->Layout.Level;
}

//------------------------------------------------------------------------------
// Every brick through one CPU buffer of (N+1)^3 voxels: rows copied (or converted, for the
// encodings that rewrite values) from the scalars, indices beyond the volume clamped to its last
// voxel (what CLAMP_TO_EDGE returns there), then one glTexSubImage3D into the brick's slot; the
// unused slots get zeros (so that no texel of the atlas is undefined).
bool vtkMedVisBrickAtlas::Upload(vtkDataArray* scalars, const int dims[3],
  const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout)
{
  const int* n = layout.BrickDims;
  const int s[3] = { n[0] + 1, n[1] + 1, n[2] + 1 };
  const int bpv = encoding.BytesPerVoxel;
  std::vector<unsigned char> brick(static_cast<size_t>(s[0]) * s[1] * s[2] * bpv);
  const GLenum glType = encoding.UploadType == VTK_UNSIGNED_CHAR
    ? GL_UNSIGNED_BYTE
    : (encoding.UploadType == VTK_UNSIGNED_SHORT ? GL_UNSIGNED_SHORT : GL_FLOAT);
  const unsigned char* raw = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
  const vtkIdType count = layout.BrickCount();
  std::vector<float> pages(static_cast<size_t>(count) * 4, 0.f);
  this->Atlas->Bind();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const vtkIdType slots =
    static_cast<vtkIdType>(layout.Slots[0]) * layout.Slots[1] * layout.Slots[2];
  for (vtkIdType k = 0; k < slots; ++k)
  {
    const int origin[3] = { static_cast<int>(k % layout.Slots[0]) * s[0],
      static_cast<int>((k / layout.Slots[0]) % layout.Slots[1]) * s[1],
      static_cast<int>(k / (static_cast<vtkIdType>(layout.Slots[0]) * layout.Slots[1])) * s[2] };
    if (k == count)
    {
      std::fill(brick.begin(), brick.end(), static_cast<unsigned char>(0));
    }
    if (k < count)
    {
      const int b[3] = { static_cast<int>(k % layout.Bricks[0]),
        static_cast<int>((k / layout.Bricks[0]) % layout.Bricks[1]),
        static_cast<int>(k / (static_cast<vtkIdType>(layout.Bricks[0]) * layout.Bricks[1])) };
      const int x0 = b[0] * n[0];
      const int inRow = std::min(s[0], dims[0] - x0);
      for (int z = 0; z < s[2]; ++z)
      {
        const vtkIdType vz = std::min(b[2] * n[2] + z, dims[2] - 1);
        for (int y = 0; y < s[1]; ++y)
        {
          const vtkIdType vy = std::min(b[1] * n[1] + y, dims[1] - 1);
          const vtkIdType start = (vz * dims[1] + vy) * dims[0] + x0;
          unsigned char* dst = brick.data() + (static_cast<size_t>(z) * s[1] + y) * s[0] * bpv;
          if (!encoding.Converted)
          {
            std::memcpy(dst, raw + start * bpv, static_cast<size_t>(inRow) * bpv);
          }
          else
          {
            medvis::ConvertVoxels(scalars, encoding, start, start + inRow, dst);
          }
          for (int x = inRow; x < s[0]; ++x)
          {
            std::memcpy(dst + static_cast<size_t>(x) * bpv,
              dst + static_cast<size_t>(inRow - 1) * bpv, static_cast<size_t>(bpv));
          }
        }
      }
      float* page = pages.data() + 4 * k;
      page[0] = static_cast<float>(origin[0]);
      page[1] = static_cast<float>(origin[1]);
      page[2] = static_cast<float>(origin[2]);
    }
    glTexSubImage3D(GL_TEXTURE_3D, 0, origin[0], origin[1], origin[2], s[0], s[1], s[2], GL_RED,
      glType, brick.data());
  }
  this->Atlas->Deactivate();
  this->PageTable = vtkSmartPointer<vtkTextureObject>::New();
  this->PageTable->SetContext(this->Atlas->GetContext());
  this->PageTable->SetInternalFormat(GL_RGBA32F);
  this->PageTable->SetMinificationFilter(vtkTextureObject::Nearest);
  this->PageTable->SetMagnificationFilter(vtkTextureObject::Nearest);
  return this->PageTable->Create3DFromRaw(
    layout.Bricks[0], layout.Bricks[1], layout.Bricks[2], 4, VTK_FLOAT, pages.data());
}

//------------------------------------------------------------------------------
vtkMedVisBrickAtlas::Result vtkMedVisBrickAtlas::Update(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const int dims[3], const medvis::TextureEncoding& encoding,
  const medvis::AtlasLayout& layout, int interpolation, std::string& error)
{
  Result result = Unchanged;
  if (this->NeedsUpload(scalars, dims, encoding, layout))
  {
    this->ReleaseGraphicsResources(window);
    this->Atlas = vtkSmartPointer<vtkTextureObject>::New();
    this->Atlas->SetContext(window);
    this->Atlas->SetInternalFormat(encoding.InternalFormat);
    this->Atlas->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Atlas->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Atlas->SetWrapR(vtkTextureObject::ClampToEdge);
    const int* ad = layout.AtlasDims;
    bool ok = this->Atlas->Create3DFromRaw(ad[0], ad[1], ad[2], 1, encoding.UploadType, nullptr);
    // A coarser level: downsampled on the CPU (1/s^3 of the voxels), then bricked as usual.
    vtkSmartPointer<vtkDataArray> level;
    if (ok && layout.Level > 1)
    {
      level = vtkSmartPointer<vtkDataArray>::Take(scalars->NewInstance());
      level->SetNumberOfComponents(1);
      level->SetNumberOfTuples(
        static_cast<vtkIdType>(layout.LevelDims[0]) * layout.LevelDims[1] * layout.LevelDims[2]);
      switch (scalars->GetDataType())
      {
        vtkTemplateMacro(DownsampleMinMax(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
          dims, layout.Level, layout.LevelDims, static_cast<VTK_TT*>(level->GetVoidPointer(0))));
        default:
          ok = false;
      }
    }
    ok = ok && glGetError() == GL_NO_ERROR &&
      this->Upload(level ? level.Get() : scalars, layout.Level > 1 ? layout.LevelDims : dims,
        encoding, layout);
    const vtkIdType pageBytes = layout.BrickCount() * 16;
    const GLenum uploadError = glGetError();
    if (!ok || uploadError != GL_NO_ERROR)
    {
      std::ostringstream msg;
      msg << "Uploading the " << dims[0] << "x" << dims[1] << "x" << dims[2] << " volume as "
          << layout.BrickCount() << " bricks into a " << ad[0] << "x" << ad[1] << "x" << ad[2]
          << " atlas (" << layout.Bytes << " bytes) failed"
          << (uploadError == GL_OUT_OF_MEMORY ? ": out of GPU memory." : ".");
      error = msg.str();
      this->ReleaseGraphicsResources(window);
      vtkOpenGLClearErrorMacro();
      return Failed;
    }
    this->Encoding = encoding;
    this->Layout = layout;
    this->Scalars = scalars;
    this->BuildTime.Modified();
    std::copy(dims, dims + 3, this->Dims);
    this->Interpolation = -1;
    this->Bytes = layout.Bytes + pageBytes;
    result = Uploaded;
  }
  // Interpolation is sampler state: switching it costs no upload.
  if (interpolation != this->Interpolation)
  {
    const int filter = interpolation == VTK_NEAREST_INTERPOLATION ? vtkTextureObject::Nearest
                                                                  : vtkTextureObject::Linear;
    this->Atlas->SetMinificationFilter(filter);
    this->Atlas->SetMagnificationFilter(filter);
    this->Interpolation = interpolation;
  }
  return result;
}

//------------------------------------------------------------------------------
void vtkMedVisBrickAtlas::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Atlas)
  {
    this->Atlas->ReleaseGraphicsResources(window);
  }
  if (this->PageTable)
  {
    this->PageTable->ReleaseGraphicsResources(window);
  }
  this->Atlas = nullptr;
  this->PageTable = nullptr;
  this->Scalars = nullptr;
  this->Interpolation = -1;
  this->Bytes = 0;
}

int vtkMedVisBrickAtlas::GetNumberOfGraphicsResources() const
{
  return (this->Atlas && this->Atlas->GetHandle() ? 1 : 0) +
    (this->PageTable && this->PageTable->GetHandle() ? 1 : 0);
}
