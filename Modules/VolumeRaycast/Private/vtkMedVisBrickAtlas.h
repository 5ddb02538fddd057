/**
 * @class   vtkMedVisBrickAtlas
 * @brief   A volume too large for one 3D texture, as bricks in one atlas texture with a page
 *          table (private).
 *
 * What it does: cuts the scalars into bricks of N^3 core voxels (N along an axis shorter than N:
 * a thin volume is not padded to cubes; the last brick of an axis may be shorter), stores each
 * brick with one more voxel on its high side of every axis (the neighbour
 * that trilinear interpolation between the brick's last core voxel and the next brick's first
 * needs; clamped copies of the last voxel at the volume's faces) in one slot of (N+1)^3 texels of
 * one atlas texture, in the scalars' native precision (the encoding of vtkMedVisVolumeTexture;
 * 1-4 components as 1-4 channels of each texel, as the single texture holds them),
 * and writes a page table: one RGBA32F texel per brick, xyz = the texel origin of its slot.
 * medvis_raycast_atlas.glsl's sampleVolume() turns a texture position of the whole volume into
 * the brick's atlas position; every sample of the ray loop (values, gradients, isosurface
 * refinement, slices, every component's values and gradients in
 * medvis_raycast_components.glsl) goes through it, so blend modes, clip planes, cropping, shading,
 * skipping and windowing (no upload) work unchanged and give what one texture gives. Unused slots
 * are zero. Changes of the interpolation are sampler state (no upload).
 *
 * Why an atlas and not one pass per brick: one ray loop keeps every blend mode's definition in
 * one place (MIP, MinIP, average, additive, DRR, isosurfaces and early termination would each
 * need their own compositing across passes), skipping and the proxy keep working across brick
 * faces, and a frame costs no extra passes or framebuffers.
 *
 * Why one overlap voxel and not two: each fetch looks its own brick up (gradients included), so a
 * fetch never reads past its brick's high neighbour: position x (voxel index, clamped to the
 * texel centres as CLAMP_TO_EDGE does) lies in brick floor(x / N), and linear interpolation reads
 * floor(x) and floor(x) + 1 <= the brick's N-th texel. (Leaving invisible bricks out of the
 * atlas, issue 16's item 2, would need two voxels of overlap on both sides and one lookup per
 * sample, gradients from the sample's own brick: a visible sample's gradient must not read a
 * missing brick.)
 *
 * Over the budget (MaximumTextureMemory): the whole volume is stored at the first coarser level
 * s = 2, 4 or 8 whose atlas fits (AtlasLayout::Level: a min/max-preserving downsampled copy,
 * built on the CPU, each component on its own), every brick at that one level; a still frame with
 * enough budget is full resolution.
 *
 * What it does not: decide when to brick, with which N or at which level
 * (vtkMedVisRenderRequest::CheckLimits plans the layout, medvis::PlanAtlas), keep only visible
 * bricks resident or choose a level per brick (issue 16's item 2 is not done: one level for the
 * whole volume).
 *
 * Cost: memory (N+1)^3/N^3 of the voxels (about 1.2% more for N = 256, 4.7% for N = 64) plus
 * unused slots and partial bricks' padding (GetBytes() says what it is); an upload copies every
 * brick through one brick-sized CPU buffer; per sample one page-table texelFetch and a few ALU
 * operations more than a single texture.
 */
#ifndef vtkMedVisBrickAtlas_h
#define vtkMedVisBrickAtlas_h

#include "Private/vtkMedVisGLResourceRegistry.h"
#include "Private/vtkMedVisVolumeTexture.h"

#include "vtkSmartPointer.h"
#include "vtkTextureObject.h" // for the getters
#include "vtkTimeStamp.h"
#include "vtkType.h"

#include <string>

class vtkDataArray;
class vtkOpenGLRenderWindow;

