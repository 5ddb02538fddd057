#include "Private/vtkMedVisLabelBricks.h"

#include "Private/vtkMedVisShaderSource.h"

#include "Private/vtkMedVisOpenGL.h"
#include "Private/vtkMedVisParallelFor.h"
#include "vtkDataArray.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"

#include <algorithm>
#include <cmath>

using medvis::raycast::TableSize;

//------------------------------------------------------------------------------
vtkMedVisLabelBricks::vtkMedVisLabelBricks()
  : Prefix(GL_RGBA32F, false, true)
{
}

//------------------------------------------------------------------------------
void vtkMedVisLabelBricks::SetMainOpacity(const std::vector<float>& rgba)
{
  this->MainOpacity.resize(TableSize);
  for (int k = 0; k < TableSize; ++k)
  {
    this->MainOpacity[k] = rgba[4 * k + 3];
  }
  ++this->MainVersion;
}

//------------------------------------------------------------------------------
namespace
{
// The label sets of the bricks of `level`: bit min(label, 31) of every mask voxel a sample in
// the brick can read (volume index [b B - 1, (b + 1) B + 1] per axis, as the brick grid's
// margin, mapped into the mask's index frame, widened by the voxel a nearest or trilinear read
// reaches).
void BuildSets(
  const medvis::MaskSetUp& mask, const medvis::BrickGrid& level, std::vector<unsigned int>& sets)
{
  const int* bd = level.Dims;
  const vtkIdType count = static_cast<vtkIdType>(bd[0]) * bd[1] * bd[2];
  sets.assign(count, 0u);
  vtkDataArray* values = mask.Values;
  medvis::ParallelFor(0, count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        const int bi[3] = { static_cast<int>(b % bd[0]), static_cast<int>((b / bd[0]) % bd[1]),
          static_cast<int>(b / (static_cast<vtkIdType>(bd[0]) * bd[1])) };
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a)
        {
          const double x0 = (bi[a] * level.BrickSize - 1.0) * mask.IndexScale[a];
          const double x1 = ((bi[a] + 1) * level.BrickSize + 1.0) * mask.IndexScale[a];
          lo[a] = std::max(0, static_cast<int>(std::floor(x0)) - 1);
          hi[a] = std::min(mask.Dims[a] - 1, static_cast<int>(std::ceil(x1)) + 1);
        }
        unsigned int set = 0u;
        for (int k = lo[2]; k <= hi[2]; ++k)
          for (int j = lo[1]; j <= hi[1]; ++j)
          {
            const vtkIdType row = (static_cast<vtkIdType>(k) * mask.Dims[1] + j) * mask.Dims[0];
            for (int i = lo[0]; i <= hi[0]; ++i)
            {
              const int v = static_cast<int>(values->GetComponent(row + i, 0));
              const int label = mask.Labels ? v : (v != 0 ? 1 : 0);
              set |= 1u << std::min(label, 31);
            }
          }
        sets[b] = set;
      }
    });
}
}

