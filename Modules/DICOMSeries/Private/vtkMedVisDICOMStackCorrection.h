/**
 * @class   medvis::dicom::StackCorrection
 * @brief   The DICOM reader's optional geometry fixes of a decoded stack: gantry-tilt correction
 *          (each slice shifted in its plane) and resampling onto uniform slice positions.
 *
 * What it does: a function object. Given the stack's in-plane size, pixel spacing, row and
 * column directions and each input slice's patient position (sorted along the normal), it
 * returns a new array of the same type: with CorrectTilt, every slice is shifted bilinearly by
 * its position's in-plane offset from the first slice, out(i, j) = in(i - dx, j - dy), so that
 * the shear disappears (pixels shifted in from outside get the array's minimum); with
 * OutputPositions, the stack is then interpolated linearly along the normal between the two
 * nearest input slices onto those positions (relative to the first slice). Integer types are
 * rounded to nearest.
 *
 * What it does not: decide whether to correct or where the output slices go (SliceGeometry
 * plans both), change spacing, origin or direction of anything (the caller's grid already is the
 * corrected one), or work in place.
 *
 * Cost: one volume-sized array per fix, each one pass (parallel over slices with vtkSMPTools);
 * the tilt fill value costs one GetRange() of the input.
 */
#ifndef vtkMedVisDICOMStackCorrection_h
#define vtkMedVisDICOMStackCorrection_h

#include "vtkDataArray.h"
#include "vtkSmartPointer.h"

#include <array>
#include <vector>

namespace medvis
{
namespace dicom
{
struct StackCorrection
{
  int Columns = 0, Rows = 0;
  double Spacing[2] = { 1, 1 };   // mm between columns (x, along a row) and between rows (y)
  double Row[3] = { 1, 0, 0 };    // unit direction along a row (i)
  double Column[3] = { 0, 1, 0 }; // unit direction along a column (j)
  double Normal[3] = { 0, 0, 1 };
  std::vector<std::array<double, 3>> Positions; // ImagePositionPatient of each input slice
  bool CorrectTilt = false;
  std::vector<double> OutputPositions; // empty: no resampling along the normal

  /** `slices` (Columns x Rows x Positions.size() values) with the fixes applied. */
  vtkSmartPointer<vtkDataArray> operator()(vtkDataArray* slices) const;

  /** Each slice's in-plane offset from the first, in pixels (dx along rows, dy along columns). */
  void TiltShifts(std::vector<double>& dx, std::vector<double>& dy) const;
  /** Each slice's position along the normal, relative to the first slice's. */
  std::vector<double> Heights() const;
};
}
}

#endif
