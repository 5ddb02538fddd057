/**
 * @class   vtkMedVisLabelBricks
 * @brief   Label-aware brick visibility for masks and label maps (private).
 *
 * What it does: for the brick level the frame leaps with, the set of labels each brick can read
 * (a 32-bit mask per brick: bit L for label L < 31, bit 31 for every label >= 31; binary masks
 * use bits 0 outside and 1 inside), from the mask voxels a sample inside the brick (plus the
 * brick grid's one-voxel margin) can touch, nearest or smooth, in the mask's own index frame;
 * and 32 rows of visibility prefixes over the table's entries: row 0 the property's opacity,
 * rows 1..30 those labels' own rows, row 31 the largest of the rows of labels >= 31. The shader
 * (medvis_raycast_bricks.glsl, MEDVIS_MASK_BRICKS) skips a brick only when every label in its
 * set is transparent over the brick's value range, with the blend factor's weights (the
 * property's part where the factor is below 1, the label's where it is above 0).
 *
 * What it does not: decide whether the frame leaps (the request does), or serve the brick proxy
 * (it keeps the conservative union prefix: exact, coarser).
 *
 * Cost: per mask upload and brick level one CPU pass over the mask (about 1.4x its voxels for
 * 8^3 bricks), 4 bytes per brick; the prefix rows are 512 KiB, rebuilt when a table changes.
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
  static constexpr int PrefixRows = 32;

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
};

#endif
