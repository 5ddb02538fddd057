#include "Private/vtkMedVisLabelBricks.h"

#include "Private/vtkMedVisShaderSource.h"

#include "vtkDataArray.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

using medvis::raycast::TableSize;

//------------------------------------------------------------------------------
vtkMedVisLabelBricks::vtkMedVisLabelBricks()
  : Prefix(GL_R32F, false, true)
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
  vtkSMPTools::For(0, count,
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
  Sets& sets = this->Levels[level.BrickSize];
  if (!sets.Texture || !sets.Texture->GetHandle() || sets.MaskVersion != maskVersion ||
    !std::equal(level.Dims, level.Dims + 3, sets.Dims))
  {
    std::vector<unsigned int> codes;
    BuildSets(mask, level, codes);
    if (sets.Texture)
    {
      sets.Texture->ReleaseGraphicsResources(window);
    }
    sets.Texture = vtkSmartPointer<vtkTextureObject>::New();
    sets.Texture->SetContext(window);
    sets.Texture->SetInternalFormat(GL_R32UI);
    sets.Texture->SetFormat(GL_RED_INTEGER);
    sets.Texture->SetMinificationFilter(vtkTextureObject::Nearest);
    sets.Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    const bool ok = sets.Texture->Create3DFromRaw(
      level.Dims[0], level.Dims[1], level.Dims[2], 1, VTK_UNSIGNED_INT, codes.data());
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
    this->Prefix.IsValid())
  {
    return true;
  }
  // Prefix rows: 0 the property's opacity, 1..30 the labels' own, 31 the largest of labels >= 31.
  const int rows = mask.Labels ? static_cast<int>(labelRgba.size() / (4 * TableSize)) : 0;
  auto alpha = [&](int row, int k) -> float
  {
    if (row == 0)
    {
      return this->MainOpacity.empty() ? 1.f : this->MainOpacity[k];
    }
    if (row < 31)
    {
      return row < rows ? labelRgba[(static_cast<size_t>(row) * TableSize + k) * 4 + 3] : 0.f;
    }
    float m = 0.f;
    for (int r = 31; r < rows; ++r)
    {
      m = std::max(m, labelRgba[(static_cast<size_t>(r) * TableSize + k) * 4 + 3]);
    }
    return m;
  };
  vtkMedVisLookupTexture::Texels t;
  t.Width = TableSize;
  t.Height = PrefixRows;
  t.Components = 1;
  t.Values.resize(static_cast<size_t>(TableSize) * PrefixRows);
  for (int row = 0; row < PrefixRows; ++row)
  {
    float count = 0.f;
    for (int k = 0; k < TableSize; ++k)
    {
      count += alpha(row, k) > 0.f ? 1.f : 0.f;
      t.Values[static_cast<size_t>(row) * TableSize + k] = count;
    }
  }
  if (!this->Prefix.Upload(window, t.Width, t.Height, 1, t.Values.data(), {}))
  {
    problem = "Uploading the label visibility prefix failed.";
    return false;
  }
  this->BuiltMain = this->MainVersion;
  this->BuiltLabels = labelVersion;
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
  this->BuiltMain = this->BuiltLabels = -1;
}

vtkIdType vtkMedVisLabelBricks::GetGPUMemoryBytes() const
{
  vtkIdType bytes = this->Prefix.GetGPUMemoryBytes();
  for (const auto& level : this->Levels)
  {
    bytes += level.second.Texture && level.second.Texture->GetHandle() ? 4 *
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
