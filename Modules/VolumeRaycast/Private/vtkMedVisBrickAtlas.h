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
 * Over the budget (MaximumTextureMemory), a level per brick (issue 16's item 2): the bricks
 * form an octree of up to four levels, s = 1, 2, 4, 8. A brick of level s covers s^3 bricks of
 * the finest level (s N fine voxels per axis) with N voxels of level s's downsampled copy of the
 * volume in a slot of the same (N+1)^3 texels, so one slot size serves every level. Level s's
 * voxel j sits on fine index s j (not the block centre s j + (s-1)/2: then a fine brick's
 * positions, divided by s, lie in [0, N) of its coarse brick's slot, and the slot's one high
 * neighbour still covers interpolation; medvis_raycast_atlas.glsl). Level 2s is built on the
 * CPU from level s, each component on its own, by the blend mode (AtlasLayout::Rule): MIP the
 * maximum and MinIP the minimum of voxels 2j - 1, 2j, 2j + 1 of level s along each axis (the
 * extreme a projection keeps survives every level, at the price of a one-voxel dilation per
 * level), every other mode voxel 2j itself (a sample of the finer level: its values keep their
 * distribution, so the transfer function sees the noise and the thin shells it sees at full
 * resolution). Measured against full resolution (TestMedVisRaycastBricking, stacked_ct.py,
 * everything at one coarser level): session 8's rule, the min or the max of each 2^3 block
 * whichever lay further from the block's mean, picked the block's minority value (7 bone
 * voxels and 1 soft tissue became soft tissue, 1 and 7 bone: surfaces became salt-and-pepper),
 * RMSE 53/255 on the shaded 8x CT at 1/2, 49.9 on the phantom at 1/4; a mean (weights 1/4,
 * 1/2, 1/4) 48.8 and 45.0: it averages the CT's soft-tissue noise below the bone look's 100 HU
 * threshold (the haze of full resolution goes, the picture darkens) and thins the phantom's
 * skull; the sample 29.8 and 27.7, at the price of aliasing (rings on the phantom's skull at
 * 1/4). MIP's maximum: 22.7 on the phantom at 1/2 where session 8's rule gave 14.1 (the
 * dilation brightens). The bricks'
 * value ranges (residency, the brick proxy, skipping) stay those of the fine data. Each frame
 * vtkMedVisBrickResidency's AssignLevels says which level each visible brick is drawn at (the
 * nearest bricks and the coarsest first refined, within the atlas's slots); Update uploads the
 * bricks that are not resident at their level, reusing the slots of bricks no longer drawn
 * (lazily: only when no slot is free), and the page table of each finest brick points to the
 * slot that covers it, its level in w. At full resolution (the atlas fits the budget) there is
 * one level, and everything is as before: one slot per brick, nothing evicted.
 *
 * Cost: memory (N+1)^3/N^3 of the voxels (about 1.2% more for N = 256, 4.7% for N = 64) plus
 * free slots and partial bricks' padding, for the resident bricks only (GetBytes() says what it
 * is); over the budget at most the layout's slots. Prepare one CPU pass over the voxels (the
 * slots' ranges), over the budget one more for level 2 (vtkSMPTools) and 1/8 of one for levels 4
 * and 8, which the CPU keeps (1/8 + 1/64 + 1/512 of the voxel bytes); an upload copies each brick
 * it uploads through one brick-sized CPU buffer; per sample one page-table texelFetch, a branch
 * and a few ALU operations more than a single texture.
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
  // How a coarser level's voxel summarises the fine voxels around it (vtkMedVisBrickAtlas.h).
  enum LevelRule
  {
    Sample = 0,  // the finer level's voxel at the same place (every mode but MIP and MinIP)
    Maximum = 1, // MIP
    Minimum = 2  // MinIP
  };
  bool Bricked = false;           // the volume is drawn from the atlas (else one texture)
  int BrickSize = 0;              // N: core voxels of a brick along each axis (at most)
  int BrickDims[3] = { 0, 0, 0 }; // core voxels of a brick along each axis: min(N, dims)
  int Bricks[3] = { 0, 0, 0 };    // finest bricks along each axis: ceil(dims / BrickDims)
  int Slots[3] = { 0, 0, 0 };     // slots of the atlas along each axis
  int AtlasDims[3] = { 0, 0, 0 }; // texels of the atlas: Slots * (BrickDims + 1)
  vtkIdType Bytes = 0;            // bytes of the atlas texture (page table not included)
  // Levels of the octree: 1 when every brick at full resolution fits (a slot for each brick);
  // 4 (s = 1, 2, 4, 8) when that exceeds the budget: the atlas then has the slots the budget
  // holds, and each frame draws each brick at one of the levels (vtkMedVisBrickResidency.h).
  int Levels = 1;
  int Rule = Sample; // of the coarser levels
  vtkIdType BrickCount() const
  {
    return static_cast<vtkIdType>(this->Bricks[0]) * this->Bricks[1] * this->Bricks[2];
  }
  vtkIdType SlotCount() const
  {
    return static_cast<vtkIdType>(this->Slots[0]) * this->Slots[1] * this->Slots[2];
  }
  // Bricks of level index l (s = 2^l) along each axis: ceil(Bricks / s).
  void LevelBricks(int l, int out[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      out[a] = (this->Bricks[a] + (1 << l) - 1) >> l;
    }
  }
  vtkIdType LevelBrickCount(int l) const
  {
    int b[3];
    this->LevelBricks(l, b);
    return static_cast<vtkIdType>(b[0]) * b[1] * b[2];
  }
};

