#include "Private/vtkMedVisBrickPyramid.h"

#include "Private/vtkMedVisOpenGL.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <utility>

//------------------------------------------------------------------------------
vtkMedVisBrickPyramid::Result vtkMedVisBrickPyramid::Update(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const int dims[3], int brickSize, int codeType, double codeOffset,
  vtkIdType upload)
{
  if (this->IsReady() && this->Upload == upload && this->Levels[0].BrickSize == brickSize)
  {
    return Unchanged;
  }
  this->ReleaseGraphicsResources(window);
  // The pyramid: BrickSize, then each level twice as coarse while it has several bricks.
  std::vector<medvis::BrickGrid> levels(1);
  bool ok = medvis::BuildBrickGrid(scalars, dims, brickSize, codeType, codeOffset, levels[0]);
  double seconds = levels[0].BuildSeconds;
  while (ok && levels.size() < 4 &&
    std::max({ levels.back().Dims[0], levels.back().Dims[1], levels.back().Dims[2] }) > 2)
  {
    medvis::BrickGrid coarse;
    medvis::CoarsenBrickGrid(levels.back(), coarse);
    seconds += coarse.BuildSeconds;
    levels.push_back(std::move(coarse));
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (size_t l = 0; ok && l < levels.size(); ++l)
  {
    auto texture = vtkSmartPointer<vtkTextureObject>::New();
    texture->SetContext(window);
    texture->SetInternalFormat(codeType == VTK_UNSIGNED_CHAR
        ? GL_RG8
        : (codeType == VTK_UNSIGNED_SHORT ? GL_RG16 : GL_RG32F));
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    texture->SetWrapR(vtkTextureObject::ClampToEdge);
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    const medvis::BrickGrid& grid = levels[l];
    ok = texture->Create3DFromRaw(grid.Dims[0] * grid.Components, grid.Dims[1], grid.Dims[2], 2,
           codeType, const_cast<unsigned char*>(grid.Codes.data())) &&
      glGetError() == GL_NO_ERROR;
    this->Textures.push_back(texture);
  }
  if (!ok)
  {
    this->ReleaseGraphicsResources(window);
    vtkOpenGLClearErrorMacro();
    return Failed;
  }
  this->Upload = upload;
  this->BuildSeconds = seconds;
  // The CPU keeps its copy of the codes: the brick proxy (vtkMedVisBrickProxy) decides from
  // them which bricks are visible.
  this->Levels = std::move(levels);
  return Built;
}

//------------------------------------------------------------------------------
bool vtkMedVisBrickPyramid::IsReady() const
{
  return !this->Textures.empty() && this->Textures[0]->GetHandle() && !this->Levels.empty();
}

size_t vtkMedVisBrickPyramid::SelectLevel(double samplesPerVoxel, double samplesPerBrick) const
{
  // Measured on the real CT with llvmpipe (bench/perf --brick, issue 14's closing note). With the
  // proxy of visible bricks, 8^3 bricks (about 2 samples per brick at a 4-voxel step) were the
  // fastest at steps of 1-4 voxels: coarser bricks take more samples in partly visible bricks,
  // 4^3 bricks more lookups. Without the proxy about 8 samples per brick was the fastest of 8,
  // 16 and 32.
  size_t level = 0;
  while (level + 1 < this->Levels.size() &&
    this->Levels[level].BrickSize * samplesPerVoxel < samplesPerBrick)
  {
    ++level;
  }
  return level;
}

//------------------------------------------------------------------------------
void vtkMedVisBrickPyramid::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& texture : this->Textures)
  {
    texture->ReleaseGraphicsResources(window);
  }
  this->Textures.clear();
  this->Levels.clear();
  this->Upload = -1;
}

vtkIdType vtkMedVisBrickPyramid::GetGPUMemoryBytes() const
{
  vtkIdType bytes = 0;
  for (size_t l = 0; l < this->Textures.size(); ++l)
  {
    if (this->Textures[l]->GetHandle() && l < this->Levels.size())
    {
      bytes += static_cast<vtkIdType>(this->Levels[l].GetNumberOfBytes());
    }
  }
  return bytes;
}

int vtkMedVisBrickPyramid::GetNumberOfGraphicsResources() const
{
  int count = 0;
  for (const auto& texture : this->Textures)
  {
    count += texture->GetHandle() ? 1 : 0;
  }
  return count;
}