//------------------------------------------------------------------------------
bool vtkMedVisLabelBricks::Update(vtkOpenGLRenderWindow* window, const medvis::MaskSetUp& mask,
  vtkIdType maskVersion, const medvis::BrickGrid& level, const std::vector<float>& labelRgba,
  vtkIdType labelVersion, std::string& problem)
{
  if (maskVersion != this->SetsMaskVersion)
  {
    // Another mask: every level's sets and the rows of distinct sets start again.
    for (auto& old : this->Levels)
    {
      if (old.second.Texture)
      {
        old.second.Texture->ReleaseGraphicsResources(window);
      }
    }
    this->Levels.clear();
    this->SetRows.clear();
    this->SetList.assign(1, ~0u); // row 0: every label (where the distinct sets overflow)
    ++this->SetListVersion;
    this->SetsMaskVersion = maskVersion;
  }
  Sets& sets = this->Levels[level.BrickSize];
  if (!sets.Texture || !sets.Texture->GetHandle() || sets.MaskVersion != maskVersion ||
    !std::equal(level.Dims, level.Dims + 3, sets.Dims))
  {
    std::vector<unsigned int> codes;
    BuildSets(mask, level, codes);
    // Per brick (set, row): the row of the set's prefixes (rows of distinct sets, in order of
    // appearance; beyond MaxSetRows the conservative row 0).
    std::vector<unsigned int> texels(2 * codes.size());
    for (size_t b = 0; b < codes.size(); ++b)
    {
      auto found = this->SetRows.find(codes[b]);
      int row = 0;
      if (found != this->SetRows.end())
      {
        row = found->second;
      }
      else if (static_cast<int>(this->SetList.size()) < MaxSetRows)
      {
        row = static_cast<int>(this->SetList.size());
        this->SetRows[codes[b]] = row;
        this->SetList.push_back(codes[b]);
        ++this->SetListVersion;
      }
      texels[2 * b] = codes[b];
      texels[2 * b + 1] = static_cast<unsigned int>(row);
    }
    if (sets.Texture)
    {
      sets.Texture->ReleaseGraphicsResources(window);
    }
    sets.Texture = vtkSmartPointer<vtkTextureObject>::New();
    sets.Texture->SetContext(window);
    sets.Texture->SetInternalFormat(GL_RG32UI);
    sets.Texture->SetFormat(GL_RG_INTEGER);
    sets.Texture->SetMinificationFilter(vtkTextureObject::Nearest);
    sets.Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    const bool ok = sets.Texture->Create3DFromRaw(
      level.Dims[0], level.Dims[1], level.Dims[2], 2, VTK_UNSIGNED_INT, texels.data());
    if (!ok || glGetError() != GL_NO_ERROR)
    {
      vtkOpenGLClearErrorMacro();
      sets.Texture = nullptr;
      problem = "Uploading the bricks' label sets failed.";
      return false;
    }
    sets.MaskVersion = maskVersion;
    std::copy(level.Dims, level.Dims + 3, sets.Dims);
  }
  this->Current = sets.Texture;
  if (this->BuiltMain == this->MainVersion && this->BuiltLabels == labelVersion &&
    this->BuiltSetList == this->SetListVersion && this->Prefix.IsValid())
  {
    return true;
  }
  // One row per distinct set (medvis_raycast_bricks.glsl, brickVisibleLabels): per table entry
  // k the prefix counts up to k of the entries where R: one of the set's labels with a row of
  // its own (label L < rows; bit 31 for the largest of the rows >= 31) is visible, G: the
  // property's opacity is visible and the set takes the property's functions in full (label
  // 0, a label without a row, bit 31: binary masks' inside), B: the same for a set whose labels
  // mix it in at a blend factor below 1 (labels with rows; binary masks' outside); A the two
  // flags (1 full, 2 mixed) for the window overrides.
  const int rows = mask.Labels ? static_cast<int>(labelRgba.size() / (4 * TableSize)) : 0;
  auto labelAlpha = [&](int label, int k) -> float
  {
    if (label < 31)
    {
      return label < rows ? labelRgba[(static_cast<size_t>(label) * TableSize + k) * 4 + 3] : 0.f;
    }
    float m = 0.f;
    for (int r = 31; r < rows; ++r)
    {
      m = std::max(m, labelRgba[(static_cast<size_t>(r) * TableSize + k) * 4 + 3]);
    }
    return m;
  };
  const int setRows = static_cast<int>(this->SetList.size());
  vtkMedVisLookupTexture::Texels t;
  t.Width = TableSize;
  t.Height = setRows;
  t.Components = 4;
  t.Values.resize(static_cast<size_t>(TableSize) * setRows * 4);
  std::vector<float> own(TableSize);
  for (int row = 0; row < setRows; ++row)
  {
    const unsigned int set = this->SetList[row];
    bool full = false, mixed = false;
    std::fill(own.begin(), own.end(), 0.f);
    if (mask.Labels)
    {
      full = (set & 1u) != 0u;
      for (int label = 1; label < 32; ++label)
      {
        if ((set & (1u << label)) == 0u)
        {
          continue;
        }
        const bool hasRow = label == 31 || label < rows;
        full = full || !hasRow || label == 31; // labels >= 31 without rows: the property's
        mixed = mixed || hasRow;
        if (hasRow)
        {
          for (int k = 0; k < TableSize; ++k)
          {
            own[k] = std::max(own[k], labelAlpha(label, k));
          }
        }
      }
    }
    else
    {
      full = (set & 2u) != 0u;  // inside: the property's opacity
      mixed = (set & 1u) != 0u; // outside: opacity x (1 - factor)
    }
    float counts[3] = { 0.f, 0.f, 0.f };
    float* out = t.Values.data() + static_cast<size_t>(row) * TableSize * 4;
    for (int k = 0; k < TableSize; ++k)
    {
      const bool property = (this->MainOpacity.empty() ? 1.f : this->MainOpacity[k]) > 0.f;
      counts[0] += own[k] > 0.f ? 1.f : 0.f;
      counts[1] += full && property ? 1.f : 0.f;
      counts[2] += mixed && property ? 1.f : 0.f;
      out[4 * k] = counts[0];
      out[4 * k + 1] = counts[1];
      out[4 * k + 2] = counts[2];
      out[4 * k + 3] = (full ? 1.f : 0.f) + (mixed ? 2.f : 0.f);
    }
  }
  if (!this->Prefix.Upload(window, t.Width, t.Height, 4, t.Values.data(), {}))
  {
    problem = "Uploading the label visibility prefix failed.";
    return false;
  }
  this->BuiltMain = this->MainVersion;
  this->BuiltLabels = labelVersion;
  this->BuiltSetList = this->SetListVersion;
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisLabelBricks::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& level : this->Levels)
  {
    if (level.second.Texture)
    {
      level.second.Texture->ReleaseGraphicsResources(window);
    }
  }
  this->Levels.clear();
  this->Current = nullptr;
  this->Prefix.ReleaseGraphicsResources(window);
  this->BuiltMain = this->BuiltLabels = this->BuiltSetList = -1;
  this->SetsMaskVersion = -1;
  this->SetRows.clear();
  this->SetList.clear();
}

vtkIdType vtkMedVisLabelBricks::GetGPUMemoryBytes() const
{
  vtkIdType bytes = this->Prefix.GetGPUMemoryBytes();
  for (const auto& level : this->Levels)
  {
    bytes += level.second.Texture && level.second.Texture->GetHandle() ? 8 *
        static_cast<vtkIdType>(level.second.Dims[0]) * level.second.Dims[1] * level.second.Dims[2]
                                                                       : 0;
  }
  return bytes;
}

int vtkMedVisLabelBricks::GetNumberOfGraphicsResources() const
{
  int n = this->Prefix.GetNumberOfGraphicsResources();
  for (const auto& level : this->Levels)
  {
    n += level.second.Texture && level.second.Texture->GetHandle() ? 1 : 0;
  }
  return n;
}
