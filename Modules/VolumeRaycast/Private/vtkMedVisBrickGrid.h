/**
 * @file   vtkMedVisBrickGrid.h
 * @brief  The coarse min/max grid vtkMedVisRaycastMapper uses to leap over empty space.
 *
 * The volume's index box [0, dim-1] is cut into bricks of BrickSize^3 voxels: brick b spans
 * index coordinates [b * BrickSize, (b + 1) * BrickSize] along each axis. For each brick the grid
 * holds the minimum and maximum of every voxel a sample inside it can read (trilinear or
 * nearest), widened by one voxel on every side so that a sample a rounding error outside its
 * brick is still covered. The values are stored in the volume texture's own codes (8-bit and
 * 16-bit unsigned integers, or float), so that the GPU converts both textures the very same way
 * and a brick's range compares exactly with the samples inside it.
 *
 * What the grid does not know: the transfer function and the window. The shader turns a brick's
 * range into "anything visible?" per frame (see Shaders/medvis_raycast_bricks.glsl), so a window or
 * transfer-function change never rebuilds it.
 *
 * The mapper keeps a pyramid of such grids (BrickSize, 2x, 4x, 8x, each derived from the previous
 * by CoarsenBrickGrid) and leaps with the level whose bricks hold about 2 samples along a ray at
 * the frame's step where the brick proxy cuts the rays first, about 8 where it does not: fine
 * bricks skip more precisely, coarse ones cost fewer lookups per ray.
 *
 * Cost: one pass over the voxels (about 1.4x of them for 8^3 bricks, because of the overlap),
 * split over vtkSMPTools threads; 2 codes per brick and component (for 8^3 bricks of 16-bit data
 * 0.4% of the voxel bytes). NaN voxels are ignored; a brick of only NaN gets min > max (empty).
 */
#ifndef vtkMedVisBrickGrid_h
#define vtkMedVisBrickGrid_h

#include <vector>

class vtkDataArray;

namespace medvis
{
struct BrickGrid
{
  int BrickSize = 8;
  int Dims[3] = { 0, 0, 0 };        // bricks along each axis
  int CodeType = 0;                 // VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT or VTK_FLOAT
  int Components = 1;               // (min, max) pairs per brick: one per scalar component
  std::vector<unsigned char> Codes; // (min, max) per brick and component, x fastest, in CodeType
  double BuildSeconds = 0.0;
  long long Bytes = 0; // size of Codes as built (kept when Codes is freed after the upload)

  long long GetNumberOfBytes() const { return this->Bytes; }
};

/**
 * Builds the grid of `scalars` (1-4 interleaved components, contiguous, `dims` voxels; each
 * brick holds one (min, max) pair per component, component c of brick (x, y, z) at pair
 * ((z * Dims[1] + y) * Dims[0] + x) * Components + c, i.e. an RG texture Components times as
 * wide along x) for a texture that
 * stores value - codeOffset as CodeType (VTK_UNSIGNED_CHAR / VTK_UNSIGNED_SHORT, integer codes)
 * or VTK_FLOAT (the value cast to float, codeOffset 0). False for an unsupported combination.
 */
bool BuildBrickGrid(vtkDataArray* scalars, const int dims[3], int brickSize, int codeType,
  double codeOffset, BrickGrid& out);

/**
 * The grid of bricks twice as large: each coarse brick's range is the union of its (up to 2^3)
 * children's, so it covers every sample inside it (the children's margins included). Costs one
 * pass over the fine grid, nothing over the voxels.
 */
void CoarsenBrickGrid(const BrickGrid& fine, BrickGrid& coarse);
}

#endif