namespace medvis
{
// Where each brick goes: decided once per frame by vtkMedVisRenderRequest::CheckLimits.
struct AtlasLayout
{
  bool Bricked = false;           // the volume is drawn from the atlas (else one texture)
  int BrickSize = 0;              // N: core voxels of a brick along each axis (at most)
  int BrickDims[3] = { 0, 0, 0 }; // core voxels of a brick along each axis: min(N, dims)
  int Bricks[3] = { 0, 0, 0 };    // bricks along each axis: ceil(dims / BrickDims)
  int Slots[3] = { 0, 0, 0 };     // slots of the atlas along each axis
  int AtlasDims[3] = { 0, 0, 0 }; // texels of the atlas: Slots * (BrickDims + 1)
  vtkIdType Bytes = 0;            // bytes of the atlas texture (page table not included)
  // The stored level: 1 full resolution; s = 2, 4, 8 when the full atlas exceeds the budget:
  // voxel j of the level, the min or the max of fine voxels [s j, s j + s) (whichever lies
  // further from their mean: extremes survive, for MIP and MinIP), is centred on fine index
  // s j + (s - 1) / 2. LevelDims: the level's voxels, ceil(dims / s); the bricks are the level's.
  int Level = 1;
  int LevelDims[3] = { 0, 0, 0 };
  vtkIdType BrickCount() const
  {
    return static_cast<vtkIdType>(this->Bricks[0]) * this->Bricks[1] * this->Bricks[2];
  }
};

// The atlas of a `dims` volume in bricks of `brickSize` core voxels, every atlas dimension at
// most `maxTexture` texels, using the fewest texels; false (and `problem`) when even that atlas
// exceeds the limit.
bool PlanAtlas(const int dims[3], int brickSize, int maxTexture, int bytesPerVoxel,
  AtlasLayout& out, std::string& problem);
}

class vtkMedVisBrickAtlas : public vtkMedVisGLResource
{
public:
  enum Result
  {
    Failed = -1,
    Unchanged = 0,
    Uploaded = 1
  };

  /** True when Update would upload (the scalars, dimensions, encoding or layout changed). */
  bool NeedsUpload(vtkDataArray* scalars, const int dims[3],
    const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout) const;

  /**
   * Uploads the bricks of `scalars` (1-4 components, `dims` voxels) with `encoding` into the atlas
   * of `layout` unless that very upload is current; then sets the filter for `interpolation`.
   * On failure `error` says why and the textures are gone.
   */
  Result Update(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, const int dims[3],
    const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout, int interpolation,
    std::string& error);

  vtkTextureObject* GetAtlas() const { return this->Atlas; }
  vtkTextureObject* GetPageTable() const { return this->PageTable; }
  const medvis::TextureEncoding& GetEncoding() const { return this->Encoding; }
  const medvis::AtlasLayout& GetLayout() const { return this->Layout; }
  /** Bricks resident in the atlas (0 when none is uploaded). */
  vtkIdType GetResidentBricks() const { return this->Bytes > 0 ? this->Layout.BrickCount() : 0; }
  /** Bytes of the atlas and the page table (0 when none is uploaded). */
  vtkIdType GetBytes() const { return this->Bytes; }

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override { return this->Bytes; }
  int GetNumberOfGraphicsResources() const override;

private:
  bool Upload(vtkDataArray* scalars, const int dims[3], const medvis::TextureEncoding& encoding,
    const medvis::AtlasLayout& layout);

  vtkSmartPointer<vtkTextureObject> Atlas;
  vtkSmartPointer<vtkTextureObject> PageTable;
  medvis::TextureEncoding Encoding;
  medvis::AtlasLayout Layout;
  vtkDataArray* Scalars = nullptr; // identity only, never dereferenced
  vtkTimeStamp BuildTime;
  int Dims[3] = { 0, 0, 0 };
  int Components = 1; // channels of the atlas (the scalars' components)
  int Interpolation = -1;
  vtkIdType Bytes = 0;
};

#endif
