/**
 * @class   vtkMedVisBrickPyramid
 * @brief   The min/max brick grids of empty-space skipping as 3D textures (private).
 *
 * What it does: builds the pyramid (vtkMedVisBrickGrid: BrickSize, then up to three levels
 * twice as coarse while a level has several bricks) on the CPU once per volume upload and brick
 * size, uploads each level as an RG texture in the volume texture's own codes (multi-component
 * data: one texel per component, side by side along x), keeps the CPU
 * codes for the brick proxy (vtkMedVisBrickProxy: 2 codes per brick, for 8^3 bricks of 16-bit
 * data 0.4% of the voxel bytes), and picks the level for a frame's step.
 *
 * What it does not: decide whether a frame skips (vtkMedVisRenderRequest does), read the
 * transfer function or the window (the shader does, per frame), or report errors (it returns).
 *
 * Cost: one comparison per frame; per build one pass over the voxels (vtkSMPTools) and an
 * upload of 2 codes per brick per level.
 */
#ifndef vtkMedVisBrickPyramid_h
#define vtkMedVisBrickPyramid_h

#include "Private/vtkMedVisBrickGrid.h"
#include "Private/vtkMedVisGLResourceRegistry.h"

#include "vtkSmartPointer.h"
#include "vtkTextureObject.h" // for the getters

#include <vector>

class vtkDataArray;
class vtkOpenGLRenderWindow;

class vtkMedVisBrickPyramid : public vtkMedVisGLResource
{
public:
  enum Result
  {
    Failed = -1,
    Unchanged = 0,
    Built = 1
  };

  /**
   * Makes the pyramid current for volume upload number `upload` of `scalars` (`dims` voxels,
   * stored as `codeType` - `codeOffset` as the volume texture is) with bricks of `brickSize`.
   * Failed: nothing is held (render without skipping). Built: BuildSeconds says how long.
   */
  Result Update(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, const int dims[3],
    int brickSize, int codeType, double codeOffset, vtkIdType upload);

  /** True when the pyramid's finest level is on the GPU. */
  bool IsReady() const;

  /**
   * Samples along a ray per brick the level is chosen for: with the brick proxy (the rays start
   * and stop at the visible bricks) the finest bricks pay best; a mode without it leaps more
   * often and takes a sample at each leap (isosurfaces), so coarser bricks pay there.
   */
  static constexpr double SamplesPerBrickWithProxy = 2.0;
  static constexpr double SamplesPerBrick = 8.0;

  /** The level whose bricks hold about `samplesPerBrick` samples at `samplesPerVoxel`. */
  size_t SelectLevel(double samplesPerVoxel, double samplesPerBrick) const;

  const medvis::BrickGrid& GetLevel(size_t level) const { return this->Levels[level]; }
  vtkTextureObject* GetTexture(size_t level) const { return this->Textures[level]; }

  /** CPU seconds of the last build. */
  double BuildSeconds = 0.0;

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override;
  int GetNumberOfGraphicsResources() const override;

private:
  std::vector<vtkSmartPointer<vtkTextureObject>> Textures; // finest first
  std::vector<medvis::BrickGrid> Levels;
  vtkIdType Upload = -1;
};

#endif
