/**
 * @class   medvis::dicom::SliceGeometry
 * @brief   The DICOM reader's geometry step: orders the slices of one series and measures the
 *          stack they form, from header values alone.
 *
 * What it does: from the first file's ImageOrientationPatient and PixelSpacing and each frame's
 * ImagePositionPatient, it computes the slice normal (row x column) and the direction matrix,
 * sorts the frames along the normal (stable: equal positions keep their order), drops a frame
 * that is the same image as its neighbour (same SOPInstanceUID and frame number; a warning) and
 * refuses two different images at one position (an error), measures the gaps (mean, smallest,
 * largest, largest deviation from the mean: "uneven"), the in-plane drift of the positions (a
 * gantry tilt: angle, largest shift), plans the output slice positions when resampling onto the
 * median gap, and gives the output grid (dimensions, spacing, origin) and the one-line summary
 * of what the options corrected or would have corrected (GetGeometrySummary()).
 *
 * What it does not: read files or pixels (no DCMTK: its tests build headers by hand), move any
 * voxel (StackCorrection does that with what this step planned), or report anything itself:
 * Warnings and Error hold the reader's messages as text, in order.
 *
 * Cost: one sort of the frames (n log n) and a few linear passes; no copy of pixel data.
 */
#ifndef vtkMedVisDICOMSliceGeometry_h
#define vtkMedVisDICOMSliceGeometry_h

#include "Private/vtkMedVisDICOMHeader.h"

#include <string>
#include <vector>

namespace medvis
{
namespace dicom
{
class SliceGeometry
{
public:
  ///@{ Inputs (the reader's options).
  double Tolerance = 0.01; // mm: "same position", "evenly spaced", "no tilt"
  bool ResampleToUniformSpacing = false;
  bool CorrectGantryTilt = false;
  std::string SeriesUID; // names the series in messages
  ///@}

  /**
   * Sorts `frames` (their File indexes `headers`; Projection is set here), removes duplicates and
   * measures the stack; `first` is the header whose orientation, pixel spacing and slice
   * thickness stand for the series. False (and Error set) when the orientation is not made of
   * orthogonal unit vectors or two different images share a position.
   */
  bool Compute(
    const FileHeader& first, const std::vector<FileHeader>& headers, std::vector<Frame>& frames);

  ///@{ Results, valid after Compute() returned true.
  double Normal[3] = { 0, 0, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // columns: row, column, normal
  double Origin[3] = { 0, 0, 0 };                      // the first (lowest) slice's position
  double Spacing[3] = { 1, 1, 1 };
  int Dimensions[3] = { 0, 0, 0 };
  double SliceSpacing = 0.0; // the output's spacing along the normal
  double SpacingMaxDeviation = 0.0;
  bool UnevenSpacing = false;
  double GantryTiltAngle = 0.0;
  bool GantryTiltDetected = false;
  double GantryTiltShift = 0.0;
  double MinimumSliceGap = 0.0;
  double MaximumSliceGap = 0.0;
  bool Resample = false;               // resample onto OutputPositions
  bool CorrectTilt = false;            // shift the slices in-plane
  std::vector<double> OutputPositions; // along the normal, relative to the first slice
  std::string Summary;
  std::vector<std::string> Warnings;
  std::string Error;
  ///@}

private:
  bool Orient(const FileHeader& first);
  void Sort(std::vector<Frame>& frames) const;
  bool RemoveDuplicates(const std::vector<FileHeader>& headers, std::vector<Frame>& frames);
  std::vector<double> MeasureGaps(const std::vector<Frame>& frames);
  void MeasureTilt(const std::vector<Frame>& frames);
  void PlanSpacing(const std::vector<Frame>& frames, const std::vector<double>& gaps);
  void Summarize(int count, double meanGap);
};

// A length for messages: at least one decimal ("1.0", "2.5"), up to three ("0.625"); `bare`
// drops a trailing ".0" ("1", "2.5"), for grid spacings.
std::string FormatMillimetres(double value, bool bare = false);
}
}

#endif
