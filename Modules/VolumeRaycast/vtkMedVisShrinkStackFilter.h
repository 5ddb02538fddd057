/**
 * @class   vtkMedVisShrinkStackFilter
 * @brief   A volume reduced in plane by block means and repeated along z, in memory.
 *
 * Builds the large test and benchmark volumes of issue 16 (a real scan beyond the GL texture
 * limit) from a real scan, so that nothing of that size is ever written to disk. Two steps, in
 * this order:
 * - `ShrinkFactor` f > 1: each output voxel is the mean of an f x f block of input voxels in x and
 *   y (an edge block of fewer voxels averages those it has), z untouched; integer types are
 *   rounded half away from zero. The spacing is f times the input's in x and y and the origin
 *   moves to the first block's centre, along the direction matrix's first two columns. A mean,
 *   not a point sample: the picture of the reduced volume is the input's at a coarser
 *   resolution, not an aliased one.
 * - `Copies` n > 1: the (reduced) volume repeated n times along z, copy i at z indices
 *   [i d, (i + 1) d), with the same origin, spacing and direction matrix.
 *
 * Scalars of any type and one or more components are kept as they are (type, component count,
 * array name); other point arrays are not carried. When the output cannot be allocated the filter
 * reports an error and produces an empty image, never a partial one.
 *
 * Cost: one pass over the input per step, and output memory of (input voxels / f^2) * n; a
 * 512x512x269 int16 CT reduced 4x and repeated 31 times is 273 MB. It is a whole-extent filter
 * (it does not stream pieces).
 */
#ifndef vtkMedVisShrinkStackFilter_h
#define vtkMedVisShrinkStackFilter_h

#include "vtkImageAlgorithm.h"
#include "vtkMedVisVolumeRaycastModule.h" // For export macro

class VTKMEDVISVOLUMERAYCAST_EXPORT vtkMedVisShrinkStackFilter : public vtkImageAlgorithm
{
public:
  static vtkMedVisShrinkStackFilter* New();
  vtkTypeMacro(vtkMedVisShrinkStackFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** In-plane reduction factor f (default 1: none; 1..64). */
  vtkSetClampMacro(ShrinkFactor, int, 1, 64);
  vtkGetMacro(ShrinkFactor, int);
  ///@}

  ///@{
  /** How many copies along z (default 1: the volume itself; 1..1024). */
  vtkSetClampMacro(Copies, int, 1, 1024);
  vtkGetMacro(Copies, int);
  ///@}

protected:
  vtkMedVisShrinkStackFilter();
  ~vtkMedVisShrinkStackFilter() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ShrinkFactor;
  int Copies;

private:
  vtkMedVisShrinkStackFilter(const vtkMedVisShrinkStackFilter&) = delete;
  void operator=(const vtkMedVisShrinkStackFilter&) = delete;
};

#endif
