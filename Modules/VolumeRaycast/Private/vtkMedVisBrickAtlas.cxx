#include "Private/vtkMedVisBrickAtlas.h"

#include "Private/vtkMedVisOpenGL.h"
#include "Private/vtkMedVisParallelFor.h"
#include "vtkDataArray.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <type_traits>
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

bool PlanLevels(AtlasLayout& layout, int maxTexture, int bytesPerVoxel, vtkIdType budget,
  vtkIdType maxTextureBytes, int rule, vtkIdType& coarsestBytes)
{
  const int* n = layout.BrickDims;
  const int slot[3] = { n[0] + 1, n[1] + 1, n[2] + 1 };
  const vtkIdType slotBytes = static_cast<vtkIdType>(slot[0]) * slot[1] * slot[2] * bytesPerVoxel;
  const vtkIdType pageBytes = layout.BrickCount() * 16;
  layout.Levels = vtkMedVisBrickAtlas::MaxLevels;
  layout.Rule = rule;
  const vtkIdType coarsest = layout.LevelBrickCount(layout.Levels - 1);
  coarsestBytes = coarsest * slotBytes + pageBytes;
  // The page table is one texel per finest brick: within the GL limit too.
  if (std::max({ layout.Bricks[0], layout.Bricks[1], layout.Bricks[2] }) > maxTexture)
  {
    return false;
  }
  vtkIdType slots = budget > pageBytes ? (budget - pageBytes) / slotBytes : 0;
  slots = std::min(slots, layout.BrickCount()); // (more is never drawn)
  slots = std::min<vtkIdType>(slots,
    static_cast<vtkIdType>(maxTexture / slot[0]) * (maxTexture / slot[1]) * (maxTexture / slot[2]));
  int grid[3] = { 0, 0, 0 };
  // The fewest slots' grid may hold more than asked for: fewer until its bytes fit.
  auto bytes = [&]() { return static_cast<vtkIdType>(grid[0]) * grid[1] * grid[2] * slotBytes; };
  while (slots >= coarsest &&
    (!PlanSlots(slots, slot, maxTexture, grid) || bytes() + pageBytes > budget ||
      bytes() > maxTextureBytes))
  {
    --slots;
  }
  if (slots < coarsest)
  {
    return false;
  }
  std::copy(grid, grid + 3, layout.Slots);
  for (int a = 0; a < 3; ++a)
  {
    layout.AtlasDims[a] = grid[a] * slot[a];
  }
  layout.Bytes = bytes();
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
// The next coarser level of `in` (`d` voxels, `nc` interleaved components): voxel j of an axis
// sits on voxel 2j of the level below (vtkMedVisBrickAtlas.h) and is that voxel (Sample), or the
// maximum or the minimum of voxels 2j - 1, 2j, 2j + 1 along each axis (clamped to the faces, as
// CLAMP_TO_EDGE reads); each component on its own. `c`: ceil((d - 1) / 2) + 1 per axis.
template <typename T>
void Downsample(const T* in, const int d[3], const int c[3], int nc, int rule, T* out)
{
  medvis::ParallelFor(0, c[2],
    [&](vtkIdType z0, vtkIdType z1)
    {
      std::vector<vtkIdType> xs(static_cast<size_t>(3 * c[0]));
      for (int x = 0; x < c[0]; ++x)
      {
        for (int t = 0; t < 3; ++t)
        {
          xs[3 * x + t] = std::min<vtkIdType>(std::max(2 * x - 1 + t, 0), d[0] - 1) * nc;
        }
      }
      for (vtkIdType z = z0; z < z1; ++z)
      {
        for (int y = 0; y < c[1]; ++y)
        {
          // The 9 input rows of output row (z, y); rows[4] is the centre's.
          const T* rows[9];
          for (int k = 0; k < 3; ++k)
          {
            const vtkIdType zk =
              std::min<vtkIdType>(std::max<vtkIdType>(2 * z - 1 + k, 0), d[2] - 1);
            for (int j = 0; j < 3; ++j)
            {
              const vtkIdType yj = std::min<vtkIdType>(std::max(2 * y - 1 + j, 0), d[1] - 1);
              rows[3 * k + j] = in + (zk * d[1] + yj) * d[0] * nc;
            }
          }
          T* o = out + ((z * c[1] + y) * c[0]) * nc;
          for (int x = 0; x < c[0]; ++x)
          {
            const vtkIdType* xi = xs.data() + 3 * x;
            for (int comp = 0; comp < nc; ++comp, ++o)
            {
              T best = rows[4][comp + xi[1]]; // the voxel at 2j itself
              if (rule != medvis::AtlasLayout::Sample)
              {
                const bool max = rule == medvis::AtlasLayout::Maximum;
                for (int r = 0; r < 9; ++r)
                {
                  const T* row = rows[r] + comp;
                  for (int i = 0; i < 3; ++i)
                  {
                    const T v = row[xi[i]];
                    best = (max ? v > best : v < best) ? v : best; // NaN: ignored
                  }
                }
              }
              *o = best;
            }
          }
        }
      }
    });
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
    layout.Levels != this->Layout.Levels || layout.Rule != this->Layout.Rule;
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickAtlas::Prepare(vtkWindow* window, vtkDataArray* scalars, const int dims[3],
  const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout)
{
  const bool changed = this->NeedsUpload(scalars, dims, encoding, layout);
  if (!changed)
  {
    return false;
  }
  this->ReleaseGraphicsResources(window);
  const int components = scalars->GetNumberOfComponents();
  this->Sources[0] = scalars;
  std::copy(dims, dims + 3, this->SourceDims[0]);
  // The coarser levels: each from the one below on the CPU (1/8 of its voxels), then bricked
  // as the finest level is.
  for (int l = 1; l < MaxLevels; ++l)
  {
    this->Coarse[l] = nullptr;
    this->Sources[l] = nullptr;
    if (l >= layout.Levels)
    {
      continue;
    }
    const int* d = this->SourceDims[l - 1];
    int* c = this->SourceDims[l];
    for (int a = 0; a < 3; ++a)
    {
      c[a] = d[a] > 1 ? d[a] / 2 + 1 : 1; // ceil((d - 1) / 2) + 1: position (d - 1) / 2 inside
    }
    vtkDataArray* below = this->Sources[l - 1];
    this->Coarse[l] = vtkSmartPointer<vtkDataArray>::Take(scalars->NewInstance());
    this->Coarse[l]->SetNumberOfComponents(components);
    this->Coarse[l]->SetNumberOfTuples(static_cast<vtkIdType>(c[0]) * c[1] * c[2]);
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(Downsample(static_cast<const VTK_TT*>(below->GetVoidPointer(0)), d, c,
        components, layout.Rule, static_cast<VTK_TT*>(this->Coarse[l]->GetVoidPointer(0))));
    }
    this->Sources[l] = this->Coarse[l];
  }
  this->Encoding = encoding;
  this->Layout = layout;
  this->Scalars = scalars;
  this->Components = components;
  this->BuildTime.Modified();
  std::copy(dims, dims + 3, this->Dims);
  // The range of each finest brick's slot (core and high neighbour, clamped at the faces:
  // exactly the texels FillBrick writes at full resolution), component 0, NaN ignored.
  const vtkIdType count = layout.BrickCount();
  this->Ranges.assign(static_cast<size_t>(2 * count), 0.0);
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(BrickRanges(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), this->Dims,
      this->Components, layout, this->Ranges.data()));
  }
  this->LevelStart[0] = 0;
  for (int l = 0; l < MaxLevels; ++l)
  {
    this->LevelStart[l + 1] =
      this->LevelStart[l] + (l < layout.Levels ? layout.LevelBrickCount(l) : 0);
  }
  this->SlotOf.assign(static_cast<size_t>(this->LevelStart[MaxLevels]), -1);
  this->Occupant.clear();
  return true;
}

