/**
 * @class   vtkMedVisGradientHistogram
 * @brief   Log-scaled 2D histogram of value x gradient magnitude of a scalar volume, for drawing
 *          behind 2D transfer-function widgets (Kniss-style).
 *
 * Input: vtkImageData with one-component point scalars (any type). Output: a 2D vtkImageData of
 * ValueBins x GradientBins x 1 float scalars "LogCount" = log(1 + number of voxels) per bin;
 * x is the value, y the gradient magnitude. The output's geometry puts each pixel at its bin
 * centre in (value, |g|) coordinates: origin (v0 + bw/2, g0 + bh/2, 0), spacing (bw, bh, 1),
 * bw = (v1 - v0) / ValueBins, bh = (g1 - g0) / GradientBins. The ranges used are also in the
 * output's field data ("ValueRange", "GradientMagnitudeRange", 2 doubles each) and in
 * GetLastValueRange / GetLastGradientMagnitudeRange.
 *
 * Gradient: at every voxel, the definition shared with the raycasters (vtkMedVisShading.h):
 * central differences over +-1 voxel (one-sided at the faces), through the direction matrix and
 * spacing into the data frame, |g| in scalar units per data unit (per mm). A linear ramp has
 * one gradient magnitude everywhere, faces included.
 *
 * Ranges: ValueRange / GradientMagnitudeRange when set with lo < hi; otherwise (default) the
 * data's finite range and [0, largest |g|]. A value in [lo, hi] goes to bin
 * min(n - 1, floor((x - lo) / (hi - lo) * n)); voxels outside a range and non-finite voxels
 * (or gradients) are not counted (GetLastCountedVoxels says how many were).
 *
 * Cost: two passes over the voxels with vtkSMPTools (6 neighbour reads each), per-thread
 * histograms merged at the end: a 512x512x256 CT takes a fraction of a second to a few seconds
 * on two cores; memory ValueBins * GradientBins doubles per thread.
 */
#ifndef vtkMedVisGradientHistogram_h
#define vtkMedVisGradientHistogram_h

#include "vtkImageAlgorithm.h"
#include "vtkMedVisVolumeRaycastModule.h" // For export macro

class VTKMEDVISVOLUMERAYCAST_EXPORT vtkMedVisGradientHistogram : public vtkImageAlgorithm
{
public:
  static vtkMedVisGradientHistogram* New();
  vtkTypeMacro(vtkMedVisGradientHistogram, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Number of bins along the value axis (x) and the gradient axis (y); default 256 each. */
  vtkSetClampMacro(ValueBins, int, 1, 65536);
  vtkGetMacro(ValueBins, int);
  vtkSetClampMacro(GradientBins, int, 1, 65536);
  vtkGetMacro(GradientBins, int);
  ///@}

  ///@{
  /** Value axis range; lo >= hi (default 0, 0) means the data's finite range. */
  vtkSetVector2Macro(ValueRange, double);
  vtkGetVector2Macro(ValueRange, double);
  ///@}

  ///@{
  /** Gradient magnitude axis range; lo >= hi (default 0, 0) means [0, largest |g|]. */
  vtkSetVector2Macro(GradientMagnitudeRange, double);
  vtkGetVector2Macro(GradientMagnitudeRange, double);
  ///@}

  ///@{
  /** What the last execution used, and how many voxels it counted. */
  vtkGetVector2Macro(LastValueRange, double);
  vtkGetVector2Macro(LastGradientMagnitudeRange, double);
  vtkGetMacro(LastCountedVoxels, vtkIdType);
  ///@}

protected:
  vtkMedVisGradientHistogram();
  ~vtkMedVisGradientHistogram() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ValueBins;
  int GradientBins;
  double ValueRange[2];
  double GradientMagnitudeRange[2];
  double LastValueRange[2];
  double LastGradientMagnitudeRange[2];
  vtkIdType LastCountedVoxels;

private:
  vtkMedVisGradientHistogram(const vtkMedVisGradientHistogram&) = delete;
  void operator=(const vtkMedVisGradientHistogram&) = delete;
};

#endif
