/**
 * @class   vtkMedVisMaskTexture
 * @brief   The mask input on the GPU: an integer 3D texture and the label table (private).
 *
 * What it does: uploads the mask's values in their native integer precision (GL_R8UI or
 * GL_R16UI, a 2D array texture of one layer per z slice, read with texelFetch: exact labels, no
 * filtering) when the mask, its dimensions, its values or SmoothLabelBoundaries change; with
 * smooth boundaries each texel holds a z pair instead (its voxel's label in the low 8/16 bits,
 * that of the voxel above in the next: GL_R16UI / GL_R32UI), so that one textureGather gives
 * the vote's 8 corners; builds the label table (row 0 the property's own table, then one row
 * of colour + opacity per label up to the largest label with functions, TableSize RGBA floats
 * each, vtkMedVisMask.h: the shader classifies every sample through this one table) when a
 * label's function, the property's functions or the number of rows change, never for a
 * window; and
 * keeps, for empty-space skipping, the largest opacity any label row has at each table entry
 * (VisibleUnion), with a version that changes whenever what it says changes. With label maps,
 * when they apply (vtkMedVisMask.h): the label rows' values outside the window (2 RGBA per row,
 * rebuilt with the table or when the mapper's window overrides change, never for a window) and
 * the label gradient-opacity table (one row of GradientTableSize factors per label over a
 * shared |gradient| domain, rebuilt when a label's or the property's gradient-opacity function
 * changes, never for a window).
 *
 * What it does not: check the mask (medvis::SetUpMask does), bind itself, or report.
 *
 * Cost: the mask's voxel bytes (1 or 2 per voxel; twice that with smooth boundaries, the z
 * pairs, packed on the CPU one slice at a time) and Rows x 64 KiB of table (plus Rows x
 * 32 bytes with window overrides, Rows x 4 KiB with label gradient opacity); per frame a few
 * comparisons.
 */
#ifndef vtkMedVisMaskTexture_h
#define vtkMedVisMaskTexture_h

#include "Private/vtkMedVisGLResourceRegistry.h"
#include "Private/vtkMedVisLookupTexture.h"
#include "Private/vtkMedVisMask.h"

#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimeStamp.h"

#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkVolumeProperty;

class vtkMedVisMaskTexture : public vtkMedVisGLResource
{
public:
  vtkMedVisMaskTexture();

  /**
   * Brings the texture and the label table up to date with `mask` (Enabled) for `property` and
   * its classification `main`. `maskUploads` and `tableUploads` count what was uploaded. False
   * with `problem` when OpenGL refuses.
   */
  bool Update(vtkOpenGLRenderWindow* window, const medvis::MaskSetUp& mask,
    vtkVolumeProperty* property, const medvis::Classification& main, vtkIdType& maskUploads,
    vtkIdType& tableUploads, std::string& problem);

  /** Marks the frame maskless (the union no longer applies; GL objects are kept). */
  void Disable();

  vtkTextureObject* GetTexture() const { return this->Texture; }
  vtkTextureObject* GetLabelTable() const { return this->Table.GetTexture(); }

  /**
   * Per table entry, the largest opacity of any label row (empty when no label map applies):
   * the visibility prefix ORs it in. Version: changes whenever the union does.
   */
  const std::vector<float>& GetVisibleUnion() const { return this->Union; }
  vtkIdType GetUnionVersion() const { return this->UnionVersion; }
  /** The label table's rows as uploaded (RGBA, TableSize per row; empty for binary masks). */
  const std::vector<float>& GetLabelRows() const { return this->Rows; }
  /** Label rows' values below / above the window (mask.Outside), 2 x Rows RGBA. */
  vtkTextureObject* GetLabelOutside() const { return this->Outside.GetTexture(); }
  /** The largest opacity of any row below (x) and above (y) the window (for leaping). */
  const float* GetOutsideOpacity() const { return this->OutsideOpacity; }
  /** The label gradient-opacity table (mask.GradientOpacity) and the |g| it spans. */
  vtkTextureObject* GetLabelGradient() const { return this->Gradient.GetTexture(); }
  double GetLabelGradientDomain() const { return this->Gradient.Domain[1]; }

  void ReleaseGraphicsResources(vtkWindow* window) override;
  vtkIdType GetGPUMemoryBytes() const override;
  int GetNumberOfGraphicsResources() const override;

private:
  void ReleaseMaskTexture(vtkWindow* window);
  bool UpdateOutside(vtkOpenGLRenderWindow* window, const medvis::MaskSetUp& mask,
    vtkVolumeProperty* property, const medvis::Classification& main, int tableResult,
    vtkIdType& tableUploads, std::string& problem);
  bool UpdateGradient(vtkOpenGLRenderWindow* window, const medvis::MaskSetUp& mask,
    vtkVolumeProperty* property, vtkIdType& tableUploads, std::string& problem);

  vtkSmartPointer<vtkTextureObject> Texture; // binds Handle (GL_TEXTURE_2D_ARRAY)
  unsigned int Handle = 0;                   // ours: deleted by ReleaseMaskTexture
  vtkMedVisLookupTexture Table;
  vtkMedVisLookupTexture Outside;  // nearest: texelFetch per row
  vtkMedVisLookupTexture Gradient; // linear along |g|
  float OutsideOpacity[2] = { 0.f, 0.f };
  vtkDataArray* Values = nullptr; // identity only
  vtkTimeStamp BuildTime;
  int Dims[3] = { 0, 0, 0 };
  vtkIdType Bytes = 0;
  std::vector<float> Union;
  std::vector<float> Rows;
  vtkIdType UnionVersion = 0;
  bool UnionFromLabels = false;
  bool Pairs = false; // texels hold z pairs (smooth boundaries)
};

#endif