//------------------------------------------------------------------------------
// Brick c of level index l into one CPU buffer of (N+1)^3 voxels: rows copied (or converted,
// for the encodings that rewrite values) from the level's voxels, indices beyond them clamped
// to the last voxel (what CLAMP_TO_EDGE returns there).
void vtkMedVisBrickAtlas::FillBrick(int l, vtkIdType c, std::vector<unsigned char>& brick) const
{
  const medvis::AtlasLayout& layout = this->Layout;
  const int* n = layout.BrickDims;
  const int* dims = this->SourceDims[l];
  vtkDataArray* source = this->Sources[l];
  int grid[3];
  layout.LevelBricks(l, grid);
  const int s[3] = { n[0] + 1, n[1] + 1, n[2] + 1 };
  const int bpv = this->Encoding.BytesPerVoxel * this->Components; // every component, interleaved
  brick.resize(static_cast<size_t>(s[0]) * s[1] * s[2] * bpv);
  const unsigned char* raw = static_cast<const unsigned char*>(source->GetVoidPointer(0));
  const int b[3] = { static_cast<int>(c % grid[0]), static_cast<int>((c / grid[0]) % grid[1]),
    static_cast<int>(c / (static_cast<vtkIdType>(grid[0]) * grid[1])) };
  const int x0 = b[0] * n[0];
  // (A coarse brick may start beyond its level's voxels along a thin axis: clamped too.)
  const int inRow = std::max(1, std::min(s[0], dims[0] - x0));
  const int xFrom = std::min(x0, dims[0] - 1);
  for (int z = 0; z < s[2]; ++z)
  {
    const vtkIdType vz = std::min(b[2] * n[2] + z, dims[2] - 1);
    for (int y = 0; y < s[1]; ++y)
    {
      const vtkIdType vy = std::min(b[1] * n[1] + y, dims[1] - 1);
      const vtkIdType start = (vz * dims[1] + vy) * dims[0] + xFrom;
      unsigned char* dst = brick.data() + (static_cast<size_t>(z) * s[1] + y) * s[0] * bpv;
      if (!this->Encoding.Converted)
      {
        std::memcpy(dst, raw + start * bpv, static_cast<size_t>(inRow) * bpv);
      }
      else
      {
        medvis::ConvertVoxels(source, this->Encoding, start, start + inRow, dst);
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
  std::vector<vtkIdType> occupant(static_cast<size_t>(capacity), -1);
  for (vtkIdType j = 0; j < static_cast<vtkIdType>(this->Occupant.size()); ++j)
  {
    const vtkIdType pair = this->Occupant[j];
    if (pair < 0)
    {
      continue;
    }
    if (copies && j < capacity)
    {
      int from[3], to[3];
      this->SlotOrigin(j, this->SlotGrid, from);
      this->SlotOrigin(j, grid, to);
      glCopyImageSubData(this->Atlas->GetHandle(), GL_TEXTURE_3D, 0, from[0], from[1], from[2],
        atlas->GetHandle(), GL_TEXTURE_3D, 0, to[0], to[1], to[2], slot[0], slot[1], slot[2]);
      occupant[j] = pair;
    }
    else
    {
      this->SlotOf[pair] = -1; // uploaded again by Update when it is still wanted
      --this->Resident;
    }
  }
  if (this->Atlas)
  {
    this->Atlas->ReleaseGraphicsResources(window);
  }
  this->Atlas = atlas;
  this->Occupant.swap(occupant);
  this->Interpolation = -1;
  this->Capacity = capacity;
  std::copy(grid, grid + 3, this->SlotGrid);
  return glGetError() == GL_NO_ERROR;
}

//------------------------------------------------------------------------------
vtkMedVisBrickAtlas::Result vtkMedVisBrickAtlas::Update(vtkOpenGLRenderWindow* window,
  const std::vector<unsigned char>& wanted, const std::vector<signed char>& levels, bool everySlot,
  int interpolation, std::string& error)
{
  const medvis::AtlasLayout& layout = this->Layout;
  const vtkIdType count = layout.BrickCount();
  const int* fb = layout.Bricks;
  this->LastUploaded = 0;
  // The pair (level, brick of that level) each wanted finest brick is drawn from.
  std::vector<unsigned char> drawn(this->SlotOf.size(), 0);
  std::vector<vtkIdType> pairOf(static_cast<size_t>(count), -1);
  for (vtkIdType k = 0; k < count; ++k)
  {
    const int l = levels.empty() ? 0 : levels[k];
    if (!(wanted.empty() || wanted[k]) || l < 0 || l >= layout.Levels)
    {
      continue;
    }
    int grid[3];
    layout.LevelBricks(l, grid);
    const int b[3] = { static_cast<int>(k % fb[0]) >> l, static_cast<int>((k / fb[0]) % fb[1]) >> l,
      static_cast<int>(k / (static_cast<vtkIdType>(fb[0]) * fb[1])) >> l };
    const vtkIdType pair =
      this->PairIndex(l, (static_cast<vtkIdType>(b[2]) * grid[1] + b[1]) * grid[0] + b[0]);
    pairOf[k] = pair;
    drawn[pair] = 1;
  }
  std::vector<vtkIdType> missing; // in pair order: at full resolution, the bricks' order
  for (vtkIdType pair = 0; pair < static_cast<vtkIdType>(drawn.size()); ++pair)
  {
    if (drawn[pair] && this->SlotOf[pair] < 0)
    {
      missing.push_back(pair);
    }
  }
  // Slots: at full resolution one per brick (every brick fits the budget), over it the
  // layout's (which the request held to the budget).
  const vtkIdType most = std::min(count, layout.SlotCount());
  const bool tooSmall = everySlot && this->Capacity < most;
  const vtkIdType needed = this->Resident + static_cast<vtkIdType>(missing.size());
  bool ok = true;
  bool changed = false;
  if (!this->Atlas || tooSmall || (needed > this->Capacity && this->Capacity < most))
  {
    // Whole z layers of slots (Allocate); at least one slot.
    const vtkIdType capacity = everySlot ? most : std::max<vtkIdType>(1, std::min(most, needed));
    ok = this->Allocate(window, capacity);
    changed = true;
    // Without a GPU copy the resident bricks went back to the missing ones.
    missing.clear();
    for (vtkIdType pair = 0; ok && pair < static_cast<vtkIdType>(drawn.size()); ++pair)
    {
      if (drawn[pair] && this->SlotOf[pair] < 0)
      {
        missing.push_back(pair);
      }
    }
  }
  const GLenum glType = this->Encoding.UploadType == VTK_UNSIGNED_CHAR
    ? GL_UNSIGNED_BYTE
    : (this->Encoding.UploadType == VTK_UNSIGNED_SHORT ? GL_UNSIGNED_SHORT : GL_FLOAT);
  const int* n = layout.BrickDims;
  if (ok && !missing.empty())
  {
    // Free slots first (in order: at full resolution slot j holds the j-th brick uploaded),
    // then the slots of bricks this frame does not draw.
    std::vector<vtkIdType> free, reusable;
    for (vtkIdType j = 0; j < this->Capacity; ++j)
    {
      const vtkIdType pair = this->Occupant[j];
      if (pair < 0)
      {
        free.push_back(j);
      }
      else if (!drawn[pair])
      {
        reusable.push_back(j);
      }
    }
    free.insert(free.end(), reusable.begin(), reusable.end());
    ok = free.size() >= missing.size();
    std::vector<unsigned char> brick;
    this->Atlas->Bind();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (size_t i = 0; ok && i < missing.size(); ++i)
    {
      const vtkIdType pair = missing[i];
      const vtkIdType j = free[i];
      if (this->Occupant[j] >= 0)
      {
        this->SlotOf[this->Occupant[j]] = -1; // evicted: not drawn this frame
        --this->Resident;
      }
      this->Occupant[j] = pair;
      this->SlotOf[pair] = j;
      ++this->Resident;
      int l = 0;
      while (pair >= this->LevelStart[l + 1])
      {
        ++l;
      }
      int origin[3];
      this->SlotOrigin(j, this->SlotGrid, origin);
      this->FillBrick(l, pair - this->LevelStart[l], brick);
      glTexSubImage3D(GL_TEXTURE_3D, 0, origin[0], origin[1], origin[2], n[0] + 1, n[1] + 1,
        n[2] + 1, medvis::ChannelsPixelFormat(this->Components), glType, brick.data());
      ++this->LastUploaded;
    }
    this->Atlas->Deactivate();
    changed = true;
  }
  // The page table: a drawn brick's slot origin and its level s in w; a brick resident at full
  // resolution but not wanted its own slot (as exact as its minimum, and no upload when it
  // shows again); the rest x = -1 and w = its minimum as the texture would return it (sample =
  // (value - Offset) / Scale).
  std::vector<float> pages(static_cast<size_t>(count) * 4, 0.f);
  std::vector<unsigned char> counted(this->SlotOf.size(), 0);
  std::fill(this->Drawn, this->Drawn + MaxLevels, 0);
  for (vtkIdType k = 0; ok && k < count; ++k)
  {
    float* page = pages.data() + 4 * k;
    const vtkIdType pair = pairOf[k] >= 0 ? pairOf[k] : k; // (pair k: brick k at level 0)
    if (this->SlotOf[pair] >= 0)
    {
      int l = 0;
      while (pair >= this->LevelStart[l + 1])
      {
        ++l;
      }
      int origin[3];
      this->SlotOrigin(this->SlotOf[pair], this->SlotGrid, origin);
      page[0] = static_cast<float>(origin[0]);
      page[1] = static_cast<float>(origin[1]);
      page[2] = static_cast<float>(origin[2]);
      page[3] = static_cast<float>(1 << l);
      this->Drawn[l] += counted[pair] ? 0 : 1;
      counted[pair] = 1;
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
  if (ok && (!this->PageTable || changed || pages != this->Pages))
  {
    this->Pages.swap(pages);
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
    changed = true;
  }
  const GLenum uploadError = glGetError();
  if (!ok || uploadError != GL_NO_ERROR)
  {
    const int* ad = layout.AtlasDims;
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
  this->Bytes = this->Capacity * (n[0] + 1) * (n[1] + 1) * (n[2] + 1) *
      this->Encoding.BytesPerVoxel * this->Components +
    count * 16;
  // Interpolation is sampler state: switching it costs no upload.
  if (interpolation != this->Interpolation)
  {
    const int filter = interpolation == VTK_NEAREST_INTERPOLATION ? vtkTextureObject::Nearest
                                                                  : vtkTextureObject::Linear;
    this->Atlas->SetMinificationFilter(filter);
    this->Atlas->SetMagnificationFilter(filter);
    this->Interpolation = interpolation;
  }
  return changed ? Uploaded : Unchanged;
}

//------------------------------------------------------------------------------
vtkIdType vtkMedVisBrickAtlas::GetResidentBricks(int l) const
{
  if (this->Bytes <= 0 || l < 0 || l >= MaxLevels)
  {
    return 0;
  }
  vtkIdType resident = 0;
  for (const vtkIdType pair : this->Occupant)
  {
    resident += pair >= this->LevelStart[l] && pair < this->LevelStart[l + 1] ? 1 : 0;
  }
  return resident;
}

int vtkMedVisBrickAtlas::GetCoarsestDrawnLevel() const
{
  int coarsest = 1;
  for (int l = 0; l < MaxLevels; ++l)
  {
    coarsest = this->GetDrawnBricks(l) > 0 ? 1 << l : coarsest;
  }
  return coarsest;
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
  std::fill(this->Drawn, this->Drawn + MaxLevels, 0);
  std::fill(this->SlotOf.begin(), this->SlotOf.end(), -1);
  this->Occupant.clear();
  this->Pages.clear();
}

void vtkMedVisBrickAtlas::ReleaseGraphicsResources(vtkWindow* window)
{
  this->FreeTextures(window);
  this->Scalars = nullptr; // Prepare starts over
  for (int l = 0; l < MaxLevels; ++l)
  {
    this->Sources[l] = nullptr;
    this->Coarse[l] = nullptr;
  }
}

int vtkMedVisBrickAtlas::GetNumberOfGraphicsResources() const
{
  return (this->Atlas && this->Atlas->GetHandle() ? 1 : 0) +
    (this->PageTable && this->PageTable->GetHandle() ? 1 : 0);
}
