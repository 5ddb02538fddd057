// Unit tests of the DICOM reader's stack correction (Private/vtkMedVisDICOMStackCorrection): a
// sheared (gantry-tilted) stack shifted back against an analytic field, uniform resampling of an
// uneven stack against a linear field, integer rounding, the fill value and the combination.
#include "MedVisDICOMStepTest.h"
#include "Private/vtkMedVisDICOMStackCorrection.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkShortArray.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
using namespace medvis::dicom;

// A field linear in patient x and y (mm): bilinear interpolation reproduces it exactly.
double Field(double x, double y)
{
  return 10.0 * x + y + 3.0;
}
}

int TestMedVisDICOMResample(int, char*[])
{
  medvisdicom::StepChecker check;
  const int nx = 8, ny = 6, nz = 4;

  // A sheared stack: slice k starts 0.5 k mm further along the row (x) and 0.25 k mm along the
  // column (y), 2 mm apart along z; 1 mm pixels. Its pixel (i', j') lies at x = 0.5 k + i'.
  StackCorrection correct;
  correct.Columns = nx;
  correct.Rows = ny;
  for (int k = 0; k < nz; ++k)
  {
    correct.Positions.push_back({ 0.5 * k, 0.25 * k, 2.0 * k });
  }
  correct.CorrectTilt = true;
  vtkNew<vtkFloatArray> sheared;
  sheared->SetNumberOfValues(vtkIdType(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        sheared->SetValue((vtkIdType(k) * ny + j) * nx + i, Field(0.5 * k + i, 0.25 * k + j));

  std::vector<double> dx, dy;
  correct.TiltShifts(dx, dy);
  check(dx.size() == nz && dy.size() == nz, "tilt shifts: one per slice");
  for (int k = 0; k < nz && k < static_cast<int>(dx.size()); ++k)
  {
    check.Near(dx[k], 0.5 * k, 1e-12, "tilt shift x of slice " + std::to_string(k));
    check.Near(dy[k], 0.25 * k, 1e-12, "tilt shift y of slice " + std::to_string(k));
  }
  const std::vector<double> heights = correct.Heights();
  check(heights.size() == nz && heights.back() == 6.0, "heights along the normal: 0 .. 6 mm");

  // Corrected, every slice is the untilted field Field(i, j) where its source lies inside the
  // slice; pixels shifted in from outside get the minimum of the input (Field(0, 0)).
  vtkSmartPointer<vtkDataArray> fixed = correct(sheared);
  check(fixed && fixed->GetDataType() == VTK_FLOAT && fixed != sheared.GetPointer(),
    "tilt: a new float array");
  check(fixed && fixed->GetNumberOfTuples() == sheared->GetNumberOfTuples(), "tilt: same size");
  int inside = 0, outside = 0, wrong = 0;
  for (int k = 0; fixed && k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        const double v = fixed->GetComponent((vtkIdType(k) * ny + j) * nx + i, 0);
        const double x = i - dx[k], y = j - dy[k];
        const bool in = x >= 0 && y >= 0 && x <= nx - 1 && y <= ny - 1;
        const double expected = in ? Field(i, j) : Field(0, 0);
        (in ? inside : outside)++;
        if (std::abs(v - expected) > 1e-4)
        {
          if (++wrong <= 5)
          {
            check.Near(v, expected, 1e-4,
              "tilt: voxel (" + std::to_string(i) + "," + std::to_string(j) + "," +
                std::to_string(k) + ")");
          }
        }
      }
  check(wrong == 0, "tilt: " + std::to_string(wrong) + " voxels differ from the analytic field");
  // Slice 0 is not shifted; slices 1-3 lose their first 1, 1 and 2 columns and 1 row each.
  check(inside > nx * ny && outside > 0,
    "tilt: both inside (" + std::to_string(inside) + ") and shifted-in (" +
      std::to_string(outside) + ") voxels were compared");
  check(inside + outside == nx * ny * nz, "tilt: every voxel compared");

  // Integer arrays are rounded to nearest: half a pixel between 3 i + 1 and 3 i + 4 is 3 i + 2.5,
  // stored as 3 i + 3. Two rows: the last row (and column) counts as inside only where a sample
  // falls exactly on a pixel, so with a fractional shift it gets the fill value.
  {
    StackCorrection half;
    half.Columns = 4;
    half.Rows = 2;
    half.Positions = { { 0, 0, 0 }, { -0.5, 0, 1 } };
    half.CorrectTilt = true;
    vtkNew<vtkShortArray> in;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i)
          in->InsertNextValue(static_cast<short>(3 * i + 1 + 20 * j));
    vtkSmartPointer<vtkDataArray> out = half(in);
    check(out && out->GetDataType() == VTK_SHORT, "half shift: short stays short");
    // Slice 1 moved by -0.5 px: out(i, 0) = in(i + 0.5, 0) = 3 i + 2.5 -> 3 i + 3; column 3
    // samples outside and row 1 is the last row: both get the minimum, 1.
    const short expected[8] = { 3, 6, 9, 1, 1, 1, 1, 1 };
    int compared = 0;
    for (int p = 0; out && p < 8; ++p, ++compared)
    {
      check(out->GetComponent(8 + p, 0) == expected[p],
        "half shift: value " + std::to_string(p) + " = " +
          std::to_string(out->GetComponent(8 + p, 0)) + ", expected " +
          std::to_string(expected[p]));
      check(
        out->GetComponent(p, 0) == 3 * (p % 4) + 1 + 20 * (p / 4), "half shift: slice 0 unchanged");
    }
    check(compared == 8, "half shift: 8 values compared");
  }

  // Uniform resampling of slices at 0, 1 and 3 mm holding 5 z onto 0, 0.5, ..., 3 mm: linear
  // interpolation reproduces 5 z exactly.
  {
    StackCorrection resample;
    resample.Columns = 2;
    resample.Rows = 2;
    resample.Positions = { { 7, 7, 0 }, { 7, 7, 1 }, { 7, 7, 3 } };
    for (int m = 0; m <= 6; ++m)
    {
      resample.OutputPositions.push_back(0.5 * m);
    }
    vtkNew<vtkFloatArray> in;
    for (double z : { 0.0, 1.0, 3.0 })
      for (int p = 0; p < 4; ++p)
        in->InsertNextValue(static_cast<float>(5 * z + p));
    vtkSmartPointer<vtkDataArray> out = resample(in);
    check(out && out->GetNumberOfTuples() == 7 * 4, "resample: 7 slices of 4 values");
    int compared = 0;
    for (int m = 0; out && m < 7 && out->GetNumberOfTuples() == 28; ++m)
      for (int p = 0; p < 4; ++p, ++compared)
        check.Near(out->GetComponent(4 * m + p, 0), 5 * 0.5 * m + p, 1e-5,
          "resample: slice " + std::to_string(m) + " value " + std::to_string(p));
    check(compared == 28, "resample: 28 values compared");

    // Integers round: 0 and 1 halfway -> 1 (floor(0.5 + 0.5)).
    StackCorrection round;
    round.Columns = 1;
    round.Rows = 1;
    round.Positions = { { 0, 0, 0 }, { 0, 0, 2 } };
    round.OutputPositions = { 0, 1, 2 };
    vtkNew<vtkShortArray> ints;
    ints->InsertNextValue(0);
    ints->InsertNextValue(1);
    vtkSmartPointer<vtkDataArray> r = round(ints);
    check(r && r->GetNumberOfTuples() == 3 && r->GetComponent(0, 0) == 0 &&
        r->GetComponent(1, 0) == 1 && r->GetComponent(2, 0) == 1,
      "resample: integer halfway rounds up");
  }

  // Both fixes: tilt first, then resampling along the normal, on the sheared stack.
  {
    StackCorrection both = correct;
    both.OutputPositions = { 0, 3, 6 }; // heights 0, 2, 4, 6 -> 0, 3 (halfway 2-4), 6
    vtkSmartPointer<vtkDataArray> out = both(sheared);
    check(out && out->GetNumberOfTuples() == vtkIdType(nx) * ny * 3, "both: 3 slices");
    // At (4, 3) every slice's source is inside: the untilted field everywhere.
    for (int m = 0; out && m < 3 && out->GetNumberOfTuples() == vtkIdType(nx) * ny * 3; ++m)
      check.Near(out->GetComponent((vtkIdType(m) * ny + 3) * nx + 4, 0), Field(4, 3), 1e-4,
        "both: voxel (4,3," + std::to_string(m) + ")");
  }

  // Nothing asked: the same array comes back.
  {
    StackCorrection none = correct;
    none.CorrectTilt = false;
    check(none(sheared) == sheared.GetPointer(), "no fix: the input array itself");
  }
  return check.Done("TestMedVisDICOMResample", 30);
}
