/**
 * @class   vtkMedVisImageMetrics
 * @brief   Error metrics of a rendered image against a reference, over the volume's footprint.
 *
 * `Compare(test, reference)` scores two 2D images of the same size (extents may start at
 * different indices; pixels are matched by their position from the extent's start). Each image
 * has 3 (RGB) or 4 (RGBA) components of unsigned char (read as value / 255), float or double
 * (read as is); the two may differ in type, so that a captured uchar frame can be scored
 * against a double-precision reference. RGB is compared, and alpha as well when both images
 * have 4 components.
 *
 * Footprint: the pixels that are scored. With `SetFootprintMask(mask)` (unsigned char, one
 * component, same size) it is exactly the pixels where the mask is nonzero. Without a mask it
 * is every pixel where either image has a compared channel above `BackgroundThreshold`
 * (default 1/512, i.e. anything brighter than half a uchar level), plus every pixel where
 * either image holds garbage: black-on-black background does not dilute the statistics, and a
 * broken pixel is never left out.
 *
 * Scored pixels: with `SetScoredPixels(mask)` (unsigned char, one component, same size) the
 * pixels where that mask is zero are left out of everything but the test image's garbage count
 * (which stays over the whole image): the footprint, mask or automatic, is taken among the
 * others. For a reference that traced only some pixels
 * (vtkMedVisReferenceRaycaster::SetPixelStride, GetTracedPixels).
 *
 * Results (over the footprint, channel values in [0, 1]):
 * - `RMSE`: root mean square of the per-channel errors over all compared channels.
 * - `MaximumError`: largest absolute channel error, at pixel `MaximumErrorPosition` (i, j);
 *   the first such pixel in memory order, (-1, -1) when the footprint is empty.
 * - `PSNR`: 20 log10(1 / RMSE) in dB (peak 1). Identical images have an infinite PSNR; it is
 *   reported as the finite `GetMaximumPSNR()` = 999 dB (every PSNR is capped there), so that it
 *   prints, sorts and compares in C++ and Python like any other number.
 * - `FractionAbove1` / `FractionAbove4`: share of footprint pixels whose largest channel error
 *   exceeds 1/255 / 4/255 by more than 1e-6, so that a difference of exactly one or four
 *   uchar levels (k/255 held in uchar, float or double) is not counted through rounding.
 * - `NumberOfGarbagePixels`: pixels of the TEST image (whole image, footprint or not) with a
 *   NaN or infinite value in any of its 3 or 4 channels (alpha included even when not
 *   compared), or one outside [0, 1] by more than 1e-6 (float/double only: unsigned char
 *   cannot hold garbage). Inside the footprint a non-finite channel is scored as error 1 (full
 *   scale) so that every statistic stays finite; a finite out-of-range channel is scored at its
 *   real distance. `NumberOfReferenceGarbagePixels` counts the same in the reference (should
 *   be 0).
 * - `NumberOfFootprintPixels`, and `GetSummary()`, a one-line text of all of the above.
 *
 * What it is not: no perceptual metric (SSIM, Delta E), no alignment or tolerance to shifts,
 * no image output (no difference image). Single-threaded; cost O(pixels): one copy of each
 * image as doubles (up to 64 bytes a pixel for the two) and one pass, a few ms for 812x812.
 *
 * Compare returns 1 on success, or 0 with an error (vtkErrorMacro) for a null image, missing
 * scalars, a 3D image, different sizes, an unsupported scalar type or component count, or a
 * bad mask; the results are then reset (zero errors, empty footprint) and the summary says why.
 */
#ifndef vtkMedVisImageMetrics_h
#define vtkMedVisImageMetrics_h

#include "vtkMedVisVolumeRaycastModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For the summary

class vtkImageData;

class VTKMEDVISVOLUMERAYCAST_EXPORT vtkMedVisImageMetrics : public vtkObject
{
public:
  static vtkMedVisImageMetrics* New();
  vtkTypeMacro(vtkMedVisImageMetrics, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Scores `test` against `reference` and stores the results. Returns 1 on success, 0 (with an
   * error) when the images cannot be compared.
   */
  int Compare(vtkImageData* test, vtkImageData* reference);

  ///@{
  /**
   * Optional footprint: unsigned char, one component, the images' size; nonzero = scored.
   * nullptr (the default) uses the automatic footprint described in the class doc.
   */
  virtual void SetFootprintMask(vtkImageData* mask);
  vtkGetObjectMacro(FootprintMask, vtkImageData);
  ///@}

  ///@{
  /**
   * Optional pixels to score: unsigned char, one component, the images' size; zero = left out
   * (see the class doc). nullptr (the default) scores every pixel.
   */
  virtual void SetScoredPixels(vtkImageData* mask);
  vtkGetObjectMacro(ScoredPixels, vtkImageData);
  ///@}

  ///@{
  /** Automatic footprint threshold on any compared channel (default 1/512, range [0, 1]). */
  vtkSetClampMacro(BackgroundThreshold, double, 0.0, 1.0);
  vtkGetMacro(BackgroundThreshold, double);
  ///@}

  ///@{
  /** Results of the last Compare (see the class doc). */
  vtkGetMacro(RMSE, double);
  vtkGetMacro(MaximumError, double);
  vtkGetMacro(PSNR, double);
  vtkGetMacro(FractionAbove1, double);
  vtkGetMacro(FractionAbove4, double);
  vtkGetMacro(NumberOfGarbagePixels, vtkIdType);
  vtkGetMacro(NumberOfReferenceGarbagePixels, vtkIdType);
  vtkGetMacro(NumberOfFootprintPixels, vtkIdType);
  vtkGetVector2Macro(MaximumErrorPosition, int);
  /** Channels compared in the last Compare: 3 (RGB) or 4 (RGBA); 0 before/after a failure. */
  vtkGetMacro(NumberOfComparedComponents, int);
  ///@}

  /** The PSNR reported for identical images, and the cap of every PSNR: 999 dB. */
  static double GetMaximumPSNR() { return 999.0; }

  /**
   * One line with every result, e.g. "RMSE 0.00123 max 0.0157 at (12, 40) PSNR 58.19 dB
   * >1/255 0.52% >4/255 0.10% garbage 0 footprint 1234 px"; says so before any Compare and
   * after a failed one.
   */
  const char* GetSummary() { return this->Summary.c_str(); }

protected:
  vtkMedVisImageMetrics();
  ~vtkMedVisImageMetrics() override;

  void ResetResults();

  vtkImageData* FootprintMask;
  vtkImageData* ScoredPixels;
  double BackgroundThreshold;

  double RMSE;
  double MaximumError;
  double PSNR;
  double FractionAbove1;
  double FractionAbove4;
  vtkIdType NumberOfGarbagePixels;
  vtkIdType NumberOfReferenceGarbagePixels;
  vtkIdType NumberOfFootprintPixels;
  int MaximumErrorPosition[2];
  int NumberOfComparedComponents;
  std::string Summary;

private:
  vtkMedVisImageMetrics(const vtkMedVisImageMetrics&) = delete;
  void operator=(const vtkMedVisImageMetrics&) = delete;
};

#endif