// The atlas of a `dims` volume in bricks of `brickSize` core voxels, every atlas dimension at
// most `maxTexture` texels, using the fewest texels; false (and `problem`) when even that atlas
// exceeds the limit. (Slots and Bytes: room for every brick, the most the atlas ever holds.)
bool PlanAtlas(const int dims[3], int brickSize, int maxTexture, int bytesPerVoxel,
  AtlasLayout& out, std::string& problem);

// Over the budget: turns `layout` (PlanAtlas's, every brick at full resolution) into the
// octree's (Levels 4, coarser voxels by `rule`) with the most slots whose atlas and page table
// fit `budget` bytes (the atlas alone at most `maxTextureBytes`); false when even every brick at
// the coarsest level does not fit, with `coarsestBytes` what that level needs.
bool PlanLevels(AtlasLayout& layout, int maxTexture, int bytesPerVoxel, vtkIdType budget,
  vtkIdType maxTextureBytes, int rule, vtkIdType& coarsestBytes);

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

  /** Levels of the octree at most (s = 1, 2, 4, 8). */
  static constexpr int MaxLevels = 4;

  /** True when Prepare would start over (the scalars, dimensions, encoding or layout changed). */
  bool NeedsUpload(vtkDataArray* scalars, const int dims[3],
    const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout) const;

  /**
   * The CPU side, every frame before Update: when NeedsUpload, frees the textures (nothing is
   * resident), builds the coarser levels (layout.Levels > 1) and the value range of every finest
   * brick's slot, and returns true. `scalars` (1-4 components, `dims` voxels) must live until
   * Update.
   */
  bool Prepare(vtkWindow* window, vtkDataArray* scalars, const int dims[3],
    const medvis::TextureEncoding& encoding, const medvis::AtlasLayout& layout);

  /**
   * Data values [lo, hi] of every texel of finest brick k's slot (its core and its high
   * neighbour: every value a fetch that looks brick k up can interpolate at full resolution);
   * lo > hi when all are NaN. Multi-component data: component 0's.
   */
  void GetBrickRange(vtkIdType k, double& lo, double& hi) const
  {
    lo = this->Ranges[2 * k];
    hi = this->Ranges[2 * k + 1];
  }

  /**
   * Makes the finest bricks with wanted[k] != 0 resident (every brick when `wanted` is empty),
   * brick k at level index levels[k] (s = 2^levels[k]; all at full resolution when `levels` is
   * empty): the (brick, level) pairs not resident yet are uploaded into free slots (the atlas
   * grows, its resident slots copied on the GPU, while it has fewer slots than the layout's;
   * then the slots of pairs this frame does not draw are reused); a resident pair stays
   * resident until its slot is needed or Prepare starts over. The page table points each wanted
   * brick at its pair's slot (w = s), each other brick resident at full resolution at its own
   * slot, and marks the rest with their minimum value, which sampleVolume returns for them (the
   * caller wants every brick whose values could show anything). With `everySlot` the texture
   * has the layout's every slot (Residency above: frames with gradients). Then sets the filter
   * for `interpolation`. On failure `error` says why and the textures are gone.
   */
  Result Update(vtkOpenGLRenderWindow* window, const std::vector<unsigned char>& wanted,
    const std::vector<signed char>& levels, bool everySlot, int interpolation, std::string& error);

  vtkTextureObject* GetAtlas() const { return this->Atlas; }
  vtkTextureObject* GetPageTable() const { return this->PageTable; }
  const medvis::TextureEncoding& GetEncoding() const { return this->Encoding; }
  const medvis::AtlasLayout& GetLayout() const { return this->Layout; }
  /** Whether Prepare holds a volume (the encoding and layout are its). */
  bool IsPrepared() const { return this->Scalars != nullptr; }
  /** Slots holding a brick (at any level; 0 when none is uploaded). */
  vtkIdType GetResidentBricks() const { return this->Bytes > 0 ? this->Resident : 0; }
  /** Of those, the bricks of level index l (s = 2^l). */
  vtkIdType GetResidentBricks(int l) const;
  /**
   * Bricks of level index l (s = 2^l) the page table of the last Update points at (the level
   * each visible part of the volume is drawn at; resident bricks kept but not drawn left out).
   */
  vtkIdType GetDrawnBricks(int l) const
  {
    return this->Bytes > 0 && l >= 0 && l < MaxLevels ? this->Drawn[l] : 0;
  }
  /** The coarsest level s the last Update's page table points at (1 at full resolution). */
  int GetCoarsestDrawnLevel() const;
  /** Bricks the last Update uploaded from the CPU. */
  vtkIdType GetLastUploadedBricks() const { return this->LastUploaded; }
  /** Bytes of the atlas and the page table (0 when none is uploaded). */
  vtkIdType GetBytes() const { return this->Bytes; }

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override { return this->Bytes; }
  int GetNumberOfGraphicsResources() const override;

