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
 * and writes a page table: one RGBA32F texel per brick, xyz = the texel origin of its slot (x =
 * -1 for a brick that is not resident, w = its minimum value).
 * medvis_raycast_atlas.glsl's sampleVolume() turns a texture position of the whole volume into
 * the brick's atlas position; every sample of the ray loop (values, gradients, isosurface
 * refinement, slices, every component's values and gradients in
 * medvis_raycast_components.glsl) goes through it, so blend modes, clip planes, cropping, shading,
 * skipping and windowing (no upload) work unchanged and give what one texture gives. Free slots
 * are never read (no page points at them). Changes of the interpolation are sampler state (no
 * upload).
 *
 * Residency (issue 16's item 2): only the bricks the caller wants are resident
 * (vtkMedVisBrickResidency.h says which: for composite and additive of one component, those
 * whose slot's value range may show anything under the table and the window, with their face
 * neighbours when gradients are read). Prepare (CPU, once per volume) computes every slot's value
 * range; Update uploads the wanted bricks that are not resident yet into the next free slots and
 * rewrites the page table; a brick that is not resident reads as its minimum, a value as
 * transparent as all of its own, so the image is exact. A window change that reveals bricks
 * uploads just those (GetLastUploadedBricks); one that hides uploads nothing and evicts nothing
 * (the bricks stay until the volume changes). The texture holds the layout's slot grid across x
 * and y and only as many z layers of slots as the resident bricks need; when full it grows (a new
 * texture, the resident slots copied on the GPU with glCopyImageSubData, GL 4.3; without it they
 * are uploaded again). Keeping the layout's texture width and height keeps atlas positions
 * rounding as with every brick resident in x and y. Frames that read gradients (shading,
 * gradient opacity) keep the layout's whole texture, only the uploads are saved: a texture of
 * another size rounds atlas positions differently by about 1e-5 voxel, and where the gradient is
 * exactly 0 that turns unlit into lit (the shading caveat of vtkMedVisRaycastMapper.h):
 * TestMedVisRaycastBricking's shaded 48-voxel case with fewer z layers differed from one texture
 * by 3/255, the shaded bone look with a slot grid planned for the resident count alone by 4/255
 * on 14 channels. (Power-of-two slot strides and atlas sizes would make the positions exact; not
 * done.)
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
 * atlas needs no more overlap: a missing brick is transparent as a whole, and a visible sample's
 * gradient reads at most one voxel into a face neighbour, which is kept resident.)
 *
 * Over the budget (MaximumTextureMemory): the whole volume is stored at the first coarser level
 * s = 2, 4 or 8 whose atlas fits (AtlasLayout::Level: a min/max-preserving downsampled copy,
 * built on the CPU, each component on its own), every brick at that one level; a still frame with
 * enough budget is full resolution.
 *
 * What it does not: decide when to brick, with which N or at which level
 * (vtkMedVisRenderRequest::CheckLimits plans the layout, medvis::PlanAtlas), decide which
 * bricks are wanted (vtkMedVisBrickResidency), evict bricks, or choose a level per brick (one
 * level for the whole volume, decided with every brick counted: residency saves memory under
 * the budget, it does not buy a finer level).
 *
 * Cost: memory (N+1)^3/N^3 of the voxels (about 1.2% more for N = 256, 4.7% for N = 64) plus
 * free slots and partial bricks' padding, for the resident bricks only (GetBytes() says what it
 * is); Prepare one CPU pass over the voxels (the slots' ranges); an upload copies each brick it
 * uploads through one brick-sized CPU buffer; per sample one page-table texelFetch, a branch and
 * a few ALU operations more than a single texture.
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
#include <vector>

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
// exceeds the limit. (Slots and Bytes: room for every brick, the most the atlas ever holds.)
bool PlanAtlas(const int dims[3], int brickSize, int maxTexture, int bytesPerVoxel,
  AtlasLayout& out, std::string& problem);

// The grid of fewest slots of `slot` texels that holds `count` slots, each side within
// `maxTexture` (the most cubic of equals); false when none does.
bool PlanSlots(vtkIdType count, const int slot[3], int maxTexture, int grid[3]);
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

  /** True when Prepare would start over (the scalars, dimensions, encoding or layout changed). */
  bool NeedsUpload(vtkDataArray* scalars, const int dims[3],
    const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout) const;

  /**
   * The CPU side, every frame before Update: when NeedsUpload, frees the textures (nothing is
   * resident), builds the stored level (layout.Level > 1) and the value range of every brick's
   * slot, and returns true. `scalars` (1-4 components, `dims` voxels) must live until Update.
   */
  bool Prepare(vtkWindow* window, vtkDataArray* scalars, const int dims[3],
    const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout);

  /**
   * Data values [lo, hi] of every texel of brick k's slot (its core and its high neighbour:
   * every value a fetch that looks brick k up can interpolate); lo > hi when all are NaN.
   * Multi-component data: component 0's.
   */
  void GetBrickRange(vtkIdType k, double& lo, double& hi) const
  {
    lo = this->Ranges[2 * k];
    hi = this->Ranges[2 * k + 1];
  }

  /**
   * Makes the bricks with wanted[k] != 0 resident (every brick when `wanted` is empty): those not
   * resident yet are uploaded into free slots (the atlas grows, its resident slots copied on the
   * GPU, when it is full); a resident brick stays resident until Prepare starts over. The page
   * table marks each brick that is not resident with its minimum value, which sampleVolume
   * returns for it (the caller wants every brick whose values could show anything). With
   * `everySlot` the texture has the layout's every slot (Residency above: frames with
   * gradients). Then sets the filter for `interpolation`. On failure `error` says why and the
   * textures are gone.
   */
  Result Update(vtkOpenGLRenderWindow* window, const std::vector<unsigned char>& wanted,
    bool everySlot, int interpolation, std::string& error);

  vtkTextureObject* GetAtlas() const { return this->Atlas; }
  vtkTextureObject* GetPageTable() const { return this->PageTable; }
  const medvis::TextureEncoding& GetEncoding() const { return this->Encoding; }
  const medvis::AtlasLayout& GetLayout() const { return this->Layout; }
  /** Whether Prepare holds a volume (the encoding and layout are its). */
  bool IsPrepared() const { return this->Scalars != nullptr; }
  /** Bricks resident in the atlas (0 when none is uploaded). */
  vtkIdType GetResidentBricks() const { return this->Bytes > 0 ? this->Resident : 0; }
  /** Bricks the last Update uploaded from the CPU. */
  vtkIdType GetLastUploadedBricks() const { return this->LastUploaded; }
  /** Bytes of the atlas and the page table (0 when none is uploaded). */
  vtkIdType GetBytes() const { return this->Bytes; }

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override { return this->Bytes; }
  int GetNumberOfGraphicsResources() const override;

private:
  bool Allocate(vtkOpenGLRenderWindow* window, vtkIdType capacity);
  void FillBrick(vtkIdType k, std::vector<unsigned char>& brick) const;
  void SlotOrigin(vtkIdType slot, const int grid[3], int origin[3]) const;
  void FreeTextures(vtkWindow* window);

  vtkSmartPointer<vtkTextureObject> Atlas;
  vtkSmartPointer<vtkTextureObject> PageTable;
  medvis::TextureEncoding Encoding;
  medvis::AtlasLayout Layout;
  vtkDataArray* Scalars = nullptr;     // identity only, never dereferenced
  vtkDataArray* Source = nullptr;      // what the bricks are cut from this frame (scalars or Level)
  vtkSmartPointer<vtkDataArray> Level; // the stored level when Layout.Level > 1
  int SourceDims[3] = { 0, 0, 0 };     // voxels of Source
  vtkTimeStamp BuildTime;
  int Dims[3] = { 0, 0, 0 };
  int Components = 1; // channels of the atlas (the scalars' components)
  int Interpolation = -1;
  std::vector<double> Ranges;    // (lo, hi) per brick, data values
  std::vector<vtkIdType> SlotOf; // slot of each brick, -1 when not resident
  std::vector<float> Pages;      // the page table as uploaded
  vtkIdType Capacity = 0;        // slots of the atlas texture
  int SlotGrid[3] = { 0, 0, 0 }; // ... along each axis
  vtkIdType Resident = 0;
  vtkIdType LastUploaded = 0;
  vtkIdType Bytes = 0;
};

#endif
