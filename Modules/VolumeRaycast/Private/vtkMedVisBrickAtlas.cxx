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
  if (!PlanSlots(count, slot, maxTexture, out.Slots))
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
  out.Bytes = static_cast<vtkIdType>(out.Slots[0]) * out.Slots[1] * out.Slots[2] * slot[0] *
    slot[1] * slot[2] * bytesPerVoxel;
  return true;
}

bool PlanSlots(vtkIdType count, const int slot[3], int maxTexture, int grid[3])
{
  const vtkIdType perAxis[3] = { maxTexture / slot[0], maxTexture / slot[1], maxTexture / slot[2] };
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
        grid[0] = static_cast<int>(sx);
        grid[1] = static_cast<int>(sy);
        grid[2] = static_cast<int>(sz);
      }
    }
  }
  return best != std::numeric_limits<vtkIdType>::max();
}
}

//------------------------------------------------------------------------------
namespace
{
// Level `s` of the scalars (vtkMedVisBrickAtlas.h, AtlasLayout::Level): per block of s^3 fine
// voxels (fewer at the high faces) the min or the max, whichever lies further from the mean;
// each of the `nc` interleaved components on its own.
template <typename T>
void DownsampleMinMax(const T* in, const int d[3], int s, const int c[3], int nc, T* out)
{
  for (int z = 0; z < c[2]; ++z)
    for (int y = 0; y < c[1]; ++y)
      for (int x = 0; x < c[0]; ++x)
        for (int comp = 0; comp < nc; ++comp)
        {
          T lo = T(), hi = T();
          double sum = 0.0;
          int count = 0;
          for (int k = z * s; k < std::min(z * s + s, d[2]); ++k)
            for (int j = y * s; j < std::min(y * s + s, d[1]); ++j)
            {
              const T* row = in + (static_cast<vtkIdType>(k) * d[1] + j) * d[0] * nc + comp;
              for (int i = x * s; i < std::min(x * s + s, d[0]); ++i)
              {
                const T v = row[static_cast<vtkIdType>(i) * nc];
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

// The range of each brick's slot (core and high neighbour, clamped at the faces: exactly the
// texels FillBrick writes), component 0 of `nc`, NaN ignored (all NaN: lo > hi).
template <typename T>
void BrickRanges(
  const T* in, const int d[3], int nc, const medvis::AtlasLayout& layout, double* out)
{
  const int* n = layout.BrickDims;
  for (vtkIdType k = 0; k < layout.BrickCount(); ++k)
  {
    const int b[3] = { static_cast<int>(k % layout.Bricks[0]),
      static_cast<int>((k / layout.Bricks[0]) % layout.Bricks[1]),
      static_cast<int>(k / (static_cast<vtkIdType>(layout.Bricks[0]) * layout.Bricks[1])) };
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int z = b[2] * n[2]; z <= std::min(b[2] * n[2] + n[2], d[2] - 1); ++z)
      for (int y = b[1] * n[1]; y <= std::min(b[1] * n[1] + n[1], d[1] - 1); ++y)
      {
        const T* row = in + (static_cast<vtkIdType>(z) * d[1] + y) * d[0] * nc;
        for (int x = b[0] * n[0]; x <= std::min(b[0] * n[0] + n[0], d[0] - 1); ++x)
        {
          const double v = static_cast<double>(row[static_cast<vtkIdType>(x) * nc]);
          lo = v < lo ? v : lo; // NaN compares false: ignored
          hi = v > hi ? v : hi;
        }
      }
    out[2 * k] = lo;
    out[2 * k + 1] = hi;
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
    this->Components != scalars->GetNumberOfComponents() ||
    !std::equal(layout.Slots, layout.Slots + 3, this->Layout.Slots) ||
    !std::equal(layout.BrickDims, layout.BrickDims + 3, this->Layout.BrickDims) ||
    layout.Level != this->Layout.Level;
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickAtlas::Prepare(vtkWindow* window, vtkDataArray* scalars, const int dims[3],
  const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout)
{
  const bool changed = this->NeedsUpload(scalars, dims, encoding, layout);
  if (changed)
  {
    this->ReleaseGraphicsResources(window);
    const int components = scalars->GetNumberOfComponents();
    // A coarser level: downsampled on the CPU (1/s^3 of the voxels), then bricked as usual.
    this->Level = nullptr;
    if (layout.Level > 1)
    {
      this->Level = vtkSmartPointer<vtkDataArray>::Take(scalars->NewInstance());
      this->Level->SetNumberOfComponents(components);
      this->Level->SetNumberOfTuples(
        static_cast<vtkIdType>(layout.LevelDims[0]) * layout.LevelDims[1] * layout.LevelDims[2]);
      switch (scalars->GetDataType())
      {
        vtkTemplateMacro(DownsampleMinMax(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
          dims, layout.Level, layout.LevelDims, components,
          static_cast<VTK_TT*>(this->Level->GetVoidPointer(0))));
      }
    }
    this->Encoding = encoding;
    this->Layout = layout;
    this->Scalars = scalars;
    this->Components = components;
    this->BuildTime.Modified();
    std::copy(dims, dims + 3, this->Dims);
    std::copy(layout.Level > 1 ? layout.LevelDims : dims,
      (layout.Level > 1 ? layout.LevelDims : dims) + 3, this->SourceDims);
  }
  this->Source = this->Level ? this->Level.Get() : scalars;
  if (changed)
  {
    // The range of each brick's slot (core and high neighbour, clamped at the faces: exactly the
    // texels FillBrick writes), component 0, NaN ignored.
    const vtkIdType count = layout.BrickCount();
    this->Ranges.assign(static_cast<size_t>(2 * count), 0.0);
    this->SlotOf.assign(static_cast<size_t>(count), -1);
    switch (this->Source->GetDataType())
    {
      vtkTemplateMacro(BrickRanges(static_cast<const VTK_TT*>(this->Source->GetVoidPointer(0)),
        this->SourceDims, this->Components, layout, this->Ranges.data()));
    }
  }
  return changed;
}

//------------------------------------------------------------------------------
// Brick k into one CPU buffer of (N+1)^3 voxels: rows copied (or converted, for the encodings
// that rewrite values) from the source, indices beyond the volume clamped to its last voxel
// (what CLAMP_TO_EDGE returns there).
void vtkMedVisBrickAtlas::FillBrick(vtkIdType k, std::vector<unsigned char>& brick) const
{
  const medvis::AtlasLayout& layout = this->Layout;
  const int* n = layout.BrickDims;
  const int* dims = this->SourceDims;
  const int s[3] = { n[0] + 1, n[1] + 1, n[2] + 1 };
  const int bpv = this->Encoding.BytesPerVoxel * this->Components; // every component, interleaved
  brick.resize(static_cast<size_t>(s[0]) * s[1] * s[2] * bpv);
  const unsigned char* raw = static_cast<const unsigned char*>(this->Source->GetVoidPointer(0));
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
      if (!this->Encoding.Converted)
      {
        std::memcpy(dst, raw + start * bpv, static_cast<size_t>(inRow) * bpv);
      }
      else
      {
        medvis::ConvertVoxels(this->Source, this->Encoding, start, start + inRow, dst);
      }
      for (int x = inRow; x < s[0]; ++x)
      {
        std::memcpy(dst + static_cast<size_t>(x) * bpv, dst + static_cast<size_t>(inRow - 1) * bpv,
          static_cast<size_t>(bpv));
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkMedVisBrickAtlas::SlotOrigin(vtkIdType slot, const int grid[3], int origin[3]) const
{
  const int* n = this->Layout.BrickDims;
  origin[0] = static_cast<int>(slot % grid[0]) * (n[0] + 1);
  origin[1] = static_cast<int>((slot / grid[0]) % grid[1]) * (n[1] + 1);
  origin[2] = static_cast<int>(slot / (static_cast<vtkIdType>(grid[0]) * grid[1])) * (n[2] + 1);
}

//------------------------------------------------------------------------------
// An atlas texture of at least `capacity` slots: the layout's slot grid across x and y (the
// layout's texture width and height, so that atlas positions round as with every brick
// resident), and as many z layers of slots as the capacity needs (at most the layout's). The
// slots resident so far are copied over on the GPU (glCopyImageSubData, GL 4.3), or, without it,
// uploaded again (counted).
bool vtkMedVisBrickAtlas::Allocate(vtkOpenGLRenderWindow* window, vtkIdType capacity)
{
  const int* n = this->Layout.BrickDims;
  const int slot[3] = { n[0] + 1, n[1] + 1, n[2] + 1 };
  // The layout's slot grid across (x, y), only as many z layers as the capacity needs.
  const int* full = this->Layout.Slots;
  const vtkIdType layer = static_cast<vtkIdType>(full[0]) * full[1];
  int grid[3] = { full[0], full[1],
    static_cast<int>(std::min<vtkIdType>(full[2], (capacity + layer - 1) / layer)) };
  capacity = layer * grid[2];
  auto atlas = vtkSmartPointer<vtkTextureObject>::New();
  atlas->SetContext(window);
  atlas->SetInternalFormat(medvis::ChannelsFormat(this->Encoding.InternalFormat, this->Components));
  atlas->SetWrapS(vtkTextureObject::ClampToEdge);
  atlas->SetWrapT(vtkTextureObject::ClampToEdge);
  atlas->SetWrapR(vtkTextureObject::ClampToEdge);
  if (!atlas->Create3DFromRaw(grid[0] * slot[0], grid[1] * slot[1], grid[2] * slot[2],
        this->Components, this->Encoding.UploadType, nullptr) ||
    glGetError() != GL_NO_ERROR)
  {
    atlas->ReleaseGraphicsResources(window);
    return false;
  }
  const bool copies = this->Atlas && (MEDVIS_GL_HAS_VERSION_4_3 || MEDVIS_GL_HAS_ARB_copy_image);
  std::vector<unsigned char> brick;
  for (vtkIdType k = 0; k < static_cast<vtkIdType>(this->SlotOf.size()); ++k)
  {
    const vtkIdType j = this->SlotOf[k];
    if (j < 0)
    {
      continue;
    }
    int from[3], to[3];
    this->SlotOrigin(j, this->SlotGrid, from);
    this->SlotOrigin(j, grid, to);
    if (copies)
    {
      glCopyImageSubData(this->Atlas->GetHandle(), GL_TEXTURE_3D, 0, from[0], from[1], from[2],
        atlas->GetHandle(), GL_TEXTURE_3D, 0, to[0], to[1], to[2], slot[0], slot[1], slot[2]);
    }
    else
    {
      this->SlotOf[k] = -1; // uploaded again by Update
      --this->Resident;
    }
  }
  if (this->Atlas)
  {
    this->Atlas->ReleaseGraphicsResources(window);
  }
  this->Atlas = atlas;
  this->Interpolation = -1;
  this->Capacity = capacity;
  std::copy(grid, grid + 3, this->SlotGrid);
  return glGetError() == GL_NO_ERROR;
}

//------------------------------------------------------------------------------
vtkMedVisBrickAtlas::Result vtkMedVisBrickAtlas::Update(vtkOpenGLRenderWindow* window,
  const std::vector<unsigned char>& wanted, bool everySlot, int interpolation, std::string& error)
{
  const medvis::AtlasLayout& layout = this->Layout;
  const vtkIdType count = layout.BrickCount();
  this->LastUploaded = 0;
  std::vector<vtkIdType> missing;
  for (vtkIdType k = 0; k < count; ++k)
  {
    if ((wanted.empty() || wanted[k]) && this->SlotOf[k] < 0)
    {
      missing.push_back(k);
    }
  }
  Result result = Unchanged;
  const vtkIdType layer = static_cast<vtkIdType>(layout.Slots[0]) * layout.Slots[1];
  const bool tooSmall = everySlot && this->Capacity < layer * layout.Slots[2];
  if (!missing.empty() || !this->Atlas || tooSmall)
  {
    const int* ad = layout.AtlasDims;
    bool ok = true;
    const vtkIdType needed = this->Resident + static_cast<vtkIdType>(missing.size());
    if (!this->Atlas || needed > this->Capacity || tooSmall)
    {
      // Whole z layers of slots (Allocate), never beyond every brick (the layout's atlas, which
      // the request held to the budget); at least one slot.
      const vtkIdType capacity =
        everySlot ? count : std::max<vtkIdType>(1, std::min(count, needed));
      ok = this->Allocate(window, capacity);
      // Without a GPU copy the resident bricks went back to the missing ones.
      for (vtkIdType k = 0; ok && k < count && this->Resident == 0 && needed > 0; ++k)
      {
        if ((wanted.empty() || wanted[k]) && this->SlotOf[k] < 0 &&
          std::find(missing.begin(), missing.end(), k) == missing.end())
        {
          missing.push_back(k);
        }
      }
    }
    std::vector<unsigned char> brick;
    const GLenum glType = this->Encoding.UploadType == VTK_UNSIGNED_CHAR
      ? GL_UNSIGNED_BYTE
      : (this->Encoding.UploadType == VTK_UNSIGNED_SHORT ? GL_UNSIGNED_SHORT : GL_FLOAT);
    const int* n = layout.BrickDims;
    if (ok)
    {
      this->Atlas->Bind();
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      for (const vtkIdType k : missing)
      {
        const vtkIdType j = this->Resident++;
        this->SlotOf[k] = j;
        int origin[3];
        this->SlotOrigin(j, this->SlotGrid, origin);
        this->FillBrick(k, brick);
        glTexSubImage3D(GL_TEXTURE_3D, 0, origin[0], origin[1], origin[2], n[0] + 1, n[1] + 1,
          n[2] + 1, medvis::ChannelsPixelFormat(this->Components), glType, brick.data());
        ++this->LastUploaded;
      }
      this->Atlas->Deactivate();
      // The page table: a resident brick's slot origin; a brick not resident x = -1 and w = its
      // minimum as the texture would return it (sample = (value - Offset) / Scale).
      this->Pages.assign(static_cast<size_t>(count) * 4, 0.f);
      for (vtkIdType k = 0; k < count; ++k)
      {
        float* page = this->Pages.data() + 4 * k;
        if (this->SlotOf[k] >= 0)
        {
          int origin[3];
          this->SlotOrigin(this->SlotOf[k], this->SlotGrid, origin);
          page[0] = static_cast<float>(origin[0]);
          page[1] = static_cast<float>(origin[1]);
          page[2] = static_cast<float>(origin[2]);
        }
        else
        {
          // (A brick of only NaN, float data: NaN, transparent as its samples are.)
          const double lo = this->Ranges[2 * k] <= this->Ranges[2 * k + 1]
            ? this->Ranges[2 * k]
            : std::numeric_limits<double>::quiet_NaN();
          page[0] = -1.f;
          page[3] = static_cast<float>((lo - this->Encoding.Offset) / this->Encoding.Scale);
        }
      }
      if (this->PageTable)
      {
        this->PageTable->ReleaseGraphicsResources(window);
      }
      this->PageTable = vtkSmartPointer<vtkTextureObject>::New();
      this->PageTable->SetContext(window);
      this->PageTable->SetInternalFormat(GL_RGBA32F);
      this->PageTable->SetMinificationFilter(vtkTextureObject::Nearest);
      this->PageTable->SetMagnificationFilter(vtkTextureObject::Nearest);
      ok = this->PageTable->Create3DFromRaw(
        layout.Bricks[0], layout.Bricks[1], layout.Bricks[2], 4, VTK_FLOAT, this->Pages.data());
    }
    const GLenum uploadError = glGetError();
    if (!ok || uploadError != GL_NO_ERROR)
    {
      std::ostringstream msg;
      msg << "Uploading the " << this->Dims[0] << "x" << this->Dims[1] << "x" << this->Dims[2]
          << " volume as " << count << " bricks into a " << ad[0] << "x" << ad[1] << "x" << ad[2]
          << " atlas (" << layout.Bytes << " bytes) failed"
          << (uploadError == GL_OUT_OF_MEMORY ? ": out of GPU memory." : ".");
      error = msg.str();
      this->ReleaseGraphicsResources(window);
      vtkOpenGLClearErrorMacro();
      return Failed;
    }
    const int* slot = n;
    this->Bytes = this->Capacity * (slot[0] + 1) * (slot[1] + 1) * (slot[2] + 1) *
        this->Encoding.BytesPerVoxel * this->Components +
      count * 16;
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
void vtkMedVisBrickAtlas::FreeTextures(vtkWindow* window)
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
  this->Interpolation = -1;
  this->Bytes = 0;
  this->Capacity = 0;
  this->Resident = 0;
  std::fill(this->SlotOf.begin(), this->SlotOf.end(), -1);
}

void vtkMedVisBrickAtlas::ReleaseGraphicsResources(vtkWindow* window)
{
  this->FreeTextures(window);
  this->Scalars = nullptr; // Prepare starts over
  this->Source = nullptr;
  this->Level = nullptr;
}

int vtkMedVisBrickAtlas::GetNumberOfGraphicsResources() const
{
  return (this->Atlas && this->Atlas->GetHandle() ? 1 : 0) +
    (this->PageTable && this->PageTable->GetHandle() ? 1 : 0);
}