private:
  bool Allocate(vtkOpenGLRenderWindow* window, vtkIdType capacity);
  void FillBrick(int l, vtkIdType c, std::vector<unsigned char>& brick) const;
  void SlotOrigin(vtkIdType slot, const int grid[3], int origin[3]) const;
  void FreeTextures(vtkWindow* window);
  // The pair (level index l, brick c of that level) as one index into SlotOf.
  vtkIdType PairIndex(int l, vtkIdType c) const { return this->LevelStart[l] + c; }

  vtkSmartPointer<vtkTextureObject> Atlas;
  vtkSmartPointer<vtkTextureObject> PageTable;
  medvis::TextureEncoding Encoding;
  medvis::AtlasLayout Layout;
  vtkDataArray* Scalars = nullptr; // identity only, never dereferenced
  // Level index l's voxels (l = 0: the scalars, not owned) and their dimensions.
  vtkDataArray* Sources[MaxLevels] = { nullptr, nullptr, nullptr, nullptr };
  vtkSmartPointer<vtkDataArray> Coarse[MaxLevels]; // owned copies of levels 1..3
  int SourceDims[MaxLevels][3] = {};
  vtkTimeStamp BuildTime;
  int Dims[3] = { 0, 0, 0 };
  int Components = 1; // channels of the atlas (the scalars' components)
  int Interpolation = -1;
  std::vector<double> Ranges;               // (lo, hi) per finest brick, data values
  vtkIdType LevelStart[MaxLevels + 1] = {}; // first pair index of each level
  std::vector<vtkIdType> SlotOf;            // slot of each pair, -1 when not resident
  std::vector<vtkIdType> Occupant;          // pair of each slot, -1 when free
  std::vector<float> Pages;                 // the page table as uploaded
  vtkIdType Capacity = 0;                   // slots of the atlas texture
  int SlotGrid[3] = { 0, 0, 0 };            // ... along each axis
  vtkIdType Resident = 0;
  vtkIdType Drawn[MaxLevels] = { 0, 0, 0, 0 };
  vtkIdType LastUploaded = 0;
  vtkIdType Bytes = 0;
};

#endif
