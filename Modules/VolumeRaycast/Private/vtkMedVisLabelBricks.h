/**
 * @class   vtkMedVisLabelBricks
 * @brief   Label-aware brick visibility for masks and label maps (private).
 *
 * What it does: for the brick level the frame leaps with, the set of labels each brick can read
 * (a 32-bit mask per brick: bit L for label L < 31, bit 31 for every label >= 31; binary masks
 * use bits 0 outside and 1 inside), from the mask voxels a sample inside the brick (plus the
 * brick grid's one-voxel margin) can touch, nearest or smooth, in the mask's own index frame,
 * stored with the row of that set (RG32UI); and one row of visibility prefixes over the table's
 * entries per distinct set (at most MaxSetRows; the sets beyond share row 0, every label:
 * conservative): where one of the set's own label rows is visible, where the property's opacity
 * is, for a set that takes the property's functions in full or only mixed in at a blend factor
 * below 1. The shader (medvis_raycast_bricks.glsl, MEDVIS_MASK_BRICKS) skips a brick only when
 * every label in its set is transparent over the brick's value range, with the blend factor's
 * weights, from two fetches of its row (a loop over the set's labels, two fetches per label,
 * cost llvmpipe more than the leap saved on the whole-body CT).
 *
 * What it does not: decide whether the frame leaps (the request does), or serve the brick proxy
 * (it keeps the conservative union prefix: exact, coarser).
 *
 * Cost: per mask upload and brick level one CPU pass over the mask (about 1.4x its voxels for
 * 8^3 bricks), 8 bytes per brick; 64 KiB of prefix per distinct set (a segmentation of a few
 * labels has a few dozen), rebuilt when a table changes or a level brings new sets.
 */
#ifndef vtkMedVisLabelBricks_h
#define vtkMedVisLabelBricks_h

#include "Private/vtkMedVisBrickGrid.h"
#include "Private/vtkMedVisGLResourceRegistry.h"
#include "Private/vtkMedVisLookupTexture.h"
#include "Private/vtkMedVisMask.h"

#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <map>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;

class vtkMedVisLabelBricks : public vtkMedVisGLResource
{
public:
  /** Rows of distinct label sets at most (beyond: the conservative row of every label). */
  static constexpr int MaxSetRows = 64;

  vtkMedVisLabelBricks();

  /** The property's opacity per table entry, taken when the visibility prefix is built. */
  void SetMainOpacity(const std::vector<float>& rgba);

  /**
   * The label sets of `level` (rebuilt when `maskVersion` or the level changes) and the prefix
   * rows (when the main opacity or `labelVersion` changes; `labelRgba` holds `rows` label rows).
   * False with `problem` when OpenGL refuses.
   */
  bool Update(vtkOpenGLRenderWindow* window, const medvis::MaskSetUp& mask, vtkIdType maskVersion,
    const medvis::BrickGrid& level, const std::vector<float>& labelRgba, vtkIdType labelVersion,
    std::string& problem);

  vtkTextureObject* GetSets() const { return this->Current; }
  vtkTextureObject* GetPrefix() const { return this->Prefix.GetTexture(); }

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override;
  int GetNumberOfGraphicsResources() const override;

private:
  struct Sets
  {
    vtkSmartPointer<vtkTextureObject> Texture;
    vtkIdType MaskVersion = -1;
    int Dims[3] = { 0, 0, 0 };
  };
  std::map<int, Sets> Levels; // by brick size
  vtkTextureObject* Current = nullptr;
  vtkMedVisLookupTexture Prefix;
  std::vector<float> MainOpacity;
  vtkIdType MainVersion = 0;
  vtkIdType BuiltMain = -1;
  vtkIdType BuiltLabels = -1;
  // The distinct label sets of the current mask's levels: row of each, and the set of each row
  // (row 0: every label).
  std::map<unsigned int, int> SetRows;
  std::vector<unsigned int> SetList;
  vtkIdType SetListVersion = 0;
  vtkIdType BuiltSetList = -1;
  vtkIdType SetsMaskVersion = -1;
};

#endif
